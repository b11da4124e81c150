"""The ``controls`` block (SPEC section 10): surfaces in every derivative form, layered, validated, from AVL.

Expected values: the published control derivatives of tests/data/reference/controls/ (README there: sources,
confidence and the sign convention of Etkin & Reid 1996 section 4.4), dimensionalised here from SPEC section 10's
formulas (Q = rho V^2 / 2: Xd = -Q S CDd, Zd = -Q S CLd, Md = Q S c Cmd, Yd = Q S CYd, Ld = Q S b Cld,
Nd = Q S b Cnd; concise times m, A, B, C, primed L = A L' - E N', N = C N' - E L'), never by the loader's code.
"""

from __future__ import annotations

import copy
import json
import math

import pytest
import yaml

from stabcheck.io.aircraft_file import InputError, load_file, load_mapping, load_text
from stabcheck.io.yaml12 import load
from tests.conftest import DATA, ROOT
from tests.test_avl_st import navion_st

CONTROLS = DATA / "reference" / "controls"
B747 = CONTROLS / "etkin-747-cruise-controls.yaml"
NAVION = CONTROLS / "navion-nelson-controls.yaml"
NT33A = CONTROLS / "nt33a-approach-controls.yaml"
RTOL = 1e-12


def surfaces(condition) -> dict:
    """{name: {dimensional key: value}} of a FlightCondition's controls, both motions together."""
    return {s.name: {**(s.longitudinal or {}), **(s.lateral or {})} for s in condition.controls}


def data_of(path) -> dict:
    return load(path.read_text()).data


def test_dimensional_surfaces_are_taken_as_written():
    condition = load_file(B747).conditions[0]
    assert surfaces(condition) == {
        "elevator": {"Xd": -16.53, "Zd": -1.5794e6, "Md": -5.2040e7},
        "aileron": {"Yd": 0.0, "Ld": -3.5323e6, "Nd": -5.0945e4},
        "rudder": {"Yd": 4.9616e5, "Ld": 1.8013e6, "Nd": -3.2457e7},
    }
    elevator, aileron, rudder = condition.controls
    assert elevator.lateral is None and aileron.longitudinal is None and rudder.longitudinal is None
    assert elevator.max == (-25.0, 15.0) and aileron.max == (-20.0, 20.0) and rudder.max == (-25.0, 25.0)
    assert elevator.rate is elevator.lag is elevator.delay is None


def test_747_published_coefficients_give_the_file_s_dimensional_numbers():
    """Etkin & Reid's coefficients (quoted in the file's comment) dimensionalised with its Q, S, c, b: the file's
    numbers to their printed 4 to 5 digits."""
    Q, S, c, b = 0.5 * 0.3045 * 235.9**2, 511.0, 8.324, 59.64
    found = surfaces(load_file(B747).conditions[0])
    expected = {
        "elevator": {"Zd": Q * S * -0.3648, "Md": Q * S * c * -1.444},
        "aileron": {"Ld": Q * S * b * -1.368e-2, "Nd": Q * S * b * -1.973e-4},
        "rudder": {"Yd": Q * S * 0.1146, "Ld": Q * S * b * 6.976e-3, "Nd": Q * S * b * -0.1257},
    }
    for name, values in expected.items():
        for key, value in values.items():
            assert found[name][key] == pytest.approx(value, rel=2e-3), (name, key)


def test_coefficients_are_dimensionalised_with_half_rho_v_squared():
    condition = load_file(NAVION).conditions[0]
    Q, S, c, b = 0.5 * 0.002378 * 176.0**2, 184.0, 5.7, 33.4
    found = surfaces(condition)
    expected = {
        "elevator": {"Xd": 0.0, "Zd": -Q * S * 0.355, "Md": Q * S * c * -0.923},
        "aileron": {"Yd": 0.0, "Ld": Q * S * b * -0.134, "Nd": 0.0},
        "rudder": {"Yd": Q * S * 0.157, "Ld": 0.0, "Nd": Q * S * b * -0.072},
    }
    assert found.keys() == expected.keys()
    for name, values in expected.items():
        assert found[name].keys() == values.keys()
        for key, value in values.items():
            assert found[name][key] == pytest.approx(value, rel=RTOL, abs=0.0), (name, key)
    assert math.copysign(1.0, found["elevator"]["Xd"]) == 1.0  # a key not given is 0.0, not -0.0


def test_concise_primed_surfaces_are_unprimed_with_the_inertias():
    """NT-33A (CR-2144 section II): X, Z times m = W/g, M times B; L, N from the primed L', N' with A, C, E."""
    condition = load_file(NT33A).conditions[0]
    m, A, B, C, E = 11800.0 / 32.174, 12700.0, 20700.0, 32001.0, 480.0
    found = surfaces(condition)
    assert found["elevator"] == pytest.approx({"Xd": m * 0.516, "Zd": m * -13.4, "Md": B * -4.19}, rel=RTOL)
    for name, (Y, L, N) in {"aileron": (0.0, -6.01, -0.0286), "rudder": (6.726, -0.0125, -1.24)}.items():
        assert found[name] == pytest.approx({"Yd": m * Y, "Ld": A * L - E * N, "Nd": C * N - E * L}, rel=RTOL)
    assert condition.axes == "body"  # kept in the file's axes, like the other derivatives


def test_unprimed_concise_surfaces_times_A_and_C():
    data = data_of(NT33A)
    data["conditions"][0]["concise"]["primed"] = False
    found = surfaces(load_mapping(data).conditions[0])
    assert found["rudder"] == pytest.approx(
        {"Yd": 11800.0 / 32.174 * 6.726, "Ld": 12700 * -0.0125, "Nd": 32001 * -1.24}
    )


def test_a_surface_acts_on_the_motions_whose_keys_it_gives():
    data = data_of(B747)
    data["conditions"][0]["controls"] = {"spoiler": {"Zd": 1.0e5, "Ld": -2.0e6}}
    (spoiler,) = load_mapping(data).conditions[0].controls
    assert spoiler.longitudinal == {"Xd": 0.0, "Zd": 1.0e5, "Md": 0.0}
    assert spoiler.lateral == {"Yd": 0.0, "Ld": -2.0e6, "Nd": 0.0}


def test_a_surface_on_a_motion_the_condition_does_not_give_has_no_part_there():
    data = data_of(B747)
    derivatives = data["conditions"][0]["derivatives"]
    for key in ("Yv", "Lv", "Lp", "Lr", "Nv", "Np", "Nr"):
        del derivatives[key]
    controls = load_mapping(data).conditions[0].controls
    assert [(s.name, s.longitudinal is None, s.lateral is None) for s in controls] == [
        ("elevator", False, True),
        ("aileron", True, True),
        ("rudder", True, True),
    ]


def test_top_level_controls_are_merged_into_each_condition_key_by_key():
    data = data_of(B747)
    condition = data["conditions"][0]
    data["controls"] = {"elevator": {"Zd": -1.0, "Md": -2.0, "max": 30}, "flap": {"Zd": -3.0}}
    condition["controls"] = {"elevator": {"Md": -5.0}}
    second = copy.deepcopy(condition)
    second["name"] = "no own controls"
    del second["controls"]
    data["conditions"].append(second)
    first, other = load_mapping(data).conditions
    assert surfaces(first) == {
        "elevator": {"Xd": 0.0, "Zd": -1.0, "Md": -5.0},
        "flap": {"Xd": 0.0, "Zd": -3.0, "Md": 0.0},
    }
    assert first.controls[0].max == (-30.0, 30.0)
    assert surfaces(other) == {
        "elevator": {"Xd": 0.0, "Zd": -1.0, "Md": -2.0},
        "flap": {"Xd": 0.0, "Zd": -3.0, "Md": 0.0},
    }


def test_limits_and_actuator():
    data = data_of(NAVION)
    data["conditions"][0]["controls"]["aileron"].update(rate=60, actuator={"lag": 0.05, "delay": 0.02})
    aileron = load_mapping(data).conditions[0].controls[1]
    assert (aileron.max, aileron.rate, aileron.lag, aileron.delay) == ((-15.0, 15.0), 60.0, 0.05, 0.02)


def test_a_file_without_controls_has_none():
    condition = load_file(DATA / "reference" / "etkin-747-cruise.yaml").conditions[0]
    assert condition.controls == ()


# --- validation: FILE:LINE:COL, key path, what was expected; exit 2 ------------------------------------------------
BASE = B747.read_text()
ELEVATOR = "      elevator: {Xd: -16.53, Zd: -1.5794e6, Md: -5.2040e7, max: [-25, 15]}"
ELEVATOR_LINE = BASE[: BASE.index(ELEVATOR)].count("\n") + 1
E = "conditions[0].controls.elevator"
BAD = {
    "unknown key": ("      elevator: {Xd: -16.53, Zdd: -1.5794e6}", f"{E}.Zdd: unknown key (did you mean Zd?)"),
    "wrong form": (
        "      elevator: {Xd: -16.53, Cmd: -1.4}",
        f"{E}.Cmd: Cmd is a coefficients key, but this condition's derivative block is derivatives",
    ),
    "nan": ("      elevator: {Xd: .nan}", f"{E}.Xd: expected a finite number, found nan"),
    "infinity": ("      elevator: {Md: -.inf}", f"{E}.Md: expected a finite number"),
    "text": ("      elevator: {Md: -5e7 N m}", f"{E}.Md: expected a number, found '-5e7 N m'"),
    "max reversed": ("      elevator: {Md: -5e7, max: [15, -25]}", f"{E}.max: expected [negative, positive]"),
    "max zero": ("      elevator: {Md: -5e7, max: 0}", f"{E}.max: expected a positive number, found 0"),
    "max too large": ("      elevator: {Md: -5e7, max: 120}", f"{E}.max: expected a deflection limit from 0 to 90"),
    "max three": (
        "      elevator: {Md: -5e7, max: [-1, 0, 1]}",
        f"{E}.max: expected one number or [negative, positive]",
    ),
    "rate negative": ("      elevator: {Md: -5e7, rate: -10}", f"{E}.rate: expected a positive number"),
    "actuator key": (
        "      elevator: {Md: -5e7, actuator: {lagg: 0.1}}",
        f"{E}.actuator.lagg: unknown key (did you mean lag?)",
    ),
    "negative delay": (
        "      elevator: {Md: -5e7, actuator: {delay: -0.1}}",
        f"{E}.actuator.delay: expected a time of 0 s or more",
    ),
    "no derivative": ("      elevator: {max: 20}", f"{E}: expected at least one derivative of the surface"),
    "not a mapping": ("      elevator: -5e7", f"{E}: expected a mapping of the surface's derivatives"),
    "empty surface": ("      elevator: {}", f"{E}: expected a mapping of the surface's derivatives"),
}


@pytest.mark.parametrize("replacement, fragment", BAD.values(), ids=BAD.keys())
def test_bad_surface_exits_2_with_file_line_and_key(run_cli, tmp_path, replacement, fragment):
    path = tmp_path / "747.yaml"
    path.write_text(BASE.replace(ELEVATOR, replacement))
    result = run_cli(path)
    assert result.exit_code == 2, result.stdout + result.stderr
    assert f"{path}:{ELEVATOR_LINE}:" in result.stderr and fragment in result.stderr, result.stderr
    assert "Traceback" not in result.stderr


def test_controls_not_a_mapping():
    with pytest.raises(InputError) as caught:
        load_text(
            BASE.replace("    controls:\n" + ELEVATOR, "    controls: [elevator]\n    ctl:\n" + ELEVATOR), "f.yaml"
        )
    assert "conditions[0].controls: expected a mapping of control surfaces" in str(caught.value)


def test_a_bad_top_level_surface_is_reported_once_for_many_conditions():
    data = data_of(B747)
    data["controls"] = {"elevator": {"Mdd": 1.0}}
    data["conditions"].append({**copy.deepcopy(data["conditions"][0]), "name": "second"})
    with pytest.raises(InputError) as caught:
        load_mapping(data)
    messages = [p.message for p in caught.value.problems]
    assert len([m for m in messages if "did you mean Md?" in m]) == 1, messages
    assert caught.value.problems[0].path == ("controls", "elevator", "Mdd")


def test_coefficients_form_refuses_dimensional_keys():
    data = data_of(NAVION)
    data["conditions"][0]["controls"]["rudder"] = {"Nd": -1.0}
    with pytest.raises(InputError) as caught:
        load_mapping(data)
    assert "Nd is a derivatives key, but this condition's derivative block is coefficients" in str(caught.value)


# --- plausibility (SPEC sections 2 and 10) ---------------------------------------------------------------------------
def test_elevator_and_rudder_of_the_wrong_sign_warn_at_their_keys():
    text = NAVION.read_text()
    text = text.replace("elevator: {CLd: 0.355, Cmd: -0.923", "elevator: {CLd: 0.355, Cmd: 0.923")
    text = text.replace("rudder: {CYd: 0.157, Cnd: -0.072", "rudder: {CYd: 0.157, Cnd: 0.072")
    condition = load_text(text, "navion.yaml").conditions[0]
    found = {w.path[-1]: w for w in condition.warnings}
    assert set(found) == {"Cmd", "Cnd"}, [str(w) for w in condition.warnings]
    assert "Cmδe > 0" in found["Cmd"].message and "Cnδr > 0" in found["Cnd"].message
    lines = text.splitlines()
    assert "elevator:" in lines[found["Cmd"].line - 1] and "rudder:" in lines[found["Cnd"].line - 1]


def test_published_cases_give_no_control_warning():
    for path in (B747, NAVION, NT33A):
        assert not [w for w in load_file(path).conditions[0].warnings if "δ" in w.message], path


# --- AVL (SPEC sections 8 and 10) --------------------------------------------------------------------------------
# Control columns laid out as AVL 3.36 writes them (test_avl_st.REAL_LAYOUT), per degree: Nelson's Navion
# CLde 0.355, Cmde -0.923, Clda -0.134, CYdr 0.157, Cndr -0.072 per radian, divided by 57.2958 and rounded.
AVL_COLUMNS = """
                  elevator     d01     aileron      d02     rudder       d03
                  ----------------    ----------------    ----------------
 z' force CL |   CLd01 =   0.006196   CLd02 =   0.000000   CLd03 =   0.000000
 y  force CY |   CYd01 =   0.000000   CYd02 =   0.000000   CYd03 =   0.002740
 x' mom.  Cl'|   Cld01 =   0.000000   Cld02 =  -0.002339   Cld03 =   0.000000
 y  mom.  Cm |   Cmd01 =  -0.016109   Cmd02 =   0.000000   Cmd03 =   0.000000
 z' mom.  Cn'|   Cnd01 =   0.000000   Cnd02 =   0.000000   Cnd03 =  -0.001257
 Trefftz drag| CDffd01 =   0.000050 CDffd02 =   0.000000 CDffd03 =   0.000000
 span eff.   |    ed01 =   0.000000    ed02 =   0.000000    ed03 =   0.000000

"""
AVL_PER_DEGREE = {
    "elevator": {"CLd": 0.006196, "Cmd": -0.016109, "CDd": 0.000050},
    "aileron": {"Cld": -0.002339},
    "rudder": {"CYd": 0.002740, "Cnd": -0.001257},
}


def avl_aircraft(tmp_path, controls: str = ""):
    st = navion_st().replace("\n Neutral point", AVL_COLUMNS + " Neutral point")
    (tmp_path / "navion.st").write_text(st)
    text = f"""stabcheck: 1
aircraft: Navion from AVL
units: imperial
mass:
  W: 2750.0
  A: 1048.0
  B: 3000.0
  C: 3530.0
conditions:
  - name: sea level 176 ft/s
    V: 176.0
    rho: 0.002378
    g: 32.2
    avl: navion.st
    coefficients:
      Cmadot: -4.36
{controls}"""
    path = tmp_path / "navion-avl.yaml"
    path.write_text(text)
    return load_file(path).conditions[0]


def test_avl_control_derivatives_become_surfaces_per_radian(tmp_path):
    condition = avl_aircraft(tmp_path)
    Q, S, c, b = 0.5 * 0.002378 * 176.0**2, 184.0, 5.7, 33.4
    per_rad = {name: {k: v * 180 / math.pi for k, v in keys.items()} for name, keys in AVL_PER_DEGREE.items()}
    for name, keys in per_rad.items():  # against the published per-radian numbers, to the 4 digits written
        published = {"elevator": (0.355, -0.923), "aileron": (-0.134,), "rudder": (0.157, -0.072)}[name]
        assert [keys[k] for k in keys if k != "CDd"] == pytest.approx(published, rel=5e-4)
    e = per_rad["elevator"]
    expected = {
        "elevator": {"Xd": -Q * S * e["CDd"], "Zd": -Q * S * e["CLd"], "Md": Q * S * c * e["Cmd"]},
        "aileron": {"Yd": 0.0, "Ld": Q * S * b * per_rad["aileron"]["Cld"], "Nd": 0.0},
        "rudder": {"Yd": Q * S * per_rad["rudder"]["CYd"], "Ld": 0.0, "Nd": Q * S * b * per_rad["rudder"]["Cnd"]},
    }
    found = surfaces(condition)
    assert list(found) == ["elevator", "aileron", "rudder"]  # the run case's names, in its order
    for name, values in expected.items():
        assert found[name] == pytest.approx(values, rel=1e-12, abs=0.0), name
    elevator, aileron, rudder = condition.controls
    assert elevator.lateral is None and aileron.longitudinal is None and rudder.longitudinal is None  # zeros: no part


def test_the_condition_s_controls_win_over_avl_key_by_key(tmp_path):
    condition = avl_aircraft(tmp_path, "    controls:\n      rudder: {Cnd: -0.08, max: 25}\n      tab: {Cmd: -0.1}\n")
    found = surfaces(condition)
    Q, S, b = 0.5 * 0.002378 * 176.0**2, 184.0, 33.4
    assert found["rudder"]["Nd"] == pytest.approx(Q * S * b * -0.08, rel=1e-12)
    assert found["rudder"]["Yd"] == pytest.approx(Q * S * 0.002740 * 180 / math.pi, rel=1e-12)  # AVL's kept
    assert condition.controls[2].max == (-25.0, 25.0) and list(found) == ["elevator", "aileron", "rudder", "tab"]


def test_avl_file_without_control_columns_gives_no_surface():
    assert load_file(ROOT / "aircraft" / "avl" / "navion-avl.yaml").conditions[0].controls == ()


def test_an_empty_controls_block_is_an_error():
    text = BASE.replace("    controls:\n", "    controls: {}\n    unused:\n", 1)
    text = text.replace("    unused:\n" + ELEVATOR + "\n", "")
    text = "\n".join(line for line in text.splitlines() if not line.startswith(("      aileron:", "      rudder:")))
    with pytest.raises(InputError) as caught:
        load_text(text + "\n", "f.yaml")
    assert "conditions[0].controls: expected one or more control surfaces" in str(caught.value), str(caught.value)


def test_a_swept_condition_s_points_have_their_own_surfaces():
    """Coefficient surfaces are dimensionalised at each point's V (io.conditions.resolve, one owner for both)."""
    from stabcheck.envelope.points import point_condition

    data = data_of(NAVION)
    data["conditions"][0]["sweep"] = {"V": [150.0, 176.0]}
    del data["conditions"][0]["CL"]  # recomputed at each point
    point = point_condition(load_mapping(data).conditions[0], ("V",), (150.0,))
    QS = 0.5 * 0.002378 * 150.0**2 * 184.0
    assert surfaces(point)["elevator"] == pytest.approx({"Xd": 0.0, "Zd": -QS * 0.355, "Md": QS * 5.7 * -0.923})
    assert point.controls[0].max == (-25.0, 15.0)


def test_the_reports_list_the_surfaces_applied(run_cli, tmp_path):
    """A surface is never applied unseen: the table names each one with its motions and limits, the JSON gives
    its dimensional derivatives (against SPEC section 10's formulas, computed here) and limits; a file without
    controls shows neither."""
    data = data_of(NAVION)
    data["conditions"][0]["controls"]["aileron"].update(rate=60, actuator={"lag": 0.05, "delay": 0.02})
    path = tmp_path / "navion.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    table = run_cli(path).stdout
    (line,) = [line for line in table.splitlines() if line.startswith("controls:")]
    assert line == (
        "controls: elevator (longitudinal, max -25/+15 deg), aileron (lateral, max ±15 deg, rate 60 deg/s, lag 0.05 s,"
        " delay 0.02 s), rudder (lateral, max ±25 deg)"
    )
    document = json.loads(run_cli("--format", "json", path).stdout)
    controls = document["files"][0]["conditions"][0]["controls"]
    Q, S, c, b = 0.5 * 0.002378 * 176.0**2, 184.0, 5.7, 33.4
    assert controls["elevator"]["longitudinal"]["Md"] == pytest.approx(Q * S * c * -0.923, rel=RTOL)
    assert controls["elevator"]["lateral"] is None and controls["elevator"]["max"] == [-25.0, 15.0]
    assert controls["rudder"]["lateral"]["Nd"] == pytest.approx(Q * S * b * -0.072, rel=RTOL)
    assert (controls["aileron"]["rate"], controls["aileron"]["lag"], controls["aileron"]["delay"]) == (60, 0.05, 0.02)
    plain = DATA / "reference" / "etkin-747-cruise.yaml"
    assert "controls:" not in run_cli(plain).stdout
    assert "controls" not in json.loads(run_cli("--format", "json", plain).stdout)["files"][0]["conditions"][0]
    html = tmp_path / "report.html"
    assert run_cli("--format", "html", "-o", html, path).exit_code == 0
    assert f"<p>{line}</p>" in html.read_text("utf-8")  # the same words in the HTML report
