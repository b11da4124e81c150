"""mil-roll-performance (MIL-F-8785C §3.3.4, Tables IXa, IXb, IXf): the time to the bank-angle change after an
aileron step against an independent simulation (scipy.integrate.solve_ivp and a bisection on the bank angle), the
limits and speed ranges against the tables (criteria/mil-f-8785c.md §3.5, §10.3, §10.4), the speeds' validation,
the not-evaluated cases and the configuration."""

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from stabcheck import config, engine
from stabcheck.io.aircraft_file import load_file
from stabcheck.physics.statespace import systems
from stabcheck.rules.mil import roll_performance

ROOT = Path(__file__).resolve().parent.parent
CONTROLS = ROOT / "tests" / "data" / "reference" / "controls"
NAVION = CONTROLS / "navion-nelson-controls.yaml"
REFERENCES = [NAVION, CONTROLS / "nt33a-approach-controls.yaml", CONTROLS / "etkin-747-cruise-controls.yaml"]
RULE = "mil-roll-performance"

# Table IXa (p. 27), transcribed from criteria/mil-f-8785c.md §3.5: (angle [deg], Levels 1, 2, 3 [s])
TABLE_IXA = {
    "A": {"I": (60, [1.3, 1.7, 2.6]), "II-L": (45, [1.4, 1.9, 2.8]), "II-C": (45, [1.4, 1.9, 2.8])},
    "B": {"I": (60, [1.7, 2.5, 3.4]), "II-L": (45, [1.9, 2.8, 3.8]), "II-C": (45, [1.9, 2.8, 3.8])},
    "C": {"I": (30, [1.3, 1.8, 2.6]), "II-L": (30, [1.8, 2.5, 3.6]), "II-C": (25, [1.0, 1.5, 2.0])},
}


def _config(tmp_path, text: str = f"rules:\n  {RULE}: true\n", profile: str = "mil-f-8785c"):
    path = tmp_path / "stabcheck.yaml"
    path.write_text(text)
    return config.load_config_file(path, profile=profile)


def _check(path, tmp_path, aircraft_class="I", category="A", text=None):
    cfg = _config(tmp_path) if text is None else _config(tmp_path, text)
    result = engine.check_file(str(path), config=cfg, aircraft_class=aircraft_class, category=category)
    assert result.error is None, result.error
    return {c.rule: c for c in result.conditions[0].checks}[RULE]


def independent_time(path, change_deg: float) -> float:
    """Integrate x' = A x + B delta (with the actuator's lag as delta' = (delta_c - delta) / tau and its delay as
    a time shift) by solve_ivp, then bisect |phi(t)| = change on the dense solution after a sweep for the first
    crossing. The step is the smaller |max| (rolls right and left differ only in size)."""
    condition = load_file(path).conditions[0]
    aileron = next(s for s in condition.controls if s.name == "aileron")
    system = systems(condition)["lateral"]
    A, b = system["A"], system["B"][:, list(system["inputs"]).index("aileron")]
    step = math.radians(min(abs(aileron.max[0]), abs(aileron.max[1])))
    lag, delay = aileron.lag or 0.0, aileron.delay or 0.0

    def rhs(_t, z):
        x, delta = z[:4], (z[4] if lag else step)
        dx = A @ x + b * delta
        return np.append(dx, (step - z[4]) / lag) if lag else dx

    z0 = np.zeros(5 if lag else 4)
    solution = solve_ivp(rhs, (0.0, 30.0), z0, method="DOP853", rtol=1e-12, atol=1e-14, dense_output=True)
    target = math.radians(change_deg)

    def phi(t):
        return abs(solution.sol(t)[3])

    grid = np.arange(0.0, 30.0, 0.001)
    first = int(np.argmax(np.abs(solution.sol(grid)[3]) >= target))
    assert first > 0
    lo, hi = grid[first - 1], grid[first]
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if phi(mid) < target else (lo, mid)
    return delay + 0.5 * (lo + hi)


def test_the_shipped_limits_are_table_ixa():
    options = config.defaults()["rules"][RULE]
    for category, row in TABLE_IXA.items():
        for aircraft_class, (angle, times) in row.items():
            assert options["bank-angle"][category][aircraft_class] == angle
            assert options["max-time"][category][aircraft_class] == times


@pytest.mark.parametrize("path", REFERENCES, ids=lambda p: p.stem)
@pytest.mark.parametrize(("aircraft_class", "category"), [("I", "A"), ("II-L", "B"), ("II-C", "C")])
def test_the_time_against_an_independent_simulation(path, aircraft_class, category, tmp_path):
    check = _check(path, tmp_path, aircraft_class, category)
    angle, times = TABLE_IXA[category][aircraft_class]
    expected = independent_time(path, angle)
    assert check.value == pytest.approx(expected, abs=1e-6)
    level = next((k for k, t in enumerate(times, 1) if expected <= t), 4)
    assert check.level == level
    assert check.margin == pytest.approx(times[0] - expected, abs=1e-6)
    assert check.passed is (level == 1)
    assert check.unit == "s" and check.margin_unit == "s"


def test_the_actuator_lag_and_delay_slow_the_roll(tmp_path):
    text = NAVION.read_text().replace("aileron: {Cld: -0.134, max: 15}", "aileron: {Cld: -0.134, max: [-20, 12]}")
    plain = tmp_path / "navion-12.yaml"
    plain.write_text(text)
    lagged = tmp_path / "navion-actuator.yaml"
    lagged.write_text(text.replace("max: [-20, 12]}", "max: [-20, 12], actuator: {lag: 0.1, delay: 0.05}}"))
    fast, slow = _check(plain, tmp_path, "I", "C"), _check(lagged, tmp_path, "I", "C")
    assert fast.value == pytest.approx(independent_time(plain, 30), abs=1e-6)
    assert slow.value == pytest.approx(independent_time(lagged, 30), abs=1e-6)
    assert slow.value > fast.value + 0.05
    assert "12°" in slow.message


@pytest.mark.parametrize(
    ("old", "new", "reason"),
    [
        ("      aileron: {Cld: -0.134, max: 15}\n", "", "no control surface named 'aileron'"),
        ("aileron: {Cld: -0.134, max: 15}", "aileron: {Cld: -0.134}", "no max deflection"),
    ],
)
def test_not_evaluated_without_the_aileron_or_its_max(old, new, reason, tmp_path):
    path = tmp_path / "navion.yaml"
    text = NAVION.read_text()
    assert old in text
    path.write_text(text.replace(old, new))
    check = _check(path, tmp_path)
    assert check.passed is None and check.value is None and check.margin is None
    assert reason in check.message


# Table IXb (p. 28) and IXf (p. 30), transcribed from criteria/mil-f-8785c.md §10.3-§10.4:
# Category -> speed range -> (angle [deg], Levels 1, 2, 3 [s])
TABLE_IXB = {
    "A": {
        "VL": (30, [1.1, 1.6, 2.6]),
        "L": (30, [1.1, 1.5, 2.0]),
        "M": (90, [1.3, 1.7, 2.6]),
        "H": (50, [1.1, 1.3, 2.6]),
    },
    "B": {
        "VL": (90, [2.0, 2.8, 3.7]),
        "L": (90, [1.7, 2.5, 3.4]),
        "M": (90, [1.7, 2.5, 3.4]),
        "H": (90, [1.7, 2.5, 3.4]),
    },
    "C": {
        "VL": (30, [1.1, 1.3, 2.0]),
        "L": (30, [1.1, 1.3, 2.0]),
        "M": (30, [1.1, 1.3, 2.0]),
        "H": (30, [1.1, 1.3, 2.0]),
    },
}
TABLE_IXF = {
    "A": {"L": (30, [1.8, 2.4, 3.0]), "M": (30, [1.5, 2.0, 3.0]), "H": (30, [2.0, 2.5, 3.0])},
    "B": {"L": (30, [2.3, 3.9, 5.0]), "M": (30, [2.0, 3.3, 5.0]), "H": (30, [2.3, 3.9, 5.0])},
    "C": {"L": (30, [2.5, 4.0, 6.0]), "M": (30, [2.5, 4.0, 6.0]), "H": (30, [2.5, 4.0, 6.0])},
}
KNOT_FT_S = 1852.0 / 3600.0 / 0.3048  # one knot [ft/s]
SPEEDS = {"Vmin": 100.0, "Vo_min": 110.0, "Vo_max": 300.0, "Vmax": 350.0}  # [ft/s], an imperial file's


def _with_speeds(tmp_path, speeds: dict, name: str = "navion-speeds.yaml"):
    """The Navion reference file (V = 176 ft/s) with the aircraft speeds ``speeds``."""
    lines = "".join(f"{k}: {v!r}\n" for k, v in speeds.items())
    path = tmp_path / name
    path.write_text(NAVION.read_text().replace("units: imperial\n", "units: imperial\n" + lines))
    return path


def expected_range(aircraft_class: str, speed: float, s: dict, level: int) -> str | None:
    """The speed range of speed, written out from the criteria text (p. 27 Class IV, p. 30 Class III): Level 1 within
    Vo_min..Vo_max, Levels 2 and 3 with Vmin, Vmax in their place."""
    low, high = (s["Vo_min"], s["Vo_max"]) if level == 1 else (s["Vmin"], s["Vmax"])
    if not low <= speed <= high:
        return None
    if aircraft_class == "IV":
        if speed < s["Vmin"] + 20 * KNOT_FT_S:
            return "VL"
        if speed < 1.4 * s["Vmin"]:
            return "L"
        if 1.4 * low <= speed < 0.7 * s["Vmax"]:
            return "M"
        return "H" if speed >= 0.7 * s["Vmax"] else None
    if speed < 1.8 * s["Vmin"]:
        return "L"
    return "M" if speed < 0.7 * s["Vmax"] else "H"


def test_the_shipped_limits_are_tables_ixb_and_ixf():
    options = config.defaults()["rules"][RULE]
    for category, row in TABLE_IXB.items():
        for name, (angle, times) in row.items():
            assert options["class-iv-bank-angle"][category][name] == angle
            assert options["class-iv-max-time"][category][name] == times
    for category, row in TABLE_IXF.items():
        for name, (angle, times) in row.items():
            assert options["class-iii-bank-angle"] == angle
            assert options["class-iii-max-time"][category][name] == times
    assert options["class-iv-speed-ranges"] == {"low-offset-kt": 20.0, "medium-factor": 1.4, "high-factor": 0.7}
    assert options["class-iii-speed-ranges"] == {"medium-factor": 1.8, "high-factor": 0.7}


@pytest.mark.parametrize("aircraft_class", ["III", "IV"])
def test_the_speed_ranges_and_their_boundaries(aircraft_class):
    """Every boundary of p. 27 and p. 30, just below, at and just above, at Levels 1 and 2 (Vo_min > Vmin and
    Vo_max < Vmax, so the two Levels' ranges differ), against the criteria text written out by hand."""
    s = SPEEDS
    offset = s["Vmin"] + 20 * KNOT_FT_S
    edges = [s["Vmin"], s["Vo_min"], offset, 1.4 * s["Vmin"], 1.4 * s["Vo_min"], 1.8 * s["Vmin"]]
    edges += [0.7 * s["Vmax"], s["Vo_max"], s["Vmax"]]
    seen = set()
    for edge in edges:
        for V in (edge * (1 - 1e-9), edge, edge * (1 + 1e-9)):
            for level in (1, 2, 3):
                got = roll_performance.speed_range(aircraft_class, V, s, level, "imperial", RANGE_OPTIONS)
                assert got == expected_range(aircraft_class, V, s, level), (V, level)
                seen.add((got, level))
    names = ("VL", "L", "M", "H") if aircraft_class == "IV" else ("L", "M", "H")
    assert {(n, k) for n in names for k in (1, 2)} <= seen and (None, 1) in seen and (None, 2) in seen
    if aircraft_class == "IV":  # 1.4 Vmin <= V < 1.4 Vo_min: M at Level 2, in no range at Level 1 (as transcribed)
        V = 1.4 * s["Vmin"] + 1.0
        assert roll_performance.speed_range("IV", V, s, 1, "imperial", RANGE_OPTIONS) is None
        assert roll_performance.speed_range("IV", V, s, 2, "imperial", RANGE_OPTIONS) == "M"


RANGE_OPTIONS = config.defaults()["rules"][RULE]
# Speeds (Vmin = Vo_min, Vo_max = Vmax [ft/s]) that put the Navion's V = 176 ft/s in each range: by hand from
# the boundaries (20 kt = 33.76 ft/s).
PLACED = {
    "IV": {"VL": (150.0, 400.0), "L": (130.0, 400.0), "M": (100.0, 400.0), "H": (100.0, 240.0)},
    "III": {"L": (100.0, 400.0), "M": (90.0, 400.0), "H": (90.0, 240.0)},
}


@pytest.mark.parametrize("category", ["A", "B", "C"])
@pytest.mark.parametrize(
    ("aircraft_class", "name"),
    [("IV", "VL"), ("IV", "L"), ("IV", "M"), ("IV", "H"), ("III", "L"), ("III", "M"), ("III", "H")],
)
def test_classes_iii_and_iv_against_the_tables_and_an_independent_simulation(aircraft_class, name, category, tmp_path):
    low, high = PLACED[aircraft_class][name]
    speeds = {"Vmin": low, "Vo_min": low, "Vo_max": high, "Vmax": high}
    assert expected_range(aircraft_class, 176.0, speeds, 1) == name
    path = _with_speeds(tmp_path, speeds)
    check = _check(path, tmp_path, aircraft_class, category)
    angle, times = (TABLE_IXB if aircraft_class == "IV" else TABLE_IXF)[category][name]
    expected = independent_time(path, angle)
    level = next((k for k, t in enumerate(times, 1) if expected <= t), 4)
    assert check.value == pytest.approx(expected, abs=1e-6)
    assert check.level == level and check.passed is (level == 1)
    assert check.limit == times[min(level, 3) - 1]
    assert check.margin == pytest.approx(times[0] - expected, abs=1e-6)
    assert f"{angle}° in" in check.message and f"speed range {name}" in check.message


def test_a_speed_outside_the_required_levels_ranges(tmp_path):
    """V = 176 ft/s above Vo_max = 170 (below Vmax = 240): no Level 1 range, not evaluated with the reason; with
    Level 2 required it is judged in range H (50° in Category A) at Level 2."""
    speeds = {"Vmin": 100.0, "Vo_min": 110.0, "Vo_max": 170.0, "Vmax": 240.0}
    path = _with_speeds(tmp_path, speeds)
    check = _check(path, tmp_path, "IV", "A")
    assert check.passed is None and check.margin is None
    assert "V = 176 is in no speed range of Table IXb at Level 1 (from Vo_min 110 to Vo_max 170)" in check.message
    cfg = config.load_config_file(_config(tmp_path).path, profile="mil-f-8785c", required_level=2)
    result = engine.check_file(str(path), config=cfg, aircraft_class="IV", category="A")
    check = {c.rule: c for c in result.conditions[0].checks}[RULE]
    expected = independent_time(path, 50)
    assert check.value == pytest.approx(expected, abs=1e-6)
    assert check.margin == pytest.approx(1.3 - expected, abs=1e-6)
    assert check.level == next((k for k, t in enumerate([1.1, 1.3, 2.6], 1) if expected <= t), 4)


@pytest.mark.parametrize("aircraft_class", ["III", "IV"])
def test_classes_iii_and_iv_without_the_speeds_are_not_evaluated_with_the_reason(aircraft_class, tmp_path):
    table = "IXb" if aircraft_class == "IV" else "IXf"
    check = _check(NAVION, tmp_path, aircraft_class, "A")
    assert check.passed is None and f"Table {table}" in check.message
    assert "the file gives no Vmin, Vo_min, Vo_max, Vmax" in check.message
    partial = _with_speeds(tmp_path, {"Vmin": 100.0, "Vmax": 300.0})
    check = _check(partial, tmp_path, aircraft_class, "A")
    assert check.passed is None and check.message.endswith("the file gives no Vo_min, Vo_max")


@pytest.mark.parametrize(
    ("speeds", "key", "problem"),
    [
        ({"Vmin": -1.0}, "Vmin", "expected a positive number"),
        ({"Vmin": 100.0, "Vo_min": 90.0}, "Vo_min", "expected Vo_min ≥ Vmin (100), found 90"),
        ({"Vo_max": 300.0, "Vmax": 250.0}, "Vmax", "expected Vmax ≥ Vo_max (300), found 250"),
        ({"Vo_min": 300.0, "Vo_max": 300.0}, "Vo_max", "expected Vo_max > Vo_min (300), found 300"),
        ({"Vmin": 100.0, "Vmax": 50.0}, "Vmax", "expected Vmax > Vmin (100), found 50"),
        ({"Vmin": "fast"}, "Vmin", "expected a number"),
    ],
)
def test_the_speeds_are_validated_with_file_line_and_key(speeds, key, problem, tmp_path):
    from stabcheck.io.aircraft_file import InputError

    path = _with_speeds(tmp_path, speeds)
    with pytest.raises(InputError) as caught:
        load_file(path)
    line = next(i for i, text in enumerate(path.read_text().splitlines(), 1) if text.startswith(f"{key}:"))
    found = [p for p in caught.value.problems if p.path == (key,)]
    assert found and problem in found[0].message, caught.value.problems
    assert found[0].line == line and found[0].column is not None
    assert f"{path}:{line}:" in str(caught.value)


def test_a_file_without_controls_does_not_get_the_rule(tmp_path):
    """No control surface at all: the rule is omitted (rules.base.Rule.needs_controls); tests/test_control_rules.py
    holds the whole reports against the profile without it."""
    result = engine.check_file(
        str(ROOT / "aircraft" / "navion.yaml"), config=_config(tmp_path), aircraft_class="I", category="B"
    )
    assert result.error is None and result.conditions[0].checks
    assert RULE not in {c.rule for c in result.conditions[0].checks}


def test_the_rule_is_in_the_profile_and_configurable(tmp_path):
    assert RULE in config.defaults()["profiles"]["mil-f-8785c"]
    text = f"rules:\n  {RULE}:\n    enabled: true\n    max-time:\n      A:\n        I: [0.5, 0.6, 0.7]\n"
    check = _check(NAVION, tmp_path, "I", "A", text=text)
    assert check.level == 4 and check.passed is False
    assert check.margin == pytest.approx(0.5 - independent_time(NAVION, 60), abs=1e-6)


# --- cs-23-rate-of-roll: 14 CFR 23.157 (criteria/certification.md) ---
CS23 = "cs-23-rate-of-roll"
NT33A = CONTROLS / "nt33a-approach-controls.yaml"


def _rate_of_roll(path, tmp_path, extra: str = ""):
    cfg = _config(tmp_path, f"rules:\n  {CS23}:\n    enabled: true\n{extra}", profile="cs-23")
    result = engine.check_file(str(path), config=cfg)
    assert result.error is None, result.error
    return {c.rule: c for c in result.conditions[0].checks}[CS23]


def weight_lb(path) -> float:
    """m g [lbf] of an imperial file's condition, by hand."""
    condition = load_file(path).conditions[0]
    assert load_file(path).units == "imperial"
    return condition.mass.m * condition.g


def test_23_157_by_weight_against_the_regulation_text(tmp_path):
    """Navion, W = 2 750 lb <= 6 000 lb: approach 4 s, takeoff 5 s. NT-33A, W = 11 800 lb: approach
    (11 800 + 2 800) / 2 200 = 6.636 s, takeoff (11 800 + 500) / 1 300 = 9.46 s (under the 7 s and 10 s caps).
    The time is the independent simulation's to 60° (30° to 30° through 60°)."""
    navion, nt33a = _rate_of_roll(NAVION, tmp_path), _rate_of_roll(NT33A, tmp_path)
    assert weight_lb(NAVION) == pytest.approx(2750.0, rel=1e-3)
    assert navion.limit == 4.0 and navion.passed is True
    assert navion.value == pytest.approx(independent_time(NAVION, 60), abs=1e-6)
    assert navion.margin == pytest.approx(4.0 - independent_time(NAVION, 60), abs=1e-6)
    W = weight_lb(NT33A)
    assert nt33a.limit == pytest.approx((W + 2800) / 2200, rel=1e-12)
    assert nt33a.value == pytest.approx(independent_time(NT33A, 60), abs=1e-6)
    takeoff = _rate_of_roll(NT33A, tmp_path, "    takeoff: true\n")
    assert takeoff.limit == pytest.approx((W + 500) / 1300, rel=1e-12) and "23.157(a)" in takeoff.message
    assert _rate_of_roll(NAVION, tmp_path, "    takeoff: true\n").limit == 5.0


def test_23_157_caps_the_time_of_a_heavy_airplane(tmp_path):
    """The 747 (W = 636 600 lb): (W + 2 800)/2 200 is far above 7 s, so 7 s; its 60° takes longer: fails."""
    check = _rate_of_roll(CONTROLS / "etkin-747-cruise-controls.yaml", tmp_path)
    assert check.limit == 7.0
    expected = independent_time(CONTROLS / "etkin-747-cruise-controls.yaml", 60)
    assert check.value == pytest.approx(expected, abs=1e-6)
    assert check.passed is bool(expected <= 7.0) and check.margin == pytest.approx(7.0 - expected, abs=1e-6)
    assert _rate_of_roll(CONTROLS / "etkin-747-cruise-controls.yaml", tmp_path, "    takeoff: true\n").limit == 10.0


def test_23_157_is_in_the_cs_23_profile_and_not_evaluated_without_the_aileron(tmp_path):
    assert CS23 in config.defaults()["profiles"]["cs-23"]
    path = tmp_path / "navion-no-aileron.yaml"
    path.write_text(NAVION.read_text().replace("      aileron: {Cld: -0.134, max: 15}\n", ""))
    check = _rate_of_roll(path, tmp_path)
    assert check.passed is None and check.margin is None and "no control surface named 'aileron'" in check.message
    result = engine.check_file(str(ROOT / "aircraft" / "navion.yaml"), config=config.default_config("cs-23"))
    assert CS23 not in {c.rule for c in result.conditions[0].checks}  # no control surface at all: omitted
