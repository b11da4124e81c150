"""The stabcheck command: a thin layer over the Python API (docs/output.md §4.1 and §9).

``main`` (cli.plain) is the console script: the plain ``stabcheck FILE...`` is parsed there without click,
everything else goes to the click group (cli.group) with one module per subcommand group: check.py,
tools.py (export, diff), pictures.py (plot, map). What a command does once parsed is in cli.run, with the
exit codes: 0 every check passed, 1 a check failed, 2 a file could not be checked or the command was
misused, 3 internal error (one line on stderr; ``--debug`` shows the traceback).
"""

from stabcheck.cli.plain import main

__all__ = ["command", "main", "main_group"]


def __getattr__(name: str):
    """``command`` and ``main_group``: the click group with every subcommand (imported when first asked for)."""
    if name in ("command", "main_group"):
        from stabcheck.cli import check, pictures, tools  # noqa: F401  (each registers its subcommands)
        from stabcheck.cli.group import main_group

        return main_group
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
