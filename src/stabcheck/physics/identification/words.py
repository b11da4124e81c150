"""The identification word of each mode of a reading (docs/physics.md §1.6 and docs/output.md §4.2), on stacks.

normal; split (the phugoid as two real roots); overdamped (short period or Dutch roll as two real
roots); divergent (a Dutch roll of two real roots, one unstable); third-oscillatory and roll-spiral (a
coupled pair, and the base modes it replaces); near-repeated (the mode's two roots within
NEAR_REPEATED of each other). The words are vocabulary.IDENTIFICATION_WORDS, held as codes into WORDS.
"""

from __future__ import annotations

import numpy as np

from stabcheck.physics import rows as by_columns
from stabcheck.physics.characteristics import REAL_TOLERANCE
from stabcheck.physics.identification.mode_codes import BASE, COUPLED_CODE, Mode, Word
from stabcheck.vocabulary import LATERAL, LONGITUDINAL

# Relative closeness of two roots (or of a mode's frequency between readings) treated as the same.
NEAR_REPEATED = 0.05


def words_stack(roots: np.ndarray, mode: np.ndarray, motion: str, modulus: np.ndarray | None = None) -> np.ndarray:
    """(N, 7) identification word code per mode code (Word.NONE when absent); ``modulus`` (N, 4) |lambda| if known."""
    n = roots.shape[0]
    word = np.full((n, 7), Word.NONE)
    modulus = np.abs(roots) if modulus is None else modulus
    real = np.abs(roots.imag) <= REAL_TOLERANCE * modulus
    coupled = COUPLED_CODE[motion]
    has_coupled = by_columns.any4(mode == coupled)
    positive = roots.real > 0
    # each pair of roots i < j within NEAR_REPEATED of each other (a mode with exactly two roots is one pair)
    with np.errstate(invalid="ignore"):
        close = {
            (i, j): np.abs(roots[:, i] - roots[:, j]) <= NEAR_REPEATED * np.maximum(modulus[:, i], modulus[:, j])
            for i in range(4)
            for j in range(i + 1, 4)
        }
    for code in (*BASE[motion], coupled):
        member = mode == code
        present = by_columns.any4(member)
        all_real = by_columns.all4(~member | real)
        divergent = by_columns.any4(member & positive)
        if code == coupled:
            w = np.full(n, Word.THIRD_OSCILLATORY if motion == LONGITUDINAL else Word.ROLL_SPIRAL)
        elif motion == LONGITUDINAL:
            w = np.where(
                has_coupled,
                Word.THIRD_OSCILLATORY,
                np.where(~all_real, Word.NORMAL, Word.SPLIT if code == Mode.PHUGOID else Word.OVERDAMPED),
            )
        elif code == Mode.DUTCH_ROLL:
            w = np.where(all_real, np.where(divergent, Word.DIVERGENT, Word.OVERDAMPED), Word.NORMAL)
        else:
            w = np.full(n, Word.NORMAL)
        near = np.zeros(n, bool)  # only rows with exactly two members are judged: their one pair
        for (i, j), pair_close in close.items():
            near |= member[:, i] & member[:, j] & pair_close
        near &= by_columns.count(member) == 2
        w = np.where(near, Word.NEAR_REPEATED, w)
        word[:, code] = np.where(present, w, Word.NONE)
    if motion == LATERAL:
        for code in (Mode.ROLL_SUBSIDENCE, Mode.SPIRAL):
            word[:, code] = np.where(has_coupled, Word.ROLL_SPIRAL, word[:, code])
    return word
