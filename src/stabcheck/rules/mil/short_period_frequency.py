"""mil-short-period-frequency: short-period frequency and n/alpha, MIL-F-8785C §3.2.2.1.1, Figures 1-3 (pp. 14-16).

The figures bound omega_nsp [rad/s] against n/alpha [g/rad] by lines of constant
control anticipation parameter CAP = omega_nsp^2 / (n/alpha) [1/(g s^2)], straight-
line extensions outside the plotted range, plus frequency floors and n/alpha
minimums. Level k holds when CAPmin(k) <= CAP <= CAPmax(k), omega_nsp >=
floor(k) and n/alpha >= minimum(k):

    Cat. (Figure)  Level 1 CAP    Level 2 CAP    Level 3 CAP   floors
    A (Fig. 1)     0.28 - 3.6     0.16 - 10      >= 0.16       L1 1.0, L2 0.6 rad/s
    B (Fig. 2)     0.085 - 3.6    0.038 - 10     >= 0.038      none
    C (Fig. 3)     0.16 - 3.6     0.096 - 10     >= 0.096      by Class, below

Category C floors and n/alpha minimums are read off Figure 3 against its grid
(the 0.4, 0.6, 0.7 rad/s floors and n/alpha 1.0, 2.0 lines sit on grid lines; the
others, 0.87 rad/s, 2.7 and 1.7 g/rad, to about ±3 %): Classes I, II-C, IV: L1
omega >= 0.87, n/alpha >= 2.7; L2 omega >= 0.6, n/alpha >= 1.7; L3 omega > 0.6.
Classes II-L, III: L1 omega >= 0.7, n/alpha >= 2.0; L2 omega >= 0.4, n/alpha >= 1.0.
The 0.096 Category C Level 2 line is the specification's (secondary sources print
0.036 or 0.05).

n/alpha = rho V^2 S CL_alpha / (2 W) [g/rad] (MIL-F-8785C §6.2.5, p. 77, at
constant speed), with CL_alpha [1/rad] from the coefficients block or the
condition's ``CLa``; without CLa, n/alpha = -Zw V / (m g) from the stability-axis Zw
(docs/file-format.md §8: the normal-force slope, which includes CD, since Zw = -rho V S (CLa + CD) / 2);
the check's message and its JSON ``n_alpha_source`` ("CLa" or "Zw") say which was used.
An overdamped short period is judged on omega_n = (l1 l2)^(1/2).

Margin (docs/rules.md §6): the distance of omega_sp to the nearer boundary of the
required Level r, min(omega - omega_low(r), omega_high(r) - omega) [rad/s] with
omega_low = max((CAPmin n/alpha)^(1/2), floor) and omega_high = (CAPmax
n/alpha)^(1/2) (none at Level 3); when n/alpha is below the Level's minimum,
n/alpha - minimum [g/rad] instead; a divergent short period: -max Re(lambda)
[1/s]; n/alpha not positive: n/alpha [g/rad]; with neither CLa nor Zw: none.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from stabcheck.physics.stack import N_ALPHA_SOURCES
from stabcheck.rules.base import FAIL, Rule, find_mode, frequency_and_damping
from stabcheck.rules.mil.levels import (
    THIRD_PREFIX,
    WORSE_THAN_3,
    GradingStack,
    best_level,
    fmt,
    graded,
    graded_message,
    judged_short_period,
    limits,
    per_category,
    per_class,
)
from stabcheck.vocabulary import SHORT_PERIOD

if TYPE_CHECKING:
    from stabcheck.rules.base import AnalysisView, Verdicts
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading


JUDGED, NO_FREQUENCY, DIVERGENT, NO_LIFT_SLOPE, NOT_POSITIVE = 0, 1, 2, 3, 4
SOURCE_TEXT = {"CLa": "n/α from CLa", "Zw": "n/α = −Zw V/(m g) from the stability-axis Zw (no CLa given)"}


def _bounds(options: dict, grading: GradingStack) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    cap_min, cap_max = per_category(options["min-cap"], grading), per_category(options["max-cap"], grading)
    floor, load_min = per_class(options["min-frequency"], grading), per_class(options["min-n-alpha"], grading)
    return cap_min, cap_max, floor, load_min


def check(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack) -> Verdicts:
    v, ok, chars, _ = find_mode(inputs, rule)
    load = inputs.n_alpha
    missing = ok & np.isnan(load)
    with np.errstate(invalid="ignore"):
        not_positive = ok & ~missing & (load <= 0)
    v.set(missing, passed=FAIL, case=NO_LIFT_SLOPE)
    v.set(not_positive, passed=FAIL, case=NOT_POSITIVE, margin=load, margin_unit="g/rad")
    ok = ok & ~missing & ~not_positive
    cap_min, cap_max, floor, load_min = _bounds(options, grading)
    judged, third, divergent = judged_short_period(inputs, chars)
    is_divergent = ok & ~np.isnan(divergent)
    graded(v, is_divergent, grading, WORSE_THAN_3, np.nan, np.nan, -divergent, DIVERGENT, None, "1/s")
    omega, _ = frequency_and_damping(judged)
    with np.errstate(invalid="ignore"):

        def lower(k: int) -> np.ndarray:
            return np.maximum(np.sqrt(cap_min[:, k - 1] * load), floor[:, k - 1])

        def upper(k: int) -> np.ndarray:
            return np.sqrt(cap_max[:, k - 1] * load)  # NaN where no limit

        # Figure 3 writes the Level 3 floor "> 0.6": strict there, "≥" at Levels 1 and 2
        def above_floor(k: int) -> np.ndarray:
            f = floor[:, k - 1]
            return np.where((k == 3) & (f > 0), omega > f, omega >= f)

        def meets(k: int) -> np.ndarray:
            return (
                ~np.isnan(omega)
                & (load >= load_min[:, k - 1])
                & (omega >= np.sqrt(cap_min[:, k - 1] * load))
                & above_floor(k)
                & (np.isnan(upper(k)) | (omega <= upper(k)))
            )

        level = best_level(meets)
        rest = ok & ~is_divergent
        none = rest & np.isnan(omega)
        graded(v, none, grading, level, np.nan, lower(3), -judged["sigma"], NO_FREQUENCY, None, "1/s")
        k = np.minimum(level, 3)
        lo = np.choose(k - 1, [lower(1), lower(2), lower(3)])
        hi = np.choose(k - 1, [upper(1), upper(2), upper(3)])
        limit = np.where(np.isnan(hi) | (np.abs(omega - lo) <= np.abs(omega - hi)), lo, hi)
        r = grading.required_level
        frequency_margin = np.fmin(omega - lower(r), upper(r) - omega)
        short_of_load = load < load_min[:, r - 1]
        margin = np.where(short_of_load, load - load_min[:, r - 1], frequency_margin)
        judged_rows = rest & ~none
        graded(v, judged_rows & ~short_of_load, grading, level, omega, limit, margin, JUDGED, None, "rad/s")
        graded(v, judged_rows & short_of_load, grading, level, omega, limit, margin, JUDGED, None, "g/rad")
    v.extra.update(third=third, load=load, divergent=divergent, source=inputs.n_alpha_source)
    return v


def _source(v: Verdicts, i: int) -> str | None:
    code = int(v.extra["source"][i])
    return None if code < 0 else N_ALPHA_SOURCES[code]


def details(v: Verdicts, i: int) -> tuple:
    """The n/alpha used [g/rad] and where it came from (the JSON check's ``n_alpha``, ``n_alpha_source``)."""
    source = _source(v, i)
    if v.case[i] == NO_LIFT_SLOPE or source is None:
        return ()
    if v.case[i] == NOT_POSITIVE:
        return (("n_alpha_source", source),)
    return (("n_alpha", float(v.extra["load"][i])), ("n_alpha_source", source))


def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    text = _message(v, i, analysis, options, grading)
    source = _source(v, i)
    if v.case[i] in (NO_LIFT_SLOPE, NOT_POSITIVE) or source is None:
        return text
    return f"{text}; {SOURCE_TEXT[source]}"


def _message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    case, level = v.case[i], int(v.level[i])
    load = float(v.extra["load"][i])
    if case == NO_LIFT_SLOPE:
        return "cannot be evaluated: n/α needs the lift-curve slope; give CLa [1/rad] in the condition"
    if case == NOT_POSITIVE:
        source = _source(v, i)
        why = "" if source is None else f" ({SOURCE_TEXT[source]})"
        return f"cannot be evaluated: n/α = {load:.3g} g/rad is not positive{why}"
    if case == DIVERGENT:
        measured = (
            f"short-period real root λ = {float(v.extra['divergent'][i]):.3g} 1/s divergent "
            "(third oscillatory mode present)"
        )
        return graded_message(level, grading, measured, lambda k: "no divergence", grading.where)
    cap_min, cap_max, floor, load_min = (limits(x[0]) for x in _bounds(options, GradingStack.of([grading])))

    def band(k: int) -> str:
        text = (
            f"CAP ≥ {fmt(cap_min[k - 1])}"
            if cap_max[k - 1] is None
            else f"{fmt(cap_min[k - 1])} ≤ CAP ≤ {fmt(cap_max[k - 1])}"
        )
        if floor[k - 1] > 0:
            text += f", ωsp {'>' if k == 3 else '≥'} {fmt(floor[k - 1])} rad/s"
        if load_min[k - 1] > 0:
            text += f", n/α ≥ {fmt(load_min[k - 1])} g/rad"
        return text

    prefix = THIRD_PREFIX if v.extra["third"][i] else ""
    if case == NO_FREQUENCY:
        return graded_message(level, grading, f"{prefix}short period divergent: no frequency", band, grading.where)
    omega = float(v.value[i])
    measured = f"{prefix}ωsp {omega:.3g} rad/s, n/α {load:.3g} g/rad, CAP {omega**2 / load:.3g}"
    return graded_message(level, grading, measured, band, grading.where)


RULE = Rule(
    "mil-short-period-frequency",
    SHORT_PERIOD,
    "rad/s",
    "MIL-F-8785C §3.2.2.1.1, Figures 1-3",
    "ωsp and CAP within Figures 1-3",
    check,
    message,
    graded=True,
    needs=("class", "category", "CLa"),
    details=details,
)
