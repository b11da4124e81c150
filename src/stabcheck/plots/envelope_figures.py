"""Pole maps of swept and uncertain conditions (docs/envelopes.md §5 and docs/output.md §7): a sweep's loci, an
uncertainty run's cloud.

- **Sweep** (``sweep_loci``, ``sweep_colouring``): every grid point's exact roots per mode, read from the
  envelope.results.EnvelopeResult the engine attached to the condition (``PointResult.modes[m].exact``),
  coloured by one swept value (the first axis unless ``color_by`` names another; the colour bar's label
  says which and names the other swept axes, whose points share the colours).
- **Uncertainty** (``cloud_roots``): the Monte Carlo keeps only counts and the worst samples, not the roots,
  so the cloud is a *bounded re-draw*: the first ``ceil(limit / P)`` samples (default limit CLOUD_SAMPLES)
  of the run's own seeded stream (envelope.sampling.draw_chunk: the sampling scheme makes the first n
  samples of any chunking the same numbers) at each of the P grid points, built with
  ``envelope.points.point_condition`` as the run builds them and analysed with engine.check_conditions. The cloud shows
  where those samples' exact roots lie, per mode; it is a picture of the spread, not the run's P(pass),
  which counts every sample. Samples that are not a valid condition, or whose equations cannot be solved,
  have no roots and are counted in ``skipped``.

Nothing here imports matplotlib; ``draw_envelope`` draws with poles.sweep_map / poles.cloud_map on the
``ax`` it is given.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stabcheck.plots.figures import PlotError

CLOUD_SAMPLES = 2000  # samples re-drawn for a cloud, over all grid points

# The unit of a swept path in the file's units (docs/file-format.md §2): SI, imperial.
_PATH_UNITS = {
    "V": ("m/s", "ft/s"),
    "altitude": ("m", "ft"),
    "rho": ("kg/m³", "slug/ft³"),
    "g": ("m/s²", "ft/s²"),
    "alpha0": ("deg", "deg"),
    "gamma0": ("deg", "deg"),
    "CL": ("-", "-"),
    "mass.m": ("kg", "slug"),
    "mass.W": ("N", "lbf"),
    "mass.A": ("kg m²", "slug ft²"),
    "mass.B": ("kg m²", "slug ft²"),
    "mass.C": ("kg m²", "slug ft²"),
    "mass.E": ("kg m²", "slug ft²"),
}


def path_label(path: str, units: str) -> str:
    """A swept path with its unit: "V [ft/s]", "coefficients.Cnb [-]"; a dimensional derivative has no unit here."""
    if path.startswith("coefficients."):
        return f"{path} [-]"
    unit = _PATH_UNITS.get(path)
    return path if unit is None else f"{path} [{unit[units == 'imperial']}]"


def sweep_colouring(envelope, units: str, color_by: str | None = None) -> tuple[str, np.ndarray, str]:
    """(path, values (P,), colour bar label): the swept value each grid point is coloured by.

    ``color_by``: a swept path (default the first axis); PlotError if the condition does not sweep it.
    With several axes the label says "colour: PATH [unit]; also swept: ..." so a reader knows that points
    of one colour differ in the other axes.
    """
    paths = [path for path, _ in envelope.axes]
    if not paths:
        raise PlotError("the condition is not swept: there is no value to colour by")
    path = color_by or paths[0]
    if path not in paths:
        raise PlotError(f"--color-by {path!r}: the condition sweeps {', '.join(paths)}")
    values = np.array([p.values[path] for p in envelope.points], float)
    label = path_label(path, units)
    others = [p for p in paths if p != path]
    if others:
        label = f"colour: {label}; also swept: {', '.join(others)}"
    return path, values, label


def _padded(rows: list, width: int) -> np.ndarray:
    out = np.full((len(rows), width), np.nan + 0j)
    for i, roots in enumerate(rows):
        out[i, : len(roots)] = roots
    return out


def _stack_by_mode(per_row: list[dict]) -> dict:
    """[{mode: roots}] -> {mode: complex (len(per_row), k)}, NaN where a row lacks the mode (or a root)."""
    names = list(dict.fromkeys(name for row in per_row for name in row))
    out = {}
    for name in names:
        rows = [row.get(name, ()) for row in per_row]
        out[name] = _padded(rows, max(len(r) for r in rows))
    return out


def sweep_loci(envelope) -> dict:
    """{mode: complex (P, k)} [1/s]: each mode's exact roots at each grid point, in grid order.

    A point that could not be evaluated (``problem``) or lacks a mode has NaN there (not drawn).
    """
    per_point = [
        {
            name: tuple(mode.exact.eigenvalues)
            for name, mode in point.modes.items()
            if mode.exact is not None and mode.exact.eigenvalues
        }
        for point in envelope.points
    ]
    return _stack_by_mode(per_point)


@dataclass(frozen=True, slots=True)
class Cloud:
    """The re-drawn samples' exact roots: ``roots`` {mode: complex (n, k)} [1/s], ``samples`` per grid point,
    ``points`` grid points, ``evaluated`` conditions analysed, ``skipped`` samples without roots, ``seed``."""

    roots: dict
    samples: int
    points: int
    evaluated: int
    skipped: int
    seed: int


def cloud_roots(filename: str, condition, config=None, grading=None, limit: int = CLOUD_SAMPLES) -> Cloud:
    """The bounded re-draw of an uncertain condition's samples (see the module docstring) and their roots.

    ``condition``: a model.FlightCondition with ``envelope.envelope.uncertainty``; ``limit``: samples over
    all grid points (at least one per point, at most the run's ``samples`` per point).
    """
    from stabcheck import batch
    from stabcheck.envelope.grid import apply_point, grid_chunk
    from stabcheck.envelope.points import point_condition
    from stabcheck.envelope.sampling import draw_chunk
    from stabcheck.io.aircraft_file import InputError
    from stabcheck.io.envelope_paths import Context, nominal_values

    source = condition.envelope
    sweep, spec = source.envelope.sweep, source.envelope.uncertainty
    if spec is None:
        raise PlotError(f"condition {condition.name!r} has no uncertainty: there are no samples to draw")
    swept = sweep.names if sweep else ()
    grid = grid_chunk(sweep, 0, sweep.size) if sweep else np.zeros((1, 0))
    per_point = min(spec.samples, max(1, math.ceil(limit / len(grid))))
    context = Context(source.units, source.mass, source.reference)
    built, skipped = [], 0
    for row in grid:
        nominal = nominal_values(apply_point(source.mapping, swept, row), spec.names, context)
        drawn, _ = draw_chunk(spec, nominal, spec.seed, 0, per_point)
        x = np.column_stack([drawn[n] for n in spec.names])
        for sample in np.column_stack([np.broadcast_to(row, (len(x), len(row))), x]):
            try:
                built.append(point_condition(condition, (*swept, *spec.names), sample, filename))
            except InputError:
                skipped += 1
    per_row = []
    for result in batch.check_conditions(built, config, grading):
        if result.failure is not None:
            skipped += 1
            continue
        per_row.append(
            {
                name: tuple(mode.exact.eigenvalues)
                for name, mode in result.modes.items()
                if mode.exact is not None and mode.exact.eigenvalues
            }
        )
    return Cloud(_stack_by_mode(per_row), per_point, len(grid), len(built), skipped, spec.seed)


def draw_envelope(ax, filename: str, condition_result, units: str, limits: dict, options: dict) -> dict:
    """The pole map of a swept or uncertain condition on ``ax``: the cloud when it is uncertain, else the loci.

    Returns poles.cloud_map's or poles.sweep_map's dict with ``kind`` ("cloud" | "sweep") and, for a cloud,
    ``cloud`` (the Cloud drawn), for a sweep ``color_by`` (the path) and ``values`` (P,).
    ``options``: config, aircraft_class, category, color_by, cloud_samples.
    """
    from stabcheck.plots import poles

    envelope = condition_result.envelope
    condition = condition_result.analysis.condition
    if envelope.parameters:
        from stabcheck.rules import Grading

        config = options.get("config")
        grading = Grading(
            options.get("aircraft_class"),
            options.get("category") or condition.category,
            config.required_level if config is not None else 1,
        )
        cloud = cloud_roots(filename, condition, config, grading, options.get("cloud_samples") or CLOUD_SAMPLES)
        drawn = poles.cloud_map(ax, cloud.roots, limits)
        n = cloud.samples * cloud.points
        where = "" if cloud.points == 1 else f" at each of {cloud.points} grid points"
        drawn["caption"] = (
            f"cloud of {drawn['count']} exact roots: the first {cloud.samples} of the run's "
            f"{envelope.samples} samples (seed {cloud.seed}){where}, {n - cloud.skipped} "
            "analysed"
        )
        return {**drawn, "kind": "cloud", "cloud": cloud}
    path, values, label = sweep_colouring(envelope, units, options.get("color_by"))
    drawn = poles.sweep_map(ax, sweep_loci(envelope), values, label, limits)
    drawn["caption"] = f"loci over {len(envelope.points)} grid points, coloured by {path}"
    return {**drawn, "kind": "sweep", "color_by": path, "values": values}
