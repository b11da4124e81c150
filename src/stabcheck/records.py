"""Records: the package's data classes, defined at import for a small part of what ``dataclasses`` costs.

``@record`` and ``@record(frozen=True)`` are ``dataclasses.dataclass`` for type checkers (the TYPE_CHECKING
branch below, so mypy checks every construction) and, at run time, build the same ``__init__``, ``__repr__``,
``__eq__``, ``__hash__`` and frozen guard as ``dataclasses`` does for the subset stabcheck uses: annotated
fields in order, plain defaults, ``field(default_factory=...)``, ``frozen``, ``__post_init__``, methods written
in the class body kept. Anything else (a record inheriting a record, ClassVar, InitVar, a default before a
field without one, a mutable default) is a TypeError or ValueError where the class is defined.

Why: start-up of ``stabcheck --format json FILE`` (issue 12, about 1.5x ``import numpy``). The standard
decorator compiles six functions a class, about 0.5 ms a class on the reference machine and 20 ms for the
37 classes a plain check defines; here only ``__init__`` is compiled (one ``exec`` a class) and the other
methods are shared functions that read the class's field names. tests/test_records.py compares every record
class in the package with the dataclass of the same body.
"""

from __future__ import annotations

from operator import attrgetter
from typing import TYPE_CHECKING, Any

__all__ = ["FrozenRecordError", "field", "field_names", "record", "replace"]


class FrozenRecordError(AttributeError):
    """Assignment to, or deletion of, an attribute of a frozen record (``dataclasses.FrozenInstanceError``)."""


def field_names(obj) -> tuple[str, ...]:
    """The field names of a record class or instance, in definition order."""
    cls: Any = obj if isinstance(obj, type) else type(obj)
    return cls.__record_fields__


if TYPE_CHECKING:
    from dataclasses import dataclass as record
    from dataclasses import field, replace
else:

    class _Factory:
        """What ``field(default_factory=f)`` leaves in the class body until ``record`` reads it."""

        __slots__ = ("factory",)

        def __init__(self, factory):
            self.factory = factory

    class _HasFactory:
        """The default of a default-factory parameter in a generated ``__init__``."""

        def __repr__(self) -> str:
            return "<factory>"

    _HAS_FACTORY = _HasFactory()
    _MISSING = object()  # no default written in the class body, no __hash__ of its own
    _UNSUPPORTED = ("ClassVar", "InitVar", "KW_ONLY")

    def field(*, default_factory):
        """A field whose default is ``default_factory()``, called for each new record."""
        return _Factory(default_factory)

    def record(cls=None, /, *, frozen: bool = False):
        """``@record`` or ``@record(frozen=True)``: the class as a record (module docstring)."""

        def wrap(cls):
            return _process(cls, frozen)

        return wrap if cls is None else wrap(cls)

    def replace(obj, /, **changes):
        """A new record like ``obj`` with ``changes`` (``dataclasses.replace``)."""
        names = field_names(obj)
        unknown = set(changes) - set(names)
        if unknown:
            raise TypeError(f"{type(obj).__qualname__} has no field {sorted(unknown)[0]!r}")
        return type(obj)(**{n: changes[n] if n in changes else getattr(obj, n) for n in names})

    def _process(cls, frozen: bool):
        if any(hasattr(base, "__record_fields__") for base in cls.__mro__[1:]):
            raise TypeError(f"record {cls.__qualname__}: a record inheriting a record is not supported")
        annotations = cls.__annotations__  # the class's own (Python 3.10+), in definition order
        names = tuple(annotations)
        defaults, factories = {}, {}
        for name in names:
            kind = str(annotations[name])
            if any(word in kind for word in _UNSUPPORTED):
                raise TypeError(f"record {cls.__qualname__}.{name}: {kind} is not supported")
            value = cls.__dict__.get(name, _MISSING)
            if isinstance(value, _Factory):
                factories[name] = value.factory
                delattr(cls, name)
            elif value is not _MISSING:
                if type(value).__hash__ is None:
                    raise ValueError(
                        f"mutable default {type(value)} for field {name} is not allowed: use default_factory"
                    )
                defaults[name] = value
            elif defaults or factories:
                raise TypeError(f"record {cls.__qualname__}: non-default argument {name!r} follows default argument")
        cls.__record_fields__ = names
        cls.__record_key__ = staticmethod(_key_of(names))
        _set_new(cls, "__init__", _make_init(cls, names, defaults, factories, frozen))
        _set_new(cls, "__repr__", _repr)
        _set_new(cls, "__eq__", _eq)
        class_hash = cls.__dict__.get("__hash__", _MISSING)
        explicit_hash = not (class_hash is _MISSING or (class_hash is None and "__eq__" in cls.__dict__))
        if not explicit_hash:
            cls.__hash__ = _hash if frozen else None
        if frozen:
            for name in ("__setattr__", "__delattr__"):
                if name in cls.__dict__:
                    raise TypeError(f"cannot overwrite attribute {name} in class {cls.__name__}")
            cls.__setattr__ = _frozen_setattr
            cls.__delattr__ = _frozen_delattr
        return cls

    def _key_of(names):
        """record -> the tuple of its fields (what equality and the hash compare, as in dataclasses)."""
        if len(names) > 1:
            return attrgetter(*names)
        return lambda record: tuple(getattr(record, name) for name in names)

    def _set_new(cls, name: str, value) -> None:
        if name not in cls.__dict__:
            setattr(cls, name, value)

    def _make_init(cls, names, defaults, factories, frozen: bool):
        """``__init__(self, a, b=<default>, c=<factory>)`` setting each field, then ``self.__post_init__()``."""
        scope: dict[str, Any] = {"__name__": cls.__module__, "_HAS_FACTORY": _HAS_FACTORY}
        params, body = ["self"], ["_d = self.__dict__"] if frozen else []
        for i, name in enumerate(names):
            if name in factories:
                scope[f"_factory{i}"] = factories[name]
                params.append(f"{name}=_HAS_FACTORY")
                value = f"_factory{i}() if {name} is _HAS_FACTORY else {name}"
            else:
                if name in defaults:
                    scope[f"_default{i}"] = defaults[name]
                    params.append(f"{name}=_default{i}")
                else:
                    params.append(name)
                value = name
            body.append(f"_d[{name!r}] = {value}" if frozen else f"self.{name} = {value}")
        if hasattr(cls, "__post_init__"):
            body.append("self.__post_init__()")
        source = f"def __init__({', '.join(params)}):\n    " + "\n    ".join(body or ["pass"]) + "\n"
        exec(source, scope)  # (the source is built above from the class's own field names)
        init = scope["__init__"]
        init.__qualname__ = f"{cls.__qualname__}.__init__"
        return init

    def _repr(self) -> str:
        fields = ", ".join(f"{name}={getattr(self, name)!r}" for name in self.__record_fields__)
        return f"{type(self).__qualname__}({fields})"

    def _eq(self, other):
        if other.__class__ is self.__class__:
            return self.__record_key__(self) == self.__record_key__(other)
        return NotImplemented

    def _hash(self) -> int:
        return hash(self.__record_key__(self))

    def _frozen_setattr(self, name, value):
        raise FrozenRecordError(f"cannot assign to field {name!r}")

    def _frozen_delattr(self, name):
        raise FrozenRecordError(f"cannot delete field {name!r}")
