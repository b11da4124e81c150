"""The one conversion of an array element to an optional float: NaN (the arrays' "none") becomes None."""

from __future__ import annotations

import math


def optional_float(x) -> float | None:
    """``x`` as a float, None when it is None or NaN (infinities are kept)."""
    if x is None:
        return None
    x = float(x)
    return None if math.isnan(x) else x
