"""mil-short-period-damping (Table IV, p. 13) and mil-short-period-frequency (Figures 1-3, pp. 14-16).

Expected limits are MIL-F-8785C's, typed here from the specification (the
Category C floors and n/alpha minimums as read off Figure 3); each is tested
just inside and just outside, relative step 1e-3.
"""

import math

import pytest

from tests.builders import V_LONGITUDINAL, G, analysis, inside_level, longitudinal, outside_level, pair, run

STEP = 1e-3
# Table IV: (min, max) of zeta_sp per Level; None = no maximum.
TABLE_IV = {
    "A": ((0.35, 1.30), (0.25, 2.00), (0.15, None)),
    "B": ((0.30, 2.00), (0.20, 2.00), (0.15, None)),
    "C": ((0.35, 1.30), (0.25, 2.00), (0.15, None)),
}
# Figures 1-3: (CAP min, CAP max) per Level [1/(g s^2)].
CAP = {
    "A": ((0.28, 3.6), (0.16, 10.0), (0.16, None)),
    "B": ((0.085, 3.6), (0.038, 10.0), (0.038, None)),
    "C": ((0.16, 3.6), (0.096, 10.0), (0.096, None)),
}


def damping(zeta, category):
    if zeta < 1:
        roots = pair(zeta, 2.0)
    else:
        roots = [-2.0 * (zeta - math.sqrt(zeta**2 - 1)), -2.0 * (zeta + math.sqrt(zeta**2 - 1))]
    return run("mil-short-period-damping", analysis("short_period", roots), category)


def damping_cells():
    for category, rows in TABLE_IV.items():
        lows = [low for low, _ in rows]
        highs = [high for _, high in rows]
        for k in (1, 2, 3):
            low, high = rows[k - 1]
            yield category, low * (1 + STEP), inside_level(lows, k)
            yield category, low * (1 - STEP), outside_level(lows, k, lambda a, b: a < b)
            if high is not None:
                yield category, high * (1 - STEP), inside_level(highs, k)
                yield category, high * (1 + STEP), outside_level(highs, k, lambda a, b: a > b)


@pytest.mark.parametrize("category, zeta, level", list(damping_cells()))
def test_table_iv_every_cell(category, zeta, level):
    check = damping(zeta, category)
    assert check.level == level
    assert check.passed is (level == 1)
    assert f"Cat. {category}" in check.message


def test_damping_message_shows_value_and_band():
    check = damping(0.387, "B")
    assert check.message == "ζsp 0.387: Level 1 (0.30 ≤ ζ ≤ 2.00, Cat. B)"


def frequency(omega, n_alpha, category, aircraft_class="I"):
    return run(
        "mil-short-period-frequency", analysis("short_period", pair(0.5, omega), n_alpha), category, aircraft_class
    )


def cap_cells():
    n_alpha = 30.0  # high enough that no floor or n/alpha minimum is the binding limit
    for category, rows in CAP.items():
        lows = [low for low, _ in rows]
        highs = [high for _, high in rows]
        for k in (1, 2, 3):
            low, high = rows[k - 1]
            yield category, math.sqrt(low * (1 + STEP) * n_alpha), n_alpha, inside_level(lows, k)
            yield category, math.sqrt(low * (1 - STEP) * n_alpha), n_alpha, outside_level(lows, k, lambda a, b: a < b)
            if high is not None:
                yield category, math.sqrt(high * (1 - STEP) * n_alpha), n_alpha, inside_level(highs, k)
                yield (
                    category,
                    math.sqrt(high * (1 + STEP) * n_alpha),
                    n_alpha,
                    outside_level(highs, k, lambda a, b: a > b),
                )


@pytest.mark.parametrize("category, omega, n_alpha, level", list(cap_cells()))
def test_cap_lines_every_category(category, omega, n_alpha, level):
    for aircraft_class in ("I", "II-L", "II-C", "III", "IV"):
        assert frequency(omega, n_alpha, category, aircraft_class).level == level


# (category, classes, n/alpha chosen so the CAP line lies below the floor, floor [rad/s], Level inside, outside)
FLOORS = [
    ("A", ("I", "II-L", "II-C", "III", "IV"), 2.0, 1.0, 1, 2),  # Figure 1, Level 1 floor
    ("A", ("I", "II-L", "II-C", "III", "IV"), 1.0, 0.6, 2, 3),  # Figure 1, Level 2 floor
    ("C", ("I", "II-C", "IV"), 3.0, 0.87, 1, 2),  # Figure 3 (read off the figure)
    ("C", ("I", "II-C", "IV"), 1.8, 0.6, 2, 4),
    ("C", ("I", "II-C", "IV"), 0.5, 0.6, 3, 4),  # "> 0.6 always" printed on Figure 3
    ("C", ("II-L", "III"), 2.5, 0.7, 1, 2),
    ("C", ("II-L", "III"), 1.2, 0.4, 2, 3),
]


@pytest.mark.parametrize("category, classes, n_alpha, floor, inside, outside", FLOORS)
def test_frequency_floors(category, classes, n_alpha, floor, inside, outside):
    for aircraft_class in classes:
        assert frequency(floor * (1 + STEP), n_alpha, category, aircraft_class).level == inside
        assert frequency(floor * (1 - STEP), n_alpha, category, aircraft_class).level == outside


# Figure 3 n/alpha minimums [g/rad]: (classes, minimum, omega inside every other limit, Level inside, outside)
N_ALPHA_MINIMUMS = [
    (("I", "II-C", "IV"), 2.7, 1.5, 1, 2),
    (("I", "II-C", "IV"), 1.7, 1.0, 2, 3),
    (("II-L", "III"), 2.0, 1.0, 1, 2),
    (("II-L", "III"), 1.0, 0.8, 2, 3),
]


@pytest.mark.parametrize("classes, minimum, omega, inside, outside", N_ALPHA_MINIMUMS)
def test_category_c_n_alpha_minimums(classes, minimum, omega, inside, outside):
    for aircraft_class in classes:
        assert frequency(omega, minimum * (1 + STEP), "C", aircraft_class).level == inside
        assert frequency(omega, minimum * (1 - STEP), "C", aircraft_class).level == outside


def test_category_b_has_no_floor():
    # n/alpha 0.5 g/rad: CAP 0.085 gives omega 0.206 rad/s, far below any Category A or C floor.
    assert frequency(0.21, 0.5, "B").level == 1


def test_frequency_message_and_limit():
    check = frequency(1.0, 10.0, "B", "III")
    assert check.message.startswith("ωsp 1 rad/s, n/α 10 g/rad, CAP 0.1: Level 1 (0.085 ≤ CAP ≤ 3.60")
    assert check.limit == pytest.approx(math.sqrt(0.085 * 10.0), rel=1e-12)  # the nearer bound, in rad/s
    assert check.unit == "rad/s"


def test_frequency_without_lift_slope_takes_n_alpha_from_zw():
    # No CLa: n/alpha = -Zw V / (m g) from the stability-axis Zw (SPEC section 8), here the realised Zw.
    roots = pair(0.5, 3.0)
    zw = longitudinal(short_period=roots)["Zw"]
    check = run("mil-short-period-frequency", analysis("short_period", roots, n_alpha=None))
    load = -zw * V_LONGITUDINAL / G  # m = 1
    assert dict(check.details) == {"n_alpha": pytest.approx(load, rel=1e-12), "n_alpha_source": "Zw"}
    assert check.message.endswith("from the stability-axis Zw (no CLa given)") and f"n/α {load:.3g}" in check.message
