"""``stabcheck map`` (docs/output.md §7): the lateral stability map of one condition, as a picture or as JSON.

Exit codes follow docs/output.md §4.1: 0 the map was written, 2 a file could not be checked,
a usage error, or matplotlib (contourpy for JSON) missing, with the install line.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from stabcheck.plots.figures import (
    PlotError,
    check_output,
    checked_files,
    new_figure,
    require_contourpy,
    require_matplotlib,
    save,
    write_file,
)
from stabcheck.plots.lateral_map import COEFFICIENT_DERIVATIVES


def map_axes(condition, block: str | None, x: str | None, y: str | None) -> tuple:
    """The map's (x path, y path, x key, y key, x scale, y scale) for a condition whose file uses ``block``.

    Default axes: coefficients.Cnb, coefficients.Clb for a coefficients block, else the
    dimensional derivatives.Nv, derivatives.Lv. A scale turns a grid value into the dimensional
    derivative at the condition's density.
    """
    coefficients = block == "coefficients"
    default_x, default_y = (
        ("coefficients.Cnb", "coefficients.Clb") if coefficients else ("derivatives.Nv", "derivatives.Lv")
    )
    out = []
    for path in (x or default_x, y or default_y):
        head, _, key = path.rpartition(".")
        h = condition.rho * condition.V * condition.reference.S / 2
        if head == "coefficients" and key in COEFFICIENT_DERIVATIVES and coefficients:
            derivative, power, half = COEFFICIENT_DERIVATIVES[key]
            out.append((path, derivative, h * half * condition.reference.b**power))
        elif head in ("derivatives", "") and key in condition.lateral:
            out.append((path, key, 1.0))
        else:
            raise PlotError(
                f"--x/--y {path!r}: the map takes a lateral derivative "
                f"(derivatives.{{{','.join(condition.lateral)}}}) or, for a coefficients block, "
                f"coefficients.{{{','.join(COEFFICIENT_DERIVATIVES)}}}"
            )
    (x_path, x_key, x_scale), (y_path, y_key, y_scale) = out
    return x_path, y_path, x_key, y_key, x_scale, y_scale


def _block_of(path: str, index: int) -> str | None:
    from stabcheck.io.yaml12 import load

    data = load(Path(path).read_text("utf-8")).data
    condition = data["conditions"][index]
    return next((b for b in ("coefficients", "concise", "derivatives") if b in condition), None)


def lateral_map_data(path: str, options: dict, evaluator=None) -> tuple:
    """The map of one file's condition: (grids [(altitude, LateralGrid)], docs/output.md §7 JSON dict, T2_min [s]).

    ``evaluator``: the factory of the grid's named real parts, ``evaluator(condition, x_key, y_key, coefficients,
    density_ratio, config) -> evaluate(x_grid, y_grid) -> (dutch_sigma, spiral_lambda)`` [1/s], with x_key,
    y_key the coefficients (Cnb, ...) of a coefficients block, else the derivatives (Nv, ...) (default
    ``lateral_map.stack_evaluator``: the stacked engine); they shade the regions and label the boundaries,
    which are where the characteristic polynomial says a root crosses (``lateral_map.boundaries``).
    """
    from stabcheck.io.atmosphere import altitude_range, density
    from stabcheck.plots import lateral_map as lm
    from stabcheck.plots.poles import notes_limits

    factory = evaluator or lm.stack_evaluator

    (result,) = checked_files([path], options)
    index = options.get("condition") or 0
    if not 0 <= index < len(result.conditions):
        raise PlotError(f"{path}: no condition {index + 1} (the file has {len(result.conditions)})")
    condition = result.conditions[index].analysis.condition
    if condition.lateral is None:
        raise PlotError(f"{path}: condition {condition.name!r} gives no lateral derivatives to map")
    block = _block_of(path, index)
    x_path, y_path, x_key, y_key, x_scale, y_scale = map_axes(condition, block, options.get("x"), options.get("y"))
    point = (condition.lateral[x_key] / x_scale, condition.lateral[y_key] / y_scale)
    spiral_limit = notes_limits(options["config"].rules if options.get("config") else None)["spiral-time-to-double"]
    steps = int(options.get("steps", 200))
    coefficients = block == "coefficients"
    grid_keys = (x_path.rpartition(".")[2], y_path.rpartition(".")[2]) if coefficients else (x_key, y_key)
    config = options.get("config")
    x_range, y_range = options.get("x_range"), options.get("y_range")
    if x_range is None or y_range is None:
        nominal = lm.polynomial_evaluator(condition, *grid_keys, coefficients, 1.0)
        found_x, found_y = lm.default_ranges(point[0], point[1], nominal)
        x_range, y_range = x_range or found_x, y_range or found_y
    altitudes = options.get("altitudes") or [None]
    lowest, highest = altitude_range(result.aircraft.units)
    for altitude in altitudes:
        if altitude is not None and not lowest <= altitude <= highest:  # also NaN
            unit = "ft" if result.aircraft.units == "imperial" else "m"
            raise PlotError(f"--altitude {altitude:g} is outside the standard atmosphere, {lowest} to {highest} {unit}")
    grids = []
    if altitudes != [None] and block != "coefficients":  # once per condition, as docs/envelopes.md §5 asks
        print(
            f"stabcheck: {path}: warning: the {block} block is held as written at every altitude (SPEC section 5), "
            "so its boundaries do not move and are drawn once; write coefficients to see them move",
            file=sys.stderr,
        )
        altitudes = [None]
    for altitude in altitudes:
        ratio = 1.0
        if altitude is not None and block == "coefficients":
            ratio = density(altitude, result.aircraft.units) / condition.rho
        evaluate = factory(condition, *grid_keys, coefficients, ratio, config)
        characteristic = lm.polynomial_evaluator(condition, *grid_keys, coefficients, ratio)
        (x_low, x_high), (y_low, y_high) = x_range, y_range
        x_values, y_values = np.linspace(x_low, x_high, steps), np.linspace(y_low, y_high, steps)
        grid = lm.lateral_grid(evaluate, characteristic, x_values, y_values)
        grids.append((altitude, grid))
    records = [b for altitude, grid in grids for b in lm.boundaries(grid, altitude, spiral_limit)]
    data = {
        "aircraft": result.aircraft.name,
        "condition": condition.name,
        "units": result.aircraft.units,
        "x": x_path,
        "y": y_path,
        "x_range": [float(v) + 0.0 for v in x_range],
        "y_range": [float(v) + 0.0 for v in y_range],
        "point": [float(point[0]) + 0.0, float(point[1]) + 0.0],
        "boundaries": records,
    }
    return grids, data, spiral_limit


def map_files(paths, output: str | None = None, options: dict | None = None, evaluator=None) -> int:
    """``stabcheck map``: the notes' Fig. 5 for one file's condition, as a picture or (format json) as data.

    options: x, y (paths, see ``map_axes``), altitudes (list, file length unit), steps (grid size per
    axis, default 200), x_range, y_range, condition (index), format ("picture" | "json"), show, dpi,
    profile, config. JSON goes to stdout, or to ``output`` when it ends in .json. ``evaluator``: as for
    ``lateral_map_data``. Returns the exit code.
    """
    from stabcheck.plots import lateral_map as lm

    options = dict(options or {})
    as_json = options.get("format") == "json"
    try:
        paths = list(paths)
        if len(paths) != 1:
            raise PlotError(f"map takes one aircraft file, found {len(paths)}")
        if as_json:
            check_output(output or "-.json", suffixes=(".json",))
            require_contourpy()
        else:
            check_output(output, options.get("show", False))
            require_matplotlib(options.get("show", False))
        grids, data, spiral_limit = lateral_map_data(paths[0], options, evaluator)
        if as_json:
            text = json.dumps(data)
            if output:
                write_file(output, text + "\n", paths)
            else:
                print(text)
            return 0
        fig = new_figure((8, 5), options.get("show", False), options.get("dpi", 100))
        ax = fig.subplots()
        units = data["units"]
        lm.draw_lateral_map(
            ax,
            grids,
            tuple(data["point"]),
            axis_label(data["x"], units),
            axis_label(data["y"], units, negate=True),
            spiral_limit,
            records=data["boundaries"],
        )
        ax.set_title(f"{data['aircraft']} — {data['condition']}: lateral stability (notes Fig. 5)", fontsize=10)
        save(fig, output, options.get("show", False), paths)
    except PlotError as exc:
        print(f"stabcheck: {exc}", file=sys.stderr)
        return 2
    return 0


def axis_label(path: str, units: str, negate: bool = False) -> str:
    """An axis label with its unit: a coefficient [1/rad], a lateral derivative in the file's units.

    Lv, Nv [moment/(velocity)] = lbf s or N s; Yv [lbf s/ft or N s/m]; Lp, Lr, Np, Nr [moment/(rad/s)]
    = ft lbf s or N m s; Yp, Yr [force/(rad/s)] = lbf s or N s.
    """
    key = path.rpartition(".")[2]
    meaning = {
        "Nv": "weathercock stability ",
        "Cnb": "weathercock stability ",
        "Lv": "dihedral effect ",
        "Clb": "dihedral effect ",
    }.get(key, "")
    if path.startswith("coefficients"):
        unit = "1/rad"
    else:
        imperial = units == "imperial"
        if key[1] == "v":
            unit = ("lbf s/ft" if imperial else "N s/m") if key[0] == "Y" else ("lbf s" if imperial else "N s")
        else:
            unit = ("lbf s" if imperial else "N s") if key[0] == "Y" else ("ft lbf s" if imperial else "N m s")
    return f"{meaning}{'−' if negate else ''}{key} [{unit}]"
