"""AVL's ``.mass`` file (docs/file-format.md §8): the total mass, c.g. and inertias of its items, in SI.

Pure parsing on text: no file access, no YAML. Every error is a ``Problem`` that names the file and its
1-based line; ``AvlError`` carries all of them, so a user fixes a file in one pass.

References
----------
M. Drela and H. Youngren, AVL 3.30 User Primer (avl_doc.txt), section "Mass File"; AVL's routine
MASGET (amass.f), which sums the mass file's items.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass

from stabcheck.io.avl.text import AvlError, parse_number
from stabcheck.io.problems import Problem

# Unit names a .mass file may give after its Lunit, Munit, Tunit numbers, in SI.
FOOT = 0.3048  # m, exact
POUND = 0.45359237  # kg, exact (avoirdupois pound mass)
SLUG = POUND * 9.80665 / FOOT  # kg: 1 lbf s^2/ft
LENGTH_UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001, "km": 1000.0, "in": 0.0254, "inch": 0.0254, "ft": FOOT}
MASS_UNITS = {"kg": 1.0, "g": 0.001, "lb": POUND, "lbm": POUND, "slug": SLUG, "oz": POUND / 16}
TIME_UNITS = {"s": 1.0, "sec": 1.0}
_UNIT_LINES = {"Lunit": LENGTH_UNITS, "Munit": MASS_UNITS, "Tunit": TIME_UNITS}
MASS_COLUMNS = ("mass", "x", "y", "z", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")


@dataclass(frozen=True, slots=True)
class MassFile:
    """The totals of an AVL mass file, in SI.

    ``mass`` [kg]; ``cg`` (x, y, z) [m] in AVL's axes (x aft, y right, z up, the
    .avl file's origin); ``Ixx Iyy Izz Ixz`` [kg m^2] about the c.g. in body axes
    parallel to AVL's x axis. ``Ixz`` is the file's ``E`` (x forward, z down) with
    its sign unchanged; ``Ixy`` and ``Iyz`` are AVL's, whose sign flips in those axes
    (see read_mass). ``length_unit``, ``mass_unit`` [m, kg]: one Lunit, one Munit;
    ``g`` [m/s^2] and ``rho`` [kg/m^3] when the file gives them; ``items`` the number of rows;
    ``warnings``: one line per assumption made (a unit line missing: AVL's default 1.0, read as SI).
    """

    filename: str
    mass: float
    cg: tuple
    Ixx: float
    Iyy: float
    Izz: float
    Ixz: float
    Ixy: float
    Iyz: float
    length_unit: float
    mass_unit: float
    g: float | None = None
    rho: float | None = None
    items: int = 0
    warnings: tuple = ()

    def imperial(self) -> dict:
        """m [slug], cg [ft], A B C E [slug ft^2]: the mass block of a ``units: imperial`` file."""
        inertia = SLUG * FOOT**2
        return {
            "m": self.mass / SLUG,
            "cg": tuple(x / FOOT for x in self.cg),
            "A": self.Ixx / inertia,
            "B": self.Iyy / inertia,
            "C": self.Izz / inertia,
            "E": self.Ixz / inertia,
        }

    def si(self) -> dict:
        """m [kg], cg [m], A B C E [kg m^2]: the mass block of a ``units: SI`` file."""
        return {"m": self.mass, "cg": self.cg, "A": self.Ixx, "B": self.Iyy, "C": self.Izz, "E": self.Ixz}


def _floats(text: str, offset: int, number: int, fail: Callable[..., None]) -> list[float] | None:
    values = []
    for match in re.finditer(r"\S+", text):
        value = parse_number(match.group())
        if value is None:
            fail(f"expected a number, found {match.group()!r}", number, offset + match.start() + 1)
            return None
        values.append(value)
    return values


def read_mass(text: str, filename: str) -> MassFile:
    """Parse an AVL ``.mass`` file and sum its items about the total c.g.

    Lines: comments (``#``, ``!``); ``Lunit = 0.0254 m``, ``Munit = 0.4536 kg``,
    ``Tunit = 1.0 s`` (number and unit name; a missing line is AVL's default 1.0,
    read as 1 m, 1 kg, 1 s, with a warning naming the assumption); ``g = 9.81`` and ``rho = 1.225`` in the named
    units; a multiplier line ``* f1 f2 ...`` and an adder line ``+ a1 a2 ...`` that
    apply to every later row (value = f v + a; absent entries keep their previous
    factor, a row's absent values are 0 before it); one row per item,
    ``mass x y z [Ixx Iyy Izz [Ixy Ixz Iyz]]``, inertias about the item's own c.g.,
    and an optional ``! name``.

    Totals (parallel-axis theorem, as AVL's MASGET): M = sum m_i,
    r_cg = sum m_i r_i / M, Ixx = sum [Ixx_i + m_i((y_i - y_cg)^2 + (z_i - z_cg)^2)],
    Ixz = sum [Ixz_i + m_i (x_i - x_cg)(z_i - z_cg)], and likewise Iyy, Izz, Ixy, Iyz.

    Sign of the products of inertia: MASGET adds m x z to the item's Ixz and builds
    the tensor [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]], so AVL's
    Ixz is the integral of x z dm in AVL's axes (x aft, y right, z up). The aircraft
    file's body axes (x forward, y right, z down) are AVL's turned 180 degrees about
    y: x_b = -x, y_b = y, z_b = -z. Then x_b z_b = x z, so E = Ixz (the integral of
    x_b z_b dm, the Ixz of Etkin & Reid's A p' - E r' = L) is AVL's Ixz unchanged,
    while Ixy and Iyz change sign. E is a body-axis value: in stability axes at
    incidence alpha it is ``inertia_in_stability_axes``'s E. Raises AvlError.
    """
    problems: list[Problem] = []

    def fail(message: str, line: int | None, column: int | None = None) -> None:
        problems.append(Problem(message, (), line, column, filename))

    factors, adders = [1.0] * 10, [0.0] * 10
    units: dict = {}
    constants: dict = {}
    rows: list[list[float]] = []
    for number, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line or line[0] in "#!":
            continue
        offset = len(raw) - len(raw.lstrip())
        if line[0] in "*+":
            values = _floats(line[1:].split("!")[0].split("#")[0], offset + 1, number, fail)
            if values is not None:
                if not 1 <= len(values) <= 10:
                    fail(f"expected 1 to 10 numbers after '{line[0]}', found {len(values)}", number)
                (factors if line[0] == "*" else adders)[: len(values)] = values[:10]
        elif "=" in line:
            _parameter(line, number, offset, units, constants, fail)
        else:
            values = _floats(re.split(r"[!#]", line, maxsplit=1)[0], offset, number, fail)
            if values is None:
                continue
            if not 4 <= len(values) <= 10:
                fail(f"expected 4 to 10 numbers (mass x y z [Ixx Iyy Izz [Ixy Ixz Iyz]]), found {len(values)}", number)
                continue
            values += [0.0] * (10 - len(values))
            rows.append([f * v + a for f, v, a in zip(factors, values, adders, strict=True)])

    if not rows and not problems:
        fail("no mass rows (mass x y z [Ixx Iyy Izz [Ixy Ixz Iyz]])", None)
    total = sum(r[0] for r in rows)
    if rows and not problems and not total > 0:
        fail(f"the total mass is {total:g}: expected a positive number", None)
    if problems:
        raise AvlError(filename, problems)
    warnings = tuple(
        f"{filename}: no {key} line: read with AVL's default {key} = 1.0, taken as {meaning} "
        f"(add e.g. '{example}' if the file's numbers are in other units)"
        for key, meaning, example in DEFAULT_UNITS
        if key not in units and (key != "Tunit" or "g" in constants)  # Tunit scales only g
    )
    return _totals(filename, rows, units, constants, warnings)


# AVL's defaults for a .mass file without a unit line (Lunit, Munit, Tunit = 1.0): read as SI.
DEFAULT_UNITS = (
    ("Lunit", "1 m", "Lunit = 0.0254 m"),
    ("Munit", "1 kg", "Munit = 0.4536 kg"),
    ("Tunit", "1 s", "Tunit = 1.0 s"),
)


def _parameter(line: str, number: int, offset: int, units: dict, constants: dict, fail: Callable[..., None]) -> None:
    """A ``key = value [unit]`` line into ``units`` (Lunit, Munit, Tunit: (value, unit in SI)) or ``constants``."""
    key, _, rest = line.partition("=")
    key, words = key.strip(), rest.split("!")[0].split("#")[0].split()
    if key not in (*_UNIT_LINES, "g", "rho"):
        fail(f"unknown parameter {key!r}; expected one of Lunit, Munit, Tunit, g, rho", number, offset + 1)
        return
    value = parse_number(words[0]) if words else None
    if value is None or value <= 0:
        fail(f"{key}: expected a positive number, found {words[0] if words else 'nothing'!r}", number)
    elif key in _UNIT_LINES:
        name = " ".join(words[1:])
        if name not in _UNIT_LINES[key]:
            fail(
                f"{key}: expected a unit name after the number ({', '.join(_UNIT_LINES[key])}), "
                f"found {name or 'none'!r}",
                number,
            )
        else:
            units[key] = (value, _UNIT_LINES[key][name])
    else:
        constants[key] = value


def _totals(filename: str, rows: list, units: dict, constants: dict, warnings: tuple) -> MassFile:
    """The MassFile of the rows (in the file's units): totals about the c.g., converted to SI."""
    total = sum(r[0] for r in rows)
    cg = [sum(r[0] * r[k] for r in rows) / total for k in (1, 2, 3)]
    d = [[r[k] - cg[k - 1] for k in (1, 2, 3)] for r in rows]
    ixx = sum(r[4] + r[0] * (dy * dy + dz * dz) for r, (_, dy, dz) in zip(rows, d, strict=True))
    iyy = sum(r[5] + r[0] * (dz * dz + dx * dx) for r, (dx, _, dz) in zip(rows, d, strict=True))
    izz = sum(r[6] + r[0] * (dx * dx + dy * dy) for r, (dx, dy, _) in zip(rows, d, strict=True))
    ixy = sum(r[7] + r[0] * dx * dy for r, (dx, dy, _) in zip(rows, d, strict=True))
    ixz = sum(r[8] + r[0] * dx * dz for r, (dx, _, dz) in zip(rows, d, strict=True))
    iyz = sum(r[9] + r[0] * dy * dz for r, (_, dy, dz) in zip(rows, d, strict=True))
    (l_value, l_si), (m_value, m_si) = units.get("Lunit", (1.0, 1.0)), units.get("Munit", (1.0, 1.0))
    _, t_si = units.get("Tunit", (1.0, 1.0))
    length, mass = l_value * l_si, m_value * m_si
    inertia = mass * length * length
    g = constants["g"] * l_si / t_si**2 if "g" in constants else None  # g, rho are in the named units
    rho = constants["rho"] * m_si / l_si**3 if "rho" in constants else None
    return MassFile(
        filename=filename,
        mass=total * mass,
        cg=tuple(x * length for x in cg),
        Ixx=ixx * inertia,
        Iyy=iyy * inertia,
        Izz=izz * inertia,
        Ixz=ixz * inertia,
        Ixy=ixy * inertia,
        Iyz=iyz * inertia,
        length_unit=length,
        mass_unit=mass,
        g=g,
        rho=rho,
        items=len(rows),
        warnings=warnings,
    )


def inertia_in_stability_axes(A: float, C: float, E: float, alpha: float) -> tuple[float, float, float]:
    """Body-axis Ixx, Izz, Ixz [mass length^2] at incidence ``alpha`` [deg] to stability axes.

    [[A -E], [-E C]]_s = R [[A -E], [-E C]]_b R^T with R = [[cos a, sin a], [-sin a, cos a]]
    (docs/physics.md §1.4; Etkin & Reid 1996, section 4.10):
    A_s = A cos^2 a - 2 E sin a cos a + C sin^2 a, C_s = A sin^2 a + 2 E sin a cos a + C cos^2 a,
    E_s = E cos 2a - (C - A) sin 2a / 2.
    """
    a = math.radians(alpha)
    c, s = math.cos(a), math.sin(a)
    return (
        A * c * c - 2 * E * s * c + C * s * s,
        A * s * s + 2 * E * s * c + C * c * c,
        E * math.cos(2 * a) - (C - A) * math.sin(2 * a) / 2,
    )
