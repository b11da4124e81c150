"""Files in, findings out: load each file, analyse its conditions as a stack, run the rules on arrays.

One bad file never stops the others: its InputError (or an internal error met while checking it) is
kept in its FileResult.

The conditions of a file are checked by batch.py (stacks cut into chunks, ``jobs`` processes or a Dask cluster); its
batch API (``check_conditions``, ``check_chunks``, ``evaluate_stack``, ``evaluate_chunks``,
``ConditionResult``, ``StackResult``, ``CheckedChunk``, ``CHARACTERISTICS``) is importable from here too.
"""

from __future__ import annotations

from dataclasses import dataclass

from stabcheck.batch import (
    CHARACTERISTICS,
    CheckedChunk,
    ConditionResult,
    DaskPool,
    StackResult,
    check_chunks,
    check_conditions,
    evaluate_chunks,
    evaluate_stack,
)
from stabcheck.config import Config, default_config
from stabcheck.io.aircraft_file import STDIN_NAME, InputError, load_file, load_stdin
from stabcheck.io.problems import Problem
from stabcheck.io.walk import STDIN, WalkResult, expand_paths
from stabcheck.model import Aircraft
from stabcheck.physics.failure import Failure
from stabcheck.physics.stack import CHUNK
from stabcheck.rules import REGISTRY, Grading, needs
from stabcheck.vocabulary import CATEGORIES, CLASSES, DEFAULT_PROFILE

# Files -> results here; the batch API of batch.py as well (callers and tests use engine.check_conditions etc.).
__all__ = [
    "CHARACTERISTICS",
    "CheckedChunk",
    "ConditionResult",
    "FileResult",
    "Report",
    "StackResult",
    "check_chunks",
    "check_conditions",
    "check_file",
    "check_paths",
    "check_walk",
    "evaluate_chunks",
    "evaluate_stack",
    "exit_code",
    "missing_inputs",
]


@dataclass(frozen=True, slots=True)
class FileResult:
    """One file: its aircraft and checked conditions, or the InputError that kept it from being checked;
    ``config_files``: the configuration files it was judged under (none: the shipped defaults)."""

    path: str
    aircraft: Aircraft | None = None
    conditions: tuple = ()
    error: InputError | None = None
    crash: str | None = None
    config_files: tuple[str, ...] = ()

    @property
    def passed(self) -> bool:
        return self.error is None and self.crash is None and all(c.passed for c in self.conditions)

    @property
    def evaluated(self) -> int:
        """How many checks were evaluated (passed True or False)."""
        return sum(ch.passed is not None for c in self.conditions for ch in c.checks)

    @property
    def warnings(self) -> int:
        """How many warnings the report gives for the file's conditions (plausibility, signs, AVL's
        assumptions, a swept condition's held derivatives): what ``--strict`` fails on."""
        return sum(
            len(c.analysis.warnings) + bool(c.envelope is not None and c.envelope.warning) for c in self.conditions
        )


def check_file(
    path: str,
    profile: str = DEFAULT_PROFILE,
    config: Config | None = None,
    aircraft_class: str | None = None,
    category: str | None = None,
    envelope_options=None,
    aircraft: Aircraft | None = None,
    jobs: int | DaskPool = 1,
    chunk: int = CHUNK,
) -> FileResult:
    """Load, analyse and check one file. ``config`` (default: ``profile``'s shipped rules) says what runs;
    ``aircraft_class`` and ``category`` override the file's (command-line --class and --category);
    ``envelope_options`` (envelope.run.EnvelopeOptions) how swept and uncertain conditions are evaluated;
    ``aircraft`` the file already loaded; ``jobs`` processes share its chunks of ``chunk`` conditions and its
    envelopes' chunks (a batch.DaskPool: the workers of a Dask cluster, --dask)."""
    config = config or default_config(profile)
    name = STDIN_NAME if path == STDIN else path
    applied = config_files(config)
    if aircraft is None:
        try:
            aircraft = load_stdin() if path == STDIN else load_file(path)
        except InputError as exc:
            return FileResult(name, error=exc, config_files=applied)
    problems = missing_inputs(aircraft, config, aircraft_class, category)
    if problems:
        return FileResult(name, error=InputError(name, problems), config_files=applied)
    gradings = [
        Grading(aircraft_class or aircraft.aircraft_class, category or condition.category, config.required_level)
        for condition in aircraft.conditions
    ]
    results = check_conditions(aircraft.conditions, config, gradings, chunk=chunk, jobs=jobs)
    for condition, result in zip(aircraft.conditions, results, strict=True):
        if result.failure is not None:
            return FileResult(name, error=_not_analysed(name, condition, result.failure), config_files=applied)
    for condition, result, grading in zip(aircraft.conditions, results, gradings, strict=True):
        if condition.envelope is not None:
            from stabcheck.envelope.run import evaluate_envelope

            result.envelope = evaluate_envelope(name, condition, config, grading, envelope_options, jobs)
    return FileResult(name, aircraft, tuple(results), config_files=applied)


def missing_inputs(aircraft: Aircraft, config: Config, aircraft_class=None, category=None) -> list[Problem]:
    """What the configured rules need and the file does not give: Class, Category (MIL-F-8785C rules), and
    n/α, which needs CLa or else the stability-axis Zw (docs/file-format.md §8; every longitudinal block gives Zw)."""
    wanted = needs(config.rules)
    users = {item: ", ".join(r for r in config.rules if item in REGISTRY[r].needs) for item in wanted}
    problems = []
    if "class" in wanted and not (aircraft_class or aircraft.aircraft_class):
        problems.append(
            Problem(
                f"missing: profile {config.profile} needs the aircraft Class ({', '.join(CLASSES)}); "
                "add `class:` at the top of the file or pass --class",
                ("class",),
            )
        )
    for i, condition in enumerate(aircraft.conditions):
        where = ("conditions", i)
        if "category" in wanted and not (category or condition.category):
            problems.append(
                Problem(
                    f"missing: profile {config.profile} needs the flight-phase Category "
                    f"({', '.join(CATEGORIES)}); add `category:` to the condition or pass --category",
                    where + ("category",),
                    condition.line,
                )
            )
        if (
            "CLa" in wanted
            and condition.longitudinal is not None
            and condition.CLa is None
            and condition.longitudinal.get("Zw") is None
        ):
            problems.append(
                Problem(
                    f"missing: {users['CLa']} needs n/α, so the lift-curve slope CLa [1/rad]; "
                    "add `CLa:` to the condition (or use a coefficients block), or disable the rule",
                    where + ("CLa",),
                    condition.line,
                )
            )
    return problems


def config_files(config: Config | None) -> tuple[str, ...]:
    """The configuration files ``config`` was read from, for the reports (none: the shipped defaults)."""
    return () if config is None or config.path is None else (config.path,)


def _not_analysed(path: str, condition, failure: Failure) -> InputError:
    """The input error of a file condition whose analysis failed (physics.failure): what happened, and the hint."""
    message = f"condition {condition.name!r}: {failure}{failure.hint}"
    return InputError(path, [Problem(message, (), condition.line, None)])


def check_paths(
    paths,
    profile: str = DEFAULT_PROFILE,
    config: Config | None = None,
    aircraft_class: str | None = None,
    category: str | None = None,
    envelope_options=None,
    jobs: int | DaskPool = 1,
) -> list[FileResult]:
    """Every file of ``paths`` (walked by io.walk.expand_paths with the configuration's excludes), checked."""
    walk = expand_paths(paths, config.exclude if config else ())
    return list(check_walk(walk, profile, config, aircraft_class, category, envelope_options, jobs).files)


def check_walk(
    walk: WalkResult,
    profile: str = DEFAULT_PROFILE,
    config: Config | None = None,
    aircraft_class: str | None = None,
    category: str | None = None,
    envelope_options=None,
    jobs: int | DaskPool = 1,
    configs=None,
) -> Report:
    """Check every file of a walk, each under its own guard: an internal error in one file is kept in its
    FileResult (``crash``, exit 3 at the end) and the other files are still checked. ``configs``: the Config
    of each entry's path (config.Configurations), resolved before this is called; else ``config`` for all.

    All files are loaded first, so the run's size (grid points x samples, docs/envelopes.md §5) and its memory
    (envelope.options.memory_needed) are checked before any work: over the limit or beyond the memory available,
    every file with a sweep or uncertainty is an error; so is a file of more grid points than a report listing every
    one takes (envelope.options.over_listing), when ``envelope_options.listed``."""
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
    aircraft = [a for _, a in loaded if isinstance(a, Aircraft)]
    progress = getattr(envelope_options, "progress", None)
    swept = any(c.envelope is not None for a in aircraft for c in a.conditions)
    too_many = None
    if swept or progress is not None:  # a plain run imports no envelope code
        from stabcheck.envelope import options as sizes

        if swept:
            streamed = bool(getattr(envelope_options, "stream", False))
            too_many = sizes.over_limit(sizes.run_size(aircraft)) or sizes.over_memory(
                sizes.memory_needed(aircraft, streamed), sizes.memory_available()
            )
        if progress is not None and not too_many:
            progress.start(sizes.run_size(aircraft))
    results = []
    try:
        for path, item in loaded:
            name = STDIN_NAME if path == STDIN else path
            own = configs[path] if configs is not None and path in configs else config
            applied = config_files(own)
            if isinstance(item, InputError):
                results.append(FileResult(name, error=item, config_files=applied))
            elif isinstance(item, str):
                results.append(FileResult(name, crash=item, config_files=applied))
            elif too_many and any(c.envelope is not None for c in item.conditions):
                results.append(FileResult(name, error=InputError(name, [Problem(too_many)]), config_files=applied))
            elif swept and getattr(envelope_options, "listed", False) and sizes.over_listing(item):
                problem = Problem(sizes.over_listing(item) or "")
                results.append(FileResult(name, error=InputError(name, [problem]), config_files=applied))
            else:
                try:
                    results.append(
                        check_file(path, profile, own, aircraft_class, category, envelope_options, item, jobs)
                    )
                except Exception as exc:
                    results.append(FileResult(name, crash=_crash(exc), config_files=applied))
    finally:
        if progress is not None and not too_many and not getattr(envelope_options, "stream", False):
            progress.stop()  # streamed grid points are made as the report is written: the caller stops it then
    return Report(tuple(results), (config.profile if config else profile), walk.skipped, walk.excluded)


def _crash(exc: Exception) -> str:
    """One line for an internal error met while checking a file."""
    return f"internal error: {type(exc).__name__}: {' '.join(str(exc).split())[:300]}"


@dataclass(frozen=True, slots=True)
class Report:
    """What a run found: every file's result, under ``profile``.

    ``passed``: every file was checked and every evaluated check passed (with ``strict``, and no file
    has a warning); ``exit_code`` is the command's (docs/output.md §4.1); ``to_json()`` is the document of
    ``--format json``.
    """

    files: tuple
    profile: str = DEFAULT_PROFILE
    skipped: tuple = ()
    excluded: tuple = ()
    strict: bool = False

    @property
    def passed(self) -> bool:
        return self.exit_code == 0

    @property
    def evaluated(self) -> int:
        """How many checks were evaluated in the whole run."""
        return sum(r.evaluated for r in self.files)

    @property
    def exit_code(self) -> int:
        return exit_code(self.files, self.strict)

    def to_json(self) -> str:
        from stabcheck.report import RenderOptions, render

        return render("json", self.files, RenderOptions(profile=self.profile))

    def to_dict(self) -> dict:
        """The JSON document as plain dicts and lists."""
        from stabcheck.report.json_report import json_report

        return json_report(self.files, self.profile)


def exit_code(results, strict: bool = False) -> int:
    """The exit-code contract (docs/output.md §4.1), decided here only: 3 when checking a file met an
    internal error; else 2 when any file could not be checked, or when no check at all was evaluated
    (nothing was judged, so nothing may pass); else 1 when any check failed, or with ``strict`` (--strict)
    when any file has a warning; else 0."""
    if any(r.crash is not None for r in results):
        return 3
    if any(r.error is not None for r in results) or not any(r.evaluated for r in results):
        return 2
    if any(not r.passed for r in results) or (strict and any(r.warnings for r in results)):
        return 1
    return 0
