"""The vectorised point builder (envelope/points.py) against the loader, row by row.

The reference is independent of the builder: each row written into the condition's mapping and converted
by the loader (io.aircraft_file.point_condition, the code that converts a condition written by hand), then
stacked by ConditionStack.from_conditions. The builder must give the same arrays bit for bit (the same
IEEE operations in the same order), reject exactly the rows the loader rejects with the loader's own
problem text, and the envelope run through it must give the same records, P(pass) and worst cases as
the run point by point (envelope.run._evaluate).
"""

from __future__ import annotations

import numpy as np
import pytest

from stabcheck.config import default_config
from stabcheck.envelope import run
from stabcheck.envelope.points import build_points
from stabcheck.io.aircraft_file import InputError, load_text, point_condition
from stabcheck.physics.stack import ConditionStack
from stabcheck.rules import Grading

HEAD = """stabcheck: 1
aircraft: test
units: {units}
reference: {{S: 184.0, c: 5.7, b: 33.4}}
mass: {{W: 2750.0, A: 1048.0, B: 3000.0, C: 3530.0}}
conditions:
"""
COEFFICIENTS = """    coefficients: {CD: 0.05, CLa: 4.44, CDa: 0.33, Cma: -0.683, Cmadot: -4.36, Cmq: -9.96, CLq: 3.9,
      CYb: -0.564, Clb: -0.074, Cnb: 0.0701, Clp: -0.410, Cnp: -0.0575, Clr: 0.107, Cnr: -0.125, CYr: 0.2}
"""
DERIVATIVES = """    derivatives: {Xu: -8.9, Xw: 5.3, Zu: -55.0, Zw: -184.0, Zq: 0.5, Mw: -2200.0, Mq: -9000.0,
      Mwdot: -880.0, Yv: -35.0, Lv: -300.0, Lp: -4500.0, Lr: 1500.0, Nv: 500.0, Np: -200.0, Nr: -1500.0}
"""
CONCISE = """    concise: {primed: true, Xu: -0.045, Xw: 0.036, Zu: -0.37, Zw: -2.02, Mw: -0.05, Mq: -2.05,
      Mwdot: -0.005, Ybeta: -45.7, Lbeta: -15.98, Lp: -8.4, Lr: 2.19, Nbeta: 4.49, Np: -0.35, Nr: -0.76}
"""
# (units, condition head, block, paths with (low, high) of the random rows)
CASES = {
    "coefficients, altitude": (
        "imperial",
        "    V: 176.0\n    altitude: 0\n    g: 32.2\n",
        COEFFICIENTS,
        {
            "V": (100, 300),
            "altitude": (0, 20000),
            "mass.W": (2000, 3000),
            "mass.E": (-50, 50),
            "coefficients.Cnb": (0.02, 0.12),
            "coefficients.CLa": (3.5, 5.5),
            "coefficients.CYp": (-0.1, 0.1),
            "coefficients.CLu": (-0.2, 0.2),
        },
    ),
    "coefficients, rho, level CL": (
        "SI",
        "    V: 60.0\n    rho: 1.2\n    gamma0: 3\n",
        COEFFICIENTS,
        {
            "rho": (0.4, 1.3),
            "gamma0": (-10, 10),
            "g": (9.7, 9.9),
            "mass.m": (900, 1400),
            "mass.B": (2000, 4000),
            "coefficients.Cmq": (-12, -8),
        },
    ),
    "coefficients, CL given": (
        "imperial",
        "    V: 176.0\n    rho: 0.002378\n    g: 32.2\n    CL: 0.41\n",
        COEFFICIENTS,
        {"CL": (0.2, 0.6), "V": (150, 200), "mass.W": (2000, 3000)},
    ),
    "derivatives, body axes": (
        "SI",
        "    V: 60.0\n    rho: 1.2\n    axes: body\n    alpha0: 2\n",
        DERIVATIVES,
        {
            "V": (40, 80),
            "alpha0": (-5, 8),
            "mass.A": (800, 1300),
            "derivatives.Nv": (100, 900),
            "derivatives.Xq": (-1, 1),
            "mass.W": (2000, 3000),
        },
    ),
    "concise, primed, sideslip forms": (
        "SI",
        "    V: 60.0\n    altitude: 1000\n",
        CONCISE,
        {
            "V": (40, 80),
            "altitude": (0, 4000),
            "mass.C": (3000, 4000),
            "mass.E": (-100, 100),
            "concise.Nbeta": (1, 8),
            "concise.Lp": (-10, -6),
            "concise.Zwdot": (-0.1, 0.1),
            "mass.W": (2000, 3000),
        },
    ),
}


def condition_of(units: str, head: str, block: str, paths) -> object:
    """The condition of a file with ``head`` and ``block``, made a swept condition by a sweep of its first path."""
    first = next(iter(paths))
    text = HEAD.format(units=units) + "  - name: c\n" + head + block + f"    sweep:\n      {first}: [{{}}]\n"
    nominal = {"V": 176.0 if units == "imperial" else 60.0}
    value = nominal.get(first, sum(paths[first]) / 2)
    return load_text(text.replace("{}", repr(float(value))), "test.yaml").conditions[0]


def reference_stack(condition, names, rows) -> ConditionStack:
    return ConditionStack.from_conditions([point_condition(condition, names, row, "test.yaml") for row in rows])


def assert_same_stack(built: ConditionStack, expected: ConditionStack) -> None:
    """Bit for bit: every flight array and derivative array equal (NaN where the other is NaN), same presence."""
    for name, values in expected.flight.items():
        assert np.array_equal(built.flight[name], values, equal_nan=True), name
    for motion, values in expected.derivatives.items():
        assert np.array_equal(built.derivatives[motion], values, equal_nan=True), motion
        assert np.array_equal(built.present[motion], expected.present[motion]), motion


@pytest.mark.parametrize("case", list(CASES))
def test_builder_gives_the_loaders_stack_bit_for_bit(case):
    units, head, block, paths = CASES[case]
    condition = condition_of(units, head, block, paths)
    rng = np.random.default_rng(7)
    names = tuple(paths)
    lo, hi = (np.array(side, float) for side in zip(*paths.values(), strict=True))
    rows = rng.uniform(lo, hi, (40, len(names)))
    rows[:5, 1] = rows[5, 1]  # repeated values: the per-value evaluations are shared
    built = build_points(condition, names, rows, "test.yaml")
    assert built is not None and built.valid.all() and not built.problems
    assert_same_stack(built.stack, reference_stack(condition, names, rows))
    for j, name in enumerate(names):  # and each path alone (the others at their nominal values)
        one = build_points(condition, (name,), rows[:6, j : j + 1], "test.yaml")
        assert_same_stack(one.stack, reference_stack(condition, (name,), rows[:6, j : j + 1]))


def test_invalid_rows_fall_back_to_the_loader_with_its_problem_text():
    units, head, block, paths = CASES["coefficients, altitude"]
    condition = condition_of(units, head, block, paths)
    names = ("V", "altitude", "mass.E", "mass.W")
    rows = np.array(
        [
            [176.0, 0.0, 0.0, 2750.0],  # valid
            [-5.0, 0.0, 0.0, 2750.0],  # V not positive
            [176.0, 400000.0, 0.0, 2750.0],  # above the ISA table
            [176.0, 0.0, 1923.4, 2750.0],  # A C - E^2 = 1048 * 3530 - 1923.4^2 < 0
            [176.0, 0.0, 0.0, 1e-300],  # W: m = W/g makes m/(rho S c) underflow
            [176.0, 5000.0, 10.0, 2500.0],  # valid
        ]
    )
    built = build_points(condition, names, rows, "test.yaml")
    assert built.valid.tolist() == [True, False, False, False, False, True]
    for i in np.flatnonzero(~built.valid):
        with pytest.raises(InputError) as exc:
            point_condition(condition, names, rows[i], "test.yaml")
        assert built.problems[int(i)] == "; ".join(p.message for p in exc.value.problems)
    assert_same_stack(built.stack, reference_stack(condition, names, rows[built.valid]))


def _records(monkeypatch, condition, options, vectorised: bool):
    if not vectorised:
        monkeypatch.setattr(run, "build_points", lambda *args: None)
    config = default_config()
    result = run.evaluate_envelope(
        "test.yaml", condition, config, Grading(required_level=config.required_level), options
    )
    monkeypatch.undo()
    return result


def test_envelope_run_through_the_builder_equals_the_run_point_by_point(monkeypatch):
    """Records (names, modes, checks with messages, levels, problems), P(pass), redraws and worst cases."""
    text = (
        HEAD.format(units="imperial")
        + "  - name: c\n    V: 176.0\n    altitude: 0\n    g: 32.2\n"
        + COEFFICIENTS
        + "    sweep:\n      mass.C: [1.0e-300, 3530]\n      V: [130, 260]\n"
        "      altitude: [0, 9000]\n"
        "    uncertainty:\n      samples: 300\n      seed: 3\n      coefficients.Cnb: {relative: 0.9}\n"
        "      coefficients.Clb: {sigma: 0.08, distribution: normal}\n"
        "      mass.E: {from: -1950, to: 1950}\n"
    )
    condition = load_text(text, "test.yaml").conditions[0]
    options = run.EnvelopeOptions(worst_case=True)
    new = _records(monkeypatch, condition, options, vectorised=True)
    old = _records(monkeypatch, condition, options, vectorised=False)
    assert [p.problem is not None for p in new.points] == [True] * 4 + [False] * 4
    assert any(p.probability["all"].passes < p.probability["all"].n for p in new.points if p.probability)
    assert repr(new) == repr(old)
