"""How every report shows a number: never a negative zero.

``shown(x, spec)`` is ``format(x, spec)`` except that a value that is zero or rounds to zero is shown
without a minus sign ("0", "0.00", "0e+00"; "+0" for a spec that asks for a sign), as the ``z`` option of
PEP 682 does on Python 3.11 (stabcheck runs on 3.10 too). The table, the HTML report and the CI texts
format through it; the JSON text writes zero as 0.0 (report.json_text). The presentation of a mode's time,
its roots and a check's margin is here too, so that every report shows the same quantities by the same names.
"""

from __future__ import annotations

import math

from stabcheck.vocabulary import DUTCH_ROLL

# The notes' Dutch-roll approximation (eq. 11, c Λ² + μs nv = 0) is undamped at its order: no ζ to show.
UNDAMPED_AT_ORDER = {DUTCH_ROLL: "¹"}
FOOTNOTE = "¹ the notes' Dutch-roll formula (eq. 11) has no damping term; ζ is not estimated"


def shown(x, spec: str = ".3g") -> str:
    """``format(x, spec)`` without a negative zero: ``shown(-0.0) == "0"``, ``shown(-0.0004, ".2f") == "0.00"``."""
    text = format(x + 0.0, spec)
    if text.startswith("-") and set(text[1:].partition("e")[0]) <= set("0."):
        return ("+" if "+" in spec else "") + text[1:]
    return text


# --- how every report presents a mode and a margin (the table, the HTML page, the envelope rows) ----------------
def mode_time(time_to_double, time_constant, time_to_half) -> str:
    """The one time a report shows for a mode's root, in seconds, with its name (docs/output.md §4.3): ``t2`` for
    a divergent root, ``τ`` (time constant) for a stable real root, ``t½`` for a stable oscillatory mode;
    ``neutral`` when it has none of them (a root on the imaginary axis). The arguments are the JSON report's
    ``time_to_double``, ``time_constant`` (given for a real root only) and ``time_to_half``."""
    if time_to_double is not None:
        return f"t2 {shown(time_to_double, '.3g')}"
    if time_constant is not None:
        return f"τ {shown(time_constant, '.3g')}"
    if time_to_half is not None:
        return f"t½ {shown(time_to_half, '.3g')}"
    return "neutral"


def root_text(real: float, imag: float) -> str:
    """One root as the reports show it: ``-13.01`` (a real root, 4 digits), ``-0.67±3.18j`` (a pair, 3 digits)."""
    if imag == 0:
        return shown(real, ".4g")
    return f"{shown(real, '.3g')}±{shown(abs(imag), '.3g')}j"


def roots_text(pairs) -> str:
    """A mode's roots, ``(re, im)`` pairs: an oscillatory mode by its root of positive frequency, real roots all
    (``-1.2, -3.4`` for a split mode)."""
    pairs = [(float(re_), float(im)) for re_, im in pairs]
    if not pairs:
        return "—"
    if any(im != 0 for _, im in pairs):
        return root_text(*max(pairs, key=lambda z: z[1]))
    return ", ".join(root_text(*z) for z in pairs)


def margin_text(margin, margin_unit, value=None, limit=None, unit=None) -> str:
    """A check's margin (positive: passes by that much), in the rule's own quantity where it has one: a rule on
    the period (unit ``s``) whose margin is kept as a frequency shows ``1.17 s (2.44 rad/s)``, the distance of the
    period from its limit beside the frequency margin; otherwise ``0.12 1/s``; a dimensionless ``-`` unit is left
    out. ``value`` and ``limit`` are the check's, in ``unit``."""
    if margin is None:
        return "no margin (not judged)"

    def text(x, u) -> str:
        return shown(x, ".3g") + ("" if u in (None, "-") else f" {u}")

    if value is None or limit is None or unit in (None, "-") or unit == margin_unit:
        return text(margin, margin_unit)
    own = math.copysign(abs(value - limit), margin)
    return f"{text(own, unit)} ({text(margin, margin_unit)})"


def doubling_text(time_to_double, time_constant, time_to_half) -> str:
    """The spiral's time to double as a worst-case row gives it: ``t2 15.5 s``, or why there is none
    (``stable: no time to double (τ 114 s)``, ``neutral: no time to double``)."""
    shown_time = mode_time(time_to_double, time_constant, time_to_half)
    if time_to_double is not None:
        return f"{shown_time} s"
    if shown_time == "neutral":
        return "neutral: no time to double"
    return f"stable: no time to double ({shown_time} s)"


def controls_line(controls: dict) -> str:
    """``controls: elevator (longitudinal, max -25/+15 deg, lag 0.05 s), aileron (lateral, max ±15 deg)`` of the
    JSON's ``controls`` record (report.json_report.controls_dict): the surfaces applied, the motions each acts on
    and its limits, so that a surface is never applied unseen (the table and the HTML report)."""
    parts = []
    for name, control in controls.items():
        motions = [m for m in ("longitudinal", "lateral") if control.get(m) is not None]
        details = [" and ".join(motions) or "no motion"]
        if control.get("max") is not None:
            low, high = control["max"]
            details.append(f"max ±{high:g} deg" if low == -high else f"max {low:g}/+{high:g} deg")
        if control.get("rate") is not None:
            details.append(f"rate {control['rate']:g} deg/s")
        if control.get("lag"):
            details.append(f"lag {control['lag']:g} s")
        if control.get("delay"):
            details.append(f"delay {control['delay']:g} s")
        parts.append(f"{name} ({', '.join(details)})")
    return "controls: " + ", ".join(parts)
