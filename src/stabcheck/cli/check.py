"""`stabcheck check` (the default subcommand: ``stabcheck FILE...`` is ``stabcheck check FILE...``).

``check_command`` is what click parses; ``run_check`` what it does with the arguments, and its exit code
(cli.group says which).
"""

from __future__ import annotations

import contextlib
import math
import os
import sys

import click

from stabcheck.cli.group import (
    CHECK_EXAMPLES,
    EXIT_USAGE,
    broken_pipe,
    config_options,
    dash_is_stdout,
    echo,
    exclusive_config,
    guarded,
    same_file,
    warn_unused_options,
)
from stabcheck.text_safety import printable
from stabcheck.vocabulary import CATEGORIES, CLASSES, FORMATS, PROFILES

MAX_JOBS = 1024  # --jobs above this is a usage error (a larger count overflows the process pool's C int)


def _finite(_ctx, _param, value):
    """click.FloatRange lets NaN through (every comparison with it is false): a NaN is a bad value too."""
    if value is not None and not math.isfinite(value):
        raise click.BadParameter(f"expected a number, found {value}")
    return value


def _print_schema(ctx: click.Context, _param, value) -> None:
    if value and not ctx.resilient_parsing:
        from stabcheck.io.schema import schema_text

        click.echo(schema_text(), nl=False)
        ctx.exit(0)


@click.command("check", epilog=CHECK_EXAMPLES)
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
    callback=dash_is_stdout,
    help="Write the report to this file (atomically) instead of stdout (-: stdout).",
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
@config_options(
    "Configuration file for every file (stabcheck.yaml, or a pyproject.toml with [tool.stabcheck]) "
    "[default: each file's nearest one, from its own folder up to the repository root]."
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
    callback=_finite,
    default=0.95,
    show_default=True,
    help="For uncertain conditions, the least P(pass) of a rule at every grid point.",
)
@click.option(
    "--strict",
    is_flag=True,
    help="Warnings (implausible signs and values, AVL's assumptions) fail the gate: exit 1 when the checks "
    "pass but a file has a warning.",
)
@click.option("--nondimensional", is_flag=True, help="Also show the non-dimensional parameters in the table.")
@click.option(
    "--shapes", is_flag=True, help="Also show the mode shapes (eigenvector magnitude and phase) in the table."
)
@click.option(
    "--transfer",
    is_flag=True,
    help="Also show the transfer functions of the control surfaces (gain, zeros, named zeros) in the table.",
)
@click.option(
    "--all-points",
    is_flag=True,
    help="Show every grid point of a swept or uncertain condition in the table, not the summary (CSV, JSON "
    "and Parquet always carry every point).",
)
@click.option(
    "--jobs",
    type=click.IntRange(0, MAX_JOBS),
    default=1,
    show_default=True,
    help="Processes that share the conditions' chunks (0: every core).",
)
@click.option(
    "--dask",
    "dask_address",
    metavar="ADDRESS",
    default=None,
    help="Send the chunks to the Dask cluster whose scheduler is at ADDRESS (e.g. tcp://10.0.0.5:8786) instead "
    "of --jobs processes; needs pip install 'stabcheck[dask]'.",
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
    no_config,
    exclude,
    worst_case,
    min_probability,
    strict,
    nondimensional,
    shapes,
    transfer,
    all_points,
    jobs,
    dask_address,
    debug,
) -> None:
    """Check aircraft files (YAML, format 1) against handling-qualities rules.

    Each FILE is a stabcheck aircraft file; a directory is searched for
    *.yaml and *.yml files; - reads one file from standard input.
    """
    exclusive_config(config_file, no_config)
    if dask_address is not None and click.get_current_context().get_parameter_source("jobs") not in (
        None,
        click.core.ParameterSource.DEFAULT,
    ):
        raise click.UsageError("--dask and --jobs cannot be given together: the cluster's workers run the chunks")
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
            no_config,
            strict,
            transfer,
            all_points,
            dask_address,
        ),
    )


def _tell_problems(report, strict: bool) -> None:
    """On stderr: the skipped paths, every file's error, a run that checked nothing, and what --strict fails."""
    for path, reason in report.skipped:
        echo(f"skipped: {printable(path)}: {reason}", err=True)
    for result in report.files:
        if result.error is not None:
            echo(str(result.error), err=True)
        if result.crash is not None:
            echo(f"{printable(result.path)}: {result.crash}", err=True)
    if report.evaluated == 0 and all(r.error is None and r.crash is None for r in report.files):
        echo(
            "stabcheck: nothing was checked: no rule was evaluated (every rule disabled, or no derivatives "
            "for the motions the rules judge); that is not a pass",
            err=True,
        )
    if strict:
        _tell_strict(report)


def _tell_strict(report) -> None:
    """On stderr: the warnings that fail the gate under --strict, when nothing else fails it."""
    warned = sum(r.warnings for r in report.files)
    if warned and all(r.passed for r in report.files) and report.evaluated:
        echo(f"stabcheck: --strict: {warned} warning{'s fail' if warned > 1 else ' fails'} the gate (exit 1)", err=True)


def run_check(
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
    worst_case=False,
    min_probability=0.95,
    jobs=1,
    no_config=False,
    strict=False,
    transfer=False,
    all_points=False,
    dask_address=None,
) -> int:
    from stabcheck.api import check
    from stabcheck.config import ConfigError, Configurations
    from stabcheck.report import BINARY_FORMATS, STREAMED_FORMATS, RenderOptions
    from stabcheck.report.progress import ProgressBar

    if output_format in BINARY_FORMATS and not _can_write_binary(output_format, output):
        return EXIT_USAGE
    cluster = None
    if dask_address is not None:  # the cluster is reached (or not) before anything is read
        from stabcheck.batch import ClusterError, DaskPool

        try:
            cluster = DaskPool.connect(dask_address)
        except ClusterError as exc:
            echo(f"stabcheck: {printable(str(exc))}", err=True)
            return EXIT_USAGE

    # a streamed grid's chunks are computed while the report is written: the cluster stays open until it is
    with contextlib.closing(cluster) if cluster is not None else contextlib.nullcontext():
        configurations = Configurations(config_file, no_config, profile, required_level)
        # a sweep's grid points are handed to these reports as they are made, never all held (docs/envelopes.md §5);
        # the others list every point, so they keep them, up to envelope.options.MAX_LISTED_POINTS in a file
        stream = output_format in STREAMED_FORMATS and not all_points
        progress = ProgressBar(sys.stderr)
        try:  # each file's configuration is read and validated before any aircraft is analysed
            report = check(
                paths,
                config=configurations,
                aircraft_class=aircraft_class,
                category=category,
                exclude=exclude,
                worst_case=worst_case,
                min_probability=min_probability,
                progress=progress,
                jobs=cluster or jobs,
                strict=strict,
                stream=stream,
                listed=not stream,
            )
        except ConfigError as exc:
            echo(f"stabcheck: configuration error:\n{exc}", err=True)
            return EXIT_USAGE
        seen = set()
        for config in configurations.applied():  # once for each profile and rule set the files were judged under
            if (config.profile, tuple(config.rules)) not in seen:
                seen.add((config.profile, tuple(config.rules)))
                warn_unused_options(
                    config, aircraft_class=aircraft_class, category=category, required_level=required_level
                )
        # a streamed grid's verdicts are known once its points are made: what --strict fails is told after the report
        stream = stream and any(c.envelope is not None for r in report.files for c in r.conditions)
        _tell_problems(report, strict and not stream)
        if output is not None:
            clash = same_file(output, [r.path for r in report.files])
            if clash:
                progress.stop()
                echo(f"stabcheck: not writing the report to {output}: it is one of the files being checked", err=True)
                return EXIT_USAGE
        if stream and output_format == "table":
            _make_summaries(report, progress)
        console = None
        if output is None and output_format == "table" and _writes_utf8(sys.stdout):
            from rich.console import Console

            console = Console(width=_console_width(), markup=False, highlight=False, soft_wrap=False)
            console.on_broken_pipe = broken_pipe  # type: ignore[method-assign]  # rich's own handler exits 1
        figures, notice = None, None
        if output_format == "html":  # the command draws the pictures; the report only inlines them
            from stabcheck.plots.html_figures import html_figures

            figures, notice = html_figures(report.files)
        options = RenderOptions(
            report.profile,
            nondimensional,
            shapes,
            width=_stdout_width() if output is None and sys.stdout.isatty() else None,  # a file, a pipe: not wrapped
            console=console,
            excluded=len(report.excluded),
            figures=figures,
            notice=notice,
            transfer=transfer,
            all_points=all_points,
        )
        code = _write(output_format, output, report, options, progress)
        if stream and strict:
            _tell_strict(report)
        return code


def _make_summaries(report, progress) -> None:
    """Every streamed envelope's summary made now (its grid points computed and dropped) with the progress bar shown,
    and the bar stopped, before the table is printed."""
    for result in report.files:
        for cond in result.conditions:
            if cond.envelope is not None:
                cond.envelope.summary  # noqa: B018 (made now)
    progress.stop()


def _write(output_format, output, report, options, progress) -> int:
    """The report written to stdout or (atomically) to ``output``; streamed grid points are made meanwhile, and the
    progress bar stopped after. The exit code, or EXIT_USAGE when ``output`` cannot be written."""
    from stabcheck.io.safe_files import write_atomic
    from stabcheck.report import BINARY_FORMATS, write_report

    try:
        if output is None:
            write_report(output_format, report.files, options, lambda piece: echo(piece, nl=False))
        else:
            write_atomic(
                output,
                lambda sink: write_report(output_format, report.files, options, sink),
                binary=output_format in BINARY_FORMATS,
            )
    except OSError as exc:
        if output is None:
            raise
        echo(f"stabcheck: cannot write the report to {output}: {exc.strerror or exc}", err=True)
        return EXIT_USAGE
    finally:
        progress.stop()
    return report.exit_code


def _can_write_binary(output_format, output) -> bool:
    """Whether a binary report (parquet) can be written, before anything is analysed: to a file (-o), never to
    stdout, and with its library installed; else says why (the caller exits 2)."""
    if output is None:
        echo(
            f"stabcheck: --format {output_format} writes a binary file: give it with -o FILE.{output_format}", err=True
        )
        return False
    try:
        import pyarrow.parquet  # noqa: F401
    except ImportError:
        echo(
            f"stabcheck: --format {output_format} needs pyarrow: install it with pip install 'stabcheck[arrow]'",
            err=True,
        )
        return False
    return True


def _writes_utf8(stream) -> bool:
    """Whether ``stream`` encodes UTF-8. The table goes straight to a console only then; to a stream that cannot
    hold its dashes and Greek letters (``PYTHONIOENCODING=ascii``) it is rendered as text and given to ``echo``,
    which writes its UTF-8 as it does for every other report."""
    import codecs

    try:
        return codecs.lookup(getattr(stream, "encoding", None) or "ascii").name == "utf-8"
    except LookupError:
        return False


def _console_width() -> int | None:
    """The width given to the console: None (rich's own: COLUMNS, else the terminal's, else 80) unless COLUMNS
    is set but not a positive whole number (``COLUMNS=0``, ``-5``, ``abc``): such a COLUMNS is ignored, as
    though unset (rich would draw a table 0 characters wide, i.e. nothing)."""
    columns = os.environ.get("COLUMNS")
    if columns is None or (columns.strip().isdigit() and int(columns) > 0):
        return None
    return _stdout_width()


def _stdout_width() -> int:
    """The table width for --output: stdout's terminal width, 80 when stdout is not a terminal."""
    if not sys.stdout.isatty():
        return 80
    import shutil  # (and the archive modules it imports) only for a terminal

    return shutil.get_terminal_size((80, 24)).columns
