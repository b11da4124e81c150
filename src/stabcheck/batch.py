"""Conditions in, findings out, in chunks: analyse a stack of conditions and run the rules on its arrays.

The unit of work is a stack of conditions (physics.stack.ConditionStack), cut into chunks
(``chunk`` conditions, default physics.stack.CHUNK) so memory does not grow with N; ``jobs``
spreads the chunks over processes (1: in this process; 0: every core) or is a DaskPool (the workers of a
Dask cluster, --dask), results in order: ``ordered(function, tasks, executor)`` is the one dispatch of every
chunk function (here and in envelope.run), ``pool(jobs, count)`` the executor it is given.
engine.py (files in, FileResult out) checks each file's conditions here, and re-exports every name.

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
from collections.abc import Iterable, Iterator, Sized
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

from stabcheck.config import Config, default_config
from stabcheck.physics.analysis import ConditionAnalysis
from stabcheck.physics.failure import Failure
from stabcheck.physics.stack import CHUNK, ConditionStack, StackAnalysis, analyse_stack, chunks
from stabcheck.rules import Check, Grading, GradingStack, checks_of, evaluate_rules
from stabcheck.rules.inputs import RuleInputs
from stabcheck.vocabulary import ALL_MODE_NAMES, CATEGORIES, CLASSES, WORSE_THAN_3


class ConditionResult:
    """One flight condition, analysed and checked: ``analysis`` (modes, exact and asymptotic) and ``checks``.

    A view of one row of a checked chunk: ``analysis`` and ``checks`` (with their messages) are
    built from the arrays when first read. ``failure``: the physics.failure.Failure of a row that could not
    be analysed (its equations cannot be solved, or a number overflowed), else None. ``envelope``: the
    envelope.results.EnvelopeResult of a swept or uncertain condition (docs/envelopes.md §5), else None.
    """

    __slots__ = ("_analysis", "_checks", "_source", "envelope", "failure")

    def __init__(
        self,
        analysis: ConditionAnalysis | None = None,
        checks: tuple | None = None,
        envelope=None,
        *,
        source=None,
        failure: Failure | None = None,
    ):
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
            self._checks = tuple(checks_of(checked.verdicts, i, self.analysis, checked.config, checked.grading.row(i)))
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
        """Every check passed and, for a swept or uncertain condition, every grid point passed (docs/envelopes.md
        §5)."""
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
        return GradingStack(
            np.full(n, CLASSES.index(one.aircraft_class) if one.aircraft_class in CLASSES else -1),
            np.full(n, CATEGORIES.index(one.category) if one.category in CATEGORIES else -1),
            one.required_level,
        )
    return GradingStack.of(list(grading))


def _take(grading: GradingStack, start: int, stop: int) -> GradingStack:
    return GradingStack(grading.aircraft_class[start:stop], grading.category[start:stop], grading.required_level)


def _check_chunk(
    stack: ConditionStack, config: Config, grading: GradingStack, start: int = 0, keep_vectors: bool = True
) -> CheckedChunk:
    """Analyse and check one chunk (in this process or a worker)."""
    analysis, _, verdicts = _analyse_and_evaluate(stack, config, grading, keep_vectors)
    return CheckedChunk(start, analysis, verdicts, config, grading)


def _analyse_and_evaluate(stack: ConditionStack, config: Config, grading: GradingStack, keep_vectors: bool):
    """(StackAnalysis, its RuleInputs, every rule's Verdicts) of one chunk."""
    with np.errstate(all="ignore"):
        analysis = analyse_stack(stack, keep_vectors=keep_vectors)
        inputs = RuleInputs.from_stack(analysis)
        verdicts = evaluate_rules(inputs, config, grading)
    return analysis, inputs, verdicts


class WorkerError(RuntimeError):
    """A worker process could not start or died before its chunk was done (the run fails: exit 3)."""


def cpus_available() -> int:
    """The CPUs this process may run on: os.process_cpu_count() (Python 3.13+), else the scheduler's affinity
    mask where the system has one, else os.cpu_count(); at least 1."""
    count = getattr(os, "process_cpu_count", None)
    if count is not None:
        return count() or 1
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0)) or 1
    return os.cpu_count() or 1


def _workers(jobs: int, tasks: int | None = None) -> int:
    """Worker processes for ``jobs`` (0: every CPU available): at most the CPUs available and the tasks."""
    wanted = cpus_available() if jobs == 0 else max(int(jobs), 1)
    return max(min(wanted, cpus_available(), wanted if tasks is None else tasks), 1)


class LocalPool:
    """``workers`` processes of this machine (concurrent.futures.ProcessPoolExecutor) for ``--jobs N``."""

    def __init__(self, jobs: int, workers: int):
        from concurrent.futures import ProcessPoolExecutor

        self.jobs, self.window = jobs, 2 * workers
        try:
            self.executor = ProcessPoolExecutor(max_workers=workers)
        except OSError as exc:
            raise WorkerError(
                f"the worker processes of --jobs {jobs} could not start: {exc}; run with --jobs 1"
            ) from exc

    def submit(self, function, task: tuple):
        """executor.submit(function, *task); a worker that cannot be started (fork or spawn failed) is a
        WorkerError."""
        try:
            return self.executor.submit(function, *task)
        except OSError as exc:
            raise WorkerError(
                f"a worker process of --jobs {self.jobs} could not start: {exc}; run with --jobs 1"
            ) from exc

    def result(self, future):
        from concurrent.futures.process import BrokenProcessPool

        try:
            return future.result()
        except BrokenProcessPool as exc:
            raise WorkerError(
                f"a worker process of --jobs {self.jobs} died before its chunk was done (killed by a signal, or out "
                f"of memory): {exc}; run again with fewer jobs"
            ) from exc

    def close(self) -> None:
        self.executor.shutdown(cancel_futures=True)


DASK_CONNECT_SECONDS = 5  # how long --dask waits for its scheduler before the run fails (exit 2)
DASK_NO_WORKER_SECONDS = 60  # how long a chunk waits on a cluster without any worker before the run fails
DASK_INSTALL = "pip install 'stabcheck[dask]'"


class ClusterError(Exception):
    """--dask cannot be used: dask.distributed is not installed, or its scheduler cannot be reached (exit 2)."""


class DaskPool:
    """The workers of a Dask cluster (a dask.distributed.Client of the scheduler at ``address``) for ``--dask``.

    Its chunk functions and their tasks are the ones ``--jobs`` runs, pickled to the workers (which need the
    same stabcheck installed). A task whose worker dies is run again by the scheduler on another worker (the
    same chunk, the same seeded stream: the same result); a task that keeps killing its workers (the scheduler's
    ``allowed-failures``), a scheduler lost, or a cluster left without any worker for DASK_NO_WORKER_SECONDS
    is a WorkerError."""

    def __init__(self, client, address: str):
        self.client, self.address = client, address
        self.window = 2 * max(sum(client.nthreads().values()), 1)

    @classmethod
    def connect(cls, address: str, timeout: float | None = None) -> DaskPool:
        """The cluster whose scheduler is at ``address`` (e.g. tcp://10.0.0.5:8786); ClusterError when
        dask.distributed is not installed, ``address`` is not HOST:PORT (with or without a scheme such as tcp://)
        or the scheduler does not answer within ``timeout`` seconds (default DASK_CONNECT_SECONDS)."""
        try:
            from distributed import Client
            from distributed.comm import parse_address, parse_host_port
        except ImportError as exc:
            raise ClusterError(f"--dask needs dask.distributed: install it with {DASK_INSTALL}") from exc
        try:
            scheme, location = parse_address(address)
            host, _ = parse_host_port(location)
            if not host or scheme not in ("tcp", "tls", "ws", "wss", "ucx"):
                raise ValueError(f"{scheme}:// is not a scheme of a Dask scheduler" if host else "no host")
        except (ValueError, TypeError) as exc:
            raise ClusterError(
                f"--dask {address}: not the address of a Dask scheduler ({exc}); expected HOST:PORT or "
                "tcp://HOST:PORT, e.g. tcp://10.0.0.5:8786"
            ) from None
        try:
            client = Client(address, timeout=DASK_CONNECT_SECONDS if timeout is None else timeout, set_as_default=False)
        except (OSError, ValueError, TypeError) as exc:
            reason = " ".join(str(exc).split())[:300] or type(exc).__name__
            raise ClusterError(
                f"--dask {address}: cannot reach the Dask scheduler: {reason}; start one with dask scheduler "
                "(and its workers with dask worker ADDRESS)"
            ) from None
        return cls(client, address)

    def submit(self, function, task: tuple):
        return self.client.submit(function, *task, pure=False)

    def result(self, future):
        from concurrent.futures import CancelledError

        from distributed.comm.core import CommClosedError
        from distributed.scheduler import KilledWorker

        waited = 0.0
        while True:
            try:
                return future.result(timeout=5)
            except TimeoutError:
                waited = waited + 5 if not self._workers() else 0.0
                if waited >= DASK_NO_WORKER_SECONDS:
                    raise WorkerError(
                        f"the Dask cluster at {self.address} has had no worker for {DASK_NO_WORKER_SECONDS} s; "
                        "start workers (dask worker ADDRESS) and run again"
                    ) from None
            except KilledWorker as exc:
                raise WorkerError(
                    f"a worker of the Dask cluster at {self.address} died before its chunk was done, on every worker "
                    f"the chunk was given to (killed by a signal, or out of memory): {exc}"
                ) from exc
            except (CancelledError, CommClosedError) as exc:
                raise WorkerError(
                    f"the Dask cluster at {self.address} lost a chunk before it was done (the scheduler was lost, "
                    f"or the chunk was cancelled): {type(exc).__name__}: {exc}"
                ) from exc

    def _workers(self) -> int:
        try:
            return len(self.client.nthreads())
        except Exception:  # a client that lost its scheduler cannot say: as a cluster without workers
            return 0

    def close(self) -> None:
        self.client.close()


Pool = LocalPool | DaskPool


@contextmanager
def pool(jobs, count: int | None = None) -> Iterator[Pool | None]:
    """Where ``count`` tasks run: None (in this process) for ``jobs`` 1 or a single task, a LocalPool of
    _workers(jobs, count) processes (closed at the end), or ``jobs`` itself when it is a DaskPool (the
    caller's cluster, left open)."""
    if isinstance(jobs, DaskPool):
        yield jobs
        return
    workers = _workers(jobs, count)
    if workers == 1:
        yield None
        return
    local = LocalPool(jobs, workers)
    try:
        yield local
    finally:
        local.close()


def ordered(function, tasks: Iterable[tuple], executor: Pool | None) -> Iterator:
    """function(*task) for each task, in order: in this process when ``executor`` is None, else submitted to it
    (a LocalPool or a DaskPool: the same chunk function and tasks either way) with at most its ``window`` tasks
    in flight (so the inputs waiting for a worker do not grow with N), results yielded in order as they arrive.
    A worker that cannot start or dies raises WorkerError."""
    if executor is None:
        for task in tasks:
            yield function(*task)
        return
    from collections import deque

    pending: deque = deque()
    for task in tasks:
        pending.append(executor.submit(function, task))
        if len(pending) >= executor.window:
            yield executor.result(pending.popleft())
    while pending:
        yield executor.result(pending.popleft())


def _ordered(function, tasks: Iterable[tuple], jobs, count: int | None = None) -> Iterator:
    """ordered() in a pool(jobs, count): ``jobs`` > 1 runs the tasks in up to that many processes (at most the
    CPUs available and the ``count`` of tasks); a DaskPool sends them to its cluster."""
    with pool(jobs, count) as executor:
        yield from ordered(function, tasks, executor)


def check_chunks(
    stack: ConditionStack,
    config: Config,
    grading=None,
    chunk: int = CHUNK,
    jobs: int | DaskPool = 1,
    keep_vectors: bool = True,
) -> Iterator[CheckedChunk]:
    """Every chunk of ``stack``, analysed and checked, in order."""
    grades = _grading_stack(grading, stack.n, config)
    bounds = list(chunks(stack.n, chunk))
    tasks = ((stack.take(a, b), config, _take(grades, a, b), a, keep_vectors) for a, b in bounds)
    yield from _ordered(_check_chunk, tasks, jobs, len(bounds))


def check_conditions(
    conditions, config: Config | None = None, grading=None, chunk: int = CHUNK, jobs: int | DaskPool = 1
) -> list[ConditionResult]:
    """Analyse and check model.FlightCondition objects as stacks; one ConditionResult view per condition, in
    order (``failure`` set on a row whose equations cannot be solved or overflow; it affects no other row)."""
    config = config or default_config()
    stack = ConditionStack.from_conditions(conditions)
    out = []
    for checked in check_chunks(stack, config, grading, chunk, jobs):
        for i in range(checked.analysis.n):
            out.append(ConditionResult(source=(checked, i), failure=checked.analysis.failure(i)))
    return out


CHARACTERISTICS = (
    "sigma",
    "natural_frequency",
    "damping_ratio",
    "period",
    "time_to_half",
    "time_to_double",
    "time_constant",
)


@dataclass
class StackResult:
    """Arrays of N checked conditions (see the module docstring); ``failures`` row -> its physics.failure.Failure."""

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
        return cls(
            int(offsets[-1]),
            np.concatenate([p.failed for p in parts]),
            {
                r: {k: np.concatenate([p.checks[r][k] for p in parts]) for k in parts[0].checks[r]}
                for r in parts[0].checks
            },
            {m: {k: np.concatenate([p.modes[m][k] for p in parts]) for k in parts[0].modes[m]} for m in parts[0].modes},
            failures,
        )


def _arrays_of_chunk(stack: ConditionStack, config: Config, grading: GradingStack) -> StackResult:
    sa, inputs, verdicts = _analyse_and_evaluate(stack, config, grading, keep_vectors=False)
    checks = {
        v.rule_id: {"passed": v.passed, "value": v.value, "limit": v.limit, "margin": v.margin, "level": v.level}
        for v in verdicts
    }
    modes = {}
    for name in ALL_MODE_NAMES:
        m = inputs.modes[name]
        modes[name] = {"found": m.found, **{k: m.chars[k] for k in CHARACTERISTICS}}
    failures = {i: sa.failure(i) for i in (*sa.errors, *sa.non_finite)}
    return StackResult(sa.n, sa.error, checks, modes, failures)


def evaluate_chunks(
    stacks: Iterable[ConditionStack], config: Config | None = None, grading=None, jobs: int | DaskPool = 1
) -> Iterator[StackResult]:
    """One StackResult per given stack (chunk), in order; ``grading``: a Grading (or None) for every row."""
    config = config or default_config()
    count = len(stacks) if isinstance(stacks, Sized) else None
    tasks = ((stack, config, _grading_stack(grading, stack.n, config)) for stack in stacks)
    yield from _ordered(_arrays_of_chunk, tasks, jobs, count)


def evaluate_stack(
    stack: ConditionStack, config: Config | None = None, grading=None, chunk: int = CHUNK, jobs: int | DaskPool = 1
) -> StackResult:
    """Arrays only (see the module docstring): every rule's verdicts and every mode's characteristics."""
    config = config or default_config()
    grades = _grading_stack(grading, stack.n, config)
    bounds = list(chunks(stack.n, chunk))
    tasks = ((stack.take(a, b), config, _take(grades, a, b)) for a, b in bounds)
    parts = list(_ordered(_arrays_of_chunk, tasks, jobs, len(bounds)))
    if not parts:
        return StackResult(0, np.zeros(0, bool), {}, {})
    return StackResult.concatenate(parts)
