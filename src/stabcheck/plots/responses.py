"""Free responses of the linear motions: x(t) = expm(A t) x0 for a unit x0 in each state (docs/output.md §7).

A = M^-1 K is the state matrix of equations.py (stability or body axes as the file gives
them); states (u, w, q, theta) and (v, p, r, phi). The time span follows the slowest
mode: ``time_span`` below.
"""

from __future__ import annotations

import math

import numpy as np

from stabcheck.physics import statespace

STATE_LABELS = {"u": "u", "w": "w", "q": "q", "theta": "θ", "v": "v", "p": "p", "r": "r", "phi": "φ"}
ANGULAR_UNITS = {"q": "rad/s", "theta": "rad", "p": "rad/s", "r": "rad/s", "phi": "rad"}
SPEED_UNITS = {"SI": "m/s", "imperial": "ft/s"}


def state_units(states, units: str) -> dict:
    """Each state's unit: u, w, v in the file's speed unit [m/s or ft/s], rates [rad/s], angles [rad]."""
    return {s: ANGULAR_UNITS.get(s, SPEED_UNITS[units]) for s in states}


def motion_matrices(condition) -> dict:
    """{"longitudinal": (A, states), "lateral": (A, states)} for the motions the condition gives, from
    physics.statespace (the same A = M^-1 K the export writes). [1/s]"""
    return {motion: (A, names) for motion, (A, names, _units) in statespace.state_matrices(condition).items()}


def time_span(
    roots, time_constants: float = 4.0, periods: float = 3.0, cap: float = 600.0, shortest: float = 1.0
) -> float:
    """A span [s] that shows the slowest mode: the largest of ``time_constants`` x 1/|sigma| and
    ``periods`` x 2 pi/omega of the root with the least |Re lambda| (zero roots ignored), capped at ``cap``.
    """
    roots = np.asarray(roots, complex)
    roots = roots[np.abs(roots) > 1e-9]
    if roots.size == 0:
        return cap
    slow = roots[np.argmin(np.abs(roots.real))]
    span = time_constants / abs(slow.real) if slow.real != 0 else cap
    if abs(slow.imag) > 0:
        span = max(span, periods * 2 * math.pi / abs(slow.imag))
    return float(min(max(span, shortest), cap))


def free_response(A, t) -> np.ndarray:
    """x(t) for x(0) = each unit vector: array (len(t), n, n), [k, i, j] = state i at t[k] after a unit state j.

    x(t) = expm(A t) x0 (the exact solution of x' = A x); scipy.linalg.expm on the stack of A t.
    """
    from scipy.linalg import expm

    A = np.asarray(A, float)
    t = np.asarray(t, float)
    return expm(A[None, :, :] * t[:, None, None])


def draw_responses(axes, A, states, units: dict, t) -> dict:
    """One panel per state: its response to a unit initial disturbance in each state.

    axes : a sequence of len(states) Axes; states : state names (equations.py order);
    units : state -> unit text (``state_units``); t : times [s].
    Returns {"responses": array (len(t), n, n), "lines": {state: [Line2D per disturbance]}, "t": t}.
    """
    x = free_response(A, t)
    styles = ("-", "--", "-.", ":")
    lines: dict[str, list] = {}
    for i, (ax, state) in enumerate(zip(axes, states, strict=True)):
        lines[state] = []
        for j, source in enumerate(states):
            (line,) = ax.plot(
                t,
                x[:, i, j],
                linestyle=styles[j % 4],
                linewidth=1.1,
                label=f"{STATE_LABELS[source]}(0) = 1 {units[source]}",
            )
            lines[state].append(line)
        ax.set_ylabel(f"{STATE_LABELS[state]} [{units[state]}]")
        ax.set_xlabel("time t [s]")
        ax.grid(True, color="0.9", linewidth=0.5)
    axes[0].legend(fontsize=6, loc="upper right")
    return {"responses": x, "lines": lines, "t": np.asarray(t)}
