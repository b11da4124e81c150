"""What the loader keeps of a swept or uncertain condition (docs/envelopes.md §5) to build any of its points.

The loader (io/aircraft_file.py) validates a condition's ``sweep``/``uncertainty`` keys here and keeps the
condition's checked numbers; envelope.points builds each grid point or sample from them with the code that
converts a condition written out by hand (io.conditions.resolve).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from stabcheck.io.conditions import Written
from stabcheck.io.envelope_paths import Context
from stabcheck.io.envelope_spec import Envelope, parse_envelope
from stabcheck.io.problems import Checker
from stabcheck.vocabulary import BLOCK_KEYS

_AIR_DATA = ("V", "rho", "altitude")


@dataclass(frozen=True, slots=True)
class EnvelopeSource:
    """A swept or uncertain condition: its parsed ``sweep``/``uncertainty`` (envelope.spec.Envelope), the
    held-derivatives warning (or None), the condition as written (``mapping``, at ``index`` of the file's
    conditions, with the file's ``units``, ``reference`` and raw top-level ``mass``) and ``written``, its
    checked numbers (io.conditions.Written), from which envelope.points builds any of its points."""

    envelope: Envelope
    warning: str | None
    mapping: dict
    index: int
    units: str
    reference: dict
    mass: dict
    written: Written


def parse_envelope_keys(
    check: Checker, cond: dict, path: tuple, units: str, ref: dict, base_mass: dict
) -> tuple[Envelope, str | None]:
    """The parsed ``sweep``/``uncertainty`` of the condition ``cond`` at ``path`` and its held-derivatives warning;
    problems go to ``check``."""
    envelope = parse_envelope(check, cond, path, Context(units, base_mass, ref, BLOCK_KEYS))
    names = (
        *(envelope.sweep.names if envelope.sweep else ()),
        *(envelope.uncertainty.names if envelope.uncertainty else ()),
    )
    return envelope, held_derivatives_warning(cond, names)


def held_derivatives_warning(condition: dict, names: Iterable[str]) -> str | None:
    """The once-per-condition warning when V or rho varies and the derivatives are not coefficients."""
    block = next((b for b in ("derivatives", "concise") if b in condition), None)
    varied = [n for n in names if n in _AIR_DATA]
    if block is None or not varied:
        return None
    return (
        f"{', '.join(varied)} varies but the {block} are dimensional: they are held as written at every point "
        "(write the condition in coefficients to re-dimensionalise them with V and rho)"
    )
