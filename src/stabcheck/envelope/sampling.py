"""Monte Carlo samples of the uncertain parameters, and Wilson score intervals (docs/envelopes.md §5).

Sampling scheme (repeatable, independent of how the work is chunked): sample i belongs to
block i // BLOCK; block j draws from its own generator
``Generator(PCG64(SeedSequence(seed, spawn_key=(j,))))`` (the j-th child numpy's
``SeedSequence(seed).spawn`` would give), parameter after parameter in the order written,
BLOCK values each, redraws of that parameter immediately after it. A chunk draws the blocks
it overlaps and keeps its rows, so any chunking gives the same numbers as one draw of all
samples; the block size is part of the scheme, the chunk size is not. The same samples are
used at every grid point of a condition (common random numbers: differences between
points are the physics, not sampling noise).

Distributions: uniform on [nominal - r|nominal|, nominal + r|nominal|] (``relative``) or on
[low, high] (``from``/``to``); normal with sigma = r|nominal| or the given sigma, about the
nominal. A normal draw of the opposite sign to a non-zero nominal is drawn again, as often
as needed (each time counted); a zero nominal has no sign to keep.
"""

from __future__ import annotations

import math

import numpy as np

from stabcheck.io.envelope_spec import Parameter, UncertaintySpec

BLOCK = 8192  # samples per generator block; changing it changes every sample


def distribution_of(parameter: Parameter, nominal: float | None) -> tuple[str, float, float]:
    """("uniform", low, high) or ("normal", mean, sigma) of one parameter at its nominal value."""
    if parameter.low is not None and parameter.high is not None:
        return "uniform", parameter.low, parameter.high
    if nominal is None:
        raise ValueError(f"{parameter.path}: a relative or sigma uncertainty needs the nominal value")
    if parameter.sigma is not None:
        spread = parameter.sigma
    elif parameter.relative is not None:
        spread = parameter.relative * abs(nominal)
    else:
        raise ValueError(f"{parameter.path}: the parameter gives none of relative, sigma or low/high")
    if parameter.distribution == "normal":
        return "normal", nominal, spread
    return "uniform", nominal - spread, nominal + spread


def _block(spec: UncertaintySpec, laws: list, seed: int, j: int) -> tuple[np.ndarray, np.ndarray]:
    """Block j: values (BLOCK, k) and redraws per sample (BLOCK,)."""
    generator = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(j,))))
    values = np.empty((BLOCK, len(laws)))
    redrawn = np.zeros(BLOCK, dtype=np.int64)
    for column, (kind, a, b) in enumerate(laws):
        if kind == "uniform":
            values[:, column] = generator.uniform(a, b, BLOCK)
            continue
        x = generator.normal(a, b, BLOCK)
        if a != 0:
            wrong = np.flatnonzero(np.sign(x) != np.sign(a))
            while wrong.size:
                redrawn[wrong] += 1
                x[wrong] = generator.normal(a, b, wrong.size)
                wrong = wrong[np.sign(x[wrong]) != np.sign(a)]
        values[:, column] = x
    return values, redrawn


def draw_chunk(spec: UncertaintySpec, nominal: dict, seed: int, start: int, count: int) -> tuple[dict, int]:
    """Samples ``start`` to ``start + count``: ({path: array (count,)}, redraws among them)."""
    if start < 0 or count < 0:
        raise ValueError("start and count must be >= 0")
    laws = [distribution_of(p, nominal.get(p.path)) for p in spec.parameters]
    stop = start + count
    rows, redraws = [], []
    for j in range(start // BLOCK, math.ceil(stop / BLOCK)):
        values, redrawn = _block(spec, laws, seed, j)
        lo, hi = max(start - j * BLOCK, 0), min(stop - j * BLOCK, BLOCK)
        rows.append(values[lo:hi])
        redraws.append(redrawn[lo:hi])
    table = np.concatenate(rows) if rows else np.empty((0, len(laws)))
    total = int(np.concatenate(redraws).sum()) if redraws else 0
    return {p.path: table[:, i].copy() for i, p in enumerate(spec.parameters)}, total


def draw(spec: UncertaintySpec, nominal: dict, n: int | None = None, seed: int | None = None) -> tuple[dict, int]:
    """All ``n`` samples (default ``spec.samples``) with ``seed`` (default ``spec.seed``): ({path: array}, redraws)."""
    return draw_chunk(spec, nominal, spec.seed if seed is None else seed, 0, spec.samples if n is None else n)


def wilson_interval(passes, n, z: float = 1.959964) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(p, low, high): the proportion passes / n and its Wilson score interval. Vectorised.

    Notes
    -----
    p = x/n;  centre = (p + z^2/(2n)) / (1 + z^2/n);
    half = z / (1 + z^2/n) * sqrt(p (1 - p)/n + z^2/(4 n^2)).
    z = 1.959964 gives the 95 % interval. n = 0 gives NaN (no evidence). The lower bound is exactly 0
    when x = 0 and the upper exactly 1 when x = n (the formula's value, which rounding misses by an ulp).

    References
    ----------
    Wilson, E. B. (1927), Probable inference, the law of succession, and statistical
    inference, J. Am. Stat. Assoc. 22, 209-212. Newcombe, R. G. (1998), Two-sided
    confidence intervals for the single proportion, Statistics in Medicine 17, 857-872
    (method 3, worked examples in Table I).
    """
    x = np.asarray(passes, float)
    n = np.asarray(n, float)
    with np.errstate(invalid="ignore", divide="ignore"):
        p = x / n
        z2 = z * z
        denominator = 1 + z2 / n
        centre = (p + z2 / (2 * n)) / denominator
        half = z / denominator * np.sqrt(np.maximum(p * (1 - p) / n + z2 / (4 * n * n), 0.0))
    # The bounds are exactly 0 at p = 0 and exactly 1 at p = 1 (centre -+ half is that to rounding only).
    low = np.where((x == 0) & (n > 0), 0.0, np.clip(centre - half, 0.0, 1.0))
    high = np.where((x == n) & (n > 0), 1.0, np.clip(centre + half, 0.0, 1.0))
    return p, low + 0.0, high + 0.0
