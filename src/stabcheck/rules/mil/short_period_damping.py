"""mil-short-period-damping: short-period damping ratio, MIL-F-8785C §3.2.2.1.2, Table IV (p. 13).

Limits on the equivalent short-period damping ratio zeta_sp [-], per Category:

    Level   Cat. A and C       Cat. B
    1       0.35 ≤ ζ ≤ 1.30    0.30 ≤ ζ ≤ 2.00
    2       0.25 ≤ ζ ≤ 2.00    0.20 ≤ ζ ≤ 2.00
    3       0.15 ≤ ζ           0.15 ≤ ζ

The Level 3 minimum may be lowered above 20 000 ft with approval (footnote; set
``min-damping-ratio`` in the configuration). An overdamped short period (two
real roots l1, l2) is judged on zeta = -(l1 + l2) / (2 (l1 l2)^(1/2)) >= 1; a
divergent one is worse than Level 3.

Margin (docs/rules.md §6): the distance of zeta_sp to the nearer limit of the
required Level r, min(zeta - zeta_min(r), zeta_max(r) - zeta) [-] (the lower
limit only where there is no upper one); a divergent short period (no zeta):
-max Re(lambda) [1/s].
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from stabcheck.rules.base import Rule, find_mode, frequency_and_damping
from stabcheck.rules.mil.levels import (
    THIRD_PREFIX,
    WORSE_THAN_3,
    best_level,
    fmt,
    graded,
    graded_message,
    judged_short_period,
    limits,
    per_category,
)
from stabcheck.vocabulary import SHORT_PERIOD

if TYPE_CHECKING:
    from stabcheck.rules.base import AnalysisView, Verdicts
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading, GradingStack


JUDGED, NO_DAMPING, DIVERGENT = 0, 1, 2


def check(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack) -> Verdicts:
    v, ok, chars, _ = find_mode(inputs, rule)
    low = per_category(options["min-damping-ratio"], grading)
    high = per_category(options["max-damping-ratio"], grading)
    judged, third, divergent = judged_short_period(inputs, chars)
    is_divergent = ok & ~np.isnan(divergent)
    graded(v, is_divergent, grading, WORSE_THAN_3, divergent, 0.0, -divergent, DIVERGENT, "1/s", "1/s")
    _, zeta = frequency_and_damping(judged)
    with np.errstate(invalid="ignore"):

        def meets(k: int) -> np.ndarray:
            return ~np.isnan(zeta) & (zeta >= low[:, k - 1]) & (np.isnan(high[:, k - 1]) | (zeta <= high[:, k - 1]))

        level = best_level(meets)
        rest = ok & ~is_divergent
        none = rest & np.isnan(zeta)
        graded(v, none, grading, level, np.nan, low[:, 2], -judged["sigma"], NO_DAMPING, None, "1/s")
        rows = np.arange(len(zeta))
        k = np.minimum(level, 3) - 1
        lo, hi = low[rows, k], high[rows, k]
        limit = np.where(np.isnan(hi) | (np.abs(zeta - lo) <= np.abs(zeta - hi)), lo, hi)
        r = grading.required_level - 1
        margin = np.where(np.isnan(high[:, r]), zeta - low[:, r], np.minimum(zeta - low[:, r], high[:, r] - zeta))
        graded(v, rest & ~none, grading, level, zeta, limit, margin, JUDGED, None, "-")
    v.extra.update(third=third, zeta=zeta)
    return v


def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    low = limits(per_category(options["min-damping-ratio"], _one(grading))[0])
    high = limits(per_category(options["max-damping-ratio"], _one(grading))[0])
    where = f"Cat. {grading.category}"
    level, case = int(v.level[i]), v.case[i]
    if case == DIVERGENT:
        measured = f"short-period real root λ = {float(v.value[i]):.3g} 1/s divergent (third oscillatory mode present)"
        return graded_message(level, grading, measured, lambda k: "no divergence", where)

    def band(k: int) -> str:
        return f"ζ ≥ {fmt(low[k - 1])}" if high[k - 1] is None else f"{fmt(low[k - 1])} ≤ ζ ≤ {fmt(high[k - 1])}"

    prefix = THIRD_PREFIX if v.extra["third"][i] else ""
    if case == NO_DAMPING:
        return graded_message(level, grading, f"{prefix}short period divergent (real roots of both signs)", band, where)
    return graded_message(level, grading, f"{prefix}ζsp {float(v.extra['zeta'][i]):.3g}", band, where)


def _one(grading: Grading) -> GradingStack:
    from stabcheck.rules.mil.levels import GradingStack

    return GradingStack.of([grading])


RULE = Rule(
    "mil-short-period-damping",
    SHORT_PERIOD,
    "-",
    "MIL-F-8785C §3.2.2.1.2, Table IV",
    "ζsp within Table IV",
    check,
    message,
    graded=True,
    needs=("category",),
)
