"""Physical-validity checks of a flight condition (docs/physics.md §1.2 and docs/file-format.md §2): values a
motion needs, inertias, products and quotients of the non-dimensionalisation, and where each derivative was
written.

Each check records its Problem on the loader's Checker, naming the key as written; the loader
(io/aircraft_file.py) calls them once a condition's numbers are read.
"""

from __future__ import annotations

import numpy as np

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


def singular_inertia(A: np.ndarray | float, C: np.ndarray | float, E: np.ndarray | float) -> np.ndarray | np.bool_:
    """Whether A C - E^2 <= 1e-9 A C (numbers or arrays): inertias not physical, or singular within rounding."""
    return np.logical_not(A * C - E * E > SINGULAR_INERTIA * A * C)


def inertia_message(A: float, C: float, E: float, where: dict, overridden: bool) -> str:
    """The error of singular inertias, naming the keys (and the condition's override, when it has one)."""
    determinant = A * C - E * E
    keys = ", ".join(format_path(where[k]) for k in ("A", "C", "E") if k in where)
    after = " (after this condition's mass override)" if overridden else ""
    judged = "<= 0" if determinant <= 0 else f"<= {SINGULAR_INERTIA:g} A C (singular within rounding)"
    return f"inertias are not physical: A C - E^2 = {determinant:.4g} {judged}{after}; from {keys}"


def check_inertia(check: Checker, path: tuple, A: float, C: float, E: float, where: dict, overridden: bool) -> None:
    """A C - E^2 > 1e-9 A C, else an error at the condition."""
    if singular_inertia(A, C, E):
        check.fail(path, inertia_message(A, C, E, where, overridden))


def undefined(keys: dict) -> dict:
    """Row -> (key, message) for each row where a product or quotient of docs/physics.md §1.2 is not finite
    and non-zero.

    ``keys``: name -> ((n,) values, key path); the first of the quantities that is not positive and finite
    (m = W/g can underflow to 0 although W > 0), else the first product or quotient beyond 1e+-250, named by
    the key whose magnitude is most extreme (a chord of 1e-300, a speed that overflows rho V^2 S)."""
    value = {k: np.asarray(v, float) for k, (v, _p) in keys.items()}
    found: dict = {}
    for key, number in value.items():
        for i in np.flatnonzero(~((number > 0) & np.isfinite(number))):
            found.setdefault(
                int(i),
                (key, f"gives {key} = {number[i]:g}: the physics is undefined; check the value and the file's units"),
            )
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
    with np.errstate(all="ignore"):
        log = {k: np.log10(v) for k, v in value.items()}
        for formula, (over, under) in groups.items():
            exponent = np.asarray(sum(log[k] for k in over) - sum(log[k] for k in under))
            for i in np.flatnonzero(~((exponent > -DEGENERATE_EXPONENT) & (exponent < DEGENERATE_EXPONENT))):
                if int(i) in found:
                    continue
                culprit = max(set(over + under), key=lambda k: abs(log[k][i]))
                verb = "overflow" if exponent[i] > 0 else "underflow to zero"
                found[int(i)] = (
                    culprit,
                    f"{value[culprit][i]:g} makes {formula} {verb} (about 1e{exponent[i]:.0f}); "
                    "the physics is undefined: check the value and the file's units",
                )
    return found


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
