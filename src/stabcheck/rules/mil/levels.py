"""What the MIL-F-8785C rules share: Levels, the aircraft Class and flight-phase Category, graded Checks.

Levels (MIL-F-8785C §1.5, p. 4): 1 clearly adequate, 2 adequate with more pilot
workload, 3 controllable safely. A check reports the best Level k whose every
condition holds, or ``WORSE_THAN_3`` (4). Classes (§1.3, pp. 1-2): I, II-L, II-C,
III, IV; Categories (§1.4, pp. 2-3): A, B, C. ``passed`` is ``level <=
required_level`` (default 1: Table II, p. 9, Level 1 inside the Operational Flight
Envelope).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.numbers import optional_float
from stabcheck.rules.base import FAIL, PASS, Rule, Verdicts, find_mode
from stabcheck.vocabulary import CATEGORIES, CLASSES, LEVELS, ROLL_SPIRAL, THIRD_OSCILLATORY, WORSE_THAN_3

if TYPE_CHECKING:
    from stabcheck.rules.inputs import RuleInputs

NOTED = 100  # case: a passing note (no measured value)


@dataclass(frozen=True, slots=True)
class Grading:
    """The aircraft Class, the condition's flight-phase Category and the Level the gate requires."""

    aircraft_class: str | None = None
    category: str | None = None
    required_level: int = 1

    @property
    def where(self) -> str:
        return f"Cat. {self.category}, Class {self.aircraft_class}"


@dataclass(frozen=True, slots=True)
class GradingStack:
    """Grading of N conditions: Class and Category codes (N,) (index into vocabulary.CLASSES, CATEGORIES;
    -1 when not given) and the required Level (one per run)."""

    aircraft_class: np.ndarray
    category: np.ndarray
    required_level: int = 1

    @classmethod
    def of(cls, gradings: Iterable[Grading | None]) -> GradingStack:
        gradings = [g or Grading() for g in gradings]
        return cls(
            np.array([CLASSES.index(g.aircraft_class) if g.aircraft_class in CLASSES else -1 for g in gradings], int),
            np.array([CATEGORIES.index(g.category) if g.category in CATEGORIES else -1 for g in gradings], int),
            gradings[0].required_level if gradings else 1,
        )

    def row(self, i: int) -> Grading:
        k, c = int(self.aircraft_class[i]), int(self.category[i])
        return Grading(CLASSES[k] if k >= 0 else None, CATEGORIES[c] if c >= 0 else None, self.required_level)


def _levels(row: Iterable[float | None]) -> list:
    return [np.nan if x is None else float(x) for x in row]


def per_category(table: dict, grading: GradingStack) -> np.ndarray:
    """(N, 3) the [Level 1, 2, 3] row of a table keyed by Category, per condition (NaN: no limit)."""
    rows = np.array([_levels(table[c]) if c in table else [np.nan] * 3 for c in CATEGORIES] + [[np.nan] * 3])
    return rows[grading.category]


def per_class(table: dict, grading: GradingStack) -> np.ndarray:
    """(N, 3) the [Level 1, 2, 3] row of a table keyed by Category, then Class (NaN: no limit)."""
    rows = np.full((len(CATEGORIES) + 1, len(CLASSES) + 1, 3), np.nan)
    for a, cat in enumerate(CATEGORIES):
        for b, cls in enumerate(CLASSES):
            if cat in table and cls in table[cat]:
                rows[a, b] = _levels(table[cat][cls])
    return rows[grading.category, grading.aircraft_class]


def level_text(level: int) -> str:
    return "worse than Level 3" if level == WORSE_THAN_3 else f"Level {level}"


def best_level(meets: Callable[[int], np.ndarray]) -> np.ndarray:
    """(N,) the best Level k in 1, 2, 3 for which ``meets(k)`` (an (N,) bool array) holds, else WORSE_THAN_3."""
    level = np.full(np.shape(meets(LEVELS[-1])), WORSE_THAN_3, np.int8)
    for k in reversed(LEVELS):
        level = np.where(meets(k), k, level)
    return level


def band_level(level: int) -> int:
    """The Level whose band a message shows: the one met, or Level 3 when worse."""
    return min(level, LEVELS[-1])


def graded(
    v: Verdicts,
    mask: np.ndarray,
    grading: GradingStack,
    level: np.ndarray | int,
    value: np.ndarray | float,
    limit: np.ndarray | float,
    margin: np.ndarray | float,
    case: int,
    unit: str | None = None,
    margin_unit: str | None = None,
) -> None:
    """Fill graded rows: the Level met, ``passed`` when it is no worse than the required Level."""
    mask = np.asarray(mask, bool)
    level = np.broadcast_to(level, mask.shape)
    v.set(
        mask,
        passed=np.where(level <= grading.required_level, PASS, FAIL),
        value=value,
        limit=limit,
        margin=margin,
        level=level,
        case=case,
        unit=v.rule.unit if unit is None else unit,
        margin_unit=margin_unit,
    )


def graded_message(level: int, grading: Grading, measured: str, band: Callable[[int], str], where: str) -> str:
    """``measured`` text, the Level met with its band, and the required band when short of it.

    ``band(k)`` describes the limits of Level k, e.g. "0.30 ≤ ζ ≤ 2.00".
    """
    message = f"{measured}: {level_text(level)} ({band(band_level(level))}, {where})"
    required = grading.required_level
    if level > required:
        message += f"; Level {required} needs {band(required)}"
    return message


def noted(v: Verdicts, mask: np.ndarray, level: int | None, case: int = NOTED, passed: int = PASS) -> None:
    """Rows with no measured value, e.g. a stable spiral or an absent roll-spiral oscillation."""
    v.set(mask, passed=passed, level=0 if level is None else level, case=case)


def find_uncoupled_mode(inputs: RuleInputs, rule: Rule) -> tuple[Verdicts, np.ndarray, dict, np.ndarray]:
    """find_mode for the roll or spiral rule, and the rows (``coupled``) where the two roots have coupled into a
    roll-spiral oscillation, which mil-roll-spiral (section 3.3.1.4) judges instead (a passing note there)."""
    mode = inputs.modes[rule.mode]
    coupled = inputs.modes[ROLL_SPIRAL].present & ~mode.found
    v, ok, _, _ = find_mode(inputs, rule)
    ok = ok & ~coupled
    noted(v, coupled, None)
    v.set(coupled, margin=np.nan)
    return v, ok & mode.found, mode.chars, coupled


COUPLED_NOTE = "roll and spiral roots form a coupled oscillation: judged by mil-roll-spiral"


def judged_short_period(inputs: RuleInputs, chars: dict) -> tuple[dict, np.ndarray, np.ndarray]:
    """What the short-period rules judge: (characteristics, third (N,) bool, divergent real root (N,), NaN if none).

    Normally the short period itself. When a third oscillatory mode has taken one
    short-period root (near the neutral point), the pitch oscillation the pilot
    flies is the third pair: it is judged, and the short period's remaining real
    root, if divergent, is reported (worse than Level 3).
    """
    from stabcheck.rules.base import select

    third = inputs.modes[THIRD_OSCILLATORY]
    sigma = chars["sigma"]
    divergent = np.where(third.found & (sigma > 0), sigma, np.nan)
    return select(third.found, third.chars, chars), third.found, divergent


THIRD_PREFIX = "third oscillatory pair (short period joined with the phugoid): "


def fmt(x: float) -> str:
    """A limit as the specification prints it: 0.30, 0.085, 1.40, 10."""
    x = float(x)
    if abs(x) >= 10 or round(x, 2) != x:
        return f"{x:.3g}"
    return f"{x:.2f}"


def limits(row: Iterable[float]) -> list:
    """One condition's (3,) table row as [Level 1, 2, 3] floats, None where no limit."""
    return [optional_float(x) for x in row]
