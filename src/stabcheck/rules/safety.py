"""The safety property of docs/physics.md §1.6, as a post-check on every rule's verdicts, for every profile.

No motion with a root of Re(lambda) > 0 passes every rule of that motion, whatever the
naming (a divergence judged and allowed by a time-to-double rule excepted); a directionally
unstable aircraft never passes the Dutch-roll divergence rules. Written on stacks: the
verdicts of N conditions (rules.base.Verdicts) are changed row by row as arrays.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from stabcheck.rules.base import FAIL, PASS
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
    from stabcheck.rules.base import Verdicts
    from stabcheck.rules.inputs import RuleInputs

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


def _fail(v: Verdicts, rows: np.ndarray, value: np.ndarray, why: RootWhy | DirectionalWhy) -> None:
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


class RootWhy:
    """Why a divergent root failed a rule: its value and owner per row (picklable, written on demand)."""

    def __init__(self, roots: np.ndarray, owner: np.ndarray):
        self.roots, self.owner = roots, owner

    def text(self, i: int) -> str:
        z = complex(self.roots[i])
        name = int(self.owner[i])
        label = "an unidentified root" if name < 0 else f"the {LABEL[ALL_MODE_NAMES[name]]}"
        return f"root λ = {_root_text(z)} 1/s of {label} is divergent (Re λ > 0) and no failing rule covers it"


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
    """The safety property of docs/physics.md §1.6 on the verdicts of N conditions (changed in place, and returned).

    Each root with Re(lambda) > 0 must be covered by a failing check of a mode that
    holds it (a divergent third oscillatory pair by the phugoid or short-period
    checks, a roll-spiral pair by the roll, spiral or roll-spiral checks, an
    unidentified root by any failing check of its motion). When none covers it,
    the stability rule of its mode (or the first check of its motion) fails with
    the root in the message. The exception: a divergence that a passing
    time-to-double rule has judged and allowed (the spiral, docs/physics.md §1.6; the
    MIL-F-8785C phugoid at Level 3). Also, a directionally unstable aircraft
    (stability-axis Nv < 0 with a divergent lateral root) never passes the
    Dutch-roll divergence rules.
    """
    names = (*ALL_MODE_NAMES, None)  # owner index -1 is the last: unidentified
    for motion in MOTIONS:
        present = inputs.motion[motion]
        if not present.any():
            continue
        of_motion = [k for k, v in enumerate(verdicts) if MOTION_OF.get(v.rule.mode or "") == motion]
        if not of_motion:
            continue
        roots, owner = inputs.roots[motion], inputs.owner[motion]
        # per owner: which rules' failures cover it, which rules' passes allow it, and the rule to fail
        cover = np.array(
            [
                [
                    v.rule.mode in COVERING.get(name or "", ()) or (name is None and k in of_motion)
                    for k, v in enumerate(verdicts)
                ]
                for name in names
            ],
            dtype=bool,
        )
        allow = np.array(
            [
                [v.rule.id in TIME_TO_DOUBLE_RULES.get(name or "", ()) and v.rule.mode == name for v in verdicts]
                for name in names
            ],
            dtype=bool,
        )
        chosen_rules = []
        for name in names:
            wanted = STABILITY_RULES.get(name or "", ())
            chosen = [k for k in of_motion if verdicts[k].rule.id in wanted] or of_motion[:1]
            chosen_rules.append(chosen[0])
        target = np.array(chosen_rules)
        failed = passed = None  # the verdicts as (N, rules) tables, built again after a check is made to fail
        for k in range(roots.shape[1]):
            with np.errstate(invalid="ignore"):
                divergent = present & (roots[:, k].real > 0)
            if not divergent.any():
                continue
            who = owner[:, k]  # -1 indexes the last row: unidentified
            if failed is None or passed is None:
                failed = np.stack([v.passed == FAIL for v in verdicts], 1)
                passed = np.stack([v.passed == PASS for v in verdicts], 1)
            covered = (failed & cover[who]).any(axis=1) | (passed & allow[who]).any(axis=1)
            need = divergent & ~covered
            if not need.any():
                continue
            value = roots[:, k].real
            for j in np.unique(target[who[need]]):
                _fail(verdicts[j], need & (target[who] == j), value, RootWhy(roots[:, k].copy(), owner[:, k].copy()))
            failed = passed = None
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
    return verdicts
