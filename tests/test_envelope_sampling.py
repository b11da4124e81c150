"""Monte Carlo samples and Wilson intervals (SPEC section 5): repeatable, chunk-independent, counted redraws,
and a probability with a known answer through the existing per-condition engine."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from stabcheck.engine import check_conditions
from stabcheck.envelope.sampling import BLOCK, distribution_of, draw, draw_chunk, wilson_interval
from stabcheck.io import forms
from stabcheck.io.aircraft_file import load_text
from stabcheck.io.envelope_spec import Parameter, UncertaintySpec

SPEC = UncertaintySpec(
    samples=20_000,
    seed=3,
    parameters=(
        Parameter("coefficients.Cnb", "uniform", relative=0.2),
        Parameter("coefficients.Clb", "normal", relative=0.8),
        Parameter("coefficients.Cmq", "uniform", low=-12.0, high=-8.0),
        Parameter("derivatives.Nv", "normal", sigma=2.0e4),
    ),
)
NOMINAL = {"coefficients.Cnb": 0.0701, "coefficients.Clb": -0.074, "coefficients.Cmq": -9.96, "derivatives.Nv": 2.1e5}


def test_the_same_seed_gives_the_same_samples_and_another_seed_others():
    a, ra = draw(SPEC, NOMINAL)
    b, rb = draw(SPEC, NOMINAL)
    c, _ = draw(SPEC, NOMINAL, seed=4)
    for path in a:
        np.testing.assert_array_equal(a[path], b[path])
        assert not np.array_equal(a[path], c[path])
    assert ra == rb


@pytest.mark.parametrize("chunk", [1_000, BLOCK, 7_777, 20_000])
def test_chunking_never_changes_a_sample_or_the_redraw_count(chunk):
    whole, redrawn = draw(SPEC, NOMINAL)
    parts, counts = [], 0
    for start in range(0, SPEC.samples, chunk):
        part, count = draw_chunk(SPEC, NOMINAL, SPEC.seed, start, min(chunk, SPEC.samples - start))
        parts.append(part)
        counts += count
    for path in whole:
        np.testing.assert_array_equal(np.concatenate([p[path] for p in parts]), whole[path])
    assert counts == redrawn
    odd, _ = draw_chunk(SPEC, NOMINAL, SPEC.seed, 12_345, 3)  # any slice, across no boundary or one
    np.testing.assert_array_equal(odd["coefficients.Cnb"], whole["coefficients.Cnb"][12_345:12_348])


def test_sign_changing_normal_draws_are_redrawn_and_counted():
    """sigma = 0.8 |nominal|: a draw changes sign with probability q = Phi(-1/0.8) = 0.105650 (normal table);
    draws until the sign holds are geometric, so the expected redraws per sample are q / (1 - q) = 0.118130."""
    spec = UncertaintySpec(100_000, 11, (Parameter("coefficients.Clb", "normal", relative=0.8),))
    samples, redrawn = draw(spec, {"coefficients.Clb": -0.074})
    x = samples["coefficients.Clb"]
    assert np.all(x < 0)
    q = 0.5 * math.erfc(1 / 0.8 / math.sqrt(2))
    assert q == pytest.approx(0.105650, abs=1e-6)
    expected = spec.samples * q / (1 - q)
    assert redrawn == pytest.approx(expected, rel=4 * math.sqrt(expected) / expected)  # 4 standard deviations
    none, zero = draw(UncertaintySpec(1000, 0, (Parameter("V", "normal", sigma=1.0),)), {"V": 176.0})
    assert zero == 0 and np.all(none["V"] > 0)


def test_each_distribution_has_its_range_and_moments():
    samples, _ = draw(SPEC, NOMINAL)
    cnb = samples["coefficients.Cnb"]
    assert cnb.min() >= 0.0701 * 0.8 and cnb.max() <= 0.0701 * 1.2
    assert cnb.mean() == pytest.approx(0.0701, rel=0.01)
    cmq = samples["coefficients.Cmq"]
    assert cmq.min() >= -12 and cmq.max() <= -8
    assert cmq.std() == pytest.approx(4 / math.sqrt(12), rel=0.02)  # uniform: (b - a) / sqrt(12)
    nv = samples["derivatives.Nv"]  # 10.5 sigma from zero: no redraw, plain normal
    assert nv.mean() == pytest.approx(2.1e5, abs=4 * 2e4 / math.sqrt(SPEC.samples))
    assert nv.std() == pytest.approx(2e4, rel=0.02)
    assert distribution_of(Parameter("x", "uniform", relative=0.5), -2.0) == ("uniform", -3.0, -1.0)


def test_wilson_interval_reproduces_newcombes_worked_examples():
    """Newcombe (1998), Statistics in Medicine 17, 857-872, Table I, method 3 (Wilson score, no continuity
    correction), to the 4 decimals printed: 81/263, 15/148, 0/20 and 1/29."""
    passes = np.array([81, 15, 0, 1])
    n = np.array([263, 148, 20, 29])
    p, low, high = wilson_interval(passes, n)
    np.testing.assert_allclose(p, passes / n)
    np.testing.assert_allclose(low, [0.2553, 0.0624, 0.0, 0.0061], atol=5e-5)
    np.testing.assert_allclose(high, [0.3662, 0.1605, 0.1611, 0.1718], atol=5e-5)
    _, low_r, high_r = wilson_interval(n - passes, n)  # the interval of 1 - p is the mirror image
    np.testing.assert_allclose(low_r, 1 - high, atol=1e-12)
    np.testing.assert_allclose(high_r, 1 - low, atol=1e-12)
    assert np.isnan(wilson_interval(0, 0)[1])


@pytest.mark.parametrize("n", [1, 2, 3, 7, 20, 49, 100, 263, 1000, 10_000, 123_457, 10**8])
def test_wilson_bounds_are_exactly_0_and_1_at_the_ends(n):
    """At p = 1 the Wilson upper bound is (p + z^2/2n + z^2/2n) / (1 + z^2/n) = 1 exactly, at p = 0 the lower
    bound 0 exactly (issue 23.7): never one ulp inside, whatever n; the other bound stays inside (0, 1)."""
    p, low, high = wilson_interval(np.array([n, 0]), np.array([n, n]))
    assert p.tolist() == [1.0, 0.0]
    assert high[0] == 1.0 and low[1] == 0.0
    assert 0.0 < low[0] < 1.0 and 0.0 < high[1] < 1.0
    assert str(low[1]) == "0.0"  # not -0.0


NAVION_LATERAL = """stabcheck: 1
aircraft: Navion, lateral
units: imperial
reference: {S: 184.0, c: 5.7, b: 33.4}
mass: {W: 2750.0, A: 1048.0, B: 3000.0, C: 3530.0}
conditions:
  - name: sea level 176 ft/s
    V: 176.0
    rho: 0.002378
    g: 32.2
    coefficients: {CYb: -0.564, Clb: -0.074, Cnb: 0.0701, Clp: -0.410, Cnp: -0.0575, Clr: 0.107, Cnr: -0.125}
"""


def spiral_root(clb: float) -> float:
    """The spiral root [1/s] of the Navion's lateral 4x4 matrix, written here from SPEC section 1.1
    (stability axes, level flight, E = 0) and Etkin & Reid Table 4.5: the real root nearest zero."""
    W, g, S, b, A, C, rho, V = 2750.0, 32.2, 184.0, 33.4, 1048.0, 3530.0, 0.002378, 176.0
    m, h, k = W / g, rho * V * S / 2, rho * V * S / 4
    Yv, Lv, Nv = h * -0.564, h * b * clb, h * b * 0.0701
    Lp, Lr, Np, Nr = (k * b * b * c for c in (-0.410, 0.107, -0.0575, -0.125))
    K = np.array([[Yv / m, 0, -V, g], [Lv / A, Lp / A, Lr / A, 0], [Nv / C, Np / C, Nr / C, 0], [0, 1, 0, 0]])
    roots = np.linalg.eigvals(K)
    real = roots[np.abs(roots.imag) < 1e-9].real
    return float(real[np.argmin(np.abs(real))])


@pytest.mark.parametrize("samples, tolerance", [(1000, 0.05), pytest.param(10_000, 0.02, marks=pytest.mark.slow)])
def test_probability_of_a_rule_with_a_known_answer(samples, tolerance):
    """Clb uniform on [-0.03, 0]: the spiral doubles in under 20 s (lambda > ln2/20) above a Clb found here by
    bisection on the exact roots; P(pass) is the fraction of the range below it. 10 000 samples (1 000 in the
    default run), each a condition of one stack checked by the engine; the true fraction must lie in the Wilson interval
    and within 0.02 (0.05 for 1 000 samples: the standard error is at most 0.016, so 3 sigma)."""
    limit = math.log(2) / 20
    lo, hi = -0.03, 0.0
    assert spiral_root(lo) < limit < spiral_root(hi)
    a, b = lo, hi
    for _ in range(60):
        mid = (a + b) / 2
        a, b = (mid, b) if spiral_root(mid) < limit else (a, mid)
    true_fraction = (a - lo) / (hi - lo)
    spec = UncertaintySpec(samples, 5, (Parameter("coefficients.Clb", "uniform", low=lo, high=hi),))
    samples, _ = draw(spec, {})
    nominal = load_text(NAVION_LATERAL).conditions[0]
    coefficients = {"CYb": -0.564, "Cnb": 0.0701, "Clp": -0.410, "Cnp": -0.0575, "Clr": 0.107, "Cnr": -0.125}
    conditions = [
        dataclasses.replace(
            nominal,
            lateral=forms.coefficients_lateral(
                {**coefficients, "Clb": float(clb)}, nominal.rho, nominal.V, 184.0, 33.4
            ),
        )
        for clb in samples["coefficients.Clb"]
    ]
    passes = sum(
        next(c for c in result.checks if c.rule == "spiral-time-to-double").passed is True
        for result in check_conditions(conditions)
    )
    p, low, high = wilson_interval(passes, spec.samples)
    assert low <= true_fraction <= high
    assert abs(p - true_fraction) < tolerance
    assert 0.5 < true_fraction < 0.7  # the boundary is inside the range, near Clb = -0.012
