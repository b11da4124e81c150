"""The stabcheck command: a thin layer over the Python API (docs/output.md §4.1 and §9).

``main`` is the console script and ``main_group`` (also ``command``) the click group, both in cli.group,
with one module per subcommand group, each imported when the command line names it: check.py (the
default: ``stabcheck FILE...`` is ``stabcheck check FILE...``), tools.py (export, diff), pictures.py
(plot, map). Exit codes: 0 every check passed, 1 a check failed, 2 a file could not be checked or the
command was misused, 3 internal error (one line on stderr; ``--debug`` shows the traceback).
"""

from stabcheck.cli.group import main, main_group

command = main_group

__all__ = ["command", "main", "main_group"]
