"""Responses from trim to control inputs (physics.forced_response, ``stabcheck plot --kind response --input``).

Expected values, derived here and not read from stabcheck's response code: a step's closed form
x(t) = A^-1 (e^{At} - I) B u (the integral of e^{A s} B u over [0, t]); scipy.integrate.solve_ivp at
rtol 1e-10 across each constant piece; pulse and doublet as sums of delayed steps (linearity); the steady
state -A^-1 B u of a stable step. A and B are the reference case's (tests/data/reference/controls/).
"""

from __future__ import annotations

import csv
import io
import itertools
import json
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from stabcheck.io.aircraft_file import load_file
from stabcheck.physics import statespace
from stabcheck.physics.forced_response import ControlInput, forced_response, input_function, parse_input
from tests.conftest import ROOT

NAVION = ROOT / "tests" / "data" / "reference" / "controls" / "navion-nelson-controls.yaml"
PLAIN = ROOT / "aircraft" / "navion.yaml"
TIMES = np.array([0.0, 0.3, 1.0, 2.5, 7.0, 20.0])


def _system(motion: str) -> dict:
    return statespace.systems(load_file(NAVION).conditions[0], "imperial")[motion]


def _step_closed_form(A, B, u, t) -> np.ndarray:
    """A^-1 (e^{At} - I) B u at each t (0 before t = 0)."""
    return np.array(
        [np.linalg.solve(A, (expm(A * s) - np.eye(len(A))) @ B @ u) if s > 0 else np.zeros(len(A)) for s in t]
    )


def _response(system, inputs, t) -> np.ndarray:
    breaks = sorted({b for i in inputs for b in i.breakpoints()})
    return forced_response(system["A"], system["B"], t, input_function(inputs, system["inputs"]), breaks)


def _unit(system, surface, degrees) -> np.ndarray:
    u = np.zeros(len(system["inputs"]))
    u[system["inputs"].index(surface)] = math.radians(degrees)
    return u


@pytest.mark.parametrize(("motion", "surface"), [("longitudinal", "elevator"), ("lateral", "aileron")])
def test_step_equals_the_closed_form(motion, surface):
    s = _system(motion)
    x = _response(s, [ControlInput(surface, "step", -1.0)], TIMES)
    expected = _step_closed_form(s["A"], s["B"], _unit(s, surface, -1.0), TIMES)
    assert x == pytest.approx(expected, rel=1e-9, abs=1e-12)
    assert np.abs(expected[-1]).max() > 1e-3  # the response is not trivially zero


def test_doublet_and_rudder_pulse_equal_solve_ivp():
    s = _system("lateral")
    inputs = [ControlInput("aileron", "doublet", 3.0, 1.5), ControlInput("rudder", "pulse", -2.0, 0.7)]

    def u(t):
        a = _unit(s, "aileron", 3.0) * (1.0 if t < 1.5 else (-1.0 if t < 3.0 else 0.0))
        return a + (_unit(s, "rudder", -2.0) if t < 0.7 else 0.0)

    x, expected = np.zeros(4), [np.zeros(4)]
    edges = [0.0, 0.7, 1.5, 3.0, *TIMES[TIMES > 3.0]]
    times = sorted(set(edges) | set(TIMES))
    for a, b in itertools.pairwise(times):
        held = u(0.5 * (a + b))
        sol = solve_ivp(lambda _t, y, held=held: s["A"] @ y + s["B"] @ held, (a, b), x, rtol=1e-10, atol=1e-13)
        x = sol.y[:, -1]
        expected.append(x)
    by_time = dict(zip(times, expected, strict=True))
    got = _response(s, inputs, TIMES)
    assert got == pytest.approx(np.array([by_time[t] for t in TIMES]), rel=1e-6, abs=1e-9)


def test_pulse_is_a_step_minus_the_delayed_step():
    s = _system("longitudinal")
    T = 2.0
    t = np.linspace(0.0, 20.0, 81)
    step = _step_closed_form(s["A"], s["B"], _unit(s, "elevator", 2.0), t)
    delayed = _step_closed_form(s["A"], s["B"], _unit(s, "elevator", 2.0), t - T)
    assert _response(s, [ControlInput("elevator", "pulse", 2.0, T)], t) == pytest.approx(step - delayed, abs=1e-10)


def test_doublet_shape_and_response():
    d = ControlInput("elevator", "doublet", 4.0, 1.0)
    a = math.radians(4.0)
    assert [d.value(t) for t in (-0.1, 0.0, 0.99, 1.0, 1.99, 2.0, 5.0)] == [0.0, a, a, -a, -a, 0.0, 0.0]
    s = _system("longitudinal")
    t = np.linspace(0.0, 12.0, 49)
    u = _unit(s, "elevator", 4.0)
    expected = sum(k * _step_closed_form(s["A"], s["B"], u, t - delay) for k, delay in ((1, 0.0), (-2, 1.0), (1, 2.0)))
    assert _response(s, [d], t) == pytest.approx(expected, abs=1e-10)


@pytest.mark.parametrize(
    ("spec", "expected"),
    [
        ("elevator:step:-1", ControlInput("elevator", "step", -1.0)),
        ("aileron:pulse:0.5:2", ControlInput("aileron", "pulse", 2.0, 0.5)),
        ("rudder:doublet:1:-3", ControlInput("rudder", "doublet", -3.0, 1.0)),
    ],
)
def test_parse_input(spec, expected):
    assert parse_input(spec) == expected


@pytest.mark.parametrize(
    "spec", ["elevator", "elevator:step", "elevator:ramp:1", "elevator:pulse:1", "elevator:step:x", "e:pulse:0:1"]
)
def test_parse_input_rejects(spec):
    with pytest.raises(ValueError, match="expected SURFACE:step:DEGREES"):
        parse_input(spec)


def test_csv_columns_units_and_values(run_cli):
    ran = run_cli("plot", "--kind", "response", "--input", "aileron:step:1", "--format", "csv", NAVION)
    assert ran.exit_code == 0, ran.stderr
    rows = list(csv.reader(io.StringIO(ran.stdout)))
    assert rows[0] == ["t [s]", "v [ft/s]", "p [deg/s]", "r [deg/s]", "phi [deg]"]
    data = np.array(rows[1:], float)[::97]  # every 97th time (the closed form is one expm per time)
    assert data[-1, 0] > 10.0
    s = _system("lateral")
    expected = _step_closed_form(s["A"], s["B"], _unit(s, "aileron", 1.0), data[:, 0])
    expected[:, 1:] = np.degrees(expected[:, 1:])  # rates and angles drawn in degrees
    assert data[:, 1:] == pytest.approx(expected, rel=1e-8, abs=1e-10)


def test_json_columns_units_and_both_motions(run_cli, tmp_path):
    out = tmp_path / "r.json"
    ran = run_cli(
        "plot", "--kind", "response", "--input", "elevator:step:-1", "--input", "rudder:pulse:1:2",
        "--format", "json", "--time", "30", NAVION, "-o", out,
    )  # fmt: skip
    assert ran.exit_code == 0, ran.stderr
    doc = json.loads(out.read_text())
    assert [(c["name"], c["unit"]) for c in doc["columns"]] == [
        ("t", "s"), ("u", "ft/s"), ("w", "ft/s"), ("q", "deg/s"), ("theta", "deg"),
        ("v", "ft/s"), ("p", "deg/s"), ("r", "deg/s"), ("phi", "deg"),
    ]  # fmt: skip
    assert doc["series"]["t"][-1] == pytest.approx(30.0)
    assert doc["inputs"][1] == {"surface": "rudder", "shape": "pulse", "degrees": 2.0, "duration": 1.0}
    assert set(doc["series"]) == {c["name"] for c in doc["columns"]}


def test_unknown_surface_and_bad_spec_name_the_surfaces(run_cli, tmp_path):
    for spec in ("flap:step:1", "elevator:wiggle:1"):
        ran = run_cli("plot", "--kind", "response", "--input", spec, NAVION, "-o", tmp_path / "r.png")
        assert ran.exit_code == 2
        assert "elevator, aileron, rudder" in ran.stderr
        assert "Traceback" not in ran.stderr
    assert not (tmp_path / "r.png").exists()


def test_a_file_without_controls_says_why(run_cli, tmp_path):
    ran = run_cli("plot", "--kind", "response", "--input", "elevator:step:-1", PLAIN, "-o", tmp_path / "r.png")
    assert ran.exit_code == 2
    assert "no control surfaces (no controls: block)" in ran.stderr


def test_format_needs_an_input(run_cli):
    ran = run_cli("plot", "--kind", "response", "--format", "csv", NAVION)
    assert ran.exit_code == 2
    assert "give --input" in ran.stderr


def test_figure_starts_at_zero_and_settles_at_the_steady_state(run_cli, tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    from stabcheck.plots import plot_command

    calls = []
    real = plot_command.figure_for
    monkeypatch.setattr(plot_command, "figure_for", lambda *a: calls.append(real(*a)) or calls[-1])
    out = tmp_path / "r.png"
    ran = run_cli("plot", "--kind", "response", "--input", "elevator:step:-1", "--time", "900", NAVION, "-o", out)
    assert ran.exit_code == 0, ran.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    _fig, drawn = calls[0]
    (motion,) = drawn  # the elevator acts on the longitudinal motion only
    s = _system("longitudinal")
    assert np.all(np.linalg.eigvals(s["A"]).real < 0)
    u = _unit(s, "elevator", -1.0)
    steady = -np.linalg.solve(s["A"], s["B"] @ u) * np.array([1.0, 1.0, 180 / math.pi, 180 / math.pi])
    lines = [motion["lines"][state] for state in ("u", "w", "q", "theta")]
    assert [line.get_ydata()[0] for line in lines] == [0.0] * 4
    final = np.array([line.get_ydata()[-1] for line in lines])
    assert final == pytest.approx(steady, rel=1e-4, abs=1e-6)
    assert motion["linear_range"] is not None  # u settles 20 ft/s slower: past 10 % of V
    assert "leaves the\nlinear range" in motion["note"].get_text()


def test_time_sets_the_free_response_span_too(run_cli, tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    from stabcheck.plots import plot_command

    calls = []
    real = plot_command.figure_for
    monkeypatch.setattr(plot_command, "figure_for", lambda *a: calls.append(real(*a)) or calls[-1])
    ran = run_cli("plot", "--kind", "response", "--time", "12.5", PLAIN, "-o", tmp_path / "r.png")
    assert ran.exit_code == 0, ran.stderr
    assert [motion["t"][-1] for motion in calls[0][1]] == [12.5, 12.5]
    assert calls[0][1][0]["initial"].any()  # without --input: the free response from the disturbances


def test_input_is_for_the_response_only(run_cli, tmp_path):
    ran = run_cli("plot", "--input", "elevator:step:1", NAVION, "-o", tmp_path / "p.png")
    assert ran.exit_code == 2
    assert "--input is for --kind response" in ran.stderr


def test_an_actuators_lag_and_delay_equal_solve_ivp(run_cli, tmp_path):
    """The response through a first-order lag tau and a pure delay d equals the lateral equations integrated with
    the deflection's own equation delta' = (delta_c(t - d) - delta) / tau (SPEC §10: the responses use it)."""
    tau, d = 0.15, 0.1
    text = NAVION.read_text().replace(
        "aileron: {Cld: -0.134, max: 15}", f"aileron: {{Cld: -0.134, max: 15, actuator: {{lag: {tau}, delay: {d}}}}}"
    )
    assert "lag: 0.15" in text
    path = tmp_path / "actuated.yaml"
    path.write_text(text)
    ran = run_cli(
        "plot", "--kind", "response", "--input", "aileron:doublet:1:2", "--time", "6", "--format", "csv", path
    )
    assert ran.exit_code == 0, ran.stderr
    data = np.array(list(csv.reader(io.StringIO(ran.stdout)))[1:], float)[::37]
    s = _system("lateral")
    b = s["B"][:, s["inputs"].index("aileron")]
    a = math.radians(2.0)

    def command(t):
        t -= d
        return 0.0 if t < 0 else (a if t < 1 else (-a if t < 2 else 0.0))

    def f(t, z):
        return np.concatenate([s["A"] @ z[:4] + b * z[4], [(command(t) - z[4]) / tau]])

    solved = solve_ivp(f, (0.0, 6.0), np.zeros(5), method="DOP853", rtol=1e-11, atol=1e-13, t_eval=data[:, 0],
                       max_step=0.01)  # fmt: skip
    expected = solved.y[:4].T.copy()
    expected[:, 1:] = np.degrees(expected[:, 1:])
    assert data[:, 1:] == pytest.approx(expected, rel=1e-6, abs=1e-8)
    plain = run_cli("plot", "--kind", "response", "--input", "aileron:doublet:1:2", "--time", "6", "--format", "csv",
                    NAVION)  # fmt: skip
    assert np.array(list(csv.reader(io.StringIO(plain.stdout)))[1:], float)[1, 2] != data[1, 2]  # the lag acts


@pytest.mark.parametrize(
    "spec", ["elevator:step:-30", "elevator:step:16", "elevator:doublet:1:20", "aileron:step:15.5"]
)
def test_an_input_past_the_surfaces_travel_is_refused(run_cli, tmp_path, spec):
    """elevator max [-25, 15], aileron max 15: a command past either limit (a doublet reaches both signs) is an
    error that names the limit (exit 2), never a picture of a deflection the surface cannot make."""
    ran = run_cli("plot", "--kind", "response", "--input", spec, NAVION, "-o", tmp_path / "r.png")
    assert ran.exit_code == 2, ran.stdout
    assert "past its max" in ran.stderr and "Traceback" not in ran.stderr
    assert not (tmp_path / "r.png").exists()


def test_inputs_within_the_travel_and_summed_on_one_surface(run_cli, tmp_path):
    ok = run_cli("plot", "--kind", "response", "--input", "elevator:step:15", "--format", "csv", NAVION)
    assert ok.exit_code == 0, ok.stderr
    summed = run_cli(
        "plot", "--kind", "response", "--input", "elevator:step:10", "--input", "elevator:pulse:1:10",
        "--format", "csv", NAVION,
    )  # fmt: skip
    assert summed.exit_code == 2 and "to 20 deg, past its max [-25, 15]" in summed.stderr
