"""The command as a process, end to end on the shipped examples: the installed console script and
``python -m stabcheck`` give the exit code and the bytes that the suite's in-process run (tests/conftest.py
run_command, which calls the same ``stabcheck.cli.main``) gives, so the in-process runs are the program; and
what only a process shows: an ASCII-only stdout (PYTHONIOENCODING=ascii) still gets the report's UTF-8.

The other process-level tests stay beside what they test: a closed pipe and Ctrl-C (test_gate_cli), SIGTERM
and a file-size limit during a write (test_attacks_writers), what a run or an import loads (test_stack,
test_api, test_plots), matplotlib hidden (test_plot_cli_no_matplotlib). A FIFO target or input runs in-process
under a time limit (conftest.within), which fails a run that would block instead of hanging the suite.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT, run_command

# A fixed width, so that a terminal the suite runs in does not change the table of one run and not the other.
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "COLUMNS": "100"}
SCRIPT = Path(sys.executable).with_name("stabcheck")  # the console script pip installs beside the interpreter

# A process start is about a second of CPU: one case of each exit code in the default run, the others slow.
SLOW = pytest.mark.slow
CASES = [
    pytest.param(["aircraft/boeing-747-cruise.yaml"], 0, id="table-passes", marks=SLOW),
    pytest.param(["--format", "json", "aircraft/navion.yaml"], 0, id="json-passes"),
    pytest.param(["aircraft/failing-spiral-divergence.yaml"], 1, id="table-fails"),
    pytest.param(["--format", "github", "aircraft/failing-short-period-pio.yaml"], 1, id="github-fails", marks=SLOW),
    pytest.param(["aircraft/no-such-file.yaml"], 2, id="missing-file"),
    pytest.param(["--format", "nope", "aircraft/navion.yaml"], 2, id="usage-error", marks=SLOW),
]


def process(command: list[str], args: list[str], env=ENV) -> subprocess.CompletedProcess:
    return subprocess.run(
        [*command, *args], cwd=ROOT, env=env, stdin=subprocess.DEVNULL, capture_output=True, timeout=120, check=False
    )


@pytest.mark.skipif(not SCRIPT.exists(), reason=f"the console script is not installed beside {sys.executable}")
@pytest.mark.parametrize(("args", "code"), CASES)
def test_the_console_script_gives_what_the_in_process_run_gives(args, code):
    ran = process([str(SCRIPT)], args)
    inside = run_command(*args, cwd=ROOT, env={"COLUMNS": "100"})
    assert (ran.returncode, inside.exit_code) == (code, code), ran.stderr
    assert ran.stdout == inside.stdout_bytes and ran.stderr == inside.stderr_bytes
    assert b"Traceback" not in ran.stderr


def test_python_m_stabcheck_is_the_console_script():
    args = ["aircraft/failing-spiral-divergence.yaml"]
    ran = process([sys.executable, "-m", "stabcheck"], args)
    inside = run_command(*args, cwd=ROOT, env={"COLUMNS": "100"})
    assert ran.returncode == inside.exit_code == 1
    assert ran.stdout == inside.stdout_bytes and ran.stderr == inside.stderr_bytes


def test_an_ascii_only_stdout_gets_the_reports_utf8():
    """The table holds Greek letters (λ, ζ, ρ): a stream that cannot encode them is written the UTF-8 bytes, as
    click.echo does, never a UnicodeEncodeError. (No COLUMNS: such a table is drawn 80 wide, whatever COLUMNS.)"""
    args = ["aircraft/navion.yaml"]
    env = {name: value for name, value in ENV.items() if name != "COLUMNS"}
    plain = process([sys.executable, "-m", "stabcheck"], args, env=env)
    ascii_only = process([sys.executable, "-m", "stabcheck"], args, env={**env, "PYTHONIOENCODING": "ascii"})
    assert plain.returncode == ascii_only.returncode == 0, ascii_only.stderr
    assert "ζ".encode() in plain.stdout and ascii_only.stdout == plain.stdout and ascii_only.stderr == b""
