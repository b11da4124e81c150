"""Physical-validity checks of a flight condition (docs/physics.md §1.2 and docs/file-format.md §2): values a
motion needs, inertias, products and quotients of the non-dimensionalisation, and where each derivative was
written.

Each check records its Problem on the loader's Checker, naming the key as written; the loader
(io/aircraft_file.py) calls them once a condition's numbers are read.
"""

from __future__ import annotations

import math

from stabcheck.io import forms
from stabcheck.io.problems import Checker, format_path

# Relative tolerance of the inertia test: A C - E^2 within rounding of zero is singular, not physical.
SINGULAR_INERTIA = 1e-9
# A product or quotient of the non-dimensionalisation beyond 1e+-250 leaves no room for the analysis's own
# products (t*^2, q* c^2 times a derivative) before a float overflows (1.8e308) or underflows (5e-324).
DEGENERATE_EXPONENT = 250
# The stability-axis derivative each sign warning is about -> the coefficient key that sets it
# (docs/file-format.md §2.1).
_BETA_OF = {v: beta for beta, v in forms.SIDESLIP_FORMS.items()}
COEFFICIENT_OF = {
    "Xu": ("CDu", "CD"),
    "Zw": ("CLa",),
    "Mw": ("Cma",),
    "Mq": ("Cmq",),
    "Nv": ("Cnb",),
    "Lp": ("Clp",),
    "Nr": ("Cnr",),
}


def check_inertia(check: Checker, path: tuple, A: float, C: float, E: float, where: dict, overridden: bool) -> None:
    """A C - E^2 > 1e-9 A C, else an error naming the keys (and the condition's override, when it has one)."""
    determinant = A * C - E * E
    if determinant > SINGULAR_INERTIA * A * C:
        return
    keys = ", ".join(format_path(where[k]) for k in ("A", "C", "E") if k in where)
    after = " (after this condition's mass override)" if overridden else ""
    judged = "<= 0" if determinant <= 0 else f"<= {SINGULAR_INERTIA:g} A C (singular within rounding)"
    check.fail(path, f"inertias are not physical: A C - E^2 = {determinant:.4g} {judged}{after}; from {keys}")


def physics_defined(check: Checker, path: tuple, keys: dict) -> bool:
    """Whether the products and quotients of docs/physics.md §1.2 are finite and non-zero; else an error naming
    the key whose magnitude is most extreme (a chord of 1e-300, a speed that overflows rho V^2 S)."""
    value = {k: v for k, (v, _p) in keys.items()}
    for key, number in value.items():  # m = W/g can underflow to 0 although W > 0
        if not (number > 0 and math.isfinite(number)):
            check.fail(
                keys[key][1] or path,
                f"gives {key} = {number:g}: the physics is undefined; check the value and the file's units",
            )
            return False
    # formula -> (numerator keys, denominator keys), each key once per power
    groups = {
        "rho V S": (("rho", "V", "S"), ()),
        "rho V^2 S": (("rho", "V", "V", "S"), ()),
        "t* = m/(rho V S)": (("m",), ("rho", "V", "S")),
        "CL = 2 m g/(rho V^2 S)": (("m", "g"), ("rho", "V", "V", "S")),
    }
    if "c" in value:
        groups.update(
            {
                "rho V S c^2": (("rho", "V", "S", "c", "c"), ()),
                "mu_c = m/(rho S c)": (("m",), ("rho", "S", "c")),
                "B/(m c^2)": (("B",), ("m", "c", "c")),
            }
        )
    if "b" in value:
        groups.update(
            {
                "rho V S b^2": (("rho", "V", "S", "b", "b"), ()),
                "mu_s = m/(rho S b)": (("m",), ("rho", "S", "b")),
                "A/(m b^2)": (("A",), ("m", "b", "b")),
                "C/(m b^2)": (("C",), ("m", "b", "b")),
            }
        )
    for formula, (over, under) in groups.items():
        exponent = sum(math.log10(value[k]) for k in over) - sum(math.log10(value[k]) for k in under)
        if -DEGENERATE_EXPONENT < exponent < DEGENERATE_EXPONENT:
            continue
        culprit = max(set(over + under), key=lambda k: abs(math.log10(value[k])))
        verb = "overflow" if exponent > 0 else "underflow to zero"
        check.fail(
            keys[culprit][1] or path,
            f"{value[culprit]:g} makes {formula} {verb} (about 1e{exponent:.0f}); "
            "the physics is undefined: check the value and the file's units",
        )
        return False
    return True


def written_marks(check: Checker, path: tuple, block: str, written: dict) -> dict:
    """Each derivative key of the stability axes -> (key path as written, line, column), for sign warnings."""
    marks = {}
    for key, coefficient_names in COEFFICIENT_OF.items():
        names = coefficient_names if block == "coefficients" else (key, _BETA_OF.get(key, key))
        chosen = next((n for n in names if n in written), None)
        key_path = path + (chosen,) if chosen else path
        marks[key] = (key_path, *check.document.mark(key_path))
    return marks


def check_needed(check: Checker, motion: bool, path: tuple, values: dict, name: str) -> None:
    """A Problem for each value the motion needs that is absent (not one already reported as invalid)."""
    if not motion:
        return
    for key, value in values.items():
        block, field = key.split(".")
        if value is None and not check.reported((block,), (block, field), path + (block, field)):
            check.fail(path, f"{key} is needed for the {name} derivatives")
