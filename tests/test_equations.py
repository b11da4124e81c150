"""equations.state_matrix: M^-1 K by the adjugate of the 3 x 3 block (physics/equations.py).

Expected values come from numpy.linalg.solve (LAPACK's LU with partial pivoting), an independent
implementation: the two agree to rounding on stabcheck's mass matrices, which are well conditioned
(m, B, A, C dominate the acceleration derivatives and E). The published roots of the reference aircraft
through this state matrix are tested in tests/test_reference.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from stabcheck.io.aircraft_file import load_file
from stabcheck.physics import equations, statespace
from tests.conftest import REFERENCE


def _random_matrices(n: int, seed: int):
    rng = np.random.default_rng(seed)
    lon = {k: rng.normal(0, 50, n) for k in equations.LONGITUDINAL_KEYS}
    lat = {k: rng.normal(0, 50, n) for k in equations.LATERAL_KEYS}
    m, A, B, C = (rng.uniform(100, 1e4, n) for _ in range(4))
    E = rng.uniform(-0.5, 0.5, n) * np.sqrt(A * C)
    U0, W0, theta0, g = rng.uniform(50, 250, n), rng.uniform(-20, 20, n), rng.uniform(-0.3, 0.3, n), 9.81
    return (
        equations.longitudinal_matrices(lon, m, B, U0, W0, theta0, g),
        equations.lateral_matrices(lat, m, A, C, E, U0, W0, theta0, g),
    )


@pytest.mark.parametrize("motion", [0, 1])
def test_state_matrix_is_lapacks_solve_to_rounding(motion):
    mass, stiffness = _random_matrices(5000, seed=3)[motion]
    got, expected = equations.state_matrix(mass, stiffness), np.linalg.solve(mass, stiffness)
    scale = np.abs(expected).max(axis=(1, 2), keepdims=True)
    assert np.all(np.abs(got - expected) <= 1e-13 * scale)
    np.testing.assert_array_equal(got[:, 3], stiffness[:, 3])  # the kinematic row is K's own


@pytest.mark.parametrize("name", ["etkin-747-cruise.yaml", "nt33a-approach.yaml", "navion-nelson.yaml"])
def test_state_matrices_of_the_reference_aircraft(name):
    """The published cases (SI and imperial, stability and body axes) to 1e-14 of each matrix's largest entry."""
    c = load_file(REFERENCE / name).conditions[0]
    U0, W0, theta0 = c.V * np.cos(c.alpha0), c.V * np.sin(c.alpha0), c.alpha0 + c.gamma0
    mass = c.mass
    pairs = [
        equations.longitudinal_matrices(c.longitudinal, mass.m, mass.B, U0, W0, theta0, c.g),
        equations.lateral_matrices(c.lateral, mass.m, mass.A, mass.C, mass.E, U0, W0, theta0, c.g),
    ]
    for (M, K), (A, _, _) in zip(pairs, statespace.state_matrices(c).values(), strict=True):
        expected = np.linalg.solve(M, K)
        np.testing.assert_array_equal(A, equations.state_matrix(M, K))  # what export writes is the engine's
        assert np.abs(A - expected).max() <= 1e-14 * np.abs(expected).max()


def test_a_row_alone_gives_the_bits_it_gives_in_a_stack():
    for mass, stiffness in _random_matrices(777, seed=5):
        stacked = equations.state_matrix(mass, stiffness)
        for k in (0, 1, 400, 776):
            np.testing.assert_array_equal(equations.state_matrix(mass[k], stiffness[k]), stacked[k])


def test_a_singular_block_raises_as_lapack_does_and_a_row_alone_as_it_does():
    mass, stiffness = _random_matrices(4, seed=7)[0]
    mass[2, 1, :2] = mass[2, 0, :2]  # rows 0 and 1 of the block equal: det(M3) = 0 (to rounding)
    with pytest.raises(np.linalg.LinAlgError) as expected:
        np.linalg.solve(mass[2], stiffness[2])
    for given in (mass, mass[2]):
        with pytest.raises(np.linalg.LinAlgError) as got:
            equations.state_matrix(given, stiffness[: len(given)] if given.ndim == 3 else stiffness[2])
        assert str(got.value) == str(expected.value)
    others = [0, 1, 3]
    np.testing.assert_allclose(
        equations.state_matrix(mass[others], stiffness[others]),
        np.linalg.solve(mass[others], stiffness[others]),
        rtol=1e-12,
    )


def test_a_near_singular_block_is_solved_by_lapack():
    mass, stiffness = _random_matrices(3, seed=8)[1]
    A, E = mass[1, 1, 1], -mass[1, 1, 2]
    mass[1, 2, 2] = E * E / A * (1 + 1e-11)  # C just above E^2 / A: det(M3) near 0, Cramer's rule loses digits
    got = equations.state_matrix(mass, stiffness)
    assert np.isfinite(got).all()
    np.testing.assert_array_equal(got[1], np.linalg.solve(mass[1], stiffness[1]))


def test_a_mass_matrix_of_another_form_is_solved_by_lapack():
    general = np.eye(4) + 0.1 * np.arange(16.0).reshape(4, 4)  # last row and column not (0, 0, 0, 1)
    np.testing.assert_array_equal(equations.state_matrix(general, np.eye(4)), np.linalg.solve(general, np.eye(4)))
