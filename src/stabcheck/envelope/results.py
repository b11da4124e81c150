"""What an envelope run found (docs/envelopes.md §5): one compact record per grid point, and the whole envelope.

Values only; envelope/run.py builds them and the renderers (report/) read them. A grid point keeps
its modes' characteristics and its checks, not the full analysis (eigenvectors, shapes,
non-dimensional parameters), so a sweep of 10^4 points stays small in memory; the full record of
docs/output.md §4.2 is the nominal condition's (engine.ConditionResult).

Decisions:
- A grid point that is not a valid flight condition (``point_condition`` raises InputError) or
  whose numbers overflow in the analysis *fails*, with the reason in ``problem``; it has no modes
  and no checks. Likewise a Monte Carlo sample that is not valid counts as a failure of every rule.
- A point fails when any of its nominal checks fails, when P(pass) of a rule (the estimate
  passes / evaluated samples, not an interval bound) is below ``min_probability``, or when the
  worst-case search found a negative margin.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

import numpy as np

from stabcheck.envelope.sampling import wilson_interval

ALL_RULES = "all"  # the key of P(all rules pass) in ``PointResult.probability``


@dataclass(frozen=True, slots=True)
class Probability:
    """``passes`` of ``n`` evaluated samples; ``p`` = passes / n with its 95 % Wilson score interval."""

    passes: int
    n: int

    @property
    def interval(self) -> tuple[float | None, float | None, float | None]:
        """(p, low, high); None for each when no sample was evaluated (n = 0)."""
        if self.n == 0:
            return None, None, None
        p, low, high = wilson_interval(self.passes, self.n)
        return float(p), float(low), float(high)

    @property
    def p(self) -> float | None:
        return self.interval[0]


@dataclass(frozen=True, slots=True)
class Worst:
    """The least margin of one rule over the uncertainty box at one grid point.

    ``margin`` in ``margin_unit`` (None when the worst case is a failure without a margin, such as a mode
    that could not be identified); ``values`` the uncertain parameters there; ``failed``: sampling or the
    search found a failure; ``found_by`` "sampling" or "search"; ``sampled_margin`` the least margin over
    every Monte Carlo sample; ``message`` the rule's message at ``values`` (the spiral's time to double);
    ``value`` and ``limit`` the rule's measured quantity and its limit there, in ``unit`` (the period in s of a
    period rule whose margin is a frequency), so the margin can be shown in the rule's own quantity.
    """

    margin: float | None
    margin_unit: str | None
    values: dict
    failed: bool
    found_by: str
    sampled_margin: float | None = None
    evaluations: int = 0
    message: str | None = None
    value: float | None = None
    limit: float | None = None
    unit: str | None = None

    @property
    def missed_by_sampling(self) -> bool:
        """The search found a failure where every sample passed this rule."""
        return self.failed and self.found_by == "search" and (self.sampled_margin is None or self.sampled_margin >= 0)


@dataclass(frozen=True, slots=True)
class PointMode:
    """One mode at a grid point: its exact characteristics (physics.characteristics) and identification word."""

    exact: object
    identification: str


@dataclass(frozen=True, slots=True)
class PointResult:
    """One grid point: ``name`` (``cruise V=120 altitude=1500``), the swept ``values``, its modes and checks at
    the nominal uncertain values, and with uncertainty the P(pass) per rule (and ``ALL_RULES``), the number of
    redrawn samples and, with --worst-case, the worst case per rule."""

    name: str
    values: dict
    modes: dict = field(default_factory=dict)
    checks: tuple = ()
    level: int | None = None
    problem: str | None = None
    probability: dict = field(default_factory=dict)
    redrawn: int = 0
    worst: dict = field(default_factory=dict)
    min_probability: float = 0.95

    def check(self, rule: str):
        return next((c for c in self.checks if c.rule == rule), None)

    @property
    def failed_rules(self) -> list[str]:
        """The rules that fail here: by the nominal check, by P(pass) < min_probability, or by the worst case."""
        out = [c.rule for c in self.checks if c.passed is False]
        for rule, probability in self.probability.items():
            p = probability.p
            if rule != ALL_RULES and p is not None and p < self.min_probability and rule not in out:
                out.append(rule)
        out += [rule for rule, worst in self.worst.items() if worst.failed and rule not in out]
        return out

    @property
    def passed(self) -> bool:
        return self.problem is None and not self.failed_rules


class PointList:
    """Grid points held as PointResult objects (a condition with uncertainty, or one built point by point): the
    interface of envelope.columns.GridColumns that EnvelopeResult reads."""

    def __init__(self, points):
        self.points = tuple(points)

    def __len__(self) -> int:
        return len(self.points)

    def point(self, i: int) -> PointResult:
        return self.points[i]

    def release(self) -> None:
        """Nothing to drop: the points are objects already (envelope.columns.GridColumns.release)."""

    def passed(self) -> np.ndarray:
        return np.array([p.passed for p in self.points], bool)

    @property
    def rule_ids(self) -> list[str]:
        return list(dict.fromkeys(c.rule for p in self.points for c in p.checks))

    def worst_points(self) -> dict:
        """rule -> (key, point index): the least nominal margin (a failed check without a margin: -inf), the
        first point of equal keys; rules in the order first judged. Checks not evaluated and checks without a
        margin that pass are left out."""
        out: dict = {}
        for i, point in enumerate(self.points):
            for check in point.checks:
                if check.passed is None or (check.margin is None and check.passed):
                    continue
                key = -math.inf if check.margin is None else check.margin
                best = out.get(check.rule)
                if best is None or key < best[0]:
                    out[check.rule] = (key, i)
        return out


FIRST_FAILING = 10  # failing grid points an envelope's summary keeps, the first in grid order (the table lists them)


class Summary:
    """What the reports and the exit code read of a whole envelope, accumulated part by part in grid order (``add``)
    while the points themselves are handed on (docs/envelopes.md §5): how many points failed and the first
    FIRST_FAILING of them, the first point, per rule the point of least nominal margin and the point of least
    P(pass), the rules checked, the redrawn samples. Its size does not grow with the grid."""

    def __init__(self) -> None:
        self.count = 0
        self.failed = 0
        self.first: PointResult | None = None
        self.first_failing: list[PointResult] = []
        self.redrawn = 0
        self.rule_ids: dict = {}
        self._worst: dict = {}  # rule -> (key, point): the least nominal margin, the first of equal keys
        self._least: dict = {}  # rule -> (p, point): the least P(pass), the first of equal P

    def add(self, part) -> None:
        """Count one part (envelope.results.PointList or envelope.columns.GridColumns), the next in grid order."""
        if self.count == 0 and len(part):
            self.first = part.point(0)
        self.count += len(part)
        where = np.flatnonzero(~part.passed())
        self.failed += len(where)
        wanted = FIRST_FAILING - len(self.first_failing)
        self.first_failing += [part.point(int(i)) for i in where[:wanted]]
        self.rule_ids.update(dict.fromkeys(part.rule_ids))
        for rule, (key, i) in part.worst_points().items():
            best = self._worst.get(rule)
            if best is None or key < best[0]:
                self._worst[rule] = (key, part.point(i))
        for point in getattr(part, "points", ()):  # a PointList: the points with uncertainty
            self.redrawn += point.redrawn
            for rule, probability in point.probability.items():
                p = probability.p
                if p is not None and (rule not in self._least or p < self._least[rule][0]):
                    self._least[rule] = (p, point)

    @property
    def passed(self) -> bool:
        return self.failed == 0

    def worst_points(self) -> dict:
        """rule -> (point, its check): EnvelopeResult.worst_points."""
        return {rule: (point, point.check(rule)) for rule, (_, point) in self._worst.items()}

    def least_probabilities(self) -> list:
        """(point, rule) per rule with the least P(pass), rules in the order first met; rules no sample evaluated
        are left out."""
        return [(point, rule) for rule, (_, point) in self._least.items()]


class Points(Sequence):
    """Every grid point of an envelope in grid order, over parts (PointList, envelope.columns.GridColumns): a
    GridColumns point is built as a PointResult when read.

    ``stream``: the parts as an iterator (envelope.run makes them as it computes them); each is counted in
    ``summary`` as it passes. Kept (``keep``, the default), they are all read at once and held; else they are
    handed out once by ``stream_parts()`` and not held (a report writes them as they come, docs/envelopes.md §5),
    and ``summary`` reads the rest of them when it is asked first. ``count``: the number of grid points, known
    before they are computed."""

    def __init__(self, parts=(), stream=None, count: int | None = None, keep: bool = True):
        self._summary = Summary()
        self._stream: Iterator | None = None
        self._parts: tuple | None = None
        self._count = count
        self._kept = stream is None or keep
        if stream is not None and keep:
            self._parts = tuple(self._counted(stream))
        elif stream is not None:
            self._stream = self._counted(stream)
        else:
            self._parts = tuple(p if hasattr(p, "point") else PointList(p) for p in parts)
            for part in self._parts:
                self._summary.add(part)
                part.release()

    def _counted(self, stream):
        for part in stream:
            self._summary.add(part)
            yield part
            part.release()

    @property
    def kept(self) -> bool:
        """The parts are held (else they are handed out once, by stream_parts)."""
        return self._kept

    @property
    def parts(self) -> tuple:
        """Every part, held (a stream not yet read is read whole now)."""
        if self._parts is None:
            if self._stream is None:
                raise RuntimeError("the grid points were handed out once already and not kept")
            self._parts, self._stream = tuple(self._stream), None
        return self._parts

    def stream_parts(self):
        """Each part once in grid order: the held parts, or the stream's parts as they are made (not held)."""
        if self._parts is not None:
            yield from self._parts
            return
        stream, self._stream = self._stream, None
        if stream is None:
            raise RuntimeError("the grid points were handed out once already and not kept")
        yield from stream

    @property
    def summary(self) -> Summary:
        """The Summary of every part (the parts of a stream not yet handed out are made now, and not held)."""
        if self._stream is not None and self._parts is None:
            for _ in self.stream_parts():
                pass
        return self._summary

    def __len__(self) -> int:
        if self._count is not None:
            return self._count
        return sum(len(p) for p in self.parts)

    def __iter__(self):
        for part in self.parts:
            for i in range(len(part)):
                yield part.point(i)
            part.release()

    def __getitem__(self, index):
        if isinstance(index, slice):
            return [self[i] for i in range(*index.indices(len(self)))]
        n = len(self)
        if index < 0:
            index += n
        if not 0 <= index < n:
            raise IndexError("grid point index out of range")
        for part in self.parts:
            if index < len(part):
                return part.point(index)
            index -= len(part)
        raise IndexError("grid point index out of range")

    def __repr__(self) -> str:
        return f"Points({list(self)!r})"

    def __eq__(self, other) -> bool:
        if isinstance(other, Points):
            return len(self) == len(other) and all(a == b for a, b in zip(self, other, strict=True))
        return NotImplemented

    __hash__ = None  # type: ignore[assignment]


@dataclass(frozen=True, slots=True)
class EnvelopeResult:
    """A swept or uncertain condition: the sweep ``axes`` ((path, values), ...), the uncertain ``parameters``
    (paths), ``samples`` per point and ``seed``, every grid point in grid order, and the held-derivatives
    ``warning`` (or None). ``off_grid``: the written values of the swept paths when they are not a grid point
    (the nominal condition is then checked as one more point and counts for the verdict, docs/envelopes.md
    §5), else None."""

    axes: tuple
    parameters: tuple
    samples: int
    seed: int
    points: Points
    warning: str | None = None
    min_probability: float = 0.95
    worst_case: bool = False
    off_grid: dict | None = None

    def __post_init__(self):
        if not isinstance(self.points, Points):
            object.__setattr__(self, "points", Points([self.points]))

    @property
    def summary(self) -> Summary:
        return self.points.summary

    @property
    def passed(self) -> bool:
        return self.summary.passed

    @property
    def failed_points(self) -> list[PointResult]:
        """Every failing grid point (the points are kept: Points.parts)."""
        out = []
        for part in self.points.parts:
            out += [part.point(int(i)) for i in np.flatnonzero(~part.passed())]
            part.release()
        return out

    @property
    def rules(self) -> list[str]:
        """Every rule checked at some point, in the order checked."""
        return list(self.summary.rule_ids)

    def worst_points(self) -> dict:
        """Per rule, (the grid point, its check) with the least nominal margin; a failed check without a margin
        is worst of all (the first such point). Rules never evaluated and checks without margins (passing) are
        left out; rules in the order first judged."""
        return self.summary.worst_points()
