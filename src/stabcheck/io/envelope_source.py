"""What the loader keeps of a swept or uncertain condition (SPEC section 5) to build any of its points.

The loader (io/aircraft_file.py) validates a condition's ``sweep``/``uncertainty`` keys here and keeps the
condition as written; ``aircraft_file.point_condition`` later builds each grid point or sample from it with
the same code as a condition written out by hand.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from stabcheck.envelope.grid import held_derivatives_warning
from stabcheck.envelope.paths import Context
from stabcheck.envelope.spec import Envelope, parse_envelope
from stabcheck.io.problems import Checker
from stabcheck.io.yaml12 import Document
from stabcheck.vocabulary import BLOCK_KEYS


@dataclass(frozen=True, slots=True)
class EnvelopeSource:
    """A swept or uncertain condition: its parsed ``sweep``/``uncertainty`` (envelope.spec.Envelope), the
    held-derivatives warning (or None), and what ``point_condition`` needs to build any of its points."""

    envelope: Envelope
    warning: str | None
    mapping: dict
    index: int
    units: str
    reference: dict
    mass: dict
    document: Document
    base: Path = Path(".")  # the aircraft file's folder, where its AVL files are


def envelope_source(
    check: Checker, cond: dict, path: tuple, units: str, ref: dict, base_mass: dict, base: Path
) -> EnvelopeSource:
    """The EnvelopeSource of the condition ``cond`` at ``path`` (``("conditions", i)``); problems go to ``check``."""
    envelope = parse_envelope(check, cond, path, Context(units, base_mass, ref, BLOCK_KEYS))
    names = (
        *(envelope.sweep.names if envelope.sweep else ()),
        *(envelope.uncertainty.names if envelope.uncertainty else ()),
    )
    return EnvelopeSource(
        envelope, held_derivatives_warning(cond, names), cond, path[1], units, ref, base_mass, check.document, base
    )
