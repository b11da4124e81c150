"""Grid points streamed to the report as they are computed (docs/envelopes.md §5), held against the kept points.

The command streams a swept or uncertain condition's points to --format csv, json, parquet and the summary table
(envelope.options.EnvelopeOptions.stream: computed part by part as the report writes them, only the summaries
kept). The reference is the same command with nothing streamed (report.STREAMED_FORMATS emptied: every point
computed first and kept, as before streaming), so the two must give the same bytes (CSV, Parquet, table) or the
same document (JSON: its summary keys follow the points when streamed, its keys and values unchanged), on the
shipped examples and on a grid cut into chunks of one point (envelope.run.CHUNK), some of which are not valid
flight conditions (no modes, no rules: a CSV chunk with fewer columns than the header). The peak memory of a
streamed sweep does not grow with its size (slow).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from stabcheck import report as reports
from stabcheck.envelope import options as sizes
from stabcheck.envelope import run
from tests.conftest import nonempty
from tests.test_envelope_columns import TEXT
from tests.test_envelope_summary import NAVION, UNCERTAIN

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = nonempty(
    sorted(
        {
            p.relative_to(ROOT).as_posix()
            for g in ("*envelope*.yaml", "*uncertain*.yaml")
            for p in (ROOT / "aircraft").glob(g)
        }
    ),
    "shipped envelope examples",
)
PROFILES = ((), ("--profile", "mil-f-8785c", "--class", "I", "--category", "B"))


def _run(run_cli, tmp_path, streamed: bool, output_format: str, *args, chunk: int | None = None):
    """(exit code, the report's bytes, stderr) of ``stabcheck --format FORMAT -o FILE ARGS``, streamed or not,
    with grid points ``chunk`` at a time (default envelope.run.CHUNK)."""
    target = tmp_path / f"{'streamed' if streamed else 'kept'}.{output_format}"
    with pytest.MonkeyPatch.context() as patch:
        if not streamed:
            patch.setattr(reports, "STREAMED_FORMATS", frozenset())
        if chunk is not None:
            patch.setattr(run, "CHUNK", chunk)
        ran = run_cli("--format", output_format, "-o", target, *args, cwd=ROOT)
    return ran.exit_code, target.read_bytes() if target.exists() else b"", ran.stderr


def _both(run_cli, tmp_path, output_format: str, *args, chunk: int | None = None):
    return [_run(run_cli, tmp_path, s, output_format, *args, chunk=chunk) for s in (True, False)]


FORMATS = ["csv", "table", "json"]
try:
    import pyarrow  # noqa: F401

    FORMATS.append("parquet")
except ImportError:
    pass


@pytest.mark.parametrize("profile", PROFILES, ids=["notes", "mil"])
@pytest.mark.parametrize("output_format", FORMATS)
@pytest.mark.parametrize("example", EXAMPLES)
def test_streamed_reports_of_the_examples_are_the_kept_ones(run_cli, tmp_path, example, output_format, profile):
    streamed, kept = _both(run_cli, tmp_path, output_format, *profile, example)
    assert streamed[0] == kept[0] and streamed[2] == kept[2]
    if output_format == "json":
        assert json.loads(streamed[1]) == json.loads(kept[1])
    else:
        assert streamed[1] == kept[1]
    assert streamed[1]


@pytest.mark.parametrize("output_format", FORMATS)
def test_a_grid_of_one_point_chunks_with_invalid_points_streams_as_kept(run_cli, tmp_path, output_format):
    """27 points, one a chunk; those with mass.C = 1e-300 have no modes or rules (fewer columns than the header)."""
    path = tmp_path / "grid.yaml"
    path.write_text(TEXT)
    streamed, kept = _both(run_cli, tmp_path, output_format, path, chunk=1)
    assert streamed[0] == kept[0] == 1
    if output_format == "json":
        document = json.loads(streamed[1])
        assert document == json.loads(kept[1])
        points = document["files"][0]["conditions"][0]["points"]
        assert len(points) == 27 and sum(p["problem"] is not None for p in points) == 9
    else:
        assert streamed[1] == kept[1]
    if output_format == "csv":
        rows = streamed[1].decode().split("\r\n")
        assert len(rows) == 1 + 27 + 1 and all(r.count(",") == rows[0].count(",") for r in rows[1:28])


@pytest.mark.parametrize("output_format", ["csv", "json"])
def test_an_uncertain_grid_in_chunks_streams_as_kept(run_cli, tmp_path, output_format):
    path = tmp_path / "uncertain.yaml"
    path.write_text(NAVION + UNCERTAIN)
    streamed, kept = _both(run_cli, tmp_path, output_format, "--worst-case", path, chunk=2)
    assert streamed[0] == kept[0]
    if output_format == "json":
        got = json.loads(streamed[1])
        assert got == json.loads(kept[1]) and got["files"][0]["conditions"][0]["uncertainty"]["redrawn"] >= 0
    else:
        assert streamed[1] == kept[1]


def test_the_streamed_json_puts_the_summaries_after_the_points(run_cli):
    """docs/output.md §4.2: the keys are the kept document's; the summaries and verdicts follow the points."""
    ran = run_cli("--format", "json", "aircraft/navion-uncertain.yaml", cwd=ROOT)
    document = json.loads(ran.stdout)
    assert list(document)[-2:] == ["files", "passed"]
    assert list(document["files"][0])[-2:] == ["conditions", "passed"]
    assert list(document["files"][0]["conditions"][0])[-4:] == ["points", "uncertainty", "points_passed", "passed"]


@pytest.mark.parametrize(
    "args", [("--format", "junit"), ("--format", "github"), ("--format", "html"), ("--all-points",)]
)
def test_reports_listing_every_point_refuse_a_grid_beyond_their_size(run_cli, monkeypatch, tmp_path, args):
    monkeypatch.setattr(sizes, "MAX_LISTED_POINTS", 26)
    path = tmp_path / "grid.yaml"
    path.write_text(TEXT)
    ran = run_cli(*args, path)
    assert ran.exit_code == 2
    assert "27 grid points are too many for a report that lists every one (at most 26" in ran.stderr
    assert run_cli("--format", "csv", path).exit_code == 1  # streamed: any size


def test_a_streamed_run_is_estimated_at_its_chunk_not_its_grid():
    from stabcheck.io.aircraft_file import load_text

    steps = 10_000
    sweep = (
        f"    sweep:\n      coefficients.Clb: {{from: -0.1, to: 0.02, steps: {steps}}}\n"
        f"      coefficients.Cnb: {{from: 0.02, to: 0.12, steps: {steps}}}\n"
    )
    aircraft = load_text(NAVION + sweep)
    assert sizes.memory_needed([aircraft]) == sizes.BYTES_PER_GRID_POINT * steps * steps
    assert sizes.memory_needed([aircraft], stream=True) == sizes.STREAMED_BYTES


PEAK = (
    "import resource, subprocess, sys; done = subprocess.run(sys.argv[1:], capture_output=True); "
    "print(done.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)"
)


def _peak_kib(tmp_path, steps: int, output_format: str) -> int:
    """Peak resident memory [KiB] of ``python -m stabcheck --format FORMAT -o FILE`` on a steps x steps sweep."""
    path = tmp_path / f"sweep{steps}.yaml"
    path.write_text(
        NAVION + f"    sweep:\n      coefficients.Cnb: {{from: 0.02, to: 0.12, steps: {steps}}}\n"
        f"      coefficients.Clb: {{from: -0.1, to: 0.02, steps: {steps}}}\n"
    )
    target = tmp_path / f"out{steps}.{output_format}"
    command = [sys.executable, "-m", "stabcheck", "--format", output_format, "-o", str(target), str(path)]
    code, peak = subprocess.run(
        [sys.executable, "-c", PEAK, *command], capture_output=True, text=True, check=True
    ).stdout.split()
    assert code == "1" and target.stat().st_size > 0  # the weak dihedral corner fails the spiral
    return int(peak)


@pytest.mark.slow
@pytest.mark.parametrize("output_format", FORMATS[:1] + FORMATS[3:])
def test_peak_memory_of_a_streamed_sweep_does_not_grow_with_its_size(tmp_path, output_format):
    """Issue 25: a 10^6-point sweep written as CSV (and Parquet) peaks at most 1.5x a 10^4-point one."""
    small = _peak_kib(tmp_path, 100, output_format)
    large = _peak_kib(tmp_path, 1000, output_format)
    assert large <= 1.5 * small, (small, large)
