"""mil-roll-mode: roll-mode time constant, MIL-F-8785C §3.3.1.2, Table VII (p. 23).

Maximum roll-mode time constant tau_R = -1/lambda_roll [s] (§6.2, p. 77):

    Category  Class           Level 1  Level 2  Level 3
    A         I, IV           1.0      1.4      10
    A         II, III         1.4      3.0      10
    B         all             1.4      3.0      10
    C         I, II-C, IV     1.0      1.4      10
    C         II-L, III       1.4      3.0      10

An unstable or neutral roll mode (lambda >= 0) is worse than Level 3. When the
roll and spiral roots form a coupled oscillation, Table VII does not apply and
mil-roll-spiral (§3.3.1.4) judges the mode.

Margin (docs/rules.md §6): tau_R,max(r) - tau_R [s] for the required Level r; a
roll mode that does not converge: -lambda [1/s] (zero or negative); none when
the coupled oscillation is judged by mil-roll-spiral.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from stabcheck.rules.base import Rule
from stabcheck.rules.mil.levels import (
    COUPLED_NOTE,
    NOTED,
    GradingStack,
    best_level,
    find_uncoupled_mode,
    fmt,
    graded,
    graded_message,
    limits,
    per_class,
)
from stabcheck.vocabulary import ROLL_SUBSIDENCE

if TYPE_CHECKING:
    from stabcheck.rules.base import AnalysisView, Verdicts
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading


JUDGED, NOT_CONVERGENT = 0, 1


def check(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack) -> Verdicts:
    v, ok, chars, _ = find_uncoupled_mode(inputs, rule)
    tau_max = per_class(options["max-time-constant"], grading)
    tau = chars["time_constant"]
    with np.errstate(invalid="ignore"):
        level = best_level(lambda k: ~np.isnan(tau) & (tau <= tau_max[:, k - 1]))
        none = ok & np.isnan(tau)
        graded(v, none, grading, level, np.nan, tau_max[:, 2], -chars["sigma"], NOT_CONVERGENT, None, "1/s")
        limit = np.choose(np.minimum(level, 3) - 1, [tau_max[:, 0], tau_max[:, 1], tau_max[:, 2]])
        margin = tau_max[:, grading.required_level - 1] - tau
        graded(v, ok & ~none, grading, level, tau, limit, margin, JUDGED, None, "s")
    v.extra["sigma"] = chars["sigma"]
    return v


def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    if v.case[i] == NOTED:
        return COUPLED_NOTE
    tau_max = limits(per_class(options["max-time-constant"], GradingStack.of([grading]))[0])

    def band(k: int) -> str:
        return f"τR ≤ {fmt(tau_max[k - 1])} s"

    level = int(v.level[i])
    if v.case[i] == NOT_CONVERGENT:
        sigma = float(v.extra["sigma"][i])
        return graded_message(level, grading, f"roll mode not convergent (λ = {sigma:.3g} 1/s)", band, grading.where)
    return graded_message(level, grading, f"τR {float(v.value[i]):.3g} s", band, grading.where)


RULE = Rule(
    "mil-roll-mode",
    ROLL_SUBSIDENCE,
    "s",
    "MIL-F-8785C §3.3.1.2, Table VII",
    "τR within Table VII",
    check,
    message,
    graded=True,
    needs=("class", "category"),
)
