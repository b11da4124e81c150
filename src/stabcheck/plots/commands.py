"""The picture commands behind ``stabcheck plot`` and ``stabcheck map`` (docs/output.md §7 and §9), and the HTML report.

One module per command, on what they share (``figures``: matplotlib on demand, figures, output
files, checked files): ``plot_command`` (``stabcheck plot``), ``map_command`` (``stabcheck map``),
``html_figures`` (the HTML report with its pole maps). Their public names are importable from here;
none of these modules imports matplotlib until a picture is drawn.
"""

from __future__ import annotations

from stabcheck.plots.figures import (
    INSTALL_HINT,
    KINDS,
    SUFFIXES,
    PlotError,
    check_output,
    checked_files,
    figure_title,
    new_figure,
    require_contourpy,
    require_matplotlib,
    save,
    svg_text,
)
from stabcheck.plots.html_figures import NO_FIGURES, drawn_limits, html_figures, html_report
from stabcheck.plots.map_command import COEFFICIENT_DERIVATIVES, axis_label, lateral_map_data, map_axes, map_files
from stabcheck.plots.plot_command import figure_for, plot_files

__all__ = [
    "COEFFICIENT_DERIVATIVES",
    "INSTALL_HINT",
    "KINDS",
    "NO_FIGURES",
    "SUFFIXES",
    "PlotError",
    "axis_label",
    "check_output",
    "checked_files",
    "drawn_limits",
    "figure_for",
    "figure_title",
    "html_figures",
    "html_report",
    "lateral_map_data",
    "map_axes",
    "map_files",
    "new_figure",
    "plot_files",
    "require_contourpy",
    "require_matplotlib",
    "save",
    "svg_text",
]
