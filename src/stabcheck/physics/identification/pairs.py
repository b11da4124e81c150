"""Conjugate pairs among a motion's roots (docs/physics.md §1.6: conjugates are kept together when naming).

A root is real when |Im| <= REAL_TOLERANCE |lambda| (physics.characteristics); two roots are a pair when
each is the other's nearest conjugate. On (N, 4) arrays; ``split_roots`` gives the pairs of one motion.
"""

from __future__ import annotations

import numpy as np

from stabcheck.physics.characteristics import REAL_TOLERANCE


def split_roots(roots: np.ndarray) -> tuple[list[tuple[int, int]], list[int]]:
    """Conjugate pairs (index of Im > 0, index of Im < 0) and real roots, by index."""
    roots = np.asarray(roots, complex)
    partner = partners(roots[None, :])[0]
    real = [i for i in range(len(roots)) if partner[i] < 0]
    pairs = [
        (i, int(partner[i])) if roots[i].imag > 0 else (int(partner[i]), i) for i in range(len(roots)) if partner[i] > i
    ]
    return pairs, real


def partners(roots: np.ndarray) -> np.ndarray:
    """(N, 4) index of each root's conjugate partner, -1 for a real root."""
    real = np.abs(roots.imag) <= REAL_TOLERANCE * np.abs(roots)
    if roots.shape[1] == 4:
        partner = _nearest_conjugates(roots, real)
    else:
        with np.errstate(invalid="ignore"):
            distance = np.abs(roots[:, None, :] - np.conj(roots)[:, :, None])  # [n, i, j] = |z_j - conj z_i|
        blocked = real[:, :, None] | real[:, None, :] | np.eye(roots.shape[1], dtype=bool)[None]
        distance = np.where(blocked | ~np.isfinite(distance), np.inf, distance)
        partner = np.argmin(distance, axis=2)
    partner = np.where(real, -1, partner)
    # A partner must be mutual (exact conjugates from a real matrix always are).
    mutual = np.take_along_axis(partner, np.clip(partner, 0, None), axis=1) == np.arange(roots.shape[1])[None]
    return np.where(mutual & (partner >= 0), partner, -1)


def _nearest_conjugates(roots: np.ndarray, real: np.ndarray) -> np.ndarray:
    """(N, 4) for each root i the j != i (neither real) nearest conj z_i by |z_j - conj z_i|, the first on a tie,
    0 when none is finite: argmin over j of the (N, 4, 4) distance table, from its six distinct entries
    (|z_j - conj z_i| = |z_i - conj z_j| exactly: the real parts' difference changes sign, the imaginary
    parts' sum does not change)."""
    distance = {}
    with np.errstate(invalid="ignore"):
        for i in range(4):
            for j in range(i + 1, 4):
                d = np.abs(roots[:, j] - np.conj(roots[:, i]))
                distance[i, j] = distance[j, i] = np.where(real[:, i] | real[:, j] | ~np.isfinite(d), np.inf, d)
    partner = np.empty(roots.shape, np.int64)
    for i in range(4):
        others = [j for j in range(4) if j != i]
        # argmin over j = 0..3 with the diagonal inf: the first least; index 0 when every entry is inf
        least = distance[i, others[0]]
        index = np.full(roots.shape[0], others[0] if others[0] == 0 else 0)
        if others[0] != 0:  # i == 0: entry 0 is the diagonal (inf), so others[0] wins only where finite
            index = np.where(least < np.inf, others[0], 0)
        for j in others[1:]:
            better = distance[i, j] < least
            index = np.where(better, j, index)
            least = np.where(better, distance[i, j], least)
        partner[:, i] = index
    return partner
