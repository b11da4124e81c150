"""The integer codes of the naming arrays: modes, identification words, each motion's slots (SPEC section 1.6).

The stack arrays of physics.identify hold a mode as an integer code, the index of its name in
``MODE_NAMES`` (UNIDENTIFIED for a root no reading names), and a mode's identification word as the
index of the word in ``WORDS`` (NO_WORD when the mode is absent). The names and words themselves are
vocabulary's; only their order, which the codes index, is fixed here.
"""

from __future__ import annotations

from stabcheck import vocabulary
from stabcheck.vocabulary import IDENTIFICATION_WORDS, LATERAL, LONGITUDINAL

# Mode codes of the stack arrays: per motion its base modes, then its coupled mode. Integer codes index this.
MODE_NAMES = (
    *vocabulary.LONGITUDINAL_MODES,
    vocabulary.THIRD_OSCILLATORY,
    *vocabulary.LATERAL_MODES,
    vocabulary.ROLL_SPIRAL,
)
PHUGOID, SHORT_PERIOD, THIRD_OSCILLATORY, DUTCH_ROLL, ROLL_SUBSIDENCE, SPIRAL, ROLL_SPIRAL = range(7)
UNIDENTIFIED = -1
# Mode name -> code (every name of vocabulary.ALL_MODE_NAMES).
MODE_CODE = {name: MODE_NAMES.index(name) for name in vocabulary.ALL_MODE_NAMES}
# Identification word codes.
WORDS = IDENTIFICATION_WORDS
NORMAL, SPLIT, OVERDAMPED, THIRD_WORD, DIVERGENT, ROLL_SPIRAL_WORD, NEAR_REPEATED_WORD, UNIDENTIFIED_WORD = range(8)
NO_WORD = -1

# Slot modes (targets in this fixed order) and the base modes judged per motion.
SLOTS = {
    LONGITUDINAL: (PHUGOID, PHUGOID, SHORT_PERIOD, SHORT_PERIOD),
    LATERAL: (DUTCH_ROLL, DUTCH_ROLL, ROLL_SUBSIDENCE, SPIRAL),
}
BASE = {LONGITUDINAL: (PHUGOID, SHORT_PERIOD), LATERAL: (DUTCH_ROLL, ROLL_SUBSIDENCE, SPIRAL)}
COUPLED_CODE = {LONGITUDINAL: THIRD_OSCILLATORY, LATERAL: ROLL_SPIRAL}
# The base modes a coupled mode judges with (notes rules: SPEC 1.6).
COVERS = {
    PHUGOID: (PHUGOID, THIRD_OSCILLATORY),
    SHORT_PERIOD: (SHORT_PERIOD, THIRD_OSCILLATORY),
    DUTCH_ROLL: (DUTCH_ROLL,),
    ROLL_SUBSIDENCE: (ROLL_SUBSIDENCE, ROLL_SPIRAL),
    SPIRAL: (SPIRAL, ROLL_SPIRAL),
}
