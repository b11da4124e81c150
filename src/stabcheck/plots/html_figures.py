"""The HTML report (docs/output.md §4.2) with each condition's pole map inlined as SVG, and for a swept or
uncertain condition its loci or cloud of sampled roots (plots.envelope_figures).

The page is built by stabcheck.report.html.render_html from the JSON report; without matplotlib
it is written without figures and says so.
"""

from __future__ import annotations

from stabcheck.plots.figures import INSTALL_HINT, PlotError, figure_title, new_figure, require_matplotlib, svg_text


def drawn_limits(condition_result, limits: dict) -> dict:
    """The pole map's limits for one checked condition: ``limits``, overridden by the limit its own checks used.

    So the lines drawn are those the verdicts beside them were judged against (rule id -> limit [s]).
    """
    used = {c.rule: c.limit for c in condition_result.checks if c.rule in limits and c.limit is not None}
    return {**limits, **{rule: float(limit) for rule, limit in used.items()}}


NO_FIGURES = (
    f"The pole maps are not drawn: they need matplotlib, which is not installed (install it with: {INSTALL_HINT})."
)


def html_report(results, profile: str = "notes", options: dict | None = None) -> str:
    """The HTML report of checked files (stabcheck.report.html.render_html), with each condition's pole map
    (html_figures); without matplotlib the page is written without figures and says so (``NO_FIGURES``)."""
    from stabcheck.report import RenderOptions, render

    figures, notice = html_figures(results, options)
    return render("html", results, RenderOptions(profile, figures=figures, notice=notice))


def html_figures(results, options: dict | None = None) -> tuple[dict[tuple, str], str | None]:
    """The HTML report's figures (report.html.figure_key -> inline SVG) and the page's notice: each condition's
    pole map and, for a swept or uncertain condition, its loci or cloud; ``({}, NO_FIGURES)`` without matplotlib.

    ``options``: config (its rules' limits, else the shipped notes limits, each overridden by the limit the
    condition's checks used), dpi.
    """
    from stabcheck.report.html import figure_key

    options = dict(options or {})
    figures: dict[tuple, str] = {}
    try:
        require_matplotlib()
    except PlotError:
        return {}, NO_FIGURES
    from stabcheck.plots import poles
    from stabcheck.report.json_report import condition_dict

    config = options.get("config")
    limits = poles.notes_limits(config.rules if config is not None else None)
    for i, r in enumerate(results):
        for j, c in enumerate(r.conditions):
            fig = new_figure((6.5, 3.6), dpi=options.get("dpi", 80))
            ax = fig.subplots()
            poles.pole_map(ax, condition_dict(c), drawn_limits(c, limits))
            ax.set_title(figure_title(r, c), fontsize=9)
            figures[figure_key(i, j)] = svg_text(fig)
            if c.envelope is not None:
                figures.update(envelope_figure(r, c, drawn_limits(c, limits), options, (i, j)))
    return figures, None


HTML_CLOUD_SAMPLES = 1000  # the HTML's clouds re-draw fewer samples than ``stabcheck plot`` (and rasterise them)


def envelope_figure(result, condition_result, limits: dict, options: dict, at: tuple) -> dict:
    """{envelope_figure_key(*at): SVG, envelope_caption_key(*at): caption}, ``at`` = (file index, condition
    index): a swept condition's loci or an uncertain one's
    cloud (plots.envelope_figures.draw_envelope). A cloud's markers are rasterised inside the SVG (an embedded
    PNG, still inline: thousands of vector markers would make the page megabytes); the boundaries stay vector."""
    from stabcheck.plots.envelope_figures import draw_envelope
    from stabcheck.report.html import envelope_caption_key, envelope_figure_key

    fig = new_figure((7.0, 4.0), dpi=options.get("dpi", 80))
    ax = fig.subplots()
    config = options.get("config")
    drawn = draw_envelope(
        ax,
        result.path,
        condition_result,
        result.aircraft.units,
        limits,
        {
            "config": config,
            "aircraft_class": result.aircraft.aircraft_class,
            "cloud_samples": options.get("cloud_samples", HTML_CLOUD_SAMPLES),
        },
    )
    if drawn["kind"] == "cloud":
        for collection in drawn["collections"].values():
            collection.set_rasterized(True)
    ax.set_title(f"{figure_title(result, condition_result)}\n{drawn['caption']}", fontsize=8)
    return {envelope_figure_key(*at): svg_text(fig), envelope_caption_key(*at): drawn["caption"]}
