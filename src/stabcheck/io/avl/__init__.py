"""AVL's files (docs/file-format.md §8): the ``ST`` command's stability derivatives and the ``.mass`` file.

The readers are in ``st`` (read_st -> StFile) and ``mass`` (read_mass -> MassFile); both raise
``AvlError`` (``text``) with every Problem of the file. The names are importable from here.
"""

from __future__ import annotations

from stabcheck.io.avl.mass import (
    FOOT,
    LENGTH_UNITS,
    MASS_COLUMNS,
    MASS_UNITS,
    POUND,
    SLUG,
    TIME_UNITS,
    MassFile,
    inertia_in_stability_axes,
    read_mass,
)
from stabcheck.io.avl.st import (
    COEFFICIENT_NAMES,
    REQUIRED_DERIVATIVES,
    REQUIRED_HEADER,
    StFile,
    missing_coefficients,
    read_st,
)
from stabcheck.io.avl.text import AvlError

__all__ = [
    "COEFFICIENT_NAMES",
    "FOOT",
    "LENGTH_UNITS",
    "MASS_COLUMNS",
    "MASS_UNITS",
    "POUND",
    "REQUIRED_DERIVATIVES",
    "REQUIRED_HEADER",
    "SLUG",
    "TIME_UNITS",
    "AvlError",
    "MassFile",
    "StFile",
    "inertia_in_stability_axes",
    "missing_coefficients",
    "read_mass",
    "read_st",
]
