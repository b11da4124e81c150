"""Worst case over the uncertainty box: the least margin a rule can have (docs/envelopes.md §5 and docs/rules.md §6).

Optimisation-based clearance (Varga, Hansson & Puyou (2012), *Optimization Based Clearance
of Flight Control Laws*, Springer LNCIS 416): minimise the rule's margin (positive when
passing) over the box with ``scipy.optimize.differential_evolution``, the whole population
evaluated as one stack (``vectorized=True``), the initial population seeded with the worst
Monte Carlo samples, a fixed seed, and the best member polished with L-BFGS-B.

Many searches (every rule at every grid point of a chunk) run together through ``worst_cases``: each search is
scipy's own, in a thread of its own, and whenever every running search waits for margins, their points are
evaluated as one stack in one call. Each search sees the same margins as when run alone, so its result is
the same (the search is deterministic): only the number of calls to the engine changes.
"""

from __future__ import annotations

import functools
import inspect
import itertools
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from stabcheck.envelope.sampling import distribution_of
from stabcheck.io.envelope_paths import POSITIVE
from stabcheck.io.envelope_spec import SIGMAS, UncertaintySpec

POSITIVE_FLOOR = 1e-3  # a quantity that must stay positive is searched down to this fraction of its nominal
THREADS = 256  # searches running at once in worst_cases (each in a thread, waiting while the stack is evaluated)


class NonFiniteMarginError(ArithmeticError):
    """The margin function gave NaN or infinity: never minimised past, never a pass.
    (Not a ValueError, which scipy's map wrapper would turn into a RuntimeError.)"""


@dataclass(frozen=True, slots=True)
class WorstCase:
    """The least ``margin`` found, at parameters ``x`` (k,), by ``found_by`` ("sampling" or "search");
    ``sampled_margin`` is the least margin of the Monte Carlo samples (every sample when the caller gave it,
    else the initial samples; None without them). ``failed``: sampling or the search found a failure."""

    margin: float
    x: np.ndarray
    found_by: str
    evaluations: int
    sampled_margin: float | None = None

    @property
    def failed(self) -> bool:
        return self.margin < 0 or (self.sampled_margin is not None and self.sampled_margin < 0)


def search_bounds(spec: UncertaintySpec, nominal: dict, sampled: dict | None = None) -> list[tuple[float, float]]:
    """The box searched: a uniform parameter's range; a normal one's mean +- 3 sigma, clipped where the
    sign would change (at 0, or at POSITIVE_FLOOR x nominal for a quantity that must stay positive), or the
    extremes sampled, whichever is wider: ``sampled`` {path: (least, greatest) value drawn} (a normal draw
    beyond 3 sigma is in the box, so the worst case covers every sample)."""
    bounds = []
    sampled = sampled or {}
    for parameter in spec.parameters:
        kind, a, b = distribution_of(parameter, nominal.get(parameter.path))
        if kind == "uniform":
            bounds.append((a, b))
            continue
        lo, hi = a - SIGMAS * b, a + SIGMAS * b
        floor = POSITIVE_FLOOR * a if parameter.path in POSITIVE else 0.0
        if a > 0:
            lo = max(lo, floor)
        elif a < 0:
            hi = min(hi, 0.0)
        least, greatest = sampled.get(parameter.path, (lo, hi))
        bounds.append((min(lo, float(least)), max(hi, float(greatest))))
    return bounds


def population_size(k: int, popsize: int) -> int:
    """Members of worst_case's population: ``popsize`` per parameter of ``k``, at least 5."""
    return max(5, popsize * k)


def evaluations_before_polish(k: int, popsize: int, maxiter: int) -> int:
    """The most evaluations worst_case makes before its polish: its seeds, its initial population and ``maxiter``
    generations, a population each (fewer when the search converges earlier)."""
    return population_size(k, popsize) * (maxiter + 2)


def worst_case(
    margin: Callable[[np.ndarray], np.ndarray],
    bounds,
    init: np.ndarray | None = None,
    seed: int = 0,
    maxiter: int = 100,
    popsize: int = 15,
    sampled_margin: float | None = None,
) -> WorstCase:
    """Minimise ``margin`` over ``bounds`` [(lo, hi)] * k.

    Parameters
    ----------
    margin : maps points (P, k) to margins (P,), positive when the rule passes. Must be finite
        (NonFiniteMarginError otherwise).
    bounds : the box, one (lo, hi) per parameter, in the parameters' own units.
    init : the worst Monte Carlo samples (M, k), put first in the initial population (clipped to
        the box); the population is filled up to ``popsize * k`` (at least 5) by Latin hypercube.
    seed : fixed seed of the search and the fill.
    maxiter : differential-evolution generations.
    sampled_margin : the least margin of every Monte Carlo sample, when the caller kept it (``init`` holds
        only the worst few); the least of it and ``init``'s margins is the result's ``sampled_margin``.

    ``found_by`` is "search" when the search found a margin below the least sampled margin
    (by more than 1e-9 relative), else "sampling".
    """
    from scipy.optimize import differential_evolution  # lazy: scipy is slow to import
    from scipy.stats import qmc

    lo, hi = (np.array(side, float) for side in zip(*bounds, strict=True))
    k = len(lo)
    count = [0]

    def stacked(x: np.ndarray) -> np.ndarray:
        points = np.atleast_2d(np.asarray(x, float).T) if np.ndim(x) > 1 else np.asarray(x, float)[None, :]
        values = np.asarray(margin(points), float).reshape(len(points))
        if not np.all(np.isfinite(values)):
            raise NonFiniteMarginError("the margin is not a finite number at some point of the box")
        count[0] += len(points)
        return values if np.ndim(x) > 1 else values[0]

    size = population_size(k, popsize)
    seeded = np.empty((0, k)) if init is None else np.clip(np.atleast_2d(np.asarray(init, float)), lo, hi)[:size]
    seed_margins = stacked(seeded.T) if len(seeded) else None
    sampled = None if seed_margins is None else float(np.min(seed_margins))
    if sampled_margin is not None:
        sampled = float(sampled_margin) if sampled is None else min(sampled, float(sampled_margin))
    fill = (
        qmc.scale(qmc.LatinHypercube(d=k, rng=np.random.default_rng(seed)).random(size - len(seeded)), lo, hi)
        if size > len(seeded)
        else np.empty((0, k))
    )
    population = np.vstack([seeded, fill])
    keywords = {"rng" if "rng" in inspect.signature(differential_evolution).parameters else "seed": seed}
    result = differential_evolution(
        stacked,
        list(zip(lo, hi, strict=True)),
        init=population,
        maxiter=maxiter,
        polish=True,
        updating="deferred",
        vectorized=True,
        tol=1e-8,
        **keywords,
    )
    best, x = float(result.fun), np.asarray(result.x, float)
    if seed_margins is not None and float(np.min(seed_margins)) <= best:  # never worse than its seeds
        best, x = float(np.min(seed_margins)), seeded[int(np.argmin(seed_margins))]
    improved = sampled is None or best < sampled - 1e-9 * (1 + abs(sampled))
    return WorstCase(best, x, "search" if improved else "sampling", count[0], sampled)


class _Stopped(BaseException):
    """Ends a search of worst_cases once another has failed (a BaseException: scipy passes it through)."""


def worst_cases(
    evaluate: Callable[[list[tuple[int, np.ndarray]]], Sequence[np.ndarray]],
    searches: Sequence[dict],
    threads: int | None = None,
) -> list[WorstCase]:
    """Run ``worst_case(margin, **searches[i])`` for every i, the searches' points evaluated together.

    ``evaluate(requests)`` maps every waiting search's points, [(i, points (P, k))] in the order of i, to their
    margins [(P,)] in one call (one stack through the engine). Up to ``threads`` (default THREADS) searches run
    at once, each in a thread whose ``margin`` hands its points over and waits; when every running search waits
    (or has ended), the calling thread evaluates their points and hands each its margins. A search's result is
    the one it has alone (the same margins, and worst_case is deterministic). An error raised by ``evaluate`` or
    by a search stops the others and is raised here.
    """
    import scipy.optimize  # worst_case's lazy imports, done here once rather than in racing threads
    import scipy.stats  # noqa: F401

    return _Stack(searches).run(evaluate, THREADS if threads is None else threads)


class _Stack:
    """The searches of worst_cases and what passes between their threads and the calling one, under ``turn``:
    the calling thread waits on ``turn`` until no search runs, a search on its own event until it is answered."""

    def __init__(self, searches: Sequence[dict]) -> None:
        self.searches = searches
        self.done: list[WorstCase | None] = [None] * len(searches)
        self.waiting: dict[int, np.ndarray] = {}  # the points of the searches waiting for their margins
        self.answers: dict[int, np.ndarray] = {}
        self.answered = [threading.Event() for _ in searches]
        self.running: set[int] = set()  # searches started, not ended and not waiting
        self.errors: list[BaseException] = []
        self.queue = iter(range(len(searches)))
        self.turn = threading.Condition()

    def run(self, evaluate, threads: int) -> list[WorstCase]:
        self.running = set(itertools.islice(self.queue, max(threads, 1)))
        workers = [threading.Thread(target=self._work, args=(i,), daemon=True) for i in sorted(self.running)]
        for worker in workers:
            worker.start()
        while True:
            try:
                with self.turn:
                    self.turn.wait_for(lambda: not self.running and (not self.errors or not self.waiting))
                    if self.errors or not self.waiting:
                        break
                    requests = sorted(self.waiting.items())
                    self.waiting.clear()
                    self.running.update(i for i, _ in requests)  # running again once answered
                margins = evaluate(requests)
                with self.turn:
                    self.answers.update((i, m) for (i, _), m in zip(requests, margins, strict=True))
                for i, _ in requests:
                    self.answered[i].set()
            except BaseException as exc:  # an error of evaluate, or an interrupt: every search stops
                self._stop(exc)
        for worker in workers:
            worker.join()
        if self.errors:
            raise self.errors[0]
        return [found for found in self.done if found is not None]

    def _stop(self, exc: BaseException) -> None:
        with self.turn:
            self.errors.append(exc)
            self.turn.notify()
        for event in self.answered:
            event.set()

    def _margin(self, i: int, points: np.ndarray) -> np.ndarray:
        """Search i's margins at ``points``: handed over, then waited for."""
        with self.turn:
            if self.errors:
                raise _Stopped
            self.waiting[i] = points
            self.running.discard(i)
            if not self.running:
                self.turn.notify()
        self.answered[i].wait()
        with self.turn:
            self.answered[i].clear()
            self.running.add(i)
            self.waiting.pop(i, None)
            if i in self.answers:
                return self.answers.pop(i)
            raise _Stopped

    def _work(self, i: int | None) -> None:
        """Run search i, then the next not started, until none is left (or one has failed)."""
        while i is not None:
            try:
                self.done[i] = worst_case(functools.partial(self._margin, i), **self.searches[i])
            except _Stopped:
                pass
            except BaseException as exc:  # raised by worst_cases, in the calling thread
                self._stop(exc)
            with self.turn:  # the next search starts in the turn this one ends: never seen as all waiting between
                self.running.discard(i)
                i = None if self.errors else next(self.queue, None)
                if i is not None:
                    self.running.add(i)
                if not self.running:
                    self.turn.notify()
