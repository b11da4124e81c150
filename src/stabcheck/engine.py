"""Files in, findings out: load each file, analyse its conditions as a stack, run the rules on arrays.

One bad file never stops the others: its InputError (or an internal error met while checking it) is
kept in its FileResult.

The unit of work is a stack of conditions (physics.stack.ConditionStack), cut into chunks
(``chunk`` conditions, default physics.stack.CHUNK) so memory does not grow with N; ``jobs``
spreads the chunks over processes (1: in this process; 0: every core), results in order.

Batch API, for envelopes, Monte Carlo and maps:

- ``check_conditions(conditions, config, grading, chunk=, jobs=) -> list[ConditionResult]``:
  model.FlightCondition objects in, per-condition results out. Each ConditionResult is a view:
  its ``analysis`` (physics.analysis.ConditionAnalysis) and ``checks`` (rules.Check, with
  messages) are built from the arrays when first read.
- ``evaluate_stack(stack, config, grading, chunk=, jobs=) -> StackResult``: arrays only, no
  Python object per condition: per rule ``passed`` (int8: 1 pass, 0 fail, -1 not evaluated),
  ``value``, ``limit``, ``margin`` (float, NaN for none), ``level`` (int8, 0 for none); per mode
  its characteristics (``found``, ``sigma``, ``natural_frequency``, ``damping_ratio``,
  ``period``, ``time_to_half``, ``time_to_double``, ``time_constant``; NaN where not
  applicable); ``failed`` rows whose equations could not be solved or overflowed.
- ``evaluate_chunks(stacks, config, grading, jobs=)``: the same, one StackResult per given
  chunk, as an iterator, so a caller that reduces as it goes (pass counts, least margins)
  holds one chunk at a time.

``grading`` is a rules.Grading (the same for every condition), a sequence of them (one per
condition) or a rules.GradingStack.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

import numpy as np

from stabcheck.config import Config, default_config
from stabcheck.io.aircraft_file import STDIN_NAME, InputError, load_file, load_stdin
from stabcheck.io.problems import Problem
from stabcheck.io.walk import STDIN, WalkResult, expand_paths
from stabcheck.model import Aircraft
from stabcheck.physics.analysis import ConditionAnalysis
from stabcheck.physics.stack import CHUNK, ConditionStack, StackAnalysis, analyse_stack, chunks
from stabcheck.rules import REGISTRY, Check, Grading, GradingStack, checks_of, evaluate_rules, needs
from stabcheck.vocabulary import ALL_MODE_NAMES, CATEGORIES, CLASSES, DEFAULT_PROFILE, WORSE_THAN_3


class ConditionResult:
    """One flight condition, analysed and checked: ``analysis`` (modes, exact and asymptotic) and ``checks``.

    A view of one row of a checked chunk: ``analysis`` and ``checks`` (with their messages) are
    built from the arrays when first read. ``failure``: why the row could not be checked (its
    equations cannot be solved, or a number overflowed), else None. ``envelope``: the
    envelope.results.EnvelopeResult of a swept or uncertain condition (SPEC section 5), else None.
    """

    __slots__ = ("_analysis", "_checks", "_source", "envelope", "failure")

    def __init__(self, analysis: ConditionAnalysis | None = None, checks: tuple | None = None, envelope=None, *,
                 source=None, failure: str | None = None):  # fmt: skip
        self._analysis, self._checks, self._source, self.failure = analysis, checks, source, failure
        self.envelope = envelope

    def __reduce__(self):
        return (_materialised, (self.analysis, self.checks, self.failure, self.envelope))

    @property
    def analysis(self) -> ConditionAnalysis:
        if self._analysis is None:
            checked, i = self._source
            self._analysis = checked.analysis.view(i)
        return self._analysis

    @property
    def checks(self) -> tuple:
        if self._checks is None:
            checked, i = self._source
            self._checks = tuple(checks_of(checked.verdicts, i, self.analysis, checked.config,
                                           checked.grading.row(i)))  # fmt: skip
        return self._checks

    @property
    def name(self) -> str:
        return self.analysis.condition.name

    @property
    def modes(self) -> dict:
        """Mode name (vocabulary.MODE_NAMES, EXTRA_MODE_NAMES) -> physics.analysis.ModeResult."""
        return self.analysis.modes

    @property
    def failed(self) -> list[Check]:
        return [c for c in self.checks if c.passed is False]

    @property
    def passed(self) -> bool:
        """Every check passed and, for a swept or uncertain condition, every grid point passed (SPEC section 5)."""
        return not self.failed and (self.envelope is None or self.envelope.passed)

    @property
    def level(self) -> int | None:
        """The worst MIL-F-8785C Level of the graded checks (4: worse than Level 3), None when none is graded.

        A failed check that carries no Level (a mode not identified or not judged) makes the level 4."""
        levels = [c.level for c in self.checks if c.level is not None]
        if not levels:
            return None
        if any(c.passed is False and c.level is None for c in self.checks):
            return WORSE_THAN_3  # a failed check without a Level (e.g. a mode not identified) is never the best
        return max(levels)


def _materialised(analysis, checks, failure, envelope=None):
    return ConditionResult(analysis, checks, envelope, failure=failure)


@dataclass(frozen=True)
class FileResult:
    """One file: its aircraft and checked conditions, or the InputError that kept it from being checked."""

    path: str
    aircraft: Aircraft | None = None
    conditions: tuple = ()
    error: InputError | None = None
    crash: str | None = None

    @property
    def passed(self) -> bool:
        return self.error is None and self.crash is None and all(c.passed for c in self.conditions)

    @property
    def evaluated(self) -> int:
        """How many checks were evaluated (passed True or False)."""
        return sum(ch.passed is not None for c in self.conditions for ch in c.checks)


def check_file(path: str, profile: str = DEFAULT_PROFILE, config: Config | None = None,
               aircraft_class: str | None = None, category: str | None = None,
               envelope_options=None, aircraft: Aircraft | None = None, jobs: int = 1,
               chunk: int = CHUNK) -> FileResult:  # fmt: skip
    """Load, analyse and check one file. ``config`` (default: ``profile``'s shipped rules) says what runs;
    ``aircraft_class`` and ``category`` override the file's (command-line --class and --category);
    ``envelope_options`` (envelope.run.EnvelopeOptions) how swept and uncertain conditions are evaluated;
    ``aircraft`` the file already loaded; ``jobs`` processes share its chunks of ``chunk`` conditions."""
    config = config or default_config(profile)
    name = STDIN_NAME if path == STDIN else path
    if aircraft is None:
        try:
            aircraft = load_stdin() if path == STDIN else load_file(path)
        except InputError as exc:
            return FileResult(name, error=exc)
    problems = missing_inputs(aircraft, config, aircraft_class, category)
    if problems:
        return FileResult(name, error=InputError(name, problems))
    gradings = [Grading(aircraft_class or aircraft.aircraft_class, category or condition.category,
                        config.required_level) for condition in aircraft.conditions]  # fmt: skip
    results = check_conditions(aircraft.conditions, config, gradings, chunk=chunk, jobs=jobs)
    for condition, result in zip(aircraft.conditions, results, strict=True):
        if result.failure is not None:
            return FileResult(name, error=_overflow(name, condition, result.failure))
    for condition, result, grading in zip(aircraft.conditions, results, gradings, strict=True):
        if condition.envelope is not None:
            from stabcheck.envelope.run import evaluate_envelope

            result.envelope = evaluate_envelope(name, condition, config, grading, envelope_options)
    return FileResult(name, aircraft, tuple(results))


@dataclass
class CheckedChunk:
    """One chunk, analysed and checked: its StackAnalysis, every rule's Verdicts, the configuration and grading."""

    start: int
    analysis: StackAnalysis
    verdicts: list
    config: Config
    grading: GradingStack


def _grading_stack(grading, n: int, config: Config) -> GradingStack:
    if isinstance(grading, GradingStack):
        return grading
    if grading is None or isinstance(grading, Grading):
        one = grading or Grading(required_level=config.required_level)
        return GradingStack(np.full(n, CLASSES.index(one.aircraft_class) if one.aircraft_class in CLASSES else -1),
                            np.full(n, CATEGORIES.index(one.category) if one.category in CATEGORIES else -1),
                            one.required_level)  # fmt: skip
    return GradingStack.of(list(grading))


def _take(grading: GradingStack, start: int, stop: int) -> GradingStack:
    return GradingStack(grading.aircraft_class[start:stop], grading.category[start:stop], grading.required_level)


def _check_chunk(stack: ConditionStack, config: Config, grading: GradingStack, start: int = 0,
                 keep_vectors: bool = True) -> CheckedChunk:  # fmt: skip
    """Analyse and check one chunk (in this process or a worker)."""
    analysis, _, verdicts = _analyse_and_evaluate(stack, config, grading, keep_vectors)
    return CheckedChunk(start, analysis, verdicts, config, grading)


def _analyse_and_evaluate(stack: ConditionStack, config: Config, grading: GradingStack, keep_vectors: bool):
    """(StackAnalysis, its RuleInputs, every rule's Verdicts) of one chunk."""
    with np.errstate(all="ignore"):
        analysis = analyse_stack(stack, keep_vectors=keep_vectors)
        inputs = analysis.rule_inputs()
        verdicts = evaluate_rules(inputs, config, grading)
    return analysis, inputs, verdicts


def _workers(jobs: int) -> int:
    return os.cpu_count() or 1 if jobs == 0 else max(int(jobs), 1)


def _ordered(function, tasks: Iterable[tuple], jobs: int) -> Iterator:
    """function(*task) for each task, in order; ``jobs`` > 1 runs them in that many processes, at most two
    tasks per process in flight (so the inputs waiting for a worker do not grow with N)."""
    workers = _workers(jobs)
    if workers == 1:
        for task in tasks:
            yield function(*task)
        return
    from collections import deque
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=workers) as pool:
        pending: deque = deque()
        for task in tasks:
            pending.append(pool.submit(function, *task))
            if len(pending) >= 2 * workers:
                yield pending.popleft().result()
        while pending:
            yield pending.popleft().result()


def check_chunks(stack: ConditionStack, config: Config, grading=None, chunk: int = CHUNK, jobs: int = 1,
                 keep_vectors: bool = True) -> Iterator[CheckedChunk]:  # fmt: skip
    """Every chunk of ``stack``, analysed and checked, in order."""
    grades = _grading_stack(grading, stack.n, config)
    tasks = ((stack.take(a, b), config, _take(grades, a, b), a, keep_vectors) for a, b in chunks(stack.n, chunk))
    yield from _ordered(_check_chunk, tasks, jobs)


def check_conditions(conditions, config: Config | None = None, grading=None, chunk: int = CHUNK,
                     jobs: int = 1) -> list[ConditionResult]:  # fmt: skip
    """Analyse and check model.FlightCondition objects as stacks; one ConditionResult view per condition, in
    order (``failure`` set on a row whose equations cannot be solved or overflow; it affects no other row)."""
    config = config or default_config()
    stack = ConditionStack.from_conditions(conditions)
    out = []
    for checked in check_chunks(stack, config, grading, chunk, jobs):
        for i in range(checked.analysis.n):
            out.append(ConditionResult(source=(checked, i), failure=checked.analysis.failure(i)))
    return out


CHARACTERISTICS = ("sigma", "natural_frequency", "damping_ratio", "period", "time_to_half", "time_to_double",
                   "time_constant")  # fmt: skip


@dataclass
class StackResult:
    """Arrays of N checked conditions (see the module docstring); ``failures`` row -> why it failed."""

    n: int
    failed: np.ndarray
    checks: dict
    modes: dict
    failures: dict = field(default_factory=dict)

    @property
    def passed(self) -> np.ndarray:
        """(N,) bool: the row was checked and no evaluated rule failed."""
        if not self.checks:
            return ~self.failed
        return ~self.failed & np.all(np.stack([c["passed"] != 0 for c in self.checks.values()]), axis=0)

    @classmethod
    def concatenate(cls, parts: list) -> StackResult:
        if len(parts) == 1:
            return parts[0]
        offsets = np.cumsum([0] + [p.n for p in parts])
        failures = {int(k + o): v for p, o in zip(parts, offsets, strict=False) for k, v in p.failures.items()}
        return cls(int(offsets[-1]), np.concatenate([p.failed for p in parts]),
                   {r: {k: np.concatenate([p.checks[r][k] for p in parts]) for k in parts[0].checks[r]}
                    for r in parts[0].checks},
                   {m: {k: np.concatenate([p.modes[m][k] for p in parts]) for k in parts[0].modes[m]}
                    for m in parts[0].modes}, failures)  # fmt: skip


def _arrays_of_chunk(stack: ConditionStack, config: Config, grading: GradingStack) -> StackResult:
    sa, inputs, verdicts = _analyse_and_evaluate(stack, config, grading, keep_vectors=False)
    checks = {v.rule_id: {"passed": v.passed, "value": v.value, "limit": v.limit, "margin": v.margin,
                          "level": v.level} for v in verdicts}  # fmt: skip
    modes = {}
    for name in ALL_MODE_NAMES:
        m = inputs.modes[name]
        modes[name] = {"found": m.found, **{k: m.chars[k] for k in CHARACTERISTICS}}
    failures = {i: sa.failure(i) for i in (*sa.errors, *sa.non_finite)}
    return StackResult(sa.n, sa.error, checks, modes, failures)


def evaluate_chunks(stacks: Iterable[ConditionStack], config: Config | None = None, grading=None,
                    jobs: int = 1) -> Iterator[StackResult]:  # fmt: skip
    """One StackResult per given stack (chunk), in order; ``grading``: a Grading (or None) for every row."""
    config = config or default_config()
    tasks = ((stack, config, _grading_stack(grading, stack.n, config)) for stack in stacks)
    yield from _ordered(_arrays_of_chunk, tasks, jobs)


def evaluate_stack(stack: ConditionStack, config: Config | None = None, grading=None, chunk: int = CHUNK,
                   jobs: int = 1) -> StackResult:  # fmt: skip
    """Arrays only (see the module docstring): every rule's verdicts and every mode's characteristics."""
    config = config or default_config()
    grades = _grading_stack(grading, stack.n, config)
    tasks = ((stack.take(a, b), config, _take(grades, a, b)) for a, b in chunks(stack.n, chunk))
    parts = list(_ordered(_arrays_of_chunk, tasks, jobs))
    if not parts:
        return StackResult(0, np.zeros(0, bool), {}, {})
    return StackResult.concatenate(parts)


def missing_inputs(aircraft: Aircraft, config: Config, aircraft_class=None, category=None) -> list[Problem]:
    """What the configured rules need and the file does not give: Class, Category (MIL-F-8785C rules), and
    n/α, which needs CLa or else the stability-axis Zw (SPEC section 8; every longitudinal block gives Zw)."""
    wanted = needs(config.rules)
    users = {item: ", ".join(r for r in config.rules if item in REGISTRY[r].needs) for item in wanted}
    problems = []
    if "class" in wanted and not (aircraft_class or aircraft.aircraft_class):
        problems.append(Problem(f"missing: profile {config.profile} needs the aircraft Class ({', '.join(CLASSES)}); "
                                "add `class:` at the top of the file or pass --class", ("class",)))  # fmt: skip
    for i, condition in enumerate(aircraft.conditions):
        where = ("conditions", i)
        if "category" in wanted and not (category or condition.category):
            problems.append(Problem(f"missing: profile {config.profile} needs the flight-phase Category "
                                    f"({', '.join(CATEGORIES)}); add `category:` to the condition or pass --category",
                                    where + ("category",), condition.line))  # fmt: skip
        if ("CLa" in wanted and condition.longitudinal is not None and condition.CLa is None
                and condition.longitudinal.get("Zw") is None):
            problems.append(Problem(f"missing: {users['CLa']} needs n/α, so the lift-curve slope CLa [1/rad]; "
                                    "add `CLa:` to the condition (or use a coefficients block), or disable the rule",
                                    where + ("CLa",), condition.line))  # fmt: skip
    return problems


def _overflow(path: str, condition, what: str) -> InputError:
    message = (f"condition {condition.name!r}: {what}; the numbers overflow in the analysis "
               "(check their magnitudes and the file's units)")  # fmt: skip
    return InputError(path, [Problem(message, (), condition.line, None)])


def check_paths(paths, profile: str = DEFAULT_PROFILE, config: Config | None = None,
                aircraft_class: str | None = None, category: str | None = None,
                envelope_options=None, jobs: int = 1) -> list[FileResult]:
    """Every file of ``paths`` (walked by io.walk.expand_paths with the configuration's excludes), checked."""
    walk = expand_paths(paths, config.exclude if config else ())
    return list(check_walk(walk, profile, config, aircraft_class, category, envelope_options, jobs).files)


def check_walk(walk: WalkResult, profile: str = DEFAULT_PROFILE, config: Config | None = None,
               aircraft_class: str | None = None, category: str | None = None, envelope_options=None,
               jobs: int = 1) -> Report:
    """Check every file of a walk, each under its own guard: an internal error in one file is kept in its
    FileResult (``crash``, exit 3 at the end) and the other files are still checked.

    All files are loaded first, so the run's size (grid points x samples, SPEC section 5) is checked before
    any work: over the limit, every file with a sweep or uncertainty is an error."""
    from stabcheck.envelope.options import over_limit, run_size

    loaded: list = []
    for entry in walk.entries:
        name = STDIN_NAME if entry.path == STDIN else entry.path
        if entry.error is not None:
            loaded.append((entry.path, InputError(name, [Problem(entry.error)])))
            continue
        try:
            loaded.append((entry.path, load_stdin() if entry.path == STDIN else load_file(entry.path)))
        except InputError as exc:
            loaded.append((entry.path, exc))
        except Exception as exc:
            loaded.append((entry.path, _crash(exc)))
    too_many = over_limit(run_size([a for _, a in loaded if isinstance(a, Aircraft)]))
    progress = getattr(envelope_options, "progress", None)
    if progress is not None and not too_many:
        progress.start(run_size([a for _, a in loaded if isinstance(a, Aircraft)]))
    results = []
    try:
        for path, item in loaded:
            name = STDIN_NAME if path == STDIN else path
            if isinstance(item, InputError):
                results.append(FileResult(name, error=item))
            elif isinstance(item, str):
                results.append(FileResult(name, crash=item))
            elif too_many and any(c.envelope is not None for c in item.conditions):
                results.append(FileResult(name, error=InputError(name, [Problem(too_many)])))
            else:
                try:
                    results.append(check_file(path, profile, config, aircraft_class, category, envelope_options,
                                              item, jobs))  # fmt: skip
                except Exception as exc:
                    results.append(FileResult(name, crash=_crash(exc)))
    finally:
        if progress is not None and not too_many:
            progress.stop()
    return Report(tuple(results), (config.profile if config else profile), walk.skipped, walk.excluded)


def _crash(exc: Exception) -> str:
    """One line for an internal error met while checking a file."""
    return f"internal error: {type(exc).__name__}: {' '.join(str(exc).split())[:300]}"


@dataclass(frozen=True)
class Report:
    """What a run found: every file's result, under ``profile``.

    ``passed``: every file was checked and every evaluated check passed; ``exit_code`` is
    the command's (SPEC section 4.1); ``to_json()`` is the document of ``--format json``.
    """

    files: tuple
    profile: str = DEFAULT_PROFILE
    skipped: tuple = ()
    excluded: tuple = ()

    @property
    def passed(self) -> bool:
        return all(r.passed for r in self.files) and self.evaluated > 0

    @property
    def evaluated(self) -> int:
        """How many checks were evaluated in the whole run."""
        return sum(r.evaluated for r in self.files)

    @property
    def exit_code(self) -> int:
        return exit_code(self.files)

    def to_json(self) -> str:
        from stabcheck.report import RenderOptions, render

        return render("json", self.files, RenderOptions(profile=self.profile))

    def to_dict(self) -> dict:
        """The JSON document as plain dicts and lists."""
        from stabcheck.report.json_report import json_report

        return json_report(self.files, self.profile)


def exit_code(results) -> int:
    """The exit-code contract (SPEC section 4.1), decided here only: 3 when checking a file met an
    internal error; else 2 when any file could not be checked, or when no check at all was evaluated
    (nothing was judged, so nothing may pass); else 1 when any check failed; else 0."""
    if any(r.crash is not None for r in results):
        return 3
    if any(r.error is not None for r in results) or not any(r.evaluated for r in results):
        return 2
    if any(not r.passed for r in results):
        return 1
    return 0
