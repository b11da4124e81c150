"""mil-spiral: spiral stability, MIL-F-8785C §3.3.1.3, Table VIII (p. 23).

Minimum time to double amplitude T2 = ln 2 / lambda_spiral [s] (§6.2.1, p. 71):

    Category   Level 1  Level 2  Level 3
    A and C    12 s     8 s      4 s
    B          20 s     8 s      4 s

A stable or neutral spiral (no time to double) is Level 1. The table is by
Category, the same for every Class (8785B's table by Class is not used). When the
roll and spiral roots form a coupled oscillation, mil-roll-spiral judges the mode.

Margin (docs/rules.md §6): ln 2 / T2min(r) - lambda_spiral [1/s] for the
required Level r (positive for a stable spiral); none when the coupled
oscillation is judged by mil-roll-spiral.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.rules.base import Rule
from stabcheck.rules.mil.levels import (
    COUPLED_NOTE,
    NOTED,
    GradingStack,
    best_level,
    find_uncoupled_mode,
    graded,
    graded_message,
    limits,
    noted,
    per_category,
)
from stabcheck.vocabulary import SPIRAL

if TYPE_CHECKING:
    from stabcheck.rules.base import AnalysisView, Verdicts
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading


LN2 = math.log(2.0)
JUDGED, STABLE = 0, 1


def check(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack) -> Verdicts:
    v, ok, chars, _ = find_uncoupled_mode(inputs, rule)
    double_min = per_category(options["min-time-to-double"], grading)
    double, sigma = chars["time_to_double"], chars["sigma"]
    margin = LN2 / double_min[:, grading.required_level - 1] - sigma
    stable = ok & np.isnan(double)
    noted(v, stable, 1, STABLE)
    v.set(stable, margin=margin, margin_unit="1/s")
    with np.errstate(invalid="ignore"):
        level = best_level(lambda k: double >= double_min[:, k - 1])
    limit = np.choose(np.minimum(level, 3) - 1, [double_min[:, 0], double_min[:, 1], double_min[:, 2]])
    graded(v, ok & ~stable, grading, level, double, limit, margin, JUDGED, None, "1/s")
    v.extra["sigma"] = sigma
    return v


def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    if v.case[i] == NOTED:
        return COUPLED_NOTE
    if v.case[i] == STABLE:
        sigma = float(v.extra["sigma"][i])
        return f"spiral {'stable' if sigma < 0 else 'neutral'} (λ = {sigma:.3g} 1/s): Level 1"
    double_min = limits(per_category(options["min-time-to-double"], GradingStack.of([grading]))[0])

    def band(k: int) -> str:
        return f"T2 ≥ {double_min[k - 1]:g} s"

    return graded_message(int(v.level[i]), grading, f"T2 {float(v.value[i]):.3g} s", band, f"Cat. {grading.category}")


RULE = Rule(
    "mil-spiral",
    SPIRAL,
    "s",
    "MIL-F-8785C §3.3.1.3, Table VIII",
    "T2 within Table VIII",
    check,
    message,
    graded=True,
    needs=("category",),
)
