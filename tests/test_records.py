"""stabcheck.records against the standard dataclasses it stands in for (module docstring of records.py).

Every record class of the package is compared with the dataclass the same module body gives when ``record``
and ``field`` are the standard ones; the behaviour (equality, hash, repr, the frozen guard, factories,
``__post_init__``, replace, pickling) is compared on classes defined here.
"""

from __future__ import annotations

import copy
import dataclasses
import importlib
import importlib.util
import inspect
import pickle
import pkgutil
import sys

import pytest

import stabcheck
from stabcheck import records
from stabcheck.records import FrozenRecordError, field, field_names, record


def _package_modules():
    """Every module of stabcheck that imports here (the plotting ones need matplotlib, an optional extra)."""
    out = []
    for info in pkgutil.walk_packages(stabcheck.__path__, "stabcheck."):
        if info.name == "stabcheck.__main__":  # runs the command
            continue
        try:
            out.append(importlib.import_module(info.name))
        except ImportError as exc:
            assert "matplotlib" in str(exc), exc
    return out


def _records_of(module):
    return [
        v
        for v in vars(module).values()
        if isinstance(v, type) and v.__module__ == module.__name__ and "__record_fields__" in vars(v)
    ]


def _twin(module, monkeypatch):
    """The module's body executed again with the standard ``dataclass`` and ``field`` as ``record`` and ``field``."""
    monkeypatch.setattr(records, "record", dataclasses.dataclass)
    monkeypatch.setattr(records, "field", dataclasses.field)
    spec = importlib.util.spec_from_file_location(f"twin_{module.__name__}", module.__file__)
    twin = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, spec.name, twin)  # as dataclasses reads the module of a class
    spec.loader.exec_module(twin)
    monkeypatch.undo()
    return twin


def _parameters(function):
    return [(p.name, p.kind, repr(p.default)) for p in inspect.signature(function).parameters.values()]


def test_every_record_class_has_the_init_of_its_dataclass_twin(monkeypatch):
    compared = 0
    for module in _package_modules():
        classes = _records_of(module)
        if not classes:
            continue
        twin = _twin(module, monkeypatch)
        for cls in classes:
            other = getattr(twin, cls.__name__)
            assert dataclasses.is_dataclass(other), cls
            assert field_names(cls) == tuple(f.name for f in dataclasses.fields(other)), cls
            assert _parameters(cls.__init__) == _parameters(other.__init__), cls
            assert other.__dataclass_params__.frozen == (cls.__setattr__ is not object.__setattr__), cls
            assert (cls.__hash__ is None) == (other.__hash__ is None), cls
            compared += 1
    assert compared >= 50  # the package's records, not an empty list


@dataclasses.dataclass(frozen=True)
class FrozenTwin:
    a: float
    b: tuple = (1, 2)
    c: dict = dataclasses.field(default_factory=dict)


@record(frozen=True)
class Frozen:
    a: float
    b: tuple = (1, 2)
    c: dict = field(default_factory=dict)


@dataclasses.dataclass
class PlainTwin:
    x: int
    y: list = dataclasses.field(default_factory=list)


@record
class Plain:
    x: int
    y: list = field(default_factory=list)


@pytest.mark.parametrize(
    ("ours", "theirs", "args"),
    [
        (Frozen, FrozenTwin, [(1.0,), (1.0, (3,)), (2.0, (1, 2), {"k": 1})]),
        (Plain, PlainTwin, [(1,), (2, [1]), (1, [])]),
    ],
)
def test_equality_hash_and_repr_are_the_dataclasses(ours, theirs, args):
    for first in args:
        for second in args:
            assert (ours(*first) == ours(*second)) == (theirs(*first) == theirs(*second))
            assert (ours(*first) != ours(*second)) == (theirs(*first) != theirs(*second))
        name = ours.__qualname__
        assert repr(ours(*first)) == repr(theirs(*first)).replace(theirs.__qualname__, name)
    assert (ours(*args[0]) == theirs(*args[0])) is False  # another class is never equal
    assert (ours.__hash__ is None) == (theirs.__hash__ is None)


def _hash_or_error(value):
    try:
        return hash(value)
    except TypeError as exc:
        return str(exc)


@record(frozen=True)
class Point:
    x: float
    y: float = 0.0


@dataclasses.dataclass(frozen=True)
class PointTwin:
    x: float
    y: float = 0.0


def test_a_frozen_record_hashes_as_its_fields_tuple_and_an_unhashable_field_is_an_error():
    assert hash(Point(1.5, 2.0)) == hash(PointTwin(1.5, 2.0)) == hash((1.5, 2.0))
    assert {Point(1.0), Point(1.0, 0.0)} == {Point(1.0)}
    assert _hash_or_error(Frozen(1.0)) == _hash_or_error(FrozenTwin(1.0)) == "unhashable type: 'dict'"


def test_frozen_records_refuse_assignment_and_deletion():
    point = Point(1.0)
    with pytest.raises(FrozenRecordError, match="cannot assign to field 'x'"):
        point.x = 2.0
    with pytest.raises(AttributeError):
        point.z = 2.0
    with pytest.raises(FrozenRecordError, match="cannot delete field 'y'"):
        del point.y
    assert (point.x, point.y) == (1.0, 0.0)
    plain = Plain(1)
    plain.x = 3
    assert plain.x == 3


def test_a_default_factory_is_called_for_each_record():
    first, second = Frozen(1.0), Frozen(1.0)
    first.c["k"] = 1
    assert second.c == {} and first.c == {"k": 1}
    assert "c" not in vars(Frozen)  # the factory is not left as a class attribute
    assert Plain(1).y is not Plain(1).y


def test_post_init_runs_after_the_fields_are_set():
    seen = []

    @record(frozen=True)
    class Checked:
        a: int
        b: int = 2

        def __post_init__(self):
            seen.append((self.a, self.b))
            object.__setattr__(self, "b", self.b * 10)

    assert Checked(1).b == 20
    assert seen == [(1, 2)]


def test_methods_written_in_the_class_body_are_kept():
    @record(frozen=True)
    class Named:
        a: int

        def __repr__(self) -> str:
            return "Named!"

        def __hash__(self) -> int:
            return 7

    assert repr(Named(1)) == "Named!"
    assert hash(Named(1)) == 7
    assert Named(1) == Named(1) and Named(1) != Named(2)


def test_replace_pickle_and_deepcopy():
    point = Point(1.0, 2.0)
    assert records.replace(point, y=5.0) == Point(1.0, 5.0)
    assert records.replace(point) == point and records.replace(point) is not point
    with pytest.raises(TypeError, match="no field 'z'"):
        records.replace(point, z=1.0)
    assert pickle.loads(pickle.dumps(point)) == point
    frozen = Frozen(1.0, (3,), {"k": [1]})
    clone = copy.deepcopy(frozen)
    assert clone == frozen and clone.c["k"] is not frozen.c["k"]


def test_what_records_do_not_support_is_an_error_where_the_class_is_defined():
    with pytest.raises(TypeError, match="non-default argument 'b' follows default argument"):

        @record
        class Order:
            a: int = 1
            b: int

    with pytest.raises(ValueError, match="mutable default"):

        @record
        class Mutable:
            a: list = []  # noqa: RUF012

    with pytest.raises(TypeError, match="a record inheriting a record"):

        @record
        class Child(Point):
            z: float = 0.0

    with pytest.raises(TypeError, match="ClassVar"):

        @record
        class WithClassVar:
            a: ClassVar[int] = 1  # noqa: F821

    with pytest.raises(TypeError, match="cannot overwrite attribute __setattr__"):

        @record(frozen=True)
        class Guarded:
            a: int

            def __setattr__(self, name, value):
                pass
