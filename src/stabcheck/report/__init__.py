"""Reports: the JSON document, the table, GitHub and JUnit formats, and the atomic report write.

Renderers only read findings (engine.FileResult, ConditionResult, rules.Check);
they compute nothing. ``FORMATS`` is the registry: a format's name (vocabulary.FORMATS)
and the module whose ``render_report(results, options) -> str`` writes it. The module
is imported only when its format is asked for, so `--format json` never imports rich.
To add a format: a module with ``render_report``, a line here, its name in vocabulary.FORMATS.
"""

from __future__ import annotations

import errno
import importlib
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

FORMATS = {
    "table": "stabcheck.report.table",
    "json": "stabcheck.report.json_report",
    "github": "stabcheck.report.github",
    "junit": "stabcheck.report.junit",
    "html": "stabcheck.report.html_format",
    "csv": "stabcheck.report.csv_report",
}


@dataclass(frozen=True, slots=True)
class RenderOptions:
    """How a report is written: the profile named in it, the table's optional parts, and where the table goes.

    ``console``: a rich Console to print the table to (a terminal); None renders to text of ``width`` columns.
    """

    profile: str = "notes"
    nondimensional: bool = False
    shapes: bool = False
    width: int | None = 80
    console: Any = None
    excluded: int = 0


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


def write_atomic(path: str, text) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same directory and a rename.

    ``text``: a str, or a function that writes the text by calling the sink it is given (write_report).

    A reader never sees a half-written report, and a failed write (OSError) leaves
    any earlier file at ``path`` as it was. A target that exists and is not a regular
    file (a device, a FIFO, a symbolic link, a folder) is never replaced (OSError).
    """
    import tempfile  # (and the shutil it imports) only when a report is written to a file

    target = Path(path)
    if target.is_symlink() or (target.exists() and not target.is_file()):
        raise IsADirectoryError(errno.EEXIST, "exists and is not a regular file; not replaced", str(target))
    fd, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)  # the permissions a newly created file gets, not mkstemp's 0600
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as handle:
            if isinstance(text, str):
                handle.write(text)
            else:
                text(handle.write)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
