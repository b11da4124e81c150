"""Pictures of swept and uncertain conditions through the commands (SPEC sections 5 and 7), tested by content.

- ``stabcheck plot`` on aircraft/navion-envelope.yaml (V from 130 to 260 ft/s in 14 steps x altitude 0, 5000,
  10000 ft x W 2400, 2750 lbf = 84 grid points, from the file): the loci are coloured by V with a colour bar
  whose range is the swept V, and every mode's roots are drawn once per grid point (a pair: 2, a real
  mode: 1). One grid point's plotted roots are compared with the engine's roots of that point written out
  by hand as a plain condition.
- on an uncertain Navion: the cloud holds the stated number of roots, the first 2000 samples of the run's
  seeded stream; one sample's roots, written out by hand, are among them.
- ``--format html`` on aircraft/navion-uncertain.yaml: a P(pass) row for every rule (and for all rules),
  its 95 % Wilson interval recomputed here from the passes and samples shown (Wilson 1927; Newcombe 1998
  method 3), and a worst-case row per rule; in headless Chromium when it is installed.
"""

from __future__ import annotations

import html.parser
import math
import re
import subprocess

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from stabcheck import engine
from stabcheck.plots import plot_command
from stabcheck.report import json_report
from tests.conftest import ROOT
from tests.test_html import BROWSER, FLAGS

ENVELOPE = ROOT / "aircraft" / "navion-envelope.yaml"
UNCERTAIN = ROOT / "aircraft" / "navion-uncertain.yaml"
SPEEDS = np.linspace(130.0, 260.0, 14)  # the file's sweep: V: {from: 130, to: 260, steps: 14}
ALTITUDES, WEIGHTS = (0.0, 5000.0, 10000.0), (2400.0, 2750.0)
ROOTS_PER_MODE = {"phugoid": 2, "short_period": 2, "dutch_roll": 2, "roll_subsidence": 1, "spiral": 1}


@pytest.fixture
def drawn(monkeypatch):
    """What plot_command.figure_for returned (Figure, [dict per panel]), spied on."""
    calls = []
    real = plot_command.figure_for

    def spy(results, kind, options):
        calls.append(real(results, kind, options))
        return calls[-1]

    monkeypatch.setattr(plot_command, "figure_for", spy)
    return calls


def engine_roots(path) -> dict:
    """{mode: [complex]}: the exact roots of the file's first condition, from the JSON report."""
    (condition,) = json_report.json_report(engine.check_paths([str(path)]))["files"][0]["conditions"][:1]
    return {
        name: [complex(re_, im) for re_, im in mode["exact"]["eigenvalues"]]
        for name, mode in condition["modes"].items()
        if mode.get("exact")
    }


def test_sweep_loci_are_coloured_by_v_with_one_root_per_mode_per_grid_point(run_cli, tmp_path, drawn):
    text = ENVELOPE.read_text()
    assert "V: {from: 130, to: 260, steps: 14}" in text and "altitude: [0, 5000, 10000]" in text
    result = run_cli("plot", ENVELOPE, "-o", tmp_path / "loci.png")
    assert (result.exit_code, result.stderr) == (0, "")
    _, (panel,) = drawn[0]
    assert panel["kind"] == "sweep" and panel["color_by"] == "V"
    colorbar = panel["colorbar"]
    assert (colorbar.norm.vmin, colorbar.norm.vmax) == (130.0, 260.0)
    assert colorbar.ax.get_ylabel() == "colour: V [ft/s]; also swept: altitude, mass.W"
    points = len(SPEEDS) * len(ALTITUDES) * len(WEIGHTS)
    assert points == 84
    assert panel["roots"] == {mode: k * points for mode, k in ROOTS_PER_MODE.items()}
    for mode, k in ROOTS_PER_MODE.items():
        colours = panel["collections"][mode].get_array()
        # each speed is the colour of its 6 grid points (3 altitudes x 2 weights), k roots each
        assert sorted(set(colours)) == pytest.approx(list(SPEEDS))
        assert all(np.sum(np.isclose(colours, v)) == 6 * k for v in SPEEDS)
    omega = 2 * math.pi / 1.25
    assert panel["period_lines"] == pytest.approx([-omega, omega]) and panel["spiral_line"] == pytest.approx(
        math.log(2) / 20
    )

    # One grid point written out by hand (V 130, altitude 10000, W 2750): its roots are among those drawn, in
    # that point's colour.
    by_hand = tmp_path / "one-point.yaml"
    plain = (
        text.split("    sweep:")[0]
        .replace("    V: 176.0\n", "    V: 130.0\n")
        .replace("    altitude: 0\n", "    altitude: 10000\n")
    )
    by_hand.write_text(plain)
    for mode, roots in engine_roots(by_hand).items():
        offsets = panel["collections"][mode].get_offsets()
        colours = panel["collections"][mode].get_array()
        for root in roots:
            distance = np.hypot(offsets[:, 0] - root.real, offsets[:, 1] - root.imag)
            nearest = int(np.argmin(distance))
            assert distance[nearest] <= 1e-9 * max(abs(root), 1.0) and colours[nearest] == 130.0, (mode, root)


def test_color_by_another_swept_axis(run_cli, tmp_path, drawn):
    assert run_cli("plot", "--color-by", "altitude", ENVELOPE, "-o", tmp_path / "loci.svg").exit_code == 0
    (panel,) = drawn[0][1]
    assert (panel["colorbar"].norm.vmin, panel["colorbar"].norm.vmax) == (0.0, 10000.0)
    assert panel["colorbar"].ax.get_ylabel() == "colour: altitude [ft]; also swept: V, mass.W"
    result = run_cli("plot", "--color-by", "rho", ENVELOPE, "-o", tmp_path / "x.png")
    assert result.exit_code == 2 and "the condition sweeps V, altitude, mass.W" in result.stderr
    result = run_cli("plot", "--color-by", "V", ROOT / "aircraft" / "navion.yaml", "-o", tmp_path / "x.png")
    assert result.exit_code == 2 and "no condition drawn is swept" in result.stderr


@pytest.mark.slow
def test_uncertainty_cloud_has_the_stated_number_of_roots(run_cli, tmp_path, drawn):
    """A copy of aircraft/navion-uncertain.yaml with 3000 samples (the run stays short): the cloud re-draws the
    first 2000, and one of them written out by hand has its roots in the cloud."""
    text = UNCERTAIN.read_text()
    assert "samples: 10000" in text
    path = tmp_path / "uncertain.yaml"
    path.write_text(text.replace("samples: 10000", "samples: 3000"))
    result = run_cli("plot", path, "-o", tmp_path / "cloud.png")
    assert (result.exit_code, result.stderr) == (0, "")
    fig, (panel,) = drawn[0]
    cloud = panel["cloud"]
    assert panel["kind"] == "cloud" and (cloud.samples, cloud.points, cloud.evaluated) == (2000, 1, 2000)
    drawn_roots = {mode: len(c.get_offsets()) for mode, c in panel["collections"].items()}
    assert drawn_roots == panel["roots"] and panel["count"] == sum(drawn_roots.values())
    # every sample's 8 roots fall in named modes, unless a sample lost a mode to the roll-spiral pair
    assert 0.95 * 8 * 2000 <= panel["count"] <= 8 * 2000
    assert (
        f"cloud of {panel['count']} exact roots: the first 2000 of the run's 3000 samples (seed 1)"
        in fig.axes[0].get_title()
    )

    # Sample 1999 (the last one drawn), its values from the seeded stream, written by hand as a plain condition.
    from stabcheck.envelope.sampling import draw
    from stabcheck.io.aircraft_file import load_file

    spec = load_file(path).conditions[0].envelope.envelope.uncertainty
    values, _ = draw(spec, {"coefficients.Cnb": 0.0701, "coefficients.Clb": -0.074, "coefficients.Cnr": -0.125}, n=2000)
    plain = text.split("    uncertainty:")[0]
    for key, nominal in (("Cnb", "0.0701"), ("Clb", "-0.074"), ("Cnr", "-0.125")):
        assert f"{key}: {nominal}\n" in plain
        plain = plain.replace(f"{key}: {nominal}\n", f"{key}: {float(values['coefficients.' + key][1999])!r}\n")
    by_hand = tmp_path / "sample-1999.yaml"
    by_hand.write_text(plain)
    offsets = np.concatenate([c.get_offsets() for c in panel["collections"].values()])
    for roots in engine_roots(by_hand).values():
        for root in roots:
            assert np.min(np.hypot(offsets[:, 0] - root.real, offsets[:, 1] - root.imag)) <= 1e-9 * abs(root)


class EnvelopePage(html.parser.HTMLParser):
    """Rows of class probability / worst / rule: {"class", "rule", "cells": [text per td]}; svg and script tags."""

    def __init__(self):
        super().__init__()
        self.rows, self.svgs, self.tags, self.external = [], 0, set(), []
        self._row = self._cell = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.tags.add(tag)
        self.svgs += tag == "svg"
        self.external += [v for k, v in attrs.items() if k in ("src", "href") and v and "://" in v]
        classes = (attrs.get("class") or "").split()
        if tag == "tr" and {"probability", "worst", "rule"} & set(classes):
            self._row = {"class": classes[0], "rule": attrs.get("data-rule"), "cells": []}
            self.rows.append(self._row)
        if tag == "td" and self._row is not None:
            self._row["cells"].append("")
            self._cell = True

    def handle_endtag(self, tag):
        if tag == "tr":
            self._row = None
        if tag == "td":
            self._cell = None

    def handle_data(self, data):
        if self._row is not None and self._cell:
            self._row["cells"][-1] += data

    def of(self, kind: str) -> list:
        return [r for r in self.rows if r["class"] == kind]


def wilson(passes: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """The 95 % Wilson score interval (Newcombe 1998, method 3), written out here."""
    p = passes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(centre - half, 0.0), min(centre + half, 1.0)


def check_envelope_page(page: EnvelopePage) -> None:
    rules = [r["rule"] for r in page.of("rule")]
    assert len(rules) == 8  # the notes profile's eight rules, judged on the nominal condition
    probability = {r["rule"]: r["cells"] for r in page.of("probability")}
    assert set(probability) == {*rules, "all"}
    for rule, (verdict, _name, p, interval, samples) in probability.items():
        passes, n = (int(x) for x in samples.split(" / "))
        assert n == 10000 and float(p) == pytest.approx(passes / n, abs=5e-5)
        low, high = (float(x) for x in interval.split("–"))
        assert (low, high) == pytest.approx(wilson(passes, n), abs=5e-5), rule
        assert verdict == ("—" if rule == "all" else "PASS" if passes / n >= 0.95 else "FAIL")
    worst = {r["rule"]: r["cells"] for r in page.of("worst")}
    assert set(worst) == set(rules)
    for verdict, _rule, margin, _values, found_by in worst.values():
        # a margin in the rule's unit, or a period rule's in seconds beside the frequency ("1.17 s (2.43 rad/s)"),
        # the spiral's with its time to double ("0.0434 1/s; spiral stable: no time to double (τ 114 s)")
        assert verdict in ("PASS", "FAIL") and found_by
        assert re.match(r"-?[0-9.e+-]+( \S+)?( \(-?[0-9.e+-]+ \S+\)|; spiral .+)?$", margin), margin
    assert page.svgs == 2 and not page.external and "script" not in page.tags  # the pole map and the cloud


@pytest.fixture(scope="module")
def uncertain_page(tmp_path_factory):
    from tests.conftest import run_command

    out = tmp_path_factory.mktemp("html") / "uncertain.html"
    result = run_command("--format", "html", "-o", out, UNCERTAIN)
    assert result.exit_code == 0, result.stderr
    return out


def test_html_of_an_uncertain_condition_has_p_pass_and_worst_cases(uncertain_page):
    page = EnvelopePage()
    page.feed(uncertain_page.read_text("utf-8"))
    check_envelope_page(page)
    text = uncertain_page.read_text("utf-8")
    assert "cloud of " in text and "the first 1000 of the run&#x27;s 10000 samples (seed 1)" in text


def test_html_of_a_sweep_has_failed_points_first_and_worst_grid_points(run_cli, tmp_path):
    """A sweep down to 40 ft/s: the slow points fail; the failed-points table and the failing worst cases
    come before the passing ones."""
    text = ENVELOPE.read_text().replace("V: {from: 130, to: 260, steps: 14}", "V: [40, 176]")
    path = tmp_path / "slow.yaml"
    path.write_text(text)
    out = tmp_path / "slow.html"
    result = run_cli("--format", "html", "-o", out, path)
    page = EnvelopePage()
    page.feed(out.read_text("utf-8"))
    worst = page.of("worst")
    data = json_report.json_report(engine.check_paths([str(path)]))["files"][0]["conditions"][0]
    failing = sorted({c["rule"] for p in data["points"] for c in p["checks"] if c["passed"] is False})
    assert failing and result.exit_code == 1, "the slow sweep must fail a rule"
    assert sorted(r["rule"] for r in worst[: len(failing)]) == failing
    assert all(r["cells"][0] == "FAIL" for r in worst[: len(failing)])
    assert all(r["cells"][0] == "PASS" and r["cells"][4] == "grid points" for r in worst[len(failing) :])
    html_text = out.read_text("utf-8")
    assert html_text.index('class="failed-points"') < html_text.index('class="worst-cases"')
    assert "loci over 12 grid points, coloured by V" in html_text and not page.of("probability")


@pytest.mark.slow  # the default run renders one page in Chromium (test_html_cli)
@pytest.mark.skipif(
    BROWSER is None,
    reason="no Chromium found (/usr/bin/chromium or chromium on PATH; .ci/run "
    "installs Debian's chromium where apt-get can): the uncertain "
    "condition's HTML report was not rendered in a browser",
)
def test_html_of_an_uncertain_condition_renders_in_headless_chromium(uncertain_page, tmp_path):
    profile = f"--user-data-dir={tmp_path / 'profile'}"
    dom = subprocess.run(
        [BROWSER, *FLAGS, profile, "--dump-dom", uncertain_page.as_uri()],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    ).stdout
    page = EnvelopePage()
    page.feed(dom)
    check_envelope_page(page)
