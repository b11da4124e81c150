"""The public Python API: what the command does, without a subprocess.

    >>> import stabcheck
    >>> report = stabcheck.check(["aircraft/navion.yaml"])
    >>> report.passed
    True
    >>> mode = report.files[0].conditions[0].modes["short_period"]
    >>> round(mode.exact.damping_ratio, 3)
    0.696

``load`` raises ``InputError`` with the same FILE:LINE:COL problems the command
prints; ``check`` keeps each file's error in its result, as the command does.
``export`` gives the state matrices (``stabcheck export``), ``diff`` compares two
revisions (``stabcheck diff``).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import replace
from os import PathLike

from stabcheck import engine
from stabcheck.batch import DaskPool
from stabcheck.config import Config, Configurations, load_config
from stabcheck.engine import Report
from stabcheck.io.aircraft_file import load_file, load_mapping, load_text
from stabcheck.io.walk import WalkResult, expand_paths
from stabcheck.model import Aircraft, FlightCondition
from stabcheck.physics.analysis import ConditionAnalysis
from stabcheck.physics.analysis import analyse as _analyse


def load(source: str | PathLike | Mapping) -> Aircraft:
    """Read and validate one aircraft file (format 1). Raises InputError listing every problem.

    ``source`` is one of:

    - a path (``pathlib.Path`` or ``str``): the file;
    - a ``str`` holding a line break: the YAML text itself, named ``<text>`` in errors (a one-line
      ``str`` is always a path; a path with a line break in it is given as a ``pathlib.Path``);
    - a mapping: the document as YAML would read it (``yaml.safe_load`` of a file), named ``<mapping>``
      in errors, which then give no line.

    Relative ``avl:`` paths of text and mappings are taken from the current folder. The records returned
    are frozen dataclasses: vary one with ``dataclasses.replace`` (for example
    ``replace(condition, V=60.0)``) and ``analyse`` the new record.
    """
    if isinstance(source, Mapping):
        return load_mapping(source)
    if isinstance(source, str) and ("\n" in source or "\r" in source):
        return load_text(source)
    return load_file(source)


def analyse(condition: FlightCondition) -> ConditionAnalysis:
    """Exact and asymptotic modes of one flight condition (``load(path).conditions[i]``)."""
    return _analyse(condition)


def check(
    paths: Iterable[str | PathLike],
    profile: str | None = None,
    config: Config | Configurations | str | PathLike | None = None,
    aircraft_class: str | None = None,
    category: str | None = None,
    exclude: tuple[str, ...] = (),
    worst_case: bool = False,
    min_probability: float = 0.95,
    progress=None,
    jobs: int | DaskPool = 1,
    no_config: bool = False,
    strict: bool = False,
    stream: bool = False,
    listed: bool = False,
) -> Report:
    """Check files (or folders of them) as ``stabcheck FILE...`` does and return the Report.

    ``profile``: ``notes`` (default), ``mil-f-8785c``, ``cs-25`` or ``cs-23``; ``config``: a Config (for every
    file), the path of a configuration file (for every file: --config), or a config.Configurations (default: each file's
    nearest stabcheck.yaml or pyproject.toml, as the command finds it; ``no_config``: the shipped defaults,
    --no-config); ``aircraft_class`` and ``category`` override the files' (the command's --class, --category);
    ``exclude``: glob patterns of paths not to enter (added to the configuration's). Folders are walked by
    io.walk.expand_paths; ``-`` reads one file from standard input. Swept and uncertain conditions (docs/envelopes.md
    §5): ``worst_case`` searches the uncertainty box per rule (--worst-case); a rule whose P(pass) at
    a grid point is below ``min_probability`` fails (--min-probability); ``progress``
    (envelope.run.Progress) is told of the work done; ``jobs`` processes share the conditions' chunks (0:
    every core; the command's --jobs), or a batch.DaskPool sends them to its Dask cluster (--dask); ``strict``: a
    warning (plausibility, signs) fails the gate, exit code 1 (--strict); ``stream``: the grid points of swept and
    uncertain conditions are computed as a report reads them and not kept (envelope.options.EnvelopeOptions.stream;
    the report must be written before ``progress`` is stopped, by the caller); ``listed``: the report will list
    every grid point, so a file with more than envelope.options.MAX_LISTED_POINTS is an error. Raises
    config.ConfigError for a configuration that cannot be used, ValueError for a ``min_probability`` outside
    [0, 1].
    """
    from stabcheck.envelope.options import EnvelopeOptions

    if not 0.0 <= min_probability <= 1.0:
        raise ValueError(f"min_probability must be between 0 and 1, found {min_probability}")
    options = EnvelopeOptions(worst_case, float(min_probability), progress, stream, listed)
    names = [str(p) for p in paths]
    if isinstance(config, Configurations):
        configurations = config
    elif isinstance(config, Config):
        configurations = Configurations(fixed=config)
    else:
        configurations = Configurations(config, no_config, profile)
    walk = WalkResult()
    for name in names:  # each named path walked with the excludes of its own configuration
        found = expand_paths([name], (*configurations.for_path(name).exclude, *exclude))
        walk = WalkResult(walk.entries + found.entries, walk.skipped + found.skipped, walk.excluded + found.excluded)
    configs = {e.path: configurations.for_path(e.path) for e in walk.entries}  # every one read before any work
    first = next(iter(configs.values()), None) or configurations.for_path(names[0] if names else ".")
    report = engine.check_walk(walk, first.profile, None, aircraft_class, category, options, jobs, configs)
    return replace(report, strict=True) if strict else report


EXPORT_FORMATS = ("json", "python", "mat")


def export(path: str | PathLike, export_format: str = "json", target=None) -> str | None:
    """The state-space A, B (C = I, D = 0) of x' = A x + B u of every condition and motion of one file, as
    ``stabcheck export FILE`` writes them (docs/file-format.md §8 and §10).
    A swept or uncertain condition is exported at its nominal point, and
    the export's ``notice`` says so (physics.statespace.nominal_notice).

    ``json``: the JSON text (A and B rows, state and input names and units, axes); ``python``: Python source that
    builds python-control ``ss`` objects; ``mat``: writes a MATLAB file to ``target`` (a path or a
    binary file) through scipy.io.savemat and returns None; a path is written by io.safe_files.write_atomic
    (OSError, UnsafeFileError when it is a link, a FIFO or the file read). Raises InputError as ``load`` does.
    """
    import json

    from stabcheck.physics import statespace

    aircraft = load_file(path)
    if export_format == "json":
        return json.dumps(statespace.as_json(aircraft), indent=2, ensure_ascii=False, allow_nan=False) + "\n"
    if export_format == "python":
        return statespace.python_source(aircraft)
    if export_format == "mat":
        if isinstance(target, (str, PathLike)):  # a path: written whole or not at all, as every report
            import io

            from stabcheck.io.safe_files import write_atomic

            buffer = io.BytesIO()
            statespace.write_mat(aircraft, buffer)
            write_atomic(target, buffer.getvalue(), inputs=[path])
        else:
            statespace.write_mat(aircraft, target)
        return None
    raise ValueError(f"unknown export format {export_format!r}; expected one of {', '.join(EXPORT_FORMATS)}")


def diff(
    old: str | PathLike,
    new: str | PathLike,
    profile: str | None = None,
    config: Config | str | PathLike | None = None,
    aircraft_class: str | None = None,
    category: str | None = None,
    no_config: bool = False,
):
    """Check two revisions of an aircraft file and compare them (report.diff.Diff), as ``stabcheck diff`` does.

    Options as for ``check``; both files are judged under one configuration: ``config``, else NEW's nearest
    (``no_config``: the shipped defaults), so a regression is a change of the design, never of where the
    revisions lie. ``Diff.exit_code``: 2 a file could not be checked, 1 a rule that passed in
    ``old`` fails in ``new``, else 0.
    """
    from stabcheck.report.diff import compare

    names = [str(old), str(new)]
    if not isinstance(config, Config):
        config = load_config([str(new)], None if config is None else str(config), profile, no_config=no_config)
    before, after = (engine.check_file(n, config.profile, config, aircraft_class, category) for n in names)
    return compare(before, after, config.profile)
