"""Worst-case search over an uncertainty box (SPEC sections 5 and 6): known corners, and a thin failing
corner that a small Monte Carlo misses and the search finds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stabcheck.envelope.sampling import draw
from stabcheck.envelope.search import POSITIVE_FLOOR, NonFiniteMarginError, search_bounds, worst_case
from stabcheck.io.aircraft_file import load_file
from stabcheck.io.envelope_paths import Context, nominal_values
from stabcheck.io.envelope_spec import Parameter, UncertaintySpec
from tests.conftest import ROOT


def test_a_linear_margin_is_least_at_the_corner_its_signs_point_to():
    """margin = a.x + b over a box: least at x_i = lo_i where a_i > 0, hi_i where a_i < 0 (by hand)."""
    a, b = np.array([2.0, -0.5, 1.0]), 0.3
    bounds = [(-1.0, 1.0), (0.0, 4.0), (10.0, 12.0)]
    shapes = []

    def margin(x):
        shapes.append(x.shape)
        return x @ a + b

    result = worst_case(margin, bounds, seed=2)
    corner = np.array([-1.0, 4.0, 10.0])
    np.testing.assert_allclose(result.x, corner, atol=1e-6)
    assert result.margin == pytest.approx(corner @ a + b, abs=1e-6)
    assert result.found_by == "search" and result.evaluations == sum(s[0] for s in shapes)
    assert all(len(s) == 2 and s[1] == 3 for s in shapes)  # always points (P, k), also when polishing
    assert any(s[0] == 1 for s in shapes) and any(s[0] > 1 for s in shapes)


def test_the_search_finds_a_thin_failing_corner_that_sampling_misses():
    """margin = 1.95 - x1 - x2 on [0, 1]^2 fails only in the corner triangle x1 + x2 > 1.95, of area
    0.05^2 / 2 = 0.00125: 100 samples miss it with probability 0.99875^100 = 0.88 (this seed does)."""
    spec = UncertaintySpec(
        100, 0, (Parameter("a", "uniform", low=0.0, high=1.0), Parameter("b", "uniform", low=0.0, high=1.0))
    )
    samples, _ = draw(spec, {})
    x = np.column_stack([samples["a"], samples["b"]])
    sampled = 1.95 - x.sum(axis=1)
    assert sampled.min() > 0  # sampling says: every sample passes
    worst = x[np.argsort(sampled)[:10]]
    result = worst_case(lambda p: 1.95 - p.sum(axis=1), search_bounds(spec, {}), init=worst, seed=0)
    assert result.failed and result.margin == pytest.approx(-0.05, abs=1e-6)
    np.testing.assert_allclose(result.x, [1.0, 1.0], atol=1e-6)
    assert result.found_by == "search" and result.sampled_margin == pytest.approx(sampled.min())


def test_found_by_sampling_when_a_seed_is_already_the_worst():
    result = worst_case(lambda p: p[:, 0] + p[:, 1], [(0.0, 1.0), (0.0, 1.0)], init=np.array([[0.0, 0.0]]), seed=1)
    assert result.margin == 0.0 and result.found_by == "sampling"


def test_a_non_finite_margin_is_an_error_not_a_silent_pass():
    with pytest.raises(NonFiniteMarginError, match="not a finite number"):
        worst_case(lambda p: np.full(len(p), np.nan), [(0.0, 1.0)], seed=0)


def test_search_bounds_uniform_range_and_normal_three_sigma_clipped_at_the_sign():
    spec = UncertaintySpec(
        10,
        0,
        (
            Parameter("coefficients.Cnb", "uniform", relative=0.2),
            Parameter("coefficients.Clb", "normal", relative=0.5),
            Parameter("coefficients.Cmq", "uniform", low=-12.0, high=-8.0),
            Parameter("derivatives.Nv", "normal", sigma=1.0e5),
            Parameter("V", "normal", sigma=100.0),
        ),
    )
    nominal = {"coefficients.Cnb": 0.07, "coefficients.Clb": -0.074, "derivatives.Nv": 2.0e5, "V": 176.0}
    bounds = search_bounds(spec, nominal)
    assert bounds[0] == pytest.approx((0.056, 0.084))
    assert bounds[1] == pytest.approx((-0.074 * 2.5, 0.0))  # -0.074 - 3 (0.037), clipped at 0 above
    assert bounds[2] == (-12.0, -8.0)
    assert bounds[3] == pytest.approx((0.0, 5.0e5))
    assert bounds[4] == pytest.approx((176.0 * POSITIVE_FLOOR, 476.0))  # V must stay positive


# The Navion lateral data of aircraft/navion.yaml (Nelson 1998, example 5.3), imperial units.
W, G, S, B, A, C, RHO, V = 2750.0, 32.2, 184.0, 33.4, 1048.0, 3530.0, 0.002378, 176.0


def spiral_roots(cnb: np.ndarray, clb: np.ndarray, cnr: np.ndarray | float = -0.125) -> np.ndarray:
    """Spiral roots [1/s] of a stack of lateral 4x4 matrices built here from SPEC section 1.1 (stability
    axes, level, E = 0) and Etkin & Reid Table 4.5: the real root nearest zero of each."""
    m, h, k = W / G, RHO * V * S / 2, RHO * V * S / 4
    n = len(cnb)
    K = np.zeros((n, 4, 4))
    K[:, 0, 0], K[:, 0, 2], K[:, 0, 3] = h * -0.564 / m, -V, G
    K[:, 1, 0], K[:, 1, 1], K[:, 1, 2] = h * B * clb / A, k * B * B * -0.410 / A, k * B * B * 0.107 / A
    K[:, 2, 0], K[:, 2, 1], K[:, 2, 2] = h * B * cnb / C, k * B * B * -0.0575 / C, k * B * B * cnr / C
    K[:, 3, 1] = 1.0
    roots = np.linalg.eigvals(K)
    score = np.where(np.abs(roots.imag) < 1e-9, np.abs(roots.real), np.inf)
    return roots.real[np.arange(n), np.argmin(score, axis=1)]


def spiral_margin(x: np.ndarray) -> np.ndarray:
    """SPEC section 6: ln 2 / 20 - lambda_spiral [1/s]; x is (P, 2) = (Cnb, Clb)."""
    return math.log(2) / 20 - spiral_roots(x[:, 0], x[:, 1])


def test_the_spiral_worst_case_is_the_corner_of_most_weathercock_and_least_dihedral():
    """Spiral divergence grows with Cnb and with Clb -> 0 (Lv Nr - Lr Nv falls, notes eq. 13): the worst
    corner of the box is (Cnb max, Clb max). The box is checked to be monotone on a 21 x 21 grid here."""
    bounds = [(0.05, 0.12), (-0.10, -0.01)]
    grid = np.array([(n, d) for n in np.linspace(*bounds[0], 21) for d in np.linspace(*bounds[1], 21)])
    margins = spiral_margin(grid)
    np.testing.assert_allclose(grid[np.argmin(margins)], [0.12, -0.01])
    result = worst_case(spiral_margin, bounds, seed=0)
    np.testing.assert_allclose(result.x, [0.12, -0.01], atol=1e-6)
    assert result.margin == pytest.approx(margins.min(), abs=1e-9)
    assert result.failed  # at that corner the spiral doubles in under 20 s


def test_the_uncertain_navion_example_fails_only_at_a_corner_the_search_finds():
    """aircraft/navion-uncertain.yaml: its 10 000 samples all pass the spiral rule (margin > 0, computed here
    from the 4x4 matrix), while the search, seeded with the 20 worst, finds the failing corner
    (Cnb, Clb, Cnr) = (1.3 x 0.0701, 0.3 x -0.074, 0.7 x -0.125), where the spiral doubles in under 20 s."""
    aircraft = load_file(ROOT / "aircraft" / "navion-uncertain.yaml")
    condition = aircraft.conditions[0]
    source = condition.envelope
    spec = source.envelope.uncertainty
    assert spec.names == ("coefficients.Cnb", "coefficients.Clb", "coefficients.Cnr")
    nominal = nominal_values(source.mapping, spec.names, Context(source.units, source.mass, source.reference))
    samples, _ = draw(spec, nominal)
    x = np.column_stack([samples[name] for name in spec.names])

    def margin(points):
        return math.log(2) / 20 - spiral_roots(points[:, 0], points[:, 1], points[:, 2])

    sampled = margin(x)
    assert sampled.min() > 0
    result = worst_case(margin, search_bounds(spec, nominal), init=x[np.argsort(sampled)[:20]], seed=0)
    corner = [0.0701 * 1.3, -0.074 * 0.3, -0.125 * 0.7]
    np.testing.assert_allclose(result.x, corner, rtol=1e-6)
    assert result.failed and result.found_by == "search"
    assert math.log(2) / spiral_roots(*(np.array([c]) for c in corner))[0] == pytest.approx(19.74, abs=0.01)


# --- worst_cases: many searches, their points evaluated together ---------------------------------------------------


def _spiral_searches():
    """Twelve searches of the spiral margin (spiral_margin, roots of 4x4 matrices) over boxes of (Cnb, Clb), some
    seeded, with their own seeds, iterations and populations: each margin a function of its own box's shift."""
    rng = np.random.default_rng(7)
    searches, shifts = [], []
    for n in range(12):
        lo_n, lo_l = 0.04 + 0.005 * n, -0.12 + 0.004 * n
        bounds = [(lo_n, lo_n + 0.06), (lo_l, lo_l + 0.09)]
        init = None if n % 3 == 0 else np.column_stack([rng.uniform(*bounds[0], 8), rng.uniform(*bounds[1], 8)])
        searches.append({"bounds": bounds, "init": init, "seed": n, "maxiter": 10 + n, "popsize": 5 + n % 4})
        shifts.append(1e-3 * n)
    return searches, shifts


def test_searches_run_together_find_what_each_finds_alone():
    """worst_cases gives every search the result worst_case gives it alone (margin, x, found_by and evaluations
    exactly), while each call evaluates the points of several searches together (fewer calls than searches'
    calls), always in the order of the searches."""
    from stabcheck.envelope.search import worst_cases

    searches, shifts = _spiral_searches()
    alone_calls = []

    def alone_margin(x, s):
        alone_calls.append(len(x))
        return spiral_margin(x) + s

    alone = [
        worst_case(lambda x, s=s: alone_margin(x, s), **search) for search, s in zip(searches, shifts, strict=True)
    ]
    calls = []

    def evaluate(requests):
        calls.append([i for i, _ in requests])
        return [spiral_margin(x) + shifts[i] for i, x in requests]

    together = worst_cases(evaluate, searches, threads=5)
    for a, b in zip(alone, together, strict=True):
        assert (a.margin, a.found_by, a.evaluations) == (b.margin, b.found_by, b.evaluations)
        assert a.sampled_margin == b.sampled_margin
        np.testing.assert_array_equal(a.x, b.x)
    assert all(c == sorted(c) for c in calls)
    assert max(len(c) for c in calls) == 5  # at most `threads` searches at once, and that many at once
    assert len(calls) < len(alone_calls) / 3


def test_an_error_of_the_evaluation_or_of_a_search_stops_every_search_and_is_raised():
    from stabcheck.envelope.search import worst_cases

    searches, _ = _spiral_searches()
    seen = []

    def failing(requests):
        seen.append(len(requests))
        if len(seen) == 3:
            raise ZeroDivisionError("the engine failed")
        return [spiral_margin(x) for _, x in requests]

    with pytest.raises(ZeroDivisionError, match="the engine failed"):
        worst_cases(failing, searches, threads=4)
    assert len(seen) == 3  # nothing evaluated after the error

    def not_finite(requests):  # the fourth search's margin is NaN: NonFiniteMarginError from its worst_case
        return [np.full(len(x), np.nan) if i == 3 else spiral_margin(x) for i, x in requests]

    with pytest.raises(NonFiniteMarginError):
        worst_cases(not_finite, searches, threads=4)
    assert worst_cases(failing, [], threads=4) == []
