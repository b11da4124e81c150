"""Profiles cs-25 and cs-23 (docs/rules.md §11): each limit against a hand computation from the regulation
text (criteria: 14 CFR 25.181 and 23.181 before Amendment 23-64, eCFR), the static-stability proxies against
the coefficients they stand for, the shipped aircraft under each profile, and the configuration."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from stabcheck import config, engine
from stabcheck.io.aircraft_file import load_file
from stabcheck.rules import REGISTRY
from stabcheck.rules.certification import damping_ratio_for_cycles
from tests import builders

ROOT = Path(__file__).resolve().parent.parent
NAVION = ROOT / "aircraft" / "navion.yaml"
B747 = ROOT / "aircraft" / "boeing-747-cruise.yaml"
FT = 0.3048  # [m]
LN10 = math.log(10.0)


def cycles_limit(n: int) -> float:
    """23.181(b) by hand: after N cycles the amplitude is exp(-2 pi N zeta / sqrt(1 - zeta^2)); setting it to
    1/10 and solving for zeta gives ln 10 / sqrt((2 pi N)^2 + (ln 10)^2)."""
    return LN10 / math.sqrt((2 * math.pi * n) ** 2 + LN10**2)


def test_the_cycle_limits_are_the_regulation_s_numbers():
    assert round(cycles_limit(7), 4) == 0.0523 and round(cycles_limit(13), 4) == 0.0282
    options = config.defaults()["rules"]["cs-23-dutch-roll-damping"]
    assert options == {"amplitude-ratio": 0.1, "cycles-below": 7, "cycles-above": 13, "altitude-ft": 18000.0}
    for n in (7, 13):
        assert damping_ratio_for_cycles(n, options["amplitude-ratio"]) == pytest.approx(cycles_limit(n), rel=1e-14)
    # 25.181(a) "heavily damped": the stand-in of MIL-F-8785C Table IV, Level 1, Category B
    mil = config.defaults()["rules"]["mil-short-period-damping"]["min-damping-ratio"]["B"][0]
    assert (
        config.defaults()["rules"]["cs-short-period-damping"]
        == {"min-damping-ratio": mil}
        == {"min-damping-ratio": 0.30}
    )


def amplitude_after(roots, cycles: int) -> float:
    """The amplitude ratio of x(t) = exp(sigma t) cos(omega_d t) after ``cycles`` damped periods, simulated on a
    fine grid with numpy: the ratio of its local maximum ``cycles`` periods on to its first local maximum."""
    z = max((complex(r) for r in roots), key=lambda r: r.imag)
    sigma, omega = z.real, z.imag
    period = 2 * math.pi / omega
    t = np.linspace(-period / 2, (cycles + 0.5) * period, 400_001)
    x = np.exp(sigma * t) * np.cos(omega * t)
    peaks = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1
    assert len(peaks) == cycles + 1
    return float(x[peaks[-1]] / x[peaks[0]])


@pytest.mark.parametrize(
    "altitude_m, cycles",
    [(5000.0, 7), (18000 * FT - 1.0, 7), (18000 * FT, 13), (6000.0, 13), (12000.0, 13), (None, 7)],
)
@pytest.mark.parametrize("factor", [0.98, 1.02])
def test_dutch_roll_damped_to_a_tenth_in_the_altitude_s_cycles(altitude_m, cycles, factor):
    """A Dutch roll just below and just above the limit of its altitude band: the rule passes exactly when the
    simulated oscillation has fallen to 1/10 in the band's number of cycles (18 000 ft and above: 13; below,
    or altitude unknown: 7)."""
    roots = builders.pair(cycles_limit(cycles) * factor, 1.5)
    analysed = builders.analyse_stack(builders.condition("dutch_roll", roots, altitude_m=altitude_m))
    check = builders.run("cs-23-dutch-roll-damping", analysed)
    ratio = amplitude_after(roots, cycles)
    assert (ratio <= 0.1) is (factor > 1)
    assert check.passed is (ratio <= 0.1)
    assert check.limit == pytest.approx(cycles_limit(cycles), rel=1e-12)
    assert check.margin == pytest.approx(cycles_limit(cycles) * (factor - 1), rel=1e-6)
    assert f"in {cycles} cycles" in check.message
    assert ("altitude unknown" in check.message) is (altitude_m is None)


@pytest.mark.parametrize("zeta, passed", [(0.01, True), (-0.01, False)])
def test_cs25_dutch_roll_positively_damped(zeta, passed):
    check = builders.run("cs-25-dutch-roll-damping", builders.analysis("dutch_roll", builders.pair(zeta, 1.5)))
    assert check.passed is passed and check.margin == pytest.approx(zeta, rel=1e-6)
    assert check.margin_unit == "-"


@pytest.mark.parametrize("zeta, passed", [(0.29, False), (0.31, True)])
def test_short_period_heavily_damped_against_the_stand_in_limit(zeta, passed):
    check = builders.run("cs-short-period-damping", builders.analysis("short_period", builders.pair(zeta, 3.0)))
    assert check.passed is passed and check.margin == pytest.approx(zeta - 0.30, rel=1e-6)


def test_an_overdamped_short_period_passes_and_a_split_one_fails():
    stable = builders.run("cs-short-period-damping", builders.analysis("short_period", [-1.0, -6.0]))
    assert stable.passed is True and stable.value == pytest.approx(7 / (2 * math.sqrt(6)), rel=1e-9)
    split = builders.run("cs-short-period-damping", builders.analysis("short_period", [0.5, -6.0]))
    assert split.passed is False and split.margin == pytest.approx(-0.5, rel=1e-6) and split.margin_unit == "1/s"


def _checks(path, profile: str) -> dict:
    result = engine.check_file(str(path), profile=profile)
    assert result.error is None, result.error
    return {c.rule: c for c in result.conditions[0].checks}


def _dimensional_twin(tmp_path, with_cla: bool) -> Path:
    """The Navion of aircraft/navion.yaml written as dimensional derivatives (stability axes), the loader's
    conversion of its coefficients; with or without the lift-curve slope beside the block."""
    condition = load_file(NAVION).conditions[0]
    derivatives = {**condition.longitudinal, **condition.lateral}
    lines = "\n".join(f"      {k}: {v!r}" for k, v in derivatives.items())
    text = NAVION.read_text()
    head = text[: text.index("    coefficients:")]
    head = head.replace("    CL: 0.41\n", "    CL: 0.41\n" + ("    CLa: 4.44\n" if with_cla else ""))
    head = head.replace("mass:\n  W: 2750.0\n", f"mass:\n  m: {condition.mass.m!r}\n")
    path = tmp_path / f"navion-dimensional-{with_cla}.yaml"
    path.write_text(head + "    derivatives:\n" + lines + "\n")
    return path


def test_static_margin_from_coefficients_and_from_the_same_aircraft_dimensional(tmp_path):
    """Kn = -Cma/CLa by hand from the Navion's published coefficients (Nelson 1998, ex. 4.3: Cma = -0.683,
    CLa = 4.44, CD = 0.05; Cnb = 0.0701, Clb = -0.074): the coefficients file, the dimensional twin with CLa
    beside it (equal to 1e-12), and the twin without CLa, where the normal-force slope CLa + CD stands in."""
    by_hand = 0.683 / 4.44
    coefficients = _checks(NAVION, "cs-25")
    with_cla = _checks(_dimensional_twin(tmp_path, True), "cs-25")
    without = _checks(_dimensional_twin(tmp_path, False), "cs-25")
    assert coefficients["static-margin"].value == pytest.approx(by_hand, rel=1e-12)
    assert with_cla["static-margin"].value == pytest.approx(coefficients["static-margin"].value, rel=1e-12)
    assert without["static-margin"].value == pytest.approx(0.683 / (4.44 + 0.05), rel=1e-12)
    assert dict(coefficients["static-margin"].details) == {"CLa_source": "CLa"}
    assert dict(without["static-margin"].details) == {"CLa_source": "Zw"}
    assert "normal-force slope" in without["static-margin"].message
    for checks in (coefficients, with_cla, without):
        assert checks["static-margin"].margin == pytest.approx(checks["static-margin"].value - 0.05, rel=1e-12)
        assert checks["weathercock-stability"].value == pytest.approx(0.0701, rel=1e-12)
        assert checks["dihedral-effect"].value == pytest.approx(-0.074, rel=1e-12)
        assert checks["dihedral-effect"].margin == pytest.approx(0.074, rel=1e-12)


def test_an_unstable_static_margin_and_wrong_signs_fail(tmp_path):
    text = NAVION.read_text().replace("Cma: -0.683", "Cma: 0.1").replace("Cnb: 0.0701", "Cnb: -0.01")
    path = tmp_path / "navion-unstable.yaml"
    path.write_text(text.replace("Clb: -0.074", "Clb: 0.02"))
    checks = _checks(path, "cs-23")
    assert checks["static-margin"].passed is False
    assert checks["static-margin"].margin == pytest.approx(-0.1 / 4.44 - 0.05, rel=1e-12)
    assert checks["weathercock-stability"].passed is False and checks["weathercock-stability"].margin < 0
    assert checks["dihedral-effect"].passed is False and checks["dihedral-effect"].margin == pytest.approx(-0.02)


def without_controls(profile: str) -> list:
    """The profile's rules that a condition without control surfaces gets (rules.base.Rule.needs_controls)."""
    return [r for r in config.defaults()["profiles"][profile] if not REGISTRY[r].needs_controls]


@pytest.mark.parametrize("profile", ["cs-25", "cs-23"])
def test_the_shipped_747_and_navion_under_each_profile(profile):
    """Expected by hand from the published derivatives and roots:

    - Boeing 747 cruise (Etkin & Reid 1996, Tables 6.1, 6.6; roots eqs. 6.2,2-3 and 6.7,2-3): short period
      -0.3719 +- 0.8875j, zeta = 0.3719 / |lambda| = 0.386 >= 0.30; Dutch roll -0.033011 +- 0.94655j, zeta =
      0.0349 > 0 (cs-25) and, at 40 000 ft (rho = 0.3045 kg/m^3 is the standard atmosphere's at 12.2 km),
      >= 0.0282 for 13 cycles (cs-23); Cma = Mw / (rho V S c / 2) = -156300 / (0.3045 * 235.9 * 511 * 8.324 / 2)
      = -1.023, and the file gives no CLa, so -Zw / (rho V S / 2) = 90300 / 18353 = 4.920 stands for the slope:
      Kn = 0.208 >= 0.05; Cnb = Nv / (rho V S b / 2) = 213000 / 1.0946e6 = 0.195 > 0; Clb = -306200 / 1.0946e6
      = -0.280 < 0. Every check passes.
    - Navion (Nelson 1998, examples 4.3, 5.3, sea level): short period zeta = 0.698 >= 0.30; Dutch roll zeta =
      0.204 > 0 and >= 0.0523 (below 18 000 ft: 7 cycles); Kn = 0.683 / 4.44 = 0.154; Cnb = 0.0701; Clb =
      -0.074. Every check passes.
    """
    for path, expected in (
        (B747, {"short": 0.3865, "dutch": 0.03487, "Kn": 1.0231 / 4.9203, "Cnb": 0.1946, "Clb": -0.2797}),
        (NAVION, {"short": 0.6977, "dutch": 0.204, "Kn": 0.683 / 4.44, "Cnb": 0.0701, "Clb": -0.074}),
    ):
        checks = _checks(path, profile)
        dutch = "cs-25-dutch-roll-damping" if profile == "cs-25" else "cs-23-dutch-roll-damping"
        assert list(checks) == without_controls(profile)  # the rate of roll needs controls: omitted here
        assert all(c.passed is True for c in checks.values()), [c.message for c in checks.values()]
        assert checks["cs-short-period-damping"].value == pytest.approx(expected["short"], rel=0.005)
        assert checks[dutch].value == pytest.approx(expected["dutch"], rel=0.01)
        assert checks["static-margin"].value == pytest.approx(expected["Kn"], rel=0.001)
        assert checks["weathercock-stability"].value == pytest.approx(expected["Cnb"], rel=0.001)
        assert checks["dihedral-effect"].value == pytest.approx(expected["Clb"], rel=0.001)
    limit = _checks(B747, "cs-23")["cs-23-dutch-roll-damping"].limit
    assert limit == pytest.approx(cycles_limit(13), rel=1e-12)
    assert _checks(NAVION, "cs-23")["cs-23-dutch-roll-damping"].limit == pytest.approx(cycles_limit(7), rel=1e-12)


def test_the_747_below_18000_ft_fails_the_7_cycle_requirement(tmp_path):
    """The same derivatives written at 5 000 m: zeta_d = 0.0349 < 0.0523 (7 cycles); cs-25 still passes."""
    path = tmp_path / "b747-low.yaml"
    path.write_text(B747.read_text().replace("rho: 0.3045", "altitude: 5000.0"))
    low = _checks(path, "cs-23")["cs-23-dutch-roll-damping"]
    assert low.passed is False and low.limit == pytest.approx(cycles_limit(7), rel=1e-12)
    assert "below 18 000 ft" in low.message
    assert _checks(path, "cs-25")["cs-25-dutch-roll-damping"].passed is True


def test_an_altitude_written_at_18000_ft_is_the_13_cycle_band(tmp_path):
    path = tmp_path / "navion-18000.yaml"
    path.write_text(NAVION.read_text().replace("rho: 0.002378", "altitude: 18000.0"))
    check = _checks(path, "cs-23")["cs-23-dutch-roll-damping"]
    assert check.limit == pytest.approx(cycles_limit(13), rel=1e-12) and "at or above 18 000 ft" in check.message
    path.write_text(NAVION.read_text().replace("rho: 0.002378", "altitude: 17999.0"))
    assert _checks(path, "cs-23")["cs-23-dutch-roll-damping"].limit == pytest.approx(cycles_limit(7), rel=1e-12)


@pytest.fixture
def project(tmp_path):
    (tmp_path / "aircraft").mkdir()
    (tmp_path / "aircraft" / "navion.yaml").write_text(NAVION.read_text())
    return tmp_path


def _json_checks(result) -> dict:
    return {c["rule"]: c for c in json.loads(result.stdout)["files"][0]["conditions"][0]["checks"]}


def test_configuration_chooses_the_profile_changes_limits_and_disables_rules(project, run_cli):
    (project / "stabcheck.yaml").write_text(
        "profile: cs-23\nrules:\n  cs-short-period-damping: {min-damping-ratio: 0.75}\n"
        "  cs-23-dutch-roll-damping: {cycles-below: 1}\n  dihedral-effect: false\n"
        "  weathercock-stability: {limit: 0.08}\n"
    )
    result = run_cli("--format", "json", project / "aircraft" / "navion.yaml")
    assert result.exit_code == 1, result.stderr
    checks = _json_checks(result)
    assert set(checks) == {
        "cs-short-period-damping",
        "cs-23-dutch-roll-damping",
        "static-margin",
        "weathercock-stability",
    }
    assert checks["cs-short-period-damping"]["passed"] is False  # zeta_sp 0.698 < 0.75
    assert checks["cs-short-period-damping"]["limit"] == 0.75
    # one cycle: ln 10 / sqrt((2 pi)^2 + (ln 10)^2) = 0.344 > zeta_d 0.204
    assert checks["cs-23-dutch-roll-damping"]["passed"] is False
    assert checks["cs-23-dutch-roll-damping"]["limit"] == pytest.approx(cycles_limit(1), rel=1e-12)
    assert checks["weathercock-stability"]["passed"] is False  # Cnb 0.0701 <= 0.08
    assert checks["static-margin"]["passed"] is True


def test_a_cs_rule_runs_outside_its_profile_and_the_options_are_checked(project, run_cli):
    (project / "stabcheck.yaml").write_text("rules:\n  static-margin: {enabled: true, limit: 0.2}\n")
    result = run_cli("--format", "json", project / "aircraft" / "navion.yaml")
    assert result.exit_code == 1  # Kn 0.154 < 0.2
    assert _json_checks(result)["static-margin"]["margin"] == pytest.approx(0.683 / 4.44 - 0.2, rel=1e-12)
    (project / "stabcheck.yaml").write_text("rules:\n  cs-23-dutch-roll-damping: {cycles-below: [7]}\n")
    result = run_cli(project / "aircraft" / "navion.yaml")
    assert result.exit_code == 2 and "cycles-below" in result.stderr


@pytest.mark.parametrize("profile", ["cs-25", "cs-23"])
@pytest.mark.parametrize("fmt", ["table", "json", "junit", "html"])
def test_every_format_reports_the_certification_checks(profile, fmt, run_cli):
    result = run_cli("--profile", profile, "--format", fmt, NAVION)
    assert result.exit_code == 0, result.stderr
    for rule_id in without_controls(profile):
        assert rule_id in result.stdout
    assert "rate-of-roll" not in result.stdout  # needs control surfaces; the file has none
    if fmt == "json":
        for check in _json_checks(result).values():
            assert check["margin"] > 0 and check["margin_unit"] is not None and check["source"]


def test_a_divergent_spiral_fails_the_certification_profiles_through_the_safety_check():
    """The certification texts say nothing of the spiral, so no cs rule judges it: a divergent spiral fails the
    gate through the safety check (docs/physics.md §1.6), unless the configuration enables a rule that allows a
    slow one (the notes' spiral-time-to-double: T2 = ln 2 / 0.01 = 69 s >= 20 s)."""
    analysed = builders.analysis("spiral", [0.01])
    for profile in ("cs-25", "cs-23"):
        checks = {c.rule: c for c in builders.profile_checks(analysed, config.default_config(profile))}
        assert checks["safety"].passed is False
        rules = {**config.default_config(profile).rules, "spiral-time-to-double": {"limit": 20.0}}
        allowed = config.Config(profile, rules)
        checks = {c.rule: c for c in builders.profile_checks(analysed, allowed)}
        assert "safety" not in checks and checks["spiral-time-to-double"].passed is True


def test_an_amplitude_ratio_that_is_not_positive_is_a_configuration_error(project, run_cli):
    (project / "stabcheck.yaml").write_text(
        "profile: cs-23\nrules:\n  cs-23-dutch-roll-damping: {amplitude-ratio: 0}\n"
    )
    result = run_cli(project / "aircraft" / "navion.yaml")
    assert result.exit_code == 2 and "amplitude-ratio" in result.stderr and "positive" in result.stderr


def test_an_envelope_across_18000_ft_takes_each_point_s_band(tmp_path, run_cli):
    """The Navion with its yaw damping cut (Cnr = -0.02) has zeta_d about 0.044, between the 13-cycle 0.0282 and
    the 7-cycle 0.0523: swept in altitude, the points below 18 000 ft fail and those at or above pass."""
    text = NAVION.read_text().replace("Cnr: -0.125", "Cnr: -0.02").replace("rho: 0.002378", "altitude: 18000")
    text = text.replace("    CL: 0.41\n", "")  # the level-flight CL at each altitude
    path = tmp_path / "navion-sweep.yaml"
    path.write_text(text + "    sweep:\n      altitude: [17000, 17999, 18000, 19000]\n")
    result = run_cli("--profile", "cs-23", "--format", "json", path)
    points = json.loads(result.stdout)["files"][0]["conditions"][0]["points"]
    failed = {p["values"]["altitude"]: "cs-23-dutch-roll-damping" in p["failed_rules"] for p in points}
    assert failed == {17000.0: True, 17999.0: True, 18000.0: False, 19000.0: False}
    assert result.exit_code == 1
