"""Eigenvector content of a motion's roots: fractions of the scaled state, windows and order per mode.

Eigenvector content, on the scaled state (u/V, alpha, q c/2V, theta) and
(beta, p b/2V, r b/2V, phi): speed fraction |u/V| / (|u/V| + |alpha|) (near 1
in the phugoid, near 0 in the short period); sideslip fraction
|beta| / (|beta| + |phi|) (large in the Dutch roll, small in roll and spiral);
yaw fraction |r| / (|r| + |p|) (small in the roll subsidence). The spiral has
no yaw floor: in it r = g phi / V and p = lambda phi, so its yaw fraction is
(g/V) / (g/V + |lambda_s|), small for a fast stable spiral; only the order
against the roll root is scored.

physics.identification.identify scores with these: c_i (how far a root's content lies outside its mode's window,
``CONTENT_WINDOWS``) and o_k (how far two modes' contents are in the wrong order, ``CONTENT_ORDER``,
from the least and greatest content over each subset of the roots). docs/physics.md §1.6.
"""

from __future__ import annotations

import numpy as np

from stabcheck.physics.identification.mode_codes import Mode
from stabcheck.vocabulary import LATERAL, LONGITUDINAL

# Content windows: (fraction, lowest, highest) a mode's roots may have without cost (the old veto limits).
CONTENT_WINDOWS = {
    Mode.PHUGOID: (("speed", 0.25, 1.0),),
    Mode.SHORT_PERIOD: (("speed", 0.0, 0.75),),
    Mode.DUTCH_ROLL: (("sideslip", 0.04, 1.0),),
    Mode.ROLL_SUBSIDENCE: (("sideslip", 0.0, 0.5), ("yaw", 0.0, 0.8)),
    Mode.SPIRAL: (("sideslip", 0.0, 0.5),),
    Mode.ROLL_SPIRAL: (("sideslip", 0.0, 0.5),),
}
# Content order between modes: (fraction, modes that must have more, modes that must have less).
CONTENT_ORDER = {
    LONGITUDINAL: (("speed", (Mode.PHUGOID,), (Mode.SHORT_PERIOD,)),),
    LATERAL: (
        ("sideslip", (Mode.DUTCH_ROLL,), (Mode.ROLL_SUBSIDENCE, Mode.SPIRAL, Mode.ROLL_SPIRAL)),
        ("yaw", (Mode.SPIRAL,), (Mode.ROLL_SUBSIDENCE,)),
    ),
}


def content_stack(vectors: np.ndarray, motion: str) -> dict:
    """Content fractions in [0, 1] of scaled eigenvectors (N, 4 states, 4 roots): name -> (N, 4) per root.

    Longitudinal: ``speed`` = |u/V| / (|u/V| + |alpha|). Lateral: ``sideslip`` =
    |beta| / (|beta| + |phi|), ``yaw`` = |r| / (|r| + |p|). 0/0 is 0.5 (no evidence).
    """
    a = np.abs(vectors)

    def fraction(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        total = x + y
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(total > 0, x / np.where(total > 0, total, 1.0), 0.5)

    if motion == LONGITUDINAL:
        return {"speed": fraction(a[:, 0, :], a[:, 1, :])}
    return {"sideslip": fraction(a[:, 0, :], a[:, 3, :]), "yaw": fraction(a[:, 2, :], a[:, 1, :])}


def content_fractions(vector: np.ndarray, motion: str) -> dict:
    """Content fractions of one scaled eigenvector (4 states), as floats (see content_stack)."""
    fractions = content_stack(np.asarray(vector, complex).reshape(1, 4, 1), motion)
    return {k: float(v[0, 0]) for k, v in fractions.items()}


def penalties(fractions: dict | None, n: int) -> np.ndarray:
    """(4 roots, 7 modes, N): how far each root's content lies outside each mode's window, in [0, 1] per fraction.

    Root-major (each (root, mode) a contiguous row of N), as physics.identification.identify gathers them."""
    out = np.zeros((4, 7, n))
    if fractions is None:
        return out
    for code, windows in CONTENT_WINDOWS.items():
        for key, low, high in windows:
            if key not in fractions:
                continue
            value = fractions[key].T  # (4 roots, N)
            below = np.clip(low - value, 0, None) / low if low > 0 else 0.0
            above = np.clip(value - high, 0, None) / (1 - high) if high < 1 else 0.0
            out[:, code, :] += below + above
    return out


SUBSETS = np.array([[(s >> r) & 1 for r in range(4)] for s in range(16)], bool)  # (16, 4): subset s holds root r
BITS = 1 << np.arange(4)


def subset_extremes(value: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(16, N) least and greatest of ``value`` (N, 4) over each subset of the four roots (inf, -inf when empty),
    each subset a contiguous row."""
    n = value.shape[0]
    columns = np.ascontiguousarray(value.T)  # (4, N)
    low, high = np.empty((16, n)), np.empty((16, n))
    low[0], high[0] = np.inf, -np.inf
    for subset in range(1, 16):
        bit = (subset & -subset).bit_length() - 1  # the lowest root in the subset
        rest = subset & (subset - 1)
        np.minimum(low[rest], columns[bit], out=low[subset])
        np.maximum(high[rest], columns[bit], out=high[subset])
    return low, high
