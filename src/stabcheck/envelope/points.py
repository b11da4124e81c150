"""Many points of a swept or uncertain condition as one ConditionStack, built from arrays (docs/envelopes.md §5).

``build_points(condition, names, rows)`` hands the (P, k) values at the paths ``names`` to io.conditions.resolve,
the code that converts a condition written in a file (a loaded condition is its one-row case), with the
condition's checked numbers (``condition.envelope.written``, AVL files' included), and stacks the valid rows:
no mapping, loader run or FlightCondition per row. A row that is not a valid flight condition keeps the
loader's problem text. Its numbers agree with the same condition written out by hand and loaded to a relative
1e-12 (tests/test_envelope_points.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stabcheck.envelope.grid import point_name
from stabcheck.io.aircraft_file import InputError
from stabcheck.io.conditions import flight_condition, resolve
from stabcheck.io.problems import Problem
from stabcheck.model import Control, FlightCondition
from stabcheck.physics.stack import KEYS, ConditionStack
from stabcheck.vocabulary import MOTIONS


@dataclass(frozen=True, slots=True)
class BuiltPoints:
    """``stack``: the ConditionStack of the valid rows, in order; ``valid`` (P,) bool; ``problems``: row index ->
    the loader's problem text ("; "-joined messages) for each row that is not valid."""

    stack: ConditionStack
    valid: np.ndarray
    problems: dict


def _resolved(condition, names, rows):
    rows = np.asarray(rows, float).reshape(len(rows), len(names))
    return resolve(condition.envelope.written, {name: rows[:, j] for j, name in enumerate(names)}, len(rows))


def build_points(condition, names, rows) -> BuiltPoints:
    """The ConditionStack of the rows of ``rows`` (P, k) at the paths ``names`` (see the module docstring)."""
    resolved = _resolved(condition, names, rows)
    n = len(rows)
    valid = np.ones(n, bool)
    valid[list(resolved.problems)] = False
    problems = {i: "; ".join(message for _, message in found) for i, found in resolved.problems.items()}
    derivatives, present = {}, {}
    for motion, d in zip(MOTIONS, (resolved.longitudinal, resolved.lateral), strict=True):
        if d is None:
            derivatives[motion] = np.full((int(valid.sum()), len(KEYS[motion])), np.nan)
        else:
            derivatives[motion] = np.stack([d[k][valid] for k in KEYS[motion]], 1).astype(float)
        present[motion] = np.full(int(valid.sum()), d is not None)
    controls = tuple(
        (
            Control(written.name, None, None, written.max, written.rate, written.lag, written.delay),
            None if lon is None else {k: np.asarray(x, float)[valid] for k, x in lon.items()},
            None if lat is None else {k: np.asarray(x, float)[valid] for k, x in lat.items()},
        )
        for written, lon, lat in resolved.controls  # dimensional at each point's own numbers: io.conditions.resolve
    )
    flight = {k: v[valid] for k, v in resolved.flight.items()}
    stack = ConditionStack(flight, derivatives, present, None, controls, condition.units, condition.speeds)
    return BuiltPoints(stack, valid, problems)


def point_condition(condition, names, values, filename: str = "<text>") -> FlightCondition:
    """The point ``values`` (at the paths ``names``) of a swept or uncertain condition as a FlightCondition named
    by its values; InputError with the loader's problems if it is not a valid flight condition."""
    resolved = _resolved(condition, names, [values])
    if resolved.problems:
        raise InputError(filename, [Problem(message, path) for path, message in resolved.problems[0]])
    return flight_condition(
        resolved,
        name=point_name(condition.name, names, values),
        axes=condition.axes,
        reference=condition.reference,
        line=condition.line,
        category=condition.category,
        avl=condition.avl,
        marks=condition.marks,
        units=condition.units,
        speeds=condition.speeds,
    )
