"""Shared test helpers: paths to the test data and the command run in-process (``run_cli``)."""

from __future__ import annotations

import contextlib
import os
import signal
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest
from click.testing import CliRunner

import stabcheck.cli

DATA = Path(__file__).parent / "data"
REFERENCE = DATA / "reference"
ROOT = Path(__file__).parent.parent

# The configurations the tests write are writable by their owner only, whatever the runner's umask (a group-writable
# one, under umask 002, is refused: stabcheck.config.refuse_unsafe).
os.umask(0o022)


def nonempty(items, what: str) -> list:
    """``items`` as a list, asserting there is at least one: a case list built from a glob must not be empty,
    or its parametrized test would pass by running nothing."""
    items = list(items)
    assert items, f"no {what} found: the test would check nothing"
    return items


@dataclass(frozen=True)
class Ran:
    """One run of the command: its exit status and what it wrote, as bytes and as text (UTF-8, CRLF read
    as LF, as a subprocess read in text mode gives it)."""

    exit_code: int
    stdout_bytes: bytes
    stderr_bytes: bytes

    @property
    def stdout(self) -> str:
        return self.stdout_bytes.decode("utf-8", "replace").replace("\r\n", "\n")

    @property
    def stderr(self) -> str:
        return self.stderr_bytes.decode("utf-8", "replace").replace("\r\n", "\n")


def exit_status(exc: SystemExit) -> tuple[int, str]:
    """The status the interpreter gives a process that ends with ``exc``, and what it prints on stderr:
    None is 0, a number is itself, anything else is printed and is 1."""
    if exc.code is None:
        return 0, ""
    if isinstance(exc.code, int):
        return exc.code, ""
    return 1, f"{exc.code}\n"


def run_command(*args, input=None, env=None, cwd=None) -> Ran:
    """The console script (``stabcheck.cli.main``, what ``stabcheck`` and ``python -m stabcheck`` call) run
    in this process with ``sys.argv`` set: stdin, stdout and stderr in memory (bytes underneath, UTF-8),
    ``env`` laid over os.environ (None removes a name), ``cwd`` the working folder, all restored afterwards.
    The SystemExit that ends the run gives the exit code, as the interpreter reads it; an exception that
    escapes main() (the real program's traceback and exit 1) fails the test with its traceback.

    Runs where the process itself is tested (signals, a closed pipe, what a run imports, a FIFO that
    could block, the console script) use a subprocess instead."""
    try:
        runner = CliRunner(mix_stderr=False)
    except TypeError:  # click >= 8.2 keeps them apart by default
        runner = CliRunner()
    with pytest.MonkeyPatch.context() as patch, runner.isolation(input=input, env=env) as streams:
        if cwd is not None:
            patch.chdir(cwd)
        patch.setattr(sys, "argv", ["stabcheck", *map(str, args)])
        code, said = 0, ""
        try:
            stabcheck.cli.main()
        except SystemExit as exc:
            code, said = exit_status(exc)
        sys.stdout.flush()
        sys.stderr.write(said)
        sys.stderr.flush()
        out, err = streams[0].getvalue(), streams[1].getvalue()
    return Ran(code, out, err)


class Hung(BaseException):
    """Raised by ``within`` when its time is up. A BaseException, so neither the command's guard (which turns an
    Exception into exit 3) nor an ``except Exception`` in the code under test can swallow it."""


@contextlib.contextmanager
def within(seconds: float):
    """Fail (raise Hung) when the block takes longer than ``seconds`` of wall time: an in-process run that would
    block (on a FIFO, say) fails the test instead of hanging the suite. SIGALRM interrupts a blocking system call
    such as opening a FIFO that has no reader; Unix only, in the main thread, as pytest runs the tests."""

    def expired(_signum, _frame):
        raise Hung(f"still running after {seconds} s: it would have blocked")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


@pytest.fixture
def run_cli():
    """run_cli(*args, input=None, env=None, cwd=None) -> Ran: the command run in-process (run_command)."""
    return run_command


def spy_on_figures(patch: pytest.MonkeyPatch) -> list:
    """Make stabcheck.plots.plot_command.figure_for record what it returns (the Figure and the plotting
    functions' dicts) in the list returned, the real function still drawing the picture."""
    from stabcheck.plots import plot_command

    calls = []
    real = plot_command.figure_for

    def spy(results, kind, options):
        out = real(results, kind, options)
        calls.append(out)
        return out

    patch.setattr(plot_command, "figure_for", spy)
    return calls


@pytest.fixture
def drawn(monkeypatch):
    """What stabcheck.plots.plot_command.figure_for returned during the test (spy_on_figures)."""
    return spy_on_figures(monkeypatch)


@dataclass(frozen=True)
class Drawn:
    """One picture command's run: what it said (Ran), the picture file and what figure_for returned."""

    ran: Ran
    picture: Path
    figure: object
    drawn: object


@pytest.fixture(scope="session")
def nt33a_response(tmp_path_factory) -> Drawn:
    """``stabcheck plot --kind response aircraft/nt33a-approach.yaml -o response.png``, run once for the session:
    a response picture is seconds of work, and the tests that read it (test_plot_expected, test_plot_cli) only
    read the figure and the file."""
    picture = tmp_path_factory.mktemp("response") / "response.png"
    with pytest.MonkeyPatch.context() as patch:
        calls = spy_on_figures(patch)
        ran = run_command("plot", "--kind", "response", ROOT / "aircraft" / "nt33a-approach.yaml", "-o", picture)
    assert ran.exit_code == 0 and len(calls) == 1, ran.stderr
    return Drawn(ran, picture, *calls[0])
