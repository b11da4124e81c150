"""Responses of x' = A x + B u to piecewise-constant control inputs, exactly (docs/output.md §7).

An input is a surface's deflection in degrees of one shape: ``step`` (from t = 0 on), ``pulse:T`` (for
0 <= t < T) or ``doublet:T`` (+a for 0 <= t < T, -a for T <= t < 2 T, 0 after). Several inputs add up.
Between two breakpoints the input is constant, so the zero-order hold is the exact solution: over a
step h, [x; u](t + h) = expm([[A, B], [0, 0]] h) [x; u](t) (Van Loan), from x(0) = 0 (trim).

A surface's actuator (docs/file-format.md §10) is part of the linear system: its pure delay d shifts the
surface's commanded input by d (``input_function``'s ``delays``, with the breakpoints moved the same), and its
first-order lag tau adds the deflection delta as a state, delta' = (delta_c - delta) / tau (``actuated``). A rate
limit is not linear and is not modelled.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

SHAPES = ("step", "pulse", "doublet")


@dataclass(frozen=True)
class ControlInput:
    """One ``--input``: ``surface`` deflected by ``degrees`` [deg] in ``shape`` (duration [s] for pulse, doublet)."""

    surface: str
    shape: str
    degrees: float
    duration: float | None = None

    def value(self, t: float) -> float:
        """The deflection [rad] held from time ``t`` [s] on (until the next breakpoint)."""
        a = math.radians(self.degrees)
        if t < 0:
            return 0.0
        if self.shape == "step":
            return a
        T = float(self.duration or 0.0)
        if self.shape == "pulse":
            return a if t < T else 0.0
        return a if t < T else (-a if t < 2 * T else 0.0)

    def breakpoints(self) -> tuple[float, ...]:
        """The times [s] where the deflection changes."""
        if self.shape == "step" or self.duration is None:
            return (0.0,)
        return (0.0, self.duration) if self.shape == "pulse" else (0.0, self.duration, 2 * self.duration)


def parse_input(spec: str) -> ControlInput:
    """``SURFACE:step:DEGREES``, ``SURFACE:pulse:DURATION:DEGREES`` or ``SURFACE:doublet:DURATION:DEGREES``;
    ValueError saying what was expected."""
    expected = (
        f"--input {spec!r}: expected SURFACE:step:DEGREES, SURFACE:pulse:DURATION:DEGREES or "
        "SURFACE:doublet:DURATION:DEGREES (DURATION in s, DEGREES the deflection)"
    )
    parts = spec.split(":")
    if len(parts) not in (3, 4) or not parts[0] or parts[1] not in SHAPES or (parts[1] == "step") != (len(parts) == 3):
        raise ValueError(expected)
    try:
        numbers = [float(p) for p in parts[2:]]
    except ValueError:
        raise ValueError(expected) from None
    if not all(math.isfinite(n) for n in numbers) or (len(numbers) == 2 and numbers[0] <= 0):
        raise ValueError(expected + "; DURATION > 0 and finite numbers")
    duration = numbers[0] if len(numbers) == 2 else None
    return ControlInput(parts[0], parts[1], numbers[-1], duration)


def input_function(
    inputs: Sequence[ControlInput], names: Sequence[str], delays: Mapping[str, float] | None = None
) -> Callable[[float], np.ndarray]:
    """u(t) [rad], one entry per name of ``names`` (B's columns): the sum of the inputs on each surface, each
    surface's commanded input ``delays[surface]`` [s] late (none when not given)."""
    delays = delays or {}

    def u(t: float) -> np.ndarray:
        out = np.zeros(len(names))
        for i in inputs:
            if i.surface in names:
                out[list(names).index(i.surface)] += i.value(t - delays.get(i.surface, 0.0))
        return out

    return u


def breakpoints(inputs: Sequence[ControlInput], delays: Mapping[str, float] | None = None) -> list[float]:
    """Every time [s] where a surface's commanded input changes, its delay included."""
    delays = delays or {}
    return sorted({b + delays.get(i.surface, 0.0) for i in inputs for b in i.breakpoints()})


def actuated(A: np.ndarray, B: np.ndarray, lags: Sequence[float | None]) -> tuple[np.ndarray, np.ndarray]:
    """(A', B') of x' = A x + B delta with the deflection of each input whose first-order lag tau (``lags``, one per
    column of B; None or 0 for none) is given made a state: delta' = (delta_c - delta) / tau, the inputs of B'
    being the commands delta_c. The states are x, then the lagged deflections in column order."""
    A = np.asarray(A, float)
    B = np.asarray(B, float).reshape(A.shape[0], -1)
    lagged = [j for j, lag in enumerate(lags) if lag]
    n, k, m = A.shape[0], B.shape[1], len(lagged)
    A2 = np.zeros((n + m, n + m))
    B2 = np.zeros((n + m, k))
    A2[:n, :n] = A
    B2[:n] = B
    for row, j in enumerate(lagged, start=n):
        tau = float(lags[j] or 0.0)
        A2[:n, row] = B[:, j]  # the surface acts through its deflection ...
        B2[:n, j] = 0.0  # ... not through its command
        A2[row, row], B2[row, j] = -1.0 / tau, 1.0 / tau
    return A2, B2


def forced_response(
    A: np.ndarray,
    B: np.ndarray,
    t: np.ndarray,
    u: Callable[[float], np.ndarray],
    breakpoints: Sequence[float] = (),
) -> np.ndarray:
    """x(t) from x(0) = 0: array (len(t), n) of x' = A x + B u(t) with u constant between consecutive times
    of t and ``breakpoints`` (u(tau) held from tau on), exact by the augmented matrix exponential per step.

    t : increasing times [s] from 0; u(tau) : the input vector (B's columns) held from tau.
    """
    from scipy.linalg import expm

    A = np.asarray(A, float)
    B = np.asarray(B, float).reshape(A.shape[0], -1)
    t = np.asarray(t, float)
    n, k = B.shape
    grid = np.union1d(t, [b for b in breakpoints if t[0] <= b <= t[-1]])
    augmented = np.zeros((n + k, n + k))
    augmented[:n, :n], augmented[:n, n:] = A, B
    steps = np.diff(grid)
    # One exponential per distinct step (a uniform grid has one or a few; equal to 1e-12 of the span).
    lengths, which = np.unique(np.round(steps, 12), return_inverse=True)
    transitions = expm(augmented[None, :, :] * lengths[:, None, None])
    states = np.zeros((grid.size, n))
    for j in range(steps.size):
        transition = transitions[which[j]]
        states[j + 1] = transition[:n, :n] @ states[j] + transition[:n, n:] @ u(float(grid[j]))
    return states[np.searchsorted(grid, t)]


def steady_state(A: np.ndarray, B: np.ndarray, u: np.ndarray) -> np.ndarray:
    """-A^-1 B u: where a stable step response settles."""
    return -np.linalg.solve(np.asarray(A, float), np.asarray(B, float) @ np.asarray(u, float))
