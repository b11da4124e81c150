"""physics.rows: column-by-column reductions equal numpy's reductions over a short last axis.

Expected values are numpy's own reductions (sum, any, all, max with axis=-1) on random data spanning 16
decades; tolerance: a sum of positive numbers to 1e-15 relative (a few roundings), the others exactly.
"""

from __future__ import annotations

import numpy as np
import pytest

from stabcheck.physics import rows


@pytest.fixture
def rng():
    return np.random.default_rng(12)


@pytest.mark.parametrize("shape", [(1000, 4), (50, 24, 4), (300, 2), (300, 1), (10, 9)])
def test_total_is_the_sum(rng, shape):
    x = rng.random(shape) * 10.0 ** rng.uniform(-8, 8, shape)
    np.testing.assert_allclose(rows.total(x), x.sum(axis=-1), rtol=1e-15, atol=0)


@pytest.mark.parametrize("shape", [(1000, 4), (40, 24, 4), (100, 3)])
def test_boolean_reductions(rng, shape):
    for p in (0.1, 0.5, 0.9):
        mask = rng.random(shape) < p
        assert np.array_equal(rows.any4(mask), mask.any(axis=-1))
        assert np.array_equal(rows.all4(mask), mask.all(axis=-1))
        counted = rows.count(mask)
        assert counted.dtype == mask.sum(axis=-1).dtype and np.array_equal(counted, mask.sum(axis=-1))
    assert rows.all4(np.ones((3, 4), bool)).all() and not rows.any4(np.zeros((3, 4), bool)).any()


def test_any_all_of_views(rng):
    mask = rng.random((200, 8)) < 0.5
    view = mask[:, ::2]  # not contiguous
    assert np.array_equal(rows.any4(view), view.any(axis=-1))
    assert np.array_equal(rows.all4(view), view.all(axis=-1))


def test_greatest(rng):
    x = rng.normal(size=(500, 4))
    x[::7, 2] = np.nan
    x[::5, 1] = np.inf
    assert np.array_equal(rows.greatest(x), x.max(axis=-1), equal_nan=True)


def test_partners_equal_the_argmin_over_the_distance_table(rng):
    # pairs.partners reads six distinct entries of the (N, 4, 4) table; the expected pairing is numpy's
    # argmin over the whole table (first on a tie), on roots drawn from few values so ties, repeated roots,
    # real roots and non-finite parts are frequent.
    from stabcheck.physics.identification import pairs

    n = 50_000
    re = rng.choice([-1.0, -0.5, 0.0, 0.5, 2.0, np.nan, np.inf], (n, 4), p=[0.3, 0.2, 0.1, 0.2, 0.18, 0.01, 0.01])
    im = rng.choice([0.0, 1.0, -1.0, 2.0, -2.0, 1e-12, np.inf], (n, 4), p=[0.3, 0.2, 0.2, 0.1, 0.1, 0.05, 0.05])
    with np.errstate(invalid="ignore"):
        z = re + 1j * im
        real = np.abs(z.imag) <= pairs.REAL_TOLERANCE * np.abs(z)
        distance = np.abs(z[:, None, :] - np.conj(z)[:, :, None])
    blocked = real[:, :, None] | real[:, None, :] | np.eye(4, dtype=bool)[None]
    distance = np.where(blocked | ~np.isfinite(distance), np.inf, distance)
    partner = np.where(real, -1, np.argmin(distance, axis=2))
    mutual = np.take_along_axis(partner, np.clip(partner, 0, None), axis=1) == np.arange(4)[None]
    expected = np.where(mutual & (partner >= 0), partner, -1)
    with np.errstate(invalid="ignore"):
        assert np.array_equal(pairs.partners(z), expected)


@pytest.mark.parametrize("k", [1, 2])
def test_characteristics_of_every_root_equal_the_member_search(rng, k):
    # characteristics_stack without ``member`` takes a shortcut for one or two roots; expected: the general
    # member search on an all-True mask, byte for byte, on roots with signed zeros, near-real and NaN parts.
    from stabcheck.physics import characteristics as ch

    roots = rng.choice([-1.0, 0.0, -0.0, 2.0, np.nan], (20_000, k)) + 1j * rng.choice(
        [0.0, 1.0, -1.0, 1e-12, np.nan], (20_000, k)
    )
    fast = ch.characteristics_stack(roots)
    general = ch._characteristics(ch._prepared(roots, None), np.ones(roots.shape, bool))
    assert fast.keys() == general.keys()
    for key in fast:
        assert fast[key].dtype == general[key].dtype and fast[key].tobytes() == general[key].tobytes(), key
