"""The bank angle after an abrupt step of a lateral control (docs/file-format.md §10; MIL-F-8785C §3.3.4, 14 CFR
23.157).

The lateral linear model x' = A x + B delta of physics.statespace (x = (v, p, r, phi)), from trimmed wings-level
flight (x(0) = 0), the surface stepped to ``deflection`` [rad] at t = 0 and every other surface (rudder, elevator)
held fixed. With the actuator's first-order lag tau the deflection obeys delta' = (delta_c - delta) / tau, and its
pure delay d shifts the whole response by d. The response is exact: the augmented system z = (x, delta, 1) is
linear and constant, z(t) = expm(A_z t) z(0) (scipy.linalg.expm), and the time the bank angle first reaches the
target is found by bracketing |phi| on a fine grid and refining the crossing with scipy.optimize.brentq.
StepResponse gives the whole state after the step and the extrema of any of its rows, found the same way (the
zeros of the row's rate), for the criteria that read the roll rate and the sideslip.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.physics.statespace import systems

if TYPE_CHECKING:
    from stabcheck.model import Control, FlightCondition

PHI = 3  # the bank angle's row in the lateral state (v, p, r, phi)
STEP = 0.01  # [s] the grid that brackets the first crossing
HORIZON = 60.0  # [s] the longest time searched


def surface(condition: FlightCondition, name: str) -> Control | None:
    """The condition's control surface called ``name``, None when it has none."""
    return next((s for s in condition.controls if s.name == name), None)


def step_deflection(control: Control) -> float | None:
    """The step a roll both ways can use [rad]: the smaller magnitude of the two ``max`` limits (the model is
    linear, so a roll left and a roll right differ only by the deflection's size); None without ``max``."""
    if control.max is None:
        return None
    return math.radians(min(abs(control.max[0]), abs(control.max[1])))


def _augmented(condition: FlightCondition, control: Control, deflection: float) -> tuple[np.ndarray, np.ndarray]:
    """(A_z, z0) of the linear system z' = A_z z whose phi row is the response to the step (module docstring)."""
    system = systems(condition)["lateral"]
    A, B = system["A"], system["B"][:, list(system["inputs"]).index(control.name)]
    lag = control.lag or 0.0
    if lag > 0:  # z = (x, delta, delta_c)
        Az = np.zeros((6, 6))
        Az[:4, :4], Az[:4, 4] = A, B
        Az[4, 4], Az[4, 5] = -1.0 / lag, 1.0 / lag
        z0 = np.zeros(6)
        z0[5] = deflection
    else:  # z = (x, delta)
        Az = np.zeros((5, 5))
        Az[:4, :4], Az[:4, 4] = A, B
        z0 = np.zeros(5)
        z0[4] = deflection
    return Az, z0


def _excess(s: float, Az: np.ndarray, z: np.ndarray, change: float) -> float:
    """|phi| a time s after the state z, less ``change`` [rad]."""
    from scipy.linalg import expm

    return float(abs((expm(Az * s) @ z)[PHI])) - change


def time_to_bank(
    condition: FlightCondition, control: Control, deflection: float, change: float, horizon: float = HORIZON
) -> float:
    """The first time [s] at which |phi| reaches ``change`` [rad] after the step (module docstring); inf when it
    does not within ``horizon`` [s]."""
    from scipy.linalg import expm  # scipy is imported only when a roll is timed: start-up stays light
    from scipy.optimize import brentq

    Az, z0 = _augmented(condition, control, deflection)
    delay = control.delay or 0.0
    step = expm(Az * STEP)
    z, t = z0, 0.0
    while t < horizon:
        z_next = step @ z
        if abs(z_next[PHI]) >= change:
            return delay + t + brentq(_excess, 0.0, STEP, args=(Az, z, change), xtol=1e-12, rtol=1e-12)
        z, t = z_next, t + STEP
    return math.inf


V_ROW, P_ROW = 0, 1  # the side velocity's and the roll rate's rows in the lateral state (v, p, r, phi)


class StepResponse:
    """The time histories after the step of one surface (module docstring), for the criteria that read more than
    the bank angle (MIL-F-8785C §3.3.2.2 roll-rate oscillation, §3.3.2.4 sideslip excursion).

    Times are from the command [s]: the pure delay d shifts the response, so the state is 0 until t = d. ``sense``
    is +1 when the step commands a roll to the right (the rolling moment of B delta gives p' > 0 as the deflection
    takes effect, also through a lag), -1 to the left and 0 when the surface gives no roll acceleration.
    """

    def __init__(self, condition: FlightCondition, control: Control, deflection: float) -> None:
        self.Az, self.z0 = _augmented(condition, control, deflection)
        self.delay = control.delay or 0.0
        self.V = condition.V
        self.sense = float(np.sign(self.Az[P_ROW, 4] * deflection))

    def state(self, t: float) -> np.ndarray:
        """(4,) the lateral state (v, p, r, phi) at the time ``t`` [s] from the command."""
        from scipy.linalg import expm

        s = t - self.delay
        return np.zeros(4) if s <= 0 else (expm(self.Az * s) @ self.z0)[:4]

    def extrema(self, row: int, end: float, count: int | None = None, step: float = STEP) -> list[tuple[float, float]]:
        """The local extrema of the state ``row`` before the time ``end`` [s] from the command: (time [s], value)
        in time order, the first ``count`` only when given. Its rate (A_z z)[row] is bracketed where it changes
        sign on a grid of ``step`` seconds and each zero refined by scipy.optimize.brentq (the response is linear,
        so the rate is exact at every time)."""
        from scipy.linalg import expm
        from scipy.optimize import brentq

        def rate(s: float, z: np.ndarray) -> float:
            return float((self.Az @ (expm(self.Az * s) @ z))[row])

        one = expm(self.Az * step)
        found: list[tuple[float, float]] = []
        z, s, span = self.z0, 0.0, end - self.delay
        before = float((self.Az @ z)[row])
        while s < span and (count is None or len(found) < count):
            h = min(step, span - s)
            z_next = one @ z if h == step else expm(self.Az * h) @ z
            after = float((self.Az @ z_next)[row])
            if (before == 0.0 and s > 0) or before * after < 0:  # a rate of 0 at t = 0 (a lag's start) is no extremum
                ds = 0.0 if before == 0.0 else brentq(rate, 0.0, h, args=(z,), xtol=1e-13, rtol=1e-13)
                found.append((self.delay + s + ds, float((expm(self.Az * ds) @ z)[row])))
            z, s, before = z_next, s + h, after
        return found
