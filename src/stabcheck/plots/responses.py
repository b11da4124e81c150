"""Free responses of the linear motions: x(t) = expm(A t) x0 from a small physical x0 in each state (docs/output.md §7).

A = M^-1 K is the state matrix of equations.py (stability or body axes as the file gives
them); states (u, w, q, theta) and (v, p, r, phi). Each state is disturbed in turn by
``disturbances``: 1 m/s (SI) or 1 ft/s (imperial) in u and v, 1 degree of incidence in w
(w = V^2/U0 x 1 deg, V in stability axes), 1 deg/s in q, p, r and 1 deg in theta, phi; angles
and rates are drawn in degrees. A response that grows past ``linear_bounds`` (10 % of V, 10 deg,
10 deg/s) has left the range where the linear equations hold: ``leaves_linear_range``. The time
span follows the slowest mode: ``time_span`` below.
"""

from __future__ import annotations

import math

import numpy as np

from stabcheck.physics import statespace

STATE_LABELS = {"u": "u", "w": "w", "q": "q", "theta": "θ", "v": "v", "p": "p", "r": "r", "phi": "φ"}
ANGULAR_UNITS = {"q": "deg/s", "theta": "deg", "p": "deg/s", "r": "deg/s", "phi": "deg"}
SPEED_UNITS = {"SI": "m/s", "imperial": "ft/s"}
SPEEDS = ("u", "w", "v")
DISTURBANCE_DEG = 1.0  # [deg] in theta, phi and the incidence (w); [deg/s] in q, p, r
DISTURBANCE_SPEED = 1.0  # [m/s or ft/s, the file's speed unit] in u and v
LINEAR_ANGLE = 10.0  # [deg] and [deg/s]: an angle or rate past this has left the linear range
LINEAR_SPEED = 0.10  # [-] of V: a speed perturbation past this has left the linear range


def state_units(states, units: str) -> dict:
    """Each state's drawn unit: u, w, v in the file's speed unit [m/s or ft/s], rates [deg/s], angles [deg]."""
    return {s: ANGULAR_UNITS.get(s, SPEED_UNITS[units]) for s in states}


def display_scale(states) -> np.ndarray:
    """Per state, the factor from the state's own unit (rad, rad/s, speed) to the drawn one (deg, deg/s, speed)."""
    return np.array([1.0 if s in SPEEDS else 180.0 / math.pi for s in states])


def disturbances(states, V: float, U0: float) -> np.ndarray:
    """The initial disturbance of each state in its own unit [speed, rad/s, rad]: 1 speed unit in u and v,
    1 deg/s in the rates, 1 deg in the angles, and in w the 1 deg of incidence alpha = atan(W/U) to first
    order at constant U: w = V^2/U0 x 1 deg (= V x 1 deg in stability axes). V, U0 in the file's speed unit."""
    degree = math.radians(DISTURBANCE_DEG)
    values = {"u": DISTURBANCE_SPEED, "v": DISTURBANCE_SPEED, "w": V * V / U0 * degree}
    return np.array([values.get(s, degree) for s in states])


def disturbance_text(state: str, value: float, unit: str) -> str:
    """The legend's text of one disturbance in drawn units, e.g. "θ(0) = 1 deg", "w(0) = 3.07 ft/s (α + 1°)"."""
    text = f"{STATE_LABELS[state]}(0) = {value:.3g} {unit}"
    return text + f" (α + {DISTURBANCE_DEG:g}°)" if state == "w" else text


def linear_bounds(states, V: float) -> np.ndarray:
    """Per state, the drawn magnitude past which the linear equations no longer hold: LINEAR_SPEED x V for the
    speeds [speed unit], LINEAR_ANGLE for the angles [deg] and rates [deg/s]."""
    return np.array([LINEAR_SPEED * V if s in SPEEDS else LINEAR_ANGLE for s in states])


def leaves_linear_range(y, t, bounds) -> dict | None:
    """The first time a drawn response exceeds its state's bound: {"time" [s], "state", "source"} (the state
    that exceeds and the state disturbed), or None when every response stays inside.

    y : array (len(t), n, n) of drawn responses ([k, i, j]: state i after a disturbance in j); bounds : (n,).
    """
    outside = np.abs(np.asarray(y)) > np.asarray(bounds)[None, :, None]
    if not outside.any():
        return None
    k, i, j = np.argwhere(outside)[0]  # argwhere's rows are in index order: the first has the earliest time
    return {"time": float(t[k]), "state": int(i), "source": int(j)}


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

    x(t) = expm(A t) x0 (the exact solution of x' = A x). On an even grid from 0 (the pictures' np.linspace)
    the transition over one step, expm(A h), is computed once and x(t_k) = expm(A h)^k x0 by k products (exact
    to rounding; expm of every A t_k separately cost seconds on a long span, each scaled and squared anew);
    otherwise scipy.linalg.expm on the stack of A t.
    """
    from scipy.linalg import expm

    A = np.asarray(A, float)
    t = np.asarray(t, float)
    steps = np.diff(t)
    if t.size < 3 or t[0] != 0.0 or not np.allclose(steps, steps[0], rtol=1e-9, atol=0.0):
        return expm(A[None, :, :] * t[:, None, None])
    step = expm(A * steps[0])
    out = np.empty((t.size, *A.shape))
    out[0] = np.eye(A.shape[0])
    for k in range(1, t.size):
        out[k] = out[k - 1] @ step
    return out


def draw_responses(axes, A, states, units: dict, t, V: float, U0: float | None = None) -> dict:
    """One panel per state: its response to the ``disturbances`` in each state, angles and rates in degrees.

    axes : a sequence of len(states) Axes; states : state names (equations.py order);
    units : state -> drawn unit text (``state_units``); t : times [s]; V : airspeed and U0 = V cos alpha0
    [the file's speed unit] (U0 default V).
    The legend (the disturbances) goes to the right of the axes' figure (or subfigure). Where a response leaves
    the linear range (``leaves_linear_range``) each panel gets a dotted line at that time and the panel of the
    state that left it the note "divergent: leaves the linear range after t = ... s (|state| > bound)"
    ("divergent" when A has a root with Re > 0).
    Returns {"responses": array (len(t), n, n) of unit responses, "drawn": the drawn array (disturbance x
    unit response x display scale), "initial": the drawn disturbances (n,), "lines": {state: [Line2D per
    disturbance]}, "t": t, "divergent": bool, "linear_range": leaves_linear_range's dict or None,
    "note": the note's Text or None}.
    """
    x = free_response(A, t)
    t = np.asarray(t, float)
    x0 = disturbances(states, V, V if U0 is None else U0)
    scale = display_scale(states)
    y = x * x0[None, None, :] * scale[None, :, None]
    initial = x0 * scale
    styles = ("-", "--", "-.", ":")
    lines: dict[str, list] = {}
    for i, (ax, state) in enumerate(zip(axes, states, strict=True)):
        lines[state] = []
        for j, source in enumerate(states):
            (line,) = ax.plot(
                t,
                y[:, i, j],
                linestyle=styles[j % 4],
                linewidth=1.1,
                label=disturbance_text(source, initial[j], units[source]),
            )
            lines[state].append(line)
        ax.set_ylabel(f"{STATE_LABELS[state]} [{units[state]}]")
        ax.set_xlabel("time t [s]")
        ax.grid(True, color="0.9", linewidth=0.5)
    axes[0].figure.legend(handles=lines[states[0]], fontsize=8, loc="outside right upper")
    divergent = bool(np.any(np.linalg.eigvals(np.asarray(A, float)).real > 0))
    exit_, note = mark_linear_range(axes, states, units, y, t, V, divergent)
    return {
        "responses": x,
        "drawn": y,
        "initial": initial,
        "lines": lines,
        "t": t,
        "divergent": divergent,
        "linear_range": exit_,
        "note": note,
    }


def disturbance_title(motion: str, states, units: dict) -> str:
    """The panel row's title saying the disturbances, e.g. "lateral motion from v(0) = 1 ft/s, p(0) = 1 deg/s,
    r(0) = 1 deg/s, φ(0) = 1 deg (one at a time)"."""
    parts = [
        f"α(0) = {DISTURBANCE_DEG:g} deg (w)"
        if s == "w"
        else f"{STATE_LABELS[s]}(0) = {DISTURBANCE_SPEED if s in SPEEDS else DISTURBANCE_DEG:g} {units[s]}"
        for s in states
    ]
    return f"{motion} motion from {', '.join(parts)} (one at a time)"


def mark_linear_range(axes, states, units: dict, y, t, V: float, divergent: bool) -> tuple:
    """Where the drawn responses y (len(t), n, m) leave the linear range (``leaves_linear_range``): a dotted line
    at that time in each panel and the note "[divergent: ]leaves the linear range after t = ... s (|state| >
    bound)" in the panel of the state that left it. Returns (leaves_linear_range's dict or None, the note's Text
    or None)."""
    bounds = linear_bounds(states, V)
    exit_ = leaves_linear_range(y, t, bounds)
    if exit_ is None:
        return None, None
    for ax in axes:
        ax.axvline(exit_["time"], color="tab:red", linestyle=":", linewidth=1.0)
    state = states[exit_["state"]]
    note = axes[exit_["state"]].annotate(
        f"{'divergent: ' if divergent else ''}leaves the\nlinear range after t = {exit_['time']:.3g} s\n"
        f"(|{STATE_LABELS[state]}| > {bounds[exit_['state']]:.3g} {units[state]})",
        (0.03, 0.97),
        xycoords="axes fraction",
        va="top",
        fontsize=8,
        color="tab:red",
        bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.85, "pad": 1.0},
    )
    return exit_, note


def draw_forced(axes, states, units: dict, t, drawn, V: float, divergent: bool, label: str) -> dict:
    """One panel per state of a forced response from trim: drawn (len(t), n) in drawn units (``display_scale``),
    the line labelled ``label`` (the inputs); the linear range marked as ``mark_linear_range``.
    Returns {"drawn", "t", "lines": {state: Line2D}, "divergent", "linear_range", "note"}."""
    t = np.asarray(t, float)
    lines = {}
    for i, (ax, state) in enumerate(zip(axes, states, strict=True)):
        (lines[state],) = ax.plot(t, drawn[:, i], linewidth=1.2, label=label)
        ax.set_ylabel(f"{STATE_LABELS[state]} [{units[state]}]")
        ax.set_xlabel("time t [s]")
        ax.grid(True, color="0.9", linewidth=0.5)
    exit_, note = mark_linear_range(axes, states, units, np.asarray(drawn)[:, :, None], t, V, divergent)
    return {"drawn": drawn, "t": t, "lines": lines, "divergent": divergent, "linear_range": exit_, "note": note}
