"""physics.eigenvectors: eigenvectors from the roots against numpy.linalg.eig (LAPACK dgeev).

Expected values come from LAPACK, independent of the code under test: for every accepted root the vector must
be LAPACK's up to a complex scale (|v . w*| / (|v| |w|) within 1e-9 of 1, and after the best complex scale
within 1e-9 of it, both unit vectors), its residual ||A v - lambda v|| within 1e-10 s (s the row's scale), its
norm 1 and its component of greatest modulus real and positive (the scale the module documents). Rows with a
near-repeated or defective root (matrices built as S J S^-1 with a known Jordan form J) must take LAPACK's
roots and vectors bit for bit, and every row must give the same bits alone as in a mixed stack.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from stabcheck.physics.eigenvectors import adjugate_vectors, eig_stack

ROOT = Path(__file__).resolve().parent.parent


def _perturbed_747(n: int) -> tuple[np.ndarray, np.ndarray]:
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        import bench_stack
    finally:
        sys.path.remove(str(ROOT / "benchmarks"))
    return bench_stack.state_matrices(bench_stack.perturbed_747(n, seed=7))


def _similar(forms: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """S J S^-1 for each J of ``forms`` (N, 4, 4), S random and well conditioned (I + 0.3 normal)."""
    s = np.eye(4) + 0.3 * rng.standard_normal(forms.shape)
    return s @ forms @ np.linalg.inv(s)


def _random(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    scales = 10.0 ** rng.uniform(-2, 2, (n, 1, 1))  # any units: 0.01 .. 100 [1/s]
    return rng.standard_normal((n, 4, 4)) * scales


def _compare_with_lapack(state: np.ndarray) -> float:
    """Check every accepted root's vector against LAPACK's; return the fallback fraction."""
    values, vectors, fallback = eig_stack(state)
    roots, columns = np.linalg.eig(state)
    scale = np.maximum(np.abs(state).max(axis=(1, 2)), np.abs(values).max(axis=1))
    # the same roots as LAPACK's eig, in the same order (eigvals and eig may differ in the last bits)
    assert np.all(np.abs(values - roots) <= 1e-12 * scale[:, None])
    # fallback rows are LAPACK's, bit for bit
    assert np.array_equal(values[fallback], roots[fallback])
    assert np.array_equal(vectors[fallback], columns[fallback])
    v, w = vectors[~fallback], columns[~fallback]  # (K, 4 states, 4 roots)
    inner = (v * w.conj()).sum(axis=1)
    cosine = np.abs(inner) / (np.linalg.norm(v, axis=1) * np.linalg.norm(w, axis=1))
    assert np.all(np.abs(cosine - 1.0) <= 1e-9)
    phase = inner / np.abs(inner)
    assert np.all(np.abs(v - w * phase[:, None, :]).max(axis=1) <= 1e-9)
    residual = np.linalg.norm(state[~fallback] @ v - v * values[~fallback][:, None, :], axis=1)
    assert np.all(residual <= 1e-10 * scale[~fallback][:, None])
    np.testing.assert_allclose(np.linalg.norm(v, axis=1), 1.0, rtol=0, atol=1e-14)
    largest = np.take_along_axis(v, np.abs(v).argmax(axis=1)[:, None, :], axis=1)[:, 0]
    assert np.all(largest.imag == 0) and np.all(largest.real > 0)
    return float(fallback.mean())


def test_random_matrices_agree_with_lapack():
    fraction = _compare_with_lapack(_random(5000, seed=1))
    assert fraction < 0.05  # the fallback is for the rare row, not the rule


@pytest.mark.parametrize("motion", [0, 1])
def test_perturbed_747_state_matrices_agree_with_lapack_without_fallback(motion):
    state = _perturbed_747(3000)[motion]
    assert _compare_with_lapack(state) == 0.0


def test_near_repeated_roots_fall_back_to_lapack():
    rng = np.random.default_rng(2)
    n = 400
    forms = np.zeros((n, 4, 4))
    base = rng.uniform(-2, -0.1, n)
    split = 10.0 ** rng.uniform(-13, -8, n)  # two roots 1e-13 .. 1e-8 apart [1/s]
    forms[:, 0, 0], forms[:, 1, 1] = base, base + split
    forms[:, 2, 2], forms[:, 3, 3] = rng.uniform(0.5, 3, n), rng.uniform(-5, -3.5, n)
    state = _similar(forms, rng)
    _, _, fallback = eig_stack(state)
    assert fallback.all()
    _compare_with_lapack(state)


def test_defective_matrices_fall_back_to_lapack():
    rng = np.random.default_rng(3)
    n = 400
    forms = np.zeros((n, 4, 4))
    double = rng.uniform(-2, -0.1, n)
    forms[:, 0, 0] = forms[:, 1, 1] = double
    forms[:, 0, 1] = 1.0  # a 2 x 2 Jordan block: one eigenvector for the double root
    forms[:, 2, 2], forms[:, 3, 3] = rng.uniform(0.5, 3, n), rng.uniform(-5, -3.5, n)
    state = np.concatenate([_similar(forms, rng), forms, [np.diag([1.0, 1.0, 1.0, 1.0])]])
    _, _, fallback = eig_stack(state)
    assert fallback.all()
    _compare_with_lapack(state)


def test_a_vector_without_its_last_adjugate_column_falls_back():
    # x3 decoupled from rows 0..2 (column 3 of A zero, row 3 not): the left eigenvectors of the other roots
    # have no last component, column 3 of adj(A - lambda I) vanishes for them
    rng = np.random.default_rng(4)
    state = rng.standard_normal((50, 4, 4))
    state[:, :3, 3] = 0.0
    _, _, fallback = eig_stack(state)
    assert fallback.all()
    _compare_with_lapack(state)


def test_a_row_gives_the_same_bits_alone_as_in_any_stack():
    rng = np.random.default_rng(5)
    forms = np.zeros((3, 4, 4))
    forms[:, 0, 0] = forms[:, 1, 1] = -0.5
    forms[:, 0, 1] = 1.0
    forms[:, 2, 2], forms[:, 3, 3] = 1.0, -4.0
    lon, lat = _perturbed_747(40)
    stack = np.concatenate([_random(40, seed=6), _similar(forms, rng), lon, lat])
    stack = stack[rng.permutation(len(stack))]
    values, vectors, fallback = eig_stack(stack)
    assert fallback.any() and not fallback.all()
    for k in range(len(stack)):
        one = eig_stack(stack[k : k + 1])
        assert np.array_equal(one[0][0], values[k]) and np.array_equal(one[1][0], vectors[k])
        assert one[2][0] == fallback[k]


def test_conjugate_roots_get_conjugate_vectors():
    state = _random(2000, seed=8)
    values = np.linalg.eigvals(state)
    vectors, _ = adjugate_vectors(state, values)
    for i in range(1, 4):
        second = values[:, i].imag < 0
        assert np.array_equal(vectors[second, :, i], vectors[second, :, i - 1].conj())
