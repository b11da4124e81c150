"""Extending stabcheck the documented way: a rule is one declaration plus its limit in the profile data.

The rule added here (a phugoid damped-period limit, reusing the notes' shared period test) is not one of
stabcheck's; it stands for a newcomer's. It must then appear in the table, the JSON and the JUnit report.
"""

from __future__ import annotations

import copy
import json
import xml.etree.ElementTree as ET

import pytest

from stabcheck import config, rules
from stabcheck.io.yaml12 import Document
from stabcheck.rules.base import Rule
from stabcheck.rules.notes import damped_period, damped_period_message
from stabcheck.vocabulary import PHUGOID
from tests.conftest import ROOT

NAVION = ROOT / "aircraft" / "navion.yaml"
# The Navion's phugoid period is 2π/0.213 = 29.5 s (Nelson 1998, example 4.3: λ = −0.0171 ± 0.213j): a 60 s
# limit fails, a 10 s limit passes.
RULE = Rule(
    "phugoid-period",
    PHUGOID,
    "s",
    "a newcomer's rule",
    "damped phugoid period ≥ limit",
    damped_period,
    damped_period_message,
)


@pytest.fixture
def with_rule(monkeypatch):
    """RULE declared and registered, with its limit in the shipped defaults and listed in profile notes."""

    def install(limit: float) -> None:
        data = copy.deepcopy(config.defaults())
        data["rules"][RULE.id] = {"limit": limit}
        data["profiles"]["notes"].append(RULE.id)
        monkeypatch.setattr(config, "_defaults", lambda: Document(data, {}))
        monkeypatch.setitem(rules.REGISTRY, RULE.id, RULE)

    return install


def test_the_added_rule_fails_in_table_json_and_junit(with_rule, run_cli):
    with_rule(60.0)
    table = run_cli(NAVION)
    assert table.exit_code == 1
    assert "FAIL  phugoid-period" in table.stdout and "< 60 s" in table.stdout
    report = json.loads(run_cli("--format", "json", NAVION).stdout)
    check = {c["rule"]: c for c in report["files"][0]["conditions"][0]["checks"]}["phugoid-period"]
    assert check["passed"] is False and check["limit"] == 60.0 and check["unit"] == "s"
    assert check["margin"] == pytest.approx(2 * 3.141592653589793 / 60.0 - 2 * 3.141592653589793 / check["value"])
    junit = ET.fromstring(run_cli("--format", "junit", NAVION).stdout)
    case = next(c for c in junit.iter("testcase") if c.get("name") == "phugoid-period")
    assert case.find("failure") is not None


def test_the_added_rule_passes_with_a_looser_limit(with_rule, run_cli):
    with_rule(10.0)
    result = run_cli("--format", "json", NAVION)
    assert result.exit_code == 0
    checks = json.loads(result.stdout)["files"][0]["conditions"][0]["checks"]
    assert {c["rule"]: c["passed"] for c in checks}["phugoid-period"] is True
