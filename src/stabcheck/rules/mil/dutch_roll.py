"""mil-dutch-roll: Dutch-roll frequency and damping, MIL-F-8785C §3.3.1.1, Table VI (p. 22).

Minimums of zeta_d [-], zeta_d omega_nd [rad/s] and omega_nd [rad/s]:

    Level  Category  Class         zeta_d  zeta_d omega_nd  omega_nd
    1      A         I, IV         0.19    0.35             1.0
    1      A         II, III       0.19    0.35             0.4
    1      B         all           0.08    0.15             0.4
    1      C         I, II-C, IV   0.08    0.15             1.0
    1      C         II-L, III     0.08    0.10             0.4
    2      all       all           0.02    0.05             0.4
    3      all       all           0       none             0.4

Footnote *: the governing damping requirement is the one yielding the larger
zeta_d, so the required zeta_d is max(zeta_min, (zeta omega)_min / omega_nd),
and zeta_d = 0.7 is the most required of Class III. When omega_nd^2 |phi/beta|_d
> 20 (rad/s)^2, (zeta omega)_min rises by 0.014, 0.009, 0.005 (Levels 1, 2, 3)
times (omega_nd^2 |phi/beta|_d - 20), |phi/beta|_d [rad/rad] from the Dutch-roll
eigenvector (beta = v/V). Not applied: the Category A row for Class IV in CO and
GA (zeta_d >= 0.4; stabcheck knows Categories, not flight phases; set
``min-damping-ratio`` for it) and the Class III omega_nd exception (footnote **,
with approval). An overdamped Dutch roll (two real roots) is judged on
omega_n = (l1 l2)^(1/2), zeta = -(l1 + l2) / (2 omega_n).

Margin (docs/rules.md §6), toward the required Level r, dimensionless:
min(zeta_d - zeta_d,req(r), (omega_nd - omega_nd,min(r)) / omega_nd,min(r)),
zeta_d,req the governing minimum above (the frequency floor as a relative
shortfall, so both parts read in one unit); a divergent Dutch roll (no
frequency): -max Re(lambda) [1/s]; |phi/beta|_d unknown: none.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, overload

import numpy as np

from stabcheck.rules.base import Rule, find_mode, frequency_and_damping
from stabcheck.rules.mil.levels import (
    WORSE_THAN_3,
    GradingStack,
    best_level,
    fmt,
    graded,
    graded_message,
    limits,
    per_class,
)
from stabcheck.vocabulary import DUTCH_ROLL

if TYPE_CHECKING:
    from stabcheck.rules.base import AnalysisView, Verdicts
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading


JUDGED, DIVERGENT, NO_RATIO = 0, 1, 2
CLASS_III = 3  # index of "III" in vocabulary.CLASSES


@overload
def required_damping(
    options: dict, grading: GradingStack, level: int, omega: np.ndarray, coupling: np.ndarray
) -> np.ndarray: ...


@overload
def required_damping(options: dict, grading: Grading, level: int, omega: float, coupling: float) -> float: ...


def required_damping(
    options: dict,
    grading: Grading | GradingStack,
    level: int,
    omega: float | np.ndarray,
    coupling: float | np.ndarray,
) -> float | np.ndarray:
    """(N,) the governing minimum zeta_d of ``level``: max(zeta_min, (zeta omega)_min / omega_nd), Class III cap.

    ``coupling`` = omega_nd^2 |phi/beta|_d [(rad/s)^2] raises (zeta omega)_min above the threshold.
    With one rules.Grading and scalar omega, coupling: that one value (a float).
    """
    if not isinstance(grading, GradingStack):
        one = required_damping(
            options, GradingStack.of([grading]), level, np.array([omega], float), np.array([coupling], float)
        )
        return float(one[0])
    k = level - 1
    zeta_min = per_class(options["min-damping-ratio"], grading)[:, k]
    product_min = per_class(options["min-damping-frequency"], grading)[:, k]
    excess = coupling - options["roll-coupling-threshold"]
    product_min = np.where(excess > 0, product_min + options["roll-coupling-increment"][k] * excess, product_min)
    with np.errstate(all="ignore"):
        required = np.maximum(zeta_min, product_min / omega)
    cap = options["class-iii-max-required-damping-ratio"]
    return np.where(grading.aircraft_class == CLASS_III, np.minimum(required, cap), required)


def check(inputs: RuleInputs, rule: Rule, options: dict, grading: GradingStack) -> Verdicts:
    v, ok, chars, _ = find_mode(inputs, rule)
    omega, zeta = frequency_and_damping(chars)
    omega_min = per_class(options["min-frequency"], grading)
    ratio = inputs.phi_over_beta
    no_frequency = ok & np.isnan(omega)
    no_ratio = ok & ~no_frequency & np.isnan(ratio)
    graded(v, no_frequency, grading, WORSE_THAN_3, np.nan, np.nan, -chars["sigma"], DIVERGENT, None, "1/s")
    graded(v, no_ratio, grading, WORSE_THAN_3, np.nan, np.nan, np.nan, NO_RATIO)
    rows = ok & ~no_frequency & ~no_ratio
    with np.errstate(all="ignore"):
        coupling = omega**2 * ratio
        required = {k: required_damping(options, grading, k, omega, coupling) for k in (1, 2, 3)}
        level = best_level(lambda k: (omega >= omega_min[:, k - 1]) & (zeta >= required[k]))
        limit = np.choose(np.minimum(level, 3) - 1, [required[1], required[2], required[3]])
        r = grading.required_level
        floor = omega_min[:, r - 1]
        margin = np.minimum(zeta - required[r], np.where(floor > 0, (omega - floor) / floor, np.inf))
    graded(v, rows, grading, level, zeta, limit, margin, JUDGED, None, "-")
    v.extra.update(omega=omega, zeta=zeta, coupling=coupling)
    return v


def message(v: Verdicts, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> str:
    one = GradingStack.of([grading])
    omega_min = limits(per_class(options["min-frequency"], one)[0])
    case, level = v.case[i], int(v.level[i])
    if case != JUDGED:
        why = "Dutch roll divergent: no frequency" if case == DIVERGENT else "|φ/β|d unknown (no sideslip in the mode)"
        return graded_message(level, grading, why, lambda k: f"ωnd ≥ {fmt(omega_min[k - 1])} rad/s", grading.where)
    omega, zeta, coupling = (float(v.extra[k][i]) for k in ("omega", "zeta", "coupling"))

    def band(k: int) -> str:
        required = float(required_damping(options, one, k, np.array([omega]), np.array([coupling]))[0])
        return f"ζd ≥ {required:.3g}, ωnd ≥ {fmt(omega_min[k - 1])} rad/s"

    measured = f"ζd {zeta:.3g}, ωnd {omega:.3g} rad/s, ωnd²|φ/β| {coupling:.3g}"
    return graded_message(level, grading, measured, band, grading.where)


RULE = Rule(
    "mil-dutch-roll",
    DUTCH_ROLL,
    "-",
    "MIL-F-8785C §3.3.1.1, Table VI",
    "ζd, ζdωnd, ωnd within Table VI",
    check,
    message,
    graded=True,
    needs=("class", "category"),
)
