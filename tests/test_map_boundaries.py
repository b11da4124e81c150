"""The map's boundaries are where a lateral root crosses (issue 23.4), held against roots computed here.

For every boundary point of ``stabcheck map --format json`` the point's two parameters are written into
the aircraft file (one condition per point and side), the file is loaded as a user's file is
(io.aircraft_file.load_file), and the lateral 4x4 system of SPEC section 1.1 is built here from the loaded
condition and solved by numpy.linalg.eigvals: a step of 1e-6 of the axis range across the boundary (along
its normal) changes the number of roots right of the boundary's line (Re λ = 0 for a neutral boundary,
ln 2 / 20 for the time-to-double line). The roots never pass through the map's code.
"""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest

pytest.importorskip("contourpy")

from stabcheck.io.aircraft_file import load_file
from tests.conftest import ROOT

STEP = 1e-6  # of the axis range, across the boundary
LEVEL = {"neutral": 0.0, "time-to-double-20s": math.log(2) / 20}


def lateral_roots(condition) -> np.ndarray:
    """The lateral roots [1/s] of SPEC section 1.1, built here: M x' = K x, state (v, p, r, phi)."""
    d, mass = condition.lateral, condition.mass
    m, A, C, E = mass.m, mass.A, mass.C, mass.E or 0.0
    U0, W0 = condition.V * math.cos(condition.alpha0), condition.V * math.sin(condition.alpha0)
    theta0 = condition.alpha0 + condition.gamma0
    M = np.array([[m, 0, 0, 0], [0, A, -E, 0], [0, -E, C, 0], [0, 0, 0, 1.0]])
    K = np.array(
        [
            [d["Yv"], d["Yp"] + m * W0, d["Yr"] - m * U0, m * condition.g * math.cos(theta0)],
            [d["Lv"], d["Lp"], d["Lr"], 0.0],
            [d["Nv"], d["Np"], d["Nr"], 0.0],
            [0.0, 1.0, math.tan(theta0), 0.0],
        ]
    )
    return np.linalg.eigvals(np.linalg.solve(M, K))


def with_points(text: str, keys: tuple[str, str], points: np.ndarray) -> str:
    """The file ``text`` with its first condition written once per point, ``keys`` set to the point's values."""
    head, _, rest = text.partition("conditions:\n")
    block = rest.split("\n  - name:")[0] + "\n"
    blocks = []
    for i, values in enumerate(points):
        b = re.sub(r"^  - name: .*$", f"  - name: p{i}", block, count=1, flags=re.M)
        for key, value in zip(keys, values, strict=True):
            b, n = re.subn(rf"^(\s+){key}: *[-+0-9.eE]+", rf"\g<1>{key}: {float(value)!r}", b, count=1, flags=re.M)
            assert n == 1, key
        blocks.append(b)
    return head + "conditions:\n" + "".join(blocks)


def normals(points: np.ndarray, span: np.ndarray) -> np.ndarray:
    """Unit normals of a polyline in axis-range fractions (from its neighbours)."""
    scaled = points / span
    tangent = np.gradient(scaled, axis=0)
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    return normal / np.hypot(normal[:, 0], normal[:, 1])[:, None]


def check_boundaries(run_cli, tmp_path, path, *args) -> dict:
    result = run_cli("map", "--format", "json", *args, path)
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    keys = (data["x"].rpartition(".")[2], data["y"].rpartition(".")[2])
    span = np.array([np.ptp(data["x_range"]), np.ptp(data["y_range"])])
    assert (span > 0).all()
    sides, owners = [], []
    for b in data["boundaries"]:
        points = np.asarray(b["points"])
        step = STEP * normals(points, span) * span
        for i, point in enumerate(points):
            sides += [point + step[i], point - step[i]]
            owners.append((b["kind"], b["mode"], tuple(point)))
    text = path.read_text()
    written = tmp_path / "points.yaml"
    written.write_text(with_points(text, keys, np.array(sides)))
    conditions = load_file(written).conditions
    assert len(conditions) == 2 * len(owners) > 0
    for k, (kind, mode, point) in enumerate(owners):
        level = LEVEL[kind]
        above = [int(np.sum(lateral_roots(c).real > level)) for c in conditions[2 * k : 2 * k + 2]]
        assert above[0] != above[1], (kind, mode, point, above)
    return data


NAVION = ROOT / "aircraft" / "navion.yaml"
NO_DIHEDRAL = ROOT / "aircraft" / "failing-spiral-divergence.yaml"
B747 = ROOT / "aircraft" / "boeing-747-cruise.yaml"


def test_every_navion_boundary_point_is_a_root_crossing(run_cli, tmp_path):
    data = check_boundaries(run_cli, tmp_path, NAVION, "--steps", "60")
    kinds = {(b["mode"], b["kind"]) for b in data["boundaries"]}
    assert kinds == {("dutch_roll", "neutral"), ("spiral", "neutral"), ("spiral", "time-to-double-20s")}


def test_a_zero_derivative_still_gets_a_range_that_shows_both_boundaries(run_cli, tmp_path):
    """failing-spiral-divergence.yaml writes Clb = 0: the default range is not [0, 0], it holds the point and
    both neutral boundaries, and every boundary point is a crossing."""
    data = check_boundaries(run_cli, tmp_path, NO_DIHEDRAL, "--steps", "50")
    assert data["point"] == [0.0701, 0.0]
    (y0, y1) = data["y_range"]
    assert y0 < 0.0 < y1
    assert {b["mode"] for b in data["boundaries"] if b["kind"] == "neutral"} == {"dutch_roll", "spiral"}


def test_other_axes_and_dimensional_derivatives_boundaries_are_root_crossings(run_cli, tmp_path):
    """Clp against Clb (where the names jump, issue 23.4) and the 747's dimensional Nv, Lv (with Ixz)."""
    check_boundaries(run_cli, tmp_path, NAVION, "--steps", "40", "--x", "coefficients.Clp")
    check_boundaries(run_cli, tmp_path, B747, "--steps", "40")
