"""Envelope points (envelope/points.py) against the same conditions written out by hand and loaded, row by row.

The reference does not go through the point builder: each row is written into the condition of the YAML file
(PyYAML, the values at their dotted paths as envelope.grid.apply_point writes them, the sweep and uncertainty
keys dropped) and the file is loaded (io.aircraft_file.load_text), as a user's file would be. Both sides call
io.conditions, so the contract is a documented tolerance, not bit identity: every number of the stack agrees
with the loaded condition's to a relative 1e-12, over every shipped aircraft file (an AVL one and the sweep
and uncertainty examples included); a row that is not a valid flight condition is refused with the loaded
file's own problem text. And io.conditions owns each conversion: changed there, both paths follow.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from stabcheck.envelope.grid import apply_point, grid_points
from stabcheck.envelope.points import build_points, point_condition
from stabcheck.envelope.sampling import draw_chunk
from stabcheck.io import atmosphere, conditions
from stabcheck.io.aircraft_file import InputError, load_text
from stabcheck.io.envelope_paths import Context, nominal_values
from stabcheck.physics.stack import ConditionStack

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted(
    p.relative_to(ROOT).as_posix() for p in [*ROOT.glob("aircraft/*.yaml"), *ROOT.glob("aircraft/avl/*.yaml")]
)
RELATIVE = 1e-12


def _data(name: str) -> dict:
    return yaml.safe_load((ROOT / name).read_text("utf-8"))


def _load(data: dict, name: str):
    """The file ``data`` as if written at ``name`` (its AVL files found beside it)."""
    return load_text(yaml.safe_dump(data, sort_keys=False), str(ROOT / name))


def _by_hand(name: str, data: dict, index: int, names, row):
    """The condition ``index`` of ``data`` at the point ``row`` written out by hand and loaded, or the InputError."""
    point = {**data, "conditions": [apply_point(data["conditions"][index], names, row)]}
    try:
        return _load(point, name).conditions[0]
    except InputError as exc:
        return exc


def _swept(name: str) -> list[tuple[dict, int, tuple, np.ndarray]]:
    """(file data, condition index, names, rows) for every condition of a shipped file: a sweep or uncertainty
    example's own grid (and samples), else a sweep of V (and CL where the condition writes it) added by hand."""
    data = _data(name)
    out = []
    for i, raw in enumerate(data["conditions"]):
        if "sweep" in raw or "uncertainty" in raw:
            condition = _load(data, name).conditions[i]
            spec = condition.envelope.envelope
            swept, rows = grid_points(spec.sweep) if spec.sweep else ((), np.zeros((1, 0)))
            if spec.uncertainty is not None:
                unc = spec.uncertainty
                context = Context(data.get("units", "SI"), data.get("mass", {}), data.get("reference", {}))
                blocks = []
                for row in rows[:: max(1, len(rows) // 4)]:
                    nominal = nominal_values(apply_point(raw, swept, row), unc.names, context)
                    drawn, _ = draw_chunk(unc, nominal, unc.seed, 0, 6)
                    x = np.column_stack([drawn[n] for n in unc.names])
                    blocks.append(np.column_stack([np.broadcast_to(row, (len(x), len(row))), x]))
                swept, rows = (*swept, *unc.names), np.vstack(blocks)
            out.append((data, i, tuple(swept), rows[:: max(1, len(rows) // 24)]))
            continue
        V = float(raw["V"])
        names, values = ("V",), [[0.8 * V], [V], [1.3 * V]]
        if "CL" in raw:
            names, values = ("V", "CL"), [[v[0], float(raw["CL"]) * (1 + k / 10)] for k, v in enumerate(values)]
        with_sweep = {
            **data,
            "conditions": [{**raw, "sweep": {n: sorted({v[j] for v in values}) for j, n in enumerate(names)}}],
        }
        out.append((with_sweep, 0, names, np.array(values)))
    return out


def _stack_of(condition) -> ConditionStack:
    return ConditionStack.from_conditions([condition])


def assert_close(built: ConditionStack, i: int, expected: ConditionStack) -> None:
    """Row i of ``built`` equals the one-row ``expected`` to RELATIVE (NaN where it is NaN, same motions)."""
    for name, values in expected.flight.items():
        np.testing.assert_allclose(built.flight[name][i], values[0], rtol=RELATIVE, atol=0, err_msg=name)
    for motion, values in expected.derivatives.items():
        assert built.present[motion][i] == expected.present[motion][0], motion
        np.testing.assert_allclose(built.derivatives[motion][i], values[0], rtol=RELATIVE, atol=1e-300, err_msg=motion)


@pytest.mark.parametrize("name", SHIPPED)
def test_points_agree_with_the_conditions_written_by_hand(name):
    cases = _swept(name)
    assert cases
    for data, index, names, rows in cases:
        condition = _load(data, name).conditions[index]
        built = build_points(condition, names, rows)
        assert built.valid.all() and not built.problems, built.problems
        for i, row in enumerate(rows):
            by_hand = _by_hand(name, data, index, names, row)
            assert not isinstance(by_hand, InputError), by_hand
            assert_close(built.stack, i, _stack_of(by_hand))
            one = point_condition(condition, names, row)
            assert one.name == by_hand.name and one.CL_given == by_hand.CL_given
            assert_close(_stack_of(one), 0, _stack_of(by_hand))


def test_shipped_files_include_an_avl_file_a_sweep_and_an_uncertainty():
    assert "aircraft/avl/navion-avl.yaml" in SHIPPED
    kinds = {k for n in SHIPPED for c in _data(n)["conditions"] for k in ("sweep", "uncertainty") if k in c}
    assert kinds == {"sweep", "uncertainty"}


NAVION = "aircraft/navion-envelope.yaml"


def test_invalid_rows_are_refused_with_the_loaded_files_problem_text():
    data = _data(NAVION)
    condition = _load(data, NAVION).conditions[0]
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
    built = build_points(condition, names, rows)
    assert built.valid.tolist() == [True, False, False, False, False, True]
    for i, row in enumerate(rows):
        by_hand = _by_hand(NAVION, data, 0, names, row)
        if built.valid[i]:
            assert_close(built.stack, int(built.valid[:i].sum()), _stack_of(by_hand))
            continue
        assert isinstance(by_hand, InputError)
        assert built.problems[i] == "; ".join(p.message for p in by_hand.problems)
        with pytest.raises(InputError) as exc:
            point_condition(condition, names, row)
        assert [p.message for p in exc.value.problems] == [p.message for p in by_hand.problems]


@pytest.mark.parametrize(
    "owner, change",
    [
        ("level_cl", lambda original: lambda *args: 1.5 * original(*args)),
        ("density", lambda original: lambda altitude, units: 0.5 * original(altitude, units)),
    ],
)
def test_one_conversion_changed_in_its_one_place_changes_both_paths(monkeypatch, owner, change):
    """The level-flight CL (io.conditions.level_cl) or the ISA density (io.atmosphere.density) changed in its
    module: the loaded file's condition and the envelope's point both follow."""
    data = _data(NAVION)
    names, row = ("V", "altitude"), np.array([200.0, 5000.0])
    before = (
        build_points(_load(data, NAVION).conditions[0], names, [row]).stack,
        _by_hand(NAVION, data, 0, names, row),
    )
    module = conditions if owner == "level_cl" else atmosphere
    monkeypatch.setattr(module, owner, change(getattr(module, owner)))
    built = build_points(_load(data, NAVION).conditions[0], names, [row]).stack
    loaded = _by_hand(NAVION, data, 0, names, row)
    key, factor = ("CL", 1.5) if owner == "level_cl" else ("rho", 0.5)
    assert loaded.CL_given is False
    assert getattr(loaded, key) == pytest.approx(factor * getattr(before[1], key), rel=1e-12)
    assert built.flight[key][0] == pytest.approx(factor * before[0].flight[key][0], rel=1e-12)
    assert_close(built, 0, _stack_of(loaded))
