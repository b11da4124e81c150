"""Analytic round trips: systems built from chosen omega_n, zeta and real roots are recovered.

Definitions checked (SPEC section 1.5): omega_n = |lambda|, zeta = -sigma/omega_n,
T = 2 pi/omega_d, time to half ln2/(-sigma), time to double ln2/sigma, tau = -1/lambda.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from stabcheck.physics import equations
from stabcheck.physics.characteristics import characteristics_row, characteristics_stack
from stabcheck.physics.identification import identify_lateral, identify_longitudinal

RTOL = 1e-9  # eigen-decomposition of a well-conditioned 4x4 system


def characteristics(roots):
    """The Characteristics of one mode's roots: row 0 of characteristics_stack on a one-row stack."""
    return characteristics_row(characteristics_stack(np.array([roots], complex)), 0)


def pair(omega_n, zeta):
    sigma = -zeta * omega_n
    omega_d = omega_n * math.sqrt(1 - zeta * zeta)
    return [[sigma, omega_d], [-omega_d, sigma]]


def system(blocks, seed=1):
    """A 4x4 state matrix similar to the block-diagonal one built from ``blocks``."""
    diagonal = np.zeros((4, 4))
    i = 0
    for given in blocks:
        block = np.atleast_2d(given)
        n = block.shape[0]
        diagonal[i : i + n, i : i + n] = block
        i += n
    transform = np.random.default_rng(seed).normal(size=(4, 4)) + 3 * np.eye(4)
    return transform @ diagonal @ np.linalg.inv(transform)


@pytest.mark.parametrize("zeta_ph, zeta_sp", [(0.05, 0.4), (-0.03, 0.6), (0.0001, -0.2)])
def test_two_pairs_recovered_with_sign(zeta_ph, zeta_sp):
    state = system([pair(0.07, zeta_ph), pair(3.0, zeta_sp)])
    roots, vectors = equations.eigen(state)
    assignment = identify_longitudinal(roots, vectors)
    ph = characteristics([roots[i] for i in assignment.modes["phugoid"]])
    sp = characteristics([roots[i] for i in assignment.modes["short_period"]])
    for mode, omega_n, zeta in ((ph, 0.07, zeta_ph), (sp, 3.0, zeta_sp)):
        assert mode.natural_frequency == pytest.approx(omega_n, rel=RTOL)
        assert mode.damping_ratio == pytest.approx(zeta, rel=1e-7, abs=1e-12)
        omega_d = omega_n * math.sqrt(1 - zeta * zeta)
        assert mode.period == pytest.approx(2 * math.pi / omega_d, rel=RTOL)
        sigma = -zeta * omega_n
        if sigma < 0:
            assert mode.time_to_half == pytest.approx(math.log(2) / -sigma, rel=1e-7)
            assert mode.time_to_double is None
        else:
            assert mode.time_to_double == pytest.approx(math.log(2) / sigma, rel=1e-7)
            assert mode.time_to_half is None
        assert mode.time_constant is None


@pytest.mark.parametrize("roll, spiral", [(-1.5, -0.01), (-2.0, 0.05), (0.3, -0.02)])
def test_real_roots_recovered_with_sign(roll, spiral):
    state = system([pair(1.2, 0.1), [[roll]], [[spiral]]], seed=3)
    roots, vectors = equations.eigen(state)
    assignment = identify_lateral(roots, vectors)
    dr = characteristics([roots[i] for i in assignment.modes["dutch_roll"]])
    rs = characteristics([roots[i] for i in assignment.modes["roll_subsidence"]])
    sm = characteristics([roots[i] for i in assignment.modes["spiral"]])
    assert dr.natural_frequency == pytest.approx(1.2, rel=RTOL)
    assert dr.damping_ratio == pytest.approx(0.1, rel=1e-7)
    for mode, value in ((rs, roll), (sm, spiral)):
        assert mode.eigenvalues[0].real == pytest.approx(value, rel=RTOL)
        assert mode.damping_ratio is None and mode.natural_frequency is None and mode.period is None
        if value < 0:
            assert mode.time_constant == pytest.approx(-1 / value, rel=RTOL)
            assert mode.time_to_half == pytest.approx(math.log(2) / -value, rel=RTOL)
        else:
            assert mode.time_constant is None
            assert mode.time_to_double == pytest.approx(math.log(2) / value, rel=RTOL)


def test_real_root_has_no_damping_ratio():
    """python-control's damp prints zeta = 1 for every real pole; stabcheck reports none."""
    c = characteristics([-0.5])
    assert c.damping_ratio is None and c.natural_frequency is None
    assert c.time_constant == pytest.approx(2.0)


def test_two_real_roots_describe_the_slowest():
    c = characteristics([-0.2, 0.01])
    assert c.time_to_double == pytest.approx(math.log(2) / 0.01)
    assert c.max_real_part == pytest.approx(0.01)
    assert c.period is None


def test_stacks_of_conditions_give_stacks_of_roots():
    """dynamics takes arrays of flight conditions: n conditions -> (n, 4, 4)."""
    d = {k: np.zeros(3) for k in equations.LONGITUDINAL_KEYS}
    d.update(
        Xu=np.full(3, -0.02),
        Zu=np.full(3, -0.2),
        Zw=np.full(3, -1.0),
        Mw=np.array([-1.0, -2.0, -4.0]),
        Mq=np.full(3, -1.0),
    )
    mass, stiffness = equations.longitudinal_matrices(d, m=1.0, B=1.0, U0=100.0, W0=0.0, theta0=0.0, g=9.81)
    assert mass.shape == stiffness.shape == (3, 4, 4)
    roots, _ = equations.eigen(equations.state_matrix(mass, stiffness))
    assert roots.shape == (3, 4)
    fastest = np.max(np.abs(roots), axis=1)
    assert np.all(np.diff(fastest) > 0)  # a stiffer pitch spring gives a faster short period
