"""Profiles ``cs-25`` and ``cs-23``: the certification texts a linear model can check (docs/rules.md §11).

Texts (eCFR, 14 CFR; CS-25.181 mirrors 14 CFR 25.181, CS-23 before amendment 5 mirrors 14 CFR 23.181 before
Amendment 23-64):

- 25.181(a) and 23.181(a): any short period oscillation "must be heavily damped with the primary controls
  (1) free and (2) in a fixed position". "Heavily damped" has no number in the rule and none was found in
  guidance: ``cs-short-period-damping`` is a configurable damping-ratio limit whose shipped default, 0.30,
  is a stand-in, MIL-F-8785C §3.2.2.1.2 Table IV's Level 1 Category B lower bound (data/profiles.yaml).
- 25.181(b): the Dutch roll "must be positively damped with controls free": ``cs-25-dutch-roll-damping``,
  zeta_d > 0.
- 23.181(b): the Dutch roll "must be damped to 1/10 amplitude in (1) seven (7) cycles below 18,000 feet and
  (2) thirteen (13) cycles from 18,000 feet to the certified maximum altitude": ``cs-23-dutch-roll-damping``.
  The amplitude after N cycles is exp(-2 pi N zeta / sqrt(1 - zeta^2)), so the requirement is
  zeta >= ln(1/r) / sqrt((2 pi N)^2 + ln(1/r)^2) with r = 1/10: 0.0523 for N = 7, 0.0282 for N = 13. The
  altitude is the condition's standard-atmosphere altitude (the written ``altitude``, or the altitude of its
  ``rho``: rules.inputs.RuleInputs.altitude_m); where it is unknown the stricter requirement (below 18 000 ft)
  applies and the message says so.

The static-stability proxies of both profiles (a linear model has no stick or pedal forces, so these stand
for 23.171-23.177 / 25.171-25.177; they are not the certification text): ``static-margin``
Kn = -Cma / CLa >= limit (default 0.05, a margin commonly used in preliminary design; configurable),
``weathercock-stability`` Cnb > 0 and ``dihedral-effect`` Clb < 0, from physics.nondimensional.static_coefficients
(stability axes; CLa is the file's, or the normal-force slope CLa + CD where a dimensional file gives none,
which gives a smaller Kn for a stable aircraft).

14 CFR 23.157 (same edition): the airplane must roll "from a steady 30° banked turn through an angle of 60°"
(a) at takeoff within 5 s (6,000 lb or less; above, (W + 500)/1,300 s, at most 10 s) and (b) on approach within
4 s (above 6,000 lb, (W + 2,800)/2,200 s, at most 7 s): ``cs-23-rate-of-roll``, in the profile (omitted for a
condition without control surfaces: Rule.needs_controls), the time to a 60° bank change after the step of the
surface named ``aileron`` to its ``max`` (rules.mil.roll_performance.step_times, the exact lateral linear model).
A steady banked turn held by fixed trim controls is an equilibrium of the linear model, so the change from it is
the step response from wings level. W = m g of the condition, in lb. The file
does not say whether the condition is the takeoff or the approach configuration: option ``takeoff`` (default
false: (b), whose time is the shorter at every weight).

Margins (docs/rules.md §6): zeta - limit [-] for the damping rules (-max Re lambda [1/s] where the mode has no
damping ratio: real roots of both signs); Kn - limit [-]; Cnb - limit and limit - Clb [1/rad];
limit - time [s] for the rate of roll.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.physics.nondimensional import LIFT_SLOPE_SOURCES
from stabcheck.rules.base import ABSENT, FAIL, NOT_EVALUATED, PASS, Rule, Verdicts, find_mode, frequency_and_damping
from stabcheck.rules.mil import roll_performance
from stabcheck.rules.mil.levels import THIRD_PREFIX, fmt, judged_short_period
from stabcheck.vocabulary import DUTCH_ROLL, LABEL, SHORT_PERIOD

if TYPE_CHECKING:
    from stabcheck.rules.base import AnalysisView
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading, GradingStack

FOOT = 0.3048  # [m], exact (the altitude limits are in feet, the condition's altitude in metres)
POUND_FORCE = 0.45359237 * 9.80665  # [N], exact (the weights of 23.157 are in lb)
# cases
JUDGED, NO_DAMPING, DIVERGENT, NO_LONGITUDINAL, NO_LIFT_SLOPE = 0, 1, 2, 3, 4
# cs-23-rate-of-roll's cases are rules.mil.roll_performance's
NOT_REACHED = roll_performance.NOT_REACHED


def damping_ratio_for_cycles(cycles: float | np.ndarray, amplitude_ratio: float) -> np.ndarray:
    """The least damping ratio [-] that reduces an oscillation to ``amplitude_ratio`` of its amplitude in
    ``cycles`` damped periods: ln(1/r) / sqrt((2 pi N)^2 + ln(1/r)^2) (exp(-2 pi N zeta / sqrt(1 - zeta^2)) = r)."""
    k = math.log(1.0 / amplitude_ratio)
    return k / np.sqrt((2 * math.pi * np.asarray(cycles, float)) ** 2 + k * k)


def _judge_damping(
    v: Verdicts,
    ok: np.ndarray,
    chars: dict,
    limit: np.ndarray | float,
    strict: bool,
    divergent: np.ndarray | None = None,
) -> np.ndarray:
    """Fill the rows of ``ok``: zeta against ``limit`` (> when ``strict``, else >=), a mode without a damping
    ratio (real roots of both signs) fails on -max Re lambda; ``divergent`` (N,) a divergent remaining
    short-period root (NaN: none) fails first. Returns zeta (N,)."""
    _, zeta = frequency_and_damping(chars)
    limit = np.broadcast_to(np.asarray(limit, float), (v.n,))
    is_divergent = ok & ~np.isnan(divergent) if divergent is not None else np.zeros(v.n, bool)
    rest = ok & ~is_divergent
    none = rest & np.isnan(zeta)
    with np.errstate(invalid="ignore"):
        passed = zeta > limit if strict else zeta >= limit
    v.set(rest & ~none, passed=np.where(passed, PASS, FAIL), value=zeta, limit=limit, margin=zeta - limit, case=JUDGED)
    v.set(rest & ~none, margin_unit="-")
    v.set(none, passed=FAIL, limit=limit, margin=-chars["sigma"], case=NO_DAMPING, margin_unit="1/s")
    if divergent is not None:
        v.set(is_divergent, passed=FAIL, value=divergent, limit=0.0, margin=-divergent, case=DIVERGENT)
        v.set(is_divergent, unit="1/s", margin_unit="1/s")
    v.extra["zeta"] = zeta
    return zeta


def short_period_damping(
    inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack | None = None
) -> Verdicts:
    """zeta_sp >= min-damping-ratio ("heavily damped"); the pitch oscillation judged is the one the MIL-F-8785C
    rules judge (rules.mil.levels.judged_short_period: a third oscillatory pair when it has taken a root)."""
    limit = float(options["min-damping-ratio"])
    v, ok, chars, _ = find_mode(inputs, rule, limit)
    judged, third, divergent = judged_short_period(inputs, chars)
    _judge_damping(v, ok, judged, limit, strict=False, divergent=divergent)
    v.extra["third"] = third
    return v


def dutch_roll_positive(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack | None = None) -> Verdicts:
    """zeta_d > min-damping-ratio (0: "positively damped")."""
    limit = float(options["min-damping-ratio"])
    v, ok, chars, _ = find_mode(inputs, rule, limit)
    _judge_damping(v, ok, chars, limit, strict=True)
    return v


def dutch_roll_cycles(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack | None = None) -> Verdicts:
    """zeta_d >= the damping ratio that damps to ``amplitude-ratio`` in ``cycles-below`` cycles below
    ``altitude-ft``, in ``cycles-above`` cycles at or above it (the stricter where the altitude is unknown)."""
    boundary = float(options["altitude-ft"]) * FOOT
    altitude = inputs.altitude_m
    with np.errstate(invalid="ignore"):
        above = altitude >= boundary
    cycles = np.where(above, float(options["cycles-above"]), float(options["cycles-below"]))
    limit = damping_ratio_for_cycles(cycles, float(options["amplitude-ratio"]))
    v, ok, chars, _ = find_mode(inputs, rule)
    v.set(~ok, limit=limit)
    _judge_damping(v, ok, chars, limit, strict=False)
    v.extra.update(cycles=cycles, above=above, known=~np.isnan(altitude))
    return v


def damping_message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading | None = None) -> str:
    rule = v.rule
    label = LABEL[rule.mode or ""]
    case, limit = v.case[i], float(v.limit[i])
    symbol = "ζsp" if rule.mode == SHORT_PERIOD else "ζd"
    prefix = THIRD_PREFIX if "third" in v.extra and v.extra["third"][i] else ""
    if case == DIVERGENT:
        return f"{prefix}short-period real root λ = {float(v.value[i]):.3g} 1/s divergent: not damped"
    if case == NO_DAMPING:
        return f"{prefix}{label} divergent (real roots of both signs): not damped"
    zeta, passed = float(v.value[i]), v.passed[i] == PASS
    strict = rule.id == CS_25_DUTCH_ROLL
    relation = (">" if passed else "≤") if strict else ("≥" if passed else "<")
    text = f"{prefix}{symbol} {zeta:.3g} {relation} {fmt(limit) if limit >= 0.1 else f'{limit:.3g}'}"
    if "cycles" in v.extra:
        cycles = round(float(v.extra["cycles"][i]))
        feet = f"{float(options['altitude-ft']):,.0f}".replace(",", " ")
        if not v.extra["known"][i]:
            where = f"altitude unknown: judged as below {feet} ft"
        else:
            where = f"{'at or above' if v.extra['above'][i] else 'below'} {feet} ft"
        ratio = float(options["amplitude-ratio"])
        text += f" (to 1/{1 / ratio:g} amplitude in {cycles} cycles, {where})"
    return text


def static_margin(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack | None = None) -> Verdicts:
    """Kn = -Cma / CLa >= limit; a lift-curve slope that is not positive fails (no static margin exists)."""
    limit = float(options["limit"])
    v = Verdicts.empty(rule, inputs.n)
    s = inputs.static
    present = inputs.motion["longitudinal"]
    slope = s["CLa"]
    with np.errstate(all="ignore"):
        kn = -s["Cma"] / slope
        good = present & (slope > 0) & np.isfinite(kn)
        v.set(~present, passed=NOT_EVALUATED, limit=limit, case=NO_LONGITUDINAL)
        v.set(
            good,
            passed=np.where(kn >= limit, PASS, FAIL),
            value=kn,
            limit=limit,
            margin=kn - limit,
            case=JUDGED,
            margin_unit="-",
        )
        v.set(present & ~good, passed=FAIL, limit=limit, margin=np.minimum(slope, 0.0), case=NO_LIFT_SLOPE)
        v.set(present & ~good, margin_unit="1/rad")
    v.extra.update(slope=slope, source=s["CLa_source"])
    return v


def static_margin_message(
    v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading | None = None
) -> str:
    case = v.case[i]
    if case == NO_LONGITUDINAL:
        return "not evaluated: the file gives no longitudinal derivatives"
    if case == NO_LIFT_SLOPE:
        return f"lift-curve slope {float(v.extra['slope'][i]):.3g} /rad is not positive: no static margin"
    kn, limit = float(v.value[i]), float(v.limit[i])
    given = v.extra["source"][i] == 0
    text = f"Kn = −Cmα/{'CLα' if given else '(CLα + CD)'} = {kn:.3g} {'≥' if v.passed[i] == PASS else '<'} {limit:g}"
    return text if given else text + " (no CLa in the file: the normal-force slope, from Zw)"


def static_margin_details(v: Verdicts, i: int) -> tuple:
    return (("CLa_source", LIFT_SLOPE_SOURCES[int(v.extra["source"][i])]),) if v.case[i] == JUDGED else ()


def sign_rule(key: str, positive: bool) -> tuple[Callable[..., Verdicts], Callable[..., str]]:
    """A static derivative ``key`` of physics.nondimensional.static_coefficients against ``limit``: > when
    ``positive``, else <. Margin: the distance past the limit [1/rad]."""

    def evaluate(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack | None = None) -> Verdicts:
        limit = float(options["limit"])
        v = Verdicts.empty(rule, inputs.n)
        x = inputs.static[key]
        ok = ~np.isnan(x)
        v.set(~ok, limit=limit, case=ABSENT)
        with np.errstate(invalid="ignore"):
            margin = x - limit if positive else limit - x
        v.set(ok, passed=np.where(margin > 0, PASS, FAIL), value=x, limit=limit, margin=margin, case=JUDGED)
        v.set(ok, margin_unit="1/rad")
        return v

    symbol = {"Cnb": "Cnβ", "Clb": "Clβ"}[key]

    def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading | None = None) -> str:
        passed = v.passed[i] == PASS
        relation = (">" if passed else "≤") if positive else ("<" if passed else "≥")
        return f"{symbol} = {float(v.value[i]):.3g} /rad {relation} {float(v.limit[i]):g}"

    return evaluate, message


CS_SHORT_PERIOD, CS_25_DUTCH_ROLL, CS_23_DUTCH_ROLL = (
    "cs-short-period-damping",
    "cs-25-dutch-roll-damping",
    "cs-23-dutch-roll-damping",
)


def weight_lb(inputs: RuleInputs) -> np.ndarray:
    """(N,) the weight m g of each condition [lb] (NaN without the conditions)."""
    if inputs.condition is None:
        return np.full(inputs.n, np.nan)
    out = []
    for i in range(inputs.n):
        c = inputs.condition(i)
        out.append(c.mass.m * c.g / (1.0 if c.units == "imperial" else POUND_FORCE))
    return np.array(out, float)


def rate_of_roll_limit(weight: np.ndarray, options: dict) -> np.ndarray:
    """(N,) the time 23.157 allows [s] at ``weight`` [lb]: the phase's time up to ``weight-lb``, above it
    (W + offset) / divisor, at most the phase's maximum."""
    phase = "takeoff" if options["takeoff"] else "approach"
    above = np.minimum(
        (weight + float(options[f"{phase}-offset-lb"])) / float(options[f"{phase}-divisor-lb"]),
        float(options[f"{phase}-max-time"]),
    )
    with np.errstate(invalid="ignore"):
        return np.where(weight > float(options["weight-lb"]), above, float(options[f"{phase}-time"]))


def rate_of_roll(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack | None = None) -> Verdicts:
    """The time to a ``bank-angle-change`` after the aileron step <= rate_of_roll_limit."""
    v = Verdicts.empty(rule, inputs.n)
    lateral = inputs.motion["lateral"]
    v.set(~lateral, case=ABSENT)
    weight = weight_lb(inputs)
    limit = rate_of_roll_limit(weight, options)
    change = np.full(inputs.n, float(options["bank-angle-change"]))
    time, deflection = roll_performance.step_times(inputs, v, lateral, change)
    simulated = ~np.isnan(time)
    reached = simulated & np.isfinite(time)
    with np.errstate(invalid="ignore"):
        passed = np.where(time <= limit, PASS, FAIL)
    v.set(reached, passed=passed, value=time, limit=limit, margin=limit - time, case=JUDGED, margin_unit="s")
    horizon = roll_performance.HORIZON
    v.set(simulated & ~reached, passed=FAIL, limit=limit, margin=limit - horizon, case=NOT_REACHED, margin_unit="s")
    v.extra.update(deflection=deflection, weight=weight)
    return v


def rate_of_roll_message(
    v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading | None = None
) -> str:
    case = int(v.case[i])
    if case in roll_performance.REASONS:
        return roll_performance.REASONS[case]
    change = f"{float(options['bank-angle-change']):g}°"
    phase = "takeoff, 23.157(a)" if options["takeoff"] else "approach, 23.157(b)"
    where = f"W = {float(v.extra['weight'][i]):,.0f} lb, {phase}".replace(",", " ")
    step = f"{roll_performance.AILERON} step {float(v.extra['deflection'][i]):.3g}°"
    limit = float(v.limit[i])
    if case == NOT_REACHED:
        return f"{change} not reached in {roll_performance.HORIZON:.0f} s ({step}): needs ≤ {limit:.3g} s ({where})"
    relation = "≤" if v.passed[i] == PASS else ">"
    return f"{change} in {float(v.value[i]):.3g} s {relation} {limit:.3g} s ({step}; {where})"


RULES = (
    Rule(
        CS_SHORT_PERIOD,
        SHORT_PERIOD,
        "-",
        "14 CFR 25.181(a), 23.181(a); limit: MIL-F-8785C Table IV stand-in",
        "short period heavily damped: ζsp ≥ 0.30 (stand-in)",
        short_period_damping,
        damping_message,
    ),
    Rule(
        CS_25_DUTCH_ROLL,
        DUTCH_ROLL,
        "-",
        "14 CFR 25.181(b)",
        "Dutch roll positively damped: ζd > 0",
        dutch_roll_positive,
        damping_message,
    ),
    Rule(
        CS_23_DUTCH_ROLL,
        DUTCH_ROLL,
        "-",
        "14 CFR 23.181(b) (before Amdt. 23-64)",
        "Dutch roll to 1/10 amplitude in 7 cycles below 18 000 ft, 13 above",
        dutch_roll_cycles,
        damping_message,
    ),
    Rule(
        "static-margin",
        None,
        "-",
        "static-stability proxy, docs/rules.md §11",
        "Kn = −Cmα/CLα ≥ 0.05",
        static_margin,
        static_margin_message,
        details=static_margin_details,
    ),
    Rule(
        "weathercock-stability",
        None,
        "1/rad",
        "static-stability proxy, docs/rules.md §11",
        "Cnβ > 0, stability axes",
        *sign_rule("Cnb", positive=True),
    ),
    Rule(
        "dihedral-effect",
        None,
        "1/rad",
        "static-stability proxy, docs/rules.md §11",
        "Clβ < 0, stability axes",
        *sign_rule("Clb", positive=False),
    ),
    Rule(
        "cs-23-rate-of-roll",
        None,
        "s",
        "14 CFR 23.157 (before Amdt. 23-64)",
        "a 60° bank change after an aileron step within the time 23.157 allows by weight",
        rate_of_roll,
        rate_of_roll_message,
        needs_controls=True,
    ),
)
