"""The integer codes of the naming arrays: modes, identification words, each motion's slots (docs/physics.md §1.6).

The stack arrays of physics.identification hold a mode as a ``Mode`` code, the index of its name in
``MODE_NAMES`` (``Mode.UNIDENTIFIED`` for a root no reading names), and a mode's identification word as a
``Word`` code, the index of the word in ``WORDS`` (``Word.NONE`` when the mode is absent). The codes are
``enum.IntEnum`` members, so they index arrays and fill them as plain ints; the names and words themselves
are vocabulary's strings, and only their order, which the codes index, is fixed here.
"""

from __future__ import annotations

import enum

from stabcheck import vocabulary
from stabcheck.vocabulary import IDENTIFICATION_WORDS, LATERAL, LONGITUDINAL

# Mode names in code order: per motion its base modes, then its coupled mode.
MODE_NAMES = (
    *vocabulary.LONGITUDINAL_MODES,
    vocabulary.THIRD_OSCILLATORY,
    *vocabulary.LATERAL_MODES,
    vocabulary.ROLL_SPIRAL,
)


class Mode(enum.IntEnum):
    """A mode's code in the stack arrays: the index of its name in MODE_NAMES."""

    UNIDENTIFIED = -1
    PHUGOID = 0
    SHORT_PERIOD = 1
    THIRD_OSCILLATORY = 2
    DUTCH_ROLL = 3
    ROLL_SUBSIDENCE = 4
    SPIRAL = 5
    ROLL_SPIRAL = 6


# Identification words in code order (vocabulary.IDENTIFICATION_WORDS).
WORDS = IDENTIFICATION_WORDS


class Word(enum.IntEnum):
    """An identification word's code in the stack arrays: the index of the word in WORDS."""

    NONE = -1
    NORMAL = 0
    SPLIT = 1
    OVERDAMPED = 2
    THIRD_OSCILLATORY = 3
    DIVERGENT = 4
    ROLL_SPIRAL = 5
    NEAR_REPEATED = 6
    UNIDENTIFIED = 7


# Mode name -> code (every name of vocabulary.ALL_MODE_NAMES).
MODE_CODE = {name: Mode(MODE_NAMES.index(name)) for name in vocabulary.ALL_MODE_NAMES}

# Slot modes (targets in this fixed order) and the base modes judged per motion.
SLOTS = {
    LONGITUDINAL: (Mode.PHUGOID, Mode.PHUGOID, Mode.SHORT_PERIOD, Mode.SHORT_PERIOD),
    LATERAL: (Mode.DUTCH_ROLL, Mode.DUTCH_ROLL, Mode.ROLL_SUBSIDENCE, Mode.SPIRAL),
}
BASE = {LONGITUDINAL: (Mode.PHUGOID, Mode.SHORT_PERIOD), LATERAL: (Mode.DUTCH_ROLL, Mode.ROLL_SUBSIDENCE, Mode.SPIRAL)}
COUPLED_CODE = {LONGITUDINAL: Mode.THIRD_OSCILLATORY, LATERAL: Mode.ROLL_SPIRAL}
# The base modes a coupled mode judges with (notes rules: docs/physics.md §1.6).
COVERS = {
    Mode.PHUGOID: (Mode.PHUGOID, Mode.THIRD_OSCILLATORY),
    Mode.SHORT_PERIOD: (Mode.SHORT_PERIOD, Mode.THIRD_OSCILLATORY),
    Mode.DUTCH_ROLL: (Mode.DUTCH_ROLL,),
    Mode.ROLL_SUBSIDENCE: (Mode.ROLL_SUBSIDENCE, Mode.ROLL_SPIRAL),
    Mode.SPIRAL: (Mode.SPIRAL, Mode.ROLL_SPIRAL),
}
