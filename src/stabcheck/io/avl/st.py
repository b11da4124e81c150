"""AVL's ``ST`` output (docs/file-format.md §8): the stability derivatives of one run case, read from a ``.st`` file.

Pure parsing on text: no file access, no YAML. Every error is a ``Problem`` that names the file and its
1-based line; ``AvlError`` carries all of them, so a user fixes a file in one pass.

References
----------
M. Drela and H. Youngren, AVL 3.30 User Primer (avl_doc.txt), section "Output" (stability axes, the
"standard" orientation x forward and z down of the moments Cl', Cn' and rates p', q', r').
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field

from stabcheck.io.avl.text import AvlError, parse_number
from stabcheck.io.problems import Problem

# AVL's stability-axis derivative -> stabcheck's ``coefficients`` key (docs/file-format.md §2.1).
# AVL's rates are p' b/2V, q' c/2V, r' b/2V and its Cl', Cn' are stability-axis moments,
# the normalisation and axes of section 2.1, so the numbers are taken as they stand.
COEFFICIENT_NAMES = {
    "CLa": "CLa",
    "CDa": "CDa",
    "Cma": "Cma",
    "CLq": "CLq",
    "Cmq": "Cmq",
    "CYb": "CYb",
    "Clb": "Clb",
    "Cnb": "Cnb",
    "CYp": "CYp",
    "Clp": "Clp",
    "Cnp": "Cnp",
    "CYr": "CYr",
    "Clr": "Clr",
    "Cnr": "Cnr",
}
# What every AVL version writes: absence means the file is not (all of) an ST output.
REQUIRED_HEADER = ("Sref", "Cref", "Bref", "Alpha", "Mach", "CLtot", "CDtot")
REQUIRED_DERIVATIVES = tuple(k for k in COEFFICIENT_NAMES if k != "CDa")  # CDa only in newer versions

_PAIR = re.compile(r"(?P<name>[A-Za-z][\w'/]*)\s*=\s*(?P<value>\S*)")
_SPIRAL = re.compile(r"Clb\s*Cnr\s*/\s*Clr\s*Cnb\s*=\s*(?P<value>\S*)")
_CONTROL = re.compile(r"^(?P<coefficient>CDff|CL|CY|CD|Cl|Cm|Cn|e)(?P<slot>d\d+)$")
_SLOT = re.compile(r"^d\d+$")


@dataclass(frozen=True, slots=True)
class StFile:
    """One run case of AVL's ``ST`` output.

    ``coefficients``: stabcheck ``coefficients`` keys (CD and the derivatives of
    COEFFICIENT_NAMES that the file gives) [per rad; rates per unit of pb/2V, qc/2V,
    rb/2V]; ``CL`` = CLtot [-]; ``alpha`` trim angle of attack of AVL's x axis [deg];
    ``reference`` S, c, b [Lunit^2, Lunit, Lunit: the .avl file's length unit];
    ``reference_point`` Xref, Yref, Zref [Lunit, AVL axes], about which the moments
    are taken (it should be the c.g.); ``controls`` name -> {CL, CY, Cl, Cm, Cn, CD,
    CDff, e: derivative per degree of deflection}; ``values`` every ``name = value``
    of the file under AVL's name, ``lines`` the line of each; ``warnings`` one line per
    assumption made (text after AVL's output, not read).
    """

    filename: str
    coefficients: dict
    CL: float
    alpha: float
    mach: float
    reference: dict
    reference_point: tuple
    controls: dict = field(default_factory=dict)
    neutral_point: float | None = None
    spiral_ratio: float | None = None
    span_efficiency: float | None = None
    values: dict = field(default_factory=dict)
    lines: dict = field(default_factory=dict)
    warnings: tuple = ()


def read_st(text: str, filename: str) -> StFile:
    """Parse the text of an AVL ``.st`` file (the OPER menu's ``ST`` command, written to a file).

    Tolerates the layouts of AVL 3.2x to 3.4x: with or without the CD rows, the
    ``e =`` and ``Neutral point  Xnp =`` lines, the spiral line ``Clb Cnr / Clr Cnb =``,
    control columns (``CLd01 ...``, named by the column header ``elevator d01``),
    primed names (``Cl'b``) and negative numbers glued to ``=``. AVL's output ends with
    the spiral line: the user's own notes after it are not read (a warning says so).
    Raises AvlError.
    """
    problems: list[Problem] = []
    header: dict = {}
    derivatives: dict = {}
    lines: dict = {}
    slot_names: dict = {}
    extra: dict = {}
    invalid: set = set()  # names whose value was reported as not a number (no "missing" follow-on)
    section = None  # None before "Stability-axis derivatives...", then "stability", then "after" ("body": SB output)

    def fail(message: str, line: int | None, column: int | None = None) -> None:
        problems.append(Problem(message, (), line, column, filename))

    avl_lines, warnings = _avl_output(text, filename)
    for number, raw in enumerate(avl_lines, 1):
        line = raw.strip()
        lowered = line.lower()
        if not line or line.startswith(("#", "---")):
            continue
        if "stability-axis derivatives" in lowered:
            if section in ("stability", "after"):
                fail(
                    "a second 'Stability-axis derivatives...' section: the file holds more than one run case; "
                    "write one run case per .st file",
                    number,
                )
                break
            section = "stability"
            continue
        if "axis derivatives" in lowered:  # "Geometry-axis" / "Body-axis" (the SB command): not read
            section = "after" if section else "body"
            continue
        if section == "body" and "vortex lattice output" in lowered:  # the ST output's own header
            section = None
        if section == "body" and "=" in line:
            continue
        if "axis orientation" in lowered and "x fwd" not in lowered:
            fail(f"expected AVL's standard axis orientation (X fwd, Z down), found {line!r}", number)
            continue
        spiral = _SPIRAL.search(raw)
        if spiral:
            extra["spiral_stability"] = (spiral.group("value"), number, spiral.start("value") + 1)
            continue
        if section == "stability" and "=" not in line:
            slot_names.update(_slot_names(line))
        elif section != "after":
            target = derivatives if section == "stability" else header
            _pairs(raw, number, target, target is derivatives, lines, invalid, fail)

    spiral_ratio = _completeness(section, header, derivatives, invalid, extra, fail)
    _header_ranges(header, lines, avl_lines, fail)
    if problems:
        raise AvlError(filename, problems)
    return _st_file(filename, header, derivatives, slot_names, spiral_ratio, lines, warnings)


def _completeness(
    section: str | None, header: dict, derivatives: dict, invalid: set, extra: dict, fail: Callable[..., None]
) -> float | None:
    """Problems for a missing section or value and a bad spiral line; the spiral ratio (None if not given)."""
    if section in (None, "body"):
        fail(
            "no 'Stability-axis derivatives...' section: expected the output of AVL's ST command "
            "(the SB command's body-axis derivatives are not read)",
            None,
        )
    else:
        missing = [k for k in REQUIRED_HEADER if k not in header and k not in invalid]
        missing += [k for k in REQUIRED_DERIVATIVES if k not in derivatives and k not in invalid]
        if missing:
            fail(f"missing {', '.join(missing)}: expected every value AVL's ST command writes", None)
    spiral_ratio = None
    if "spiral_stability" in extra:
        text_value, number, column = extra["spiral_stability"]
        spiral_ratio = parse_number(text_value)
        if spiral_ratio is None and text_value.strip("*"):
            fail(f"expected a finite number after 'Clb Cnr / Clr Cnb =', found {text_value!r}", number, column)
    return spiral_ratio


def _avl_output(text: str, filename: str) -> tuple[list[str], tuple]:
    """The lines of AVL's output, up to its last line (the spiral line ``Clb Cnr / Clr Cnb = ...``), and a
    warning when the user's own text follows it (not read: a note may hold ``name = value`` pairs). Text after
    it that holds another AVL output (a second run case) is read, so that read_st refuses the file."""
    lines = text.splitlines()
    end = next((i for i, raw in enumerate(lines) if _SPIRAL.search(raw)), None)
    if end is None:
        return lines, ()
    after = next((i for i in range(end + 1, len(lines)) if lines[i].strip()), None)
    if after is None:
        return lines, ()
    rest = "\n".join(lines[after:]).lower()
    if "axis derivatives" in rest or "vortex lattice output" in rest:  # a second run case: read, and refused
        return lines, ()
    warning = (
        f"{filename}:{after + 1}: the text from line {after + 1} on follows AVL's output (which ends with the "
        f"spiral line, line {end + 1}) and is not read"
    )
    return lines[: end + 1], (warning,)


def _header_ranges(header: dict, lines: dict, avl_lines: list, fail: Callable[..., None]) -> None:
    """Problems, at the value's own line, for a reference size that is not positive and an Alpha (degrees)
    outside +-90."""

    def at(name: str, message: str) -> None:
        number = lines[name]
        fail(message, number, avl_lines[number - 1].find(name) + 1)

    for name in ("Sref", "Cref", "Bref"):
        if name in header and header[name] <= 0:
            at(name, f"expected a positive {name} (AVL's reference size), found {header[name]:g}")
    if "Alpha" in header and not -90 <= header["Alpha"] <= 90:
        at("Alpha", f"expected Alpha (degrees) between -90 and 90, found {header['Alpha']:g}")


def _slot_names(line: str) -> dict:
    """{slot: control name} of a control-column header line: "d01 flap ..." or "flap d01 ..."."""
    tokens = line.split()
    step = 1 if tokens and _SLOT.match(tokens[0]) else -1
    names = {}
    for i, token in enumerate(tokens):
        j = i + step
        if _SLOT.match(token) and 0 <= j < len(tokens) and not _SLOT.match(tokens[j]):
            names[token] = tokens[j]
    return names


def _pairs(
    raw: str, number: int, target: dict, primed: bool, lines: dict, invalid: set, fail: Callable[..., None]
) -> None:
    """Every ``name = value`` of one line into ``target`` (``primed``: ``Cl'b`` read as ``Clb``)."""
    for match in _PAIR.finditer(raw):
        name = match.group("name")
        if primed:
            name = name.replace("'", "")
        value = parse_number(match.group("value"))
        if value is None:
            fail(
                f"expected a finite number after '{match.group('name')} =', found {match.group('value')!r}",
                number,
                match.start("value") + 1,
            )
            invalid.add(name)
        elif name in target:
            fail(
                f"{name} is given twice (lines {lines[name]} and {number}): the file holds more than one "
                "run case; write one run case per .st file",
                number,
                match.start("name") + 1,
            )
        else:
            target[name] = value
            lines[name] = number


def _st_file(
    filename: str,
    header: dict,
    derivatives: dict,
    slot_names: dict,
    spiral_ratio: float | None,
    lines: dict,
    warnings: tuple,
) -> StFile:
    """The StFile of a file read without problems."""
    coefficients = {key: derivatives[name] for name, key in COEFFICIENT_NAMES.items() if name in derivatives}
    coefficients["CD"] = header["CDtot"]
    controls: dict = {}
    for name, value in derivatives.items():
        slot = _CONTROL.match(name)
        if slot:
            control = slot_names.get(slot.group("slot"), slot.group("slot"))
            controls.setdefault(control, {})[slot.group("coefficient")] = value
    return StFile(
        filename=filename,
        coefficients=coefficients,
        CL=header["CLtot"],
        alpha=header["Alpha"],
        mach=header["Mach"],
        reference={"S": header["Sref"], "c": header["Cref"], "b": header["Bref"]},
        reference_point=tuple(header.get(k, 0.0) for k in ("Xref", "Yref", "Zref")),
        controls=controls,
        neutral_point=derivatives.get("Xnp"),
        spiral_ratio=spiral_ratio,
        span_efficiency=header.get("e"),
        values={**header, **derivatives},
        lines=lines,
        warnings=warnings,
    )


def missing_coefficients(st: StFile, given: set[str], required: tuple[str, ...] | None = None) -> list[str]:
    """The required ``coefficients`` keys that neither the .st file nor the condition (``given``) supplies.

    AVL writes no speed derivatives (CLu, CDu, Cmu: optional, 0 by default) and,
    before version 3.4, no CDa (required): the loader asks for these in the
    condition's own ``coefficients`` block. ``required`` defaults to the loader's
    required keys of both motions (aircraft.BLOCK_KEYS).
    """
    if required is None:
        from stabcheck.vocabulary import BLOCK_KEYS

        (lon_required, _), (lat_required, _), _ = BLOCK_KEYS["coefficients"]
        required = lon_required + lat_required
    return [k for k in required if k not in st.coefficients and k not in given]
