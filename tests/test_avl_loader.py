"""AVL files through the loader (SPEC section 8): `avl: FILE.st` in a condition, `mass: {avl: FILE.mass}`.

Expected values: the Navion of aircraft/navion.yaml (Nelson 1998, examples 4.3 and 5.3), written as an
AVL ST output by tests/test_avl_st.st_text (AVL 3.3x layout), must give the YAML's roots to 1e-9 relative
(the same numbers, so only rounding differs); conversions (Etkin & Reid 1996 Table 4.4, SPEC 2.1) and
the inertia rotation (SPEC 1.4, physics/axes.py) are recomputed here from their formulas.
"""

from __future__ import annotations

import json
import math

import pytest

from stabcheck.io import avl
from stabcheck.io.aircraft_file import InputError, load_file
from stabcheck.physics import axes
from stabcheck.physics.analysis import analyse
from tests.conftest import ROOT
from tests.test_avl_st import navion_data, navion_st, st_text

NAVION = ROOT / "aircraft" / "navion.yaml"
SHIPPED = ROOT / "aircraft" / "avl" / "navion-avl.yaml"

HEAD = """stabcheck: 1
aircraft: Navion from AVL
units: imperial
"""
NAVION_MASS = """mass:
  W: 2750.0
  A: 1048.0
  B: 3000.0
  C: 3530.0
"""


def condition(extra: str = "", avl_file: str = "navion.st", coefficients: str = "      Cmadot: -4.36\n") -> str:
    text = f"""conditions:
  - name: sea level 176 ft/s
    V: 176.0
    rho: 0.002378
    g: 32.2
    avl: {avl_file}
{extra}"""
    return text + ("    coefficients:\n" + coefficients if coefficients else "")


def write(tmp_path, yaml_text: str, st: str | None = None, mass: str | None = None):
    if st is not None:
        (tmp_path / "navion.st").write_text(st)
    if mass is not None:
        (tmp_path / "navion.mass").write_text(mass)
    path = tmp_path / "navion-avl.yaml"
    path.write_text(yaml_text)
    return path


def sorted_roots(analysis, motion):
    return sorted(getattr(analysis, motion).roots, key=lambda z: (z.real, z.imag))


def assert_same_roots(a, b, tolerance=1e-9):
    for motion in ("longitudinal", "lateral"):
        for x, y in zip(sorted_roots(a, motion), sorted_roots(b, motion), strict=True):
            assert abs(x - y) <= tolerance * abs(y), (motion, x, y)


def test_navion_as_an_st_file_gives_the_yaml_roots_through_the_loader(tmp_path):
    """No reference, no CL, no CD in the aircraft file: AVL's Sref Cref Bref, CLtot, CDtot."""
    path = write(tmp_path, HEAD + NAVION_MASS + condition(), st=navion_st())
    restated = load_file(path).conditions[0]
    original = load_file(NAVION).conditions[0]
    assert (restated.reference, restated.CL, restated.CLa) == (original.reference, original.CL, original.CLa)
    assert_same_roots(analyse(restated), analyse(original))


def test_shipped_avl_example_gives_the_navion_roots():
    """aircraft/avl/navion-avl.yaml: .st and .mass files; Alpha 0, so the inertias are the YAML's."""
    restated, original = load_file(SHIPPED).conditions[0], load_file(NAVION).conditions[0]
    for key in ("A", "B", "C", "E"):
        assert getattr(restated.mass, key) == pytest.approx(getattr(original.mass, key), rel=1e-12, abs=1e-12)
    assert restated.mass.m == pytest.approx(2750.0 / 32.2, rel=1e-12)
    assert_same_roots(analyse(restated), analyse(original))
    assert restated.avl["st"].endswith("navion.st") and restated.avl["mass"].endswith("navion.mass")


def test_the_conditions_coefficients_override_avls(tmp_path):
    """Cnb 0.1 in the condition instead of AVL's 0.0701: Nv = rho V S b Cnb / 2 (Etkin & Reid Table 4.5)."""
    path = write(
        tmp_path, HEAD + NAVION_MASS + condition(coefficients="      Cmadot: -4.36\n      Cnb: 0.1\n"), st=navion_st()
    )
    c = load_file(path).conditions[0]
    assert c.lateral["Nv"] == pytest.approx(0.002378 * 176.0 * 184.0 * 33.4 * 0.1 / 2, rel=1e-12)


def test_the_files_reference_and_CL_override_avls(tmp_path):
    """A reference S of 200 ft^2 and CL 0.5 given in the file win over Sref 184 and CLtot 0.41."""
    text = HEAD + "reference:\n  S: 200.0\n" + NAVION_MASS + condition(extra="    CL: 0.5\n")
    c = load_file(write(tmp_path, text, st=navion_st())).conditions[0]
    assert (c.reference.S, c.reference.c, c.reference.b, c.CL) == (200.0, 5.7, 33.4, 0.5)
    assert c.longitudinal["Zu"] == pytest.approx(0.002378 * 176.0 * 200.0 / 2 * (-2 * 0.5), rel=1e-12)


def test_avl_lengths_are_converted_with_the_mass_files_length_unit(tmp_path):
    """Sref 26496 in^2, Cref 68.4 in, Bref 400.8 in with Lunit = 0.0254 m (one inch): 184 ft^2, 5.7 ft, 33.4 ft.
    The mass file: one item of 85.404 slug (W 2750 lbf at 32.2 ft/s^2) with the Navion's inertias in slug in^2."""
    data = navion_data()
    co = data["conditions"][0]["coefficients"]
    st = st_text(co, {"S": 184.0 * 144, "c": 5.7 * 12, "b": 33.4 * 12}, 0.41)
    mass = f"Lunit = 0.0254 m\nMunit = 1.0 slug\n{2750 / 32.2!r} 0 0 0 {1048.0 * 144} {3000.0 * 144} {3530.0 * 144}\n"
    text = HEAD + "mass:\n  avl: navion.mass\n" + condition()
    c = load_file(write(tmp_path, text, st=st, mass=mass)).conditions[0]
    assert pytest.approx(184.0, rel=1e-12) == c.reference.S
    assert (c.reference.c, c.reference.b) == (pytest.approx(5.7, rel=1e-12), pytest.approx(33.4, rel=1e-12))
    assert pytest.approx((1048.0, 3000.0, 3530.0), rel=1e-12) == (c.mass.A, c.mass.B, c.mass.C)
    assert_same_roots(analyse(c), analyse(load_file(NAVION).conditions[0]), tolerance=1e-8)


def test_mass_file_inertias_are_rotated_into_stability_axes_by_the_st_alpha(tmp_path):
    """Body-axis Ixx 1000, Izz 3500, Ixz 150 (= E, AVL's sign kept) at Alpha 6 deg. Expected: physics/axes.py's
    own body-to-stability rotation of the same inertias (SPEC 1.4), and the invariants A + C and A C - E^2."""
    data = navion_data()
    st = st_text(data["conditions"][0]["coefficients"], data["reference"], 0.41, alpha=6.0)
    mass = "Lunit = 1.0 ft\nMunit = 1.0 slug\n85.4 0 0 0 1000.0 3000.0 3500.0 0.0 150.0 0.0\n"
    text = HEAD + "mass:\n  avl: navion.mass\n" + condition()
    c = load_file(write(tmp_path, text, st=st, mass=mass)).conditions[0]
    zeros = dict.fromkeys(("Yv", "Yp", "Yr", "Lv", "Lp", "Lr", "Nv", "Np", "Nr"), 0.0)
    _, A_s, C_s, E_s = axes.lateral_to_stability(zeros, 1000.0, 3500.0, 150.0, math.radians(6.0))
    assert pytest.approx((float(A_s), float(C_s), float(E_s)), rel=1e-12) == (c.mass.A, c.mass.C, c.mass.E)
    assert pytest.approx(4500.0, rel=1e-12) == c.mass.A + c.mass.C
    assert pytest.approx(1000.0 * 3500.0 - 150.0**2, rel=1e-12) == c.mass.A * c.mass.C - c.mass.E**2
    assert c.mass.B == 3000.0


def test_a_stability_axis_condition_without_st_cannot_take_body_axis_mass_file_inertias(tmp_path):
    mass = "Lunit = 1.0 ft\nMunit = 1.0 slug\n85.4 0 0 0 1048 3000 3530\n"
    text = (
        NAVION.read_text().split("mass:")[0]
        + "mass:\n  avl: navion.mass\nconditions:"
        + NAVION.read_text().split("conditions:")[1]
    )
    with pytest.raises(InputError, match=r"body-axis values.*avl:"):
        load_file(write(tmp_path, text, mass=mass))


def test_missing_st_file_is_named_at_the_avl_key(tmp_path):
    path = write(tmp_path, HEAD + NAVION_MASS + condition(avl_file="nowhere.st"))
    with pytest.raises(InputError) as error:
        load_file(path)
    (problem,) = error.value.problems
    line = path.read_text().splitlines().index("    avl: nowhere.st") + 1
    assert problem.line == line and problem.path == ("conditions", 0, "avl")
    assert "nowhere.st" in problem.message and "cannot read" in problem.message
    assert str(error.value).startswith(f"{path}:{line}:")


def test_a_bad_line_in_the_st_file_names_the_st_file_and_line(tmp_path):
    st = navion_st().replace("Cma = ", "Cma = x", 1)
    line = next(i for i, row in enumerate(st.splitlines(), 1) if "Cma = x" in row)
    path = write(tmp_path, HEAD + NAVION_MASS + condition(), st=st)
    with pytest.raises(InputError) as error:
        load_file(path)
    (problem,) = error.value.problems
    assert problem.file == str(tmp_path / "navion.st") and problem.line == line
    assert f"{tmp_path / 'navion.st'}:{line}:" in str(error.value) and "Cma" in str(error.value)


def test_a_missing_required_coefficient_names_the_key_to_add(tmp_path):
    """An AVL before 3.4 writes no CDa rows: the error asks for CDa in the condition's coefficients."""
    path = write(tmp_path, HEAD + NAVION_MASS + condition(), st=navion_st(cd_rows=False))
    with pytest.raises(InputError) as error:
        load_file(path)
    (problem,) = error.value.problems
    assert "add `CDa:` to the condition's coefficients block" in problem.message
    assert problem.path == ("conditions", 0, "avl")
    fixed = write(tmp_path, HEAD + NAVION_MASS + condition(coefficients="      Cmadot: -4.36\n      CDa: 0.33\n"))
    assert_same_roots(analyse(load_file(fixed).conditions[0]), analyse(load_file(NAVION).conditions[0]))


def test_avl_with_a_derivatives_block_is_an_error(tmp_path):
    text = HEAD + NAVION_MASS + condition(coefficients=None) + "    derivatives:\n      Xu: -1.0\n"
    with pytest.raises(InputError, match="give no derivatives or concise block"):
        load_file(write(tmp_path, text, st=navion_st()))


def test_reference_may_be_omitted_only_when_every_condition_names_an_st_file(tmp_path):
    text = HEAD + NAVION_MASS + "conditions:" + NAVION.read_text().split("conditions:")[1]  # no avl: key
    with pytest.raises(InputError, match="missing required key reference"):
        load_file(write(tmp_path, text))


def test_json_report_keeps_the_avl_files_and_control_derivatives(tmp_path, run_cli):
    st = navion_st().replace(
        "                             alpha                beta",
        "                             alpha                beta              elevator d01",
    )
    cla = f" z' force CL |    CLa = {4.44:10.6f}"
    st = st.replace(cla, f"{cla}    CLd01 =   0.007000")
    path = write(tmp_path, HEAD + NAVION_MASS + condition(), st=st)
    result = run_cli("--format", "json", path)
    assert result.exit_code == 0, result.stderr
    info = json.loads(result.stdout)["files"][0]["conditions"][0]["avl"]
    assert info["st"] == str(tmp_path / "navion.st") and info["controls"] == {"elevator": {"CL": 0.007}}
    assert info["alpha_deg"] == 0.0 and info["mach"] == 0.158


def test_github_annotation_of_an_st_problem_names_the_st_file(tmp_path, run_cli):
    st = navion_st().replace("Cma = ", "Cma = x", 1)
    line = next(i for i, row in enumerate(st.splitlines(), 1) if "Cma = x" in row)
    path = write(tmp_path, HEAD + NAVION_MASS + condition(), st=st)
    result = run_cli("--format", "github", path)
    assert result.exit_code == 2
    (annotation,) = [row for row in result.stdout.splitlines() if row.startswith("::error")]
    assert annotation.startswith(f"::error file={tmp_path / 'navion.st'},line={line},")


def test_problems_in_a_mass_file_name_the_mass_file(tmp_path):
    path = write(
        tmp_path,
        HEAD + "mass:\n  avl: navion.mass\n" + condition(),
        st=navion_st(),
        mass="Lunit = 1.0 ft\nMunit = 1.0 slug\n85.4 0 0 zero\n",
    )
    with pytest.raises(InputError) as error:
        load_file(path)
    assert [(p.file, p.line) for p in error.value.problems] == [(str(tmp_path / "navion.mass"), 3)]


def test_mass_file_e_is_avls_ixz_unchanged():
    """avl.read_mass: E = AVL's Ixz, sign kept (x and z both flip between AVL's axes and the file's)."""
    mass = avl.read_mass("Lunit = 1 m\nMunit = 1 kg\n10 0 0 0 1 2 3 0 -0.5 0\n", "t.mass")
    assert mass.si()["E"] == -0.5
