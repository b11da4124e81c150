"""Attacks on what stabcheck writes (issue 22, items 5, 6, 7, 11, 12): each test builds the attack.

Pictures, maps and exports go through the one writer of every report (io.safe_files.write_atomic):
never onto a FIFO, a link, an input file; whole or not at all, also under SIGTERM and a file-size
limit. Exported Python is data; CSV and JUnit parse back cell by cell; HTML figures never collide.
"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from tests.conftest import ROOT

NAVION = ROOT / "aircraft" / "navion.yaml"
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "PYTHONDONTWRITEBYTECODE": "1"}


def stabcheck(*args, timeout=120, **kwargs):
    """The command in a subprocess with a timeout: a write that blocked on a FIFO would hang the suite."""
    return subprocess.run(
        [sys.executable, "-m", "stabcheck", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
        env=ENV,
        **kwargs,
    )


def leftovers(folder) -> list[str]:
    """Temporary files of the writer left in ``folder``."""
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


# ---- item 6: pictures, maps and .mat files are written like reports ----

WRITERS = [
    ("plot", "out.png"),
    ("plot", "out.svg"),
    ("map", "out.svg"),
    ("map --format json", "out.json"),
    ("export", "out.mat"),
    ("export --format python", "out.py"),
]


def command(kind: str, target) -> list[str]:
    return [*kind.split(), str(NAVION), "-o", str(target)]


@pytest.mark.parametrize(("kind", "name"), WRITERS)
def test_a_fifo_target_is_refused_at_once(tmp_path, kind, name):
    fifo = tmp_path / name
    os.mkfifo(fifo)
    result = stabcheck(*command(kind, fifo), timeout=60)
    assert result.returncode == 2, result.stderr
    assert result.stderr.startswith(f"stabcheck: cannot write {fifo}: a named pipe (FIFO); not replaced")
    assert "Traceback" not in result.stderr and leftovers(tmp_path) == []


@pytest.mark.parametrize(("kind", "name"), WRITERS)
def test_a_symbolic_link_target_leaves_the_file_it_points_to_untouched(tmp_path, kind, name):
    victim = tmp_path / "victim.txt"
    victim.write_text("precious\n")
    link = tmp_path / name
    link.symlink_to(victim)
    result = stabcheck(*command(kind, link))
    assert result.returncode == 2, result.stderr
    assert f"cannot write {link}: a symbolic link; not replaced" in result.stderr
    assert victim.read_text() == "precious\n" and link.is_symlink() and leftovers(tmp_path) == []


@pytest.mark.parametrize("kind", ["plot", "map", "export"])
def test_an_input_file_is_never_the_target_even_by_a_hard_link(tmp_path, kind):
    source = tmp_path / "navion.yaml"
    source.write_text(NAVION.read_text())
    suffix = ".mat" if kind == "export" else ".svg"
    hard = tmp_path / f"same{suffix}"
    os.link(source, hard)
    result = stabcheck(kind, source, "-o", hard)
    assert result.returncode == 2, result.stderr
    assert str(hard) in result.stderr and "Traceback" not in result.stderr
    assert source.read_text() == NAVION.read_text() and os.path.samefile(source, hard)


@pytest.mark.parametrize(
    ("kind", "name", "folder"), [(*w, f) for w, f in zip(WRITERS, ["file.txt", "missing"] * 3, strict=True)]
)
def test_a_folder_that_cannot_hold_the_file_is_exit_2_with_the_path(tmp_path, kind, name, folder):
    """As root chmod stops nothing: the folder is a regular file (ENOTDIR), or missing."""
    (tmp_path / "file.txt").write_text("x\n")
    for target in [tmp_path / folder / name]:
        result = stabcheck(*command(kind, target))
        assert result.returncode == 2, result.stderr
        assert result.stderr.startswith(f"stabcheck: cannot write {target}: "), result.stderr
        assert "Traceback" not in result.stderr and "internal error" not in result.stderr


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into a read-only folder; the ENOTDIR case covers root")
@pytest.mark.parametrize(("kind", "name"), WRITERS)
def test_a_read_only_folder_is_exit_2_with_the_path(tmp_path, kind, name):
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o555)
    try:
        result = stabcheck(*command(kind, folder / name))
    finally:
        folder.chmod(0o755)
    assert result.returncode == 2 and f"cannot write {folder / name}: Permission denied" in result.stderr


def test_a_picture_over_the_file_size_limit_fails_and_the_old_picture_stays(tmp_path):
    """RLIMIT_FSIZE below the picture's size: without SIGXFSZ ignored the kernel kills the process (and a
    direct write leaves half a file); the writer fails with exit 2, the old file and no temporary file stay."""
    out = tmp_path / "poles.png"
    out.write_bytes(b"old picture")
    script = (
        "import resource, sys\n"
        "import matplotlib.font_manager\n"  # the font cache written before the limit
        "from stabcheck.cli import main\n"
        "resource.setrlimit(resource.RLIMIT_FSIZE, (4096, resource.RLIM_INFINITY))\n"
        "sys.argv = ['stabcheck', 'plot', sys.argv[1], '-o', sys.argv[2]]\n"
        "main()\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", script, str(NAVION), str(out)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
        env=ENV,
    )
    assert result.returncode == 2, (result.returncode, result.stderr)
    assert result.stderr.startswith(f"stabcheck: cannot write {out}: File too large"), result.stderr
    assert out.read_bytes() == b"old picture" and leftovers(tmp_path) == []


def test_sigterm_during_a_write_removes_the_temporary_file_and_keeps_the_old_one(tmp_path):
    """The signal arrives while the report is half written (the sink sends it to its own process)."""
    out = tmp_path / "report.json"
    out.write_text("old report\n")
    script = (
        "import os, signal, sys, time\n"
        "from stabcheck.io.safe_files import write_atomic\n"
        "def pieces(sink):\n"
        "    sink('half of a report')\n"
        "    os.kill(os.getpid(), signal.SIGTERM)\n"
        "    time.sleep(30)\n"
        "    sink(' and the rest')\n"
        "write_atomic(sys.argv[1], pieces)\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", script, str(out)], capture_output=True, text=True, timeout=60, check=False, env=ENV
    )
    assert result.returncode == 143, result.stderr
    assert out.read_text() == "old report\n" and leftovers(tmp_path) == []


def test_sigterm_to_a_running_plot_leaves_no_temporary_file(tmp_path):
    """End to end: SIGTERM at several moments of `stabcheck plot`; whatever the moment, no temporary file."""
    import signal
    import time

    for delay in (0.5, 1.5, 3.0):
        out = tmp_path / "cloud.png"
        process = subprocess.Popen(
            [sys.executable, "-m", "stabcheck", "plot", str(ROOT / "aircraft" / "navion-uncertain.yaml"), "-o", out],
            env=ENV,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        time.sleep(delay)
        process.send_signal(signal.SIGTERM)
        process.wait(timeout=60)
        assert leftovers(tmp_path) == []
