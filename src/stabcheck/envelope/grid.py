"""Grid points of a sweep (docs/envelopes.md §5): the Cartesian product of its axes, and each point as a condition.

Order: the axes in the order the file writes them, the first axis varying slowest
(row-major, as ``itertools.product`` and ``numpy.unravel_index`` with C order), so
``V: [40, 60], altitude: [0, 1500]`` gives (40, 0), (40, 1500), (60, 0), (60, 1500).

A grid point is the condition's own mapping with the point's values written in at their
dotted paths (``apply_point``); the loader then converts it exactly as it converts a
condition written out by hand. That is what makes every grid point equal to the same
condition written by hand: coefficients are re-dimensionalised with the point's V and rho,
the level-flight CL (when the condition writes none) is recomputed from the point's
weight, V and rho, and dimensional (``derivatives``) and concise derivatives are held as
written (io.envelope_source.held_derivatives_warning).
"""

from __future__ import annotations

import copy

import numpy as np

from stabcheck.io.envelope_paths import SAME_QUANTITY
from stabcheck.io.envelope_spec import SweepSpec

ENVELOPE_KEYS = ("sweep", "uncertainty")


def grid_points(spec: SweepSpec) -> tuple[tuple[str, ...], np.ndarray]:
    """(names, values): the paths, and every grid point as a row of ``values`` (P, k), first axis slowest."""
    return spec.names, grid_chunk(spec, 0, spec.size)


def grid_chunk(spec: SweepSpec, start: int, count: int) -> np.ndarray:
    """Rows ``start`` to ``start + count`` of the grid (P, k), without building the rest."""
    sizes = tuple(len(a.values) for a in spec.axes)
    index = np.arange(start, min(start + count, spec.size))
    columns = np.unravel_index(index, sizes) if sizes else ()
    values = [np.asarray(axis.values, float)[column] for axis, column in zip(spec.axes, columns, strict=True)]
    return np.stack(values, axis=1) if values else np.zeros((len(index), 0))


def point_name(condition_name: str, names, row) -> str:
    """'cruise V=120 altitude=1500 mass.W=2400': the condition's name and the point's values (``:g``; + 0.0, so
    a negative zero is named 0)."""
    values = (float(value) + 0.0 for value in row)
    return " ".join([condition_name, *(f"{name}={value:g}" for name, value in zip(names, values, strict=True))])


def apply_point(condition: dict, names, row, base_name: str | None = None) -> dict:
    """The raw condition mapping with ``row``'s values at the dotted ``names``, ready for the loader.

    The ``sweep`` and ``uncertainty`` keys are dropped and the point is named by its values
    (from ``base_name``, default the condition's ``name``). Setting ``rho`` removes a written
    ``altitude`` and the reverse; ``mass.m`` removes a written ``mass.W`` and the reverse
    (the condition's ``mass`` is an override of the file's, docs/file-format.md §2). The input is
    not modified.
    """
    point = {k: copy.deepcopy(v) for k, v in condition.items() if k not in ENVELOPE_KEYS}
    for name, raw in zip(names, row, strict=True):
        value = float(raw)
        head, _, tail = name.partition(".")
        if not tail:
            point.pop(SAME_QUANTITY.get(name, ""), None)
            point[name] = value
            continue
        block = point.get(head)
        block = dict(block) if isinstance(block, dict) else {}
        if head == "mass":
            block.pop(SAME_QUANTITY.get(name, ".").partition(".")[2], None)
        block[tail] = value
        point[head] = block
    name = base_name if base_name is not None else condition.get("name")
    if isinstance(name, str):
        point["name"] = point_name(name, names, row)
    return point
