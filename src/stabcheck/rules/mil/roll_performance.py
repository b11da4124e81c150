"""mil-roll-performance: roll performance, MIL-F-8785C §3.3.4, Tables IXa (p. 27), IXb (p. 28) and IXf (p. 30).

Time [s] to achieve the bank-angle change (criteria/mil-f-8785c.md §3.5, §10.2-§10.4; data/profiles.yaml):

    Table IXa, Classes I and II, the same at every speed:
    Class  Level    Cat. A              Cat. B              Cat. C
    I      1/2/3    60° in 1.3/1.7/2.6  60° in 1.7/2.5/3.4  30° in 1.3/1.8/2.6
    II-L   1/2/3    45° in 1.4/1.9/2.8  45° in 1.9/2.8/3.8  30° in 1.8/2.5/3.6
    II-C   1/2/3    45° in 1.4/1.9/2.8  45° in 1.9/2.8/3.8  25° in 1.0/1.5/2.0

    Table IXb, Class IV, by speed range (Cat. A 30° at VL and L, 90° at M, 50° at H; Cat. B 90°; Cat. C 30°):
    Level  VL A/B/C        L A/B/C         M A/B/C         H A/B/C
    1      1.1/2.0/1.1     1.1/1.7/1.1     1.3/1.7/1.1     1.1/1.7/1.1
    2      1.6/2.8/1.3     1.5/2.5/1.3     1.7/2.5/1.3     1.3/2.5/1.3
    3      2.6/3.7/2.0     2.0/3.4/2.0     2.6/3.4/2.0     2.6/3.4/2.0

    Table IXf, Class III, 30° by speed range:
    Level  L A/B/C         M A/B/C         H A/B/C
    1      1.8/2.3/2.5     1.5/2.0/2.5     2.0/2.3/2.5
    2      2.4/3.9/4.0     2.0/3.3/4.0     2.5/3.9/4.0
    3      3.0/5.0/6.0 at every speed

The speed ranges (``speed_range``) need the aircraft's Vmin, Vo_min, Vo_max and Vmax (file keys, in the file's
speed units, compared with the condition's V). Class IV (p. 27): VL from Vo_min to Vmin + 20 kt, L from there
(or Vo_min if greater) to 1.4 Vmin, M from 1.4 Vo_min to 0.7 Vmax (or Vo_max if less), H from 0.7 Vmax to
Vo_max; Class III (p. 30): L from Vo_min to 1.8 Vmin, M to 0.7 Vmax, H to Vo_max. Level 1 uses Vo_min and
Vo_max, Levels 2 and 3 Vmin and Vmax in their place (§10.3): Level 1 applies within the operational envelope,
so a speed can be in one range at Level 1 and another (or none) at Levels 2-3; each Level is judged with its own
range's bank angle and time, and the first range (VL, L, M, H) that holds the speed is taken. Where the required
Level has no range at the condition's speed the rule is not evaluated, with the reason.

"Inputs shall be abrupt, with time measured from the initiation of control force application" (§3.3.4), pitch
control fixed. The deflection is defined by force (§3.3.4.3, Table X); a linear model has no stick forces, so
the surface named ``aileron`` stepped to its ``max`` stands in for it (the smaller of the two limits: rolls
right and left), the rudder held fixed, from wings-level trim: physics.roll_response (the exact lateral linear
model, with the actuator's lag and delay when given).

In the ``mil-f-8785c`` profile; a condition without any control surface does not get the rule at all
(Rule.needs_controls, docs/rules.md §12). Swept and uncertain points have their condition's surfaces
(physics.stack.ConditionStack.controls).

Margin (docs/rules.md §6): the required Level's time minus the time achieved to the required Level's bank angle
[s]. Not evaluated (with the reason): no surface named ``aileron``, no ``max``, no table row for the Class and
Category, a Class III or IV aircraft without the speeds, or a speed outside the required Level's ranges.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.io.atmosphere import knots
from stabcheck.physics.roll_response import HORIZON, step_deflection, surface, time_to_bank
from stabcheck.rules.base import ABSENT, NOT_EVALUATED, Rule, Verdicts
from stabcheck.rules.mil.levels import GradingStack, best_level, fmt, graded, graded_message, per_class
from stabcheck.vocabulary import CATEGORIES, CLASSES, LEVELS, MOTIONS, SPEED_KEYS

if TYPE_CHECKING:
    from stabcheck.model import Control, FlightCondition
    from stabcheck.rules.base import AnalysisView
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading

AILERON = "aileron"  # the surface the roll criteria step
RANGES = ("VL", "L", "M", "H")  # the speed-range symbols of Tables IXb and IXf, slowest first
SPEED_GRADED = {"IV": ("IXb", "class-iv"), "III": ("IXf", "class-iii")}  # Class -> (table, options prefix)
# cases
JUDGED, NOT_REACHED, NO_AILERON, NO_MAX, NO_TABLE, NO_CONDITION, NO_ROLLING, NO_SPEEDS, NO_RANGE = range(9)
REASONS = {
    NO_AILERON: f"not evaluated: the condition has no control surface named {AILERON!r}",
    NO_MAX: f"not evaluated: the {AILERON!r} surface has no max deflection",
    NO_CONDITION: "not evaluated: the rule inputs give no flight conditions (their control surfaces)",
    NO_ROLLING: f"not evaluated: the {AILERON!r} surface gives no lateral derivatives",
}


def per_class_value(table: dict, grading: GradingStack) -> np.ndarray:
    """(N,) the value of a table keyed by Category, then Class (NaN: none for that Class and Category)."""
    rows = np.full((len(CATEGORIES) + 1, len(CLASSES) + 1), np.nan)
    for a, cat in enumerate(CATEGORIES):
        for b, cls in enumerate(CLASSES):
            if cat in table and cls in table[cat]:
                rows[a, b] = float(table[cat][cls])
    return rows[grading.category, grading.aircraft_class]


def speed_range(aircraft_class: str, V: float, speeds: dict, level: int, units: str, options: dict) -> str | None:
    """The speed range (RANGES) of ``V`` at ``level`` for Class III or IV (module docstring), None when the speed
    is in none of them; ``speeds`` holds every vocabulary.SPEED_KEYS in the file's units."""
    low, high = (speeds["Vo_min"], speeds["Vo_max"]) if level == 1 else (speeds["Vmin"], speeds["Vmax"])
    bounds = options[f"{SPEED_GRADED[aircraft_class][1]}-speed-ranges"]
    vmin, vmax = speeds["Vmin"], speeds["Vmax"]
    medium, fast = float(bounds["medium-factor"]) * vmin, float(bounds["high-factor"]) * vmax
    ranges: tuple[tuple[str, float, float], ...]
    if aircraft_class == "IV":
        slow = vmin + knots(float(bounds["low-offset-kt"]), units)
        medium_from = float(bounds["medium-factor"]) * low
        ranges = (("VL", low, slow), ("L", slow, medium), ("M", medium_from, fast), ("H", fast, math.inf))
    else:
        ranges = (("L", low, medium), ("M", medium, fast), ("H", fast, math.inf))
    if not low <= V <= high:
        return None
    return next((name for name, a, b in ranges if a <= V < b), None)


def _aileron(inputs: RuleInputs, v: Verdicts, i: int) -> tuple[FlightCondition, Control, float] | None:
    """Row i's condition, its aileron and the step [rad]; None after setting the row's not-evaluated case."""
    row = np.arange(inputs.n) == i
    if inputs.condition is None:
        v.set(row, passed=NOT_EVALUATED, case=NO_CONDITION)
        return None
    condition = inputs.condition(i)
    control = surface(condition, AILERON)
    step = None if control is None else step_deflection(control)
    if control is None or control.lateral is None or step is None:
        case = NO_AILERON if control is None else NO_ROLLING if control.lateral is None else NO_MAX
        v.set(row, passed=NOT_EVALUATED, case=case)
        return None
    return condition, control, step


def step_times(inputs: RuleInputs, v: Verdicts, ok: np.ndarray, change_deg: np.ndarray) -> tuple:
    """Simulate the aileron step in the rows of ``ok`` whose ``change_deg`` (N,) or (N, k) [deg] is known: (time of
    the shape of ``change_deg`` [s], inf where not reached, NaN where not simulated; deflection (N,) [deg]). Rows
    without the aileron, its ``max`` or the conditions get their not-evaluated case in ``v``."""
    change_deg = np.asarray(change_deg, float)
    columns = change_deg.reshape(inputs.n, -1)
    time, deflection = np.full(columns.shape, np.nan), np.full(inputs.n, np.nan)
    for i in np.flatnonzero(ok & ~np.isnan(columns).all(axis=1)):
        found = _aileron(inputs, v, int(i))
        if found is None:
            continue
        condition, control, step = found
        for change in np.unique(columns[i][~np.isnan(columns[i])]):
            time[i, columns[i] == change] = time_to_bank(condition, control, step, math.radians(float(change)))
        deflection[i] = math.degrees(step)
    return time.reshape(change_deg.shape), deflection


def _speed_tables(inputs: RuleInputs, v: Verdicts, rows: np.ndarray, options: dict, grading: GradingStack) -> tuple:
    """(bank angle (N, 3) [deg], time (N, 3) [s], range (N, 3) index into RANGES, -1 for none) per Level of the
    Class III and IV rows of ``rows``, and (N,) the rows with the speeds; rows without the speeds or the
    conditions get their case in ``v``."""
    n = inputs.n
    change, t_max, where = np.full((n, 3), np.nan), np.full((n, 3), np.nan), np.full((n, 3), -1, np.int8)
    missing, ready = np.zeros(n, np.int8), np.zeros(n, bool)
    speed, envelope = np.full(n, np.nan), np.full((n, 2), np.nan)  # V, and the required Level's (low, high)
    low, high = ("Vo_min", "Vo_max") if grading.required_level == 1 else ("Vmin", "Vmax")
    for i in np.flatnonzero(rows):
        aircraft_class, category = CLASSES[grading.aircraft_class[i]], CATEGORIES[grading.category[i]]
        if inputs.condition is None:
            v.set(np.arange(n) == i, passed=NOT_EVALUATED, case=NO_CONDITION)
            continue
        condition = inputs.condition(int(i))
        lacking = [k for k in SPEED_KEYS if k not in condition.speeds]
        if lacking:
            missing[i] = sum(1 << SPEED_KEYS.index(k) for k in lacking)
            v.set(np.arange(n) == i, passed=NOT_EVALUATED, case=NO_SPEEDS)
            continue
        ready[i] = True
        speed[i], envelope[i] = condition.V, (condition.speeds[low], condition.speeds[high])
        prefix = SPEED_GRADED[aircraft_class][1]
        for k in LEVELS:
            name = speed_range(aircraft_class, condition.V, condition.speeds, k, condition.units, options)
            if name is None:
                continue
            angles = options[f"{prefix}-bank-angle"]
            change[i, k - 1] = float(angles if not isinstance(angles, dict) else angles[category][name])
            t_max[i, k - 1] = float(options[f"{prefix}-max-time"][category][name][k - 1])
            where[i, k - 1] = RANGES.index(name)
    v.extra.update(missing_speeds=missing, speed=speed, envelope=envelope)
    return change, t_max, where, ready


def check(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack) -> Verdicts:
    v = Verdicts.empty(rule, inputs.n)
    lateral = inputs.motion[MOTIONS[1]]
    v.set(~lateral, case=ABSENT)
    by_speed = lateral & np.isin(grading.aircraft_class, [CLASSES.index(c) for c in SPEED_GRADED])
    by_speed &= grading.category >= 0
    change = np.repeat(per_class_value(options["bank-angle"], grading)[:, None], 3, axis=1)
    t_max = per_class(options["max-time"], grading)
    speed_change, speed_t_max, ranges, judged_speeds = _speed_tables(inputs, v, by_speed, options, grading)
    change[by_speed], t_max[by_speed] = speed_change[by_speed], speed_t_max[by_speed]
    required = grading.required_level - 1
    tabled = ~np.isnan(change[:, required]) & ~np.isnan(t_max[:, required])
    v.set(lateral & ~by_speed & ~tabled, passed=NOT_EVALUATED, case=NO_TABLE)
    v.set(judged_speeds & ~tabled, passed=NOT_EVALUATED, case=NO_RANGE)
    pending = lateral & tabled & (~by_speed | judged_speeds)
    time, deflection = step_times(inputs, v, pending, change)
    simulated = pending & ~np.isnan(time[:, required])
    with np.errstate(invalid="ignore"):
        level = best_level(lambda k: time[:, k - 1] <= t_max[:, k - 1])
        band = np.minimum(level, 3) - 1
        limit = np.take_along_axis(t_max, band[:, None].astype(int), axis=1)[:, 0]
        value = time[:, required]
        reached = simulated & np.isfinite(value)
        graded(v, reached, grading, level, value, limit, t_max[:, required] - value, JUDGED, None, "s")
        # not reached within the horizon: worse than Level 3, the margin at most required - horizon
        margin = t_max[:, required] - HORIZON
        graded(v, simulated & ~reached, grading, level, np.nan, limit, margin, NOT_REACHED, None, "s")
    v.extra.update(bank_angle=change, max_time=t_max, speed_range=ranges, deflection=deflection, speed_graded=by_speed)
    return v


def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    case = int(v.case[i])
    if case in REASONS:
        return REASONS[case]
    table = SPEED_GRADED.get(grading.aircraft_class or "", ("IXa", ""))[0]
    if case == NO_TABLE:
        return f"not evaluated: no Table {table} time for Class {grading.aircraft_class} in Category {grading.category}"
    if case == NO_SPEEDS:
        lacking = [k for j, k in enumerate(SPEED_KEYS) if int(v.extra["missing_speeds"][i]) >> j & 1]
        return (
            f"not evaluated: Class {grading.aircraft_class} grades by speed ranges (Table {table}), which need the "
            f"aircraft's {', '.join(SPEED_KEYS)}; the file gives no {', '.join(lacking)}"
        )
    required = grading.required_level
    speed = f"V = {float(v.extra['speed'][i]):g}" if "speed" in v.extra else ""
    if case == NO_RANGE:
        low, high = (float(x) for x in v.extra["envelope"][i])
        names = ("Vo_min", "Vo_max") if required == 1 else ("Vmin", "Vmax")
        return (
            f"not evaluated: {speed} is in no speed range of Table {table} at Level {required} "
            f"(from {names[0]} {low:g} to {names[1]} {high:g})"
        )
    change, t_max = v.extra["bank_angle"][i], v.extra["max_time"][i]
    step = f"{AILERON} step {float(v.extra['deflection'][i]):.3g}°"
    speed_graded = bool(v.extra["speed_graded"][i])

    def band(k: int) -> str:
        text = f"{fmt(change[k - 1])}° in ≤ {fmt(t_max[k - 1])} s"
        if speed_graded:
            text += f" at speed range {RANGES[int(v.extra['speed_range'][i][k - 1])]}"
        return text

    level = int(v.level[i])
    angle = fmt(float(change[required - 1]))
    if speed_graded:
        step += f"; {speed}"
    if case == NOT_REACHED:
        measured = f"{angle}° not reached in {HORIZON:.0f} s ({step})"
    else:
        measured = f"{angle}° in {float(v.value[i]):.3g} s ({step})"
    return graded_message(level, grading, measured, band, grading.where)


RULE = Rule(
    "mil-roll-performance",
    None,
    "s",
    "MIL-F-8785C §3.3.4, Tables IXa, IXb, IXf",
    "time to the bank-angle change after an aileron step within Table IXa, IXb or IXf",
    check,
    message,
    graded=True,
    needs=("class", "category"),
    needs_controls=True,
)
