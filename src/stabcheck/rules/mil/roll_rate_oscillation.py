"""mil-roll-rate-oscillation: roll-rate oscillations, MIL-F-8785C §3.3.2.2 (p. 24).

"Following an abrupt lateral-control step, yaw control free, held until the bank angle has changed 90°": the roll
rate at its first minimum following the first peak has the same sign and is at least the fraction below of the
roll rate at the first peak (criteria/mil-f-8785c.md §10.6):

    Level   Cat. A and C   Cat. B
    1       60 %           25 %
    2       25 %           0 %
    3       no limit       no limit

The step is the one rules.mil.roll_performance uses (rules.mil.aileron_step): the surface named ``aileron`` to
the smaller of its ``max`` limits, a stand-in for the force-defined deflection of §3.3.4.3; "yaw control free" is
the rudder fixed at zero in a linear model without pedal forces. The roll rate p is the file's axes' (body or
stability). The ratio p_min/p_peak is signed (a roll-rate reversal is negative); the extrema are the zeros of p'
found on a 0.01 s grid and refined by root finding (physics.roll_response.StepResponse.extrema), up to the time
the bank angle has changed ``bank-angle`` (90°; at most physics.roll_response.HORIZON). A roll rate with no
minimum after its first peak in that time (no peak at all, or a peak then a steady fall) does not oscillate:
ratio 1, and the message says so.

Margin (docs/rules.md §6): p_min/p_peak − the required Level's ratio [-]. The requirement sets no Level 3 limit
(null in profiles.yaml; a number there sets one): with ``required-level: 3`` and no Level 3 limit the check is not
evaluated, with the reason. Not evaluated (with the reason) as roll_performance: no surface named ``aileron``, no
``max``, no lateral derivatives of it, or a swept or generated point.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.physics.roll_response import HORIZON, P_ROW, time_to_bank
from stabcheck.rules.base import ABSENT, NOT_EVALUATED, Rule, Verdicts
from stabcheck.rules.mil.aileron_step import STEP_REASONS, aileron_steps
from stabcheck.rules.mil.levels import GradingStack, best_level, fmt, graded, graded_message, limits, per_category
from stabcheck.rules.mil.roll_performance import AILERON
from stabcheck.vocabulary import MOTIONS

if TYPE_CHECKING:
    from stabcheck.rules.base import AnalysisView
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading

# cases (STEP_REASONS' codes are the not-evaluated ones)
JUDGED, NO_PEAK, NO_MINIMUM, NO_LIMIT = 10, 11, 12, 13


def check(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack) -> Verdicts:
    n = inputs.n
    v = Verdicts.empty(rule, n)
    lateral = inputs.motion[MOTIONS[1]]
    v.set(~lateral, case=ABSENT)
    low = per_category(options["min-ratio"], grading)
    change = math.radians(float(options["bank-angle"]))
    ratio, kind = np.full(n, np.nan), np.full(n, -1)
    extra = {key: np.full(n, np.nan) for key in ("peak", "t_peak", "minimum", "t_minimum", "t_bank", "deflection")}
    for s in aileron_steps(inputs, v, lateral):
        i = s.row
        t_bank = time_to_bank(s.condition, s.control, s.deflection, change)
        found = s.response.extrema(P_ROW, min(t_bank, HORIZON), count=2)
        extra["t_bank"][i], extra["deflection"][i] = t_bank, math.degrees(s.deflection)
        if found:
            extra["t_peak"][i], extra["peak"][i] = found[0]
        if len(found) >= 2:
            extra["t_minimum"][i], extra["minimum"][i] = found[1]
            ratio[i], kind[i] = found[1][1] / found[0][1], JUDGED
        else:
            ratio[i], kind[i] = 1.0, NO_MINIMUM if found else NO_PEAK
    judged = kind >= 0
    required = low[:, grading.required_level - 1]
    v.set(judged & np.isnan(required), passed=NOT_EVALUATED, value=ratio, case=NO_LIMIT)
    with np.errstate(invalid="ignore"):
        level = best_level(lambda k: np.isnan(low[:, k - 1]) | (ratio >= low[:, k - 1]))
        # the limit of the Level met, or where that Level has none (Level 3 as shipped) the one just missed
        k = np.minimum(level, 3) - 1
        every = np.arange(n)
        limit = np.where(np.isnan(low[every, k]), low[every, np.maximum(k - 1, 0)], low[every, k])
        for case in (JUDGED, NO_PEAK, NO_MINIMUM):
            rows = (kind == case) & ~np.isnan(required)
            graded(v, rows, grading, level, ratio, limit, ratio - required, case, None, "-")
    v.extra.update(extra, level=level, kind=kind)
    return v


def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    case = int(v.case[i])
    if case in STEP_REASONS:
        return STEP_REASONS[case]
    low = limits(per_category(options["min-ratio"], GradingStack.of([grading]))[0])
    x = {key: float(a[i]) for key, a in v.extra.items()}
    bank = fmt(float(options["bank-angle"]))
    before = f"before the bank angle changed {bank}°" if math.isfinite(x["t_bank"]) else f"in {HORIZON:.0f} s"
    step = f"{AILERON} step {x['deflection']:.3g}°"
    peak = f"{math.degrees(x['peak']):.3g}°/s at {x['t_peak']:.3g} s" if math.isfinite(x["peak"]) else ""
    kind = int(v.extra["kind"][i])  # JUDGED, NO_PEAK or NO_MINIMUM, also where the case is NO_LIMIT
    if kind == NO_PEAK:
        measured = f"roll rate without a peak {before} (no oscillation): ratio 1 ({step})"
    elif kind == NO_MINIMUM:
        measured = (
            f"roll rate without a minimum after its first peak ({peak}) {before} (no oscillation): ratio 1 ({step})"
        )
    else:
        minimum = f"{math.degrees(x['minimum']):.3g}°/s at {x['t_minimum']:.3g} s"
        measured = (
            f"roll rate's first minimum {float(v.value[i]):.3g} of its first peak ({peak}, minimum {minimum}; {step})"
        )
    if case == NO_LIMIT:
        level = int(v.extra["level"][i])
        return (
            f"not evaluated: {measured}, Level {min(level, 3)}; §3.3.2.2 sets no Level {grading.required_level} limit "
            "(set min-ratio's value for it to gate at that Level)"
        )

    def band(k: int) -> str:
        limit = low[k - 1]
        return "no limit" if limit is None else f"p_min/p_peak ≥ {fmt(limit)}"

    return graded_message(int(v.level[i]), grading, measured, band, f"Cat. {grading.category}")


RULE = Rule(
    "mil-roll-rate-oscillation",
    None,
    "-",
    "MIL-F-8785C §3.3.2.2",
    "roll rate's first minimum against its first peak after an aileron step",
    check,
    message,
    graded=True,
    needs=("category",),
    needs_controls=True,
)
