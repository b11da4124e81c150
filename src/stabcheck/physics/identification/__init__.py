"""Mode identification: which exact root belongs to which mode (docs/physics.md §1.6).

One stage with one public face; the rest of stabcheck imports from here, never from the modules inside:

- ``identify_stack(motion, roots, vectors, targets) -> StackAssignment``: the naming of N conditions of one
  motion as arrays (identify.py), scored from the distances to the notes' asymptotic roots (the slots,
  patterns.py), the eigenvector content (content.py), conjugate pairs (pairs.py) and the words (words.py);
- ``Assignment``: one condition's naming in words, with its notes (readings.py);
- ``identify_longitudinal`` / ``identify_lateral``: one condition's roots named directly (readings.py);
- the codes the arrays hold: ``Mode`` and ``Word`` (``enum.IntEnum``), ``MODE_NAMES``, ``WORDS``,
  ``MODE_CODE``, ``BASE``, ``COUPLED_CODE`` (mode_codes.py).
"""

from __future__ import annotations

from stabcheck.physics.identification.identify import StackAssignment, identify_stack
from stabcheck.physics.identification.mode_codes import BASE, COUPLED_CODE, MODE_CODE, MODE_NAMES, WORDS, Mode, Word
from stabcheck.physics.identification.readings import Assignment, identify_lateral, identify_longitudinal

__all__ = [
    "BASE",
    "COUPLED_CODE",
    "MODE_CODE",
    "MODE_NAMES",
    "WORDS",
    "Assignment",
    "Mode",
    "StackAssignment",
    "Word",
    "identify_lateral",
    "identify_longitudinal",
    "identify_stack",
]
