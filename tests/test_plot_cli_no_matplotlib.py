"""The picture commands when matplotlib is not installed: exit 2 with the install line; the HTML report says so.

matplotlib (and contourpy, which comes with it) are hidden from a fresh interpreter by a meta-path
finder that raises ImportError for them, so these tests run whether or not the extra is installed.
"""

from __future__ import annotations

import html
import os
import subprocess
import sys

import pytest

from tests.conftest import ROOT

NAVION = ROOT / "aircraft" / "navion.yaml"
FAILING = ROOT / "aircraft" / "failing-spiral-divergence.yaml"
INSTALL = "pip install 'stabcheck[plot]'"
HIDDEN = """
import sys

class HideMatplotlib:
    def find_spec(self, name, path=None, target=None):
        if name.partition(".")[0] in ("matplotlib", "contourpy"):
            raise ImportError(f"No module named {name!r} (hidden by the test)")
        return None

sys.meta_path.insert(0, HideMatplotlib())
from stabcheck.cli import main
sys.argv[0] = "stabcheck"
main()
"""


def without_matplotlib(*args) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    return subprocess.run(
        [sys.executable, "-c", HIDDEN, *map(str, args)],
        capture_output=True,
        text=True,
        env=env,
        cwd=ROOT,
        timeout=120,
        check=False,
    )


@pytest.mark.parametrize(
    "args",
    [
        ["plot", NAVION, "-o", "{out}.png"],
        ["plot", "--kind", "cap", "--class", "I", "--category", "B", NAVION, "-o", "{out}.svg"],
        ["plot", "--kind", "response", NAVION, "-o", "{out}.pdf"],
        ["map", NAVION, "-o", "{out}.png"],
        ["map", "--format", "json", NAVION],
    ],
)
def test_picture_commands_exit_2_with_the_install_line(tmp_path, args):
    out = str(tmp_path / "picture")
    result = without_matplotlib(*[str(a).format(out=out) for a in args])
    assert (result.returncode, result.stdout) == (2, ""), result.stderr
    assert INSTALL in result.stderr and "Traceback" not in result.stderr
    assert list(tmp_path.iterdir()) == []


def test_the_html_report_says_so_and_keeps_the_exit_code(tmp_path):
    out = tmp_path / "report.html"
    result = without_matplotlib("--format", "html", "-o", out, NAVION, FAILING)
    assert result.returncode == 1, result.stderr  # the failing example fails a rule, as the check says
    page = out.read_text("utf-8")
    assert "<svg" not in page and page.count('class="notice"') == 1 and INSTALL in html.unescape(page)
    assert page.count('<tr class="rule"') > 0


def test_the_check_needs_no_matplotlib():
    result = without_matplotlib("--format", "json", NAVION)
    assert result.returncode == 0 and result.stdout.startswith("{"), result.stderr
