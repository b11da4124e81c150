"""A sweep kept as arrays (envelope.columns.GridColumns) reports what the point-by-point run reports.

The reference builds every grid point as its own FlightCondition (envelope.points.point_condition), checks
them with engine.check_conditions and keeps each as a PointResult, so neither the array stack nor the column
writers take part in it. Compared: every PointResult
(names, modes, checks with messages, Levels, problems), the envelope's verdict, failed points, rules
and worst points, and the CSV and JSON reports character for character, under both profiles, with
grid points that are not valid flight conditions and chunk boundaries inside the grid.
"""

from __future__ import annotations

import math

import pytest

from stabcheck import engine
from stabcheck.config import load_config
from stabcheck.envelope import run
from stabcheck.envelope.columns import GridColumns
from stabcheck.envelope.grid import point_name
from stabcheck.envelope.points import point_condition
from stabcheck.envelope.results import PointList, PointMode, PointResult
from stabcheck.io.aircraft_file import InputError
from stabcheck.report import RenderOptions, csv_report, render

# The Navion of aircraft/navion.yaml (Nelson 1998, examples 4.3 and 5.3) over a sweep whose corners leave the
# envelope: mass.C = 1e-300 slug ft^2 is refused by the loader at each of those points (a point that is not a
# valid flight condition), Cnb = -0.05 is directionally unstable (some rules fail there).
TEXT = """stabcheck: 1
aircraft: Navion sweep
class: I
units: imperial
reference: {S: 184.0, c: 5.7, b: 33.4}
mass: {W: 2750.0, A: 1048.0, B: 3000.0, C: 3530.0}
conditions:
  - name: sweep
    V: 176.0
    altitude: 0
    g: 32.2
    category: B
    coefficients: {CD: 0.05, CLa: 4.44, CDa: 0.33, Cma: -0.683, Cmadot: -4.36, Cmq: -9.96, CYb: -0.564,
      Clb: -0.074, Cnb: 0.0701, Clp: -0.410, Cnp: -0.0575, Clr: 0.107, Cnr: -0.125}
    sweep:
      V: [90, 176, 260]
      coefficients.Cnb: [-0.05, 0.0701, 0.2]
      mass.C: [1.0e-300, 3530, 4000]
"""


def _point_by_point(condition, names, rows, config, grading, options) -> PointList:
    """The grid points ``rows`` one FlightCondition each, checked by engine.check_conditions, as PointResults."""
    built = []
    for row in rows:
        try:
            built.append(point_condition(condition, names, row))
        except InputError as exc:
            built.append("; ".join(p.message for p in exc.problems))
    results = iter(engine.check_conditions([c for c in built if not isinstance(c, str)], config, grading))
    records = []
    for row, point in zip(rows, built, strict=True):
        name, values = point_name(condition.name, names, row), {n: float(v) for n, v in zip(names, row, strict=True)}
        if isinstance(point, str):
            records.append(PointResult(name, values, problem=point, min_probability=options.min_probability))
            continue
        result = next(results)
        assert result.failure is None
        modes = {n: PointMode(m.exact, m.identification) for n, m in result.modes.items()}
        records.append(
            PointResult(name, values, modes, result.checks, result.level, min_probability=options.min_probability)
        )
    return PointList(records)


def _check(tmp_path, monkeypatch, profile: str, columns: bool, chunk: int | None = None):
    path = tmp_path / "sweep.yaml"
    path.write_text(TEXT)
    if not columns:
        monkeypatch.setattr(run, "_grid_columns", _point_by_point)
    if chunk is not None:
        monkeypatch.setattr(run, "CHUNK", chunk)
    config = load_config([str(path)], None, profile)
    results = engine.check_paths([str(path)], profile, config)
    monkeypatch.undo()
    return results


@pytest.mark.parametrize("profile", ["notes", "mil-f-8785c"])
@pytest.mark.parametrize("chunk", [None, 5])
def test_columns_report_what_the_point_by_point_run_reports(tmp_path, monkeypatch, profile, chunk):
    new = _check(tmp_path, monkeypatch, profile, columns=True, chunk=chunk)
    old = _check(tmp_path, monkeypatch, profile, columns=False)
    envelope, reference = new[0].conditions[0].envelope, old[0].conditions[0].envelope
    parts = [p for p in envelope.points.parts if isinstance(p, GridColumns)]
    assert len(parts) == (1 if chunk is None else math.ceil(27 / chunk))  # the arrays were used, in chunks
    assert len(envelope.points) == len(reference.points) == 27
    assert list(envelope.points) == list(reference.points)
    problems = [p.problem for p in envelope.points]
    assert sum(p is not None for p in problems) == 9  # the mass.C = 1e-300 rows
    assert any(not p.passed for p in envelope.points if p.problem is None)  # Cnb = -0.05 fails some rule
    assert any(p.passed for p in envelope.points)
    assert envelope.passed is reference.passed is False
    assert envelope.failed_points == reference.failed_points
    assert envelope.rules == reference.rules and envelope.rules
    worst, expected = envelope.worst_points(), reference.worst_points()
    assert list(worst) == list(expected) and worst
    assert all(worst[r][0].name == expected[r][0].name and worst[r][1] == expected[r][1] for r in worst)
    if profile == "mil-f-8785c":
        assert any(p.level is not None for p in envelope.points)
    for name in ("csv", "json", "table", "github", "junit"):
        options = RenderOptions(profile=profile, width=200)
        assert render(name, new, options) == render(name, old, options), name


def test_points_index_like_a_tuple(tmp_path, monkeypatch):
    points = _check(tmp_path, monkeypatch, "notes", columns=True, chunk=7)[0].conditions[0].envelope.points
    every = list(points)
    assert [points[i] for i in range(len(points))] == every
    assert points[-1] == every[-1] and points[3:9] == every[3:9]
    with pytest.raises(IndexError):
        points[len(points)]


@pytest.mark.parametrize("name", ["json", "csv"])
def test_streamed_report_is_the_rendered_report_in_pieces(tmp_path, monkeypatch, name):
    """report.write_report hands the text out piece by piece (json: between grid points once FLUSH pieces are
    held; csv: after each part of about a megabyte); joined, the pieces are render's text."""
    from stabcheck.report import json_report, write_report

    results = _check(tmp_path, monkeypatch, "notes", columns=True, chunk=4)
    monkeypatch.setattr(json_report, "FLUSH", 50)
    monkeypatch.setattr(csv_report, "PIECE", 100)
    pieces: list[str] = []
    write_report(name, results, RenderOptions(), pieces.append)
    assert len(pieces) > 5
    assert "".join(pieces) == render(name, results, RenderOptions())
