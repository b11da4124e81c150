"""What a run of swept and uncertain conditions is asked for (docs/envelopes.md §5), and how big it is.

Light on purpose: a run without a sweep reads only this module of envelope/ (the options of the
command and of stabcheck.check, and the size check made before any work); envelope/run.py is
imported when a condition has a sweep or uncertainty.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from stabcheck.io.envelope_spec import MAX_CONDITIONS

DEFAULT_MIN_PROBABILITY = 0.95


class Progress(Protocol):
    """Where a long run reports how far it is (the command's progress bar); conditions evaluated."""

    def start(self, total: int) -> None: ...

    def advance(self, count: int) -> None: ...

    def stop(self) -> None: ...


@dataclass(frozen=True, slots=True)
class EnvelopeOptions:
    """``worst_case``: search the uncertainty box per rule; ``min_probability``: the least P(pass) of a rule
    that passes [0, 1]; ``progress``: told of the work done (None: nothing is reported)."""

    worst_case: bool = False
    min_probability: float = DEFAULT_MIN_PROBABILITY
    progress: Progress | None = None


def conditions_of(condition) -> int:
    """How many conditions a condition stands for: grid points x samples (1 for a plain condition)."""
    source = condition.envelope
    if source is None:
        return 1
    envelope = source.envelope
    points = envelope.sweep.size if envelope.sweep else 1
    return points * (envelope.uncertainty.samples if envelope.uncertainty else 1)


def run_size(aircraft_list) -> int:
    """Conditions in a whole run (docs/envelopes.md §5: at most MAX_CONDITIONS, checked before any work)."""
    return sum(conditions_of(c) for aircraft in aircraft_list for c in aircraft.conditions)


def over_limit(total: int) -> str | None:
    if total <= MAX_CONDITIONS:
        return None
    return (
        f"the run has {total:.3g} conditions (grid points x samples over every file); "
        f"at most {MAX_CONDITIONS:.0e} in one run"
    )
