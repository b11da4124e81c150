"""What a run of swept and uncertain conditions is asked for (docs/envelopes.md §5), and how big it is.

Light on purpose: a run without a sweep reads only this module of envelope/ (the options of the
command and of stabcheck.check, and the size check made before any work); envelope/run.py is
imported when a condition has a sweep or uncertainty.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Protocol

DEFAULT_MIN_PROBABILITY = 0.95
# Memory a grid point holds from its evaluation until the report is written: the peak traced by tracemalloc over
# engine.check_file and the JSON report of aircraft/navion-envelope.yaml with its V axis at 350 steps (2100 grid
# points: 37.4 kB a point; 42.8 kB at the shipped 84), Python 3.11, numpy 2, rounded up. Monte Carlo samples are
# evaluated in chunks and not kept, so they add no memory per sample.
BYTES_PER_GRID_POINT = 45_000
# Memory a streamed run (EnvelopeOptions.stream: CSV, JSON, Parquet, the summary table) needs at most, whatever its
# grid: one chunk of grid points in flight and the summaries (envelope.results.Summary). Measured peak RSS of a
# 10^6-point Navion sweep: 66 MiB as CSV, 192 MiB as Parquet (pyarrow's writer also holds each row group's
# metadata, so Parquet grows slowly with the grid); rounded up with room for that growth.
STREAMED_BYTES = 500_000_000
# Grid points a report that lists every one (JUnit, GitHub annotations, HTML, the table with --all-points) takes in
# one file: those points are kept until the report is written (BYTES_PER_GRID_POINT each).
MAX_LISTED_POINTS = 100_000


class Progress(Protocol):
    """Where a long run reports how far it is (the command's progress bar); conditions evaluated."""

    def start(self, total: int) -> None: ...

    def advance(self, count: int) -> None: ...

    def stop(self) -> None: ...


def seconds_left(evaluations_per_point: int, seconds_per_evaluation: float, points_left: int) -> float:
    """The time the worst-case search still needs: the evaluations left of a grid point's searches x the time one
    evaluation has taken so far x the grid points (envelope.run._SearchClock passes every evaluation left, as of
    one point)."""
    return max(evaluations_per_point, 0) * max(seconds_per_evaluation, 0.0) * max(points_left, 0)


@dataclass(frozen=True, slots=True)
class EnvelopeOptions:
    """``worst_case``: search the uncertainty box per rule; ``min_probability``: the least P(pass) of a rule
    that passes [0, 1]; ``progress``: told of the work done (None: nothing is reported) and, when it has a
    ``remaining(seconds)`` method, of the worst-case search's estimated time left (``seconds_left``); ``stream``:
    the grid points are computed as the report writes them and not kept (envelope.results.Points), so a run holds
    one chunk of them at a time, else they are all computed first and kept; ``listed``: the report lists every
    grid point (JUnit, GitHub, HTML, the table with --all-points), so a grid of more than MAX_LISTED_POINTS is
    refused before any work (over_listing)."""

    worst_case: bool = False
    min_probability: float = DEFAULT_MIN_PROBABILITY
    progress: Progress | None = None
    stream: bool = False
    listed: bool = False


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
    from stabcheck.io.envelope_spec import MAX_CONDITIONS  # the grammar owns the limit; imported for a sweep only

    if total <= MAX_CONDITIONS:
        return None
    return (
        f"the run has {total:.3g} conditions (grid points x samples over every file); "
        f"at most {MAX_CONDITIONS:.0e} in one run"
    )


def grid_points(condition) -> int:
    """Grid points a condition keeps until the report is written (1 for a plain or only uncertain condition)."""
    source = condition.envelope
    if source is None or source.envelope.sweep is None:
        return 1
    return source.envelope.sweep.size


def memory_needed(aircraft_list, stream: bool = False) -> int:
    """Bytes a whole run is estimated to hold: its grid points x BYTES_PER_GRID_POINT, or when the grid points are
    streamed (EnvelopeOptions.stream) STREAMED_BYTES at most."""
    kept = BYTES_PER_GRID_POINT * sum(grid_points(c) for aircraft in aircraft_list for c in aircraft.conditions)
    return min(kept, STREAMED_BYTES) if stream else kept


def over_listing(aircraft) -> str | None:
    """Why the conditions of one aircraft file are too many grid points for a report that lists every point, or
    None."""
    points = sum(grid_points(c) for c in aircraft.conditions if c.envelope is not None)
    if points <= MAX_LISTED_POINTS:
        return None
    return (
        f"{points} grid points are too many for a report that lists every one (at most {MAX_LISTED_POINTS}: "
        "--format junit, github or html, the table with --all-points); write --format csv, json or parquet, or "
        "the summary table, which take any number"
    )


def memory_available() -> int | None:
    """Bytes of memory available: MemAvailable of /proc/meminfo (Linux), else the physical memory
    (os.sysconf SC_PHYS_PAGES x SC_PAGE_SIZE), else None (not known: no run is refused for memory)."""
    try:
        with open("/proc/meminfo", encoding="ascii") as meminfo:
            for line in meminfo:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, OSError, ValueError):
        return None


def over_memory(needed: int, available: int | None) -> str | None:
    """Why a run estimated to need ``needed`` bytes does not fit in ``available`` bytes, or None when it fits."""
    if available is None or needed <= available:
        return None
    points = needed // BYTES_PER_GRID_POINT
    return (
        f"the run would need about {needed / 1e9:.3g} GB of memory ({points:.3g} grid points x "
        f"{BYTES_PER_GRID_POINT / 1e3:g} kB, kept until the report is written) and {available / 1e9:.3g} GB is "
        "available: sweep fewer steps (fewer grid points), or split the sweep over several runs"
    )
