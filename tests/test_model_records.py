"""The model's records are standard dataclasses: dataclasses.replace and fields work on them, frozen ones
refuse assignment (dataclasses.FrozenInstanceError)."""

from __future__ import annotations

import dataclasses

import pytest

import stabcheck
from stabcheck.config import default_config
from stabcheck.model import Aircraft, FlightCondition, Mass
from tests.conftest import REFERENCE

NAVION = REFERENCE / "navion-nelson.yaml"


def test_replace_works_on_the_loaded_model():
    aircraft = stabcheck.load(str(NAVION))
    condition = aircraft.conditions[0]
    faster = dataclasses.replace(condition, V=2 * condition.V)
    assert isinstance(faster, FlightCondition) and faster is not condition
    assert faster.V == 2 * condition.V and faster.rho == condition.rho and faster.mass is condition.mass
    renamed = dataclasses.replace(aircraft, name="other", conditions=(faster,))
    assert isinstance(renamed, Aircraft) and renamed.name == "other" and renamed.conditions == (faster,)
    assert renamed.units == aircraft.units and aircraft.name != "other"
    assert [f.name for f in dataclasses.fields(Aircraft)][:3] == ["name", "units", "conditions"]
    with pytest.raises(TypeError):
        dataclasses.replace(condition, no_such_field=1)


def test_a_replaced_condition_is_analysed_as_a_new_condition():
    """The replaced record is a real input: the analysis follows the changed field (a heavier aircraft's
    roots differ), and the unchanged record still gives the roots it gave."""
    condition = stabcheck.load(str(NAVION)).conditions[0]
    heavier = dataclasses.replace(condition, mass=dataclasses.replace(condition.mass, m=1.5 * condition.mass.m))
    before = stabcheck.analyse(condition)
    assert stabcheck.analyse(heavier).longitudinal.roots != before.longitudinal.roots
    assert stabcheck.analyse(condition).longitudinal.roots == before.longitudinal.roots


@pytest.mark.parametrize(
    "record, name",
    [
        (lambda: stabcheck.load(str(NAVION)), "name"),
        (lambda: stabcheck.load(str(NAVION)).conditions[0], "V"),
        (lambda: stabcheck.load(str(NAVION)).conditions[0].mass, "m"),
        (default_config, "profile"),
    ],
)
def test_frozen_records_refuse_assignment_and_deletion(record, name):
    value = record()
    assert dataclasses.is_dataclass(value) and type(value).__dataclass_params__.frozen
    with pytest.raises(dataclasses.FrozenInstanceError):
        setattr(value, name, None)
    with pytest.raises(dataclasses.FrozenInstanceError):
        delattr(value, name)


def test_frozen_records_compare_and_hash_by_value():
    assert Mass(1.0, 2.0, None, 3.0, None) == Mass(1.0, 2.0, None, 3.0, None)
    assert hash(Mass(1.0, 2.0, None, 3.0)) == hash(Mass(1.0, 2.0, None, 3.0, 0.0))
    assert Mass(1.0, 2.0, None, 3.0, None) != Mass(1.0, 2.0, None, 4.0, None)
