"""mil-roll-rate-oscillation (MIL-F-8785C §3.3.2.2) and mil-sideslip-excursion (§3.3.2.4): the ratio p_min/p_peak
and the excursions Δβ after the aileron step against an independent computation (the lateral equations assembled
here from the derivatives, integrated by scipy.integrate.solve_ivp DOP853 at rtol 1e-12, the extrema found by
brentq on p' and v' after a sweep of a 1 ms grid), the shipped limits against criteria/mil-f-8785c.md §10.6 and
§10.7, each Level and Category, the not-evaluated cases, and the four report formats.

The reference cases (tests/data/reference/controls, README there): the 747's and the NT-33A's aileron derivatives
are confirmed by two tables (high, medium-high); the Navion's Clda is (medium: its Cnda is left out, 0); the `max`
deflections are illustrative, not published.
"""

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from stabcheck import config, engine
from stabcheck.io.aircraft_file import load_file
from stabcheck.rules import REGISTRY

ROOT = Path(__file__).resolve().parent.parent
CONTROLS = ROOT / "tests" / "data" / "reference" / "controls"
NAVION = CONTROLS / "navion-nelson-controls.yaml"
NT33A = CONTROLS / "nt33a-approach-controls.yaml"
B747 = CONTROLS / "etkin-747-cruise-controls.yaml"
REFERENCES = [NAVION, NT33A, B747]
OSC, BETA = "mil-roll-rate-oscillation", "mil-sideslip-excursion"
ENABLE = f"rules:\n  {OSC}: true\n  {BETA}: true\n"

# criteria/mil-f-8785c.md §10.6 (p. 24): p_min / p_peak at least, Levels 1 and 2
RATIO = {"A": (0.60, 0.25), "B": (0.25, 0.0), "C": (0.60, 0.25)}
# §10.7 (p. 24): delta beta / k at most [deg], (adverse, proverse), Levels 1 and 2
SIDESLIP = {"A": ((6, 2), (15, 4)), "B": ((10, 3), (15, 4)), "C": ((10, 3), (15, 4))}


def _checks(path, tmp_path, category="A", text=ENABLE, required_level=None) -> dict:
    (tmp_path / "stabcheck.yaml").write_text(text)
    cfg = config.load_config_file(tmp_path / "stabcheck.yaml", profile="mil-f-8785c", required_level=required_level)
    result = engine.check_file(str(path), config=cfg, aircraft_class="I", category=category)
    assert result.error is None, result.error
    return {c.rule: c for c in result.conditions[0].checks}


def _variant(tmp_path, *replacements, base=NAVION) -> Path:
    text = base.read_text()
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new)
    path = tmp_path / "variant.yaml"
    path.write_text(text)
    return path


class Independent:
    """The lateral step response built from the file's derivatives (Etkin & Reid's equations, state (v, p, r, phi),
    the file's axes): m v' = Yv v + (Yp + m W0) p + (Yr - m U0) r + m g cos(theta0) phi + Yd delta,
    Ixx p' - Ixz r' = Lv v + Lp p + Lr r + Ld delta, Izz r' - Ixz p' = Nv v + Np p + Nr r + Nd delta,
    phi' = p + r tan(theta0); the aileron stepped to the smaller |max|, its lag as a state, its delay a shift."""

    def __init__(self, path):
        c = load_file(path).conditions[0]
        aileron = next(s for s in c.controls if s.name == "aileron")
        d, m, a = c.lateral, c.mass, aileron.lateral
        U0, W0, theta0 = c.V * math.cos(c.alpha0), c.V * math.sin(c.alpha0), c.alpha0 + c.gamma0
        M = np.array([[m.m, 0, 0, 0], [0, m.A, -m.E, 0], [0, -m.E, m.C, 0], [0, 0, 0, 1.0]])
        K = np.array(
            [
                [d["Yv"], d["Yp"] + m.m * W0, d["Yr"] - m.m * U0, m.m * c.g * math.cos(theta0)],
                [d["Lv"], d["Lp"], d["Lr"], 0],
                [d["Nv"], d["Np"], d["Nr"], 0],
                [0, 1, math.tan(theta0), 0],
            ]
        )
        self.A = np.linalg.solve(M, K)
        self.b = np.linalg.solve(M, np.array([a["Yd"], a["Ld"], a["Nd"], 0.0]))
        self.step = math.radians(min(abs(aileron.max[0]), abs(aileron.max[1])))
        self.lag, self.delay, self.V = aileron.lag or 0.0, aileron.delay or 0.0, c.V
        self.sense = math.copysign(1.0, self.b[1] * self.step)  # +1: a roll to the right
        roots = np.linalg.eigvals(self.A)
        pair = roots[roots.imag > 1e-9]
        self.half_period = math.pi / pair[0].imag if len(pair) == 1 else math.nan
        z0 = np.zeros(5 if self.lag else 4)
        self.solution = solve_ivp(self.rhs, (0.0, 60.0), z0, method="DOP853", rtol=1e-12, atol=1e-14, dense_output=True)

    def rhs(self, _t, z):
        delta = z[4] if self.lag else self.step
        dx = self.A @ z[:4] + self.b * delta
        return np.append(dx, (self.step - z[4]) / self.lag) if self.lag else dx

    def x(self, t):
        """The state at the time t from the command."""
        return self.solution.sol(t - self.delay)[:4] if t > self.delay else np.zeros(4)

    def rate(self, row, t):
        return self.rhs(0.0, self.solution.sol(t - self.delay))[row]

    def extrema(self, row, end):
        """(time, value) of the zeros of the row's rate in (delay, end]: a 1 ms sweep, then brentq."""
        grid = np.arange(self.delay + 1e-3, end, 1e-3)
        z = self.solution.sol(grid - self.delay)
        delta = z[4] if self.lag else self.step
        rates = self.A[row] @ z[:4] + self.b[row] * delta
        out = []
        for k in np.flatnonzero(rates[:-1] * rates[1:] < 0):
            t = brentq(lambda s: self.rate(row, s), grid[k], grid[k + 1], xtol=1e-14, rtol=1e-14)
            out.append((t, self.x(t)[row]))
        return out

    def time_to_bank(self, change):
        target = math.radians(change)
        grid = np.arange(self.delay, 60.0, 1e-3)
        phi = np.abs(self.solution.sol(grid - self.delay)[3])
        first = int(np.argmax(phi >= target))
        if phi[first] < target:
            return 60.0
        return brentq(lambda t: abs(self.x(t)[3]) - target, grid[first - 1], grid[first], xtol=1e-14)

    def ratio(self):
        """(p_min / p_peak, number of extrema of p before the bank angle has changed 90°)."""
        found = self.extrema(1, self.time_to_bank(90.0))
        return (found[1][1] / found[0][1] if len(found) >= 2 else 1.0), len(found)

    def sideslip(self):
        """(adverse, proverse) [deg]: the largest sense * beta and -sense * beta in the window (>= 0)."""
        window = max(2.0, self.half_period) if not math.isnan(self.half_period) else 2.0
        betas = [v for _, v in self.extrema(0, window)] + [self.x(window)[0], 0.0]
        signed = self.sense * np.degrees(np.array(betas) / self.V)
        return max(signed.max(), 0.0), max(-signed.min(), 0.0)


def _level(ok_1, ok_2):
    return 1 if ok_1 else 2 if ok_2 else 3


def test_the_shipped_limits_are_the_specification_s():
    options = config.defaults()["rules"]
    for category, (one, two) in RATIO.items():
        assert options[OSC]["min-ratio"][category] == [one, two, None]
    for category, ((a1, p1), (a2, p2)) in SIDESLIP.items():
        assert options[BETA]["max-adverse"][category] == [a1, a2, None]
        assert options[BETA]["max-proverse"][category] == [p1, p2, None]
    assert options[OSC]["bank-angle"] == 90.0
    assert options[BETA]["min-window"] == 2.0 and options[BETA]["dutch-roll-periods"] == 0.5


def test_both_rules_are_in_the_profile_need_the_category_and_the_controls(tmp_path):
    for rule_id in (OSC, BETA):
        assert rule_id in config.defaults()["profiles"]["mil-f-8785c"]
        rule = REGISTRY[rule_id]
        assert rule.graded and rule.needs == ("category",) and rule.needs_controls is True
    checks = _checks(NAVION, tmp_path, text="rules: {}\n")  # the profile as shipped
    assert OSC in checks and BETA in checks and "mil-dutch-roll" in checks
    plain = _checks(ROOT / "aircraft" / "navion.yaml", tmp_path, text="rules: {}\n")  # no controls: left out
    assert OSC not in plain and BETA not in plain and "mil-dutch-roll" in plain


@pytest.mark.parametrize("path", REFERENCES, ids=lambda p: p.stem)
@pytest.mark.parametrize("category", ["A", "B", "C"])
def test_the_ratio_against_an_independent_simulation(path, category, tmp_path):
    check = _checks(path, tmp_path, category)[OSC]
    ratio, count = Independent(path).ratio()
    assert count >= 2  # every reference case's roll rate has a minimum after its peak before 90°
    assert check.value == pytest.approx(ratio, abs=1e-7)
    one, two = RATIO[category]
    level = _level(ratio >= one, ratio >= two)
    assert check.level == level and check.passed is (level == 1)
    assert check.limit == [one, two, two][level - 1]  # Level 3 has no limit: the one just missed
    assert check.margin == pytest.approx(ratio - one, abs=1e-7) and check.margin_unit == "-"


@pytest.mark.parametrize("path", REFERENCES, ids=lambda p: p.stem)
@pytest.mark.parametrize("category", ["A", "B", "C"])
def test_the_sideslip_against_an_independent_simulation(path, category, tmp_path):
    check = _checks(path, tmp_path, category)[BETA]
    adverse, proverse = Independent(path).sideslip()
    (a1, p1), (a2, p2) = SIDESLIP[category]
    level = _level(adverse <= a1 and proverse <= p1, adverse <= a2 and proverse <= p2)
    assert check.level == level and check.passed is (level == 1)
    margin = min(a1 - adverse, p1 - proverse)
    assert check.margin == pytest.approx(margin, abs=1e-6) and check.margin_unit == "deg"
    assert check.value == pytest.approx(adverse if a1 - adverse <= p1 - proverse else proverse, abs=1e-6)
    assert f"{adverse:.3g}° adverse" in check.message and "k = 1" in check.message


def test_the_nt33a_window_is_half_its_dutch_roll_period(tmp_path):
    """The NT-33A's Dutch roll (ωd about 1.1 rad/s) has a half period above 2 s: the window is the half period."""
    independent = Independent(NT33A)
    assert independent.half_period > 2.0
    check = _checks(NT33A, tmp_path)[BETA]
    assert f"within {independent.half_period:.3g} s (half the Dutch-roll period" in check.message


def test_a_low_damped_dutch_roll_with_strong_dihedral_makes_the_roll_rate_oscillate(tmp_path):
    """The Navion with Clb -0.3 (four times its own): ζd about 0.09, and the roll rate falls to under a fifth of
    its peak before the bank reaches 90°: Level 3 in Category A (no Level 3 limit), Level 2 in Category B."""
    path = _variant(tmp_path, ("Clb: -0.074", "Clb: -0.3"))
    ratio, count = Independent(path).ratio()
    assert count >= 2 and 0.0 < ratio < 0.25
    a, b = _checks(path, tmp_path, "A")[OSC], _checks(path, tmp_path, "B")[OSC]
    assert a.value == pytest.approx(ratio, abs=1e-7) and a.level == 3 and a.passed is False
    assert b.level == 2 and b.margin == pytest.approx(ratio - 0.25, abs=1e-7)
    assert "first minimum" in a.message and "Level 1 needs p_min/p_peak ≥ 0.60" in a.message


def test_a_roll_rate_reversal_has_a_negative_ratio_and_misses_level_2_in_category_b(tmp_path):
    """Clb -0.5 and Cnr -0.02: the roll rate reverses (its first minimum has the other sign), so even Category B's
    Level 2 (0 %: the same sign) is missed."""
    path = _variant(tmp_path, ("Clb: -0.074", "Clb: -0.5"), ("Cnr: -0.125", "Cnr: -0.02"))
    ratio, _ = Independent(path).ratio()
    assert ratio < 0
    check = _checks(path, tmp_path, "B")[OSC]
    assert check.value == pytest.approx(ratio, abs=1e-7) and check.level == 3 and check.limit == 0.0
    assert check.margin == pytest.approx(ratio - 0.25, abs=1e-7)


def test_a_roll_rate_that_does_not_oscillate_passes_with_ratio_one(tmp_path):
    """Without dihedral (Clb 0) the roll rate rises to 90° without a peak; with a heavily damped Dutch roll (Cnr
    -0.6) it peaks and then falls steadily: neither has a minimum after a peak, so the ratio is 1."""
    for replacement, count, words in (
        (("Clb: -0.074", "Clb: 0.0"), 0, "without a peak"),
        (("Cnr: -0.125", "Cnr: -0.6"), 1, "without a minimum after its first peak"),
    ):
        path = _variant(tmp_path, replacement)
        assert Independent(path).ratio() == (1.0, count)
        check = _checks(path, tmp_path)[OSC]
        assert check.value == 1.0 and check.level == 1 and check.passed is True
        assert check.margin == pytest.approx(1.0 - 0.60, abs=1e-12)
        assert words in check.message and "no oscillation" in check.message and "ratio 1" in check.message
        ungated = _checks(path, tmp_path, required_level=3)[OSC]
        assert ungated.passed is None and words in ungated.message and "sets no Level 3 limit" in ungated.message


def test_a_proverse_aileron_yaw_gives_proverse_sideslip(tmp_path):
    """Cnda of the sign of Clda (yawing into the roll) on the Navion: the sideslip is proverse; the sign of the
    adverse sense is that of the roll (β = v/V > 0, nose left, in a roll to the right)."""
    path = _variant(tmp_path, ("aileron: {Cld: -0.134, max: 15}", "aileron: {Cld: -0.134, Cnd: -0.06, max: 15}"))
    independent = Independent(path)
    assert independent.sense == -1.0  # Clda < 0: the positive aileron rolls left
    adverse, proverse = independent.sideslip()
    assert proverse > 0.1
    check = _checks(path, tmp_path)[BETA]
    assert f"{proverse:.3g}° proverse" in check.message
    assert check.margin == pytest.approx(min(6 - adverse, 2 - proverse), abs=1e-6)
    # the plain Navion rolls left (Clda < 0, da > 0) and slips adversely to the left: beta < 0
    plain = Independent(NAVION)
    assert plain.sense == -1.0 and plain.sideslip()[1] == 0.0 and plain.sideslip()[0] > 1.0
    # adverse yaw, physically: early in the left roll (p < 0) the nose yaws right (r > 0, Cnp < 0), away from the
    # turn, and the wind comes from the left (v < 0, beta < 0)
    v, p, r, _ = plain.x(0.5)
    assert p < 0 and r > 0 and v < 0


def test_the_actuator_lag_and_delay_enter_both_rules(tmp_path):
    path = _variant(
        tmp_path,
        ("aileron: {Cld: -0.134, max: 15}", "aileron: {Cld: -0.134, max: 15, actuator: {lag: 0.1, delay: 0.05}}"),
    )
    independent = Independent(path)
    checks = _checks(path, tmp_path)
    assert checks[OSC].value == pytest.approx(independent.ratio()[0], abs=1e-7)
    adverse, proverse = independent.sideslip()
    assert checks[BETA].margin == pytest.approx(min(6 - adverse, 2 - proverse), abs=1e-6)


def _limits(rule, key, values, category="A"):
    return f"rules:\n  {rule}:\n    enabled: true\n    {key}:\n      {category}: {values}\n"


def test_every_level_of_the_ratio(tmp_path):
    ratio = Independent(NT33A).ratio()[0]
    for values, level in (
        ([ratio - 0.01, ratio - 0.02, None], 1),
        ([ratio + 0.01, ratio - 0.01, None], 2),
        ([ratio + 0.02, ratio + 0.01, None], 3),
        ([ratio + 0.03, ratio + 0.02, ratio + 0.01], 4),
    ):
        text = _limits(OSC, "min-ratio", json.dumps(values))
        check = _checks(NT33A, tmp_path, text=text)[OSC]
        assert check.level == level and check.passed is (level == 1)
        assert check.margin == pytest.approx(ratio - values[0], abs=1e-7)
    text = _limits(OSC, "min-ratio", json.dumps([ratio + 0.03, ratio + 0.02, ratio + 0.01]))
    check = _checks(NT33A, tmp_path, text=text, required_level=2)[OSC]
    assert check.margin == pytest.approx(-0.02, abs=1e-7) and "worse than Level 3" in check.message


def test_every_level_of_the_sideslip(tmp_path):
    adverse = Independent(NAVION).sideslip()[0]
    for values, level in (
        ([adverse + 1, adverse + 2, None], 1),
        ([adverse - 1, adverse + 1, None], 2),
        ([adverse - 2, adverse - 1, None], 3),
        ([adverse - 3, adverse - 2, adverse - 1], 4),
    ):
        check = _checks(NAVION, tmp_path, text=_limits(BETA, "max-adverse", json.dumps(values)))[BETA]
        assert check.level == level and check.passed is (level == 1)
        assert check.limit == values[min(level, 3) - 1 if level != 3 else 1]
        assert check.margin == pytest.approx(values[0] - adverse, abs=1e-6)


def test_a_required_level_without_a_limit_is_not_evaluated_with_the_reason(tmp_path):
    checks = _checks(NAVION, tmp_path, required_level=3)
    for rule_id, section in ((OSC, "§3.3.2.2"), (BETA, "§3.3.2.4")):
        check = checks[rule_id]
        assert check.passed is None and check.margin is None
        assert f"{section} sets no Level 3 limit" in check.message
    # a Level 3 limit in the configuration gates at Level 3
    check = _checks(NAVION, tmp_path, text=_limits(BETA, "max-adverse", "[1.0, 2.0, 3.0]"), required_level=3)[BETA]
    assert check.passed is False and check.margin == pytest.approx(3.0 - Independent(NAVION).sideslip()[0], abs=1e-6)


@pytest.mark.parametrize(
    ("old", "new", "reason"),
    [
        ("      aileron: {Cld: -0.134, max: 15}\n", "", "no control surface named 'aileron'"),
        ("aileron: {Cld: -0.134, max: 15}", "aileron: {Cld: -0.134}", "no max deflection"),
        ("aileron: {Cld: -0.134, max: 15}", "aileron: {Cmd: -0.01, max: 15}", "gives no lateral derivatives"),
        ("aileron: {Cld: -0.134, max: 15}", "aileron: {CYd: 0.01, max: 15}", "gives no roll acceleration"),
    ],
)
def test_not_evaluated_without_a_usable_aileron(old, new, reason, tmp_path):
    checks = _checks(_variant(tmp_path, (old, new)), tmp_path)
    for rule_id in (OSC, BETA):
        assert checks[rule_id].passed is None and checks[rule_id].margin is None
        assert reason in checks[rule_id].message


def test_controls_without_an_aileron_and_a_swept_point(tmp_path, run_cli):
    no_aileron = _variant(tmp_path, ("      aileron: {Cld: -0.134, max: 15}\n", ""))
    checks = _checks(no_aileron, tmp_path)
    assert all(
        checks[r].passed is None and "no control surface named 'aileron'" in checks[r].message for r in (OSC, BETA)
    )
    (tmp_path / "stabcheck.yaml").write_text(ENABLE)
    path = tmp_path / "swept.yaml"
    path.write_text(NAVION.read_text().replace("    CL: 0.41\n", "") + "    sweep:\n      V: [170, 180]\n")
    result = run_cli(
        "--profile",
        "mil-f-8785c",
        "--format",
        "json",
        "--category",
        "A",
        "--class",
        "I",
        "--all-points",
        path,
        cwd=tmp_path,
    )
    assert result.exit_code in (0, 1), result.stderr
    condition = json.loads(result.stdout)["files"][0]["conditions"][0]
    points = [{c["rule"]: c for c in point["checks"]} for point in condition["points"]]
    assert len(points) == 2
    for speed, point in zip((170, 180), points, strict=True):  # each point as the same condition written out
        alone = _variant(tmp_path, ("    CL: 0.41\n", ""), ("V: 176.0", f"V: {speed}.0"))
        checks = _checks(alone, tmp_path)
        for rule_id in (OSC, BETA):
            assert point[rule_id]["passed"] is checks[rule_id].passed is not None
            assert point[rule_id]["value"] == pytest.approx(checks[rule_id].value, rel=1e-9)
            assert point[rule_id]["margin"] == pytest.approx(checks[rule_id].margin, rel=1e-9)


@pytest.mark.parametrize("fmt", ["table", "json", "junit", "html"])
def test_every_format_shows_the_margin_and_the_level(fmt, tmp_path, run_cli):
    (tmp_path / "stabcheck.yaml").write_text(ENABLE)
    result = run_cli(
        "--config",
        tmp_path / "stabcheck.yaml",
        "--profile",
        "mil-f-8785c",
        "--format",
        fmt,
        "--category",
        "A",
        "--class",
        "I",
        NT33A,
    )
    assert result.exit_code == 1, result.stderr  # the NT-33A is Level 3 in roll-rate oscillation
    out = result.stdout
    for rule_id in (OSC, BETA):
        assert rule_id in out
    if fmt == "json":
        checks = {c["rule"]: c for c in json.loads(out)["files"][0]["conditions"][0]["checks"]}
        assert checks[OSC]["level"] == 3 and checks[OSC]["margin_unit"] == "-" and checks[OSC]["margin"] < 0
        assert checks[BETA]["level"] in (1, 2, 3) and checks[BETA]["margin_unit"] == "deg"
    elif fmt == "junit":
        cases = {c.get("name"): c for c in ET.fromstring(out).iter("testcase")}
        failing = next(c for name, c in cases.items() if OSC in name)
        assert failing.find("failure") is not None
        assert "value: 0.177" in failing.find("failure").text and "limit: 0.25" in failing.find("failure").text
    elif fmt == "html":
        row = out[out.index(f'data-rule="{OSC}"') :]
        row = row[: row.index("</tr>")]
        assert "<td>Level 3</td>" in row and "FAIL" in row
    elif fmt == "table":
        line = next(line for line in out.splitlines() if OSC in line)
        assert "L3" in line
