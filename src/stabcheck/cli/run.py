"""What the commands do once their arguments are parsed, without click: the check, the guard, the exit codes.

``stabcheck FILE...`` reaches ``run_check`` from cli.plain (no click for the plain form) or from click's
``check`` subcommand (cli.check); both print through ``echo`` here, so they write the same bytes. Exit
codes, decided here and in engine.exit_code only: 0 every check passed, 1 a check failed, 2 a file could
not be checked or the command was misused, 3 internal error (one line on stderr; ``--debug`` shows the
traceback), 130 interrupted, 141 the reader closed the pipe.
"""

from __future__ import annotations

import os
import sys

from stabcheck.text_safety import printable

EXIT_USAGE = 2
EXIT_INTERNAL = 3
EXIT_INTERRUPTED = 130  # 128 + SIGINT
EXIT_PIPE = 141  # 128 + SIGPIPE: the reader closed the pipe (`stabcheck aircraft/ | head -1`)


def echo(text: str = "", err: bool = False, nl: bool = True) -> None:
    """``text`` (and a newline) on stdout, or stderr with ``err``, flushed: what the commands print. A stream
    whose encoding cannot hold the text (``PYTHONIOENCODING=ascii``) is given its UTF-8, as click.echo does."""
    stream = sys.stderr if err else sys.stdout
    if stream is None:  # no console at all (pythonw)
        return
    out = f"{text}\n" if nl else text
    try:
        stream.write(out)
    except UnicodeEncodeError:
        stream.flush()
        stream.buffer.write(out.encode("utf-8"))
    stream.flush()


def guarded(debug: bool, work) -> None:
    """Run ``work() -> exit code`` under the guard every subcommand shares: an unexpected exception is exit 3
    with one line on stderr (``--debug``: the traceback); a closed pipe exits quietly with 141 (SIGPIPE)."""
    try:
        code = work()
    except BrokenPipeError:
        quiet_pipe()
        sys.exit(EXIT_PIPE)
    except Exception as exc:
        if debug:
            raise
        reason = printable(" ".join(str(exc).split())[:300])  # one line
        echo(
            f"stabcheck: internal error: {type(exc).__name__}: {reason} (run with --debug for the traceback)", err=True
        )
        sys.exit(EXIT_INTERNAL)
    sys.exit(code)


def broken_pipe() -> None:
    quiet_pipe()
    raise SystemExit(EXIT_PIPE)


def quiet_pipe() -> None:
    """After a closed pipe: point stdout at /dev/null so the interpreter's last flush says nothing."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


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
) -> int:
    from stabcheck.api import check
    from stabcheck.config import ConfigError, load_config
    from stabcheck.io.safe_files import write_atomic
    from stabcheck.report import RenderOptions, write_report
    from stabcheck.report.progress import ProgressBar

    try:
        config = load_config(paths, config_file, profile, required_level)
    except ConfigError as exc:  # validated once, before any aircraft is analysed
        echo(f"stabcheck: configuration error:\n{exc}", err=True)
        return EXIT_USAGE
    warn_unused_options(config, aircraft_class=aircraft_class, category=category, required_level=required_level)
    report = check(
        paths,
        config=config,
        aircraft_class=aircraft_class,
        category=category,
        exclude=exclude,
        worst_case=worst_case,
        min_probability=min_probability,
        progress=ProgressBar(sys.stderr),
        jobs=jobs,
    )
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
    if output is not None:
        clash = same_file(output, [r.path for r in report.files])
        if clash:
            echo(f"stabcheck: not writing the report to {output}: it is one of the files being checked", err=True)
            return EXIT_USAGE
    console = None
    if output is None and output_format == "table" and _writes_utf8(sys.stdout):
        from rich.console import Console

        console = Console(markup=False, highlight=False, soft_wrap=False)
        console.on_broken_pipe = broken_pipe  # type: ignore[method-assign]  # rich's own handler exits 1
    figures, notice = None, None
    if output_format == "html":  # the command draws the pictures; the report only inlines them
        from stabcheck.plots.html_figures import html_figures

        figures, notice = html_figures(report.files)
    options = RenderOptions(
        config.profile,
        nondimensional,
        shapes,
        width=_stdout_width(),
        console=console,
        excluded=len(report.excluded),
        figures=figures,
        notice=notice,
    )
    if output is None:
        write_report(output_format, report.files, options, lambda piece: echo(piece, nl=False))
        return report.exit_code
    try:
        write_atomic(output, lambda sink: write_report(output_format, report.files, options, sink))
    except OSError as exc:
        echo(f"stabcheck: cannot write the report to {output}: {exc.strerror or exc}", err=True)
        return EXIT_USAGE
    return report.exit_code


def warn_unused_options(config, **given) -> None:
    """--class, --category and --required-level with a profile whose rules do not use them: a warning."""
    from stabcheck.rules import REGISTRY

    rules = [REGISTRY[r] for r in config.rules]
    used = {
        "aircraft_class": any("class" in r.needs for r in rules),
        "category": any("category" in r.needs for r in rules),
        "required_level": any(r.graded for r in rules),
    }
    for name, value in given.items():
        if value is not None and not used[name]:
            option = "--class" if name == "aircraft_class" else "--" + name.replace("_", "-")
            echo(f"warning: {option} is not used by profile {config.profile}", err=True)


def same_file(output: str, paths) -> bool:
    """Whether ``output`` is (the same inode as) one of the checked files."""
    try:
        target = os.stat(output)
    except OSError:
        return False
    for path in paths:
        try:
            info = os.stat(path)
        except OSError:
            continue
        if (info.st_dev, info.st_ino) == (target.st_dev, target.st_ino):
            return True
    return False


def _writes_utf8(stream) -> bool:
    """Whether ``stream`` encodes UTF-8. The table goes straight to a console only then; to a stream that cannot
    hold its dashes and Greek letters (``PYTHONIOENCODING=ascii``) it is rendered as text and given to ``echo``,
    which writes its UTF-8 as it does for every other report."""
    import codecs

    try:
        return codecs.lookup(getattr(stream, "encoding", None) or "ascii").name == "utf-8"
    except LookupError:
        return False


def _stdout_width() -> int:
    """The table width for --output: stdout's terminal width, 80 when stdout is not a terminal."""
    if not sys.stdout.isatty():
        return 80
    import shutil  # (and the archive modules it imports) only for a terminal

    return shutil.get_terminal_size((80, 24)).columns
