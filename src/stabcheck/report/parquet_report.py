"""``--format parquet -o FILE.parquet``: the CSV report's rows and columns (report.csv_report), typed, in Parquet.

The rows are the CSV's: one per grid point of a swept or uncertain condition, one for a condition without a
sweep (named as itself), one for a file that could not be checked (its error in ``problem``). The columns are the
CSV's, in its order and with its names, each with one type: ``passed`` and ``<rule>.passed`` bool; ``level`` and
``redrawn`` int64; the swept paths, the modes' quantities, the margins, the probabilities and ``p_all`` float64;
the rest (names, ``problem``, ``failed_rules``, ``identification``, ``worst_found_by``) string. Where the CSV has an
empty cell (absent, or a number that is not finite) the column holds a null.

The values are the CSV's cells, read back by pyarrow.csv with the schema's types: each float is written by the CSV
as its repr, which reads back to the same float64, so the two reports cannot differ. The text cells keep the CSV's
guard against spreadsheet formulas (text_safety.spreadsheet_cell), so a name reads the same in both.

pyarrow (the ``arrow`` extra) writes the file with ``pyarrow.parquet.ParquetWriter``, a row group for each
ROW_GROUP_ROWS rows or more of the CSV's groups of rows (a file's error, a condition, or one part of an envelope's
points: envelope.results.Points.parts; a run of fewer rows is one row group),
to the binary sink io.safe_files.write_atomic gives it. This module is imported only for ``--format parquet``.
"""

from __future__ import annotations

import io
import tempfile

import pyarrow as pa
import pyarrow.csv as pa_csv
import pyarrow.parquet as pq

from stabcheck.report import csv_report

# Rows of a row group, at least (the last one excepted): the groups of rows (envelope parts of up to
# envelope.run.CHUNK points, conditions, files) are held until there are as many. The writer keeps each row group's
# metadata (about 100 kB in memory for the Navion's 103 columns) until the file is closed, so a row group per part
# of 2048 points would grow with the grid (+100 MiB at 10^6 points); held as Arrow tables, 32 768 rows cost ~40 MB.
ROW_GROUP_ROWS = 32_768
BOOL_COLUMNS = frozenset(("passed",))
INT_COLUMNS = frozenset(("level", "redrawn"))
TEXT_COLUMNS = frozenset(("file", "aircraft", "condition", "point", "problem", "failed_rules"))
_TEXT_SUFFIXES = (".identification", ".worst_found_by")


def column_type(name: str, swept: frozenset) -> pa.DataType:
    """The Arrow type of the CSV column ``name`` (``swept``: the swept paths, every one a float)."""
    if name in swept:
        return pa.float64()
    if name in BOOL_COLUMNS or name.endswith(".passed"):
        return pa.bool_()
    if name in INT_COLUMNS:
        return pa.int64()
    if name in TEXT_COLUMNS or name.endswith(_TEXT_SUFFIXES):
        return pa.string()
    return pa.float64()


def _schema(header: list[str], swept) -> pa.Schema:
    return pa.schema([pa.field(name, column_type(name, frozenset(swept))) for name in header])


def _table(text: str, columns: list[str], schema: pa.Schema) -> pa.Table:
    """The rows of a piece of the CSV (without its header) with ``columns`` as a table of ``schema``, read by
    pyarrow.csv with the column types of ``schema`` (a float's repr reads back to the same float64): an empty
    cell, or a column the piece does not have, is a null."""
    types = {field.name: field.type for field in schema}
    read = pa_csv.read_csv(
        io.BytesIO(text.encode("utf-8")),
        read_options=pa_csv.ReadOptions(column_names=columns, use_threads=False),
        parse_options=pa_csv.ParseOptions(newlines_in_values=True),
        convert_options=pa_csv.ConvertOptions(
            column_types={name: types[name] for name in columns},
            null_values=[""],
            strings_can_be_null=True,
            true_values=["true"],
            false_values=["false"],
        ),
    )
    arrays = [
        read.column(field.name) if field.name in read.column_names else pa.nulls(read.num_rows, field.type)
        for field in schema
    ]
    return pa.Table.from_arrays(arrays, schema=schema)


def write_report(results, options, sink) -> None:
    """The Parquet file written to ``sink`` (called with bytes, in order), a row group per ROW_GROUP_ROWS rows. The rows
    are made (and spooled to a temporary file, report.csv_report.spooled) before the file is begun, since its
    schema is every column of the run."""
    with tempfile.TemporaryFile() as spool:
        header, pieces, swept = csv_report.spooled(results, spool)
        schema = _schema(header, swept)
        with pq.ParquetWriter(_Sink(sink), schema) as writer:
            held: list[pa.Table] = []
            for columns, text in pieces():
                held.append(_table(text, columns, schema))
                if sum(t.num_rows for t in held) >= ROW_GROUP_ROWS:
                    writer.write_table(pa.concat_tables(held))
                    held.clear()
            if held:
                writer.write_table(pa.concat_tables(held))


def render_report(results, options) -> bytes:
    """The Parquet file as bytes (registered in report.FORMATS; the command writes it to a file only)."""
    pieces: list[bytes] = []
    write_report(results, options, pieces.append)
    return b"".join(pieces)


class _Sink(io.RawIOBase):
    """A write-only binary file handing each write to ``sink`` (what ParquetWriter writes to)."""

    def __init__(self, sink) -> None:
        super().__init__()
        self._sink = sink
        self._position = 0

    def writable(self) -> bool:
        return True

    def write(self, data) -> int:
        data = bytes(data)
        self._sink(data)
        self._position += len(data)
        return len(data)

    def tell(self) -> int:
        return self._position
