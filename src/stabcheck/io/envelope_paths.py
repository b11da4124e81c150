"""Paths into a flight condition (docs/envelopes.md §5): which numbers a sweep or an uncertainty may vary.

A path names one number of the condition: ``V``, ``rho``, ``altitude``, ``g``, ``CL``, ``alpha0``
(axes: body only), ``gamma0``, ``mass.m|W|A|B|C|E`` or ``<block>.K`` for a key K of the derivative
block the condition uses, of a motion the block gives (an optional key it does not write counts as
its default 0; a sideslip form as the block writes it, ``concise.Nbeta`` or ``concise.Nv``).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any, cast

from stabcheck.io import atmosphere
from stabcheck.io.conditions import GRAVITY, MAX_ANGLE_DEG, POSITIVE, layer_mass, level_cl
from stabcheck.io.problems import Checker, describe, suggest

SCALAR_PATHS = ("V", "rho", "altitude", "g", "CL", "alpha0", "gamma0")
MASS_FIELDS = ("m", "W", "A", "B", "C", "E")
TRIM_PATHS = ("V", "rho", "altitude", "mass.m", "mass.W")  # what the level-flight CL depends on
SAME_QUANTITY = {"rho": "altitude", "altitude": "rho", "mass.m": "mass.W", "mass.W": "mass.m"}
_SIDESLIP = {"Ybeta": "Yv", "Lbeta": "Lv", "Nbeta": "Nv", "Yv": "Ybeta", "Lv": "Lbeta", "Nv": "Nbeta"}
_NOT_NUMBERS = ("primed",)


@dataclass(frozen=True, slots=True)
class Context:
    """What a condition inherits from its file: ``units`` and the raw top-level ``mass`` and ``reference``."""

    units: str = "SI"
    mass: dict = field(default_factory=dict)
    reference: dict = field(default_factory=dict)
    block_keys: dict = field(default_factory=dict)  # as vocabulary.BLOCK_KEYS; empty: vocabulary.BLOCK_KEYS


def _keys(context: Context, block: str) -> tuple[tuple, tuple, tuple]:
    """(longitudinal keys, lateral keys, other keys) of a derivative block."""
    table = context.block_keys
    if not table:
        from stabcheck.vocabulary import BLOCK_KEYS

        table = BLOCK_KEYS
    (lon_req, lon_opt), (lat_req, lat_opt), other = table[block]
    return lon_req + lon_opt, lat_req + lat_opt, other


def block_of(condition: dict) -> str | None:
    found = [b for b in ("derivatives", "concise", "coefficients") if b in condition]
    return found[0] if len(found) == 1 else None


def candidate_paths(condition: dict, context: Context) -> list[str]:
    """Every path this condition can take, for messages."""
    out = [p for p in SCALAR_PATHS if p != "alpha0" or condition.get("axes") == "body"]
    out += [f"mass.{k}" for k in MASS_FIELDS]
    block = block_of(condition)
    if block:
        out += [f"{block}.{k}" for k in _block_numbers(condition, block, context)]
    return out


def _block_numbers(condition: dict, block: str, context: Context) -> list[str]:
    """The numeric keys of the block's motions that the condition gives (sideslip forms as written)."""
    given = _mapping(condition.get(block))
    lon, lat, other = _keys(context, block)
    keys = []
    for motion in (lon, lat):
        if any(k in given for k in motion) or any(_SIDESLIP.get(k) in given for k in motion if k in _SIDESLIP):
            for k in motion:
                alternative = _SIDESLIP.get(k)
                keys.append(
                    alternative if alternative is not None and alternative in given and alternative in other else k
                )
    return keys


def _short_list(paths: list[str]) -> str:
    head = [p for p in paths if "." not in p or p.startswith("mass.")]
    blocks = [p for p in paths if p not in head]
    text = ", ".join(head)
    if blocks:
        block = blocks[0].split(".")[0]
        text += f", {block}.K for K in {' '.join(p.split('.', 1)[1] for p in blocks)}"
    return text


def check_path(check: Checker, key: Any, where: tuple, condition: dict, context: Context) -> str | None:
    """``key`` as a valid path for this condition, or None with a Problem at ``where``."""
    if not isinstance(key, str):
        check.fail(where, f"expected a path such as V or coefficients.Cnb, found {describe(key)}")
        return None
    candidates = candidate_paths(condition, context)
    if key in candidates:
        return key
    head, _, tail = key.partition(".")
    block = block_of(condition)
    if key == "alpha0":
        check.fail(where, "alpha0 applies only with axes: body (stability axes have alpha0 = 0)")
    elif head in ("derivatives", "concise", "coefficients") and head != block and tail:
        check.fail(
            where, f"the condition's derivatives are a {block} block, not {head}; vary a key of that block ({block}.K)"
        )
    elif head == block and tail and _known_key(tail, block, context):
        check.fail(where, _why_not(tail, block, condition))
    else:
        check.fail(where, f"unknown path{suggest(key, candidates)}; this condition can take {_short_list(candidates)}")
    return None


def _known_key(key: str, block: str, context: Context) -> bool:
    lon, lat, other = _keys(context, block)
    return key in lon + lat + other


def _why_not(key: str, block: str, condition: dict) -> str:
    given = _mapping(condition.get(block))
    if key in _NOT_NUMBERS:
        return f"{block}.{key} is not a number and cannot be varied"
    other = _SIDESLIP.get(key)
    if other in given:
        return f"the {block} block gives {other}, not {key}; vary {block}.{other}"
    return f"the condition gives no derivatives of the motion {block}.{key} belongs to, so it cannot be varied"


def check_value(check: Checker, value: Any, where: tuple, path: str, context: Context) -> float | None:
    """A number a path may take: positive where the quantity must be, altitude within the ISA table."""
    if path == "altitude":
        lo, hi = atmosphere.altitude_range(context.units)
        return check.number(value, where, lo=lo, hi=hi)
    if path in ("alpha0", "gamma0"):
        return check.number(value, where, lo=-MAX_ANGLE_DEG, hi=MAX_ANGLE_DEG)
    return check.number(value, where, positive=path in POSITIVE)


def nominal_values(condition: dict, paths: Iterable[str], context: Context | None = None) -> dict[str, float | None]:
    """The value each path has in the condition as written, or None where it has none.

    Defaults: ``g`` standard gravity in the file's units, ``gamma0`` and ``alpha0`` 0,
    ``mass.E`` and an optional block key absent from the block 0; ``mass.*`` from the
    condition's ``mass`` override, else the file's ``mass`` (W = m g, m = W / g).
    ``CL`` when not written: the level-flight CL = 2 m g cos(gamma0) / (rho V^2 S).
    """
    context = context or Context()
    layers = [_mapping(context.mass), _mapping(condition.get("mass"))]
    mass, _ = layer_mass([(layer, dict.fromkeys(layer)) for layer in layers])
    g = _float(condition.get("g", GRAVITY.get(context.units, GRAVITY["SI"])))
    m = _float(mass.get("m"))
    weight = _float(mass.get("W"))
    if m is None and weight is not None and g:
        m = weight / g
    out: dict[str, float | None] = {}
    for path in paths:
        head, _, tail = path.partition(".")
        if path == "g":
            out[path] = g
        elif path in ("gamma0", "alpha0"):
            out[path] = _float(condition.get(path, 0.0))
        elif path == "CL" and "CL" not in condition:
            out[path] = _level_cl(condition, m, g, context)
        elif head == "mass":
            value = _float(mass.get(tail))
            if value is None and tail == "W" and m is not None and g:
                value = m * g
            elif value is None and tail == "m":
                value = m
            out[path] = 0.0 if value is None and tail == "E" else value
        elif tail:
            block = _mapping(condition.get(head))
            out[path] = _float(block.get(tail, 0.0))
        else:
            out[path] = _float(condition.get(path))
    return out


def _mapping(value: Any) -> dict:
    """``value`` if it is a mapping (a block or ``mass`` as written), else an empty one."""
    return value if isinstance(value, dict) else {}


def _float(value: Any) -> float | None:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return None
    return float(value)


def _level_cl(condition: dict, m: float | None, g: float | None, context: Context) -> float | None:
    V = _float(condition.get("V"))
    S = _float(context.reference.get("S")) if isinstance(context.reference, dict) else None
    rho = _float(condition.get("rho"))
    altitude = _float(condition.get("altitude"))
    if rho is None and altitude is not None:
        try:
            rho = atmosphere.density(altitude, context.units)
        except ValueError:
            rho = None
    gamma0 = math.radians(_float(condition.get("gamma0", 0.0)) or 0.0)
    if None in (V, S, rho, m, g) or not (V and S and rho):
        return None
    return float(level_cl(cast(float, m), cast(float, g), gamma0, rho, V, S))  # neither is None here
