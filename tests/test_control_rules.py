"""The rules that simulate a control input (rules.base.Rule.needs_controls: mil-roll-performance in the
mil-f-8785c profile, cs-23-rate-of-roll in cs-23) and files without control surfaces.

A condition with no control surface at all (no ``controls`` block, none from AVL) is checked exactly as before
the rules joined the profiles: every report of every shipped example, in every format, is byte-identical to
the report under the profile's rule list without those rules (the lists of data/profiles.yaml before them). A
file with an aileron shows the rules in the table, JSON, JUnit and HTML reports.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml

import stabcheck
from stabcheck import config
from stabcheck.io.aircraft_file import load_file
from stabcheck.report import RenderOptions, render
from stabcheck.rules import REGISTRY
from tests.conftest import REFERENCE, ROOT, nonempty

SHIPPED = nonempty(
    sorted(p.relative_to(ROOT).as_posix() for p in [*ROOT.glob("aircraft/*.yaml"), *ROOT.glob("aircraft/avl/*.yaml")]),
    "shipped examples",
)
CONTROL_RULES = {
    "mil-f-8785c": ("mil-roll-performance", "mil-roll-rate-oscillation", "mil-sideslip-excursion"),
    "cs-23": ("cs-23-rate-of-roll",),
}
FORMATS = ("table", "json", "junit", "html", "csv", "github")
NAVION_CONTROLS = REFERENCE / "controls" / "navion-nelson-controls.yaml"


def test_the_control_rules_are_in_their_profiles_and_only_they_need_controls():
    profiles = config.defaults()["profiles"]
    for profile, rules in CONTROL_RULES.items():
        for rule in rules:
            assert rule in profiles[profile] and REGISTRY[rule].needs_controls
    assert {r for r, rule in REGISTRY.items() if rule.needs_controls} == {r for v in CONTROL_RULES.values() for r in v}
    assert not any(REGISTRY[r].needs_controls for r in profiles["notes"] + profiles["cs-25"])


def _reports(path: str, cfg: config.Config) -> dict:
    grading = {"aircraft_class": "I", "category": "B"} if cfg.profile == "mil-f-8785c" else {}
    report = stabcheck.check([path], config=cfg, no_config=True, **grading)
    options = RenderOptions(profile=cfg.profile, width=120)
    return {fmt: render(fmt, report.files, options) for fmt in FORMATS} | {"exit": str(report.exit_code)}


@pytest.mark.parametrize("profile", sorted(CONTROL_RULES))
@pytest.mark.parametrize("path", SHIPPED)
def test_a_file_without_controls_is_checked_exactly_as_before(path, profile, monkeypatch):
    monkeypatch.chdir(ROOT)
    assert not any(c.controls for c in load_file(path).conditions)  # the case this guards
    full = config.default_config(profile)
    before = config.Config(profile, {r: o for r, o in full.rules.items() if not REGISTRY[r].needs_controls})
    assert len(before.rules) == len(full.rules) - len(CONTROL_RULES[profile])
    now, then = _reports(path, full), _reports(path, before)
    for fmt in now:
        assert now[fmt] == then[fmt], (path, fmt)
        assert not any(rule in now[fmt] for rule in CONTROL_RULES[profile])


@pytest.mark.parametrize(("profile", "grading"), [("mil-f-8785c", ["--class", "I", "--category", "A"]), ("cs-23", [])])
@pytest.mark.parametrize("fmt", ["table", "json", "junit", "html"])
def test_a_file_with_an_aileron_shows_the_rule_in_every_format(profile, grading, fmt, run_cli):
    result = run_cli("--profile", profile, *grading, "--format", fmt, "--no-config", str(NAVION_CONTROLS))
    assert result.exit_code in (0, 1), result.stderr
    for rule in CONTROL_RULES[profile]:
        assert rule in result.stdout
    if fmt == "json":
        checks = {c["rule"]: c for c in json.loads(result.stdout)["files"][0]["conditions"][0]["checks"]}
        check = checks[CONTROL_RULES[profile][0]]  # the roll performance: a time to bank
        assert check["passed"] is not None and check["value"] > 0 and check["margin_unit"] == "s"
        assert check["margin"] == pytest.approx(check["limit"] - check["value"]) or profile == "mil-f-8785c"
        assert "aileron step 15°" in check["message"]
        if profile == "mil-f-8785c":
            assert check["level"] in (1, 2, 3, 4)


def test_controls_without_an_aileron_give_the_rules_not_evaluated_with_the_reason(tmp_path):
    path = tmp_path / "navion-no-aileron.yaml"
    path.write_text(Path(NAVION_CONTROLS).read_text().replace("      aileron: {Cld: -0.134, max: 15}\n", ""))
    for profile, rules in CONTROL_RULES.items():
        grading = {"aircraft_class": "I", "category": "A"} if profile == "mil-f-8785c" else {}
        report = stabcheck.check([path], config=config.default_config(profile), no_config=True, **grading)
        checks = {c.rule: c for c in report.files[0].conditions[0].checks}
        for rule in rules:
            assert checks[rule].passed is None and "no control surface named 'aileron'" in checks[rule].message


# --- swept and uncertain points: the control surfaces reach them (envelope.points.build_points) ---
SPEEDS = "Vmin: 100.0\nVo_min: 110.0\nVo_max: 300.0\nVmax: 350.0\n"  # [ft/s]: Class IV ranges across the sweep


def _swept_file(tmp_path, sweep: str, extra: str = "") -> Path:
    """The Navion with controls (imperial), swept by ``sweep`` (the level-flight CL recomputed at each point)."""
    text = NAVION_CONTROLS.read_text().replace("units: imperial\n", "units: imperial\n" + extra)
    text = text.replace("    CL: 0.41\n", "").replace("    rho: 0.002378\n", "    altitude: 0\n")
    path = tmp_path / "navion-swept.yaml"
    path.write_text(text.replace("    V: 176.0\n", "    V: 176.0\n    sweep:\n" + sweep))
    return path


def _by_hand(path: Path, tmp_path, names, values) -> Path:
    """The swept condition at one point written out as a file of its own (PyYAML, the sweep dropped)."""
    from stabcheck.envelope.grid import apply_point

    data = yaml.safe_load(path.read_text())
    data["conditions"] = [apply_point(data["conditions"][0], names, values)]
    out = tmp_path / "point.yaml"
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    return out


@pytest.mark.parametrize(
    ("profile", "aircraft_class", "sweep", "extra"),
    [
        ("mil-f-8785c", "I", "      V: [150.0, 200.0, 260.0]\n      altitude: [0, 8000]\n", ""),
        ("mil-f-8785c", "IV", "      V: [120.0, 200.0, 260.0]\n", SPEEDS),  # ranges VL, M, H: the speeds reach them
        ("cs-23", None, "      mass.W: [2400.0, 2750.0, 6500.0]\n", ""),  # the weight in lb: the units reach them
    ],
)
def test_a_swept_points_roll_equals_the_point_written_out_and_loaded(profile, aircraft_class, sweep, extra, tmp_path):
    rule = CONTROL_RULES[profile][0]
    grading = {"aircraft_class": aircraft_class, "category": "A"} if aircraft_class else {}
    cfg = config.default_config(profile)
    path = _swept_file(tmp_path, sweep, extra)
    report = stabcheck.check([path], config=cfg, no_config=True, **grading)
    assert report.files[0].error is None, report.files[0].error
    points = report.files[0].conditions[0].envelope.points
    assert len(points) >= 3
    seen = set()
    for k in range(len(points)):
        point = points[k]
        names, values = tuple(point.values), tuple(point.values.values())
        swept = point.check(rule)
        alone = stabcheck.check([_by_hand(path, tmp_path, names, values)], config=cfg, no_config=True, **grading)
        expected = {c.rule: c for c in alone.files[0].conditions[0].checks}[rule]
        assert swept.passed is expected.passed is not None, (swept.message, expected.message)
        assert swept.value == pytest.approx(expected.value, rel=1e-12, abs=0)
        assert swept.limit == pytest.approx(expected.limit, rel=1e-12, abs=0)
        assert swept.margin == pytest.approx(expected.margin, rel=1e-12, abs=1e-12)
        assert swept.level == expected.level
        assert swept.message.split(":")[0] == expected.message.split(":")[0]
        seen.add(re.search(r"speed range (\w+)", swept.message)[1] if aircraft_class == "IV" else swept.limit)
    assert seen == {"VL", "M", "H"} if aircraft_class == "IV" else len(seen) >= 2  # the ranges, the weights' limits


def test_a_swept_file_without_controls_has_no_control_rule_at_its_points(monkeypatch):
    monkeypatch.chdir(ROOT)
    report = stabcheck.check(["aircraft/navion-envelope.yaml"], config=config.default_config("cs-23"), no_config=True)
    envelope = report.files[0].conditions[0].envelope
    assert "cs-23-rate-of-roll" not in envelope.rules
    assert all(envelope.points[k].check("cs-23-rate-of-roll") is None for k in range(len(envelope.points)))


def test_an_uncertain_conditions_samples_are_rolled_as_the_samples_written_out(tmp_path):
    """P(pass) of mil-roll-performance over 40 samples of Clp (±30 %) equals the count over the same samples (the
    run's seeded draws, envelope.sampling.draw_chunk) each written out as a file and checked on its own."""
    from stabcheck.envelope.grid import apply_point
    from stabcheck.envelope.sampling import draw_chunk
    from stabcheck.io.envelope_paths import Context, nominal_values

    rule = CONTROL_RULES["mil-f-8785c"][0]
    text = NAVION_CONTROLS.read_text().replace(
        "    V: 176.0\n",
        "    V: 176.0\n    uncertainty:\n      samples: 40\n      seed: 3\n      coefficients.Clp: {relative: 0.3}\n",
    )
    path = tmp_path / "navion-uncertain-controls.yaml"
    path.write_text(text)
    cfg = config.default_config("mil-f-8785c", required_level=2)  # Level 2: 60° in 1.7 s, about the nominal's time
    grading = {"aircraft_class": "I", "category": "A"}
    report = stabcheck.check([path], config=cfg, no_config=True, **grading)
    probability = report.files[0].conditions[0].envelope.points[0].probability[rule]
    data = yaml.safe_load(text)
    raw = data["conditions"][0]
    spec = load_file(path).conditions[0].envelope.envelope.uncertainty
    nominal = nominal_values(apply_point(raw, (), ()), spec.names, Context("imperial", data["mass"], data["reference"]))
    drawn, _ = draw_chunk(spec, nominal, spec.seed, 0, spec.samples)
    passes = 0
    for k in range(spec.samples):
        values = [float(drawn[n][k]) for n in spec.names]
        data["conditions"] = [apply_point(raw, spec.names, values)]
        one = tmp_path / "sample.yaml"
        one.write_text(yaml.safe_dump(data, sort_keys=False))
        alone = stabcheck.check([one], config=cfg, no_config=True, **grading)
        check = {c.rule: c for c in alone.files[0].conditions[0].checks}[rule]
        assert check.passed is not None, check.message
        passes += bool(check.passed)
    assert 0 < passes < spec.samples  # the samples straddle the limit: the count can tell
    assert (probability.passes, probability.n) == (passes, spec.samples)
