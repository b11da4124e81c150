"""The safety property of docs/physics.md §1.6, as a post-check on every rule's verdicts, for every profile.

No motion with a root of Re(lambda) > 0 passes every rule of that motion, whatever the
naming (a divergence judged and allowed by a time-to-double rule excepted); a directionally
unstable aircraft never passes the Dutch-roll divergence rules. Written on stacks: the
verdicts of N conditions (rules.base.Verdicts) are changed row by row as arrays.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from stabcheck.rules.base import FAIL, PASS, Rule, Verdicts
from stabcheck.vocabulary import (
    ALL_MODE_NAMES,
    DUTCH_ROLL,
    LABEL,
    MOTION_OF,
    MOTIONS,
    PHUGOID,
    ROLL_SPIRAL,
    ROLL_SUBSIDENCE,
    SHORT_PERIOD,
    SPIRAL,
    THIRD_OSCILLATORY,
    WORSE_THAN_3,
)

if TYPE_CHECKING:
    from collections.abc import Sequence

    from stabcheck.rules.base import AnalysisView
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading, GradingStack

# Safety (docs/physics.md §1.6): the modes whose failing checks cover a root of a mode, and the rules that judge its
# stability.
COVERING = {
    PHUGOID: (PHUGOID,),
    SHORT_PERIOD: (SHORT_PERIOD,),
    THIRD_OSCILLATORY: (THIRD_OSCILLATORY, PHUGOID, SHORT_PERIOD),
    DUTCH_ROLL: (DUTCH_ROLL,),
    ROLL_SUBSIDENCE: (ROLL_SUBSIDENCE,),
    SPIRAL: (SPIRAL,),
    ROLL_SPIRAL: (ROLL_SPIRAL, ROLL_SUBSIDENCE, SPIRAL),
}
STABILITY_RULES = {
    PHUGOID: ("phugoid-stable", "mil-phugoid"),
    SHORT_PERIOD: ("short-period-stable", "mil-short-period-damping"),
    THIRD_OSCILLATORY: ("phugoid-stable", "short-period-stable", "mil-phugoid", "mil-short-period-damping"),
    DUTCH_ROLL: ("dutch-roll-not-divergent", "mil-dutch-roll"),
    ROLL_SUBSIDENCE: ("roll-subsidence-stable", "mil-roll-mode"),
    SPIRAL: ("spiral-time-to-double", "mil-spiral"),
    ROLL_SPIRAL: ("roll-subsidence-stable", "spiral-time-to-double", "mil-roll-spiral"),
}
# Rules whose pass means a divergence was judged against a time-to-double limit and allowed
# (the spiral of the notes and of Table VIII; the phugoid at MIL-F-8785C Level 3, T2 >= 55 s or 6 s).
TIME_TO_DOUBLE_RULES = {SPIRAL: ("spiral-time-to-double", "mil-spiral"), PHUGOID: ("mil-phugoid",)}
DIRECTIONAL_RULES = ("dutch-roll-not-divergent", "mil-dutch-roll")


def _root_text(z: complex) -> str:
    return f"{z.real:.4g}" if z.imag == 0 else f"{z.real:.4g}{z.imag:+.4g}j"


def _pair_text(z: complex) -> str:
    """A real root, or a complex pair by its upper member: ``0.138±0.488j``."""
    return f"{z.real:.4g}" if z.imag == 0 else f"{z.real:.4g}±{abs(z.imag):.4g}j"


def _fail(v: Verdicts, rows: np.ndarray, value: np.ndarray, why: DirectionalWhy) -> None:
    """Fail rows of one rule's verdicts with the divergent root's Re(lambda) as value; the message gains ``why``."""
    if not rows.any():
        return
    v.before_changes()
    v.passed[rows] = FAIL
    v.value[rows] = value[rows]
    v.margin[rows] = -value[rows]
    v.margin_unit[rows] = v.code("1/s")
    v.level[rows] = np.where(v.level[rows] != 0, WORSE_THAN_3, 0)
    v.suffixes.append((rows, why))


def uncovered_roots(inputs: RuleInputs, verdicts: Sequence[Verdicts]) -> dict:
    """Per motion, (N, roots) bool: the root has Re(lambda) > 0 and no failing check of a mode that holds it
    (COVERING; an unidentified root: any failing check of its motion) and no passing time-to-double rule that
    judged it (TIME_TO_DOUBLE_RULES) covers it."""
    names = (*ALL_MODE_NAMES, None)  # owner index -1 is the last: unidentified
    n = inputs.n
    failed = np.stack([v.passed == FAIL for v in verdicts], 1) if verdicts else np.zeros((n, 0), bool)
    passed = np.stack([v.passed == PASS for v in verdicts], 1) if verdicts else np.zeros((n, 0), bool)
    out = {}
    for motion in MOTIONS:
        present = inputs.motion[motion]
        roots, owner = inputs.roots[motion], inputs.owner[motion]
        out[motion] = np.zeros(roots.shape, bool)
        if not present.any():
            continue
        # per owner: which rules' failures cover it, which rules' passes allow it
        cover = np.array(
            [
                [
                    v.rule.mode in COVERING.get(name or "", ())
                    or (name is None and MOTION_OF.get(v.rule.mode or "") == motion)
                    for v in verdicts
                ]
                for name in names
            ],
            dtype=bool,
        ).reshape(len(names), len(verdicts))
        allow = np.array(
            [
                [v.rule.id in TIME_TO_DOUBLE_RULES.get(name or "", ()) and v.rule.mode == name for v in verdicts]
                for name in names
            ],
            dtype=bool,
        ).reshape(len(names), len(verdicts))
        for k in range(roots.shape[1]):
            with np.errstate(invalid="ignore"):
                divergent = present & (roots[:, k].real > 0)
            if not divergent.any():
                continue
            who = owner[:, k]  # -1 indexes the last row: unidentified
            covered = (failed & cover[who]).any(axis=1) | (passed & allow[who]).any(axis=1)
            out[motion][:, k] = divergent & ~covered
    return out


def evaluate_stack(
    inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack, verdicts: Sequence[Verdicts] = ()
) -> Verdicts:
    """The safety check on N conditions, given every other rule's ``verdicts``: it fails where a root with
    Re(lambda) > 0 is left uncovered (uncovered_roots), with the largest such Re(lambda) as value and its
    negative as margin (docs/rules.md §6); it passes on every other analysed row."""
    v = Verdicts.empty(rule, inputs.n)
    uncovered = uncovered_roots(inputs, list(verdicts))
    analysed = np.zeros(inputs.n, bool)
    worst = np.full(inputs.n, -np.inf)
    for motion in MOTIONS:
        analysed |= inputs.motion[motion]
        with np.errstate(invalid="ignore"):
            sigma = np.where(uncovered[motion], inputs.roots[motion].real, -np.inf)
        worst = np.maximum(worst, sigma.max(axis=1, initial=-np.inf))
        v.extra[motion] = (uncovered[motion], inputs.roots[motion], inputs.owner[motion])
    failing = worst > 0
    v.set(analysed, passed=PASS, limit=0.0, case=0)
    v.set(failing, passed=FAIL, value=worst, margin=-worst, margin_unit="1/s")
    return v


def _message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    """Every uncovered divergent root of row ``i``: its value, motion, mode and the rules that judge it."""
    if v.passed[i] != FAIL:
        return "every root with Re λ > 0 is judged by a rule of the configuration"
    parts = []
    for motion in MOTIONS:
        uncovered, roots, owner = v.extra[motion]
        for k in np.flatnonzero(uncovered[i]).tolist():
            z = complex(roots[i, k])
            if z.imag < 0:
                continue  # a complex pair is named once, by its upper root
            name = int(owner[i, k])
            if name < 0:
                parts.append(
                    f"unidentified root λ = {_pair_text(z)} 1/s ({motion}) is divergent (Re λ > 0) "
                    f"and no enabled rule of the {motion} motion fails"
                )
                continue
            mode = ALL_MODE_NAMES[name]
            judges = " or ".join(STABILITY_RULES.get(mode, ()))
            parts.append(
                f"root λ = {_pair_text(z)} 1/s of the {LABEL[mode]} ({motion}) is divergent (Re λ > 0) "
                f"and no enabled rule fails or allows it (judged by {judges})"
            )
    return "; ".join(parts)


RULE = Rule(
    "safety",
    None,
    "1/s",
    "docs/physics.md §1.6",
    "every root with Re λ > 0 is failed or allowed by a rule that judges it (never disabled)",
    evaluate_stack,
    _message,
)


class DirectionalWhy:
    """Why a directionally unstable aircraft failed a Dutch-roll rule: the divergent lateral root per row."""

    def __init__(self, roots: np.ndarray):
        self.roots = roots

    def text(self, i: int) -> str:
        return (
            f"the aircraft is directionally unstable (Nv < 0) with a divergent lateral root "
            f"λ = {_root_text(complex(self.roots[i]))} 1/s, whatever its roots are named"
        )


def enforce_safety(inputs: RuleInputs, verdicts: list) -> list:
    """The safety property of docs/physics.md §1.6 on the verdicts of N conditions: ``verdicts`` (the
    directional part changed in place) and the safety check (RULE) appended.

    Each root with Re(lambda) > 0 must be covered by a failing check of a mode that
    holds it (a divergent third oscillatory pair by the phugoid or short-period
    checks, a roll-spiral pair by the roll, spiral or roll-spiral checks, an
    unidentified root by any failing check of its motion), or allowed by a passing
    time-to-double rule that judged it (the spiral, docs/physics.md §1.6; the
    MIL-F-8785C phugoid at Level 3). Where a root is neither, the safety check
    fails, naming it; whatever rules a configuration enables. Also, a directionally
    unstable aircraft (stability-axis Nv < 0 with a divergent lateral root) never
    passes the Dutch-roll divergence rules.
    """
    safety = RULE.evaluate_stack(inputs, RULE, {}, None, verdicts)
    lateral = inputs.motion["lateral"]
    with np.errstate(invalid="ignore"):
        roots = inputs.roots["lateral"]
        unstable = lateral & (inputs.Nv < 0) & (roots.real > 0).any(axis=1)
    if unstable.any():
        best = np.argmax(np.where(roots.real > 0, roots.real, -np.inf), axis=1)
        z = roots[np.arange(len(best)), best]
        why = DirectionalWhy(z)
        for v in verdicts:
            if v.rule.id in DIRECTIONAL_RULES:
                _fail(v, unstable & (v.passed == PASS), z.real, why)
    return [*verdicts, safety]
