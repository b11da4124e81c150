"""The HTML report: parsed (html.parser) for its rows, verdicts, escaping and self-containment, and rendered
in headless Chromium when /usr/bin/chromium (or chromium on PATH) exists."""

from __future__ import annotations

import copy
import html.parser
import shutil
import subprocess
from pathlib import Path

import pytest

from stabcheck import engine
from stabcheck.report import json_report as report
from tests.conftest import ROOT

NAVION = ROOT / "aircraft" / "navion.yaml"
FAILING = ROOT / "aircraft" / "failing-spiral-divergence.yaml"


def html_module():
    from stabcheck.report import html as module

    return module


class Page(html.parser.HTMLParser):
    """Collects the rule rows (tr.rule, with their verdict text), svg elements and any external reference."""

    def __init__(self):
        super().__init__()
        self.rows, self.svgs, self.tags, self.external = [], 0, [], []
        self._row = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.tags.append(tag)
        if tag == "tr" and "rule" in (attrs.get("class") or "").split():
            self._row = {"rule": attrs.get("data-rule"), "text": ""}
            self.rows.append(self._row)
        if tag == "svg":
            self.svgs += 1
        for key in ("src", "href"):
            value = attrs.get(key) or ""
            if value.startswith(("http:", "https:", "//")):
                self.external.append(value)

    def handle_endtag(self, tag):
        if tag == "tr":
            self._row = None

    def handle_data(self, data):
        if self._row is not None:
            self._row["text"] += data


def report_json():
    return report.json_report(engine.check_paths([str(NAVION), str(FAILING)]))


def test_rows_verdicts_and_failures_first():
    module = html_module()
    data = report_json()
    page = Page()
    page.feed(module.render_html(data, {}))
    checks = [c for f in data["files"] for cond in f["conditions"] for c in cond["checks"]]
    assert len(page.rows) == len(checks)
    failing_file = next(f for f in data["files"] if not f["passed"])
    failed = [c["rule"] for cond in failing_file["conditions"] for c in cond["checks"] if c["passed"] is False]
    assert failed, "the failing example must fail a rule"
    first = page.rows[0]  # the failing file comes first, and its failed checks first
    assert first["rule"] == failed[0] and first["text"].lstrip().startswith("FAIL")
    assert sum(r["text"].lstrip().startswith("PASS") for r in page.rows) == sum(c["passed"] is True for c in checks)
    assert "script" not in page.tags and "link" not in page.tags and not page.external


def test_names_are_escaped():
    module = html_module()
    data = copy.deepcopy(report_json())
    data["files"][0]["aircraft"] = "<script>alert(1)</script>"
    data["files"][0]["conditions"][0]["name"] = 'a "quoted" <b>name</b> & more'
    data["files"][0]["conditions"][0]["checks"][0]["message"] = "<img src=x onerror=alert(1)>"
    text = module.render_html(data, {})
    assert "<script>" not in text and "<img" not in text and "<b>name" not in text
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in text


def figures_for(data):
    pytest.importorskip("matplotlib")
    from stabcheck.plots import commands

    results = engine.check_paths([str(NAVION), str(FAILING)])
    return commands.html_report(results)


def test_pole_maps_are_inline_svg():
    page = Page()
    page.feed(figures_for(report_json()))
    conditions = sum(len(f["conditions"]) for f in report_json()["files"])
    assert page.svgs == conditions and not page.external and "script" not in page.tags


def find_browser() -> str | None:
    if Path("/usr/bin/chromium").exists():
        return "/usr/bin/chromium"
    return shutil.which("chromium") or shutil.which("chromium-browser")


BROWSER = find_browser()
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


# Slow (a browser start is seconds of CPU): the default run renders one page in Chromium, the command's
# (test_html_cli); this one and the uncertain condition's (test_plot_envelopes) run in the slow tier.
@pytest.mark.slow
@pytest.mark.skipif(
    BROWSER is None,
    reason="no Chromium found (/usr/bin/chromium or chromium on PATH): the HTML report was not rendered in a browser",
)
def test_renders_in_headless_chromium(tmp_path):
    page_path = tmp_path / "report.html"
    page_path.write_text(figures_for(report_json()), "utf-8")
    profile = tmp_path / "profile"
    url = page_path.as_uri()
    dom = subprocess.run(
        [BROWSER, *FLAGS, f"--user-data-dir={profile}", "--dump-dom", url],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    ).stdout
    page = Page()
    page.feed(dom)
    data = report_json()
    assert len(page.rows) == sum(len(c["checks"]) for f in data["files"] for c in f["conditions"])
    assert page.svgs == sum(len(f["conditions"]) for f in data["files"])
    shot = tmp_path / "shot.png"
    subprocess.run(
        [BROWSER, *FLAGS, f"--user-data-dir={profile}", f"--screenshot={shot}", "--window-size=1200,1600", url],
        capture_output=True,
        timeout=120,
        check=True,
    )
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and shot.stat().st_size > 10_000
