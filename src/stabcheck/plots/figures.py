"""What the picture commands share: matplotlib on demand, figures, output files, checked files.

The only place that creates matplotlib's figure machinery (``matplotlib.figure.Figure``, drawn
with the Agg/SVG/PDF canvases, never a window unless ``show``); the plotting functions in
poles, lateral_map, mil_charts and responses only draw on the Axes they are given. matplotlib
is imported inside the functions, so importing this module stays light.
"""

from __future__ import annotations

import io
from pathlib import Path

from stabcheck.vocabulary import PICTURE_KINDS, PICTURE_SUFFIXES

INSTALL_HINT = "pip install 'stabcheck[plot]'"
SUFFIXES = PICTURE_SUFFIXES
KINDS = PICTURE_KINDS


class PlotError(Exception):
    """A picture that cannot be made: the message for stderr; exit code 2."""


def require_matplotlib(show: bool = False):
    """matplotlib, with the Agg backend unless ``show``; PlotError with the install line when it is missing."""
    try:
        import matplotlib
    except ImportError:
        raise PlotError(f"pictures need matplotlib, which is not installed; install it with: {INSTALL_HINT}") from None
    if not show:
        matplotlib.use("Agg")
    matplotlib.rcParams["svg.fonttype"] = "path"  # no font files referenced by an SVG
    matplotlib.rcParams["svg.hashsalt"] = "stabcheck"  # the same SVG for the same figure
    return matplotlib


def require_contourpy():
    """contourpy (matplotlib's contour generator, installed with it); PlotError with the install line if missing."""
    try:
        import contourpy
    except ImportError:
        raise PlotError(
            "the map's boundaries need contourpy, which comes with matplotlib and is not installed; "
            f"install it with: {INSTALL_HINT}"
        ) from None
    return contourpy


def new_figure(figsize, show: bool = False, dpi: float = 100):
    """A Figure: pyplot's (a window can be shown) when ``show``, else a bare Figure (no global state)."""
    if show:
        import matplotlib.pyplot as plt

        return plt.figure(figsize=figsize, dpi=dpi, layout="constrained")
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, dpi=dpi, layout="constrained")


def check_output(output: str | None, show: bool = False, suffixes=SUFFIXES) -> None:
    if output is None and not show:
        raise PlotError("give the picture's file with -o FILE (" + ", ".join(suffixes) + ") or --show")
    if output is not None and Path(output).suffix.lower() not in suffixes:
        raise PlotError(
            f"{output}: unknown picture format {Path(output).suffix or '(no suffix)'!r}; "
            f"expected one of {', '.join(suffixes)}"
        )


def write_file(output: str, data, inputs=()) -> None:
    """``data`` (bytes or text) written to ``output`` by io.safe_files.write_atomic, as every report is;
    PlotError "cannot write OUTPUT: reason" (exit 2) when it cannot be (a link, a FIFO, an input, a folder
    that is missing or not writable, a full disk)."""
    from stabcheck.io.safe_files import write_atomic

    try:
        write_atomic(output, data, inputs)
    except OSError as exc:
        raise PlotError(f"cannot write {output}: {exc.strerror or exc}") from None


def save(fig, output: str | None, show: bool = False, inputs=()) -> None:
    """Write ``fig`` by the suffix of ``output`` (png, svg, pdf) through ``write_file`` (rendered to bytes
    first, so a picture is written whole or not at all); show it in a window when asked."""
    if output is not None:
        buffer = io.BytesIO()
        fig.savefig(buffer, format=Path(output).suffix.lower()[1:], bbox_inches="tight")
        write_file(output, buffer.getvalue(), inputs)
    if show:
        import matplotlib.pyplot as plt

        plt.show()


def svg_text(fig) -> str:
    """The figure as an SVG document (text)."""
    buffer = io.StringIO()
    fig.savefig(buffer, format="svg", bbox_inches="tight")
    return buffer.getvalue()


def checked_files(paths, options: dict, profile: str | None = None):
    """The files checked with the options' profile (or ``profile``), Class and Category; PlotError if one cannot be."""
    from stabcheck.api import check

    config = options.get("config") if profile is None else None
    results = check(
        paths, profile or options.get("profile"), config, options.get("aircraft_class"), options.get("category")
    ).files
    errors = [r for r in results if r.error is not None]
    if errors:
        raise PlotError("\n".join(str(r.error) for r in errors))
    return results


def figure_title(result, condition) -> str:
    """ "AIRCRAFT — CONDITION": the title of a condition's picture."""
    return f"{result.aircraft.name} — {condition.analysis.condition.name}"
