"""The command's gate behaviour of issue 10: walk errors, exclusions, stdin, "nothing was checked",
a closed pipe, Ctrl-C, --output safety, one file's crash, options a profile does not use."""

from __future__ import annotations

import os
import select
import signal
import stat
import subprocess
import sys
import time

from tests.conftest import DATA, REFERENCE, ROOT

B747 = REFERENCE / "etkin-747-cruise.yaml"
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "src")}


def test_a_walk_error_exits_2_naming_the_path(run_cli, tmp_path):
    (tmp_path / "a.yaml").write_text(B747.read_text())
    (tmp_path / "gone.yaml").symlink_to(tmp_path / "missing.yaml")
    result = run_cli(tmp_path)
    assert result.exit_code == 2
    assert f"{tmp_path / 'gone.yaml'}: dangling symbolic link (its target does not exist)" in result.stderr


def test_skipped_and_excluded_paths_are_counted_in_the_summary(run_cli, tmp_path):
    (tmp_path / "a.yaml").write_text(B747.read_text())
    (tmp_path / "ci.yml").write_text("name: ci\non: push\n")
    (tmp_path / "old").mkdir()
    (tmp_path / "old" / "b.yaml").write_text(B747.read_text())
    (tmp_path / ".git").mkdir()
    result = run_cli("--exclude", "old", tmp_path)
    assert result.exit_code == 0
    assert f"skipped: {tmp_path / 'ci.yml'}: not an aircraft file (no `stabcheck:` key)" in result.stderr
    assert "2 paths excluded" in result.stdout


def test_exclude_in_the_configuration(run_cli, tmp_path):
    (tmp_path / "stabcheck.yaml").write_text("exclude: [old]\n")
    (tmp_path / "a.yaml").write_text(B747.read_text())
    (tmp_path / "old").mkdir()
    (tmp_path / "old" / "b.yaml").write_text("stabcheck: 1\n")  # would fail: excluded, so exit 0
    assert run_cli(tmp_path).exit_code == 0


def test_stdin_dash_reads_one_file_reported_as_stdin(run_cli):
    result = run_cli("--format", "json", "-", input=B747.read_text())
    assert result.exit_code == 0, result.stderr
    assert '"path": "<stdin>"' in result.stdout


def test_nothing_checked_exits_2(run_cli, tmp_path):
    rules = ", ".join(
        f"{r}: false"
        for r in (
            "phugoid-stable",
            "short-period-stable",
            "short-period-period",
            "dutch-roll-not-divergent",
            "dutch-roll-period",
            "roll-damping",
            "roll-subsidence-stable",
            "spiral-time-to-double",
        )
    )
    (tmp_path / "stabcheck.yaml").write_text(f"rules: {{{rules}}}\n")
    (tmp_path / "a.yaml").write_text(B747.read_text())
    result = run_cli(tmp_path / "a.yaml")
    assert result.exit_code == 2
    assert "nothing was checked" in result.stderr


def test_closing_the_pipe_early_exits_141_quietly():
    files = [B747] * 80  # about 160 kB of tables, well over a pipe's 64 kB buffer: the writer meets the closed pipe
    pipeline = subprocess.run(
        f"{sys.executable} -m stabcheck {' '.join(map(str, files))} | head -1; echo ${{PIPESTATUS[0]}} >&2",
        shell=True,
        executable="/bin/bash",
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
        env=ENV,
    )
    assert pipeline.stderr.strip().splitlines()[-1] == "141"
    assert "Traceback" not in pipeline.stderr and "BrokenPipe" not in pipeline.stderr


def _wait_until_checking(process, timeout: float = 60.0) -> str:
    """Until the child (run with ``-X importtime``, which writes each import to stderr as it happens) has imported
    the check subcommand's module: that import is made inside the console script's ``main``, so stabcheck's
    interrupt handling is in place. (Before it, a Ctrl-C ends the interpreter's start-up by the signal itself,
    which a shell also reports as 130.)"""
    deadline = time.monotonic() + timeout
    seen = b""  # read from the pipe's descriptor itself: nothing is left in a buffer that select cannot see
    while time.monotonic() < deadline and b"stabcheck.cli.check" not in seen:
        ready, _, _ = select.select([process.stderr], [], [], 0.5)
        if ready:
            chunk = os.read(process.stderr.fileno(), 65536)
            if not chunk:
                break
            seen = seen[-200:] + chunk
    time.sleep(0.2)
    return seen.decode(errors="replace")  # the end of what was read (for a failure's message)


def test_ctrl_c_exits_130():
    process = subprocess.Popen(
        [sys.executable, "-X", "importtime", "-m", "stabcheck", *[str(B747)] * 2000],
        env=ENV,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    _wait_until_checking(process)
    process.send_signal(signal.SIGINT)
    _out, err = process.communicate(timeout=60)
    assert process.returncode == 130 and "Traceback" not in err
    assert "stabcheck: interrupted" in err  # the rest of stderr, after the imports read above


def test_output_never_replaces_an_input_file(run_cli, tmp_path):
    path = tmp_path / "a.yaml"
    path.write_text(B747.read_text())
    result = run_cli("--output", path, path)
    assert result.exit_code == 2 and path.read_text() == B747.read_text()
    assert "is one of the files being checked" in result.stderr


def test_output_never_replaces_a_fifo_and_uses_the_umask(run_cli, tmp_path):
    # A FIFO of our own as the target: never a system device, which an unfixed --output (running as root)
    # would replace with a regular file.
    fifo = tmp_path / "report.fifo"
    os.mkfifo(fifo)
    result = run_cli("--output", fifo, B747)
    assert result.exit_code == 2 and stat.S_ISFIFO(os.stat(fifo).st_mode)
    old = os.umask(0o022)
    try:
        out = tmp_path / "report.json"
        assert run_cli("--format", "json", "--output", out, B747).exit_code == 0
    finally:
        os.umask(old)
    assert oct(out.stat().st_mode & 0o777) == oct(0o644)


def test_one_files_crash_is_reported_for_it_and_the_others_are_checked(run_cli, monkeypatch, tmp_path):
    from stabcheck import engine

    real = engine.check_conditions

    def crash_on_navion(conditions, *args, **kwargs):
        if any(c.name.startswith("sea level") for c in conditions):
            raise RuntimeError("boom")
        return real(conditions, *args, **kwargs)

    monkeypatch.setattr(engine, "check_conditions", crash_on_navion)
    result = run_cli(B747, REFERENCE / "navion-nelson.yaml")
    assert result.exit_code == 3
    assert "Boeing 747-100" in result.stdout and "8 passed" in result.stdout
    assert "navion-nelson.yaml: internal error: RuntimeError: boom" in result.stderr


def test_class_with_a_profile_that_does_not_use_it_is_a_warning(run_cli):
    result = run_cli("--class", "IV", "--category", "A", "--required-level", "2", B747)
    assert result.exit_code == 0
    for option in ("--class", "--category", "--required-level"):
        assert f"warning: {option} is not used by profile notes" in result.stderr


def test_walk_error_as_github_annotation(run_cli, tmp_path):
    os.mkfifo(tmp_path / "pipe.yaml")
    (tmp_path / "a.yaml").write_text(B747.read_text())
    result = run_cli("--format", "github", tmp_path)
    assert result.exit_code == 2
    assert f"::error file={tmp_path / 'pipe.yaml'},title=stabcheck input error::" in result.stdout


def test_the_failing_fixture_still_fails(run_cli):
    """Not xfail: a guard that the wiring above keeps exit 1 for a failed rule."""
    assert run_cli(DATA / "failing-spiral.yaml").exit_code == 1
