"""The pictures a user expects (issue 26.7), tested by their content: the lines, markers, legends and axes drawn.

Expected values are derived here, not read from stabcheck:

- free responses start from 1 speed unit in u and v (ft/s for an imperial file), 1 deg/s in q, p, r,
  1 deg in theta and phi, and 1 deg of incidence in w: alpha = atan(W/U), so at constant U0
  d alpha = U0 dw / V^2 and w(0) = V^2/U0 x pi/180; a response leaves the linear range past 10 % of V,
  10 deg or 10 deg/s;
- aircraft/failing-spiral-divergence.yaml has a divergent spiral (its header: lambda = +0.0448 1/s).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from tests.conftest import ROOT

AIRCRAFT = ROOT / "aircraft"
NAVION = AIRCRAFT / "navion.yaml"
NT33A = AIRCRAFT / "nt33a-approach.yaml"
SPIRAL = AIRCRAFT / "failing-spiral-divergence.yaml"


def _trim(path):
    """V [ft/s] and alpha0 [rad] as the file writes them (alpha0 in degrees under `alpha0:`, 0 if absent)."""
    import yaml

    condition = yaml.safe_load(path.read_text())["conditions"][0]
    return float(condition["V"]), math.radians(float(condition.get("alpha0", 0.0)))


# --- free responses ---------------------------------------------------------------------------------------------


def test_response_starts_from_the_documented_physical_disturbance(nt33a_response):
    fig, motions = nt33a_response.figure, nt33a_response.drawn
    V, alpha0 = _trim(NT33A)
    expected = {"u": 1.0, "v": 1.0, "q": 1.0, "p": 1.0, "r": 1.0, "theta": 1.0, "phi": 1.0}
    expected["w"] = V * V / (V * math.cos(alpha0)) * math.pi / 180  # 1 deg of alpha at constant U0 [ft/s]
    seen = set()
    for motion in motions:
        states = list(motion["lines"])
        for j, source in enumerate(states):
            # the line of the disturbed state, in its own panel, starts at the disturbance; the others at 0
            for i, state in enumerate(states):
                start = motion["lines"][state][j].get_ydata()[0]
                assert start == pytest.approx(expected[source] if i == j else 0.0, abs=1e-12), (source, state)
            seen.add(source)
        assert motion["note"] is None  # the NT-33A is stable: every response stays in the linear range
    assert seen == set(expected)
    labels = [line.get_label() for line in fig.axes[0].lines]
    assert "u(0) = 1 ft/s" in labels and any(label.endswith("ft/s (α + 1°)") for label in labels)
    assert "θ(0) = 1 deg" in [line.get_label() for line in fig.axes[3].lines]
    titles = " ".join(sub.get_suptitle() for sub in fig.subfigs)
    assert "u(0) = 1 ft/s" in titles and "p(0) = 1 deg/s" in titles and "φ(0) = 1 deg" in titles
    assert "rad" not in " ".join(ax.get_ylabel() for ax in fig.axes)


def test_divergent_spiral_says_when_it_leaves_the_linear_range(run_cli, tmp_path, drawn):
    result = run_cli("plot", "--kind", "response", SPIRAL, "-o", tmp_path / "response.svg")
    assert result.exit_code == 0, result.stderr
    fig, (longitudinal, lateral) = drawn[0]
    assert longitudinal["note"] is None and not longitudinal["divergent"]
    assert lateral["divergent"]
    note = lateral["note"].get_text().replace("\n", " ")
    assert note.startswith("divergent: leaves the linear range after t = ")
    # The time in the note is where the first drawn line crosses its bound (10 % of V or 10 deg or 10 deg/s).
    V, _ = _trim(SPIRAL)
    bounds = {"v [ft/s]": 0.1 * V, "p [deg/s]": 10.0, "r [deg/s]": 10.0, "φ [deg]": 10.0}
    crossings = []
    for ax in fig.axes[4:8]:
        bound = bounds[ax.get_ylabel()]
        for line in ax.lines:
            y, t = np.asarray(line.get_ydata(), float), np.asarray(line.get_xdata(), float)
            if len(y) > 2 and np.any(np.abs(y) > bound):
                crossings.append(t[np.argmax(np.abs(y) > bound)])
    assert crossings
    assert float(note.split("t = ")[1].split(" s")[0]) == pytest.approx(min(crossings), rel=1e-3)
    assert lateral["note"] in fig.axes[7].texts  # in the panel of φ, the state that left the range first
    assert note.endswith("(|φ| > 10 deg)")


# --- the pole map -----------------------------------------------------------------------------------------------

CESSNA = AIRCRAFT / "cessna-182-cruise.yaml"
B747 = AIRCRAFT / "boeing-747-cruise.yaml"


def _json_condition(path) -> dict:
    from stabcheck import engine
    from stabcheck.report import json_report

    return json_report.json_report(engine.check_paths([str(path)]))["files"][0]["conditions"][0]


def _pairs(mode: dict) -> np.ndarray:
    return np.array([complex(re, im) for re, im in mode["exact"]["eigenvalues"]])


def test_pole_map_legend_is_legible(run_cli, tmp_path, drawn):
    assert run_cli("plot", NAVION, "-o", tmp_path / "poles.png").exit_code == 0
    fig, _ = drawn[0]
    texts = fig.axes[0].get_legend().get_texts()
    assert texts and min(t.get_fontsize() for t in texts) >= 8


def test_several_files_in_a_grid(run_cli, tmp_path, drawn):
    result = run_cli("plot", NAVION, B747, CESSNA, NT33A, "-o", tmp_path / "four.png")
    assert result.exit_code == 0, result.stderr
    fig, maps = drawn[0]
    assert len(maps) == 4 and len(fig.axes) == 4
    assert {ax.get_subplotspec().get_gridspec().get_geometry() for ax in fig.axes} == {(2, 2)}
    assert {(ax.get_subplotspec().rowspan.start, ax.get_subplotspec().colspan.start) for ax in fig.axes} == {
        (0, 0),
        (0, 1),
        (1, 0),
        (1, 1),
    }
    assert run_cli("plot", NAVION, B747, CESSNA, "-o", tmp_path / "three.png").exit_code == 0
    fig, maps = drawn[1]
    assert len(fig.axes) == 3  # ceil(sqrt 3) = 2 columns, 2 rows, the spare panel removed
    assert {ax.get_subplotspec().get_gridspec().get_geometry() for ax in fig.axes} == {(2, 2)}


def test_inset_zooms_on_the_phugoid_and_spiral(run_cli, tmp_path, drawn):
    assert run_cli("plot", NAVION, "-o", tmp_path / "poles.png").exit_code == 0
    fig, (pole_map,) = drawn[0]
    ax = fig.axes[0]
    inset = pole_map["inset"]
    assert inset is not None and inset in ax.child_axes
    modes = _json_condition(NAVION)["modes"]
    x0, x1 = inset.get_xlim()
    y0, y1 = inset.get_ylim()
    offsets = np.concatenate([c.get_offsets() for c in inset.collections if len(c.get_offsets())])
    for mode in ("phugoid", "spiral"):
        for root in _pairs(modes[mode]):
            assert x0 < root.real < x1 and y0 < root.imag < y1, mode  # inside the zoomed window
            assert np.min(np.abs(offsets[:, 0] + 1j * offsets[:, 1] - root)) < 1e-9, mode  # drawn in the inset
    short = _pairs(modes["short_period"])
    assert not any(x0 < r.real < x1 and y0 < r.imag < y1 for r in short)  # the inset is a zoom, not a copy


def test_failing_roots_are_marked(run_cli, tmp_path, drawn):
    assert run_cli("plot", SPIRAL, "-o", tmp_path / "poles.png").exit_code == 0
    fig, (pole_map,) = drawn[0]
    assert pole_map["failing"] == {"spiral": ["spiral-time-to-double"]}
    artists = pole_map["artists"]
    spiral, dutch = artists["spiral:exact"], artists["dutch_roll:exact"]
    red = (1.0, 0.0, 0.0, 1.0)
    assert tuple(spiral.get_edgecolor()[0]) == red and tuple(dutch.get_edgecolor()[0]) != red
    assert spiral.get_linewidths()[0] > dutch.get_linewidths()[0]
    ring = artists["spiral:failing"]
    (root,) = ring.get_offsets()
    assert root[0] == pytest.approx(0.0448, abs=5e-4) and root[1] == 0.0  # the file's header: lambda = +0.0448 1/s
    assert "fails: spiral-time-to-double" in [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert not any(key.endswith(":failing") for key in artists if key != "spiral:failing")
    assert run_cli("plot", NAVION, "-o", tmp_path / "navion.png").exit_code == 0
    assert drawn[1][1][0]["failing"] == {}  # the Navion passes: nothing ringed
    assert not any(key.endswith(":failing") for key in drawn[1][1][0]["artists"])


# --- mode shapes ------------------------------------------------------------------------------------------------


def test_mode_shapes_are_the_reported_phasors(run_cli, tmp_path, drawn):
    import json

    result = run_cli("plot", "--kind", "shapes", NAVION, "-o", tmp_path / "shapes.svg")
    assert result.exit_code == 0, result.stderr
    fig, panels = drawn[0]
    report = json.loads(run_cli("--format", "json", NAVION).stdout)["files"][0]["conditions"][0]["modes"]
    shapes = {name: mode["shape"] for name, mode in report.items() if mode.get("shape")}
    assert len(panels) == len(shapes) == 5
    assert all(ax.name == "polar" for ax in fig.axes) and len(fig.axes) == 5
    # 5 panels: ceil(sqrt 5) = 3 columns, 2 rows
    assert {ax.get_subplotspec().get_gridspec().get_geometry() for ax in fig.axes} == {(2, 3)}
    by_mode = {panel["mode"]: panel for panel in panels}
    for mode, shape in shapes.items():
        panel = by_mode[mode]
        for component, ratio in shape["components"].items():
            line = panel["lines"][component]
            angle, length = line.get_xdata()[1], line.get_ydata()[1]
            assert length == pytest.approx(ratio["magnitude"], rel=1e-3, abs=1e-6), (mode, component)
            assert math.degrees(angle) == pytest.approx(ratio["phase_deg"], abs=0.05), (mode, component)
            assert line.get_ydata()[0] == 0.0  # an arrow from the origin
            assert f"∠{round(ratio['phase_deg']) + 0:d}°" in line.get_label()  # the phase in degrees
    assert "stabcheck plot --kind shapes" in run_cli("plot", "--help").stdout


def test_dutch_roll_shape_from_numpy_eigenvectors(run_cli, tmp_path, drawn):
    """The Dutch roll's phasors against numpy's eigenvector of the lateral A, scaled to (beta, pb/2V, rb/2V, phi)
    and divided by its largest component."""
    from stabcheck.io.aircraft_file import load_file
    from stabcheck.physics import statespace

    assert run_cli("plot", "--kind", "shapes", NAVION, "-o", tmp_path / "shapes.png").exit_code == 0
    _fig, panels = drawn[0]
    (panel,) = [p for p in panels if p["mode"] == "dutch_roll"]
    condition = load_file(NAVION).conditions[0]
    A, _names, _units = statespace.state_matrices(condition, "imperial")["lateral"]
    values, vectors = np.linalg.eig(A)
    k = int(np.argmax(values.imag))  # the Dutch roll pair's root with Im > 0 (the only oscillatory lateral pair)
    V, b = 176.0, 33.4
    scaled = vectors[:, k] * np.array([1 / V, b / (2 * V), b / (2 * V), 1.0])
    scaled = scaled / scaled[np.argmax(np.abs(scaled))]
    for name, z in zip(("beta", "p b/2V", "r b/2V", "phi"), scaled, strict=True):
        line = panel["lines"][name]
        assert line.get_ydata()[1] == pytest.approx(abs(z), rel=1e-6)
        assert math.degrees(line.get_xdata()[1]) == pytest.approx(math.degrees(np.angle(z)), abs=1e-6)


# --- the Monte Carlo cloud and the lateral map -------------------------------------------------------------------


@pytest.mark.parametrize("samples", [400, pytest.param(None, marks=pytest.mark.slow)], ids=["400", "shipped"])
def test_cloud_legend_keys_are_visible(run_cli, tmp_path, drawn, samples):
    """The shipped uncertain Navion (10 000 samples, seconds of drawing: the slow tier), and the same file with
    400 samples, whose legend is drawn the same way."""
    path = AIRCRAFT / "navion-uncertain.yaml"
    if samples is not None:
        text = path.read_text()
        assert "      samples: 10000\n" in text
        path = tmp_path / "navion-uncertain.yaml"
        path.write_text(text.replace("      samples: 10000\n", f"      samples: {samples}\n"))
    result = run_cli("plot", path, "-o", tmp_path / "cloud.png")
    assert result.exit_code == 0, result.stderr
    fig, (cloud,) = drawn[0]
    collections = cloud["collections"]
    assert collections and all(c.get_alpha() < 0.5 for c in collections.values())  # the cloud itself is faint
    legend = fig.axes[0].get_legend()
    keys = [h for h in legend.legend_handles if hasattr(h, "get_sizes")]
    assert len(keys) >= len(collections)
    for key in keys:
        assert key.get_alpha() in (None, 1.0)
        assert min(key.get_sizes()) >= 30  # as large as an exact root's marker (42 pt^2), not the 6 pt^2 dots
    assert min(t.get_fontsize() for t in legend.get_texts()) >= 8


def _characteristic(real_root, pair_sigma):
    """A characteristic(x, y) -> (..., 5) a4..a0 of (λ - r)(λ + 1)(λ² - 2σλ + σ² + 1), r = real_root(x, y) and
    σ = pair_sigma(x, y): its real root crosses zero where r does, its pair where σ does."""

    def characteristic(x, y):
        x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        sigma = pair_sigma(x, y)
        roots = np.stack([real_root(x, y), -np.ones_like(x), sigma + 1j, sigma - 1j], axis=-1)
        coefficients = np.zeros(x.shape + (5,), complex)
        coefficients[..., 0] = 1.0
        for k in range(4):
            coefficients[..., 1:] = coefficients[..., 1:] - roots[..., k, None] * coefficients[..., :-1]
        return coefficients.real

    return characteristic


def test_lateral_map_range_centres_on_the_aircraft_when_both_boundaries_are_far():
    from stabcheck.plots import lateral_map

    # Point (1, -1); the real root crosses at x = 30, the pair at y = -30: neither within [0, 3] x [-3, 0].
    far = _characteristic(lambda x, y: (x - 30.0) / 100.0, lambda x, y: (y + 30.0) / 100.0)
    (x_low, x_high), (y_low, y_high) = lateral_map.default_ranges(1.0, -1.0, far)
    assert (x_low + x_high) / 2 == pytest.approx(1.0) and (y_low + y_high) / 2 == pytest.approx(-1.0)
    assert x_low < 30.0 < x_high and y_low < -30.0 < y_high  # both boundaries are still shown
    # One boundary near (the real root crosses at x = 2): the range starts at the origin as before.
    near = _characteristic(lambda x, y: (x - 2.0) / 100.0, lambda x, y: (y + 30.0) / 100.0)
    (x_low, x_high), (y_low, y_high) = lateral_map.default_ranges(1.0, -1.0, near)
    assert (x_low, y_high) == (0.0, 0.0) and x_high > 2.0 and y_low < -30.0
