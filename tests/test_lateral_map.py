"""The lateral stability map (notes Fig. 5, SPEC section 7), tested by its content.

The boundaries drawn must be where the exact real parts cross their levels (0 for the Dutch roll
and the spiral, ln 2 / T2 for the spiral's time to double), the Navion's point must be in the
all-stable region, and moving Cnb past the spiral boundary must fail the engine's rule.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

pytest.importorskip("matplotlib")
from matplotlib.figure import Figure

from stabcheck import engine
from stabcheck.io.aircraft_file import load_file
from stabcheck.plots import commands, lateral_map
from stabcheck.report import json_report
from tests.conftest import ROOT
from tests.test_plots import navion_condition_json

NAVION = ROOT / "aircraft" / "navion.yaml"


def navion_map(steps=80):
    condition = load_file(NAVION).conditions[0]
    evaluate = lateral_map.stack_evaluator(condition)
    characteristic = lateral_map.polynomial_evaluator(condition)
    x0, y0 = condition.lateral["Nv"], condition.lateral["Lv"]
    x_range, y_range = lateral_map.default_ranges(x0, y0, characteristic)
    x, y = np.linspace(*x_range, steps), np.linspace(*y_range, steps)
    grid = lateral_map.lateral_grid(evaluate, characteristic, x, y)
    return condition, evaluate, grid, (x0, y0)


def test_the_characteristic_polynomial_is_the_one_of_the_roots():
    """a4..a0 on a few grid points are numpy.poly of the engine-independent eigenvalues of M^-1 K (built by
    numpy.linalg.eig from physics.equations' matrices), to 1e-9 of the largest coefficient."""
    from stabcheck.physics import equations

    condition = load_file(NAVION).conditions[0]
    characteristic = lateral_map.polynomial_evaluator(condition)
    nv, lv = condition.lateral["Nv"], condition.lateral["Lv"]
    for x, y in [(nv, lv), (0.0, 0.0), (-2 * nv, 3 * lv), (4 * nv, -lv)]:
        d = {**condition.lateral, "Nv": x, "Lv": y}
        mass, stiffness = equations.lateral_matrices(
            d, condition.mass.m, condition.mass.A, condition.mass.C, 0.0, condition.V, 0.0, 0.0, condition.g
        )
        expected = np.real(np.poly(np.linalg.eigvals(np.linalg.solve(mass, stiffness))))
        found = characteristic(np.array([x]), np.array([y]))[0]
        np.testing.assert_allclose(found, expected, rtol=0, atol=1e-9 * np.abs(expected).max())


def test_boundaries_are_polished_onto_the_crossing_and_labelled_by_the_named_root():
    """At every boundary point the crossing function is zero to rounding (not to a grid cell: a step of one
    cell moves it far from zero), and the root the engine names there (the Dutch roll's real part, the
    spiral's root) is at the boundary's level."""
    _, evaluate, grid, _ = navion_map()
    records = lateral_map.boundaries(grid)
    kinds = {(r["mode"], r["kind"]) for r in records}
    assert kinds == {("dutch_roll", "neutral"), ("spiral", "neutral"), ("spiral", "time-to-double-20s")}
    cell = np.array([grid.x[1] - grid.x[0], grid.y[1] - grid.y[0]])
    for record in records:
        points = np.asarray(record["points"])
        level = 0.0 if record["kind"] == "neutral" else math.log(2) / 20
        polynomial = grid.characteristic(points[:, 0], points[:, 1])
        values = np.array([lateral_map.real_crossing(polynomial, level), lateral_map.pair_crossing(polynomial, level)])
        moved = grid.characteristic(points[:, 0] + cell[0], points[:, 1] + cell[1])
        off = np.array([lateral_map.real_crossing(moved, level), lateral_map.pair_crossing(moved, level)])
        which = np.nanargmin(np.abs(values), axis=0)  # the crossing function that is zero there
        here = np.abs(values[which, np.arange(len(points))])
        there = np.abs(off[which, np.arange(len(points))])
        assert np.all(here <= 1e-6 * np.nanmedian(there)), record["mode"]
        dutch, spiral = evaluate(points[:, 0], points[:, 1])
        named = dutch if record["mode"] == "dutch_roll" else spiral
        np.testing.assert_allclose(named, level, atol=1e-6)


def test_navion_point_is_in_the_all_stable_region():
    _, evaluate, grid, point = navion_map()
    fig = Figure()
    ax = fig.subplots()
    drawn = lateral_map.draw_lateral_map(ax, [(None, grid)], point, "Nv", "−Lv")
    assert drawn["point_region"] == lateral_map.ALL_STABLE
    dutch, spiral = evaluate(np.array([point[0]]), np.array([point[1]]))
    assert lateral_map.region(dutch[0], spiral[0]) == lateral_map.ALL_STABLE
    # the engine agrees: Navion's exact Dutch roll and spiral are stable
    modes = navion_condition_json()["modes"]
    assert modes["dutch_roll"]["exact"]["eigenvalues"][0][0] < 0 and modes["spiral"]["exact"]["eigenvalues"][0][0] < 0
    texts = {t.get_text() for t in ax.texts}
    assert {lateral_map.DUTCH_UNSTABLE, lateral_map.ALL_STABLE, lateral_map.SPIRAL_UNSTABLE} <= texts


def crossing_x(records, kind, y):
    """x where the spiral boundary of ``kind`` crosses the height y (linear in the polyline)."""
    for r in records:
        if r["mode"] == "spiral" and r["kind"] == kind:
            p = np.asarray(r["points"])
            order = np.argsort(p[:, 1])
            if p[:, 1].min() <= y <= p[:, 1].max():
                return float(np.interp(y, p[order, 1], p[order, 0]))
    raise AssertionError(f"no {kind} boundary at y = {y}")


def test_moving_cnb_past_the_spiral_boundary_fails_the_rule(tmp_path):
    _, data, _ = commands.lateral_map_data(str(NAVION), {"steps": 120})
    y0 = data["point"][1]
    neutral = crossing_x(data["boundaries"], "neutral", y0)
    limit = crossing_x(data["boundaries"], "time-to-double-20s", y0)
    assert data["point"][0] < neutral < limit
    text = NAVION.read_text()
    assert "Cnb: 0.0701" in text

    def spiral_check(cnb):
        path = tmp_path / f"navion-{cnb:.5f}.yaml"
        path.write_text(text.replace("Cnb: 0.0701", f"Cnb: {cnb:.6g}"))
        result = engine.check_file(str(path))
        (check,) = [c for c in result.conditions[0].checks if c.rule == "spiral-time-to-double"]
        return check

    assert spiral_check(0.0701).passed is True
    between = spiral_check((neutral + limit) / 2)  # spiral unstable, doubling in more than 20 s
    assert between.passed is True and between.value > 20
    beyond = spiral_check(limit * 1.1)
    assert beyond.passed is False and beyond.value < 20


def test_map_json_has_the_spec_shape(capsys):
    code = commands.map_files([str(NAVION)], None, {"format": "json", "steps": 40, "altitudes": [0.0, 6000.0]})
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    assert (data["x"], data["y"]) == ("coefficients.Cnb", "coefficients.Clb")
    assert data["point"] == pytest.approx([0.0701, -0.074])
    assert len(data["x_range"]) == 2 and len(data["y_range"]) == 2
    altitudes = {b["altitude"] for b in data["boundaries"]}
    assert altitudes == {0.0, 6000.0}
    for b in data["boundaries"]:
        assert set(b) == {"mode", "kind", "altitude", "points"} and len(b["points"][0]) == 2
    # the Dutch-roll boundary moves with altitude (coefficients re-dimensionalised at the new density)
    dutch = {b["altitude"]: np.asarray(b["points"]) for b in data["boundaries"] if b["mode"] == "dutch_roll"}
    assert not np.allclose(dutch[0.0][:5], dutch[6000.0][:5])


def hand_written(tmp_path, cnb: float, clb: float, altitude: float | None = None) -> dict:
    """The engine's JSON record of the Navion written by hand with Cnb, Clb (and altitude instead of rho)."""
    text = NAVION.read_text()
    assert "Cnb: 0.0701" in text and "Clb: -0.074" in text and "    rho: 0.002378\n" in text
    text = text.replace("Cnb: 0.0701", f"Cnb: {cnb!r}").replace("Clb: -0.074", f"Clb: {clb!r}")
    if altitude is not None:
        text = text.replace("    rho: 0.002378\n", f"    altitude: {altitude!r}\n")
    path = tmp_path / "navion-by-hand.yaml"
    path.write_text(text)
    return json_report.json_report(engine.check_paths([str(path)]))["files"][0]["conditions"][0]


@pytest.mark.parametrize(
    "cnb, clb, altitude", [(0.0701, -0.074, None), (0.15, -0.02, None), (0.03, -0.25, 6000.0), (-0.01, -0.105, None)]
)
def test_the_stacked_evaluator_is_the_engine_on_the_condition_written_by_hand(tmp_path, cnb, clb, altitude):
    """Each grid row is the coefficients block with Cnb, Clb replaced, made dimensional as the loader does
    (at the altitude's density): its Dutch-roll and spiral real parts are the engine's for that file, to
    rounding (1e-9 relative). The last point (weathercock-unstable Cnb < 0) couples roll and spiral into one
    oscillation: the spiral value there is that pair's real part, which spiral-time-to-double judges."""
    from stabcheck.io.atmosphere import density

    condition = load_file(NAVION).conditions[0]
    ratio = 1.0 if altitude is None else density(altitude, "imperial") / condition.rho
    evaluate = lateral_map.stack_evaluator(condition, "Cnb", "Clb", True, ratio)
    dutch, spiral = evaluate(np.array([[cnb]]), np.array([[clb]]))
    assert dutch.shape == spiral.shape == (1, 1)
    record = hand_written(tmp_path, cnb, clb, altitude)
    found = {name: mode["exact"]["eigenvalues"] for name, mode in record["modes"].items() if mode.get("exact")}
    assert dutch[0, 0] == pytest.approx(max(re for re, _ in found["dutch_roll"]), rel=1e-9)
    coupled = cnb < 0
    assert ("roll_spiral" in found and "spiral" not in found) is coupled, sorted(found)
    judged = found["roll_spiral" if coupled else "spiral"]
    assert spiral[0, 0] == pytest.approx(max(re for re, _ in judged), rel=1e-9)
    (check,) = [c for c in record["checks"] if c["rule"] == "spiral-time-to-double"]
    assert ("roll–spiral" in check["message"]) is coupled


def test_the_stacked_evaluator_holds_dimensional_derivatives_as_written():
    condition = load_file(NAVION).conditions[0]
    evaluate = lateral_map.stack_evaluator(condition, "Nv", "Lv")
    nv, lv = condition.lateral["Nv"], condition.lateral["Lv"]
    dutch, spiral = evaluate(np.array([nv, 2 * nv]), np.array([lv, lv]))
    modes = navion_condition_json()["modes"]
    assert dutch[0] == pytest.approx(modes["dutch_roll"]["exact"]["eigenvalues"][0][0], rel=1e-9)
    assert spiral[0] == pytest.approx(modes["spiral"]["exact"]["eigenvalues"][0][0], rel=1e-9)
    assert spiral[1] > spiral[0]  # more weathercock stability moves the spiral towards divergence (notes Fig. 5)
    with pytest.raises(ValueError, match="held as written"):
        lateral_map.stack_evaluator(condition, "Nv", "Lv", False, 0.8)(np.array([nv]), np.array([lv]))


@pytest.mark.parametrize("vectorised", [True, False])
def test_polish_finds_the_zero_along_the_normal_with_either_root_finder(monkeypatch, vectorised):
    """A line of vertices near the zero set of f = (x - 0.3)(1 + y) + 0.1 y (a curve, x = 0.3 - 0.1 y / (1 + y))
    is moved onto it to 1e-12 of the range, by scipy's elementwise find_root or, without it (scipy before
    1.15), by brentq vertex by vertex; a vertex with no zero within 4 cells is dropped."""
    import sys

    if not vectorised:
        monkeypatch.setitem(sys.modules, "scipy.optimize.elementwise", None)  # its import raises ImportError
    y = np.linspace(0.0, 1.0, 11)
    exact = 0.3 - 0.1 * y / (1 + y)
    line = np.column_stack([exact + 0.01 * np.cos(7 * y), y])  # off the curve by up to a cell

    def function(px, py):
        return (px - 0.3) * (1 + py) + 0.1 * py

    span, cell = np.array([1.0, 1.0]), 0.02
    polished = lateral_map.polish(line, function, span, cell)
    assert np.all(np.isfinite(polished))
    np.testing.assert_allclose(function(polished[:, 0], polished[:, 1]), 0.0, atol=1e-12)
    far = lateral_map.polish(line + [0.5, 0.0], function, span, cell)  # no zero within 4 cells: dropped
    assert np.isnan(far).all()
