"""Configuration: shipped defaults, discovery, validation before any computation, overrides."""

import json
import shutil
from pathlib import Path

import pytest

from stabcheck import config, vocabulary
from stabcheck.rules import RULES

NAVION = Path(__file__).parent / "data" / "reference" / "navion-nelson.yaml"


@pytest.fixture
def project(tmp_path):
    """A project folder with the Navion (coefficients, so CLa is known) as Class I in Category B."""
    text = NAVION.read_text().replace("units: imperial\n", "units: imperial\nclass: I\n")
    text = text.replace("  - name: sea level 176 ft/s\n", "  - name: sea level 176 ft/s\n    category: B\n")
    (tmp_path / "aircraft").mkdir()
    (tmp_path / "aircraft" / "navion.yaml").write_text(text)
    return tmp_path


def rules_in(result) -> dict:

    checks = json.loads(result.stdout)["files"][0]["conditions"][0]["checks"]
    return {c["rule"]: c for c in checks}


def test_defaults_cover_every_registered_rule_and_the_notes_limits():
    data = config.defaults()
    assert set(data["rules"]) == {rule.id for rule in RULES}  # the safety check is not configurable
    assert tuple(data["profiles"]) == vocabulary.PROFILES
    # The notes' limits of SPEC section 3 live in the data file only.
    limits = {rule_id: data["rules"][rule_id]["limit"] for rule_id in data["profiles"]["notes"]}
    assert limits == {
        "phugoid-stable": 0.0,
        "short-period-stable": 0.0,
        "short-period-period": 1.25,
        "dutch-roll-not-divergent": 0.0,
        "dutch-roll-period": 1.25,
        "roll-damping": 0.0,
        "roll-subsidence-stable": 0.0,
        "spiral-time-to-double": 20.0,
    }


def _typed(value):
    """``value`` with the type of every scalar beside it, so 1 and 1.0 (or 0 and False) differ."""
    if isinstance(value, dict):
        return {k: _typed(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_typed(v) for v in value]
    return (type(value).__name__, value)


def test_shipped_defaults_are_the_yaml_1_2_reading_of_profiles_yaml():
    """config._defaults reads data/profiles.yaml with PyYAML's safe loader (YAML 1.1); it must get what the
    project's YAML 1.2 loader reads, value and type (a limit written ``1e6`` would be text to the safe loader),
    or a limit could change silently."""
    from stabcheck.io.yaml12 import load

    shipped = config._defaults().data
    assert _typed(shipped) == _typed(load(config._profiles_text()).data)
    assert shipped["rules"]["short-period-period"]["limit"] == 1.25 and shipped["profiles"]["notes"]


def test_yaml_config_found_upwards_overrides_a_limit(project, run_cli):
    (project / "stabcheck.yaml").write_text(
        "profile: mil-f-8785c\nrules:\n  mil-roll-mode:\n    max-time-constant: {B: {I: [0.1, 3.0, 10.0]}}\n"
    )
    result = run_cli("--format", "json", project / "aircraft" / "navion.yaml")
    assert result.exit_code == 1, result.stderr
    roll = rules_in(result)["mil-roll-mode"]
    assert roll["level"] == 2 and roll["passed"] is False  # tau_R 0.119 s > 0.1 s, <= 3.0 s
    assert "Level 1 needs τR ≤ 0.10 s" in roll["message"]


def test_pyproject_disables_a_rule_and_sets_required_level(project, run_cli):
    (project / "pyproject.toml").write_text(
        '[project]\nname = "x"\n\n[tool.stabcheck]\nprofile = "mil-f-8785c"\nrequired-level = 2\n\n'
        "[tool.stabcheck.rules]\nmil-roll-spiral = false\n"
    )
    result = run_cli("--format", "json", project / "aircraft")
    assert result.exit_code == 0, result.stderr
    rules = rules_in(result)
    assert "mil-roll-spiral" not in rules and "mil-dutch-roll" in rules


def test_config_option_and_command_line_win(project, run_cli):
    other = project / "strict.yaml"
    other.write_text("rules:\n  spiral-time-to-double: {limit: 1.0e6}\n  mil-dutch-roll: false\n")
    result = run_cli("--format", "json", "--config", other, "--profile", "notes", project / "aircraft")
    assert result.exit_code == 0  # the spiral is stable, so its limit does not bite
    rules = rules_in(result)
    assert set(rules) == set(config.defaults()["profiles"]["notes"])
    assert rules["spiral-time-to-double"]["limit"] == 1.0e6


def test_unknown_rule_id_is_rejected_before_any_computation(project, run_cli):
    (project / "stabcheck.yaml").write_text("rules:\n  mil-dutchroll: false\n")
    result = run_cli(project / "aircraft" / "does-not-exist.yaml")
    assert result.exit_code == 2
    assert result.stdout == ""
    assert "stabcheck.yaml:2:3: rules.mil-dutchroll: unknown rule id (did you mean mil-dutch-roll?)" in result.stderr


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "rules:\n  mil-spiral: {min-time-to-dubble: {B: [1, 2, 3]}}\n",
            "unknown option (did you mean min-time-to-double?)",
        ),
        ("rules:\n  mil-spiral: {min-time-to-double: {B: [1, 2]}}\n", "expected a list of 3 values"),
        (
            "rules:\n  mil-spiral: {min-time-to-double: {D: [1, 2, 3]}}\n",
            "rules.mil-spiral.min-time-to-double.D: unknown",
        ),
        ("rules:\n  short-period-period: {limit: fast}\n", "expected a number, found 'fast'"),
        ("required-level: 4\n", "expected one of 1, 2, 3"),
        ("profile: mil-8785\n", "expected one of notes, mil-f-8785c"),
        ("rulez: {}\n", "unknown key (did you mean rules?)"),
    ],
)
def test_invalid_configurations(tmp_path, text, expected):
    path = tmp_path / "stabcheck.yaml"
    path.write_text(text)
    with pytest.raises(config.ConfigError) as error:
        config.load_config(config_file=path)
    assert expected in str(error.value)


def test_config_error_exit_2_on_the_command_line(project, run_cli):
    (project / "stabcheck.yaml").write_text("rules: [1, 2]\n")
    result = run_cli(project / "aircraft")
    assert result.exit_code == 2 and result.stdout == ""
    assert "configuration error" in result.stderr and "expected a mapping of rule ids" in result.stderr


def test_class_and_category_from_the_command_line(tmp_path, run_cli):
    shutil.copy(NAVION, tmp_path / "navion.yaml")
    missing = run_cli("--profile", "mil-f-8785c", tmp_path / "navion.yaml")
    assert missing.exit_code == 2 and "needs the aircraft Class" in missing.stderr
    assert "needs the flight-phase Category" in missing.stderr
    result = run_cli(
        "--profile", "mil-f-8785c", "--class", "I", "--category", "B", "--format", "json", tmp_path / "navion.yaml"
    )
    assert result.exit_code == 0, result.stderr

    condition = json.loads(result.stdout)["files"][0]["conditions"][0]
    assert condition["level"] == 1 and all(c["level"] == 1 for c in condition["checks"])


def test_table_shows_the_level(tmp_path, run_cli):
    shutil.copy(NAVION, tmp_path / "navion.yaml")
    result = run_cli("--profile", "mil-f-8785c", "--class", "I", "--category", "C", tmp_path / "navion.yaml")
    assert "PASS L1  mil-phugoid" in result.stdout
    assert "Level 1" in result.stdout
