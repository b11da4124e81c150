"""mil-roll-spiral: coupled roll-spiral oscillation, MIL-F-8785C §3.3.1.4 (p. 23).

A coupled roll-spiral oscillation (the roll and spiral roots forming one
complex pair lambda = sigma ± j omega) is not permitted in phases with more than
gentle maneuvering (CO, GA: Category A here, option ``permitted``). In Categories
B and C it is permitted when zeta_RS omega_nRS = -sigma [rad/s] is at least
0.5 (Level 1), 0.3 (Level 2) or 0.15 (Level 3): "exceeds", so a value on the
limit is the next Level.

With no such mode in the identification the requirement is met (Level 1, noted);
but when the lateral roots were not all named (unidentified, or roll and spiral
ambiguous) the rule cannot tell and fails.

Margin (docs/rules.md §6): zeta_RS omega_nRS - minimum(r) [rad/s] for the
required Level r; where the oscillation is not permitted, -omega_d [rad/s] (the
damped frequency: the distance to no oscillation); none where no oscillation
is present (a note) or the roots could not be told apart.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from stabcheck.rules.base import ABSENT, FAIL, Rule, Verdicts
from stabcheck.rules.mil.levels import WORSE_THAN_3, best_level, fmt, graded, graded_message, noted
from stabcheck.vocabulary import CATEGORIES, DUTCH_ROLL, ROLL_SPIRAL, ROLL_SUBSIDENCE, SPIRAL

if TYPE_CHECKING:
    from stabcheck.rules.base import AnalysisView
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading, GradingStack


JUDGED, CANNOT_TELL, NONE_PRESENT, REAL, NOT_PERMITTED = 0, 1, 2, 3, 4
DOUBTFUL = (ROLL_SUBSIDENCE, SPIRAL, ROLL_SPIRAL, DUTCH_ROLL)


def check(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack) -> Verdicts:
    v = Verdicts.empty(rule, inputs.n)
    lateral = inputs.motion["lateral"]
    v.set(~lateral, case=ABSENT)
    doubtful = np.zeros(inputs.n, bool)
    for name in DOUBTFUL:
        doubtful |= inputs.modes[name].present & inputs.modes[name].ambiguous
    cannot = lateral & (inputs.unidentified["lateral"] | doubtful)
    v.set(cannot, passed=FAIL, level=WORSE_THAN_3, case=CANNOT_TELL)
    mode = inputs.modes[ROLL_SPIRAL]
    rest = lateral & ~cannot
    noted(v, rest & ~mode.found, 1, NONE_PRESENT)
    noted(v, rest & mode.found & ~mode.chars["oscillatory"], 1, REAL)
    pair = rest & mode.found & mode.chars["oscillatory"]
    product = -mode.chars["sigma"]
    permitted = np.array([bool(options["permitted"][c]) for c in CATEGORIES] + [False])[grading.category]
    omega_d = np.abs(mode.chars["governing"].imag)
    v.set(
        pair & ~permitted,
        passed=FAIL,
        value=product,
        level=WORSE_THAN_3,
        case=NOT_PERMITTED,
        margin=-omega_d,
        margin_unit="rad/s",
    )
    minimum = options["min-damping-frequency"]
    level = best_level(lambda k: product > minimum[k - 1])
    limit = np.array(minimum, float)[np.minimum(level, 3) - 1]
    graded(
        v,
        pair & permitted,
        grading,
        level,
        product,
        limit,
        product - minimum[grading.required_level - 1],
        JUDGED,
        None,
        "rad/s",
    )
    v.extra["doubtful"] = np.stack([inputs.modes[n].present & inputs.modes[n].ambiguous for n in DOUBTFUL], 1)
    return v


def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    case = v.case[i]
    if case == CANNOT_TELL:
        doubtful = [n for n, d in zip(DOUBTFUL, v.extra["doubtful"][i], strict=True) if d]
        why = "lateral roots unidentified" if not doubtful else f"{', '.join(doubtful)} ambiguous"
        return f"cannot tell whether a roll–spiral oscillation is present: {why}"
    if case == NONE_PRESENT:
        return "no coupled roll–spiral oscillation: Level 1"
    if case == REAL:
        return "roll–spiral roots are real: no coupled oscillation, Level 1"
    product = float(v.value[i])
    where = f"Cat. {grading.category}"
    if case == NOT_PERMITTED:
        return (
            f"ζRS ωnRS {product:.3g} rad/s: worse than Level 3 (a coupled roll–spiral oscillation "
            f"is not permitted in {where})"
        )
    minimum = options["min-damping-frequency"]

    def band(k: int) -> str:
        return f"ζRS ωnRS > {fmt(minimum[k - 1])} rad/s"

    return graded_message(int(v.level[i]), grading, f"ζRS ωnRS {product:.3g} rad/s", band, where)


RULE = Rule(
    "mil-roll-spiral",
    ROLL_SPIRAL,
    "rad/s",
    "MIL-F-8785C §3.3.1.4",
    "ζRS ωnRS > 0.5 / 0.3 / 0.15",
    check,
    message,
    graded=True,
    needs=("category",),
)
