"""Grid points of a sweep: each equals the same condition written out by hand (SPEC section 5).

The hand-written files are built here from a template with the point's values typed in, not
from the code's output; both go through the existing loader, engine and JSON report, and the
reports must agree apart from the name, line and path.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from stabcheck.engine import check_file
from stabcheck.envelope.grid import apply_point, grid_chunk, grid_points, point_name
from stabcheck.io.aircraft_file import load_text
from stabcheck.io.atmosphere import density
from stabcheck.io.envelope_paths import Context
from stabcheck.io.envelope_source import held_derivatives_warning
from stabcheck.io.envelope_spec import parse_sweep
from stabcheck.io.problems import Checker
from stabcheck.io.yaml12 import load
from stabcheck.report.json_report import json_report

# The Navion of aircraft/navion.yaml (Nelson 1998, examples 4.3 and 5.3), trim CL left to the loader.
HEAD = """stabcheck: 1
aircraft: North American Navion
units: imperial
reference: {S: 184.0, c: 5.7, b: 33.4}
mass: {W: 2750.0, A: 1048.0, B: 3000.0, C: 3530.0}
conditions:
"""
COEFFICIENTS = """    coefficients:
      CD: 0.05
      CLa: 4.44
      CDa: 0.33
      Cma: -0.683
      Cmadot: -4.36
      Cmq: -9.96
      CYb: -0.564
      Clb: -0.074
      Cnb: 0.0701
      Clp: -0.410
      Cnp: -0.0575
      Clr: 0.107
      Cnr: -0.125
"""
SWEPT = (
    HEAD
    + """  - name: cruise
    V: 176.0
    altitude: 0
    g: 32.2
"""
    + COEFFICIENTS
    + """    sweep:
      V: {from: 150, to: 200, steps: 3}
      altitude: [0, 5000]
      mass.W: [2400, 2750]
"""
)


def by_hand(name: str, V: float, altitude: float, W: float) -> str:
    """The grid point as a user would write it: the same condition with the values typed in."""
    return (
        HEAD
        + f"""  - name: {name}
    V: {V}
    altitude: {altitude}
    g: 32.2
    mass: {{W: {W}}}
"""
        + COEFFICIENTS
    )


def sweep_of(text: str):
    document = load(text)
    check = Checker(document)
    condition = document.data["conditions"][0]
    data = document.data
    spec = parse_sweep(
        check,
        condition["sweep"],
        ("conditions", 0, "sweep"),
        condition,
        Context(data["units"], data["mass"], data["reference"]),
    )
    assert check.problems == []
    return document.data, spec


def comparable(report: dict) -> dict:
    """The JSON report without what differs by construction: the file path, condition name and line."""
    report = json.loads(json.dumps(report))
    for f in report["files"]:
        f.pop("path")
        for condition in f["conditions"]:
            condition.pop("name")
            condition.pop("line")
    return report


def test_grid_order_is_the_written_order_with_the_first_axis_slowest():
    _, spec = sweep_of(SWEPT)
    names, values = grid_points(spec)
    assert names == ("V", "altitude", "mass.W")
    expected = [(V, h, W) for V in (150, 175, 200) for h in (0, 5000) for W in (2400, 2750)]
    np.testing.assert_array_equal(values, np.array(expected, float))
    np.testing.assert_array_equal(grid_chunk(spec, 5, 4), values[5:9])
    assert point_name("cruise", names, values[3]) == "cruise V=150 altitude=5000 mass.W=2750"


def test_every_grid_point_equals_the_condition_written_out_by_hand(tmp_path):
    data, spec = sweep_of(SWEPT)
    names, values = grid_points(spec)
    for i, row in enumerate(values):
        V, altitude, W = (float(v) for v in row)
        point = apply_point(data["conditions"][0], names, row)
        name = f"cruise V={V:g} altitude={altitude:g} mass.W={W:g}"
        assert point["name"] == name
        generated = tmp_path / f"point{i}.yaml"
        generated.write_text(json.dumps({**data, "conditions": [point]}))  # JSON is YAML
        hand = tmp_path / f"hand{i}.yaml"
        hand.write_text(by_hand(name, V, altitude, W))
        a, b = check_file(str(generated)), check_file(str(hand))
        assert a.error is None and b.error is None
        ca, cb = a.conditions[0], b.conditions[0]
        assert ca.analysis.condition.name == cb.analysis.condition.name == name
        for motion in ("longitudinal", "lateral"):
            np.testing.assert_array_equal(getattr(ca.analysis, motion).roots, getattr(cb.analysis, motion).roots)
        assert [(c.rule, c.passed) for c in ca.checks] == [(c.rule, c.passed) for c in cb.checks]
        assert comparable(json_report([a])) == comparable(json_report([b]))


def test_the_default_cl_is_recomputed_and_coefficients_redimensionalised_at_each_point():
    """CL = 2 W / (rho V^2 S) and Nv = rho V S b Cnb / 2 (Etkin & Reid Table 4.5) with each point's values."""
    data, spec = sweep_of(SWEPT)
    names, values = grid_points(spec)
    seen = set()
    for row in values[[0, -1]]:
        point = apply_point(data["conditions"][0], names, row)
        condition = load_text(json.dumps({**data, "conditions": [point]})).conditions[0]
        speed, weight = float(row[0]), float(row[2])
        lift = condition.CL
        assert lift == pytest.approx(2 * weight / (condition.rho * speed**2 * 184.0), rel=1e-12)
        assert condition.lateral["Nv"] == pytest.approx(condition.rho * speed * 184.0 * 33.4 * 0.0701 / 2, rel=1e-12)
        seen.add(round(condition.CL, 6))
    assert len(seen) == 2


def test_apply_point_replaces_the_other_form_and_leaves_its_input_alone():
    condition = {
        "name": "c",
        "V": 100,
        "altitude": 0,
        "mass": {"m": 80.0, "A": 1.0},
        "coefficients": {"CD": 0.05},
        "sweep": {},
        "uncertainty": {},
    }
    before = json.dumps(condition)
    point = apply_point(condition, ("rho", "mass.W", "coefficients.CLq"), np.array([0.002, 2500.0, 3.5]))
    assert point == {
        "name": "c rho=0.002 mass.W=2500 coefficients.CLq=3.5",
        "V": 100,
        "rho": 0.002,
        "mass": {"W": 2500.0, "A": 1.0},
        "coefficients": {"CD": 0.05, "CLq": 3.5},
    }
    assert json.dumps(condition) == before
    assert apply_point({"V": 1, "rho": 1}, ("altitude",), [10.0], base_name="x") == {
        "V": 1,
        "altitude": 10.0,
        "name": "x altitude=10",
    }


def test_dimensional_derivatives_held_as_written_get_one_warning():
    assert "held as written" in held_derivatives_warning({"derivatives": {}}, ("V", "mass.W"))
    assert "concise" in held_derivatives_warning({"concise": {}}, ("altitude",))
    assert held_derivatives_warning({"coefficients": {}}, ("V",)) is None
    assert held_derivatives_warning({"derivatives": {}}, ("mass.W",)) is None


def test_merge_keys_give_the_same_conditions_as_written_out():
    """A shared block written once (YAML merge keys) loads as if copied into each condition."""
    merged = (
        HEAD
        + "  - &cruise\n    name: cruise\n    V: 176.0\n    rho: 0.002378\n    g: 32.2\n"
        + COEFFICIENTS
        + "  - <<: *cruise\n    name: slow\n    V: 120.0\n"
    )
    written = (
        HEAD
        + "  - name: cruise\n    V: 176.0\n    rho: 0.002378\n    g: 32.2\n"
        + COEFFICIENTS
        + "  - name: slow\n    V: 120.0\n    rho: 0.002378\n    g: 32.2\n"
        + COEFFICIENTS
    )
    a, b = load_text(merged), load_text(written)
    assert [c.name for c in a.conditions] == ["cruise", "slow"]
    for ca, cb in zip(a.conditions, b.conditions, strict=True):
        assert (ca.V, ca.CL, ca.lateral, ca.longitudinal) == (cb.V, cb.CL, cb.lateral, cb.longitudinal)


def test_the_loader_accepts_sweep_and_uncertainty_and_builds_each_point(tmp_path):
    """Through aircraft.load_text: the nominal condition as before, the parsed envelope, and point_condition
    giving the FlightCondition of the point written out by hand (its numbers to a relative 1e-12)."""
    from stabcheck.envelope.points import point_condition

    aircraft = load_text(SWEPT + "    uncertainty:\n      samples: 100\n      coefficients.Cnb: {relative: 0.2}\n")
    nominal = aircraft.conditions[0]
    plain = load_text(SWEPT.split("    sweep:")[0]).conditions[0]
    assert (nominal.name, nominal.V, nominal.CL, nominal.lateral) == (plain.name, plain.V, plain.CL, plain.lateral)
    source = nominal.envelope
    assert source.envelope.sweep.size == 12 and source.envelope.uncertainty.samples == 100
    assert source.warning is None  # coefficients are re-dimensionalised, nothing is held
    names, values = grid_points(source.envelope.sweep)
    point = point_condition(nominal, names, values[7])
    hand = load_text(by_hand("cruise V=175 altitude=5000 mass.W=2750", 175.0, 5000.0, 2750.0)).conditions[0]
    assert (point.name, point.reference) == (hand.name, hand.reference)
    for field in ("V", "rho", "g", "CL", "longitudinal", "lateral"):
        assert getattr(point, field) == pytest.approx(getattr(hand, field), rel=1e-12), field
    for field in ("m", "A", "B", "C", "E"):
        assert getattr(point.mass, field) == pytest.approx(getattr(hand.mass, field), rel=1e-12), field


def test_the_loader_reports_envelope_errors_with_file_line_and_column():
    from stabcheck.io.aircraft_file import InputError

    with pytest.raises(InputError) as err:
        load_text(SWEPT + "      coefficients.Cnbb: [0.1]\n", "env.yaml")
    assert str(err.value).startswith("env.yaml:29:7: conditions[0].sweep.coefficients.Cnbb: unknown path")


def test_the_navion_envelope_example_loads_every_point():
    """aircraft/navion-envelope.yaml: 14 speeds x 3 altitudes x 2 weights, each point a valid condition whose
    level-flight CL = 2 W / (rho V^2 S) stays below 1.1 (slowest, highest, heaviest: 130 ft/s, 10 000 ft)."""
    from stabcheck.envelope.points import point_condition
    from stabcheck.io.aircraft_file import load_file
    from tests.conftest import ROOT

    condition = load_file(ROOT / "aircraft" / "navion-envelope.yaml").conditions[0]
    sweep = condition.envelope.envelope.sweep
    assert sweep.size == 84 and sweep.axes[0].values[:3] == (130.0, 140.0, 150.0)
    names, values = grid_points(sweep)
    points = [point_condition(condition, names, row) for row in values]
    assert points[-1].name == "envelope V=260 altitude=10000 mass.W=2750"
    lift = max(p.CL for p in points)
    assert lift == pytest.approx(2 * 2750 / (density(10000.0, "imperial") * 130.0**2 * 184.0), rel=1e-12)
    assert lift < 1.1
