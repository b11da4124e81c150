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
so memory does not grow with the number of samples. The worst samples seed the worst-case search
(envelope.search.worst_case) of each rule with --worst-case.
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
from stabcheck.envelope.search import search_bounds, worst_case
from stabcheck.io.envelope_paths import Context, nominal_values
from stabcheck.rules import safety

CHUNK = 2048  # conditions per batch
KEEP = 20  # worst samples kept per rule and grid point (the search's seeds)
PENALTY = 1.0e6  # the margin the search sees for a failure without a margin (a mode not identified, a bad point)
SEARCH_ITERATIONS = 30  # differential-evolution generations
SEARCH_POPULATION = 10  # members per parameter


def evaluate_envelope(filename: str, condition, config, grading, options: EnvelopeOptions | None = None):
    """Every grid point of ``condition`` (a FlightCondition with ``envelope``), with its Monte Carlo and worst
    case when the condition is uncertain: an EnvelopeResult. With ``options.stream`` its points are computed
    only as a report reads them, part by part, and not kept (envelope.results.Points); else all now, and kept."""
    options = options or EnvelopeOptions()
    source = condition.envelope
    sweep, uncertainty = source.envelope.sweep, source.envelope.uncertainty
    size = sweep.size if sweep else 1
    parts = grid_parts(condition, config, grading, options)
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


def grid_parts(condition, config, grading, options: EnvelopeOptions):
    """The grid points of ``condition`` in grid order, CHUNK at a time, each chunk computed when it is asked for:
    an envelope.columns.GridColumns without uncertainty, else an envelope.results.PointList of the points with
    their Monte Carlo (and worst case)."""
    source = condition.envelope
    sweep, uncertainty = source.envelope.sweep, source.envelope.uncertainty
    swept = sweep.names if sweep else ()
    size = sweep.size if sweep else 1
    clock = _SearchClock()
    for start in range(0, size, CHUNK):
        rows = grid_chunk(sweep, start, CHUNK) if sweep else np.zeros((1, 0))
        columns = _grid_columns(condition, swept, rows, config, grading, options)
        if uncertainty is None:
            yield columns
            continue
        records = []
        for i, row in enumerate(rows):
            point = columns.point(i)
            records.append(
                point
                if point.problem is not None
                else _uncertain(condition, row, point, config, grading, options, clock)
            )
            if options.worst_case:
                clock.tell(options.progress, size - start - i - 1)
        columns.release()
        yield PointList(records)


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
    """The worst-case search of a condition's first grid point: how many conditions it evaluated and how long it
    took; the estimate of the time left (options.seconds_left) follows from them."""

    evaluations: int = 0
    seconds: float = 0.0

    def record(self, evaluations: int, seconds: float) -> None:
        if self.evaluations == 0 and evaluations > 0:
            self.evaluations, self.seconds = evaluations, seconds

    def tell(self, progress, points_left: int) -> None:
        """Tell ``progress`` (when it has ``remaining``) the search's estimated seconds left."""
        remaining = getattr(progress, "remaining", None)
        if remaining is not None and self.evaluations:
            remaining(seconds_left(self.evaluations, self.seconds / self.evaluations, points_left))


def _grid_columns(condition, names, rows, config, grading, options: EnvelopeOptions) -> GridColumns:
    """The grid points ``rows`` (at the paths ``names``) as envelope.columns.GridColumns: built as one stack
    (envelope.points) and checked by engine.check_chunks in one chunk."""
    built = build_points(condition, names, rows)
    index = np.flatnonzero(built.valid)
    checked = None
    if len(index):
        (checked,) = batch.check_chunks(built.stack, config, grading, chunk=len(index))
    if options.progress is not None:
        options.progress.advance(len(rows))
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
    if progress is not None:
        progress.advance(r)
    return bad, passed, margin, all_pass


def _margin_arrays(bad, passed, margin) -> np.ndarray:
    """_margins from arrays: -PENALTY for a bad row; per rule the margin where finite, -PENALTY for a failure
    without one, +inf for a rule not evaluated or a pass without a margin."""
    out = np.where(np.isfinite(margin), margin, np.where(passed == 0, -PENALTY, np.inf))
    out[passed == -1] = np.inf
    out[bad] = -PENALTY
    return out


def _uncertain(condition, row, point: PointResult, config, grading, options, clock=None) -> PointResult:
    """Monte Carlo at one grid point in chunks (counts and the KEEP worst samples per rule), then the search."""
    source = condition.envelope
    sweep, spec = source.envelope.sweep, source.envelope.uncertainty
    swept = sweep.names if sweep else ()
    names = (*swept, *spec.names)
    at_point = apply_point(source.mapping, swept, row)
    nominal = nominal_values(at_point, spec.names, Context(source.units, source.mass, source.reference))
    rules = {c.rule: j for j, c in enumerate(point.checks)}
    # the safety check is counted at every sample, also when the nominal point does not report it
    counted = {**rules, safety.RULE.id: rules.get(safety.RULE.id, len(rules))}
    passes, evaluated = np.zeros(len(counted), np.int64), np.zeros(len(counted), np.int64)
    all_pass = redrawn = 0
    keep_m, keep_x = np.empty((0, len(counted))), np.empty((0, len(spec.names)))
    least, greatest = np.full(len(spec.names), np.inf), np.full(len(spec.names), -np.inf)  # the values drawn
    for start in range(0, spec.samples, CHUNK):
        drawn, redraws = draw_chunk(spec, nominal, spec.seed, start, min(CHUNK, spec.samples - start))
        x = np.column_stack([drawn[n] for n in spec.names])
        least, greatest = (
            np.minimum(least, x.min(axis=0, initial=np.inf)),
            np.maximum(greatest, x.max(axis=0, initial=-np.inf)),
        )
        rows = np.column_stack([np.broadcast_to(row, (len(x), len(row))), x])
        redrawn += redraws
        bad, passed, margin, ok = _stack_arrays(condition, names, rows, config, grading, counted, options.progress)
        good = ~bad[:, None]
        evaluated += int(bad.sum()) + np.count_nonzero(good & (passed != -1), axis=0)
        passes += np.count_nonzero(good & (passed == 1), axis=0)
        all_pass += int(ok.sum())
        keep_m, keep_x = np.vstack([keep_m, _margin_arrays(bad, passed, margin)]), np.vstack([keep_x, x])
        keep = np.unique(np.argsort(keep_m, axis=0, kind="stable")[:KEEP].ravel())
        keep_m, keep_x = keep_m[keep], keep_x[keep]
    probability = {
        rule: Probability(int(passes[j]), int(evaluated[j]))
        for rule, j in counted.items()
        if rule in rules or passes[j] < evaluated[j]  # the safety check where some sample fails it
    }
    probability[ALL_RULES] = Probability(int(all_pass), spec.samples)
    worst = {}
    if options.worst_case:
        drawn_range = {n: (lo, hi) for n, lo, hi in zip(spec.names, least, greatest, strict=True) if lo <= hi}
        worst = _search(
            condition,
            names,
            row,
            spec,
            nominal,
            rules,
            point,
            keep_m,
            keep_x,
            drawn_range,
            config,
            grading,
            options,
            clock or _SearchClock(),
        )
    return PointResult(
        point.name,
        point.values,
        point.modes,
        point.checks,
        point.level,
        None,
        probability,
        redrawn,
        worst,
        options.min_probability,
    )


def _search(
    condition, names, row, spec, nominal, rules, point, keep_m, keep_x, drawn_range, config, grading, options, clock
) -> dict:
    """Per rule with a margin, the least margin over the uncertainty box (differential evolution seeded with the
    worst samples), every evaluation through _stack_arrays, shared between rules by a cache. The box covers every
    sample (``drawn_range``: the least and greatest value drawn per parameter); the least sampled margin is that
    of every sample (``keep_m`` keeps each rule's least); each worst case carries its check's message there."""
    bounds = search_bounds(spec, nominal, drawn_range)
    cache: dict = {}
    began = time.perf_counter()

    def margins(x: np.ndarray) -> np.ndarray:
        todo = [r for r in map(tuple, x) if r not in cache]
        if todo:
            rows = np.column_stack([np.broadcast_to(row, (len(todo), len(row))), np.array(todo)])
            arrays = _stack_arrays(condition, names, rows, config, grading, rules, options.progress)
            found = _margin_arrays(*arrays[:3])
            for key, values in zip(todo, found, strict=True):
                cache[key] = values
        return np.array([cache[r] for r in map(tuple, x)])

    out = {}
    for rule, j in rules.items():
        check = point.checks[j]
        if check.passed is None or (check.margin is None and check.passed):
            continue  # not evaluated, or a rule without a margin (docs/rules.md §6): nothing to minimise
        order = np.argsort(keep_m[:, j], kind="stable")[:KEEP]
        init = keep_x[order][np.isfinite(keep_m[order, j])]

        def rule_margin(x: np.ndarray, j: int = j) -> np.ndarray:
            values = margins(x)[:, j]
            return np.where(np.isfinite(values), values, PENALTY)

        least = float(np.min(keep_m[:, j])) if len(keep_m) else math.inf
        found = worst_case(
            rule_margin,
            bounds,
            init=init if len(init) else None,
            seed=spec.seed,
            maxiter=SEARCH_ITERATIONS,
            popsize=SEARCH_POPULATION,
            sampled_margin=least if math.isfinite(least) else None,
        )
        margin = None if found.margin <= -PENALTY / 2 else found.margin
        sampled = found.sampled_margin
        out[rule] = Worst(
            margin,
            check.margin_unit,
            {n: float(v) for n, v in zip(spec.names, found.x, strict=True)},
            found.failed,
            found.found_by,
            None if sampled is None or sampled <= -PENALTY / 2 else sampled,
            found.evaluations,
        )
    clock.record(len(cache), time.perf_counter() - began)
    return _with_messages(out, condition, names, row, config, grading)


def _with_messages(worst: dict, condition, names, row, config, grading) -> dict:
    """Each worst case with its rule's message at its parameters (e.g. the spiral's "time to double 19.7 s <
    20 s"), from one stack of those conditions (envelope.points, batch.check_chunks, as every grid point)."""
    if not worst:
        return worst
    x = np.array([list(w.values.values()) for w in worst.values()], float)
    rows = np.column_stack([np.broadcast_to(row, (len(x), len(row))), x])
    built = build_points(condition, names, rows)
    messages: dict = dict(built.problems)  # row -> the problem text of a row that is not a valid condition
    index = np.flatnonzero(built.valid)
    if len(index):
        (checked,) = batch.check_chunks(built.stack, config, grading, chunk=len(index))
        for k, i in enumerate(index):
            failure = checked.analysis.failure(k)
            result = batch.ConditionResult(source=(checked, k), failure=failure)
            messages[int(i)] = str(failure) if failure is not None else result
    out = {}
    for n, (rule, w) in enumerate(worst.items()):
        got = messages.get(n)
        if isinstance(got, batch.ConditionResult):
            check = next((c for c in got.checks if c.rule == rule), None)
            got = None if check is None else check.message
        out[rule] = dataclasses.replace(w, message=got)
    return out
