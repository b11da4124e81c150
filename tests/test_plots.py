"""Pictures, tested by their content: the lines, points and regions drawn, not only the files written.

Expected positions are derived here from the notes' limits (1.25 s period: omega = 2 pi/1.25;
20 s time to double: sigma = ln 2/20, lecture notes sections 1.4 and 1.5) and the MIL-F-8785C
Levels are those the rule modules return for the same points (tests/mil_stubs.py).
"""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("matplotlib")
from matplotlib.figure import Figure

from stabcheck import engine
from stabcheck.io.aircraft_file import load_file
from stabcheck.plots import commands, mil_charts, poles, responses
from stabcheck.report import json_report as report
from tests.builders import analysis, pair, run
from tests.conftest import ROOT

NAVION = ROOT / "aircraft" / "navion.yaml"
NOTES = {"short-period-period": 1.25, "dutch-roll-period": 1.25, "spiral-time-to-double": 20.0}


def navion_condition_json():
    return report.json_report(engine.check_paths([str(NAVION)]))["files"][0]["conditions"][0]


def horizontal_lines(ax):
    return sorted(
        line.get_ydata()[0] for line in ax.lines if len(set(line.get_ydata())) == 1 and len(set(line.get_xdata())) > 1
    )


def vertical_lines(ax):
    return sorted(
        line.get_xdata()[0] for line in ax.lines if len(set(line.get_xdata())) == 1 and len(set(line.get_ydata())) > 1
    )


# --- pole map ---------------------------------------------------------------------------------------------------


def test_notes_limits_come_from_the_configuration():
    assert poles.notes_limits() == NOTES  # profiles.yaml, profile notes
    rules = {"spiral-time-to-double": {"limit": 12.0}}
    assert poles.notes_limits(rules)["spiral-time-to-double"] == 12.0


def test_pole_map_draws_the_notes_boundaries_and_every_root():
    ax = Figure().subplots()
    drawn = poles.pole_map(ax, navion_condition_json(), NOTES)
    omega = 2 * math.pi / 1.25
    assert horizontal_lines(ax) == pytest.approx([-omega, omega], rel=1e-12)
    assert any(x == pytest.approx(math.log(2) / 20, rel=1e-12) for x in vertical_lines(ax))
    assert 0.0 in vertical_lines(ax)  # the imaginary axis
    # Navion: 4 longitudinal + 4 lateral exact roots; the notes give 2+2+2+1+1 asymptotic roots.
    filled = hollow = 0
    for collection in ax.collections:
        n = len(collection.get_offsets())
        if n and collection.get_facecolors().size and collection.get_facecolors()[0][3] > 0:
            filled += n
        elif n:
            hollow += n
    assert (filled, hollow) == (8, 8)
    assert (drawn["exact_count"], drawn["asymptotic_count"]) == (8, 8)
    markers = {drawn["artists"][f"{m}:exact"].get_paths()[0].vertices.tobytes() for m in drawn["roots"]}
    assert len(markers) == 5  # one marker shape per mode: readable in greyscale
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "Dutch roll (exact)" in labels and "Dutch roll (notes)" in labels


def test_pole_map_lines_follow_the_limits_given():
    ax = Figure().subplots()
    limits = {"short-period-period": 2.0, "dutch-roll-period": 1.25, "spiral-time-to-double": 10.0}
    drawn = poles.pole_map(ax, navion_condition_json(), limits)
    expected = sorted(s * 2 * math.pi / t for t in (2.0, 1.25) for s in (1, -1))
    assert horizontal_lines(ax) == pytest.approx(expected)
    assert drawn["spiral_line"] == pytest.approx(math.log(2) / 10)


def test_pole_loci_have_a_colour_bar_of_the_swept_values():
    fig = Figure()
    ax = fig.subplots()
    values = np.linspace(100.0, 250.0, 7)
    points = np.array([[complex(-0.01 * v, 0.02 * v), complex(-0.01 * v, -0.02 * v)] for v in values])
    drawn = poles.pole_loci(ax, points, values, "V [ft/s]")
    assert drawn["count"] == 14
    assert len(fig.axes) == 2  # the plot and its colour bar
    assert drawn["colorbar"].ax.get_ylabel() == "V [ft/s]"
    assert drawn["collection"].get_array().min() == 100.0 and drawn["collection"].get_array().max() == 250.0


def test_root_cloud_draws_every_sample():
    ax = Figure().subplots()
    roots = np.random.default_rng(0).normal(size=(50, 4)) + 1j
    assert poles.root_cloud(ax, roots)["count"] == 200
    assert len(ax.collections[0].get_offsets()) == 200


# --- MIL-F-8785C charts: the drawn regions against the rules ----------------------------------------------------


def rule_level_short_period(zeta: float, cap: float, n_alpha: float, category: str, aircraft_class: str) -> int:
    """The worse of the two short-period rules' Levels for roots with this zeta and omega^2 = CAP n/alpha."""
    omega = math.sqrt(cap * n_alpha)
    if zeta < 1:
        roots = pair(zeta, omega)
    else:
        root = math.sqrt(zeta * zeta - 1)
        roots = [complex(-omega * (zeta - root)), complex(-omega * (zeta + root))]
    a = analysis("short_period", roots, n_alpha)
    levels = [
        run(r, a, category, aircraft_class).level for r in ("mil-short-period-damping", "mil-short-period-frequency")
    ]
    return max(levels)


def drawn_level(regions, zeta, cap) -> int:
    for r in regions:
        (z0, z1), (c0, c1) = r.zeta, r.cap
        if not r.empty and z0 <= zeta and (z1 is None or zeta <= z1) and c0 <= cap and (c1 is None or cap <= c1):
            return r.level
    return 4


# Points on a grid offset from every table value (no point on a boundary): zeta 0.05..2.45, CAP 0.012..60.
ZETAS = np.linspace(0.053, 2.447, 23)
CAPS = np.geomspace(0.0123, 61.0, 23)


CAP_CASES = [
    ("A", "I", 30.0, None),
    ("B", "I", 30.0, None),
    ("C", "I", 30.0, None),
    ("C", "I", 2.0, 2.0),
    ("C", "II-L", 1.5, 1.5),
    ("A", "IV", 2.0, 2.0),
]


# `every`: the grid's step. Two cases on every other point of the grid in the default run; every case on the
# whole grid in the slow tier.
@pytest.mark.parametrize(
    "category, aircraft_class, n_alpha, chart_n_alpha, every",
    [
        (*CAP_CASES[0], 2),
        (*CAP_CASES[4], 2),
        *(pytest.param(*case, 1, marks=pytest.mark.slow) for case in CAP_CASES),
    ],
)
def test_cap_regions_give_the_rules_level(category, aircraft_class, n_alpha, chart_n_alpha, every):
    regions = mil_charts.cap_regions(category, aircraft_class, chart_n_alpha)
    seen = set()
    for zeta in ZETAS[::every]:
        for cap in CAPS[::every]:
            expected = rule_level_short_period(zeta, cap, n_alpha, category, aircraft_class)
            assert drawn_level(regions, zeta, cap) == expected, (zeta, cap)
            seen.add(expected)
    assert len(seen) >= 3  # the grid crosses the regions


def test_cap_chart_draws_the_regions():
    ax = Figure().subplots()
    drawn = mil_charts.draw_cap_chart(ax, "B", "I", [(0.7, 1.2, "cruise")])
    level1 = drawn["patches"][1]
    assert (level1.get_x(), level1.get_y()) == pytest.approx((0.30, 0.085))  # Table IV zeta 0.30, Fig. 2 CAP 0.085
    assert level1.get_x() + level1.get_width() == pytest.approx(2.0)
    assert level1.get_y() + level1.get_height() == pytest.approx(3.6)
    assert ax.get_yscale() == "log" and "CAP" in ax.get_ylabel() and "ζsp" in ax.get_xlabel()
    assert drawn["points"] == 1


def rule_level_dutch_roll(omega, zeta, ratio, category, aircraft_class):
    return run(
        "mil-dutch-roll", analysis("dutch_roll", pair(zeta, omega), phi_over_beta=ratio), category, aircraft_class
    ).level


DUTCH_ROLL_CASES = [("A", "I", 0.1), ("B", "III", 0.1), ("C", "II-L", 0.1), ("A", "IV", 4.0), ("C", "III", 6.0)]


# `every`: the grid's step, as for the CAP regions above.
@pytest.mark.parametrize(
    "category, aircraft_class, ratio, every",
    [
        (*DUTCH_ROLL_CASES[0], 2),
        (*DUTCH_ROLL_CASES[4], 2),
        *(pytest.param(*case, 1, marks=pytest.mark.slow) for case in DUTCH_ROLL_CASES),
    ],
)
def test_dutch_roll_lines_give_the_rules_level(category, aircraft_class, ratio, every):
    ax = Figure().subplots()
    drawn = mil_charts.draw_dutch_roll_chart(ax, category, aircraft_class, [], ratio)
    floors = drawn["min_frequency"]
    seen = set()
    for omega in np.linspace(0.23, 3.97, 17)[::every]:
        for zeta in np.linspace(0.0031, 0.7931, 21)[::every]:
            chart = 4
            for k in (3, 2, 1):
                line = mil_charts.dutch_roll_boundary(category, aircraft_class, k, omega, ratio)
                if omega >= floors[k - 1] and zeta >= line:
                    chart = k
            assert chart == rule_level_dutch_roll(omega, zeta, ratio, category, aircraft_class), (omega, zeta)
            seen.add(chart)
    assert len(seen) == 4


# --- time responses ---------------------------------------------------------------------------------------------


def test_free_response_is_the_exact_solution():
    # x'' + 2 zeta w x' + w^2 x = 0 from x(0) = 1, x'(0) = 0: x = e^(-zeta w t)(cos wd t + zeta w / wd sin wd t).
    zeta, w = 0.2, 2.0
    wd = w * math.sqrt(1 - zeta * zeta)
    A = np.array([[0.0, 1.0], [-w * w, -2 * zeta * w]])
    t = np.linspace(0.0, 10.0, 101)
    x = responses.free_response(A, t)
    expected = np.exp(-zeta * w * t) * (np.cos(wd * t) + zeta * w / wd * np.sin(wd * t))
    assert x[:, 0, 0] == pytest.approx(expected, abs=1e-10)
    assert x[0] == pytest.approx(np.eye(2))


def test_free_response_on_a_long_even_grid_equals_expm_at_each_time():
    """The pictures' grid (np.linspace from 0): one step's transition raised to the k-th power, held against
    scipy's expm(A t) computed at each time on its own, on a long span and on a divergent motion."""
    from scipy.linalg import expm

    for path in (ROOT / "aircraft" / "nt33a-approach.yaml", ROOT / "aircraft" / "failing-spiral-divergence.yaml"):
        for A, _ in responses.motion_matrices(load_file(path).conditions[0]).values():
            t = np.linspace(0.0, 250.0, 2001)
            x = responses.free_response(A, t)
            for k in (1, 7, 700, 2000):
                direct = expm(A * t[k])
                assert x[k] == pytest.approx(direct, rel=1e-9, abs=1e-12 * np.abs(direct).max())


def test_time_span_follows_the_slowest_mode():
    # slowest |sigma| = 0.05: 4 time constants 80 s, 3 periods 3 (2 pi / 0.2) = 94.2 s.
    roots = [-0.5, complex(-0.05, 0.2), complex(-0.05, -0.2)]
    assert responses.time_span(roots) == pytest.approx(3 * 2 * math.pi / 0.2)
    assert responses.time_span([-0.001], cap=300.0) == 300.0


def test_responses_one_panel_per_state_with_units():
    condition = load_file(NAVION).conditions[0]
    A, states = responses.motion_matrices(condition)["lateral"]
    axes = Figure().subplots(1, 4)
    t = np.linspace(0, 20, 50)
    drawn = responses.draw_responses(list(axes), A, states, responses.state_units(states, "imperial"), t, 176.0)
    assert [ax.get_ylabel() for ax in axes] == ["v [ft/s]", "p [deg/s]", "r [deg/s]", "φ [deg]"]
    assert all(len(ax.lines) == 4 for ax in axes)
    assert drawn["responses"].shape == (50, 4, 4)


# --- the commands -----------------------------------------------------------------------------------------------

MAGIC = {".png": b"\x89PNG\r\n\x1a\n", ".pdf": b"%PDF"}


PICTURE_KINDS = [
    ("poles", {}),
    ("cap", {"aircraft_class": "I", "category": "B"}),
    ("dutch-roll", {"aircraft_class": "I", "category": "B"}),
    ("response", {}),
]


# Every kind but the response as PNG and the pole map in every suffix in the default run; the other cases in the
# slow tier (a response picture is seconds of work: the default run writes it as PNG through the command,
# conftest.nt33a_response; test_plot_cli writes the other kinds as PNG and PDF through the command).
@pytest.mark.parametrize(
    "kind, options, suffix",
    [
        (kind, options, suffix)
        if kind == "poles" or (suffix == ".png" and kind != "response")
        else pytest.param(kind, options, suffix, marks=pytest.mark.slow)
        for kind, options in PICTURE_KINDS
        for suffix in (".png", ".svg", ".pdf")
    ],
)
def test_each_suffix_writes_a_valid_file(tmp_path, suffix, kind, options):
    out = tmp_path / f"picture{suffix}"
    assert commands.plot_files([str(NAVION)], kind, str(out), {**options, "dpi": 40}) == 0
    head = out.read_bytes()[:400]
    if suffix == ".svg":
        assert b"<svg" in head
    else:
        assert head.startswith(MAGIC[suffix])


def test_map_writes_a_picture(tmp_path):
    out = tmp_path / "map.svg"
    assert commands.map_files([str(NAVION)], str(out), {"steps": 40, "altitudes": [0.0, 10000.0]}) == 0
    assert b"<svg" in out.read_bytes()[:400]


def test_usage_errors_exit_2(tmp_path, capsys):
    assert commands.plot_files([str(NAVION)], "poles", str(tmp_path / "x.gif")) == 2
    assert "unknown picture format" in capsys.readouterr().err
    assert commands.plot_files([str(NAVION)], "bode", str(tmp_path / "x.png")) == 2
    assert commands.plot_files([str(tmp_path / "missing.yaml")], "poles", str(tmp_path / "x.png")) == 2
    assert "missing.yaml" in capsys.readouterr().err
    assert commands.plot_files([str(NAVION)], "cap", str(tmp_path / "x.png")) == 2  # no Class or Category
    assert "Class" in capsys.readouterr().err


def test_without_matplotlib_the_commands_exit_2_with_the_install_line(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    with pytest.raises(commands.PlotError, match=r"pip install 'stabcheck\[plot\]'"):
        commands.require_matplotlib()
    assert commands.plot_files([str(NAVION)], "poles", str(tmp_path / "x.png")) == 2
    assert "pip install 'stabcheck[plot]'" in capsys.readouterr().err
    assert commands.map_files([str(NAVION)], str(tmp_path / "m.png")) == 2
    assert "pip install 'stabcheck[plot]'" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()


def test_import_stabcheck_does_not_import_matplotlib():
    code = (
        "import sys, stabcheck, stabcheck.cli, stabcheck.engine, stabcheck.report.json_report, "
        "stabcheck.plots.poles, stabcheck.plots.lateral_map, stabcheck.plots.commands; "
        "assert 'matplotlib' not in sys.modules, 'matplotlib imported'"
    )
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT, env={"PYTHONPATH": str(ROOT / "src")})
