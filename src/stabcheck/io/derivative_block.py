"""The derivative block of a flight condition (docs/file-format.md §2.1): its keys read per motion, as written.

``derivatives``, ``concise`` or ``coefficients`` (io.forms.FORMS gives each block's keys and its
conversion to dimensional derivatives); a motion is given whole or not at all.
"""

from __future__ import annotations

from typing import Any

from stabcheck.io import forms
from stabcheck.io.problems import Checker


def derivative_block(check: Checker, block: str, value: Any, path: tuple) -> tuple[dict | None, dict | None, dict]:
    """(longitudinal, lateral, options) of the block ``block`` (vocabulary.BLOCKS) as written: each motion's
    numbers or None, and ``primed``; its problems go to ``check``."""
    (lon_req, lon_opt), (lat_req, lat_opt), other = forms.FORMS[block].keys
    allowed = lon_req + lon_opt + lat_req + lat_opt + other
    values = check.mapping(value, path, allowed)
    if values is None:
        return None, None, {}
    options = {}
    numbers = {}
    for key, v in values.items():
        if key == "primed":
            options["primed"] = check.boolean(v, path + (key,))
        elif key in allowed:
            numbers[key] = check.number(v, path + (key,))
    for beta, v in forms.SIDESLIP_FORMS.items():
        if beta in values and v in values:
            check.fail(path + (beta,), f"give {v} or {beta}, not both")
    lon = _motion(check, numbers, path, "longitudinal", lon_req, lon_opt)
    lat = _motion(check, numbers, path, "lateral", lat_req, lat_opt)
    if lon is None and lat is None and not check.problems:
        check.fail(path, "expected longitudinal or lateral derivatives, found neither")
    return lon, lat, options


def _motion(
    check: Checker, numbers: dict, path: tuple, motion: str, required: tuple[str, ...], optional: tuple[str, ...]
) -> dict | None:
    """The given keys of one motion, or None; a partial set is a Problem naming what is missing."""
    keys = required + optional
    beta_for = {v: beta for beta, v in forms.SIDESLIP_FORMS.items() if v in keys}
    given = [k for k in numbers if k in keys or k in beta_for.values()]
    if not given:
        return None
    missing = [k for k in required if k not in numbers and beta_for.get(k) not in numbers]
    if missing:
        check.fail(
            path,
            f"incomplete {motion} derivatives: missing {', '.join(missing)} "
            f"(give all of {', '.join(required)}, or no {motion} derivatives)",
        )
        return None
    return {k: numbers[k] for k in given}
