"""Reports: the JSON document, the table, GitHub and JUnit formats (written to a file by io.safe_files.write_atomic).

Renderers only read findings (engine.FileResult, ConditionResult, rules.Check);
they compute nothing. ``FORMATS`` is the registry: a format's name (vocabulary.FORMATS)
and the module whose ``render_report(results, options) -> str`` writes it. The module
is imported only when its format is asked for, so `--format json` never imports rich.
To add a format: a module with ``render_report``, a line here, its name in vocabulary.FORMATS.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any

FORMATS = {
    "table": "stabcheck.report.table",
    "json": "stabcheck.report.json_report",
    "github": "stabcheck.report.github",
    "junit": "stabcheck.report.junit",
    "html": "stabcheck.report.html_format",
    "csv": "stabcheck.report.csv_report",
    "parquet": "stabcheck.report.parquet_report",  # needs pyarrow (the arrow extra); bytes, to a file only
}
# the formats that read a swept condition's grid points once, as they are made (envelope.results.Points.stream_parts),
# or only its summary (the table without --all-points): they take a grid of any size at flat memory
STREAMED_FORMATS = frozenset({"table", "json", "csv", "parquet"})
BINARY_FORMATS = frozenset({"parquet"})  # written as bytes: their module's sink takes bytes, never to a terminal


@dataclass(frozen=True, slots=True)
class RenderOptions:
    """How a report is written: the profile named in it, the table's optional parts, and where the table goes.

    ``console``: a rich Console to print the table to when it is a terminal; otherwise the table is text, of
    ``width`` columns, or never wrapped where ``width`` is None (a pipe, a file: docs/output.md §4.3).
    ``figures``: the HTML report's inline SVG figures (report.html.figure_key -> SVG text), drawn by the caller
    (plots.html_figures.html_figures), and ``notice``: the sentence the page shows when they are not drawn.
    """

    profile: str = "notes"
    nondimensional: bool = False
    shapes: bool = False
    width: int | None = None
    console: Any = None
    excluded: int = 0
    figures: Any = None
    notice: str | None = None
    transfer: bool = False
    all_points: bool = False  # the table shows every grid point of a swept or uncertain condition


SHIPPED_DEFAULTS = "shipped defaults"  # what the reports name when no configuration file was applied


def config_line(paths) -> str:
    """The line that names a file's configuration in the table and the HTML page: ``config: PATH`` (paths
    joined by ``, ``), or ``config: shipped defaults``."""
    return f"config: {', '.join(paths) if paths else SHIPPED_DEFAULTS}"


def applied_configs(results) -> list[str]:
    """The configuration files the run applied (engine.FileResult.config_files), each once, in order first met."""
    return list(dict.fromkeys(path for r in results for path in r.config_files))


def render(format_name: str, results, options: RenderOptions | None = None) -> str:
    """The report of ``results`` in ``format_name`` (a key of FORMATS) as text."""
    module = importlib.import_module(FORMATS[format_name])
    return module.render_report(results, options or RenderOptions())


def write_report(format_name: str, results, options: RenderOptions | None, sink) -> None:
    """The report of ``results`` in ``format_name`` written to ``sink`` (called with pieces of text, in order):
    piece by piece where the format's module has ``write_report(results, options, sink)`` (json, csv: a large
    sweep is never one string), else its whole text at once."""
    module = importlib.import_module(FORMATS[format_name])
    options = options or RenderOptions()
    if hasattr(module, "write_report"):
        module.write_report(results, options, sink)
    else:
        sink(module.render_report(results, options))
