"""Many points of a swept or uncertain condition as one ConditionStack, built from arrays (SPEC section 5).

``build_points(condition, names, rows, filename)`` takes the nominal condition and the (P, k) values at
the paths ``names`` and builds the physics.stack.ConditionStack of every valid row directly as arrays:
the same numbers, bit for bit, as ``ConditionStack.from_conditions`` of ``io.aircraft_file.point_condition``
of each row, without a mapping, a loader run or a FlightCondition per row. It applies, on arrays, what
the loader does to a point's mapping (envelope.grid.apply_point):

- V, g, CL, alpha0, gamma0 [deg -> rad, math.radians], the mass fields and the block's keys as the row
  gives them, else as the nominal condition has them; ``rho`` from the row, or the ISA density of the
  row's ``altitude`` (io.atmosphere.density, evaluated once per distinct altitude, so the number is the
  loader's own); ``mass.m`` replaces a written W and ``mass.W`` a written m; m = W / g when the mass is
  a weight (so a swept g changes m);
- CL: as written, else the level-flight CL = 2 m g cos(gamma0) / (rho V^2 S) of each row;
- derivatives (io.forms): ``derivatives`` held as written; ``concise`` converted with each row's m, A, B,
  C, E and V (sideslip forms Ybeta = V Yv, primed forms undone); ``coefficients`` re-dimensionalised with
  each row's rho, V and CL by io.forms' own functions (Etkin & Reid 1996, Tables 4.4 and 4.5) on arrays, so
  every product rounds as it does for one condition.

Validity, on arrays: a row is *suspect* when a varied number is not finite, a quantity that must be
positive is not (SPEC section 2), an altitude is outside the ISA table, alpha0 or gamma0 is outside
+-89 deg, A C - E^2 <= 1e-9 A C (io.validity.check_inertia), a quantity of io.validity.physics_defined is
not positive and finite, or one of its products and quotients comes within one decade of the 1e+-250
bound (judged with numpy's log10; the loader's own judgement decides). Each suspect row, and only
those, goes through ``point_condition``: a row it rejects is not valid and keeps the loader's problem
text exactly; a row it accepts is taken from its FlightCondition.

Conditions whose numbers come from AVL files (``avl:`` in the condition or in a mass block) are not
built here: ``build_points`` returns None and the caller builds those rows one by one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stabcheck.io import atmosphere
from stabcheck.io.aircraft_file import InputError, point_condition
from stabcheck.io.forms import coefficients_lateral, coefficients_longitudinal, concise_lateral, concise_longitudinal
from stabcheck.io.validity import DEGENERATE_EXPONENT, SINGULAR_INERTIA
from stabcheck.physics.stack import FLIGHT_FIELDS, KEYS, ConditionStack
from stabcheck.vocabulary import BLOCKS, COEFFICIENTS, CONCISE, LATERAL_KEYS, LONGITUDINAL_KEYS, MOTIONS

_POSITIVE = ("V", "rho", "g", "mass.m", "mass.W", "mass.A", "mass.B", "mass.C")
_ANGLES = ("alpha0", "gamma0")
_MARGIN = 1  # decades short of DEGENERATE_EXPONENT at which a row is judged by the loader


@dataclass(frozen=True, slots=True)
class BuiltPoints:
    """``stack``: the ConditionStack of the valid rows, in order; ``valid`` (P,) bool; ``problems``: row index ->
    the loader's problem text ("; "-joined messages) for each row that is not valid."""

    stack: ConditionStack
    valid: np.ndarray
    problems: dict


def supported(condition) -> bool:
    """Whether the rows of ``condition`` can be built here (not from AVL files)."""
    source = condition.envelope
    if source is None or not isinstance(source.mapping, dict):
        return False
    mapping = source.mapping
    override = mapping.get("mass", {})
    if "avl" in mapping or not isinstance(override, dict) or "avl" in override or "avl" in (source.mass or {}):
        return False
    blocks = [b for b in BLOCKS if b in mapping]
    return len(blocks) == 1 and isinstance(mapping[blocks[0]], dict)


def _per_value(function, values: np.ndarray) -> np.ndarray:
    """``function`` (a Python float function) of each element, evaluated once per distinct value."""
    unique, inverse = np.unique(values, return_inverse=True)
    return np.array([function(float(u)) for u in unique], float)[inverse.reshape(values.shape)]


def _layered_mass(source) -> dict:
    """The condition's mass numbers after its override (io.avl_links.layered_mass without AVL files)."""
    mass = {k: v for k, v in (source.mass or {}).items() if k != "avl" and v is not None}
    override = {k: float(v) for k, v in source.mapping.get("mass", {}).items()}
    if "m" in override or "W" in override:
        mass.pop("m", None)
        mass.pop("W", None)
    mass.update(override)
    return mass


def build_points(condition, names, rows, filename: str = "<text>") -> BuiltPoints | None:
    """The ConditionStack of the rows of ``rows`` (P, k) at the paths ``names`` (see the module docstring), or
    None when ``condition`` cannot be built from arrays."""
    if not supported(condition):
        return None
    source = condition.envelope
    mapping, units, ref = source.mapping, source.units, source.reference
    rows = np.asarray(rows, float).reshape(len(rows), len(names))
    n = len(rows)
    col = {name: rows[:, j] for j, name in enumerate(names)}
    suspect = np.zeros(n, bool)
    for name, x in col.items():
        suspect |= ~np.isfinite(x)
        if name in _POSITIVE:
            suspect |= ~(x > 0)
        elif name in _ANGLES:
            suspect |= ~((x >= -89.0) & (x <= 89.0))

    def value(path: str, nominal) -> np.ndarray:
        return col[path].copy() if path in col else np.full(n, np.nan if nominal is None else nominal, float)

    V, g = value("V", condition.V), value("g", condition.g)
    if "rho" in col:
        rho = col["rho"].copy()
    elif "altitude" in col:
        scale = 1 / atmosphere.FOOT if units == "imperial" else 1.0
        lo, hi = round(atmosphere.MIN_ALTITUDE_M * scale), round(atmosphere.MAX_ALTITUDE_M * scale)
        altitude = col["altitude"]
        inside = (altitude >= lo) & (altitude <= hi)
        suspect |= ~inside
        rho = np.full(n, np.nan)
        rho[inside] = _per_value(lambda h: atmosphere.density(h, units), altitude[inside])
    else:
        rho = np.full(n, condition.rho)
    alpha0 = _per_value(math.radians, col["alpha0"]) if "alpha0" in col else np.full(n, condition.alpha0)
    gamma0 = _per_value(math.radians, col["gamma0"]) if "gamma0" in col else np.full(n, condition.gamma0)

    mass = {k: np.full(n, float(v)) for k, v in _layered_mass(source).items()}
    for field_name in ("m", "W", "A", "B", "C", "E"):
        path = f"mass.{field_name}"
        if path in col:
            if field_name in ("m", "W"):
                mass.pop("W" if field_name == "m" else "m", None)
            mass[field_name] = col[path].copy()
    with np.errstate(all="ignore"):
        m = mass["m"] if "m" in mass else mass["W"] / g
    A, B, C = (mass.get(k, np.full(n, np.nan)) for k in ("A", "B", "C"))
    E = mass.get("E", np.zeros(n))
    E = np.where(E == 0, 0.0, E)  # E or 0.0: a written -0.0 is 0.0

    S, c, b = ref["S"], ref.get("c"), ref.get("b")
    with np.errstate(all="ignore"):
        if "CL" in col:
            CL = col["CL"].copy()
        elif condition.CL_given:
            CL = np.full(n, condition.CL)
        else:
            cos = _per_value(math.cos, gamma0) if "gamma0" in col else math.cos(condition.gamma0)
            CL = 2 * m * g * cos / (rho * V * V * S)

    block = next(b_ for b_ in BLOCKS if b_ in mapping)
    written = mapping[block]
    primed = bool(written.get("primed"))
    raw = {k: np.full(n, float(v)) for k, v in written.items() if k != "primed"}
    for name, x in col.items():
        head, _, tail = name.partition(".")
        if head == block:
            raw[tail] = x.copy()
    lon_present, lat_present = condition.longitudinal is not None, condition.lateral is not None
    zero = np.zeros(n)

    def get(key: str) -> np.ndarray:
        return raw.get(key, zero)

    with np.errstate(all="ignore"):
        lon = lat = None
        if block == COEFFICIENTS:
            if lon_present:
                lon = _arrays(coefficients_longitudinal(raw, rho, V, S, c, CL), zero)
            if lat_present:
                lat = _arrays(coefficients_lateral(raw, rho, V, S, b), zero)
        elif block == CONCISE:
            if lon_present:
                lon = _arrays(concise_longitudinal(raw, m, B), zero)
            if lat_present:
                lat = _arrays(concise_lateral(raw, m, A, C, E, V, primed), zero)
        else:
            if lon_present:
                lon = {k: get(k) for k in LONGITUDINAL_KEYS}
            if lat_present:
                lat = {k: get(k) for k in LATERAL_KEYS}
    CLa = (
        raw["CLa"]
        if block == COEFFICIENTS and lon_present
        else np.full(n, np.nan if condition.CLa is None else condition.CLa)
    )

    # validity: the inertias, and the quantities, products and quotients of io.validity.physics_defined
    with np.errstate(all="ignore"):
        if lat_present:
            given = ~np.isnan(A) & ~np.isnan(C)
            suspect |= given & ~(A * C - E * E > SINGULAR_INERTIA * A * C)
        quantities = {"V": V, "rho": rho, "S": np.full(n, S), "m": m, "g": g}
        if lon_present:
            quantities.update(c=np.full(n, c, float), B=B)
        if lat_present:
            quantities.update(b=np.full(n, b, float), A=A, C=C)
        for x in quantities.values():
            suspect |= ~((x > 0) & np.isfinite(x))
        log = {k: np.log10(x) for k, x in quantities.items()}
        groups = [
            ("rho", "V", "S"),
            ("rho", "V", "V", "S"),
            ("m", "-rho", "-V", "-S"),
            ("m", "g", "-rho", "-V", "-V", "-S"),
        ]
        if lon_present:
            groups += [("rho", "V", "S", "c", "c"), ("m", "-rho", "-S", "-c"), ("B", "-m", "-c", "-c")]
        if lat_present:
            groups += [
                ("rho", "V", "S", "b", "b"),
                ("m", "-rho", "-S", "-b"),
                ("A", "-m", "-b", "-b"),
                ("C", "-m", "-b", "-b"),
            ]
        for group in groups:
            exponent = sum(-log[k[1:]] if k.startswith("-") else log[k] for k in group)
            suspect |= ~(np.abs(exponent) < DEGENERATE_EXPONENT - _MARGIN)

    flight = {
        "V": V,
        "rho": rho,
        "g": g,
        "CL": CL,
        "alpha0": alpha0,
        "gamma0": gamma0,
        "m": m,
        "A": A,
        "B": B,
        "C": C,
        "E": E,
        "S": np.full(n, float(S)),
        "c": np.full(n, np.nan if c is None else float(c)),
        "b": np.full(n, np.nan if b is None else float(b)),
        "CLa": CLa,
    }
    derivatives, present = {}, {}
    for motion, d in zip(MOTIONS, (lon, lat), strict=True):
        if d is None:
            derivatives[motion] = np.full((n, len(KEYS[motion])), np.nan)
            present[motion] = np.zeros(n, bool)
        else:
            derivatives[motion] = np.stack([np.broadcast_to(d[k], (n,)) for k in KEYS[motion]], 1).astype(float)
            present[motion] = np.ones(n, bool)
    valid = np.ones(n, bool)
    problems = {}
    for i in np.flatnonzero(suspect):
        try:
            point = point_condition(condition, names, rows[i], filename)
        except InputError as exc:
            valid[i] = False
            problems[int(i)] = "; ".join(p.message for p in exc.problems)
            continue
        one = ConditionStack.from_conditions([point])
        for name in FLIGHT_FIELDS:
            flight[name][i] = one.flight[name][0]
        for motion in MOTIONS:
            derivatives[motion][i] = one.derivatives[motion][0]
            present[motion][i] = one.present[motion][0]
    stack = ConditionStack(
        {k: v[valid] for k, v in flight.items()},
        {k: v[valid] for k, v in derivatives.items()},
        {k: v[valid] for k, v in present.items()},
    )
    return BuiltPoints(stack, valid, problems)


def _arrays(derivatives: dict, zero: np.ndarray) -> dict:
    """io.forms' derivatives of many points, a key the form leaves a number (0.0) as an array of it."""
    return {k: np.full(len(zero), v) if np.ndim(v) == 0 else v for k, v in derivatives.items()}
