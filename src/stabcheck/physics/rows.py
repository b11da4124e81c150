"""Reductions over a short last axis (the four roots of a motion), written column by column.

numpy's reductions over a last axis of length 4 (``sum``, ``any``, ``all``, ``max`` with
``axis=-1``) cost ten times an elementwise operation on the same data; these give the
same values from a few elementwise operations:

- a sum of floats adds the columns left to right (equal to numpy's sum to rounding);
- a count of booleans is the int64 sum of the columns (numpy's default integer, as ``sum`` gives);
- ``any`` and ``all`` of four booleans read the four bytes as one uint32 (numpy stores True as 1);
- a maximum is a chain of ``np.maximum`` (NaN propagates as in ``max``).
"""

from __future__ import annotations

import numpy as np

_ALL_FOUR = np.uint32(0x01010101)


def _four(mask: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(mask, dtype=bool).view(np.uint32)[..., 0]


def any4(mask: np.ndarray) -> np.ndarray:
    """mask.any(axis=-1) for a last axis of length 4."""
    if mask.shape[-1] != 4:
        return np.asarray(mask.any(axis=-1))
    return np.asarray(_four(mask) != 0)


def all4(mask: np.ndarray) -> np.ndarray:
    """mask.all(axis=-1) for a last axis of length 4."""
    if mask.shape[-1] != 4:
        return np.asarray(mask.all(axis=-1))
    return np.asarray(_four(mask) == _ALL_FOUR)


def count(mask: np.ndarray) -> np.ndarray:
    """mask.sum(axis=-1) of booleans, int64."""
    total = mask[..., 0].astype(np.int64)
    for k in range(1, mask.shape[-1]):
        total += mask[..., k]
    return total


def total(x: np.ndarray) -> np.ndarray:
    """x.sum(axis=-1) of floats (to rounding), the columns added left to right."""
    out = x[..., 0].copy()
    for k in range(1, x.shape[-1]):
        out += x[..., k]
    return out


def greatest(x: np.ndarray) -> np.ndarray:
    """x.max(axis=-1) of floats (NaN propagates; the sign of a zero maximum is not specified)."""
    out = x[..., 0].copy()
    for k in range(1, x.shape[-1]):
        np.maximum(out, x[..., k], out=out)
    return out
