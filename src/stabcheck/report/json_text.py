"""The JSON report's text: ``json.dumps(text_safety.json_safe(value), indent=2, ensure_ascii=False,
allow_nan=False)``, character for character, in a fraction of its time.

The standard library's C encoder does not indent, and its Python encoder pays a generator step per
token: on a sweep of 10^4 grid points (about a million values) it took most of the run. This writer
appends every token to one list joined once, writes scalars inline by their exact type, and escapes
lone surrogates (text_safety.no_surrogates) in keys and strings as it writes them, so the document
need not be copied first. Strings are escaped by the standard library's own ``encode_basestring``.
A value json.dumps would refuse (NaN, infinity, an object it cannot encode) raises its error here
too (tested against json.dumps in tests/test_envelope_columns.py).
"""

from __future__ import annotations

import json
import math
from json.encoder import encode_basestring

from stabcheck.text_safety import no_surrogates


def _string(text: str) -> str:
    return encode_basestring(text if text.isascii() else no_surrogates(text))


def _float(x: float) -> str:
    if not math.isfinite(x):
        raise ValueError(f"Out of range float values are not JSON compliant: {x!r}")
    return float.__repr__(x + 0.0)  # a negative zero is written 0.0


def _key(key) -> str:
    if isinstance(key, str):
        return _string(key)
    if key is True:
        return '"true"'
    if key is False:
        return '"false"'
    if key is None:
        return '"null"'
    if isinstance(key, float):
        return f'"{_float(key)}"'
    if isinstance(key, int):
        return f'"{int.__repr__(key)}"'
    return json.dumps({key: None})  # raises json's own TypeError for a key it cannot take


def _scalar(o) -> str:
    """The text of a scalar of a subclass of str, int or float (json's isinstance order); raises json's own
    error for anything else."""
    if isinstance(o, str):
        return _string(str.__str__(o))
    if o is None:
        return "null"
    if o is True:
        return "true"
    if o is False:
        return "false"
    if isinstance(o, int):
        return int.__repr__(o)
    if isinstance(o, float):
        return _float(o)
    return json.dumps(o)  # raises json's own TypeError for an object it cannot encode


class Items:
    """A JSON array whose ``count`` items ``make()`` yields when it is written (a swept condition's grid points,
    built part by part): ``dump`` never holds more than one part's records and the text written since the
    last flush."""

    def __init__(self, make, count: int):
        self.make, self.count = make, count

    def __len__(self) -> int:
        return self.count

    def __iter__(self):
        return iter(self.make())


FLUSH = 1 << 16  # text pieces held before they are handed to the sink


def dumps(value, indent: int = 2) -> str:
    """``value`` (dicts, lists, tuples, strings, numbers, booleans, None, Items) as indented JSON text."""
    pieces: list[str] = []
    dump(value, pieces.append, indent)
    return "".join(pieces)


def dump(value, sink, indent: int = 2) -> None:
    """Write ``value`` as indented JSON text to ``sink`` (called with pieces of text, in order)."""
    pads = ["\n" + " " * (indent * level) for level in range(16)]
    keys: dict = {}
    plain = {None: "null", True: "true", False: "false"}
    out: list[str] = []
    put = out.append

    def write(v, level: int) -> None:
        """Append the text of ``v``: scalars inline (the common case), containers item by item."""
        t = type(v)
        if t is float:
            put(float.__repr__(v + 0.0) if v - v == 0.0 else _float(v))  # + 0.0: never -0.0
        elif t is str:
            put(encode_basestring(v) if v.isascii() else _string(v))
        elif t is bool or v is None:
            put(plain[v])
        elif t is int:
            put(int.__repr__(v))
        elif t is dict or isinstance(v, dict):
            if not v:
                put("{}")
                return
            if level + 1 >= len(pads):
                pads.append("\n" + " " * (indent * len(pads)))
            first = pads[level + 1]
            inner = "," + first
            put("{")
            for k, x in v.items():
                key = keys.get(k) if type(k) is str else None
                if key is None:
                    key = _key(k) + ": "
                    if type(k) is str:
                        keys[k] = key
                put(first)
                put(key)
                first = inner
                write(x, level + 1)
            put(pads[level])
            put("}")
        elif t is list or t is tuple or t is Items or isinstance(v, (list, tuple)):
            if not len(v):
                put("[]")
                return
            if level + 1 >= len(pads):
                pads.append("\n" + " " * (indent * len(pads)))
            first = pads[level + 1]
            inner = "," + first
            streamed = t is Items  # hand the text written so far to the sink between its items
            put("[")
            for x in v:
                put(first)
                first = inner
                write(x, level + 1)
                if streamed and len(out) > FLUSH:
                    sink("".join(out))
                    out.clear()
            put(pads[level])
            put("]")
        else:
            put(_scalar(v))

    write(value, 0)
    sink("".join(out))
