"""``--format html``: one self-contained HTML page, the CI artifact a reviewer opens (docs/output.md §7).

The page itself is built by stabcheck.report.html.render_html from the JSON report; the pole maps are drawn
by the caller (the command: plots.html_figures.html_figures, as inline SVG when matplotlib is installed) and
handed in with the options, so reports never import the pictures. The check's exit code is not this module's
concern: the command keeps it.
"""

from __future__ import annotations


def render_report(results, options) -> str:
    """The HTML report of ``results`` (engine.FileResult) under ``options.profile`` (report.RenderOptions), with
    ``options.figures`` inlined (none given: the page without figures, saying ``options.notice`` if set)."""
    from stabcheck.report.html import render_html
    from stabcheck.report.json_report import json_report

    return render_html(json_report(results, options.profile), options.figures or {}, notice=options.notice)
