"""mil-dutch-roll (Table VI, p. 22), mil-roll-mode (Table VII), mil-spiral (Table VIII), mil-roll-spiral (§3.3.1.4).

Expected limits are MIL-F-8785C's, typed here from the specification; each
cell is tested just inside and just outside, relative step 1e-3 (absolute
1e-3 for zero limits).
"""

import math

import pytest

from tests.builders import analysis, inside_level, outside_level, pair, run

STEP = 1e-3
CLASSES = ("I", "II-L", "II-C", "III", "IV")
LN2 = math.log(2)

# Table VII: maximum tau_R [s] at Levels 1, 2, 3.
TABLE_VII = {
    "A": {
        "I": (1.0, 1.4, 10),
        "IV": (1.0, 1.4, 10),
        "II-L": (1.4, 3.0, 10),
        "II-C": (1.4, 3.0, 10),
        "III": (1.4, 3.0, 10),
    },
    "B": dict.fromkeys(CLASSES, (1.4, 3.0, 10)),
    "C": {
        "I": (1.0, 1.4, 10),
        "II-C": (1.0, 1.4, 10),
        "IV": (1.0, 1.4, 10),
        "II-L": (1.4, 3.0, 10),
        "III": (1.4, 3.0, 10),
    },
}
# Table VIII: minimum time to double [s].
TABLE_VIII = {"A": (12, 8, 4), "B": (20, 8, 4), "C": (12, 8, 4)}
# Table VI Level 1: (zeta_d, zeta_d omega_nd [rad/s], omega_nd [rad/s]); Levels 2 and 3 are the same for all.
TABLE_VI_L1 = {
    "A": {
        "I": (0.19, 0.35, 1.0),
        "IV": (0.19, 0.35, 1.0),
        "II-L": (0.19, 0.35, 0.4),
        "II-C": (0.19, 0.35, 0.4),
        "III": (0.19, 0.35, 0.4),
    },
    "B": dict.fromkeys(CLASSES, (0.08, 0.15, 0.4)),
    "C": {
        "I": (0.08, 0.15, 1.0),
        "II-C": (0.08, 0.15, 1.0),
        "IV": (0.08, 0.15, 1.0),
        "II-L": (0.08, 0.10, 0.4),
        "III": (0.08, 0.10, 0.4),
    },
}
TABLE_VI_L2 = (0.02, 0.05, 0.4)
TABLE_VI_L3 = (0.0, 0.0, 0.4)


def cells(table):
    for category, row in table.items():
        for aircraft_class, limits in row.items() if isinstance(row, dict) else [(c, row) for c in CLASSES]:
            yield category, aircraft_class, limits


@pytest.mark.parametrize("category, aircraft_class, limits", list(cells(TABLE_VII)))
def test_table_vii_every_cell(category, aircraft_class, limits):
    for k in (1, 2, 3):
        for tau, level in (
            (limits[k - 1] * (1 - STEP), inside_level(limits, k)),
            (limits[k - 1] * (1 + STEP), outside_level(limits, k, lambda a, b: a > b)),
        ):
            check = run("mil-roll-mode", analysis("roll_subsidence", [-1 / tau]), category, aircraft_class)
            assert check.level == level, (tau, check.message)
            assert f"τR {tau:.3g} s" in check.message


def test_unstable_roll_mode_is_worse_than_level_3():
    check = run("mil-roll-mode", analysis("roll_subsidence", [0.1]))
    assert check.level == 4 and check.passed is False and "not convergent" in check.message


@pytest.mark.parametrize("category, limits", TABLE_VIII.items())
def test_table_viii_every_cell(category, limits):
    for aircraft_class in CLASSES:
        for k in (1, 2, 3):
            for double, level in (
                (limits[k - 1] * (1 + STEP), k),
                (limits[k - 1] * (1 - STEP), outside_level(limits, k, lambda a, b: a < b)),
            ):
                check = run("mil-spiral", analysis("spiral", [LN2 / double]), category, aircraft_class)
                assert check.level == level
                assert check.value == pytest.approx(double, rel=1e-12)


def test_stable_spiral_is_level_1():
    check = run("mil-spiral", analysis("spiral", [-0.01]))
    assert check.level == 1 and check.passed is True and "stable" in check.message


def dutch(zeta, omega, category="B", aircraft_class="I", phi_over_beta=0.1):
    roots = pair(zeta, omega)
    return run("mil-dutch-roll", analysis("dutch_roll", roots, phi_over_beta=phi_over_beta), category, aircraft_class)


@pytest.mark.parametrize("category, aircraft_class, limits", list(cells(TABLE_VI_L1)))
def test_table_vi_level_1_every_cell(category, aircraft_class, limits):
    zeta_min, product_min, omega_min = limits
    # zeta_d governs at omega 5 rad/s (product_min/5 < zeta_min)
    assert dutch(zeta_min * (1 + STEP), 5.0, category, aircraft_class).level == 1
    assert dutch(zeta_min * (1 - STEP), 5.0, category, aircraft_class).level == 2
    # zeta_d omega_nd governs at omega = 1.2 omega_min (product_min/omega > zeta_min)
    omega = 1.2 * omega_min
    assert product_min / omega > zeta_min
    required = min(product_min / omega, 0.7) if aircraft_class == "III" else product_min / omega  # footnote *
    assert dutch(required * (1 + STEP), omega, category, aircraft_class).level == 1
    assert dutch(required * (1 - STEP), omega, category, aircraft_class).level == 2
    # the frequency floor, with damping to spare (zeta 0.95: zeta omega >= 0.38 rad/s)
    below = 2 if omega_min > TABLE_VI_L2[2] else 4
    assert dutch(0.95, omega_min * (1 + STEP), category, aircraft_class).level == 1
    assert dutch(0.95, omega_min * (1 - STEP), category, aircraft_class).level == below


@pytest.mark.parametrize("category, aircraft_class", [(c, k) for c in "ABC" for k in CLASSES])
def test_table_vi_levels_2_and_3(category, aircraft_class):
    zeta_min, product_min, _omega_min = TABLE_VI_L2
    assert dutch(zeta_min * (1 + STEP), 5.0, category, aircraft_class).level == 2
    assert dutch(zeta_min * (1 - STEP), 5.0, category, aircraft_class).level == 3
    assert dutch(product_min / 0.5 * (1 + STEP), 0.5, category, aircraft_class).level == 2
    assert dutch(product_min / 0.5 * (1 - STEP), 0.5, category, aircraft_class).level == 3
    assert dutch(0.001, 5.0, category, aircraft_class).level == 3  # zeta_d >= 0
    assert dutch(-0.001, 5.0, category, aircraft_class).level == 4
    assert dutch(0.5, 0.4 * (1 - STEP), category, aircraft_class).level == 4  # omega_nd >= 0.4 at every Level


def test_roll_coupling_increment():
    # omega 2 rad/s, |phi/beta| 10: omega^2 |phi/beta| = 40, 20 above the threshold, Category B.
    # Required zeta omega: L1 0.15 + 0.014*20 = 0.43, L2 0.05 + 0.009*20 = 0.23, L3 0 + 0.005*20 = 0.10
    # so zeta >= 0.215, 0.115, 0.05 at omega = 2 (each above the zeta_d minimum).
    for zeta, inside, outside in ((0.215, 1, 2), (0.115, 2, 3), (0.05, 3, 4)):
        assert dutch(zeta * (1 + STEP), 2.0, phi_over_beta=10.0).level == inside
        assert dutch(zeta * (1 - STEP), 2.0, phi_over_beta=10.0).level == outside
    # at the threshold (|phi/beta| 5: exactly 20) nothing is added: zeta >= 0.15/2 = 0.075 < 0.08
    assert dutch(0.0801, 2.0, phi_over_beta=5.0).level == 1


def test_class_iii_needs_at_most_zeta_0_7():
    # Category A, omega 0.45: the product governs, 0.35/0.45 = 0.778 > 0.7, capped for Class III only.
    assert dutch(0.7 * (1 + STEP), 0.45, "A", "III").level == 1
    assert dutch(0.7 * (1 - STEP), 0.45, "A", "III").level == 2
    assert dutch(0.72, 0.45, "A", "II-L").level == 2


def test_dutch_roll_message_names_the_governing_damping():
    check = dutch(0.05, 1.0)  # needs max(0.08, 0.15/1.0) = 0.15
    assert check.level == 2 and check.passed is False
    assert check.limit == pytest.approx(0.05, rel=1e-12)  # Level 2: max(0.02, 0.05/1.0)
    assert "Level 1 needs ζd ≥ 0.15, ωnd ≥ 0.40 rad/s" in check.message


def roll_spiral(sigma, category):
    a = analysis("roll_spiral", [complex(sigma, 0.5), complex(sigma, -0.5)])
    return run("mil-roll-spiral", a, category)


@pytest.mark.parametrize("category", ["B", "C"])
def test_roll_spiral_permitted_in_b_and_c(category):
    for limit, inside, outside in ((0.5, 1, 2), (0.3, 2, 3), (0.15, 3, 4)):
        assert roll_spiral(-limit * (1 + STEP), category).level == inside
        assert roll_spiral(-limit * (1 - STEP), category).level == outside


def test_roll_spiral_not_permitted_in_category_a():
    check = roll_spiral(-1.0, "A")
    assert check.level == 4 and check.passed is False and "not permitted" in check.message


def test_no_roll_spiral_mode_passes_noted():
    check = run("mil-roll-spiral", analysis("spiral", [-0.01]))
    assert check.passed is True and check.level == 1 and "no coupled" in check.message
