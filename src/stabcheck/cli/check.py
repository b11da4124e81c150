"""`stabcheck check` (the default subcommand) as click parses it; the work is cli.run.run_check.

The plain form of the command (files and the options cli.plain knows) is parsed without click by cli.plain;
tests/test_cli_plain.py holds the two parsers to the same result.
"""

from __future__ import annotations

import click

from stabcheck.cli.group import CHECK_EXAMPLES, main_group
from stabcheck.cli.run import guarded, run_check
from stabcheck.vocabulary import CATEGORIES, CLASSES, FORMATS, PROFILES


def _print_schema(ctx: click.Context, _param, value) -> None:
    if value and not ctx.resilient_parsing:
        from stabcheck.io.schema import schema_text

        click.echo(schema_text(), nl=False)
        ctx.exit(0)


@main_group.command("check", epilog=CHECK_EXAMPLES)
@click.argument("paths", nargs=-1, required=True, metavar="FILE_OR_DIR...")
@click.option(
    "--format",
    "output_format",
    type=click.Choice(FORMATS),
    default="table",
    show_default=True,
    help="Report format: github = workflow-command annotations, junit = JUnit XML.",
)
@click.option(
    "--output",
    "-o",
    type=click.Path(dir_okay=False),
    default=None,
    help="Write the report to this file (atomically) instead of stdout.",
)
@click.option(
    "--profile",
    type=click.Choice(PROFILES),
    default=None,
    help="Rule set to check against [default: the configuration's, else notes].",
)
@click.option(
    "--class",
    "aircraft_class",
    type=click.Choice(CLASSES),
    default=None,
    help="MIL-F-8785C aircraft Class, overriding the files' `class`.",
)
@click.option(
    "--category",
    type=click.Choice(CATEGORIES),
    default=None,
    help="MIL-F-8785C flight-phase Category, overriding every condition's `category`.",
)
@click.option(
    "--required-level",
    type=click.IntRange(1, 3),
    default=None,
    help="The MIL-F-8785C Level every graded check must meet [default: the configuration's, else 1].",
)
@click.option(
    "--config",
    "config_file",
    type=click.Path(exists=True, dir_okay=False),
    default=None,
    help="Configuration file (stabcheck.yaml, or a pyproject.toml with [tool.stabcheck]) "
    "[default: the nearest one from the files' folder upwards].",
)
@click.option(
    "--exclude",
    multiple=True,
    metavar="GLOB",
    help="Do not enter paths matching GLOB in a searched folder (repeatable; also `exclude:` in the "
    "configuration). Hidden folders and virtual environments are never entered.",
)
@click.option(
    "--worst-case",
    is_flag=True,
    help="For uncertain conditions, search the uncertainty box for each rule's least margin.",
)
@click.option(
    "--min-probability",
    type=click.FloatRange(0.0, 1.0),
    default=0.95,
    show_default=True,
    help="For uncertain conditions, the least P(pass) of a rule at every grid point.",
)
@click.option("--nondimensional", is_flag=True, help="Also show the non-dimensional parameters in the table.")
@click.option(
    "--shapes", is_flag=True, help="Also show the mode shapes (eigenvector magnitude and phase) in the table."
)
@click.option(
    "--jobs",
    type=click.IntRange(min=0),
    default=1,
    show_default=True,
    help="Processes that share the conditions' chunks (0: every core).",
)
@click.option("--debug", is_flag=True, help="Show the traceback of an internal error.")
@click.option(
    "--schema",
    is_flag=True,
    is_eager=True,
    expose_value=False,
    callback=_print_schema,
    help="Print the JSON Schema of the aircraft file and exit.",
)
def check_command(
    paths,
    output_format,
    output,
    profile,
    aircraft_class,
    category,
    required_level,
    config_file,
    exclude,
    worst_case,
    min_probability,
    nondimensional,
    shapes,
    jobs,
    debug,
) -> None:
    """Check aircraft files (YAML, format 1) against handling-qualities rules.

    Each FILE is a stabcheck aircraft file; a directory is searched for
    *.yaml and *.yml files; - reads one file from standard input.
    """
    guarded(
        debug,
        lambda: run_check(
            paths,
            output_format,
            output,
            profile,
            aircraft_class,
            category,
            required_level,
            config_file,
            exclude,
            nondimensional,
            shapes,
            worst_case,
            min_probability,
            jobs,
        ),
    )
