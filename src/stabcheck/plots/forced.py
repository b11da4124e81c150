"""``stabcheck plot --kind response --input ...``: the response from trim to control inputs (docs/output.md §7).

The series come from physics.forced_response (exact zero-order hold) on A, B of physics.statespace; the
motions drawn are those a given surface acts on. ``--format csv|json`` writes the series instead of a picture.
"""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np

from stabcheck.physics import forced_response, statespace
from stabcheck.plots import responses
from stabcheck.plots.figures import PlotError

SAMPLES = 600  # at least, over the span
MAX_SAMPLES = 10000
FASTEST = 0.2  # [-] the step is at most this fraction of the fastest root's time 1/|lambda|


def samples(A, span: float) -> int:
    """Times over ``span`` [s]: SAMPLES, or more (up to MAX_SAMPLES) so that a step is at most FASTEST x 1/|lambda|
    of A's fastest root (a slow mode's span still draws the fast ones' first seconds)."""
    fastest = float(np.max(np.abs(np.linalg.eigvals(np.asarray(A, float))), initial=0.0))
    wanted = math.ceil(span * fastest / FASTEST) + 1 if fastest > 0 else SAMPLES
    return int(min(max(SAMPLES, wanted), MAX_SAMPLES))


def forced_series(
    result, condition_result, number: int, specs, span: float | None, common: bool = False, cap: float = 300.0
) -> dict:
    """{"t", "inputs" (ControlInputs), "V", "motions": [{"motion", "t", "inputs", "states", "units", "x" (state
    units), "drawn" (drawn units), "divergent"}]} of the ``--input`` specs applied from trim to
    ``condition_result`` (the file's ``number``-th, 1-based).

    PlotError naming the file's surfaces on a bad spec or an unknown surface, or the reason when the file has
    none.
    Each motion has its own times "t" over ``span`` [s] or its ``responses.time_span``; with ``common`` the
    longest of these for all (the series' "t", for a table of columns).
    """
    condition = condition_result.analysis.condition
    where = f"{result.path}: condition {number}"
    known = [s.name for s in condition.controls]
    if not known:
        raise PlotError(f"{where} has no control surfaces (no controls: block), so --input has nothing to deflect")
    try:
        inputs = [forced_response.parse_input(s) for s in specs]
    except ValueError as exc:
        raise PlotError(f"{exc}; {where} has the surfaces {', '.join(known)}") from None
    unknown = sorted({i.surface for i in inputs} - set(known))
    if unknown:
        raise PlotError(f"{where}: no control surface {', '.join(unknown)}; the file has {', '.join(known)}")
    units = result.aircraft.units
    chosen = {i.surface for i in inputs}
    systems = {m: s for m, s in statespace.systems(condition, units).items() if chosen & set(s["inputs"])}
    if not systems:
        raise PlotError(f"{where}: {', '.join(sorted(chosen))} acts on no motion the file gives")
    surfaces = {c.name: c for c in condition.controls}
    _within_travel(where, inputs, surfaces)
    delays = {name: c.delay or 0.0 for name, c in surfaces.items()}
    spans = {m: span or responses.time_span(np.linalg.eigvals(s["A"]), cap=cap) for m, s in systems.items()}
    if common:
        spans = dict.fromkeys(spans, max(spans.values()))
    breaks = forced_response.breakpoints(inputs, delays)
    motions = []
    for motion, s in systems.items():
        t = np.linspace(0.0, spans[motion], max(samples(x["A"], spans[motion]) for x in systems.values()))
        u = forced_response.input_function(inputs, s["inputs"], delays)
        A, B = forced_response.actuated(s["A"], s["B"], [surfaces[name].lag for name in s["inputs"]])
        x = forced_response.forced_response(A, B, t, u, breaks)[:, : len(s["states"])]
        motions.append(
            {
                "motion": motion,
                "t": t,
                "inputs": [i for i in inputs if i.surface in s["inputs"]],
                "states": s["states"],
                "units": responses.state_units(s["states"], units),
                "x": x,
                "drawn": x * responses.display_scale(s["states"])[None, :],
                "divergent": bool(np.any(np.linalg.eigvals(s["A"]).real > 0)),
            }
        )
    return {"t": motions[0]["t"], "inputs": inputs, "motions": motions, "V": condition.V}


def _within_travel(where: str, inputs, surfaces: dict) -> None:
    """PlotError when the inputs command a surface past its ``max`` (the sum of its inputs at any time): the
    linear model says nothing of a deflection the surface cannot make."""
    for name, control in surfaces.items():
        mine = [i for i in inputs if i.surface == name]
        if not mine or control.max is None:
            continue
        times = sorted({b for i in mine for b in i.breakpoints()})
        commanded = [math.degrees(sum(i.value(t) for i in mine)) for t in times]
        low, high = min(commanded), max(commanded)
        limit_low, limit_high = control.max
        if low < limit_low - 1e-9 or high > limit_high + 1e-9:
            worst = low if low < limit_low - 1e-9 else high
            raise PlotError(
                f"{where}: --input commands {name} to {worst:g} deg, past its max [{limit_low:g}, {limit_high:g}] "
                "deg; the linear model says nothing of a deflection the surface cannot make"
            )


def input_text(inputs) -> str:
    """The inputs in words, e.g. "elevator step -1 deg + aileron pulse 1 s 2 deg"."""
    return " + ".join(
        f"{i.surface} {i.shape}{'' if i.duration is None else f' {i.duration:g} s'} {i.degrees:g} deg" for i in inputs
    )


def forced_figure(result, condition_result, series: dict, options: dict):
    """One row of panels per motion forced, one panel per state (drawn units, responses.draw_forced)."""
    from stabcheck.plots.figures import figure_title, new_figure

    motions = series["motions"]
    fig = new_figure((12.5, 2.6 * len(motions) + 0.6), options.get("show", False), options.get("dpi", 100))
    rows = np.atleast_1d(fig.subfigures(len(motions), 1))
    drawn = []
    for panel, m in zip(rows, motions, strict=True):
        row = list(panel.subplots(1, len(m["states"])))
        label = input_text(m["inputs"])
        drawn.append(
            responses.draw_forced(row, m["states"], m["units"], m["t"], m["drawn"], series["V"], m["divergent"], label)
        )
        panel.suptitle(f"{m['motion']} motion from trim: {label}", fontsize=9, x=0.01, ha="left")
    fig.suptitle(figure_title(result, condition_result), fontsize=10)
    return fig, drawn


def _columns(series: dict) -> list:
    """[(name, unit, values)]: t [s], then each forced motion's states in drawn units."""
    columns = [("t", "s", series["t"])]
    for m in series["motions"]:
        columns += [(s, m["units"][s], m["drawn"][:, i]) for i, s in enumerate(m["states"])]
    return columns


def series_csv(series: dict) -> str:
    """CSV: a header "t [s],u [ft/s],...,theta [deg]" and one row per time."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    columns = _columns(series)
    writer.writerow([f"{name} [{unit}]" for name, unit, _ in columns])
    for k in range(len(series["t"])):
        writer.writerow([repr(float(values[k])) for _, _, values in columns])
    return buffer.getvalue()


def series_json(series: dict, result, condition_result) -> str:
    """JSON: {"aircraft", "condition", "inputs": [{surface, shape, degrees, duration}], "columns": [{name, unit}],
    "series": {name: [values]}}."""
    columns = _columns(series)
    document = {
        "aircraft": result.aircraft.name,
        "condition": condition_result.analysis.condition.name,
        "inputs": [
            {"surface": i.surface, "shape": i.shape, "degrees": i.degrees, "duration": i.duration}
            for i in series["inputs"]
        ],
        "columns": [{"name": name, "unit": unit} for name, unit, _ in columns],
        "series": {name: [float(v) if math.isfinite(v) else None for v in values] for name, _, values in columns},
    }
    return json.dumps(document, indent=2) + "\n"
