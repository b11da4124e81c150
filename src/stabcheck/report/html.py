"""The JSON report as one self-contained HTML page (docs/output.md §7): the CI artifact a reviewer opens.

No network, no scripts, no external fonts or stylesheets: one file with an inline
stylesheet and each condition's figures as inline SVG. A swept or uncertain condition
(docs/envelopes.md §5) adds its failed grid points, P(pass) per rule with the 95 % Wilson interval
(at the grid point of least P), the worst case per rule, and its loci or cloud, failures first.
Readable without JavaScript; PASS and FAIL are written as text as well as coloured. Every name from the input is
escaped (html.escape). Pure string building: no matplotlib here, the figures are
passed in as SVG text.
"""

from __future__ import annotations

import html
import math
import re

from stabcheck.envelope.results import ALL_RULES
from stabcheck.report import config_line
from stabcheck.report.numbers import (
    FOOTNOTE,
    UNDAMPED_AT_ORDER,
    controls_line,
    doubling_text,
    margin_text,
    mode_time,
    roots_text,
    shown,
)
from stabcheck.vocabulary import ASCII_LABEL, SPIRAL

MODE_LABELS = ASCII_LABEL
STYLE = """
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 70em; }
h1 { font-size: 1.4em; } h2 { font-size: 1.2em; border-bottom: 1px solid #ccc; } h3 { font-size: 1.05em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.verdict { font-weight: bold; padding: 0.1em 0.4em; border-radius: 0.2em; }
.pass { background: #d7f0d7; color: #14561a; }
.fail { background: #f8d4d4; color: #8a1111; }
.na { background: #eee; color: #555; }
.summary { font-size: 1.1em; margin: 0.5em 0 1em; }
figure { margin: 0.5em 0; } figure svg { max-width: 100%; height: auto; }
.warning { color: #7a4b00; }
.notice { border: 1px solid #d9b44a; background: #fff6d6; padding: 0.4em 0.6em; }
"""


def figure_key(file_index: int, condition_index: int) -> tuple:
    """The key of a condition's pole map in ``render_html``'s ``figures``: the file's index in the report and the
    condition's index in the file (from 0, in the order checked), never a name, so no two conditions share one."""
    return ("poles", file_index, condition_index)


def envelope_figure_key(file_index: int, condition_index: int) -> tuple:
    """The key of a swept or uncertain condition's loci or cloud in ``figures``."""
    return ("envelope", file_index, condition_index)


def envelope_caption_key(file_index: int, condition_index: int) -> tuple:
    """The key of the caption of that condition's loci or cloud in ``figures``."""
    return ("caption", file_index, condition_index)


def _e(value) -> str:
    return html.escape("" if value is None else str(value), quote=True)


def _number(x, digits: int = 3) -> str:
    return "—" if x is None else shown(x, f".{digits}g")


def _verdict(passed) -> str:
    if passed is None:
        return '<span class="verdict na">N/A</span>'
    return '<span class="verdict pass">PASS</span>' if passed else '<span class="verdict fail">FAIL</span>'


def _root(pairs) -> str:
    if not pairs or any(x is None for pair in pairs for x in pair):
        return "—"
    return roots_text(pairs)


def _time(block: dict) -> str:
    """The mode's time as the table shows it (report.numbers.mode_time): τ, t½ or t2 in seconds, or neutral."""
    if not block.get("eigenvalues"):
        return "—"
    return mode_time(block.get("time_to_double"), block.get("time_constant"), block.get("time_to_half"))


def inline_svg(svg: str) -> str:
    """An SVG document (as matplotlib writes it) reduced to its <svg> element, for inlining in HTML."""
    start = svg.find("<svg")
    if start < 0:
        raise ValueError("not an SVG document: no <svg element")
    return re.sub(r"<!--.*?-->", "", svg[start:], flags=re.S)


def _modes_table(modes: dict) -> str:
    """The modes as the terminal table shows them: λ, ωn, ζ, T and the one time of report.numbers.mode_time."""
    rows = []
    notes = set()
    for name, mode in modes.items():
        exact, approx = mode.get("exact"), mode.get("asymptotic")
        if exact is None and approx is None:
            continue
        for kind, block in (("exact", exact), ("notes", approx)):
            if block is None:
                continue
            damping = _number(block.get("damping_ratio"))
            oscillatory = any(im for _, im in block.get("eigenvalues") or [])
            if kind == "notes" and name in UNDAMPED_AT_ORDER and oscillatory:  # as the table: no ζ at its order
                damping = "—" + UNDAMPED_AT_ORDER[name]
                notes.add(FOOTNOTE)
            rows.append(
                f"<tr><td>{_e(MODE_LABELS.get(name, name))}</td><td>{kind}</td>"
                f"<td class=num>{_e(_root(block.get('eigenvalues')))}</td>"
                f"<td class=num>{_number(block.get('natural_frequency'))}</td>"
                f"<td class=num>{_e(damping)}</td>"
                f"<td class=num>{_number(block.get('period'))}</td>"
                f"<td class=num>{_e(_time(block))}</td></tr>"
            )
    head = (
        "<tr><th>mode</th><th></th><th>λ [1/s]</th><th>ωn [rad/s]</th><th>ζ [-]</th><th>T [s]</th>"
        "<th>time [s]</th></tr>"
    )
    footnotes = "".join(f'<p class="note">{_e(note)}</p>' for note in sorted(notes))
    return f'<table class="modes">{head}{"".join(rows)}</table>{footnotes}'


def _checks_table(checks: list) -> str:
    order = {False: 0, None: 2, True: 1}
    rows = []
    for check in sorted(checks, key=lambda c: order[c.get("passed")]):
        level = "" if check.get("level") is None else f"Level {check['level']}"
        rows.append(
            f'<tr class="rule" data-rule="{_e(check.get("rule"))}" data-passed="{_e(check.get("passed"))}">'
            f"<td>{_verdict(check.get('passed'))}</td><td>{_e(check.get('rule'))}</td>"
            f"<td>{_e(check.get('message'))}</td><td>{_e(level)}</td><td>{_e(check.get('source'))}</td></tr>"
        )
    head = "<tr><th>verdict</th><th>rule</th><th>measured and limit</th><th>Level</th><th>source</th></tr>"
    return f'<table class="checks">{head}{"".join(rows)}</table>'


def _where(values: dict, nominal: str = "nominal") -> str:
    return " ".join(f"{k}={shown(v, '.4g')}" for k, v in (values or {}).items() if v is not None) or nominal


def _margin(margin, unit, check: dict | None = None) -> str:
    """The margin in the rule's own quantity where the check gives it (report.numbers.margin_text)."""
    check = check or {}
    return margin_text(margin, unit, check.get("value"), check.get("limit"), check.get("unit"))


def _doubling(point: dict) -> str:
    """The spiral's time to double at a grid point, as the table's worst-case line gives it."""
    spiral = (point.get("modes") or {}).get(SPIRAL)
    if not spiral:
        return "not identified"
    return doubling_text(spiral.get("time_to_double"), spiral.get("time_constant"), spiral.get("time_to_half"))


def _probability_rows(condition: dict) -> list[tuple]:
    """Per rule (and ALL_RULES last): (failed, rule, p, low, high, passes, n, point) at the grid point of least
    P(pass); ``failed`` is None for ALL_RULES (not a criterion) and a rule without evaluated samples."""
    minimum = condition["uncertainty"].get("min_probability", 0.95)
    least: dict = {}
    for point in condition.get("points", []):
        for rule, prob in (point.get("probability") or {}).items():
            key = 2.0 if prob.get("p") is None else prob["p"]
            if rule not in least or key < least[rule][0]:
                least[rule] = (key, prob, point)
    rows = []
    for rule in sorted(least, key=lambda r: r == ALL_RULES):
        _, prob, point = least[rule]
        p = prob.get("p")
        failed = None if rule == ALL_RULES or p is None else p < minimum
        rows.append((failed, rule, p, prob.get("low"), prob.get("high"), prob.get("passes"), prob.get("n"), point))
    return rows


def _probability_table(condition: dict) -> str:
    """P(pass) per rule with its 95 % Wilson score interval, failures first (docs/envelopes.md §5)."""
    many = len(condition.get("points", [])) > 1
    order = {True: 0, False: 1, None: 2}
    rows = []
    for failed, rule, p, low, high, passes, n, point in sorted(_probability_rows(condition), key=lambda r: order[r[0]]):
        verdict = _verdict(None if failed is None else not failed) if rule != ALL_RULES else "—"
        name = "all rules pass" if rule == ALL_RULES else rule
        passed = None if failed is None else not failed
        rows.append(
            f'<tr class="probability" data-rule="{_e(rule)}" data-passed="{_e(passed)}">'
            f"<td>{verdict}</td><td>{_e(name)}</td><td class=num>{_number(p, 4)}</td>"
            f"<td class=num>{_number(low, 4)}–{_number(high, 4)}</td><td class=num>{_e(passes)} / {_e(n)}</td>"
            + (f"<td>{_e(_where(point.get('values')))}</td>" if many else "")
            + "</tr>"
        )
    head = (
        "<tr><th>verdict</th><th>rule</th><th>P(pass)</th><th>95 % Wilson interval</th><th>passes / samples</th>"
        + ("<th>at the grid point of least P</th>" if many else "")
        + "</tr>"
    )
    return f'<table class="probabilities">{head}{"".join(rows)}</table>'


def _worst_rows(condition: dict) -> tuple[list[tuple], bool]:
    """Per rule: (passed, rule, margin text, values, found_by, point, missed_by_sampling), and whether the worst
    case was searched; without a search, the least nominal margin over the grid points (found by "grid")."""
    units = {c.get("rule"): c.get("margin_unit") for c in condition.get("checks", [])}
    rules = {c.get("rule"): c for c in condition.get("checks", [])}  # each rule's limit, unit and mode
    points = condition.get("points", [])
    searched = any(point.get("worst") for point in points)
    least: dict = {}
    for point in points:
        candidates: list[tuple]
        if searched:
            candidates = [
                (rule, w.get("margin"), not w.get("failed"), w, None) for rule, w in point.get("worst", {}).items()
            ]
        else:
            candidates = [
                (c["rule"], c.get("margin"), c.get("passed"), None, {**rules.get(c["rule"], {}), **c})
                for c in point.get("checks", [])
                if c.get("passed") is not None and (c.get("margin") is not None or not c.get("passed"))
            ]
        for rule, margin, passed, worst, check in candidates:
            key = -math.inf if margin is None else margin
            if rule not in least or key < least[rule][0]:
                least[rule] = (key, margin, passed, worst, point, check)
    rows = []
    for rule, (_, margin, passed, worst, point, check) in least.items():
        if worst is not None:
            rows.append(
                (
                    passed,
                    rule,
                    _margin(margin, worst.get("margin_unit"), worst),
                    _where(worst.get("values")),
                    worst.get("found_by"),
                    point,
                    worst.get("missed_by_sampling"),
                )
            )
        else:
            rows.append(
                (
                    passed,
                    rule,
                    _margin(margin, units.get(rule), check)
                    + (f"; spiral {_doubling(point)}" if check.get("mode") == SPIRAL else ""),
                    _where(point.get("values"), "nominal values"),
                    "grid points" if condition.get("sweep") else "nominal (no search)",
                    point,
                    False,
                )
            )
    return sorted(rows, key=lambda r: r[0] is not False), searched


def _worst_table(condition: dict) -> str:
    """The worst case per rule: least margin, the values there and how it was found, failures first."""
    rows, searched = _worst_rows(condition)
    many = len(condition.get("points", [])) > 1
    body = []
    for passed, rule, margin, values, found_by, point, missed in rows:
        note = " (a failure no Monte Carlo sample found)" if missed else ""
        body.append(
            f'<tr class="worst" data-rule="{_e(rule)}" data-passed="{_e(passed)}"><td>{_verdict(passed)}</td>'
            f"<td>{_e(rule)}</td><td class=num>{_e(margin)}</td><td>{_e(values)}</td><td>{_e(found_by)}{note}</td>"
            + (f"<td>{_e(point.get('name'))}</td>" if many and searched else "")
            + "</tr>"
        )
    head = (
        "<tr><th>verdict</th><th>rule</th><th>least margin</th><th>values there</th><th>found by</th>"
        + ("<th>grid point</th>" if many and searched else "")
        + "</tr>"
    )
    out = f'<table class="worst-cases">{head}{"".join(body)}</table>'
    if condition.get("uncertainty") and not searched:
        out += (
            "<p>The worst case over the uncertainty box was not searched (run with <code>--worst-case</code>); "
            "shown is the least margin at the nominal values of the uncertain parameters.</p>"
        )
    return out


def _failed_points(condition: dict) -> str:
    failed = [p for p in condition.get("points", []) if p.get("passed") is False]
    if not failed:
        return ""
    rows = "".join(
        f'<tr class="point"><td>{_verdict(False)}</td><td>{_e(p.get("name"))}</td>'
        f"<td>{_e(p.get('problem') or ', '.join(p.get('failed_rules') or []))}</td></tr>"
        for p in failed
    )
    return (
        '<table class="failed-points"><tr><th>verdict</th><th>grid point</th><th>failed rules or problem</th>'
        f"</tr>{rows}</table>"
    )


def _envelope(at: tuple, condition: dict, figures: dict) -> str:
    """A swept or uncertain condition's grid points (docs/envelopes.md §5): failed points, P(pass), worst cases,
    figure."""
    points = condition.get("points", [])
    failed = sum(p.get("passed") is False for p in points)
    sweep, uncertainty = condition.get("sweep") or {}, condition.get("uncertainty")
    what = [f"{len(points)} grid point{'s' * (len(points) != 1)}"]
    if sweep:
        what.append("swept over " + ", ".join(f"{k} ({len(v)} values)" for k, v in sweep.items()))
    if uncertainty:
        what.append(
            f"{uncertainty.get('samples')} samples each (seed {uncertainty.get('seed')}) of "
            f"{', '.join(uncertainty.get('parameters', []))}; P(pass) below "
            f"{uncertainty.get('min_probability')} fails"
        )
    if condition.get("nominal_on_grid") is False:
        what.append("the written values are not a grid point: the nominal condition above counts too")
    parts = [
        f"<h4>{_verdict(condition.get('points_passed'))} Envelope: {len(points) - failed} of {len(points)} "
        "grid points passed</h4>",
        f"<p>{_e('; '.join(what))}</p>",
        _failed_points(condition),
    ]
    if uncertainty:
        parts += ["<h4>P(pass) per rule</h4>", _probability_table(condition)]
    parts += ["<h4>Worst cases</h4>", _worst_table(condition)]
    svg = figures.get(envelope_figure_key(*at))
    if svg:
        caption = figures.get(envelope_caption_key(*at)) or "envelope"
        parts.append(f'<figure class="envelope">{inline_svg(svg)}<figcaption>{_e(caption)}</figcaption></figure>')
    return "\n".join(p for p in parts if p)


def _condition(at: tuple, condition: dict, figures: dict) -> str:
    """A condition's section; ``at``: (file index, condition index), the keys of its figures."""
    checks = condition.get("checks", [])
    failed = sum(c.get("passed") is False for c in checks)
    passed = sum(c.get("passed") is True for c in checks)
    flight = condition.get("flight") or {}
    parts = [
        f'<section class="condition"><h3>{_verdict(condition.get("passed"))} {_e(condition.get("name"))}</h3>',
        f"<p>V {_number(flight.get('V'), 4)}, ρ {_number(flight.get('rho'), 4)}, CL {_number(flight.get('CL'))}, "
        f"{_e(flight.get('axes'))} axes: {passed} passed, {failed} failed</p>",
        *([f"<p>{_e(controls_line(condition['controls']))}</p>"] if condition.get("controls") else []),
        "<h4>Checks</h4>",
        _checks_table(checks),
        *([_envelope(at, condition, figures)] if "points" in condition else []),
        "<h4>Modes</h4>",
        _modes_table(condition.get("modes", {})),
    ]
    for warning in condition.get("warnings", []):
        parts.append(f'<p class="warning">warning: {_e(warning)}</p>')
    svg = figures.get(figure_key(*at))
    if svg:
        caption = f"pole map: {_e(condition.get('name'))}"
        parts.append(f"<figure>{inline_svg(svg)}<figcaption>{caption}</figcaption></figure>")
    parts.append("</section>")
    return "\n".join(parts)


def _file(index: int, entry: dict, figures: dict) -> str:
    path = entry.get("path")
    parts = [
        f'<section class="file"><h2>{_verdict(entry.get("passed"))} {_e(entry.get("aircraft") or path)} — '
        f"<code>{_e(path)}</code></h2>",
        f'<p class="config">{_e(config_line(entry.get("config") or ()))}</p>',
    ]
    error = entry.get("error")
    if error:
        parts.append(f'<p class="verdict fail">could not be checked</p><pre>{_e(error.get("message"))}</pre>')
    conditions = sorted(enumerate(entry.get("conditions", [])), key=lambda ic: ic[1].get("passed") is not False)
    parts += [_condition((index, i), c, figures) for i, c in conditions]
    parts.append("</section>")
    return "\n".join(parts)


def render_html(report_json: dict, figures: dict[tuple, str], notice: str | None = None) -> str:
    """One self-contained HTML page of a stabcheck JSON report (docs/output.md §4.2).

    ``figures``: figure_key(file index, condition index) -> SVG text (matplotlib's ``savefig(format="svg")``),
    inlined under that condition; for a swept or uncertain condition also envelope_figure_key(...) -> its loci
    or cloud (and envelope_caption_key(...) -> its caption), shown with its P(pass) and worst-case tables.
    The indices are those of ``report_json["files"]`` and each file's ``conditions``, from 0.
    Failing files and conditions, and failing checks, come first.
    ``notice``: a sentence shown under the summary (e.g. why there are no figures).
    """
    files = report_json.get("files", [])
    conditions = [c for f in files for c in f.get("conditions", [])]
    failed = [c for c in conditions if c.get("passed") is False]
    unreadable = [f for f in files if f.get("error")]
    verdict = _verdict(report_json.get("passed"))
    summary = (
        f"{len(files)} file{'s' * (len(files) != 1)}, {len(conditions)} condition"
        f"{'s' * (len(conditions) != 1)}: {len(failed)} failed, "
        f"{len(unreadable)} could not be checked"
    )
    title = "stabcheck report" + (f" — {files[0].get('aircraft') or files[0].get('path')}" if len(files) == 1 else "")
    ordered = sorted(enumerate(files), key=lambda item: item[1].get("passed") is not False)
    body = "\n".join(_file(i, f, figures) for i, f in ordered)
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{_e(title)}</title><style>{STYLE}</style></head><body>\n"
        f"<h1>{_e(title)}</h1>\n"
        f'<p class="summary">{verdict} {_e(summary)}; profile {_e(report_json.get("profile"))}, '
        f"stabcheck {_e(report_json.get('stabcheck_version'))}</p>\n"
        + f'<p class="config">{_e(config_line(report_json.get("config") or ()))}</p>\n'
        + (f'<p class="notice">{_e(notice)}</p>\n' if notice else "")
        + f"{body}\n</body></html>\n"
    )
