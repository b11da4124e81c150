"""The public Python API (README, "Python API"): the example runs, and __all__ is exactly the API."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest

import stabcheck
from tests.conftest import ROOT

EXPECTED_ALL = {
    "load",
    "analyse",
    "check",
    "InputError",
    "ConfigError",
    "Aircraft",
    "FlightCondition",
    "ConditionAnalysis",
    "ModeResult",
    "AsymptoticResult",
    "Characteristics",
    "Check",
    "Report",
    "FileResult",
    "ConditionResult",
}


def test_all_lists_exactly_the_api():
    assert set(stabcheck.__all__) == EXPECTED_ALL
    for name in stabcheck.__all__:
        assert getattr(stabcheck, name) is not None


def test_readme_example_runs_and_prints_what_it_says():
    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## Python API") : readme.index("## Development")]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    result = subprocess.run(
        [sys.executable, "-c", code],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
        env={"PYTHONPATH": str(ROOT / "src"), "PATH": "/usr/bin:/bin"},
    )
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0] == "True 0" and lines[1] == "0.696"
    assert float(lines[2]) == pytest.approx(2 * 3.141592653589793 / 0.947, rel=2e-3)  # Etkin & Reid: ωd 0.947


def test_check_equals_the_command(run_cli):
    path = ROOT / "aircraft" / "navion.yaml"
    report = stabcheck.check([str(path)])
    assert json.loads(report.to_json()) == json.loads(run_cli("--format", "json", path).stdout)


def test_load_raises_input_error_with_the_commands_problems(tmp_path, run_cli):
    bad = tmp_path / "bad.yaml"
    bad.write_text((ROOT / "aircraft" / "navion.yaml").read_text().replace("Cma:", "Cmaa:"))
    with pytest.raises(stabcheck.InputError) as raised:
        stabcheck.load(bad)
    assert str(raised.value) in run_cli(bad).stderr
    assert re.search(r"bad\.yaml:\d+:\d+: conditions\[0\]\.coefficients\.Cmaa: unknown key", str(raised.value))


def test_import_is_light():
    code = "import sys, stabcheck; print(sorted(m for m in ('numpy', 'yaml', 'click', 'rich') if m in sys.modules))"
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
        env={"PYTHONPATH": str(ROOT / "src")},
    )
    assert out.stdout.strip() == "[]"
