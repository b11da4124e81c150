"""Evaluate a swept or uncertain condition (docs/envelopes.md §5): every grid point, Monte Carlo, worst case.

The points are built as one stack from arrays (envelope.points.build_points: no mapping, loader run or
FlightCondition per point; a point that is not valid keeps the loader's problem text). Grid points are
checked with batch.check_chunks and kept as arrays (envelope.columns.GridColumns: a point's record, its
modes and checks with their messages, is built when a report reads it); Monte Carlo samples and the
worst-case search go through engine.evaluate_stack, arrays only: a pass count, an evaluated count and a
margin per rule, no Python object per sample. A condition whose numbers come from AVL files is built the
same way (its AVL files were read once, by the loader).

Grid points are made a part at a time by the generator grid_parts, in grid order; envelope.results.Points counts
each part in the envelope's Summary as it passes and either keeps every part or (EnvelopeOptions.stream) hands each
to the report once, as it is made, so a streamed run holds one part at a time whatever the grid's size.

Work is chunked: grid points CHUNK at a time; at each grid point the samples CHUNK at a time, keeping
only counts (passes and evaluations per rule, all-pass, redraws) and the KEEP worst samples per rule,
so memory does not grow with the number of samples. The chunks are tasks of two chunk functions,
_grid_chunk (a sweep's grid points) and _sample_chunk (a grid point's samples, their own seeded stream),
dispatched by batch.ordered to this process, --jobs processes or a Dask cluster (--dask) and reduced here
in order, so the results do not depend on which ran them. The worst samples seed the worst-case search
(envelope.search.worst_case) of each rule with --worst-case; the searches of every rule at every grid point
of a chunk run together in this process (envelope.search.worst_cases), each stacked evaluation holding the
points of all of them (up to envelope.search.THREADS searches at once).
"""

from __future__ import annotations

import dataclasses
import math
import time

import numpy as np

from stabcheck import batch
from stabcheck.envelope.columns import GridColumns
from stabcheck.envelope.grid import apply_point, grid_chunk
from stabcheck.envelope.options import (  # noqa: F401 (the run's options, importable from here too)
    DEFAULT_MIN_PROBABILITY,
    EnvelopeOptions,
    Progress,
    conditions_of,
    over_limit,
    run_size,
    seconds_left,
)
from stabcheck.envelope.points import build_points
from stabcheck.envelope.results import (
    ALL_RULES,
    EnvelopeResult,
    PointList,
    PointResult,
    Points,
    Probability,
    Worst,
)
from stabcheck.envelope.sampling import draw_chunk
from stabcheck.envelope.search import evaluations_before_polish, search_bounds, worst_cases
from stabcheck.io.envelope_paths import Context, nominal_values
from stabcheck.rules import safety

CHUNK = 2048  # conditions per batch
KEEP = 20  # worst samples kept per rule and grid point (the search's seeds)
PENALTY = 1.0e6  # the margin the search sees for a failure without a margin (a mode not identified, a bad point)
SEARCH_ITERATIONS = 30  # differential-evolution generations
SEARCH_POPULATION = 10  # members per parameter


def evaluate_envelope(filename: str, condition, config, grading, options: EnvelopeOptions | None = None, jobs=1):
    """Every grid point of ``condition`` (a FlightCondition with ``envelope``), with its Monte Carlo and worst
    case when the condition is uncertain: an EnvelopeResult. ``jobs``: the processes (batch.pool: 1 this one,
    0 every core) or the batch.DaskPool that run the chunks: the grid's chunks of a sweep, the samples' chunks
    of each grid point's Monte Carlo; the results are the same whichever runs them. With ``options.stream`` its
    points are computed only as a report reads them, part by part, and not kept (envelope.results.Points); else
    all now, and kept."""
    options = options or EnvelopeOptions()
    source = condition.envelope
    sweep, uncertainty = source.envelope.sweep, source.envelope.uncertainty
    size = sweep.size if sweep else 1
    parts = grid_parts(condition, config, grading, options, jobs)
    parameters = uncertainty.names if uncertainty else ()
    return EnvelopeResult(
        tuple((a.path, a.values) for a in sweep.axes) if sweep else (),
        parameters,
        uncertainty.samples if uncertainty else 0,
        uncertainty.seed if uncertainty else 0,
        Points(stream=parts, count=size, keep=not options.stream),
        source.warning,
        options.min_probability,
        options.worst_case,
        _off_grid(source, sweep),
    )


def grid_parts(condition, config, grading, options: EnvelopeOptions, jobs=1):
    """The grid points of ``condition`` in grid order, CHUNK at a time, each chunk computed when it is asked for:
    an envelope.columns.GridColumns without uncertainty, else an envelope.results.PointList of the points with
    their Monte Carlo (and worst case); the chunks run where ``jobs`` says (evaluate_envelope)."""
    source = condition.envelope
    sweep, uncertainty = source.envelope.sweep, source.envelope.uncertainty
    swept = sweep.names if sweep else ()
    size = sweep.size if sweep else 1
    tasks = -(-size // CHUNK) if uncertainty is None else size * -(-uncertainty.samples // CHUNK)
    clock = _SearchClock()
    quiet = dataclasses.replace(options, progress=None)  # what a chunk function is given (the progress stays here)
    with batch.pool(jobs, tasks) as executor:
        if uncertainty is None:
            grid = ((condition, swept, start, CHUNK, config, grading, quiet) for start in range(0, size, CHUNK))
            for columns in batch.ordered(_grid_chunk, grid, executor):
                _advance(options.progress, len(columns))
                yield columns
        else:
            for start in range(0, size, CHUNK):
                rows = grid_chunk(sweep, start, CHUNK) if sweep else np.zeros((1, 0))
                left = size - start  # grid points left, this chunk's included
                yield _uncertain_chunk(condition, swept, rows, config, grading, options, executor, clock, left)


def _uncertain_chunk(condition, swept, rows, config, grading, options, executor, clock, left: int) -> PointList:
    """The grid points ``rows`` (checked in this process) and each one's Monte Carlo, whose chunks of samples
    run in ``executor`` (batch.ordered over _sample_chunk, every point's in one stream), then the searches of all
    of them together (_searched); ``left``: the grid points left in the run, these included (the search's
    estimated time left)."""
    columns = _grid_columns(condition, swept, rows, config, grading, dataclasses.replace(options, progress=None))
    _advance(options.progress, len(rows))
    points = [columns.point(i) for i in range(len(rows))]
    plans = [
        None if point.problem is not None else _plan(condition, row, point)
        for row, point in zip(rows, points, strict=True)
    ]
    samples = batch.ordered(_sample_chunk, _sample_tasks(condition, plans, config, grading), executor)
    records, seeds = [], {}
    for i, (point, plan) in enumerate(zip(points, plans, strict=True)):
        record = point
        if plan is not None:
            record, seeds[i] = _uncertain(condition, plan, point, samples, options)
        records.append(record)
    if options.worst_case:
        records = _searched(condition, records, seeds, config, grading, options, clock, left - len(rows))
    columns.release()
    return PointList(records)


def _advance(progress, count: int) -> None:
    if progress is not None:
        progress.advance(count)


def _off_grid(source, sweep) -> dict | None:
    """The written values of the swept paths when they are not a grid point (each axis's nearest value within a
    relative 1e-12), else None; a path without a written value is off the grid."""
    if sweep is None:
        return None
    written = nominal_values(source.mapping, sweep.names, Context(source.units, source.mass, source.reference))
    for axis in sweep.axes:
        value = written[axis.path]
        if value is None or not any(math.isclose(value, v, rel_tol=1e-12) for v in axis.values):
            return written
    return None


@dataclasses.dataclass
class _SearchClock:
    """The worst-case search's estimated time left, told to the progress bar after every stacked evaluation: the
    evaluations left in the searches' budget (seeds, initial population and every generation, SEARCH_ITERATIONS;
    not the polish, nor a search's earlier convergence) x the time an evaluation has taken so far in this
    condition's searches (options.seconds_left), the grid points after these at the same budget a point."""

    seconds: float = 0.0  # the condition's searches before these: their time and evaluations
    evaluations: int = 0
    budget: list = dataclasses.field(default_factory=list)  # per search of these: its evaluations budgeted, used
    used: list = dataclasses.field(default_factory=list)
    seen: set = dataclasses.field(default_factory=set)
    points: int = 0
    began: float = 0.0

    def begin(self, budget: list, points: int) -> None:
        self.budget, self.used, self.seen, self.points = budget, [0] * len(budget), set(), points
        self.began = time.perf_counter()

    def tell(self, progress, requests, points_after: int) -> None:
        """After a stacked evaluation of ``requests`` [(search, points)]: a search not among them has ended."""
        for n, x in requests:
            self.used[n] += len(x)
        asked = {n for n, _ in requests}
        self.seen |= asked
        left = sum(max(self.budget[n] - self.used[n], 0) for n in asked)
        left += sum(b for n, b in enumerate(self.budget) if n not in self.seen)
        self._tell(progress, time.perf_counter() - self.began, sum(self.used), left, points_after)

    def end(self, progress, points_after: int) -> None:
        self.seconds += time.perf_counter() - self.began
        self.evaluations += sum(self.used)
        self._tell(progress, 0.0, 0, 0, points_after)

    def _tell(self, progress, seconds: float, evaluations: int, left: int, points_after: int) -> None:
        remaining = getattr(progress, "remaining", None)
        done = self.evaluations + evaluations
        if remaining is None or done == 0:
            return
        left += round(points_after * sum(self.budget) / max(self.points, 1))  # the points after: budgeted as these
        remaining(seconds_left(left, (self.seconds + seconds) / done, 1))  # every evaluation left, as of one point


def _grid_chunk(condition, names, start: int, count: int, config, grading, options: EnvelopeOptions):
    """The ``count`` grid points from ``start`` (fewer at the end): the chunk function of a sweep, in this process
    or a worker (batch.ordered; ``options`` without its progress, which the caller tells)."""
    rows = grid_chunk(condition.envelope.envelope.sweep, start, count)
    return _grid_columns(condition, names, rows, config, grading, options)


def _grid_columns(condition, names, rows, config, grading, options: EnvelopeOptions) -> GridColumns:
    """The grid points ``rows`` (at the paths ``names``) as envelope.columns.GridColumns: built as one stack
    (envelope.points) and checked by batch.check_chunks in one chunk."""
    built = build_points(condition, names, rows)
    index = np.flatnonzero(built.valid)
    checked = None
    if len(index):
        (checked,) = batch.check_chunks(built.stack, config, grading, chunk=len(index))
    return GridColumns(condition.name, names, rows, built.problems, checked, index, options.min_probability)


def _stack_arrays(condition, names, rows, config, grading, rules, progress):
    """(bad (R,), passed (R, len(rules)) int8, margin (R, len(rules)), all_pass (R,)) of the rows, through
    envelope.points and engine.evaluate_stack (arrays only). ``bad``: the row is not a valid condition or its
    analysis failed; ``all_pass``: no rule failed."""
    built = build_points(condition, names, rows)
    r = len(rows)
    bad = ~built.valid
    passed = np.full((r, len(rules)), -1, np.int8)
    margin = np.full((r, len(rules)), np.nan)
    all_pass = np.zeros(r, bool)
    index = np.flatnonzero(built.valid)
    if len(index):
        result = batch.evaluate_stack(built.stack, config, grading)
        bad[index] |= result.failed
        for rule, j in rules.items():
            passed[index, j] = result.checks[rule]["passed"]
            margin[index, j] = result.checks[rule]["margin"]
        every = [c["passed"] != 0 for c in result.checks.values()]
        all_pass[index] = np.all(np.stack(every), axis=0) if every else True
    all_pass &= ~bad
    _advance(progress, r)
    return bad, passed, margin, all_pass


def _margin_arrays(bad, passed, margin) -> np.ndarray:
    """_margins from arrays: -PENALTY for a bad row; per rule the margin where finite, -PENALTY for a failure
    without one, +inf for a rule not evaluated or a pass without a margin."""
    out = np.where(np.isfinite(margin), margin, np.where(passed == 0, -PENALTY, np.inf))
    out[passed == -1] = np.inf
    out[bad] = -PENALTY
    return out


@dataclasses.dataclass(frozen=True)
class _Plan:
    """The Monte Carlo of one grid point: ``row`` its swept values, ``names`` the swept then the uncertain paths,
    ``nominal`` the uncertain parameters' values there, ``rules`` rule -> its column in the point's checks,
    ``counted`` the same with the safety check (counted at every sample, also when the point does not report it)."""

    row: np.ndarray
    names: tuple
    nominal: dict
    rules: dict
    counted: dict


def _plan(condition, row, point: PointResult) -> _Plan:
    source = condition.envelope
    sweep, spec = source.envelope.sweep, source.envelope.uncertainty
    swept = sweep.names if sweep else ()
    at_point = apply_point(source.mapping, swept, row)
    nominal = nominal_values(at_point, spec.names, Context(source.units, source.mass, source.reference))
    rules = {c.rule: j for j, c in enumerate(point.checks)}
    counted = {**rules, safety.RULE.id: rules.get(safety.RULE.id, len(rules))}
    return _Plan(row, (*swept, *spec.names), nominal, rules, counted)


def _sample_tasks(condition, plans, config, grading):
    """The Monte Carlo chunks of every grid point with a plan, in order: the tasks of _sample_chunk."""
    samples = condition.envelope.envelope.uncertainty.samples
    for plan in plans:
        if plan is not None:
            for start in range(0, samples, CHUNK):
                yield (condition, plan, start, min(CHUNK, samples - start), config, grading)


@dataclasses.dataclass(frozen=True)
class _Samples:
    """What one chunk of samples adds to its grid point's Monte Carlo: ``count`` samples, ``redraws``, the least
    and greatest value drawn per parameter, per counted rule ``evaluated`` and ``passes``, ``all_pass``, and the
    chunk's KEEP worst samples per rule (``keep_m`` their margins, ``keep_x`` their values, in sample order)."""

    count: int
    redraws: int
    least: np.ndarray
    greatest: np.ndarray
    evaluated: np.ndarray
    passes: np.ndarray
    all_pass: int
    keep_m: np.ndarray
    keep_x: np.ndarray


def _sample_chunk(condition, plan: _Plan, start: int, count: int, config, grading) -> _Samples:
    """Samples ``start`` to ``start + count`` of a grid point's Monte Carlo (their own seeded stream,
    envelope.sampling.draw_chunk), evaluated as arrays: the chunk function of a Monte Carlo, in this process or
    a worker (batch.ordered)."""
    spec = condition.envelope.envelope.uncertainty
    drawn, redraws = draw_chunk(spec, plan.nominal, spec.seed, start, count)
    x = np.column_stack([drawn[n] for n in spec.names])
    rows = np.column_stack([np.broadcast_to(plan.row, (len(x), len(plan.row))), x])
    bad, passed, margin, ok = _stack_arrays(condition, plan.names, rows, config, grading, plan.counted, None)
    good = ~bad[:, None]
    margins = _margin_arrays(bad, passed, margin)
    keep = np.unique(np.argsort(margins, axis=0, kind="stable")[:KEEP].ravel())
    return _Samples(
        len(x),
        redraws,
        x.min(axis=0, initial=np.inf),
        x.max(axis=0, initial=-np.inf),
        int(bad.sum()) + np.count_nonzero(good & (passed != -1), axis=0),
        np.count_nonzero(good & (passed == 1), axis=0),
        int(ok.sum()),
        margins[keep],
        x[keep],
    )


def _uncertain(condition, plan: _Plan, point: PointResult, samples, options) -> tuple[PointResult, _Seeds | None]:
    """Monte Carlo at one grid point: its chunks' _Samples, taken in order from ``samples`` (batch.ordered over
    _sample_chunk), reduced to counts and the KEEP worst samples per rule: the point with its P(pass), and with
    --worst-case what its search starts from (_searched runs the searches of many points)."""
    spec = condition.envelope.envelope.uncertainty
    counted, rules = plan.counted, plan.rules
    passes, evaluated = np.zeros(len(counted), np.int64), np.zeros(len(counted), np.int64)
    all_pass = redrawn = 0
    keep_m, keep_x = np.empty((0, len(counted))), np.empty((0, len(spec.names)))
    least, greatest = np.full(len(spec.names), np.inf), np.full(len(spec.names), -np.inf)  # the values drawn
    for _ in range(0, spec.samples, CHUNK):
        part = next(samples)
        least, greatest = np.minimum(least, part.least), np.maximum(greatest, part.greatest)
        redrawn += part.redraws
        evaluated += part.evaluated
        passes += part.passes
        all_pass += part.all_pass
        # the KEEP worst per rule of (the kept, the chunk's KEEP worst) are those of (the kept, the whole chunk)
        keep_m, keep_x = np.vstack([keep_m, part.keep_m]), np.vstack([keep_x, part.keep_x])
        keep = np.unique(np.argsort(keep_m, axis=0, kind="stable")[:KEEP].ravel())
        keep_m, keep_x = keep_m[keep], keep_x[keep]
        _advance(options.progress, part.count)
    probability = {
        rule: Probability(int(passes[j]), int(evaluated[j]))
        for rule, j in counted.items()
        if rule in rules or passes[j] < evaluated[j]  # the safety check where some sample fails it
    }
    probability[ALL_RULES] = Probability(int(all_pass), spec.samples)
    seeds = None
    if options.worst_case:
        drawn_range = {n: (lo, hi) for n, lo, hi in zip(spec.names, least, greatest, strict=True) if lo <= hi}
        seeds = _Seeds(plan.row, plan.nominal, rules, keep_m, keep_x, drawn_range)
    record = PointResult(
        point.name,
        point.values,
        point.modes,
        point.checks,
        point.level,
        None,
        probability,
        redrawn,
        {},
        options.min_probability,
    )
    return record, seeds


@dataclasses.dataclass(frozen=True)
class _Seeds:
    """What the worst-case search of a grid point starts from: the grid point's ``row`` and the ``nominal`` values
    of the uncertain parameters there, the columns of ``rules``, the KEEP worst samples per rule (``keep_x``
    with their margins ``keep_m``, a column per counted rule) and the least and greatest value drawn per
    parameter (``drawn_range``)."""

    row: np.ndarray
    nominal: dict
    rules: dict
    keep_m: np.ndarray
    keep_x: np.ndarray
    drawn_range: dict


def _searched(condition, records: list, seeds: dict, config, grading, options, clock, points_after: int) -> list:
    """``records`` with the worst case of every rule with a margin at every grid point ``seeds`` {index: _Seeds}
    names: the searches (differential evolution seeded with the worst samples, envelope.search.worst_case) run
    together (envelope.search.worst_cases), every generation of all of them one stack through _stack_arrays. The
    box covers every sample (``drawn_range``); the least sampled margin is that of every sample (``keep_m``
    keeps each rule's least); each worst case carries its check's message there. ``points_after``: grid points
    of the condition after these (for the estimated time left)."""
    source = condition.envelope
    sweep, spec = source.envelope.sweep, source.envelope.uncertainty
    names = (*(sweep.names if sweep else ()), *spec.names)
    searches, owners = [], []  # worst_case's arguments, and whose they are: (grid point, rule)
    for i, seed in seeds.items():
        bounds = search_bounds(spec, seed.nominal, seed.drawn_range)
        for rule, j in seed.rules.items():
            check = records[i].checks[j]
            if check.passed is None or (check.margin is None and check.passed):
                continue  # not evaluated, or a rule without a margin (docs/rules.md §6): nothing to minimise
            order = np.argsort(seed.keep_m[:, j], kind="stable")[:KEEP]
            init = seed.keep_x[order][np.isfinite(seed.keep_m[order, j])]
            least = float(np.min(seed.keep_m[:, j])) if len(seed.keep_m) else math.inf
            searches.append(
                {
                    "bounds": bounds,
                    "init": init if len(init) else None,
                    "seed": spec.seed,
                    "maxiter": SEARCH_ITERATIONS,
                    "popsize": SEARCH_POPULATION,
                    "sampled_margin": least if math.isfinite(least) else None,
                }
            )
            owners.append((i, rule))
    columns = {rule: n for n, rule in enumerate(dict.fromkeys(rule for _, rule in owners))}
    import scipy.optimize  # the search's lazy imports, done before its clock starts
    import scipy.stats  # noqa: F401

    budget = evaluations_before_polish(len(spec.names), SEARCH_POPULATION, SEARCH_ITERATIONS)
    clock.begin([budget] * len(searches), len(seeds))

    def margins(requests: list[tuple[int, np.ndarray]]) -> list[np.ndarray]:
        """The margins of every request (search, points (P, k)) in one stack: each search's rule at its grid
        point, PENALTY where it is not finite (a failure without a margin is -PENALTY: _margin_arrays)."""
        rows = np.vstack([np.column_stack([np.tile(seeds[owners[n][0]].row, (len(x), 1)), x]) for n, x in requests])
        found = _margin_arrays(*_stack_arrays(condition, names, rows, config, grading, columns, options.progress)[:3])
        out, at = [], 0
        for n, x in requests:
            values = found[at : at + len(x), columns[owners[n][1]]]
            out.append(np.where(np.isfinite(values), values, PENALTY))
            at += len(x)
        clock.tell(options.progress, requests, points_after)
        return out

    results = worst_cases(margins, searches)
    clock.end(options.progress, points_after)
    worst: dict = {i: {} for i in seeds}
    for (i, rule), found in zip(owners, results, strict=True):
        check = records[i].checks[seeds[i].rules[rule]]
        sampled = found.sampled_margin
        worst[i][rule] = Worst(
            None if found.margin <= -PENALTY / 2 else found.margin,
            check.margin_unit,
            {n: float(v) for n, v in zip(spec.names, found.x, strict=True)},
            found.failed,
            found.found_by,
            None if sampled is None or sampled <= -PENALTY / 2 else sampled,
            found.evaluations,
        )
    told = _with_messages(condition, names, [(seeds[i].row, w) for i, w in worst.items()], config, grading)
    out = list(records)
    for i, w in zip(worst, told, strict=True):
        out[i] = dataclasses.replace(records[i], worst=w)
    return out


def _with_messages(condition, names, worst: list[tuple[np.ndarray, dict]], config, grading) -> list[dict]:
    """Each grid point's worst cases [(row, {rule: Worst})] with its rule's message at its parameters (e.g. the
    spiral's "time to double 19.7 s < 20 s"), from one stack of all those conditions (envelope.points,
    batch.check_chunks, as every grid point)."""
    x = [(row, rule, w) for row, found in worst for rule, w in found.items()]
    if not x:
        return [found for _, found in worst]
    rows = np.array([[*row, *w.values.values()] for row, _, w in x], float)
    built = build_points(condition, names, rows)
    messages: dict = dict(built.problems)  # row -> the problem text of a row that is not a valid condition
    index = np.flatnonzero(built.valid)
    if len(index):
        (checked,) = batch.check_chunks(built.stack, config, grading, chunk=len(index))
        for k, i in enumerate(index):
            failure = checked.analysis.failure(k)
            result = batch.ConditionResult(source=(checked, k), failure=failure)
            messages[int(i)] = str(failure) if failure is not None else result
    out, n = [], 0
    for _, found in worst:
        told = {}
        for rule, w in found.items():
            got, check = messages.get(n), None
            if isinstance(got, batch.ConditionResult):
                check = next((c for c in got.checks if c.rule == rule), None)
                got = None if check is None else check.message
            if check is None:
                told[rule] = dataclasses.replace(w, message=got)
            else:  # the rule's own quantity there (a period rule's period in s: report.numbers.margin_text)
                told[rule] = dataclasses.replace(w, message=got, value=check.value, limit=check.limit, unit=check.unit)
            n += 1
        out.append(told)
    return out
