"""Findings to the terminal table (docs/output.md §4.3), rendered with rich.

Readable in 80 columns and in a CI log: no colour when stdout is not a
terminal or NO_COLOR is set; user text is never read as markup. A number is
never cut or a column dropped (``print_whole``): on a narrow terminal, labels
wrap at spaces, the mode names shorten (vocabulary.SHORT_LABEL) and a table
still too wide runs on past the edge. Text that is not for a terminal (a pipe,
``-o``) is never wrapped and has no trailing spaces (``render_report``).
"""

from __future__ import annotations

import copy
import dataclasses

from rich import box
from rich.cells import cell_len
from rich.console import Console, JustifyMethod
from rich.measure import Measurement
from rich.table import Table
from rich.text import Text

from stabcheck.report import config_line
from stabcheck.report.json_report import controls_dict
from stabcheck.report.numbers import (
    FOOTNOTE,
    UNDAMPED_AT_ORDER,
    controls_line,
    mode_time,
    root_text,
    roots_text,
    shown,
)
from stabcheck.text_safety import printable
from stabcheck.vocabulary import (
    DUTCH_ROLL,
    EXTRA_MODE_NAMES,
    LABEL,
    MODE_NAMES,
    MOTION_OF,
    SHORT_LABEL,
    UNIDENTIFIED,
)

STATUS = {True: ("PASS", "green"), False: ("FAIL", "bold red"), None: ("N/A", "dim")}
MAX_ERROR = 9.99  # asymptotic errors above 999 % are shown as ">999%"
UNWRAPPED = 1_000_000  # the width of text that is not for a terminal: wider than any line, so none wraps


def print_whole(console: Console, table: Table, keys: int = 0) -> None:
    """Print ``table`` with every cell whole: a no-wrap column (numbers) is as wide as its widest cell, any other
    as its longest word (it wraps at spaces only), so rich never cuts a number to ``1…``, splits a word or drops
    a column. A table wider than the console moves its columns after the first ``keys`` (the labels, repeated in
    each block) to further blocks; one still wider runs on past the console's edge (not cropped)."""
    for column in table.columns:
        cells = [str(cell) for cell in ((column.header,) if table.show_header else ()) + tuple(column.cells)]
        if column.no_wrap:
            needed = max((cell_len(line) for cell in cells for line in cell.split("\n")), default=1)
        else:
            needed = max([cell_len(word) for cell in cells for word in cell.split()] + [1])
        column.min_width = max(column.min_width or 0, needed)
    for block in _blocks(console, table, keys):
        minimum = _measure(console, block).minimum
        if minimum > console.width:
            block.width = minimum
        console.print(block, crop=False)


def _blocks(console: Console, table: Table, keys: int) -> list[Table]:
    """``table`` as tables of its first ``keys`` columns and as many of the others as fit the console."""
    if not keys or _measure(console, table).minimum <= console.width:
        return [table]
    head, rest = table.columns[:keys], table.columns[keys:]
    blocks: list[list] = [[]]
    for column in rest:
        if blocks[-1] and _measure(console, _block(table, head + blocks[-1] + [column])).minimum > console.width:
            blocks.append([])
        blocks[-1].append(column)
    return [_block(table, head + columns) for columns in blocks]


def _block(table: Table, columns: list) -> Table:
    block = copy.copy(table)
    block.columns = [dataclasses.replace(column, _index=index) for index, column in enumerate(columns)]
    return block


def _measure(console: Console, table: Table) -> Measurement:
    return Measurement.get(console, console.options.update_width(UNWRAPPED), table)


def fmt(x, digits: int = 3) -> str:
    return "—" if x is None else shown(x, f".{digits}g")


def fmt_root(z: complex) -> str:
    return root_text(z.real, z.imag)


def fmt_error(error: float | None) -> str:
    """The asymptotic error in percent, capped at >999%."""
    if error is None:
        return ""
    return ">999%" if error > MAX_ERROR else f"{shown(100 * error, '.0f')}%"


def _roots(c) -> str:
    return "—" if c is None else roots_text((z.real, z.imag) for z in c.eigenvalues)


def _time(c) -> str:
    if c is None:
        return "—"
    if c.neutral:
        return "neutral"
    return mode_time(c.time_to_double, c.time_constant, c.time_to_half)


def modes_table(analysis, short: bool = False) -> Table:
    """The modes, exact and asymptotic; ``short``: the mode names of vocabulary.SHORT_LABEL (a narrow terminal)."""
    table = Table(box=box.SIMPLE_HEAD, pad_edge=False, padding=(0, 1, 0, 0), show_edge=False)
    rows: list[tuple[str | Text, ...]] = []
    for name in _mode_names(analysis):
        mode = analysis.modes.get(name)
        if mode is None:
            continue
        label = SHORT_LABEL.get(name, _label(name)) if short else _label(name)
        # The identification word goes on the second row, so the mode column stays narrow.
        word = "" if mode.identification == "normal" else mode.identification + ("?" if mode.ambiguous else "")
        e = mode.exact
        rows.append(
            (
                label,
                "exact",
                _roots(e),
                fmt(e and e.natural_frequency),
                fmt(e and e.damping_ratio),
                fmt(e and e.period),
                _time(e),
                "",
            )
        )
        a = mode.asymptotic
        c = a.characteristics
        if c is None:
            rows.append((Text(word, style="yellow"), "notes", Text("n/a", style="dim"), "", "", "", "", ""))
            continue
        frequency = a.natural_frequency if a.natural_frequency is not None else c.natural_frequency
        damping = fmt(a.damping_ratio if a.damping_ratio is not None else c.damping_ratio)
        if name in UNDAMPED_AT_ORDER and a.damping_ratio is None and c.oscillatory:
            damping = "—" + UNDAMPED_AT_ORDER[name]
        rows.append(
            (
                Text(word, style="yellow"),
                "notes",
                _roots(c),
                fmt(frequency),
                damping,
                fmt(c.period),
                _time(c),
                fmt_error(a.error),
            )
        )
    rows += _unidentified_rows(analysis)
    headers: tuple[tuple[str, JustifyMethod], ...] = (
        ("mode", "left"),
        ("", "left"),
        ("λ 1/s", "right"),
        ("ωn", "right"),
        ("ζ", "right"),
        ("T s", "right"),
        ("time s", "right"),
        ("err", "right"),
    )
    for index, (header, justify) in enumerate(headers):
        # labels wrap at spaces on a narrow terminal; numbers stay whole on one line (print_whole)
        table.add_column(header, justify=justify, no_wrap=index >= 2)
    for row in rows:
        table.add_row(*row)
    return table


def _unidentified_rows(analysis) -> list:
    """One row per root that no mode could be given, so the table still shows every root."""
    rows = []
    for motion in (analysis.longitudinal, analysis.lateral):
        if motion is None:
            continue
        for i in motion.unidentified:
            z = motion.roots[i]
            if z.imag < 0 and any(abs(motion.roots[j] - z.conjugate()) < 1e-12 * abs(z) for j in motion.unidentified):
                continue  # shown with its conjugate
            rows.append((Text(UNIDENTIFIED, style="yellow"), "exact", fmt_root(z), fmt(abs(z)), "", "", "", ""))
    return rows


def footnotes(analysis) -> list[str]:
    """Footnotes the modes table needs (the undamped Dutch-roll approximation)."""
    mode = analysis.modes.get(DUTCH_ROLL)
    a = mode.asymptotic if mode is not None else None
    if a is not None and a.characteristics is not None and a.damping_ratio is None and a.characteristics.oscillatory:
        return [FOOTNOTE]
    return []


def _mode_names(analysis) -> tuple:
    return MODE_NAMES + tuple(n for n in EXTRA_MODE_NAMES if n in analysis.modes)


def _label(name: str) -> str:
    return LABEL.get(name, name.replace("_", " ").replace("roll spiral", "roll–spiral"))


def _polar(ratio) -> str:
    return "—" if ratio is None else f"{shown(ratio.magnitude, '.2g')}∠{round(ratio.phase) + 0:d}°"


SHAPE_HEADERS = {"longitudinal": ("u/V", "α", "qc/2V", "θ"), "lateral": ("β", "pb/2V", "rb/2V", "φ")}
SHAPE_RATIOS = {"phi/beta": "|φ/β|", "u/V per theta": "u/V÷θ"}


def shapes_table(analysis, motion: str) -> Table | None:
    """Mode shapes of one motion: each component over the largest, magnitude∠phase [deg], and the usual ratio."""
    names = [
        n
        for n in _mode_names(analysis)
        if analysis.modes.get(n) is not None and analysis.modes[n].shape is not None and MOTION_OF[n] == motion
    ]
    if not names:
        return None
    table = Table(box=box.SIMPLE_HEAD, pad_edge=False, padding=(0, 1, 0, 0), show_edge=False)
    keys = ("u/V", "alpha", "q c/2V", "theta") if motion == "longitudinal" else ("beta", "p b/2V", "r b/2V", "phi")
    for header in ("shape",) + SHAPE_HEADERS[motion] + ("ratio",):
        table.add_column(header, justify="left" if header in ("shape", "ratio") else "right", no_wrap=True)
    for name in names:
        shape = analysis.modes[name].shape
        ratio = " ".join(f"{SHAPE_RATIOS.get(k, k)} {_polar(v)}" for k, v in shape.ratios.items())
        table.add_row(_label(name), *(_polar(shape.components.get(k)) for k in keys), ratio)
    return table


TRANSFER_LABEL = {"alpha": "α", "theta": "θ", "n_z": "n_z [g]", "beta": "β", "phi": "φ"}
NAMED_ZERO_LABEL = {"1/T_theta1": "1/T_θ1", "1/T_theta2": "1/T_θ2", "omega_phi": "ω_φ", "zeta_phi": "ζ_φ"}


def _root(z: complex) -> str:
    if z.imag == 0:
        return shown(z.real, ".4g")
    return f"{shown(z.real, '.4g')}±{shown(abs(z.imag), '.4g')}j"


def transfer_tables(condition) -> list:
    """One small table per control surface: each output's gain and zeros (a complex pair once) over the
    characteristic polynomial (the exact roots, the modes' table), then the named zeros (physics.transfer)."""
    from stabcheck.physics import transfer

    tables = []
    for surface, functions in transfer.transfer_functions(condition).items():
        table = Table(
            title=printable(f"{surface}: y/δ per rad"),
            title_justify="left",
            box=box.SIMPLE_HEAD,
            pad_edge=False,
            padding=(0, 1, 0, 0),
            show_edge=False,
        )
        table.add_column("output", justify="left", no_wrap=True)
        table.add_column("gain", justify="right", no_wrap=True)
        table.add_column("zeros [1/s]", justify="left")
        for output, f in functions.items():
            zeros = ", ".join(_root(z) for z in f.zeros if z.imag >= 0) or "—"
            table.add_row(TRANSFER_LABEL.get(output, output), shown(f.gain, ".4g"), zeros)
        named = transfer.named_zeros(functions)
        if named:
            table.caption = "  ".join(f"{NAMED_ZERO_LABEL[k]} {shown(v, '.4g')}" for k, v in named.items())
            table.caption_justify = "left"
        tables.append(table)
    return tables


def checks_table(checks) -> Table:
    table = Table(box=None, show_header=False, pad_edge=False, padding=(0, 1))
    table.add_column("status", no_wrap=True)
    table.add_column("rule", no_wrap=True)
    table.add_column("message")
    for check in checks:
        word, style = STATUS[check.passed]
        level = check.level
        if level is not None:
            word += " L>3" if level > 3 else f" L{level}"
        table.add_row(Text(word, style=style), check.rule, printable(check.message))
    return table


def nondimensional_table(analysis) -> Table:
    table = Table(box=None, show_header=False, pad_edge=False, padding=(0, 1))
    items = [(k, v) for k, v in analysis.nondimensional.items()]
    for _ in range(4):
        table.add_column(no_wrap=True)
    rows = [items[i : i + 2] for i in range(0, len(items), 2)]
    for row in rows:
        cells = []
        for key, value in row:
            cells += [key, shown(value, ".4g")]
        table.add_row(*cells)
    return table


def render(
    results,
    console: Console,
    show_nondimensional: bool = False,
    show_shapes: bool = False,
    excluded: int = 0,
    show_transfer: bool = False,
    all_points: bool = False,
) -> None:
    for result in results:
        if result.error is not None or result.crash is not None:
            what = "could not be checked" if result.crash is None else "met an internal error"
            console.print(Text(f"{printable(result.path)}: {what} (see the message on stderr)", style="bold red"))
            console.print()
            continue
        console.print(Text(printable(f"{result.aircraft.name} — {result.path}"), style="bold"))
        console.print(Text(printable(config_line(result.config_files))))
        for cond in result.conditions:
            _render_condition(cond, console, show_nondimensional, show_shapes, show_transfer, all_points)
            console.print()
    console.print(Text(summary(results, excluded), style="bold"))


def _render_condition(
    cond,
    console: Console,
    show_nondimensional: bool,
    show_shapes: bool,
    show_transfer: bool = False,
    all_points: bool = False,
) -> None:
    """One condition: its flight data, modes, notes, checks, warnings, summary line and grid points."""
    analysis = cond.analysis
    c = analysis.condition
    flight = f"V {shown(c.V, '.4g')}, ρ {shown(c.rho, '.4g')}, CL {shown(c.CL, '.3g')}"
    console.print(Text(f"{printable(c.name)}: {flight}, {c.axes} axes", style="bold cyan"))
    if c.controls:
        console.print(Text(printable(controls_line(controls_dict(c.controls)))))
    table = modes_table(analysis)
    if _measure(console, table).maximum > console.width:
        table = modes_table(analysis, short=True)
    print_whole(console, table, keys=2)
    _mode_notes(console, analysis)
    if show_shapes:
        for motion_name in ("longitudinal", "lateral"):
            shapes = shapes_table(analysis, motion_name)
            if shapes is not None:
                print_whole(console, shapes)
    if show_transfer:
        for table in transfer_tables(c):
            print_whole(console, table)
    if show_nondimensional:
        print_whole(console, nondimensional_table(analysis))
    print_whole(console, checks_table(cond.checks))
    for warning in analysis.warnings:
        console.print(Text(printable(f"warning: {warning}"), style="yellow"))
    console.print(Text(_condition_line(cond), style="green" if not cond.failed else "bold red"))
    if getattr(cond, "envelope", None) is not None:
        from stabcheck.report import points_table

        points_table.render(cond, console, all_points)


def _mode_notes(console: Console, analysis) -> None:
    """The modes table's footnotes, then the unidentified and ambiguous notes."""
    for note in footnotes(analysis):
        console.print(Text(note, style="dim"))
    for motion in (analysis.longitudinal, analysis.lateral):
        if motion is not None and motion.note:
            console.print(Text(printable(f"unidentified: {motion.note}"), style="yellow"))
    for name in _mode_names(analysis):
        mode = analysis.modes.get(name)
        if mode is not None and mode.ambiguous:
            console.print(Text(printable(f"ambiguous: {mode.note}"), style="yellow"))


def _condition_line(cond) -> str:
    """``NAME: 7 passed, 1 failed[, 1 not evaluated][; Level 2]``."""
    failed = len(cond.failed)
    skipped = sum(1 for ch in cond.checks if ch.passed is None)
    passed = len(cond.checks) - failed - skipped
    line = f"{printable(cond.analysis.condition.name)}: {passed} passed, {failed} failed"
    line += f", {skipped} not evaluated" if skipped else ""
    level = cond.level
    if level is not None:
        line += "; worse than Level 3" if level > 3 else f"; Level {level}"
    return line


def summary(results, excluded: int = 0) -> str:
    bad = sum(1 for r in results if r.error is not None or r.crash is not None)
    conditions = [c for r in results for c in r.conditions]
    failing = sum(1 for c in conditions if not c.passed)
    files = len(results)
    count = len(conditions)
    text = f"{files} file{'s' if files != 1 else ''}, {count} condition{'s' if count != 1 else ''}: "
    if failing:
        text += f"{failing} with failed checks"
    else:
        text += "every check passed" if any(r.evaluated for r in results) else "nothing checked"
    if bad:
        text += f"; {bad} file{'s' if bad != 1 else ''} could not be checked"
    if excluded:
        text += f"; {excluded} path{'s' if excluded != 1 else ''} excluded"
    failed_files = [r.path for r in results if r.error is None and r.crash is None and not r.passed]
    unchecked = [r.path for r in results if r.error is not None or r.crash is not None]
    if failed_files:
        text += "\nfailed: " + ", ".join(printable(p) for p in failed_files)
    if unchecked:
        text += "\ncould not be checked: " + ", ".join(printable(p) for p in unchecked)
    return text


def render_report(results, options) -> str:
    """The table as text (write_report's pieces joined); '' when written straight to a terminal console."""
    pieces: list[str] = []
    write_report(results, options, pieces.append)
    return "".join(pieces)


def write_report(results, options, sink) -> None:
    """The table straight to ``options.console`` when that is a terminal, else to ``sink`` line by line as it is
    drawn: lines of ``options.width`` columns, or never wrapped where the width is None (a pipe, a file), and
    without the spaces rich pads cells with at their ends. Piece by piece, so a reader that closes the pipe early
    is met at once and a long table is never one string. Registered in report.FORMATS."""
    console = options.console
    if console is not None and console.is_terminal:
        render(
            results,
            console,
            options.nondimensional,
            options.shapes,
            options.excluded,
            options.transfer,
            options.all_points,
        )
        return
    lines = _Lines(sink)
    width = options.width or UNWRAPPED
    console = Console(
        file=lines,  # type: ignore[arg-type]  # a write/flush text file is all rich uses
        width=width,
        markup=False,
        highlight=False,
        soft_wrap=False,
        force_terminal=False,
    )
    console.on_broken_pipe = _closed  # type: ignore[method-assign]  # rich's own handler exits 1
    render(
        results, console, options.nondimensional, options.shapes, options.excluded, options.transfer, options.all_points
    )
    lines.close()


def _closed() -> None:
    """A closed pipe under the console: the caller's (the command's guard exits 141, quietly)."""
    raise BrokenPipeError


class _Lines:
    """A text file for rich that hands each complete line, its trailing spaces removed, to ``sink``."""

    encoding = "utf-8"

    def __init__(self, sink) -> None:
        self.sink = sink
        self.partial = ""

    def write(self, text: str) -> int:
        *lines, self.partial = (self.partial + text).split("\n")
        if lines:
            self.sink("".join(line.rstrip(" ") + "\n" for line in lines))
        return len(text)

    def flush(self) -> None:
        pass

    def isatty(self) -> bool:
        return False

    def close(self) -> None:
        if self.partial:
            self.sink(self.partial.rstrip(" "))
            self.partial = ""
