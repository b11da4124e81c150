"""``--format html`` through the command (SPEC section 4.2): every rule named, the exit code kept, the
pole maps inlined, and the page rendered in headless Chromium when it is installed.
"""

from __future__ import annotations

import html
import html.parser
import subprocess

import pytest

pytest.importorskip("matplotlib")

from stabcheck import engine
from stabcheck.report import json_report
from tests.conftest import ROOT
from tests.test_html import BROWSER, FLAGS
from tests.test_plot_cli import MAGIC

NAVION = ROOT / "aircraft" / "navion.yaml"
FAILING = ROOT / "aircraft" / "failing-spiral-divergence.yaml"


class Page(html.parser.HTMLParser):
    """The rule rows (tr.rule: data-rule and text), the number of <svg> elements, notices and external references."""

    def __init__(self):
        super().__init__()
        self.rows, self.svgs, self.notices, self.external, self.tags = [], 0, 0, [], set()
        self._row = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.tags.add(tag)
        classes = (attrs.get("class") or "").split()
        if tag == "tr" and "rule" in classes:
            self._row = {"rule": attrs.get("data-rule"), "text": ""}
            self.rows.append(self._row)
        self.svgs += tag == "svg"
        self.notices += "notice" in classes
        self.external += [v for k, v in attrs.items() if k in ("src", "href") and v and "://" in v]

    def handle_endtag(self, tag):
        if tag == "tr":
            self._row = None

    def handle_data(self, data):
        if self._row is not None:
            self._row["text"] += data


def expected_checks(*paths) -> list:
    data = json_report.json_report(engine.check_paths([str(p) for p in paths]))
    return [(c["rule"], c["passed"]) for f in data["files"] for cond in f["conditions"] for c in cond["checks"]]


def test_html_report_names_every_rule_and_keeps_the_exit_code(run_cli, tmp_path):
    out = tmp_path / "report.html"
    result = run_cli("--format", "html", "-o", out, NAVION, FAILING)
    assert (result.exit_code, result.stdout) == (1, "")  # the failing example fails a rule: exit 1, as the check
    page = Page()
    page.feed(out.read_text("utf-8"))
    checks = expected_checks(NAVION, FAILING)
    assert sorted(r["rule"] for r in page.rows) == sorted(rule for rule, _ in checks)
    verdicts = {True: "PASS", False: "FAIL", None: "N/A"}
    shown = [next(v for v in verdicts.values() if r["text"].lstrip().startswith(v)) for r in page.rows]
    assert sorted(shown) == sorted(verdicts[p] for _, p in checks)  # each row says its verdict in text
    assert page.svgs == 2 and page.notices == 0  # one pole map per condition, inline
    assert not page.external and "script" not in page.tags and "link" not in page.tags


def test_html_report_to_stdout_and_exit_codes(run_cli, tmp_path):
    result = run_cli("--format", "html", NAVION)
    assert result.exit_code == 0 and result.stdout.startswith("<!DOCTYPE html>")
    bad = tmp_path / "bad.yaml"
    bad.write_text("stabcheck: 1\naircraft: [\n")
    result = run_cli("check", "--format", "html", NAVION, bad)
    assert result.exit_code == 2 and "bad.yaml" in result.stderr
    assert "could not be checked" in result.stdout and result.stdout.count("<svg") == 1


@pytest.mark.skipif(
    BROWSER is None,
    reason="no Chromium found (/usr/bin/chromium or chromium on PATH; .ci/run "
    "installs Debian's chromium where apt-get can): the HTML report written by "
    "the command was not rendered in a browser",
)
def test_html_report_from_the_command_renders_in_headless_chromium(run_cli, tmp_path):
    out = tmp_path / "report.html"
    assert run_cli("--format", "html", "-o", out, NAVION, FAILING).exit_code == 1
    profile = f"--user-data-dir={tmp_path / 'profile'}"
    dom = subprocess.run(
        [BROWSER, *FLAGS, profile, "--dump-dom", out.as_uri()], capture_output=True, text=True, timeout=120, check=True
    ).stdout
    page = Page()
    page.feed(dom)
    assert sorted(r["rule"] for r in page.rows) == sorted(rule for rule, _ in expected_checks(NAVION, FAILING))
    assert page.svgs == 2 and not page.external
    shot = tmp_path / "shot.png"
    subprocess.run(
        [BROWSER, *FLAGS, profile, f"--screenshot={shot}", "--window-size=1200,1600", out.as_uri()],
        capture_output=True,
        timeout=120,
        check=True,
    )
    assert shot.read_bytes()[:8] == MAGIC[".png"] and shot.stat().st_size > 10_000
