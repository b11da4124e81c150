"""Profile ``notes``: the eight rules of the lecture notes (docs/rules.md §3), as declarations.

Each rule is one ``Rule`` over one of four shared tests; its limit is the
``limit`` option of ``data/profiles.yaml`` (a configuration may change it). To
add a rule of this kind: one declaration below, its limit in profiles.yaml.

Every evaluated check carries ``margin`` (docs/rules.md §6): a signed distance from
the boundary, positive when passing, in ``margin_unit``.

Sources, lecture notes:
- section 1.4: "a statically stable aircraft always has a stable phugoid"; the
  short-period "periodic time must not be less than about 1.25 seconds, otherwise
  there is a risk of Pilot Induced Oscillation";
- section 1.5: the Dutch roll, "as for the SPO it should not have a period of less
  than 1.25 seconds due to PIO"; "if Lp is negative the rolling subsidence mode is
  stable"; the spiral "is allowed to be unstable ... as long as it does not double
  amplitude in less than twenty seconds" (time to double T2 = ln 2 / lambda).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.rules.base import (
    ABSENT,
    FAIL,
    PASS,
    SUFFIX,
    Rule,
    Verdicts,
    find_mode,
    stability_margin,
)
from stabcheck.vocabulary import DUTCH_ROLL, LABEL, PHUGOID, ROLL_SPIRAL, ROLL_SUBSIDENCE, SHORT_PERIOD, SPIRAL

if TYPE_CHECKING:
    from stabcheck.rules.base import AnalysisView
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading, GradingStack

LN2 = math.log(2.0)
# cases
JUDGED, DIVERGENT, NOT_OSCILLATORY, NO_DOUBLE = 0, 1, 2, 3


def _pass(ok: np.ndarray, test: np.ndarray) -> np.ndarray:
    return np.where(test, PASS, FAIL)


def real_part(strict: bool) -> tuple[Callable[..., Verdicts], Callable[..., str]]:
    """The mode's largest Re(lambda) [1/s] against the limit: ``strict`` needs < (a neutral mode fails), else <=.

    Margin: limit - max Re(lambda) [1/s] (docs/rules.md §6, -max Re lambda for the limit 0).
    """

    def evaluate(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack | None = None) -> Verdicts:
        limit = float(options["limit"])
        v, ok, chars, coupled = find_mode(inputs, rule, limit)
        sigma, suffix = stability_margin(inputs, rule, chars, coupled)
        with np.errstate(invalid="ignore"):
            passed = sigma < limit if strict else sigma <= limit
        v.set(
            ok,
            passed=_pass(ok, passed),
            value=sigma,
            limit=limit,
            margin=limit - sigma,
            case=JUDGED,
            unit="1/s",
            margin_unit="1/s",
        )
        v.extra["suffix"] = suffix
        return v

    def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading | None = None) -> str:
        sigma, limit, passed = float(v.value[i]), float(v.limit[i]), v.passed[i] == PASS
        relation = ("<" if passed else "≥") if strict else ("≤" if passed else ">")
        return f"Re λ = {sigma:.3g} 1/s {relation} {limit:g}{SUFFIX[v.extra['suffix'][i]]}"

    return evaluate, message


def damped_period(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack | None = None) -> Verdicts:
    """Damped period >= limit [s]; a non-oscillatory mode passes (noted) unless divergent.

    Margin: 2 pi / limit - omega_d [rad/s], omega_d = 0 for real roots (docs/rules.md §6).
    """
    limit = float(options["limit"])
    v, ok, chars, _ = find_mode(inputs, rule, limit)
    period, sigma = chars["period"], chars["sigma"]
    oscillatory = ~np.isnan(period)
    with np.errstate(all="ignore"):
        omega_d = np.where(oscillatory, 2 * math.pi / period, 0.0)
        margin = 2 * math.pi / limit - omega_d
        divergent = ok & ~oscillatory & (sigma > 0)
    v.set(
        ok & oscillatory,
        passed=np.where(period >= limit, PASS, FAIL),
        value=period,
        limit=limit,
        margin=margin,
        case=JUDGED,
        margin_unit="rad/s",
    )
    v.set(
        ok & ~oscillatory & ~divergent,
        passed=PASS,
        limit=limit,
        margin=margin,
        case=NOT_OSCILLATORY,
        margin_unit="rad/s",
    )
    # A divergence never passes: the margin is the divergence rate, negative (docs/physics.md §1.6).
    v.set(divergent, passed=FAIL, limit=limit, margin=-sigma, case=DIVERGENT, margin_unit="1/s")
    v.extra["sigma"] = sigma
    return v


def damped_period_message(
    v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading | None = None
) -> str:
    rule = v.rule
    case = v.case[i]
    if case == DIVERGENT:
        return f"{LABEL[rule.mode or '']} is divergent (real root λ = {float(v.extra['sigma'][i]):.3g} 1/s > 0)"
    if case == NOT_OSCILLATORY:
        return f"{LABEL[rule.mode or '']} is not oscillatory (real roots): no period to limit"
    period, limit = float(v.value[i]), float(v.limit[i])
    return f"period {period:.3g} s {'≥' if v.passed[i] == PASS else '<'} {limit:g} s"


def roll_damping(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack | None = None) -> Verdicts:
    """lp = Lp / (rho V S b^2) < limit [-], stability axes, so the value reads the same in every unit system.

    Margin: limit - lp [-].
    """
    limit = float(options["limit"])
    v = Verdicts.empty(rule, inputs.n)
    lp = inputs.lp
    ok = ~np.isnan(lp)
    v.set(~ok, limit=limit, case=ABSENT)
    with np.errstate(invalid="ignore"):
        v.set(
            ok,
            passed=np.where(lp < limit, PASS, FAIL),
            value=lp,
            limit=limit,
            margin=limit - lp,
            case=JUDGED,
            margin_unit="-",
        )
    return v


def roll_damping_message(
    v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading | None = None
) -> str:
    lp, limit = float(v.value[i]), float(v.limit[i])
    return f"lp = {lp:.3g} {'<' if v.passed[i] == PASS else '≥'} {limit:g}"


def time_to_double(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack | None = None) -> Verdicts:
    """Stable or neutral, or time to double T2 = ln 2 / lambda >= limit [s].

    Margin: ln 2 / limit - lambda [1/s] (docs/rules.md §6).
    """
    limit = float(options["limit"])
    v, ok, chars, coupled = find_mode(inputs, rule, limit)
    sigma, double = chars["sigma"], chars["time_to_double"]
    has = ~np.isnan(double)
    margin = LN2 / limit - sigma
    v.set(ok & ~has, passed=PASS, limit=limit, margin=margin, case=NO_DOUBLE, margin_unit="1/s")
    v.set(
        ok & has,
        passed=np.where(double >= limit, PASS, FAIL),
        value=double,
        limit=limit,
        margin=margin,
        case=JUDGED,
        margin_unit="1/s",
    )
    v.extra["sigma"], v.extra["coupled"] = sigma, coupled
    return v


def time_to_double_message(
    v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading | None = None
) -> str:
    coupled = bool(v.extra["coupled"][i])  # the roll and spiral have joined: judged on the pair (docs/physics.md §1.6)
    sigma = float(v.extra["sigma"][i])
    if v.case[i] == NO_DOUBLE:
        what = f"{LABEL[ROLL_SPIRAL]} oscillation" if coupled else LABEL[SPIRAL]
        return f"{what} {'stable' if sigma < 0 else 'neutral'} (λ = {sigma:.3g} 1/s)"
    double, limit = float(v.value[i]), float(v.limit[i])
    what = " (roll–spiral oscillation)" if coupled else ""
    return f"time to double {double:.3g} s {'≥' if v.passed[i] == PASS else '<'} {limit:g} s{what}"


STRICT, NOT_STRICT = real_part(strict=True), real_part(strict=False)
RULES = (
    Rule("phugoid-stable", PHUGOID, "1/s", "notes §1.4", "every phugoid root has Re λ < 0", *STRICT),
    Rule("short-period-stable", SHORT_PERIOD, "1/s", "notes §1.4", "every short-period root has Re λ < 0", *STRICT),
    Rule(
        "short-period-period",
        SHORT_PERIOD,
        "s",
        "notes §1.4, PIO",
        "damped period ≥ 1.25 s",
        damped_period,
        damped_period_message,
    ),
    Rule(
        "dutch-roll-not-divergent", DUTCH_ROLL, "1/s", "notes §1.5", "every Dutch-roll root has Re λ ≤ 0", *NOT_STRICT
    ),
    Rule(
        "dutch-roll-period",
        DUTCH_ROLL,
        "s",
        "notes §1.5, PIO",
        "damped period ≥ 1.25 s",
        damped_period,
        damped_period_message,
    ),
    Rule(
        "roll-damping",
        None,
        "-",
        "notes §1.5",
        "lp = Lp/(ρVSb²) < 0, stability axes",
        roll_damping,
        roll_damping_message,
    ),
    Rule("roll-subsidence-stable", ROLL_SUBSIDENCE, "1/s", "notes §1.5", "roll root λ < 0", *STRICT),
    Rule(
        "spiral-time-to-double",
        SPIRAL,
        "s",
        "notes §1.5",
        "stable, or time to double ≥ 20 s",
        time_to_double,
        time_to_double_message,
    ),
)
