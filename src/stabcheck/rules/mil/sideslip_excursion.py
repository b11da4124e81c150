"""mil-sideslip-excursion: sideslip excursions, MIL-F-8785C §3.3.2.4 (p. 24).

"Following an abrupt lateral-control step, yaw control free": Δβ/k at most (criteria/mil-f-8785c.md §10.7)

    Level   Cat. A                    Cat. B and C
    1       6° adverse, 2° proverse   10° adverse, 3° proverse
    2       15° adverse, 4° proverse  15° adverse, 4° proverse
    3       no limit                  no limit

with Δβ the largest excursion within 2 s or half a Dutch-roll period, whichever is greater, and k the ratio of the
commanded bank-angle change to the one §3.3.4 requires (§6.2.6). The step is rules.mil.roll_performance's (the
surface named ``aileron`` to the smaller of its ``max`` limits, the stand-in for the §3.3.4 command), so the
command is the §3.3.4 one and k = 1. "Yaw control free" is the rudder fixed at zero in a linear model without
pedal forces.

Sideslip β = v/V (Etkin & Reid; v the side velocity, positive toward the right wing): β > 0 when the relative wind
comes from the right, the nose left of the flight path. Adverse sideslip opposes the roll: the nose yawed away from
the turn, β > 0 in a roll to the right, β < 0 in a roll to the left; proverse the other sense. The roll's sense is
the one the step commands (physics.roll_response.StepResponse.sense). Δβ adverse and proverse are the largest
excursions from trim (β = 0) in each sense within the window from the command (``min-window`` 2 s, or
``dutch-roll-periods`` 0.5 times the Dutch roll's damped period 2π/ωd when it oscillates): the extrema of β are
the zeros of v' found on a 0.01 s grid and refined by root finding, and the window's end.

Margin (docs/rules.md §6): the smaller of (adverse limit − Δβ adverse) and (proverse limit − Δβ proverse) of the
required Level [deg]; the value and limit are the side that sets it. With ``required-level: 3`` and no Level 3
limit (null, as shipped) the check is not evaluated, with the reason. Not evaluated as roll_performance: no
surface named ``aileron``, no ``max``, no lateral derivatives of it, or a swept or generated point.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.physics.roll_response import V_ROW
from stabcheck.rules.base import ABSENT, NOT_EVALUATED, Rule, Verdicts
from stabcheck.rules.mil.aileron_step import STEP_REASONS, aileron_steps
from stabcheck.rules.mil.levels import GradingStack, best_level, fmt, graded, graded_message, limits, per_category
from stabcheck.rules.mil.roll_performance import AILERON
from stabcheck.vocabulary import DUTCH_ROLL, MOTIONS

if TYPE_CHECKING:
    from stabcheck.physics.roll_response import StepResponse
    from stabcheck.rules.base import AnalysisView
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading

K = 1.0  # commanded phi_t / the phi_t §3.3.4 requires: the step is the §3.3.4 command's stand-in
# cases (STEP_REASONS' codes are the not-evaluated ones)
ADVERSE, PROVERSE, NO_LIMIT = 10, 11, 12


def excursions(response: StepResponse, window: float) -> tuple[float, float]:
    """(Δβ adverse, Δβ proverse) [deg], each >= 0, the largest excursions from trim in each sense within
    ``window`` [s] from the command (module docstring)."""
    betas = [value for _, value in response.extrema(V_ROW, window)] + [float(response.state(window)[V_ROW]), 0.0]
    signed = response.sense * np.degrees(np.array(betas) / response.V)  # > 0: adverse
    return float(max(signed.max(), 0.0)), float(max(-signed.min(), 0.0))


def check(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack) -> Verdicts:
    n = inputs.n
    v = Verdicts.empty(rule, n)
    lateral = inputs.motion[MOTIONS[1]]
    v.set(~lateral, case=ABSENT)
    adverse_max = per_category(options["max-adverse"], grading)
    proverse_max = per_category(options["max-proverse"], grading)
    dutch = inputs.modes[DUTCH_ROLL]
    period = np.where(dutch.found & dutch.chars["oscillatory"], dutch.chars["period"], np.nan)
    window = np.fmax(float(options["min-window"]), float(options["dutch-roll-periods"]) * period)
    adverse, proverse, deflection = np.full(n, np.nan), np.full(n, np.nan), np.full(n, np.nan)
    stepped = np.zeros(n, bool)
    for s in aileron_steps(inputs, v, lateral):
        adverse[s.row], proverse[s.row] = excursions(s.response, float(window[s.row]))
        deflection[s.row], stepped[s.row] = math.degrees(s.deflection), True
    adverse, proverse = adverse / K, proverse / K
    r = grading.required_level - 1
    with np.errstate(invalid="ignore"):
        level = best_level(
            lambda k: (
                (np.isnan(adverse_max[:, k - 1]) | (adverse <= adverse_max[:, k - 1]))
                & (np.isnan(proverse_max[:, k - 1]) | (proverse <= proverse_max[:, k - 1]))
            )
        )
        to_adverse, to_proverse = adverse_max[:, r] - adverse, proverse_max[:, r] - proverse
        no_limit = np.isnan(to_adverse) & np.isnan(to_proverse)
        side_adverse = np.isnan(to_proverse) | (to_adverse <= to_proverse)
        margin = np.where(side_adverse, to_adverse, to_proverse)
        k = np.minimum(level, 3) - 1
        rows = np.arange(n)
        value = np.where(side_adverse, adverse, proverse)
        # the side's limit of the Level met, or where that Level has none (Level 3 as shipped) the one just missed
        side_max = np.where(side_adverse[:, None], adverse_max, proverse_max)
        limit = np.where(np.isnan(side_max[rows, k]), side_max[rows, np.maximum(k - 1, 0)], side_max[rows, k])
        v.set(stepped & no_limit, passed=NOT_EVALUATED, value=value, case=NO_LIMIT)
        for case, side in ((ADVERSE, side_adverse), (PROVERSE, ~side_adverse)):
            graded(v, stepped & ~no_limit & side, grading, level, value, limit, margin, case, None, "deg")
    v.extra.update(adverse=adverse, proverse=proverse, window=window, period=period, deflection=deflection, level=level)
    return v


def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    case = int(v.case[i])
    if case in STEP_REASONS:
        return STEP_REASONS[case]
    one = GradingStack.of([grading])
    adverse_max = limits(per_category(options["max-adverse"], one)[0])
    proverse_max = limits(per_category(options["max-proverse"], one)[0])
    x = {key: float(a[i]) for key, a in v.extra.items()}
    periods = float(options["dutch-roll-periods"])
    share = "half the Dutch-roll period" if periods == 0.5 else f"{periods:g} × the Dutch-roll period"
    if math.isnan(x["period"]):
        period = "no Dutch-roll oscillation"
    elif x["window"] > float(options["min-window"]):
        period = f"{share} {periods * x['period']:.3g} s"
    else:
        period = f"{fmt(float(options['min-window']))} s ≥ {share}"
    measured = (
        f"Δβ/k {x['adverse']:.3g}° adverse, {x['proverse']:.3g}° proverse within {x['window']:.3g} s ({period}; "
        f"k = 1, {AILERON} step {x['deflection']:.3g}°)"
    )
    if case == NO_LIMIT:
        return (
            f"not evaluated: {measured}, Level {min(int(x['level']), 3)}; §3.3.2.4 sets no Level "
            f"{grading.required_level} limit (set max-adverse's and max-proverse's values for it to gate at that Level)"
        )

    def band(k: int) -> str:
        a, p = adverse_max[k - 1], proverse_max[k - 1]
        parts = [f"≤ {fmt(a)}° adverse" if a is not None else "", f"≤ {fmt(p)}° proverse" if p is not None else ""]
        return ", ".join(part for part in parts if part) or "no limit"

    return graded_message(int(v.level[i]), grading, measured, band, f"Cat. {grading.category}")


RULE = Rule(
    "mil-sideslip-excursion",
    None,
    "deg",
    "MIL-F-8785C §3.3.2.4",
    "sideslip excursion Δβ/k after an aileron step, adverse and proverse",
    check,
    message,
    graded=True,
    needs=("category",),
    needs_controls=True,
)
