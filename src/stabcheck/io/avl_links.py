"""An aircraft file's links to AVL files (docs/file-format.md §8): ``avl: FILE.st`` in a condition, ``mass: {avl:
FILE.mass}``.

The loader (io/aircraft_file.py) calls these while it validates a condition: they read the
AVL files (avl.read_st, avl.read_mass), record their problems in the aircraft file's Checker
(each keeping the AVL file's name and line) and merge AVL's numbers with the file's, the
file's own keys winning.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

from stabcheck.io.conditions import layer_mass
from stabcheck.io.problems import Checker, Problem, describe
from stabcheck.vocabulary import BLOCK_KEYS, COEFFICIENTS

if TYPE_CHECKING:
    from stabcheck.io.avl import MassFile, StFile

_Read = TypeVar("_Read")  # what a reader makes of a file


def linked_file(
    check: Checker, base: Path, value: Any, path: tuple, reader: Callable[[str, str], _Read]
) -> _Read | None:
    """The AVL file that ``value`` names (relative to the aircraft file's folder), read by ``reader``
    (avl.read_st or avl.read_mass); None after recording its problems, each naming that file and line."""
    name = check.text(value, path)
    if name is None:
        return None
    target = base / name
    from stabcheck.io.aircraft_file import InputError, read_text  # the loader imports this module

    try:
        text = read_text(target)
    except InputError as exc:
        for problem in exc.problems:
            if problem.line is None:
                check.fail(path, f"AVL file {target}: {problem.message}")
            else:
                check.problems.append(Problem(problem.message, (), problem.line, problem.column, str(target)))
        return None
    from stabcheck.io.avl.text import AvlError  # the readers are imported only for a file that names AVL files

    try:
        return reader(text, str(target))
    except AvlError as exc:
        check.problems.extend(exc.problems)
        return None


def layered_mass(
    check: Checker, layers: list, units: str, st: StFile | None, axes: str | None, path: tuple
) -> tuple[dict, dict]:
    """(mass, where): m or W, A, B, C, E from ``layers`` [(mass block, its key path)], the top-level block
    first, each block's AVL .mass file before the numbers it gives (m and W replace each other); ``where``
    the key path each value came from (a .mass file's: its ``avl`` key).

    An AVL .mass file's totals are in the body axes of AVL's x axis (avl.read_mass; E = AVL's Ixz); a
    stability-axis condition takes them rotated by its .st file's Alpha (avl.inertia_in_stability_axes).
    """
    numbers: list = []
    for layer, layer_path in layers:
        file = layer.get("avl")
        if file is not None:
            values = _mass_file_values(check, file, units, st, axes, path)
            numbers.append((values, dict.fromkeys(values, layer_path + ("avl",))))
        values = {k: v for k, v in layer.items() if k != "avl"}
        numbers.append((values, {k: layer_path + (k,) for k in values}))
    return layer_mass(numbers)


def _mass_file_values(
    check: Checker, file: MassFile, units: str, st: StFile | None, axes: str | None, path: tuple
) -> dict:
    totals = file.si() if units == "SI" else file.imperial()
    values = {k: totals[k] for k in ("m", "A", "B", "C", "E")}
    if axes == "stability":
        if st is None:
            check.fail(
                path,
                f"the inertias of {file.filename} are body-axis values: a stability-axis condition "
                "needs the trim incidence to rotate them; name the condition's AVL .st file with "
                "`avl:`, or use axes: body, or give A, C and E in the condition's mass block",
            )
        else:
            from stabcheck.io import avl

            values["A"], values["C"], values["E"] = avl.inertia_in_stability_axes(
                values["A"], values["C"], values["E"], st.alpha
            )
    return values


def reference_of(st: StFile, layers: list, units: str) -> dict:
    """S, c, b of the .st file in the aircraft file's units: Sref, Cref, Bref are in the .avl file's length
    unit, the .mass file's Lunit when there is a .mass file (the last one named), else taken as they stand."""
    files = [layer["avl"] for layer, _ in layers if layer.get("avl") is not None]
    scale = 1.0
    if files:
        from stabcheck.io import avl

        scale = files[-1].length_unit / (avl.FOOT if units == "imperial" else 1.0)
    S, c, b = (st.reference[k] for k in ("S", "c", "b"))
    return {"S": S * scale * scale, "c": c * scale, "b": b * scale}


def coefficients_of(check: Checker, cond: dict, path: tuple, st: StFile) -> dict | None:
    """The .st file's coefficients with the condition's own ``coefficients`` over them, or None after a
    Problem for each required key that neither gives (the key to add to the condition)."""
    given = cond.get(COEFFICIENTS, {})
    if not isinstance(given, dict):
        check.fail(path + (COEFFICIENTS,), f"expected a mapping, found {describe(given)}")
        return None
    from stabcheck.io import avl

    (lon_required, _), (lat_required, _), _ = BLOCK_KEYS[COEFFICIENTS]
    missing = avl.missing_coefficients(st, set(given), lon_required + lat_required)
    for key in missing:
        check.fail(
            path + ("avl",),
            f"{st.filename} gives no {key} (AVL writes no speed derivatives, and "
            f"versions before 3.4 no CDa): add `{key}:` to the condition's coefficients "
            "block",
        )
    return None if missing else {**st.coefficients, **given}


def summary_of(st: StFile, layers: list) -> dict:
    """What the report keeps of the AVL files: their names, AVL's trim Alpha [deg] and Mach, neutral point,
    spiral ratio and control derivatives (per degree; not used by the rules)."""
    files = [layer["avl"].filename for layer, _ in layers if layer.get("avl") is not None]
    return {
        "st": st.filename,
        "mass": files[-1] if files else None,
        "alpha_deg": st.alpha,
        "mach": st.mach,
        "neutral_point": st.neutral_point,
        "spiral_ratio": st.spiral_ratio,
        "controls": st.controls,
    }


def file_warnings(st: StFile | None, layers: list, path: tuple) -> tuple:
    """InputWarning for each assumption the AVL readers made (a .mass file's missing unit line, notes after a
    .st file's output), at the condition's ``avl`` key and each mass block's ``avl`` key."""
    from stabcheck.model import InputWarning

    found = [] if st is None else [InputWarning(w, path + ("avl",)) for w in st.warnings]
    for layer, layer_path in layers:
        file = layer.get("avl")
        if file is not None:
            found += [InputWarning(w, layer_path + ("avl",)) for w in file.warnings]
    return tuple(found)
