"""Worst case over the uncertainty box: the least margin a rule can have (docs/envelopes.md §5 and docs/rules.md §6).

Optimisation-based clearance (Varga, Hansson & Puyou (2012), *Optimization Based Clearance
of Flight Control Laws*, Springer LNCIS 416): minimise the rule's margin (positive when
passing) over the box with ``scipy.optimize.differential_evolution``, the whole population
evaluated as one stack (``vectorized=True``), the initial population seeded with the worst
Monte Carlo samples, a fixed seed, and the best member polished with L-BFGS-B.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from stabcheck.envelope.sampling import distribution_of
from stabcheck.io.envelope_paths import POSITIVE
from stabcheck.io.envelope_spec import SIGMAS, UncertaintySpec

POSITIVE_FLOOR = 1e-3  # a quantity that must stay positive is searched down to this fraction of its nominal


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

    size = max(5, popsize * k)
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
