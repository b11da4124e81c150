"""mil-phugoid: phugoid stability, MIL-F-8785C §3.2.1.2 (p. 12).

Level 1: zeta_p >= 0.04; Level 2: zeta_p >= 0; Level 3: time to double
T2 = ln 2 / sigma >= 55 s (MIL-F-8785C §6.2.1, p. 71), so a slowly divergent
phugoid is Level 3. The same for all Classes and Categories. A phugoid split into
two stable real roots has zeta >= 1 (Level 1); limits in options
``min-damping-ratio`` [Level 1, Level 2] [-] and ``min-time-to-double`` [s].

A phugoid split into real roots of which one diverges is an aperiodic speed
divergence, judged by §3.2.1.1 (p. 11) instead: none at Levels 1 and 2, time to
double >= 6 s at Level 3 (option ``aperiodic-min-time-to-double``). When a third
oscillatory mode has taken one phugoid root, the phugoid's remaining real root is
judged by §3.2.1.1 and the third pair by §3.2.1.2, and the worse Level counts.

Margin (docs/rules.md §6), toward the required Level r: with an oscillatory
phugoid (or two stable real roots) zeta_p - zeta_min(r) [-] for r = 1, 2 and
ln 2 / T2min - sigma [1/s] for r = 3; with an aperiodic divergence -sigma
[1/s] for r = 1, 2 and ln 2 / T2min,aperiodic - sigma [1/s] for r = 3; with a
third oscillatory mode, the margin of whichever part (the real root's or the
pair's) sets the Level.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.rules.base import Rule, find_mode, frequency_and_damping
from stabcheck.rules.mil.levels import best_level, fmt, graded, graded_message
from stabcheck.vocabulary import PHUGOID, THIRD_OSCILLATORY

if TYPE_CHECKING:
    from stabcheck.rules.base import AnalysisView, Verdicts
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading, GradingStack


LN2 = math.log(2)
OSCILLATORY, OSCILLATORY_LEVEL_3, APERIODIC, THIRD = 0, 1, 2, 3


def _oscillatory(
    chars: dict, zeta_min: np.ndarray, double_min: float, required: int
) -> tuple[np.ndarray, np.ndarray, str]:
    """§3.2.1.2 Level of a phugoid (or third oscillatory) pair or of two stable real roots, and its margin."""
    _, zeta = frequency_and_damping(chars)
    double = chars["time_to_double"]

    def meets(k: int) -> np.ndarray:
        if k < 3:
            return ~np.isnan(zeta) & (zeta >= zeta_min[k - 1])
        return np.isnan(double) | (double >= double_min)

    margin = zeta - zeta_min[required - 1] if required < 3 else LN2 / double_min - chars["sigma"]
    return best_level(meets), margin, "-" if required < 3 else "1/s"


def _aperiodic(sigma: np.ndarray, double_min: float, required: int) -> tuple[np.ndarray, np.ndarray]:
    """§3.2.1.1 Level of an aperiodic root: no divergence at Levels 1 and 2, T2 >= double_min at Level 3."""
    with np.errstate(divide="ignore"):
        level = best_level(lambda k: sigma <= 0 if k < 3 else (sigma <= 0) | (math.log(2) / sigma >= double_min))
    return level, (-sigma if required < 3 else LN2 / double_min - sigma)


def check(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack) -> Verdicts:
    v, ok, chars, _ = find_mode(inputs, rule)
    zeta_min, double_min = options["min-damping-ratio"], options["min-time-to-double"]
    aperiodic_min = options["aperiodic-min-time-to-double"]
    r = grading.required_level
    third = inputs.modes[THIRD_OSCILLATORY]
    sigma = chars["sigma"]
    with np.errstate(all="ignore"):
        in_third = ok & third.found
        a_level, a_margin = _aperiodic(sigma, aperiodic_min, r)
        t_level, t_margin, t_unit = _oscillatory(third.chars, zeta_min, double_min, r)
        level = np.maximum(a_level, t_level)
        aperiodic_sets = a_level >= t_level
        graded(v, in_third & aperiodic_sets, grading, level, sigma, 0.0, a_margin, THIRD, "1/s", "1/s")
        graded(v, in_third & ~aperiodic_sets, grading, level, sigma, 0.0, t_margin, THIRD, "1/s", t_unit)
        split = ok & ~third.found & ~chars["oscillatory"] & (sigma > 0)
        graded(v, split, grading, a_level, chars["time_to_double"], aperiodic_min, a_margin, APERIODIC, "s", "1/s")
        rest = ok & ~third.found & ~split
        o_level, o_margin, o_unit = _oscillatory(chars, zeta_min, double_min, r)
        _, zeta = frequency_and_damping(chars)
        zeta_limit = np.array([*zeta_min, np.nan])[np.clip(o_level - 1, 0, 2)]
        graded(v, rest & (o_level < 3), grading, o_level, zeta, zeta_limit, o_margin, OSCILLATORY, None, o_unit)
        graded(
            v,
            rest & (o_level >= 3),
            grading,
            o_level,
            chars["time_to_double"],
            double_min,
            o_margin,
            OSCILLATORY_LEVEL_3,
            "s",
            o_unit,
        )
    v.extra.update(sigma=sigma, zeta=zeta, third_zeta=frequency_and_damping(third.chars)[1])
    return v


def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    zeta_min, double_min = options["min-damping-ratio"], options["min-time-to-double"]
    aperiodic_min = options["aperiodic-min-time-to-double"]
    case, level = v.case[i], int(v.level[i])
    if case == THIRD:
        sigma, zeta = float(v.extra["sigma"][i]), float(v.extra["third_zeta"][i])
        measured = (
            f"phugoid real root λ = {sigma:.3g} 1/s ({'divergent' if sigma > 0 else 'stable'}, §3.2.1.1) "
            f"and third oscillatory pair ζ {zeta:.3g} (§3.2.1.2)"
        )
        return graded_message(level, grading, measured, lambda k: _band(k, zeta_min, aperiodic_min), "all Classes")
    if case == APERIODIC:
        measured = f"aperiodic speed divergence (split phugoid), T2 {float(v.value[i]):.3g} s, §3.2.1.1"
        return graded_message(
            level,
            grading,
            measured,
            lambda k: "no aperiodic divergence" if k < 3 else f"T2 ≥ {aperiodic_min:g} s",
            "all Classes",
        )

    def band(k: int) -> str:
        return f"ζ ≥ {fmt(zeta_min[k - 1])}" if k < 3 else f"T2 ≥ {double_min:g} s"

    zeta = float(v.extra["zeta"][i])
    if case == OSCILLATORY:
        return graded_message(level, grading, f"ζp {zeta:.3g}", band, "all Classes")
    double = float(v.value[i])
    measured = ("" if math.isnan(zeta) else f"ζp {zeta:.3g}, ") + (
        "neutral" if math.isnan(double) else f"T2 {double:.3g} s"
    )
    return graded_message(level, grading, measured, band, "all Classes")


def _band(k: int, zeta_min: list, aperiodic_min: float) -> str:
    return f"no divergence, third pair ζ ≥ {fmt(zeta_min[k - 1])}" if k < 3 else f"T2 ≥ {aperiodic_min:g} s"


RULE = Rule(
    "mil-phugoid",
    PHUGOID,
    "-",
    "MIL-F-8785C §3.2.1.2",
    "ζp ≥ 0.04 / ≥ 0 / T2 ≥ 55 s",
    check,
    message,
    graded=True,
    needs=(),
)
