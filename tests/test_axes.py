"""Body axes to stability axes (SPEC section 1.4).

The exact eigenvalues must be identical in both axes: the same physical motion
written in two frames. Property-tested on generated aircraft and incidences.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stabcheck.physics import axes, equations

SLUG_FT2 = 1.3558179483  # kg m^2 per slug ft^2


def test_747_product_of_inertia_heffley_jewell_to_etkin():
    """Heffley & Jewell (CR-2144) body axes, M0.8 40 000 ft, alpha0 = 4.6 deg: Ix = 18.2e6,
    Iz = 49.7e6, Ixz = +970 056 slug ft^2. Etkin & Reid Table 6.6 (stability axes): Ix = 2.47e7,
    Iz = 6.73e7, Ixz = -2.12e6 kg m^2. Tolerance 1 % (the published values carry 3 figures)."""
    zero = dict.fromkeys(equations.LATERAL_KEYS, 0.0)
    _, A, C, E = axes.lateral_to_stability(zero, 18.2e6, 49.7e6, 970056.0, math.radians(4.6))
    assert float(A) * SLUG_FT2 == pytest.approx(2.47e7, rel=0.01)
    assert float(C) * SLUG_FT2 == pytest.approx(6.73e7, rel=0.01)
    assert float(E) * SLUG_FT2 == pytest.approx(-2.12e6, rel=0.01)


def test_body_mwdot_alone_becomes_mwdot_and_mudot():
    """SPEC 1.4: a body-axis Mwdot alone gives Mwdot_s = Mwdot cos a and Mudot_s = Mwdot sin a."""
    d = dict.fromkeys(equations.LONGITUDINAL_KEYS, 0.0)
    d["Mwdot"] = -2.0
    a = math.radians(10.0)
    s = axes.longitudinal_to_stability(d, a)
    assert float(s["Mwdot"]) == pytest.approx(-2.0 * math.cos(a))
    assert float(s["Mudot"]) == pytest.approx(-2.0 * math.sin(a))


def test_rotation_by_zero_changes_nothing():
    rng = np.random.default_rng(0)
    d = {k: float(rng.normal()) for k in equations.LONGITUDINAL_KEYS}
    s = axes.longitudinal_to_stability(d, 0.0)
    assert {k: float(v) for k, v in s.items()} == pytest.approx(d)


# A light aircraft's body-axis derivatives (SI, m = 1000 kg, V = 100 m/s), each scaled by a factor
# the test draws, so every generated aircraft is physical and its roots distinct.
BASE_LONGITUDINAL = {
    "Xu": -40.0,
    "Xw": 60.0,
    "Xq": -200.0,
    "Xudot": -5.0,
    "Xwdot": 8.0,
    "Zu": -400.0,
    "Zw": -2500.0,
    "Zq": -4000.0,
    "Zudot": 6.0,
    "Zwdot": -40.0,
    "Mu": 10.0,
    "Mw": -900.0,
    "Mq": -9000.0,
    "Mudot": -2.0,
    "Mwdot": -60.0,
}
BASE_LATERAL = {
    "Yv": -300.0,
    "Yp": -100.0,
    "Yr": 400.0,
    "Lv": -500.0,
    "Lp": -20000.0,
    "Lr": 4000.0,
    "Nv": 600.0,
    "Np": -1500.0,
    "Nr": -5000.0,
}
factor = st.floats(0.5, 2.0)


@settings(max_examples=60, deadline=None)
@given(
    alpha_deg=st.floats(-15.0, 25.0),
    gamma_deg=st.floats(-10.0, 10.0),
    lon=st.lists(factor, min_size=15, max_size=15),
    lat=st.lists(factor, min_size=9, max_size=9),
    inertia=st.tuples(st.floats(0.5, 2.0), st.floats(1.0, 4.0), st.floats(-0.3, 0.3)),
)
def test_exact_eigenvalues_identical_in_body_and_stability_axes(alpha_deg, gamma_deg, lon, lat, inertia):
    m, V, g, B = 1000.0, 100.0, 9.81, 5000.0
    A, C = inertia[0] * 2000.0, inertia[1] * 4000.0
    E = inertia[2] * 2000.0
    dl = {k: BASE_LONGITUDINAL[k] * f for k, f in zip(equations.LONGITUDINAL_KEYS, lon, strict=False)}
    dt = {k: BASE_LATERAL[k] * f for k, f in zip(equations.LATERAL_KEYS, lat, strict=False)}
    a, gam = math.radians(alpha_deg), math.radians(gamma_deg)
    U0, W0 = V * math.cos(a), V * math.sin(a)

    body = equations.state_matrix(*equations.longitudinal_matrices(dl, m, B, U0, W0, a + gam, g))
    ds = axes.longitudinal_to_stability(dl, a)
    stab = equations.state_matrix(*equations.longitudinal_matrices(ds, m, B, V, 0.0, gam, g))
    assert np.allclose(
        np.sort_complex(np.linalg.eigvals(body)), np.sort_complex(np.linalg.eigvals(stab)), rtol=1e-8, atol=1e-10
    )

    body = equations.state_matrix(*equations.lateral_matrices(dt, m, A, C, E, U0, W0, a + gam, g))
    ds, As, Cs, Es = axes.lateral_to_stability(dt, A, C, E, a)
    stab = equations.state_matrix(*equations.lateral_matrices(ds, m, As, Cs, Es, V, 0.0, gam, g))
    assert np.allclose(
        np.sort_complex(np.linalg.eigvals(body)), np.sort_complex(np.linalg.eigvals(stab)), rtol=1e-8, atol=1e-10
    )


def test_nt33a_dutch_roll_needs_the_w0_and_tan_theta_terms():
    """Heffley & Jewell CR-2144 NT-33A FC1: Dutch-roll damping 0.0609 (tests/data/reference).
    Leaving out the W0 and tan(theta0) terms of the body-axis lateral equations gives about 0.028."""
    from stabcheck.io.aircraft_file import load_file
    from stabcheck.physics.analysis import analyse
    from tests.conftest import REFERENCE

    condition = load_file(REFERENCE / "nt33a-approach.yaml").conditions[0]
    assert analyse(condition).modes["dutch_roll"].exact.damping_ratio == pytest.approx(0.0609, rel=0.01)
    mass = condition.mass
    wrong = equations.lateral_matrices(
        condition.lateral, mass.m, mass.A, mass.C, mass.E, condition.V, 0.0, 0.0, condition.g
    )
    roots = np.linalg.eigvals(equations.state_matrix(*wrong))
    pair = max(roots, key=lambda z: z.imag)
    assert -pair.real / abs(pair) == pytest.approx(0.028, abs=0.004)
