"""The table of a swept or uncertain condition (docs/envelopes.md §5), printed after its nominal condition.

By default a summary, whatever the grid's size: the worst point per rule ("margin 0.12 1/s"), how
many grid points failed and the first FIRST_FAILING of them in grid order (their swept values and failed
rules), a line saying how to see every point, and with uncertainty per rule the least P(pass) and where.
Only the first failing points are built as objects, so the summary costs the same at any grid size.
With --all-points: one row per grid point (the swept values, ωn and ζ of the short period and of the
Dutch roll, τ of the roll mode, the spiral's time to double (or ``stable``), the Level under a graded
profile and the failed rules; with uncertainty: P(all rules pass) and the rules below --min-probability
or failed by the worst case), and with uncertainty one row per grid point and rule: P(pass), its 95 %
interval, and the worst case. Renderers only read.
"""

from __future__ import annotations

from rich import box
from rich.table import Table
from rich.text import Text

from stabcheck.envelope.results import ALL_RULES, FIRST_FAILING
from stabcheck.report.numbers import doubling_text, shown
from stabcheck.report.numbers import margin_text as margins
from stabcheck.text_safety import printable
from stabcheck.vocabulary import DUTCH_ROLL, ROLL_SUBSIDENCE, SHORT_PERIOD, SPIRAL

EVERY_POINT = "every grid point: --all-points, or --format csv, json or parquet"


def fmt(x, digits: int = 3) -> str:
    return "—" if x is None else shown(x, f".{digits}g")


def margin_text(margin, unit, value=None, limit=None, own_unit=None) -> str:
    """'margin 0.12 1/s', in the rule's own quantity where it has one: 'margin 1.17 s (2.44 rad/s)'
    (report.numbers.margin_text)."""
    if margin is None:
        return "no margin (not judged)"
    return "margin " + margins(margin, unit, value, limit, own_unit)


def _exact(point, mode: str):
    found = point.modes.get(mode)
    return None if found is None else found.exact


def _spiral(point) -> str:
    exact = _exact(point, SPIRAL)
    if exact is None:
        return "—"
    return fmt(exact.time_to_double) if exact.time_to_double is not None else "stable"


def _doubling(point) -> str:
    """The spiral's time to double at a grid point ('t2 15.5 s'), or why it has none ('stable: ...')."""
    exact = _exact(point, SPIRAL)
    if exact is None:
        return "not identified"
    return doubling_text(exact.time_to_double, exact.time_constant, exact.time_to_half)


def _verdict(point) -> Text:
    if point.problem is not None:
        return Text(f"FAIL {printable(point.problem)}", style="bold red")
    failed = point.failed_rules
    text = "" if not point.probability else f"P {fmt(point.probability[ALL_RULES].p)} "
    if not failed:
        return Text(text + "PASS", style="green")
    return Text(text + "FAIL " + ", ".join(failed), style="bold red")


def points_table(envelope, points=None) -> Table:
    """One row per grid point of ``points`` (default: every grid point of the envelope)."""
    points = envelope.points if points is None else points
    table = Table(box=box.SIMPLE_HEAD, pad_edge=False, padding=(0, 1, 0, 0), show_edge=False)
    names = [path for path, _ in envelope.axes]
    graded = any(p.level is not None for p in points)
    headers = [*names, "sp ωn", "sp ζ", "dr ωn", "dr ζ", "roll τ", "spiral t2", *(["L"] if graded else []), "rules"]
    for header in headers:
        table.add_column(header, justify="left" if header == "rules" else "right", no_wrap=header != "rules")
    for point in points:
        sp, dr, roll = (_exact(point, m) for m in (SHORT_PERIOD, DUTCH_ROLL, ROLL_SUBSIDENCE))
        cells = [shown(point.values[n], "g") for n in names]
        cells += [
            fmt(sp and sp.natural_frequency),
            fmt(sp and sp.damping_ratio),
            fmt(dr and dr.natural_frequency),
            fmt(dr and dr.damping_ratio),
            fmt(roll and roll.time_constant),
            _spiral(point),
        ]
        if graded:
            cells.append("—" if point.level is None else str(point.level))
        table.add_row(*cells, _verdict(point))
    return table


def worst_lines(envelope) -> list[Text]:
    out = []
    for rule, (point, check) in envelope.worst_points().items():
        word = "PASS" if check.passed else "FAIL"
        where = " ".join(f"{k}={shown(v, 'g')}" for k, v in point.values.items())
        margin = margin_text(check.margin, check.margin_unit, check.value, check.limit, check.unit)
        doubling = f", spiral {_doubling(point)}" if check.mode == SPIRAL else ""
        out.append(
            Text(
                f"worst {rule} at {where}: {word}, {margin} ({printable(check.message)}){doubling}",
                style="green" if check.passed else "bold red",
            )
        )
    return out


def failing(envelope, first: int = FIRST_FAILING) -> tuple[int, list]:
    """(how many grid points failed, the first ``first`` of them in grid order), from the envelope's summary."""
    summary = envelope.summary
    return summary.failed, summary.first_failing[:first]


def least_probabilities(envelope) -> list:
    """Per rule (ALL_RULES first, then in the order first met), (point, rule) with the least P(pass): the first
    point of equal P; rules no sample evaluated are left out."""
    return envelope.summary.least_probabilities()


def probability_table(envelope, rows=None) -> Table:
    """One row per (grid point, rule) of ``rows`` (default: every grid point and rule): P(pass) [95 % interval]
    of n samples, and the worst case."""
    table = Table(box=box.SIMPLE_HEAD, pad_edge=False, padding=(0, 1, 0, 0), show_edge=False)
    single = len(envelope.points) == 1
    first = "point" if rows is None else "least P(pass) at"
    for header in ([] if single else [first]) + ["rule", "P(pass)", "95 %", "worst case"]:
        table.add_column(header, justify="right" if header in ("P(pass)", "95 %") else "left")
    if rows is None:
        rows = ((point, rule) for point in envelope.points for rule in point.probability)
    for point, rule in rows:
        probability = point.probability[rule]
        p, low, high = probability.interval
        worst = point.worst.get(rule)
        text = ""
        if worst is not None:
            margin = margin_text(worst.margin, worst.margin_unit, worst.value, worst.limit, worst.unit)
            text = f"{margin} by {worst.found_by}"
            if worst.message:  # what the rule measures there, e.g. the spiral's time to double
                text += f" ({worst.message})"
            if worst.failed:
                text = "FAIL " + text + " at " + " ".join(f"{k}={shown(v, '.4g')}" for k, v in worst.values.items())
        low_p = p is not None and rule != ALL_RULES and p < envelope.min_probability
        style = "bold red" if low_p or (worst is not None and worst.failed) else ""
        cells = [] if single else [" ".join(f"{k}={shown(v, 'g')}" for k, v in point.values.items())]
        table.add_row(
            *cells, Text(rule, style=style), fmt(p, 4), f"{fmt(low, 4)}–{fmt(high, 4)}", Text(text, style=style)
        )
    return table


def render(cond, console, all_points: bool = False) -> None:
    """The envelope part of one condition's table, on ``console``: the summary, or every point (``all_points``)."""
    from stabcheck.report.table import print_whole  # table imports this module when a condition has an envelope

    envelope = cond.envelope
    count = len(envelope.points)
    head = f"{printable(cond.name)}: {count} grid point{'s' if count != 1 else ''}"
    if envelope.parameters:
        head += f", {envelope.samples} samples each (seed {envelope.seed}) of {', '.join(envelope.parameters)}"
    console.print(Text(head, style="bold cyan"))
    failed, first = failing(envelope)
    if envelope.axes and all_points:
        print_whole(console, points_table(envelope), keys=len(envelope.axes))
    if envelope.axes:
        for line in worst_lines(envelope):
            console.print(line)
    if envelope.axes and not all_points:
        if not failed:
            console.print(Text("failed grid points: none", style="green"))
        else:
            listed = f"; the first {len(first)}" if len(first) < failed else ","
            console.print(Text(f"failed grid points: {failed} of {count}{listed} in grid order:", style="bold red"))
            print_whole(console, failing_table(envelope, first), keys=len(envelope.axes))
        console.print(Text(EVERY_POINT, style="dim"))
    if envelope.parameters:
        redrawn = envelope.summary.redrawn
        if all_points:
            rows = None
        elif count > 1:
            rows = least_probabilities(envelope)
        else:  # a single point: its every rule
            rows = [(envelope.summary.first, rule) for rule in envelope.summary.first.probability]
        print_whole(console, probability_table(envelope, rows))
        console.print(
            Text(
                f"redrawn samples (a normal draw of the wrong sign): {redrawn}; P(pass) below "
                f"{shown(envelope.min_probability, 'g')} fails"
            )
        )
        if not envelope.worst_case:
            console.print(Text("worst case not searched (--worst-case)", style="dim"))
    for point in () if envelope.axes else [envelope.summary.first]:  # with axes, the failing points show it
        if point.problem is not None:
            console.print(Text(f"FAIL {printable(point.name)}: {printable(point.problem)}", style="bold red"))
    if envelope.warning:
        console.print(Text(f"warning: {printable(envelope.warning)}", style="yellow"))
    verdict = f"{printable(cond.name)}: {count - failed} of {count} grid point{'s' if count != 1 else ''} passed"
    console.print(Text(verdict, style="green" if not failed else "bold red"))
    if envelope.off_grid is not None:
        console.print(Text(off_grid_line(envelope.off_grid, not cond.failed), style="bold red" if cond.failed else ""))


def failing_table(envelope, points) -> Table:
    """The failing grid points the summary lists: their swept values and failed rules."""
    table = Table(box=box.SIMPLE_HEAD, pad_edge=False, padding=(0, 1, 0, 0), show_edge=False)
    names = [path for path, _ in envelope.axes]
    for name in names:
        table.add_column(name, justify="right", no_wrap=True)
    table.add_column("rules", justify="left")
    for point in points:
        table.add_row(*(shown(point.values[n], "g") for n in names), _verdict(point))
    return table


def off_grid_line(written: dict, passed: bool) -> str:
    """What a nominal off the grid counts for (docs/envelopes.md §5): it is checked, and counts for the verdict."""
    where = " ".join(f"{k}={fmt(v, 4)}" for k, v in written.items())
    return (
        f"the written values ({where}) are not a grid point: the nominal condition checked above counts too, "
        f"and {'passed' if passed else 'failed'}"
    )
