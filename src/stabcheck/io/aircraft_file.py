"""Aircraft file format 1 (docs/file-format.md §2): YAML to frozen model values.

The one place where input is validated and where units, angles and derivative
forms are converted; everything downstream sees dimensional derivatives in the
file's axes and angles in radians.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from stabcheck.io import atmosphere, avl_links, conditions, controls, plausibility
from stabcheck.io.derivative_block import derivative_block
from stabcheck.io.problems import Checker, Problem, describe
from stabcheck.io.safe_files import UnsafeFileError, read_regular_file
from stabcheck.io.validity import check_inertia, check_needed, written_marks
from stabcheck.io.yaml12 import Document, YamlError, load
from stabcheck.model import Aircraft, Reference
from stabcheck.vocabulary import (
    AXES,
    BLOCKS,
    CATEGORIES,
    CLASSES,
    COEFFICIENTS,
    CONDITION_KEYS,
    FORMAT_VERSIONS,
    MASS_KEYS,
    REFERENCE_KEYS,
    SPEED_KEYS,
    TOP_KEYS,
    UNITS,
)

if TYPE_CHECKING:
    from stabcheck.io.avl import MassFile, StFile
    from stabcheck.model import FlightCondition

MAX_FILE_BYTES = 1_000_000


class InputError(Exception):
    """A file that could not be checked, with every Problem found in it."""

    def __init__(self, filename: str, problems: list[Problem]):
        self.filename = filename
        self.problems = problems
        super().__init__("\n".join(p.format(filename) for p in problems))


def read_text(path: Path) -> str:
    """The file's text; InputError when missing, unreadable, not a regular file, too large or not UTF-8."""
    name = str(path)
    try:
        data = read_regular_file(path, MAX_FILE_BYTES)
    except UnsafeFileError as exc:
        suffix = "; not an aircraft file" if exc.reason.startswith("file is larger") else ""
        raise InputError(name, [Problem(f"{exc.reason}{suffix}")]) from None
    except OSError as exc:
        raise InputError(name, [Problem(f"cannot read the file: {exc.strerror or exc}")]) from None
    return _decode(data, name)


def _decode(data: bytes, name: str) -> str:
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        problem = Problem(f"the file is not UTF-8 text (byte 0x{data[exc.start]:02x})", (), line, column)
        raise InputError(name, [problem]) from None


def load_file(path: str | os.PathLike[str]) -> Aircraft:
    path = Path(path)
    return load_text(read_text(path), str(path))


STDIN_NAME = "<stdin>"


def load_stdin() -> Aircraft:
    """One aircraft file from standard input (``-`` on the command line), reported as ``<stdin>``."""
    data = sys.stdin.buffer.read(MAX_FILE_BYTES + 1)
    if len(data) > MAX_FILE_BYTES:
        message = f"input is larger than {MAX_FILE_BYTES // 1000} kB; not an aircraft file"
        raise InputError(STDIN_NAME, [Problem(message)])
    return load_text(_decode(data, STDIN_NAME), STDIN_NAME)


TEXT_NAME = "<text>"
MAPPING_NAME = "<mapping>"


def load_text(text: str, filename: str = TEXT_NAME) -> Aircraft:
    """Parse and validate one aircraft file; raises InputError listing every problem."""
    try:
        document = load(text)
    except YamlError as exc:
        raise InputError(filename, [Problem(exc.message, (), exc.line, exc.column)]) from None
    return _load_document(document, filename)


def load_mapping(data: Mapping, filename: str = MAPPING_NAME) -> Aircraft:
    """Validate an aircraft file given as the mapping its YAML would read as (nested mappings and lists of
    plain values), exactly as a file is validated; its problems have no line. Relative ``avl:`` paths are
    taken from the current folder."""
    return _load_document(Document(_plain(data), {}), filename)


def _plain(value: Any) -> Any:
    """Mappings as dicts and tuples as lists, all the way down: the values a YAML document reads as."""
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _load_document(document: Document, filename: str) -> Aircraft:
    check = Checker(document)
    aircraft = _aircraft(check, document.data, Path(filename).parent)
    if check.problems or aircraft is None:
        raise InputError(filename, check.problems or [Problem("not an aircraft file")])
    return Aircraft(
        aircraft["name"], aircraft["units"], aircraft["conditions"], aircraft["source"], filename, aircraft["class"]
    )


def _aircraft(check: Checker, data: Any, base: Path) -> dict | None:
    if not isinstance(data, dict):
        check.fail((), f"expected a mapping of aircraft keys (stabcheck: 1, aircraft: ...), found {describe(data)}")
        return None
    conditions = data.get("conditions")  # reference may be omitted when every condition names an AVL .st file
    every_avl = (
        isinstance(conditions, list)
        and bool(conditions)
        and all(isinstance(c, dict) and "avl" in c for c in conditions)
    )
    required = ("stabcheck", "aircraft", *(() if every_avl else ("reference",)), "mass", "conditions")
    top = check.mapping(data, (), TOP_KEYS, required)
    if top is None:
        return None
    if "stabcheck" in top and (isinstance(top["stabcheck"], bool) or top["stabcheck"] not in FORMAT_VERSIONS):
        hint = " (write it as a number, without quotes)" if str(top["stabcheck"]).strip() == "1" else ""
        check.fail(("stabcheck",), f"expected file format version 1, found {describe(top['stabcheck'])}{hint}")
    name = check.text(top["aircraft"], ("aircraft",)) if "aircraft" in top else None
    source = check.text(top["source"], ("source",)) if "source" in top else None
    units = check.text(top["units"], ("units",), UNITS) if "units" in top else "SI"
    reference = check.mapping(top["reference"], ("reference",), REFERENCE_KEYS, ("S",)) if "reference" in top else {}
    reference = reference or {}
    ref = {k: check.number(v, ("reference", k), positive=True) for k, v in reference.items() if k in REFERENCE_KEYS}
    mass = _mass_block(check, top["mass"], ("mass",), required=True, base=base) if "mass" in top else {}
    conditions = top.get("conditions")
    if not isinstance(conditions, list) or not conditions:
        if "conditions" in top:
            check.fail(
                ("conditions",), f"expected a list of one or more flight conditions, found {describe(conditions)}"
            )
        return None
    controls = [(top["controls"], ("controls",))] if "controls" in top else []  # merged into every condition
    speeds = _speeds(check, top)
    built = [
        _condition(check, item, i, units or "SI", ref, mass, base, controls, speeds)
        for i, item in enumerate(conditions)
    ]
    aircraft_class = check.text(top["class"], ("class",), CLASSES) if "class" in top else None
    return {
        "name": name,
        "units": units,
        "source": source,
        "conditions": tuple(c for c in built if c),
        "class": aircraft_class,
    }


def _speeds(check: Checker, top: dict) -> dict:
    """The MIL-F-8785C speeds the file gives (vocabulary.SPEED_KEYS, positive, in the file's speed units), in
    order: Vmin <= Vo_min < Vo_max <= Vmax (each pair the file gives; a problem at the higher key); {} after a
    problem."""
    numbers = {k: check.number(top[k], (k,), positive=True) for k in SPEED_KEYS if k in top}
    speeds = {k: v for k, v in numbers.items() if v is not None}
    if len(speeds) < len(numbers):
        return {}
    given = [k for k in SPEED_KEYS if k in speeds]
    ok = True
    for j, high in enumerate(given):
        for low in given[:j]:
            equal_allowed = (low, high) in (("Vmin", "Vo_min"), ("Vo_max", "Vmax"))
            if speeds[high] < speeds[low] or (speeds[high] == speeds[low] and not equal_allowed):
                relation = "≥" if equal_allowed else ">"
                check.fail((high,), f"expected {high} {relation} {low} ({speeds[low]:g}), found {speeds[high]:g}")
                ok = False
                break
    return speeds if ok else {}


def _mass_block(check: Checker, value: Any, path: tuple, required: bool, base: Path) -> dict:
    """The block's numbers, and under ``avl`` the avl.MassFile it names (None when that could not be read)."""
    block = check.mapping(value, path, MASS_KEYS) or {}
    out: dict[str, float | MassFile | None] = {
        k: check.number(v, path + (k,), positive=(k != "E")) for k, v in block.items() if k in MASS_KEYS and k != "avl"
    }
    if "avl" in block:
        from stabcheck.io import avl  # imported only for a file that names AVL files

        out["avl"] = avl_links.linked_file(check, base, block["avl"], path + ("avl",), avl.read_mass)
    if "m" in block and "W" in block:
        check.fail(path + ("W",), "expected exactly one of m (mass) and W (weight), found both")
    elif required and "m" not in block and "W" not in block and "avl" not in block and isinstance(value, dict):
        check.fail(path, "expected exactly one of m (mass) and W (weight), found neither")
    return out


def _condition(
    check: Checker,
    item: Any,
    index: int,
    units: str,
    ref: dict,
    base_mass: dict,
    base: Path,
    top_controls: list | None = None,
    speeds: dict | None = None,
) -> FlightCondition | None:
    path = ("conditions", index)
    cond = check.mapping(item, path, CONDITION_KEYS, ("V",))
    if cond is None:
        return None
    air = _air_data(check, cond, path, units)
    st = None
    if "avl" in cond:
        from stabcheck.io import avl  # imported only for a file that names AVL files

        st = avl_links.linked_file(check, base, cond["avl"], path + ("avl",), avl.read_st)
        if st is None:
            return None
    CL = check.number(cond["CL"], path + ("CL",)) if "CL" in cond else (st.CL if st else None)  # AVL's CLtot
    layers: list[tuple[dict, tuple]] = [(base_mass, ("mass",))]
    if "mass" in cond:
        layers.append((_mass_block(check, cond["mass"], path + ("mass",), required=False, base=base), path + ("mass",)))
    mass, where = avl_links.layered_mass(check, layers, units, st, air["axes"], path)
    if st is not None:
        ref = {**avl_links.reference_of(st, layers, units), **ref}  # the file's reference keys override AVL's
    block = _block_of(check, cond, path, st, air["axes"])
    if block is None:
        return None
    written = cond.get(block, {})  # the block as written (beside avl: only the keys overriding AVL's)
    block_values = written if st is None else avl_links.coefficients_of(check, cond, path, st)
    if block_values is None:  # its problems are recorded
        return None
    lon, lat, options = derivative_block(check, block, block_values, path + (block,))
    category, CLa = _flying_qualities(check, cond, path, block, lon)
    control_layers = [
        *(top_controls or []),
        *([(cond["controls"], path + ("controls",))] if "controls" in cond else []),
    ]
    surfaces = controls.read_controls(
        check, block, control_layers, None if st is None else controls.avl_controls(st.controls, path + ("avl",))
    )
    parsed = None
    if "sweep" in cond or "uncertainty" in cond:
        from stabcheck.io.envelope_source import parse_envelope_keys  # imported only for a swept or uncertain one

        parsed = parse_envelope_keys(check, cond, path, units, ref, base_mass)
    if any(air[k] is None for k in ("V", "density", "alpha0", "gamma0", "g")) or (CL is None and "CL" in cond):
        return None
    if any("avl" in layer and layer["avl"] is None for layer, _ in layers):
        return None  # the .mass file's own problems are reported; no follow-on "mass.B is needed"
    if not _mass_valid(check, cond, path, mass, where, ref, lon, lat):
        return None
    numbers = conditions.Written(
        units,
        air["V"],
        air["density"] if "rho" in cond else None,
        air["density"] if "altitude" in cond else None,
        air["g"],
        CL,
        air["alpha0"],
        air["gamma0"],
        {k: v for k, v in mass.items() if v is not None},
        where,
        ref,
        block,
        {**(lon or {}), **(lat or {})},
        bool(options.get("primed")),
        (lon is not None, lat is not None),
        None if block == COEFFICIENTS else CLa,
        path,
        "g" in cond,
        "mass" in cond,
        surfaces,
    )
    resolved = conditions.resolve(numbers)
    for key_path, message in resolved.problems.get(0, ()):
        check.fail(key_path, message)
    if resolved.problems:
        return None
    envelope = None
    if parsed is not None:
        from stabcheck.io.envelope_source import EnvelopeSource

        envelope = EnvelopeSource(*parsed, cond, index, units, ref, base_mass, numbers)
    one = conditions.row(resolved)
    values = {
        **one,
        "altitude": cond.get("altitude"),
        "gamma0": air["gamma0"],
        "CL": CL,
        "paths": {
            **where,
            "V": path + ("V",),
            "rho": path + (("rho",) if "rho" in cond else ("altitude",)),
            "CL": path + ("CL",),
        },
    }
    values["paths"]["altitude"] = values["paths"]["rho"]
    warnings = plausibility.condition_warnings(path, units, values, block, written, check.document.mark)
    warnings += avl_links.file_warnings(st, layers, path)
    warnings += plausibility.control_warnings(resolved.controls, check.document.mark)
    return conditions.flight_condition(
        resolved,
        name=air["name"],
        axes=air["axes"],
        reference=Reference(ref["S"], ref.get("c"), ref.get("b")),
        line=check.document.mark(path)[0],
        category=category,
        envelope=envelope,
        avl=None if st is None else avl_links.summary_of(st, layers),
        warnings=warnings,
        marks=written_marks(check, path + (block,), block, written),
        units=units,
        speeds=dict(speeds or {}),
    )


def _air_data(check: Checker, cond: dict, path: tuple, units: str) -> dict:
    """name, V, density (rho or altitude as written), axes, alpha0 and gamma0 [deg], g of a condition (None where
    not valid)."""
    air = {
        "name": check.text(cond["name"], path + ("name",)) if "name" in cond else f"condition {path[1] + 1}",
        "V": check.number(cond["V"], path + ("V",), positive=True) if "V" in cond else None,
        "density": _density(check, cond, path, units),
        "axes": check.text(cond["axes"], path + ("axes",), AXES) if "axes" in cond else "stability",
        "alpha0": 0.0,
    }
    lo, hi = -conditions.MAX_ANGLE_DEG, conditions.MAX_ANGLE_DEG
    if air["axes"] == "body":
        if "alpha0" not in cond:
            check.fail(path + ("axes",), "axes: body needs alpha0, the trim incidence of the body x axis [deg]")
            air["alpha0"] = None
        else:
            air["alpha0"] = check.number(cond["alpha0"], path + ("alpha0",), lo=lo, hi=hi)
    elif "alpha0" in cond:
        check.fail(path + ("alpha0",), "alpha0 applies only with axes: body (stability axes have alpha0 = 0)")
    air["gamma0"] = check.number(cond["gamma0"], path + ("gamma0",), lo=lo, hi=hi) if "gamma0" in cond else 0.0
    air["g"] = check.number(cond["g"], path + ("g",), positive=True) if "g" in cond else conditions.GRAVITY[units]
    return air


def _block_of(check: Checker, cond: dict, path: tuple, st: StFile | None, axes: str | None) -> str | None:
    """The condition's derivative block (coefficients beside an AVL .st file), or None after its problem."""
    blocks = [b for b in BLOCKS if b in cond]
    if st is not None:
        if blocks not in ([], [COEFFICIENTS]):
            check.fail(
                path + ("avl",),
                "avl: gives the condition's coefficients; give no derivatives or "
                "concise block with it (keys to override AVL's go in a coefficients "
                "block)",
            )
            return None
        blocks = [COEFFICIENTS]
    if len(blocks) != 1:
        found = "none" if not blocks else ", ".join(blocks)
        check.fail(path, f"expected exactly one derivative block (derivatives, concise or coefficients), found {found}")
        return None
    if blocks[0] == COEFFICIENTS and axes == "body":
        check.fail(path + ("axes",), "coefficients are stability-axis data; axes: body is not allowed with them")
    return blocks[0]


def _mass_valid(
    check: Checker, cond: dict, path: tuple, mass: dict, where: dict, ref: dict, lon: dict | None, lat: dict | None
) -> bool:
    """Whether the condition has the mass and reference numbers its motions need, with physical inertias."""
    A, B, C = (mass.get(k) for k in ("A", "B", "C"))
    check_needed(check, lon is not None, path, {"mass.B": B, "reference.c": ref.get("c")}, "longitudinal")
    check_needed(check, lat is not None, path, {"mass.A": A, "mass.C": C, "reference.b": ref.get("b")}, "lateral")
    if lat is not None and A and C:
        check_inertia(check, path, A, C, mass.get("E") or 0.0, where, overridden="mass" in cond)
    has_mass = bool(mass.get("m") or mass.get("W"))
    return has_mass and ref.get("S") is not None and not check.problems


def _flying_qualities(
    check: Checker, cond: dict, path: tuple, block: str, lon: dict | None
) -> tuple[str | None, float | None]:
    """The condition's flight-phase ``category`` and lift-curve slope ``CLa`` [1/rad], when given."""
    category = check.text(cond["category"], path + ("category",), CATEGORIES) if "category" in cond else None
    lift_slope = None
    if "CLa" in cond:
        if block == "coefficients":
            check.fail(path + ("CLa",), "CLa is given in the coefficients block; give it once, there")
        else:
            lift_slope = check.number(cond["CLa"], path + ("CLa",), positive=True)
    elif block == "coefficients" and lon and lon.get("CLa") is not None:
        lift_slope = lon["CLa"]
    return category, lift_slope


def _density(check: Checker, cond: dict, path: tuple, units: str) -> float | None:
    """The condition's rho, or its altitude within the ISA table (io.conditions.resolve takes rho from there)."""
    if ("rho" in cond) == ("altitude" in cond):
        found = "both" if "rho" in cond else "neither"
        check.fail(path, f"expected exactly one of rho (density) and altitude (ISA), found {found}")
        return None
    if "rho" in cond:
        return check.number(cond["rho"], path + ("rho",), positive=True)
    lo, hi = atmosphere.altitude_range(units)
    return check.number(cond["altitude"], path + ("altitude",), lo=lo, hi=hi)
