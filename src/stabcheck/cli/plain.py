"""The console script: ``stabcheck FILE... [options]`` parsed without click; everything else through click.

Start-up (issue 12): importing click and declaring the command group is about a tenth of a plain check's
time. The plain form (paths, and options among ``FLAGS`` and ``VALUED`` each given once with a value click
would accept) is parsed here into the same keywords click's ``check`` passes to ``cli.run.run_check``; any
other argument list (a subcommand, ``--help``, ``--version``, ``--schema``, ``-o``, ``--config``, ``--``, an
unknown option, a repeated option, a value click would refuse or convert differently, shell completion) goes
to click unchanged, so its errors and help are click's. tests/test_cli_plain.py holds the two parsers to the
same keywords on generated argument lists.
"""

from __future__ import annotations

import os
import sys

from stabcheck.cli.run import EXIT_INTERRUPTED, EXIT_PIPE, echo, guarded, quiet_pipe, run_check
from stabcheck.vocabulary import CATEGORIES, CLASSES, FORMATS, PROFILES

# The subcommands of cli.group's click group: a first argument naming one is that subcommand.
SUBCOMMANDS = ("check", "diff", "export", "map", "plot")

# Flags: option -> run_check keyword (True when given).
FLAGS = {"--worst-case": "worst_case", "--nondimensional": "nondimensional", "--shapes": "shapes", "--debug": "debug"}


def _digits(text: str) -> bool:
    """ASCII digits only (click's int() would also take "+2", " 2" or other scripts' digits: left to it)."""
    return text.isascii() and text.isdigit() and len(text) <= 6


def _choice(choices):
    return lambda text: text if text in choices else None


def _integer(low: int, high: int | None):
    def convert(text: str):
        if not _digits(text):
            return None
        value = int(text)
        return value if value >= low and (high is None or value <= high) else None

    return convert


def _probability(text: str):
    """0, 1, 0.95, .95 or 1.0 (digits only: "nan", "1e-1" or " 0.9" are left to click's float())."""
    whole, point, fraction = text.partition(".")
    if whole not in ("", "0", "1") or not (whole or point) or (point and not _digits(fraction)):
        return None
    value = float(text)
    return value if 0.0 <= value <= 1.0 else None


# Options with a value: option -> (run_check keyword, conversion returning None for a value left to click).
VALUED = {
    "--format": ("output_format", _choice(FORMATS)),
    "--profile": ("profile", _choice(PROFILES)),
    "--class": ("aircraft_class", _choice(CLASSES)),
    "--category": ("category", _choice(CATEGORIES)),
    "--required-level": ("required_level", _integer(1, 3)),
    "--min-probability": ("min_probability", _probability),
    "--jobs": ("jobs", _integer(0, None)),
    "--exclude": ("exclude", str),  # repeatable
}

# click's defaults for the check subcommand (cli.check).
DEFAULTS: dict[str, object] = {
    "output_format": "table",
    "output": None,
    "profile": None,
    "aircraft_class": None,
    "category": None,
    "required_level": None,
    "config_file": None,
    "exclude": (),
    "nondimensional": False,
    "shapes": False,
    "worst_case": False,
    "min_probability": 0.95,
    "jobs": 1,
    "debug": False,
}


def parse(args: list[str]) -> dict[str, object] | None:
    """The keywords of ``run_check`` (plus ``debug``) for a plain argument list, or None: click's to parse."""
    if not args or args[0] in SUBCOMMANDS:
        return None
    out: dict[str, object] = dict(DEFAULTS)
    paths: list[str] = []
    excludes: list[str] = []
    given: set[str] = set()
    i = 0
    while i < len(args):
        arg = args[i]
        i += 1
        if arg == "-" or not arg.startswith("-"):
            paths.append(arg)
            continue
        option, equals, value = arg.partition("=")
        if option in FLAGS and not equals:
            if option in given:
                return None
            given.add(option)
            out[FLAGS[option]] = True
            continue
        if option not in VALUED:
            return None
        if not equals:
            if i == len(args):
                return None
            value = args[i]
            i += 1
        if not value or value.startswith("-"):
            return None
        keyword, convert = VALUED[option]
        converted = convert(value)
        if converted is None:
            return None
        if option == "--exclude":
            excludes.append(converted)
            continue
        if option in given:
            return None
        given.add(option)
        out[keyword] = converted
    if not paths:
        return None
    out["paths"] = tuple(paths)
    out["exclude"] = tuple(excludes)
    return out


def click_main() -> None:
    """The whole command through click: every subcommand registered, then cli.group's entry point."""
    from stabcheck.cli import check, pictures, tools  # noqa: F401  (each registers its subcommands)
    from stabcheck.cli.group import main as group_main

    group_main()


def main() -> None:
    """The console script (``stabcheck``, ``python -m stabcheck``): exit codes as cli.run says."""
    keywords = None if "_STABCHECK_COMPLETE" in os.environ else parse(sys.argv[1:])
    if keywords is None:
        click_main()
        return
    debug = bool(keywords.pop("debug"))
    try:
        guarded(debug, lambda: run_check(**keywords))
    except KeyboardInterrupt:
        echo("stabcheck: interrupted", err=True)
        sys.exit(EXIT_INTERRUPTED)
    except BrokenPipeError:
        quiet_pipe()
        sys.exit(EXIT_PIPE)
