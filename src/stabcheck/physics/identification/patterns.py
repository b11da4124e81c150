"""The readings of a motion's roots, and what depends on their pairing pattern alone (docs/physics.md §1.6).

A reading sends root i to slot PERMUTATIONS[r, i] (24 readings); the slots are mode_codes.SLOTS. A
conjugate pair on two slots of one mode is that mode, on a phugoid and a short-period slot the third
oscillatory mode, on the roll and the spiral slot the roll-spiral oscillation; any other split of a pair
is impossible. Which readings are possible, and the mode of each root under each, depend only on which
roots are paired (the pairing pattern), so physics.identification.identify builds these tables once per pattern.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable

import numpy as np

from stabcheck.physics.identification.content import BITS, CONTENT_ORDER
from stabcheck.physics.identification.mode_codes import COUPLED_CODE, SLOTS, Mode

PERMUTATIONS = np.array(list(itertools.permutations(range(4))))  # (24, 4): root i -> slot
_INVALID = -2
_COMBINE = np.full((7, 7), _INVALID)
for _c in range(7):
    _COMBINE[_c, _c] = _c
_COMBINE[Mode.PHUGOID, Mode.SHORT_PERIOD] = _COMBINE[Mode.SHORT_PERIOD, Mode.PHUGOID] = Mode.THIRD_OSCILLATORY
_COMBINE[Mode.ROLL_SUBSIDENCE, Mode.SPIRAL] = _COMBINE[Mode.SPIRAL, Mode.ROLL_SUBSIDENCE] = Mode.ROLL_SPIRAL


def in_modes(codes: np.ndarray, modes: Iterable[int]) -> np.ndarray:
    """codes in ``modes`` (np.isin by a lookup table)."""
    table = np.zeros(7, bool)
    table[list(modes)] = True
    return table[codes]


def _pattern_codes(partner: np.ndarray, motion: str) -> np.ndarray:
    """(P, 24, 4) mode code of each root under every reading, per pairing pattern (P, 4) (identify_stack gathers
    them per condition); _INVALID where a pair is split impossibly."""
    n = partner.shape[0]
    slot = np.asarray(SLOTS[motion])[PERMUTATIONS]  # (24, 4)
    slot = np.broadcast_to(slot, (n, 24, 4))
    index = np.broadcast_to(np.clip(partner, 0, None)[:, None, :], (n, 24, 4))
    other = np.take_along_axis(slot, index, axis=2)
    return np.where(partner[:, None, :] >= 0, _COMBINE[slot, other], slot)


def pattern_tables(patterns: np.ndarray, motion: str) -> dict:
    """Everything that depends on the pairing pattern alone, per pattern (P, 4): ``codes`` (P, 24, 4) with
    impossible splits set to 0, ``valid`` (P, 24) the possible readings, ``coupled`` (P, 24) readings with the
    coupled mode, ``differs`` (P, 24 best, 24 other) the readings' codes differ, ``content`` (P, 24, 4) flat
    index root * 7 + code into an (N, 28) penalty table, ``subsets`` (modes, which) -> (P, 24) subset codes."""
    raw = _pattern_codes(patterns, motion)  # (P, 24, 4)
    coupled = COUPLED_CODE[motion]
    valid = ~((raw == _INVALID).any(axis=2) | ((raw == coupled).sum(axis=2) > 2))
    codes = np.where(raw == _INVALID, 0, raw)
    return {
        "codes": codes,
        "valid": valid,
        "coupled": (codes == coupled).any(axis=2),
        "differs": (codes[:, None, :, :] != codes[:, :, None, :]).any(axis=3),
        "content": np.arange(4)[None, None, :] * 7 + codes,
        "subsets": {
            (tuple(m), which): (in_modes(codes, m) * BITS).sum(axis=2)
            for _, more, less in CONTENT_ORDER[motion]
            for m, which in ((more, 0), (less, 1))
        },
    }


# Flat index root * 4 + slot of every reading's (root, slot) pairs into an (N, 16) distance table: (24, 4).
DISTANCE_INDEX = np.arange(4)[None, :] * 4 + PERMUTATIONS
