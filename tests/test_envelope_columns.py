"""A sweep kept as arrays (envelope.columns.GridColumns) reports what the point-by-point run reports.

The reference is the run that builds every grid point through the loader and checks it as its own
condition (envelope.run with ``build_points`` unavailable: the path an AVL-linked condition takes),
so neither the array builder nor the column writers take part in it. Compared: every PointResult
(names, modes, checks with messages, Levels, problems), the envelope's verdict, failed points, rules
and worst points, and the CSV and JSON reports character for character, under both profiles, with
grid points that are not valid flight conditions and chunk boundaries inside the grid.
"""

from __future__ import annotations

import json
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stabcheck import engine
from stabcheck.config import load_config
from stabcheck.envelope import run
from stabcheck.envelope.columns import GridColumns
from stabcheck.report import RenderOptions, csv_report, render
from stabcheck.report.json_text import dumps
from stabcheck.text_safety import json_safe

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


def _check(tmp_path, monkeypatch, profile: str, columns: bool, chunk: int | None = None):
    path = tmp_path / "sweep.yaml"
    path.write_text(TEXT)
    if not columns:
        monkeypatch.setattr(run, "build_points", lambda *args: None)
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


# json.dumps's own indented text is the reference for report.json_text.dumps.
SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(2**70), 2**70),
    st.floats(allow_nan=False, allow_infinity=False),
    st.text(max_size=8),
)
KEYS = st.one_of(
    st.text(max_size=6), st.integers(-5, 5), st.booleans(), st.none(), st.floats(allow_nan=False, allow_infinity=False)
)
VALUES = st.recursive(
    SCALARS,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4), st.tuples(inner, inner), st.dictionaries(KEYS, inner, max_size=4)
    ),
    max_leaves=30,
)


def without_negative_zero(value):
    """``value`` with every -0.0 (as a value or a key) made 0.0: the report never shows a negative zero."""
    if isinstance(value, float):
        return value + 0.0
    if isinstance(value, dict):
        return {without_negative_zero(k): without_negative_zero(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [without_negative_zero(v) for v in value]
    return value


@settings(max_examples=400, deadline=None)
@given(VALUES)
def test_json_text_is_json_dumps_indented_text(value):
    """json.dumps's text, except that a negative zero is written 0.0."""
    expected = json.dumps(json_safe(without_negative_zero(value)), indent=2, ensure_ascii=False, allow_nan=False)
    assert dumps(value) == expected


def test_json_text_never_writes_a_negative_zero():
    assert dumps({-0.0: [-0.0, 0.0, -1e-300]}) == '{\n  "0.0": [\n    0.0,\n    0.0,\n    -1e-300\n  ]\n}'


@pytest.mark.parametrize("value", ["lone \ud800 surrogate", {"k\udfff": ['\x00\n"\\ é \u2028']}, [[[]], {}]])
def test_json_text_escapes_as_the_json_report_did(value):
    assert dumps(value) == json.dumps(json_safe(value), indent=2, ensure_ascii=False, allow_nan=False)


@pytest.mark.parametrize("value", [math.nan, [math.inf], {"x": -math.inf}, {math.nan: 1}])
def test_json_text_refuses_what_json_refuses(value):
    with pytest.raises(ValueError):
        json.dumps(value, allow_nan=False)
    with pytest.raises(ValueError):
        dumps(value)


@pytest.mark.parametrize("value", [object(), {(1, 2): 3}, {1j: 2}])
def test_json_text_refuses_an_object_json_cannot_encode(value):
    with pytest.raises(TypeError):
        json.dumps(value)
    with pytest.raises(TypeError):
        dumps(value)


@pytest.mark.parametrize("name", ["json", "csv"])
def test_streamed_report_is_the_rendered_report_in_pieces(tmp_path, monkeypatch, name):
    """report.write_report hands the text out piece by piece (json: between grid points once FLUSH pieces are
    held; csv: after each part of about a megabyte); joined, the pieces are render's text."""
    from stabcheck.report import json_text, write_report

    results = _check(tmp_path, monkeypatch, "notes", columns=True, chunk=4)
    monkeypatch.setattr(json_text, "FLUSH", 50)
    monkeypatch.setattr(csv_report, "PIECE", 100)
    pieces: list[str] = []
    write_report(name, results, RenderOptions(), pieces.append)
    assert len(pieces) > 5
    assert "".join(pieces) == render(name, results, RenderOptions())
