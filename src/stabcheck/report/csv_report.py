"""``--format csv``: one row per grid point (docs/envelopes.md §5), readable by pandas and a spreadsheet.

Columns, in this order and with these names: ``file``, ``aircraft``, ``condition``, ``point`` (the grid
point's name; a condition without a sweep is one row named as itself), ``passed``, ``level``, ``problem``,
``failed_rules`` (space-separated); one column per swept path (its dotted path, e.g. ``mass.W``; empty
where a condition does not sweep it); per mode and quantity ``<mode>.<quantity>`` for
natural_frequency, damping_ratio, period, time_to_half, time_to_double, time_constant and
identification; per rule ``<rule>.passed``, ``<rule>.margin``, ``<rule>.p``, ``<rule>.p_low``,
``<rule>.p_high``, ``<rule>.worst_margin``, ``<rule>.worst_found_by``; then ``p_all`` and ``redrawn``.
Booleans are ``true``/``false``, absent values empty. A file that could not be checked (or whose check
crashed) is one row with its error in ``problem``. Written with the standard library's csv module and its
default ``\\r\\n`` line end, so a cell holding a comma, a quote, a LF or a lone CR is quoted; every text
cell (names, paths, problems) goes through text_safety.spreadsheet_cell.
"""

from __future__ import annotations

import csv
import io
import tempfile

import numpy as np

from stabcheck.envelope.results import ALL_RULES
from stabcheck.report.json_report import number
from stabcheck.rules.base import FAIL, PASS
from stabcheck.text_safety import spreadsheet_cell
from stabcheck.vocabulary import ALL_MODE_NAMES

HEAD = ("file", "aircraft", "condition", "point", "passed", "level", "problem", "failed_rules")
PIECE = 1 << 20  # characters of text handed to the sink at a time, at least (write)
QUANTITIES = ("natural_frequency", "damping_ratio", "period", "time_to_half", "time_to_double", "time_constant")
RULE_COLUMNS = ("passed", "margin", "p", "p_low", "p_high", "worst_margin", "worst_found_by")


def _cell(value) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        value = number(value)
        return "" if value is None else repr(value)
    return str(value)


def _groups(results):
    """(file result, condition result or None, part) for every group of rows: part None for the file's error or a
    condition without a sweep, else one part of the envelope's points (envelope.results.PointList or
    envelope.columns.GridColumns)."""
    for result in results:
        if result.error is not None or result.crash is not None:
            yield result, None, None
            continue
        for cond in result.conditions:
            envelope = getattr(cond, "envelope", None)
            if envelope is None:
                yield result, cond, None
            else:
                for part in envelope.points.stream_parts():
                    yield result, cond, part


def _columnar(part) -> bool:
    return hasattr(part, "mode_columns")


def _plain_record(cond) -> dict:
    """A condition without a sweep, as a point record: its modes and checks."""
    from types import SimpleNamespace

    modes = {n: SimpleNamespace(exact=m.exact, identification=m.identification) for n, m in cond.modes.items()}
    return {
        "name": cond.name,
        "values": {},
        "modes": modes,
        "checks": cond.checks,
        "level": cond.level,
        "passed": cond.passed,
        "problem": None,
        "failed": [c.rule for c in cond.failed],
        "probability": {},
        "worst": {},
        "redrawn": None,
    }


def _point_record(point) -> dict:
    return {
        "name": point.name,
        "values": point.values,
        "modes": point.modes,
        "checks": point.checks,
        "level": point.level,
        "passed": point.passed,
        "problem": point.problem,
        "failed": point.failed_rules,
        "probability": point.probability,
        "worst": point.worst,
        "redrawn": point.redrawn if point.probability else None,
    }


def _records(cond, part):
    if part is None:
        yield _plain_record(cond)
        return
    for i in range(len(part)):
        yield _point_record(part.point(i))


def _names(group, swept: dict, rules: dict, modes: dict) -> None:
    """Add the swept paths, rules and modes of a group of rows, in the order met, to ``swept``, ``rules``, ``modes``."""
    _, cond, part = group
    if cond is None:
        return
    if _columnar(part):
        swept.update(dict.fromkeys(part.names))
        rules.update(dict.fromkeys(part.rule_ids))
        modes.update(dict.fromkeys(part.mode_columns()))
        return
    for record in _records(cond, part):
        swept.update(dict.fromkeys(record["values"]))
        rules.update(dict.fromkeys(c.rule for c in record["checks"]))
        modes.update(dict.fromkeys(n for n in record["modes"]))


def _header_of(swept, rules, modes) -> list[str]:
    mode_names = [m for m in ALL_MODE_NAMES if m in modes]
    return [
        *HEAD,
        *swept,
        *(f"{m}.{q}" for m in mode_names for q in (*QUANTITIES, "identification")),
        *(f"{r}.{c}" for r in rules for c in RULE_COLUMNS),
        "p_all",
        "redrawn",
    ]


def _header(groups) -> list[str]:
    swept: dict = {}
    rules: dict = {}
    modes: dict = {}
    for group in groups:
        _names(group, swept, rules, modes)
    return _header_of(swept, rules, modes)


def _floats(values, where=None) -> list[str]:
    """_cell of each float of ``values`` (its repr; empty where not finite or not ``where``). One repr of the
    list writes every float as repr(float) would; only the cells written are formatted."""
    n = len(values)
    if n == 0:
        return []
    shown = np.isfinite(values) if where is None else np.isfinite(values) & where
    if shown.all():
        return repr(values.tolist())[1:-1].split(", ")
    cells = [""] * n
    at = np.flatnonzero(shown)
    if len(at):
        for i, cell in zip(at.tolist(), repr(values[at].tolist())[1:-1].split(", "), strict=True):
            cells[i] = cell
    return cells


def _column_rows(result, cond, part, header: list[str]):
    """The rows of a envelope.columns.GridColumns part, cell by cell as _cell writes a point's record, from its
    arrays: one list per column, then the rows."""
    n = len(part)
    empty = [""] * n
    columns = dict.fromkeys(header, empty)
    passed = part.passed().tolist()
    columns.update(
        file=[spreadsheet_cell(result.path)] * n,
        aircraft=[spreadsheet_cell(result.aircraft.name)] * n,
        condition=[spreadsheet_cell(cond.name)] * n,
        point=[spreadsheet_cell(name) for name in part.point_names()],
        passed=["true" if p else "false" for p in passed],
        level=["" if v is None else str(v) for v in part.levels()],
        problem=[spreadsheet_cell(part.problems.get(i, "")) for i in range(n)],
        failed_rules=[" ".join(r) for r in part.failed_rules()],
    )
    for j, path in enumerate(part.names):
        columns[path] = _floats(part.rows[:, j])
    take = np.where(part.ok, part.row, 0)
    for name, (keyed, has, chars, words) in part.mode_columns().items():
        for q in QUANTITIES:
            columns[f"{name}.{q}"] = _floats(chars[q][take], has)
        columns[f"{name}.identification"] = [w if k else "" for w, k in zip(words, keyed.tolist(), strict=True)]
    for rule, verdict, _, margin, _ in part.verdicts():
        columns[f"{rule}.passed"] = [_PASSED.get(v, "") for v in verdict.tolist()]
        columns[f"{rule}.margin"] = _floats(margin)
    return zip(*columns.values(), strict=True)


_PASSED = {PASS: "true", FAIL: "false"}


def render(results) -> str:
    pieces: list[str] = []
    write(results, pieces.append)
    return "".join(pieces)


def write(results, sink) -> None:
    """The CSV text to ``sink``: the header, then the rows of each file, condition and part of a sweep."""
    with tempfile.TemporaryFile() as spool:
        header, pieces, _ = spooled(results, spool)
        buffer = io.StringIO()
        csv.writer(buffer).writerow([spreadsheet_cell(h) for h in header])
        held, size = [buffer.getvalue()], 0
        for columns, text in pieces():
            held.append(text if columns == header else _widened(text, columns, header))
            size += len(held[-1])
            if size > PIECE:
                sink("".join(held))
                held, size = [], 0
        sink("".join(held))


def spooled(results, spool):
    """Every group's rows (_groups) written to the binary file ``spool`` as they are made, each with the columns of
    its own group, since the header (every column of the run) is known only once every grid point is made:
    (the header, a function giving for each group (its columns, its rows' CSV text) in order, the swept paths)."""
    swept: dict = {}
    rules: dict = {}
    modes: dict = {}
    spans = []
    known: dict = {}  # one list of each set of columns, however many groups have it
    for group in _groups(results):
        own: tuple = ({}, {}, {})
        _names(group, *own)
        for into, names in zip((swept, rules, modes), own, strict=True):
            into.update(names)
        columns = _header_of(*own)
        columns = known.setdefault(tuple(columns), columns)
        buffer = io.StringIO()
        _write_group(csv.writer(buffer), group, columns)
        data = buffer.getvalue().encode("utf-8")
        spool.write(data)
        spans.append((columns, len(data)))

    def pieces():
        spool.seek(0)
        for columns, size in spans:
            yield columns, spool.read(size).decode("utf-8")

    return _header_of(swept, rules, modes), pieces, tuple(swept)


def _widened(text: str, columns: list[str], header: list[str]) -> str:
    """CSV rows of ``columns`` rewritten as rows of ``header`` (a superset), empty in the columns they lack."""
    where = {name: j for j, name in enumerate(columns)}
    take = [where.get(name) for name in header]
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    for row in csv.reader(io.StringIO(text, newline="")):
        writer.writerow(["" if j is None else row[j] for j in take])
    return buffer.getvalue()


def write_rows(group, header: list[str], sink) -> None:
    """The CSV rows (no header) of one group of _groups to ``sink``, as one piece of text (report.parquet_report)."""
    buffer = io.StringIO()
    _write_group(csv.writer(buffer), group, header)
    sink(buffer.getvalue())


def _write_group(writer, group, header: list[str]) -> None:
    result, cond, part = group
    if cond is None:
        row = dict.fromkeys(header, "")
        problem = str(result.error) if result.error is not None else f"internal error: {result.crash}"
        row.update(file=spreadsheet_cell(result.path), passed="false", problem=spreadsheet_cell(problem))
        writer.writerow(row.values())
    elif _columnar(part):
        writer.writerows(_column_rows(result, cond, part, header))
    else:
        for record in _records(cond, part):
            writer.writerow(_record_row(result, cond, record, header))


def _record_row(result, cond, record: dict, header: list[str]):
    row = dict.fromkeys(header, "")
    row.update(
        file=spreadsheet_cell(result.path),
        aircraft=spreadsheet_cell(result.aircraft.name),
        condition=spreadsheet_cell(cond.name),
        point=spreadsheet_cell(record["name"]),
        passed=_cell(record["passed"]),
        level=_cell(record["level"]),
        problem=spreadsheet_cell(_cell(record["problem"])),
        failed_rules=" ".join(record["failed"]),
        redrawn=_cell(record["redrawn"]),
    )
    for path, value in record["values"].items():
        row[path] = _cell(float(value))
    for name, mode in record["modes"].items():
        for q in QUANTITIES:
            row[f"{name}.{q}"] = _cell(None if mode.exact is None else getattr(mode.exact, q))
        row[f"{name}.identification"] = mode.identification
    for check in record["checks"]:
        row[f"{check.rule}.passed"] = _cell(check.passed)
        row[f"{check.rule}.margin"] = _cell(None if check.margin is None else float(check.margin))
    for rule, probability in record["probability"].items():
        p, low, high = probability.interval
        if rule == ALL_RULES:
            row["p_all"] = _cell(p)
            continue
        row[f"{rule}.p"], row[f"{rule}.p_low"], row[f"{rule}.p_high"] = _cell(p), _cell(low), _cell(high)
    for rule, worst in record["worst"].items():
        row[f"{rule}.worst_margin"] = _cell(worst.margin)
        row[f"{rule}.worst_found_by"] = worst.found_by
    return row.values()


def render_report(results, options) -> str:
    """Registered in report.FORMATS."""
    return render(results)


def write_report(results, options, sink) -> None:
    """The CSV text handed to ``sink`` about a megabyte at a time (report.write_report)."""
    write(results, sink)
