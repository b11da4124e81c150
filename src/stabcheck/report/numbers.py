"""How every report shows a number: never a negative zero.

``shown(x, spec)`` is ``format(x, spec)`` except that a value that is zero or rounds to zero is shown
without a minus sign ("0", "0.00", "0e+00"; "+0" for a spec that asks for a sign), as the ``z`` option of
PEP 682 does on Python 3.11 (stabcheck runs on 3.10 too). The table, the HTML report and the CI texts
format through it; the JSON text writes zero as 0.0 (report.json_text).
"""

from __future__ import annotations


def shown(x, spec: str = ".3g") -> str:
    """``format(x, spec)`` without a negative zero: ``shown(-0.0) == "0"``, ``shown(-0.0004, ".2f") == "0.00"``."""
    text = format(x + 0.0, spec)
    if text.startswith("-") and set(text[1:].partition("e")[0]) <= set("0."):
        return ("+" if "+" in spec else "") + text[1:]
    return text
