"""The lateral stability map of the lecture notes' Fig. 5: weathercock stability against dihedral effect.

On a grid over two parameters (by default Nv [force/velocity] and Lv [moment/velocity],
or the coefficients Cnb and Clb [1/rad]) the exact Dutch-roll real part and the exact
spiral root are evaluated through the stacked engine (``stack_evaluator``: the grid as one
ConditionStack, batch.evaluate_stack, the modes as the engine names them), and the
boundaries contoured (contourpy, matplotlib's contour generator):

- Dutch roll neutral: Re lambda_dr = 0 (above it, at large -Lv, the Dutch roll diverges);
- spiral neutral: lambda_s = 0 (below it, at large Nv, the spiral diverges);
- spiral time to double = T2_min: lambda_s = ln 2 / T2_min [1/s] (T2_min = 20 s, notes §1.5).

The regions are named as in the notes' figure: "Dutch roll unstable", "all lateral
modes stable", "spiral unstable" (lecture notes section 1.6, Fig. 5). The computation
(``lateral_grid``, ``boundaries``) needs no drawing; ``draw_lateral_map`` draws.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stabcheck.vocabulary import DUTCH_ROLL, LABEL, ROLL_SPIRAL, SPIRAL

DUTCH_UNSTABLE = "Dutch roll unstable"
ALL_STABLE = "all lateral modes stable"
SPIRAL_UNSTABLE = "spiral unstable"
BOTH_UNSTABLE = "Dutch roll and spiral unstable"


@dataclass(frozen=True, slots=True)
class LateralGrid:
    """The exact lateral roots' summary on a grid: x (nx,), y (ny,), and (ny, nx) arrays [1/s]."""

    x: np.ndarray
    y: np.ndarray
    dutch_sigma: np.ndarray
    spiral_lambda: np.ndarray


def lateral_grid(evaluate, x_values, y_values) -> LateralGrid:
    """Evaluate the Dutch-roll real part and the spiral root on the grid x_values x y_values.

    ``evaluate(x_grid, y_grid) -> (dutch_sigma, spiral_lambda)`` takes two (ny, nx) arrays
    of parameter values and returns two arrays of that shape [1/s].
    """
    x, y = np.asarray(x_values, float), np.asarray(y_values, float)
    x_grid, y_grid = np.meshgrid(x, y)
    dutch, spiral = evaluate(x_grid, y_grid)
    return LateralGrid(x, y, np.asarray(dutch, float), np.asarray(spiral, float))


def time_to_double_kind(limit: float) -> str:
    """The JSON ``kind`` of the spiral's time-to-double boundary, e.g. ``time-to-double-20s``."""
    return f"time-to-double-{limit:g}s"


def _lines(x, y, z, level: float) -> list:
    import contourpy

    generator = contourpy.contour_generator(x, y, np.ma.masked_invalid(z), line_type=contourpy.LineType.Separate)
    return [np.asarray(line, float) for line in generator.lines(level) if len(line) >= 2]


def boundaries(grid: LateralGrid, altitude: float | None = None, spiral_limit: float = 20.0) -> list[dict]:
    """The map's boundary polylines, as docs/output.md §7's JSON records.

    Returns [{"mode": "dutch_roll" | "spiral", "kind": "neutral" | "time-to-double-20s",
    "altitude": altitude, "points": [[x, y], ...]}], one record per polyline, in the grid's
    parameter values. ``spiral_limit``: the spiral's least time to double T2_min [s]; its line is
    lambda_s = ln 2 / T2_min.
    """
    wanted = (
        (DUTCH_ROLL, "neutral", grid.dutch_sigma, 0.0),
        (SPIRAL, "neutral", grid.spiral_lambda, 0.0),
        (SPIRAL, time_to_double_kind(spiral_limit), grid.spiral_lambda, math.log(2.0) / spiral_limit),
    )
    out = []
    for mode, kind, z, level in wanted:
        for line in _lines(grid.x, grid.y, z, level):
            out.append({"mode": mode, "kind": kind, "altitude": altitude, "points": line.tolist()})
    return out


def region(dutch_sigma: float, spiral_lambda: float) -> str:
    """The notes' Fig. 5 region of one point: which lateral modes diverge (Re lambda > 0)."""
    dutch, spiral = dutch_sigma > 0, spiral_lambda > 0
    if dutch and spiral:
        return BOTH_UNSTABLE
    return DUTCH_UNSTABLE if dutch else SPIRAL_UNSTABLE if spiral else ALL_STABLE


# Lateral coefficient -> (dimensional derivative, power n of b, factor): the derivative is
# factor x (rho V S / 2) x b^n x the coefficient (io/forms.coefficients_lateral; Etkin & Reid 1996 Table 4.5).
COEFFICIENT_DERIVATIVES = {
    "CYb": ("Yv", 0, 1.0),
    "CYp": ("Yp", 1, 0.5),
    "CYr": ("Yr", 1, 0.5),
    "Clb": ("Lv", 1, 1.0),
    "Clp": ("Lp", 2, 0.5),
    "Clr": ("Lr", 2, 0.5),
    "Cnb": ("Nv", 1, 1.0),
    "Cnp": ("Np", 2, 0.5),
    "Cnr": ("Nr", 2, 0.5),
}


def coefficients_of(condition) -> dict:
    """The lateral coefficients [-] a coefficients block gave, from the condition's dimensional derivatives:
    the inverse of io/forms.coefficients_lateral at the condition's rho, V, S, b (exact to rounding)."""
    h = condition.rho * condition.V * condition.reference.S / 2
    return {
        coefficient: condition.lateral[derivative] / (h * half * condition.reference.b**power)
        for coefficient, (derivative, power, half) in COEFFICIENT_DERIVATIVES.items()
    }


def lateral_stack(
    condition, x_key: str, y_key: str, x_values, y_values, coefficients: bool = False, density_ratio: float = 1.0
):
    """A physics.stack.ConditionStack of the condition's lateral motion, one row per (x, y) value.

    ``coefficients`` False: ``x_key``, ``y_key`` are lateral derivatives (vocabulary.LATERAL_KEYS) set to the
    values, every other derivative held as written (docs/envelopes.md §5). True: they are lateral coefficients
    (COEFFICIENT_DERIVATIVES) and each row's whole dimensional set is recomputed from the coefficients by
    io/forms.coefficients_lateral at rho = density_ratio x the condition's rho (a coefficients block at another
    altitude, docs/envelopes.md §5). The longitudinal motion is left out (the map reads lateral modes only).
    """
    from stabcheck.io.forms import coefficients_lateral
    from stabcheck.physics.stack import ConditionStack
    from stabcheck.vocabulary import LATERAL, LATERAL_KEYS

    c, mass, ref = condition, condition.mass, condition.reference
    x, y = np.asarray(x_values, float).reshape(-1), np.asarray(y_values, float).reshape(-1)
    rho = c.rho * density_ratio
    if coefficients:
        base = coefficients_of(c)
        rows = [
            coefficients_lateral({**base, x_key: xi, y_key: yi}, rho, c.V, ref.S, ref.b)
            for xi, yi in zip(x, y, strict=True)
        ]
        lateral = {k: np.array([row[k] for row in rows]) for k in LATERAL_KEYS}
    else:
        if density_ratio != 1.0:
            raise ValueError("dimensional derivatives are held as written: density_ratio must be 1")
        lateral = {k: np.full(x.shape, float(v)) for k, v in c.lateral.items()}
        lateral[x_key], lateral[y_key] = x.copy(), y.copy()
    flight = {
        "V": c.V,
        "rho": rho,
        "g": c.g,
        "CL": c.CL,
        "alpha0": c.alpha0,
        "gamma0": c.gamma0,
        "m": mass.m,
        "A": mass.A,
        "B": mass.B,
        "C": mass.C,
        "E": mass.E,
        "S": ref.S,
        "c": ref.c,
        "b": ref.b,
        "CLa": c.CLa,
    }
    flight = {k: (np.nan if v is None else v) for k, v in flight.items()}
    return ConditionStack.from_arrays({LATERAL: lateral}, **flight)


def stack_evaluator(
    condition, x_key: str = "Nv", y_key: str = "Lv", coefficients: bool = False, density_ratio: float = 1.0, config=None
):
    """``evaluate(x_grid, y_grid) -> (dutch_sigma, spiral_lambda)`` [1/s] for ``lateral_grid``, through the
    stacked engine: the grid as one ConditionStack (``lateral_stack``), batch.evaluate_stack, and the real
    parts of the modes as the engine names them (physics.identification.identify: the same naming as every check).

    ``dutch_sigma``: StackResult.modes["dutch_roll"]["sigma"], the Dutch roll's largest real part; NaN where
    no Dutch roll is identified (those cells draw no boundary). ``spiral_lambda``: the spiral's root
    (modes["spiral"]["sigma"]); where the roll and spiral have joined into a roll-spiral oscillation the
    pair's real part (modes["roll_spiral"]["sigma"]), as spiral-time-to-double judges that pair (docs/physics.md
    §1.6) — so the spiral boundaries there mark where the coupled oscillation becomes neutral or
    doubles in T2_min; NaN where neither is identified. ``config``: the rules run with the naming (the
    real parts do not depend on it; default the shipped ``notes``).
    """
    from stabcheck import batch
    from stabcheck.vocabulary import DUTCH_ROLL, SPIRAL

    def evaluate(x_grid, y_grid):
        shape = np.shape(x_grid)
        stack = lateral_stack(
            condition, x_key, y_key, x_grid, np.broadcast_to(y_grid, shape), coefficients, density_ratio
        )
        modes = batch.evaluate_stack(stack, config).modes
        dutch = np.where(modes[DUTCH_ROLL]["found"], modes[DUTCH_ROLL]["sigma"], np.nan)
        spiral = np.where(
            modes[SPIRAL]["found"],
            modes[SPIRAL]["sigma"],
            np.where(modes[ROLL_SPIRAL]["found"], modes[ROLL_SPIRAL]["sigma"], np.nan),
        )
        return dutch.reshape(shape), spiral.reshape(shape)

    return evaluate


def default_ranges(x0: float, y0: float, evaluate, factor: float = 3.0, steps: int = 41) -> tuple:
    """x and y ranges about the aircraft's point (x0, y0) that show both neutral boundaries, if found.

    Starts at [0, factor x0] by [factor y0, 0] (y is Lv or Clb, negative for a stable dihedral
    effect) and widens up to four times until the Dutch-roll and the spiral neutral lines both
    cross the grid.
    """
    for _ in range(5):
        x_range = (0.0, factor * x0) if x0 > 0 else (factor * x0, -factor * x0)
        y_range = (factor * y0, 0.0) if y0 < 0 else (-factor * abs(y0), factor * abs(y0))
        grid = lateral_grid(evaluate, np.linspace(*x_range, steps), np.linspace(*y_range, steps))
        found = {b["mode"] for b in boundaries(grid) if b["kind"] == "neutral"}
        if found == {DUTCH_ROLL, SPIRAL}:
            break
        factor *= 2
    return x_range, y_range


def draw_lateral_map(
    ax, grids: list, point: tuple, x_label: str, y_label: str, spiral_limit: float = 20.0, negate_y: bool = True
) -> dict:
    """Draw the notes' Fig. 5 from one grid per altitude: boundaries, labelled regions, the aircraft.

    Parameters
    ----------
    grids : [(altitude or None, LateralGrid)], one set of boundaries each (line style by altitude).
    point : the aircraft's (x0, y0) in the grid's parameter values.
    x_label, y_label : axis labels with units (the y label of the plotted quantity, e.g. "−Lv [lbf s/ft]").
    negate_y : plot -y upwards, as the notes plot the dihedral effect -Lv.

    Returns {"boundaries": the records drawn (``boundaries``), "regions": {label: (x, y)} where each
    region label was written (parameter values), "point": point, "point_region": region label}.
    """
    sign = -1.0 if negate_y else 1.0
    styles = ("-", "--", "-.", ":")
    drawn, labels = [], {}
    colours = {(DUTCH_ROLL, "neutral"): "tab:red", (SPIRAL, "neutral"): "tab:blue"}
    for i, (altitude, grid) in enumerate(grids):
        style = styles[i % len(styles)]
        suffix = "" if altitude is None else f", altitude {altitude:g}"
        for boundary in boundaries(grid, altitude, spiral_limit):
            xy = np.asarray(boundary["points"])
            colour = colours.get((boundary["mode"], boundary["kind"]), "tab:purple")
            name = f"{LABEL[boundary['mode']]} neutral"
            if boundary["kind"] != "neutral":
                name = f"spiral doubles in {spiral_limit:g} s"
            legend = f"{name}{suffix}"
            first = legend not in labels
            labels[legend] = True
            ax.plot(
                xy[:, 0], sign * xy[:, 1], color=colour, linestyle=style, linewidth=1.4, label=legend if first else None
            )
            drawn.append(boundary)
    # Region labels at the grid cell deepest inside each region of the first grid.
    _, grid0 = grids[0]
    x_grid, y_grid = np.meshgrid(grid0.x, grid0.y)
    regions = np.vectorize(region)(grid0.dutch_sigma, grid0.spiral_lambda)
    placed = {}
    for label in (DUTCH_UNSTABLE, ALL_STABLE, SPIRAL_UNSTABLE, BOTH_UNSTABLE):
        inside = regions == label
        if not inside.any():
            continue
        from scipy import ndimage

        depth = ndimage.distance_transform_edt(np.pad(inside, 1, constant_values=False))[1:-1, 1:-1]
        row, column = np.unravel_index(np.argmax(depth), depth.shape)
        placed[label] = (float(x_grid[row, column]), float(y_grid[row, column]))
        ax.text(
            x_grid[row, column],
            sign * y_grid[row, column],
            label,
            ha="center",
            va="center",
            fontsize=8,
            bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "0.7", "alpha": 0.85},
        )
    ax.contourf(
        grid0.x,
        sign * grid0.y,
        (grid0.dutch_sigma > 0).astype(float) - (grid0.spiral_lambda > 0),
        levels=[-1.5, -0.5, 0.5, 1.5],
        colors=["#dde8f5", "white", "#f5dddd"],
        alpha=0.8,
        zorder=0,
    )
    ax.plot(
        [point[0]],
        [sign * point[1]],
        marker="*",
        markersize=13,
        color="black",
        markerfacecolor="gold",
        linestyle="none",
        label="aircraft",
        zorder=5,
    )
    ax.set_xlim(grid0.x.min(), grid0.x.max())
    ax.set_ylim(*sorted((sign * grid0.y.min(), sign * grid0.y.max())))
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    return {"boundaries": drawn, "regions": placed, "point": point, "point_region": _point_region(grid0, point)}


def _point_region(grid: LateralGrid, point: tuple) -> str:
    """The region of the grid cell nearest the aircraft's point."""
    i = int(np.argmin(np.abs(grid.x - point[0])))
    j = int(np.argmin(np.abs(grid.y - point[1])))
    return region(grid.dutch_sigma[j, i], grid.spiral_lambda[j, i])
