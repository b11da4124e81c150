"""``stabcheck plot``, ``stabcheck map`` and ``--format html`` through the command (SPEC sections 4.1, 7 and 9).

Each picture command is run as a user runs it; the file it writes is checked by its magic bytes and
the figure by what the plotting functions returned (spied on, then the real function called).
Expected values, derived here and not read from stabcheck:

- the notes' limits (lecture notes sections 1.4, 1.5): period lines omega = +/- 2 pi / 1.25 rad/s,
  the spiral line sigma = ln 2 / 20 1/s;
- the Navion (aircraft/navion.yaml) has two fourth-order motions: 8 exact roots; the notes'
  asymptotic formulas give 2 + 2 (phugoid, short period) + 2 + 1 + 1 (Dutch roll, roll, spiral) = 8;
- n/alpha = rho V^2 S CLa / (2 W) (SPEC section 8) from the file's numbers: 10.94 g/rad.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from stabcheck import engine
from stabcheck.report import json_report
from tests.conftest import ROOT

NAVION = ROOT / "aircraft" / "navion.yaml"
B747 = ROOT / "aircraft" / "boeing-747-cruise.yaml"
MAGIC = {".png": b"\x89PNG\r\n\x1a\n", ".pdf": b"%PDF-"}
INSTALL = "pip install 'stabcheck[plot]'"
KIND_ARGS = {
    "poles": [],
    "cap": ["--class", "I", "--category", "B"],
    "dutch-roll": ["--class", "I", "--category", "B"],
    "response": [],
}


def assert_valid_picture(path) -> None:
    """The file is a PNG, PDF or SVG by its first bytes (and an SVG parses as XML with an <svg> root)."""
    data = path.read_bytes()
    assert len(data) > 1000, f"{path} is nearly empty"
    if path.suffix == ".svg":
        assert ET.fromstring(data).tag == "{http://www.w3.org/2000/svg}svg"
    else:
        assert data.startswith(MAGIC[path.suffix]), data[:16]


# --- stabcheck plot ---------------------------------------------------------------------------------------------


# The SVGs and the response in the slow tier: a response picture is seconds of work, and the default run writes
# one as PNG through the command (conftest.nt33a_response); the other kinds' PDFs show that suffix.
@pytest.mark.parametrize(
    ("kind", "suffix"),
    [
        (kind, suffix)
        if kind != "response" and suffix != ".svg"
        else pytest.param(kind, suffix, marks=pytest.mark.slow)
        for kind in KIND_ARGS
        for suffix in (".png", ".svg", ".pdf")
    ],
)
def test_plot_writes_each_suffix(run_cli, tmp_path, kind, suffix):
    out = tmp_path / f"picture{suffix}"
    result = run_cli("plot", "--kind", kind, *KIND_ARGS[kind], NAVION, "-o", out)
    assert (result.exit_code, result.stdout, result.stderr) == (0, "", "")
    assert_valid_picture(out)


def test_pole_map_has_the_notes_lines_and_every_root(run_cli, tmp_path, drawn):
    result = run_cli("plot", NAVION, "-o", tmp_path / "poles.png")
    assert result.exit_code == 0, result.stderr
    ((fig, (pole_map,)),) = drawn
    omega = 2 * math.pi / 1.25
    assert pole_map["period_lines"] == pytest.approx([-omega, omega], rel=1e-12)
    assert pole_map["spiral_line"] == pytest.approx(math.log(2) / 20, rel=1e-12)
    assert (pole_map["exact_count"], pole_map["asymptotic_count"]) == (8, 8)
    ax = fig.axes[0]
    horizontal = sorted(
        line.get_ydata()[0] for line in ax.lines if len(set(line.get_ydata())) == 1 and len(set(line.get_xdata())) > 1
    )
    assert horizontal == pytest.approx([-omega, omega], rel=1e-12)  # the lines are in the figure, not only the dict
    assert sum(len(c.get_offsets()) for c in ax.collections) == 16  # every root plotted, exact and asymptotic
    assert "North American Navion" in ax.get_title()


def test_pole_map_draws_the_configured_limits(run_cli, tmp_path, drawn):
    config = tmp_path / "stabcheck.yaml"
    config.write_text("rules:\n  dutch-roll-period: {limit: 2.0}\n  spiral-time-to-double: {limit: 12.0}\n")
    result = run_cli("plot", "--config", config, NAVION, "-o", tmp_path / "poles.svg")
    assert result.exit_code == 0, result.stderr
    pole_map = drawn[0][1][0]
    expected = sorted(s * 2 * math.pi / t for t in (1.25, 2.0) for s in (1, -1))
    assert pole_map["period_lines"] == pytest.approx(expected)
    assert pole_map["spiral_line"] == pytest.approx(math.log(2) / 12)


def test_pole_map_one_panel_per_condition_and_condition_option(run_cli, tmp_path, drawn):
    assert run_cli("plot", NAVION, B747, "-o", tmp_path / "two.png").exit_code == 0
    fig, maps = drawn[0]
    assert len(maps) == 2 and [m["exact_count"] for m in maps] == [8, 8]
    assert "Boeing 747" in fig.axes[1].get_title()
    assert run_cli("plot", "--condition", "1", NAVION, B747, "-o", tmp_path / "first.png").exit_code == 0
    assert len(drawn[1][1]) == 2  # the first condition of each file
    result = run_cli("plot", "--condition", "2", NAVION, "-o", tmp_path / "none.png")
    assert result.exit_code == 2 and "no condition 2 (the file has 1)" in result.stderr


def test_cap_chart_marks_the_condition_at_its_cap(run_cli, tmp_path, drawn):
    result = run_cli("plot", "--kind", "cap", "--class", "I", "--category", "B", NAVION, "-o", tmp_path / "cap.png")
    assert result.exit_code == 0, result.stderr
    fig, (chart,) = drawn[0]
    assert chart["points"] == 1 and {r.level for r in chart["regions"]} == {1, 2, 3}
    # The marked point (zeta_sp, CAP): from the engine's short-period root and n/alpha of the file's numbers.
    sp = json_report.json_report(engine.check_paths([str(NAVION)]))["files"][0]["conditions"][0]["modes"]
    exact = sp["short_period"]["exact"]
    n_alpha = 0.002378 * 176.0**2 * 184.0 * 4.44 / (2 * 2750.0)  # rho V^2 S CLa / (2 W) [g/rad]
    assert n_alpha == pytest.approx(10.94, abs=0.01)
    marked = [line for line in fig.axes[0].lines if line.get_marker() == "o" and len(line.get_xdata()) == 1]
    (point,) = marked
    assert point.get_xdata()[0] == pytest.approx(exact["damping_ratio"], rel=1e-9)
    assert point.get_ydata()[0] == pytest.approx(exact["natural_frequency"] ** 2 / n_alpha, rel=1e-6)


def test_mil_charts_need_a_class_and_category(run_cli, tmp_path):
    result = run_cli("plot", "--kind", "dutch-roll", NAVION, "-o", tmp_path / "dr.png")
    assert result.exit_code == 2 and "Class" in result.stderr and not (tmp_path / "dr.png").exists()


def test_response_starts_at_the_unit_disturbances(nt33a_response):
    """The command's response picture (conftest.nt33a_response: run once, shared with test_plot_expected)."""
    assert (nt33a_response.ran.stdout, nt33a_response.ran.stderr) == ("", "")
    assert_valid_picture(nt33a_response.picture)  # the response as PNG (as PDF and SVG: the slow tier)
    fig, motions = nt33a_response.figure, nt33a_response.drawn
    assert len(motions) == 2 and len(fig.axes) == 8  # longitudinal and lateral, four states each
    for motion in motions:
        x = motion["responses"]
        assert x[0] == pytest.approx(np.eye(4), abs=1e-12)  # the unit responses: x(0) = the identity
        assert all(len(lines) == 4 for lines in motion["lines"].values())
        assert motion["t"][0] == 0.0 and motion["t"][-1] > 1.0


def test_plot_exit_codes(run_cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("stabcheck: 1\naircraft: x\nunits: imperial\n")
    result = run_cli("plot", bad, "-o", tmp_path / "x.png")
    assert result.exit_code == 2 and "bad.yaml" in result.stderr and not (tmp_path / "x.png").exists()
    result = run_cli("plot", NAVION, "-o", tmp_path / "x.gif")
    assert result.exit_code == 2 and "unknown picture format '.gif'" in result.stderr
    result = run_cli("plot", NAVION)
    assert result.exit_code == 2 and "-o FILE" in result.stderr
    assert run_cli("plot", "--kind", "bode", NAVION, "-o", tmp_path / "x.png").exit_code == 2  # click usage error


def test_help_shows_the_examples(run_cli):
    group = run_cli("--help").stdout
    assert "plot" in group and "map" in group
    plot = run_cli("plot", "--help").stdout
    assert "stabcheck plot --kind cap --class I --category B aircraft/navion.yaml -o cap.svg" in plot
    assert INSTALL in plot
    mapping = run_cli("map", "--help").stdout
    assert "stabcheck map --format json aircraft/navion.yaml" in mapping and "--altitude 0,6000,12000" in mapping


@pytest.mark.parametrize("kind", ["cap", "dutch-roll"])
def test_mil_charts_take_class_and_category_from_the_file(run_cli, tmp_path, kind):
    """A file that gives `class:` and `category:` itself needs no --class/--category for a MIL chart."""
    name = "aircraft: North American Navion\n"
    text = NAVION.read_text().replace(name, name + "class: I\n")
    text = text.replace("  - name: sea level 176 ft/s\n", "  - name: sea level 176 ft/s\n    category: B\n")
    assert "class: I" in text and "category: B" in text
    path = tmp_path / "navion.yaml"
    path.write_text(text)
    out = tmp_path / f"{kind}.png"
    result = run_cli("plot", "--kind", kind, path, "-o", out)
    assert result.exit_code == 0, result.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
