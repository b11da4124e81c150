"""What the MIL-F-8785C rules that step the aileron and read its time histories share (§3.3.2.2 roll-rate
oscillation, §3.3.2.4 sideslip excursion): the rows that can be stepped, with the not-evaluated cases of
rules.mil.roll_performance.

The step is roll_performance's: the surface named ``aileron`` to the smaller of its two ``max`` limits (the stand-in
for the force-defined deflection of §3.3.4.3), from wings-level trim, the rudder and elevator fixed
(physics.roll_response.StepResponse).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.physics.roll_response import StepResponse, step_deflection, surface
from stabcheck.rules.base import NOT_EVALUATED, Verdicts
from stabcheck.rules.mil.roll_performance import AILERON, NO_AILERON, NO_CONDITION, NO_MAX, NO_ROLLING, REASONS

if TYPE_CHECKING:
    from stabcheck.model import Control, FlightCondition
    from stabcheck.rules.inputs import RuleInputs

NO_ROLL_MOMENT = max(REASONS) + 1  # the aileron gives no roll acceleration (the case after roll_performance's)
STEP_REASONS = {
    **REASONS,
    NO_ROLL_MOMENT: f"not evaluated: the {AILERON!r} surface gives no roll acceleration (B's roll-rate row is 0)",
}


@dataclass(frozen=True, slots=True)
class Stepped:
    """One row that can be stepped: its index, condition, aileron, deflection [rad] and step response."""

    row: int
    condition: FlightCondition
    control: Control
    deflection: float
    response: StepResponse


def aileron_steps(inputs: RuleInputs, v: Verdicts, ok: np.ndarray) -> Iterator[Stepped]:
    """The Stepped of each row of ``ok`` that can be stepped; the other rows of
    ``ok`` get their not-evaluated case (STEP_REASONS) in ``v``."""
    n = inputs.n
    for i in np.flatnonzero(ok):
        row = np.arange(n) == i
        if inputs.condition is None:
            v.set(row, passed=NOT_EVALUATED, case=NO_CONDITION)
            continue
        condition = inputs.condition(int(i))
        control = surface(condition, AILERON)
        step = None if control is None else step_deflection(control)
        if control is None or control.lateral is None or step is None:
            case = NO_AILERON if control is None else NO_ROLLING if control.lateral is None else NO_MAX
            v.set(row, passed=NOT_EVALUATED, case=case)
            continue
        response = StepResponse(condition, control, step)
        if response.sense == 0:
            v.set(row, passed=NOT_EVALUATED, case=NO_ROLL_MOMENT)
            continue
        yield Stepped(int(i), condition, control, step, response)
