"""Mode shapes (SPEC section 1.5): normalised eigenvectors and the usual ratios."""

from __future__ import annotations

import cmath
import math
from pathlib import Path

import numpy as np
import pytest

from stabcheck.io.aircraft_file import load_file
from stabcheck.physics import equations, shapes
from stabcheck.physics.analysis import analyse

REFERENCE = Path(__file__).parent / "data" / "reference"
NAVION = Path(__file__).parent / "data" / "patterns" / "overdamped-short-period.yaml"


def _condition(path):
    return load_file(path).conditions[0]


def test_largest_component_is_one_at_zero_phase():
    shape = shapes.normalised_components([0.5j, -2.0, 1.0, 0.0], [1, 1, 1, 1], ("a", "b", "c", "d"))
    assert shape["b"].magnitude == 1 and shape["b"].phase == 0
    assert shape["a"].magnitude == pytest.approx(0.25) and shape["a"].phase == pytest.approx(-90)
    assert shape["c"].phase == pytest.approx(180)


def test_kinematic_identities_hold_in_every_mode():
    # theta' = q and phi' = p (level stability axes): q/theta = p/phi = lambda exactly (SPEC 1.1).
    analysis = analyse(_condition(NAVION))
    for name, mode in analysis.modes.items():
        s, z = mode.shape, mode.shape.eigenvalue
        if name in ("phugoid", "short_period"):
            top, bottom, length = "q c/2V", "theta", 5.7
        else:
            top, bottom, length = "p b/2V", "phi", 33.4
        ratio = s.components[top].magnitude / s.components[bottom].magnitude
        assert ratio == pytest.approx(abs(z) * length / (2 * 176.0), rel=1e-9), name
        phase = s.components[top].phase - s.components[bottom].phase
        assert cmath.exp(1j * math.radians(phase)) == pytest.approx(z / abs(z), abs=1e-9), name


def test_phi_over_beta_matches_the_rolling_moment_equation():
    # With E = 0 and Lr = 0 the roll equation gives phi/v = Lv / (A lambda^2 - Lp lambda) exactly,
    # so phi/beta = V Lv / (A lambda^2 - Lp lambda) (SPEC 1.1, lateral equations).
    d = {"Yv": -0.25, "Yp": 0.0, "Yr": 0.0, "Lv": -0.09, "Lp": -8.0, "Lr": 0.0, "Nv": 0.05, "Np": -0.3, "Nr": -0.6}
    m, A, C, V = 1.0, 1.0, 1.5, 100.0
    matrices = equations.lateral_matrices(d, m, A, C, 0.0, V, 0.0, 0.0, 9.81)
    values, vectors = equations.eigen(equations.state_matrix(*matrices))
    for z, vector in zip(values, vectors.T, strict=False):
        expected = V * d["Lv"] / (A * z * z - d["Lp"] * z)
        assert shapes.phi_over_beta(vector, V) == pytest.approx(expected, rel=1e-9)


def test_phugoid_speed_over_pitch_is_lanchesters_for_the_747():
    # Lanchester's phugoid: u' = -g theta (X equation, drag and Xw neglected), so with lambda ~ j omega
    # (u/V)/theta = -g / (V lambda) = g/(V omega) at +90 deg. 747 (Etkin & Reid Table 6.1):
    # g/(V omega) = 9.81 / (235.9 * 0.0672) = 0.619. Tolerance 5 % and 5 deg: Xu and Xw are not zero.
    analysis = analyse(_condition(REFERENCE / "etkin-747-cruise.yaml"))
    ratio = analysis.modes["phugoid"].shape.ratios["u/V per theta"]
    omega = analysis.modes["phugoid"].exact.period and 2 * math.pi / analysis.modes["phugoid"].exact.period
    assert ratio.magnitude == pytest.approx(9.80665 / (235.9 * omega), rel=0.05)
    assert ratio.phase == pytest.approx(90, abs=5)


def test_dutch_roll_shape_carries_phi_over_beta_for_other_rules():
    analysis = analyse(_condition(REFERENCE / "etkin-747-cruise.yaml"))
    shape = analysis.modes["dutch_roll"].shape
    direct = shapes.phi_over_beta(analysis.lateral.vectors[:, analysis.modes["dutch_roll"].indices[0]], 235.9)
    assert shape.ratios["phi/beta"].magnitude == pytest.approx(abs(direct), rel=1e-12)
    assert shape.ratios["phi/beta"].magnitude == pytest.approx(
        shape.components["phi"].magnitude / shape.components["beta"].magnitude, rel=1e-12
    )
    assert np.isfinite(shape.ratios["phi/beta"].phase)
