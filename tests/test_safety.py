"""The safety check holds whatever a configuration enables (issue 22 item 3, docs/rules.md §3).

Each test builds the attack: a configuration that leaves on only rules that cannot see a divergent root. The
divergence itself is confirmed independently, by numpy's eigenvalues of the lateral A matrix that
``stabcheck export --format json`` writes, not by the checker's own roots.
"""

from __future__ import annotations

import csv
import io
import json

import numpy as np
import pytest

from stabcheck import config
from stabcheck.rules import REGISTRY, RULES, safety
from stabcheck.rules.inputs import RuleInputs
from stabcheck.rules.mil.levels import Grading, GradingStack
from tests import builders
from tests.conftest import ROOT

SPIRAL = ROOT / "aircraft" / "failing-spiral-divergence.yaml"
NAVION = ROOT / "aircraft" / "navion.yaml"
NOTES = config.defaults()["profiles"]["notes"]
MIL = config.defaults()["profiles"]["mil-f-8785c"]


def only(tmp_path, *enabled, profile="notes", **options) -> str:
    """A stabcheck.yaml in tmp_path that enables only ``enabled`` (rule -> extra options in ``options``)."""
    shipped = NOTES if profile == "notes" else MIL
    lines = [f"profile: {profile}", "rules:"]
    for rule in shipped:
        if rule not in enabled:
            lines.append(f"  {rule}: false")
    for rule in enabled:
        extra = "".join(f", {k}: {v}" for k, v in options.get(rule.replace("-", "_"), {}).items())
        lines.append(f"  {rule}: {{enabled: true{extra}}}")
    path = tmp_path / "stabcheck.yaml"
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def lateral_roots(run_cli, path) -> np.ndarray:
    """The lateral roots of the first condition, by numpy.linalg.eigvals of the exported A matrix."""
    result = run_cli("export", "--format", "json", path)
    assert result.exit_code == 0, result.stderr
    a = np.array(json.loads(result.stdout)["conditions"][0]["lateral"]["A"], float)
    return np.linalg.eigvals(a)


def checks(result) -> dict:
    document = json.loads(result.stdout)
    return {c["rule"]: c for c in document["files"][0]["conditions"][0]["checks"]}


def test_only_roll_damping_cannot_let_a_divergent_spiral_pass(run_cli, tmp_path):
    roots = lateral_roots(run_cli, SPIRAL)
    divergent = roots[roots.real > 0]
    assert len(divergent) == 1 and divergent[0].imag == 0  # one real divergent root: the spiral
    result = run_cli("--config", only(tmp_path, "roll-damping"), "--format", "json", SPIRAL)
    assert result.exit_code == 1, result.stdout
    by_rule = checks(result)
    assert set(by_rule) == {"roll-damping", "safety"}
    assert by_rule["roll-damping"]["passed"] is True
    safety = by_rule["safety"]
    assert safety["passed"] is False
    assert safety["value"] == pytest.approx(divergent[0].real, rel=1e-6)
    assert safety["margin"] == pytest.approx(-divergent[0].real, rel=1e-6)
    assert safety["margin_unit"] == "1/s" and safety["unit"] == "1/s"
    message = safety["message"]
    assert f"λ = {divergent[0].real:.4g} 1/s" in message
    assert "spiral (lateral)" in message and "spiral-time-to-double" in message


def test_the_default_configuration_fails_through_the_spiral_rule_alone(run_cli, tmp_path):
    shipped = tmp_path / "stabcheck.yaml"
    shipped.write_text("profile: notes\n")  # the shipped rules and limits
    result = run_cli("--config", shipped, "--format", "json", SPIRAL)
    assert result.exit_code == 1
    by_rule = checks(result)
    assert by_rule["spiral-time-to-double"]["passed"] is False
    assert "safety" not in by_rule  # the root is judged by its rule: no second failure
    assert set(by_rule) == set(NOTES)


@pytest.mark.parametrize("fmt", ["table", "junit", "github"])
def test_the_safety_check_is_in_every_report(run_cli, tmp_path, fmt):
    result = run_cli("--config", only(tmp_path, "roll-damping"), "--format", fmt, SPIRAL)
    assert result.exit_code == 1
    text = " ".join(result.stdout.split())  # the table wraps its messages
    assert "safety" in text and "spiral-time-to-double" in text


def test_the_safety_check_is_in_the_csv(run_cli, tmp_path):
    result = run_cli("--config", only(tmp_path, "roll-damping"), "--format", "csv", SPIRAL)
    assert result.exit_code == 1
    (row,) = csv.DictReader(io.StringIO(result.stdout))
    assert row["passed"] == "false" and row["failed_rules"] == "safety" and row["safety.passed"] == "false"
    assert float(row["safety.margin"]) < 0


def test_a_rule_of_another_mode_does_not_cover_the_divergent_root(run_cli, tmp_path):
    # dutch-roll-period judges the lateral motion but not the spiral: the spiral root is not covered by it.
    result = run_cli("--config", only(tmp_path, "dutch-roll-period"), "--format", "json", SPIRAL)
    assert result.exit_code == 1
    by_rule = checks(result)
    assert by_rule["dutch-roll-period"]["passed"] is True  # not failed in the root's name
    assert by_rule["safety"]["passed"] is False
    assert "spiral-time-to-double or mil-spiral" in by_rule["safety"]["message"]


def test_a_rule_of_another_motion_does_not_cover_the_divergent_root(run_cli, tmp_path):
    result = run_cli("--config", only(tmp_path, "phugoid-stable", "short-period-period"), "--format", "json", SPIRAL)
    assert result.exit_code == 1
    by_rule = checks(result)
    assert by_rule["safety"]["passed"] is False
    assert by_rule["phugoid-stable"]["passed"] is True and by_rule["short-period-period"]["passed"] is True


def test_the_mil_profile_with_only_the_roll_mode_rule(run_cli, tmp_path):
    result = run_cli(
        "--config", only(tmp_path, "mil-roll-mode", profile="mil-f-8785c"), "--class", "I", "--category", "B",
        "--format", "json", SPIRAL,
    )  # fmt: skip
    assert result.exit_code == 1
    assert checks(result)["safety"]["passed"] is False


def test_the_safety_check_cannot_be_disabled(run_cli, tmp_path):
    path = tmp_path / "stabcheck.yaml"
    path.write_text("rules:\n  safety: false\n")
    result = run_cli("--config", path, SPIRAL)
    assert result.exit_code == 2
    assert "safety" in result.stderr


@pytest.mark.parametrize("rule", [r.id for r in RULES])
def test_a_stable_aircraft_never_fails_the_safety_check(run_cli, tmp_path, rule):
    roots = lateral_roots(run_cli, NAVION)
    assert (roots.real < 0).all()
    profile = "notes" if rule in NOTES else "mil-f-8785c"
    result = run_cli(
        "--config", only(tmp_path, rule, profile=profile), "--class", "I", "--category", "B", "--format", "json",
        NAVION,
    )  # fmt: skip
    for condition in json.loads(result.stdout)["files"][0]["conditions"]:
        assert "safety" not in {c["rule"] for c in condition["checks"]}


def test_a_spiral_slower_than_its_limit_is_allowed(run_cli, tmp_path):
    roots = lateral_roots(run_cli, SPIRAL)
    doubling = np.log(2) / roots.real.max()  # 15.5 s
    assert 10 < doubling < 20
    path = only(tmp_path, "spiral-time-to-double", spiral_time_to_double={"limit": 10.0})
    result = run_cli("--config", path, "--format", "json", SPIRAL)
    assert result.exit_code == 0, result.stdout
    assert set(checks(result)) == {"spiral-time-to-double"}


def test_a_sweep_fails_at_its_divergent_grid_points(run_cli, tmp_path):
    # Clb from the published -0.074 (a stable spiral) to 0 (divergent), only roll-damping on.
    text = SPIRAL.read_text().replace(
        "      Cnr: -0.125\n", "      Cnr: -0.125\n    sweep:\n      coefficients.Clb: [-0.074, -0.02, 0.0]\n", 1
    )
    design = tmp_path / "sweep.yaml"
    design.write_text(text)
    divergent = {}
    for clb in (-0.074, -0.02, 0.0):
        point = tmp_path / f"point{clb}.yaml"
        point.write_text(SPIRAL.read_text().replace("Clb: 0.0 ", f"Clb: {clb} "))
        divergent[clb] = bool((lateral_roots(run_cli, point).real > 0).any())
    assert divergent[-0.074] is False and divergent[0.0] is True
    result = run_cli("--config", only(tmp_path, "roll-damping"), "--format", "json", design)
    assert result.exit_code == 1
    points = json.loads(result.stdout)["files"][0]["conditions"][0]["points"]
    assert len(points) == 3
    for point in points:
        clb = point["values"]["coefficients.Clb"]
        assert point["passed"] is not divergent[clb], point["name"]
        assert ("safety" in point["failed_rules"]) is divergent[clb]
    failed = run_cli("--config", only(tmp_path, "roll-damping"), "--format", "table", design)
    assert failed.exit_code == 1 and "safety" in failed.stdout


def _uncovered_spiral(owner_of_spiral=None):
    """RuleInputs of a one-row stack with a divergent spiral (tests/builders.py), its spiral root's owner
    replaced by ``owner_of_spiral`` (-1: unidentified) when given; and that root's index."""
    analysed = builders.analysis("spiral", [0.05])
    inputs = RuleInputs.from_stack(analysed)
    roots = inputs.roots["lateral"][0]
    (k,) = np.flatnonzero(roots.real > 0)
    assert np.isclose(roots[k], 0.05)
    if owner_of_spiral is not None:
        inputs.owner["lateral"][0, k] = owner_of_spiral
    return analysed, inputs


def _safety_check(analysed, inputs, verdicts):
    v = safety.RULE.evaluate_stack(inputs, safety.RULE, {}, None, verdicts)
    return v.check(0, analysed.view(0), {}, Grading())


def test_an_unidentified_divergent_root_is_covered_only_by_a_failing_check_of_its_motion():
    analysed, inputs = _uncovered_spiral(owner_of_spiral=-1)
    grading = GradingStack.of([Grading()])
    options = config.defaults()["rules"]
    lateral = [REGISTRY[r].evaluate_stack(inputs, REGISTRY[r], options[r], grading) for r in ("dutch-roll-period",)]
    modeless = [REGISTRY[r].evaluate_stack(inputs, REGISTRY[r], options[r], grading) for r in ("roll-damping",)]
    check = _safety_check(analysed, inputs, modeless)  # roll-damping judges no mode
    assert check.passed is False and check.value == pytest.approx(0.05)
    assert check.message.startswith("unidentified root λ = 0.05 1/s (lateral) is divergent"), check.message
    lateral[0].passed[:] = 0  # a failing check of the lateral motion covers an unidentified lateral root
    assert _safety_check(analysed, inputs, lateral).passed is True


def test_no_rule_at_all_still_fails_the_divergent_root():
    analysed, inputs = _uncovered_spiral()
    check = _safety_check(analysed, inputs, [])
    assert check.passed is False and check.margin == pytest.approx(-0.05) and check.margin_unit == "1/s"
    assert "of the spiral (lateral)" in check.message


def test_uncertainty_fails_on_the_samples_that_diverge(run_cli, tmp_path):
    # The nominal Navion is stable; a wide Clb uncertainty makes part of the samples' spirals divergent. With
    # only roll-damping on, P(safety) is what fails the point (the nominal point reports no safety check).
    text = (ROOT / "aircraft" / "navion-uncertain.yaml").read_text()
    text = text.replace("samples: 10000", "samples: 300").replace("Clb: {relative: 0.7}", "Clb: {relative: 1.5}")
    design = tmp_path / "uncertain.yaml"
    design.write_text(text)
    result = run_cli("--config", only(tmp_path, "roll-damping"), "--format", "json", design)
    assert result.exit_code == 1, result.stdout
    (point,) = json.loads(result.stdout)["files"][0]["conditions"][0]["points"]
    assert point["passed"] is False and "safety" in point["failed_rules"]
