"""Bounded work (issue 22 items 8 and 9): --jobs never exceeds the CPUs or the chunks, a worker that dies fails
the run with exit 3 instead of hanging, a run too big for the memory available is refused before any work,
ranges whose values overflow are errors at load, and the worst-case search's time estimate.

Each test builds the attack; a test that could hang (a dead worker) runs under an alarm, so a hang fails it.
"""

from __future__ import annotations

import dataclasses
import os
import signal
from contextlib import contextmanager
from pathlib import Path

import pytest

from stabcheck import batch
from stabcheck.io.aircraft_file import load_file
from tests.conftest import ROOT
from tests.test_envelope_spec import U10, envelope, problems, text

B747 = ROOT / "tests/data/reference/etkin-747-cruise.yaml"
PARENT = os.getpid()


@contextmanager
def deadline(seconds: int):
    """Fail (instead of hanging) when the block takes longer than ``seconds``."""

    def expired(signum, frame):
        raise TimeoutError(f"still running after {seconds} s: the run hangs")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def _killed_in_a_worker(*task):
    """The chunk function of a worker that is killed by a signal (the parent, if it ever ran it, is not)."""
    if os.getpid() != PARENT:
        os.kill(os.getpid(), signal.SIGKILL)
    raise AssertionError("the chunk ran in the parent process: no pool was started")


def _exits_in_a_worker(*task):
    if os.getpid() != PARENT:
        os._exit(1)
    raise AssertionError("the chunk ran in the parent process: no pool was started")


# --- item 9: --jobs is bounded, a dead worker fails the run -------------------------------------------------------


@pytest.mark.parametrize(
    ("jobs", "chunks", "cpus", "expected"),
    [(64, 1000, 2, 2), (64, 3, 8, 3), (0, 1000, 2, 2), (0, 1, 8, 1), (2, 1000, 8, 2), (5, None, 3, 3), (1, 9, 8, 1)],
)
def test_workers_are_at_most_the_chunks_and_the_cpus(monkeypatch, jobs, chunks, cpus, expected):
    monkeypatch.setattr(batch, "cpus_available", lambda: cpus)
    assert batch._workers(jobs, chunks) == expected


def test_cpus_available_is_the_affinity_mask_where_there_is_one():
    if hasattr(os, "process_cpu_count"):
        assert batch.cpus_available() == (os.process_cpu_count() or 1)
    elif hasattr(os, "sched_getaffinity"):
        assert batch.cpus_available() == len(os.sched_getaffinity(0))
    else:
        assert batch.cpus_available() == (os.cpu_count() or 1)


def test_a_single_chunk_never_starts_a_pool(monkeypatch):
    """--jobs 8 on one chunk runs in this process: the chunk function sees the parent's pid."""

    monkeypatch.setattr(batch, "cpus_available", lambda: 8)
    seen = []
    original = batch._check_chunk

    def spy(*task):
        seen.append(os.getpid())
        return original(*task)

    monkeypatch.setattr(batch, "_check_chunk", spy)
    conditions = load_file(B747).conditions * 3
    results = batch.check_conditions(conditions, jobs=8, chunk=100)
    assert len(results) == 3 and seen == [PARENT]


@pytest.mark.parametrize("dying", [_killed_in_a_worker, _exits_in_a_worker])
def test_a_worker_that_dies_raises_a_worker_error_without_hanging(monkeypatch, dying):

    monkeypatch.setattr(batch, "cpus_available", lambda: 2)
    monkeypatch.setattr(batch, "_check_chunk", dying)
    conditions = load_file(B747).conditions * 6
    with deadline(60), pytest.raises(batch.WorkerError, match="died before its chunk was done"):
        batch.check_conditions(conditions, jobs=2, chunk=1)


def test_a_worker_that_cannot_start_raises_a_worker_error(monkeypatch):
    from concurrent.futures import ProcessPoolExecutor

    def no_fork(self, fn, /, *args, **kwargs):
        raise OSError(11, "Resource temporarily unavailable")

    monkeypatch.setattr(batch, "cpus_available", lambda: 2)
    monkeypatch.setattr(ProcessPoolExecutor, "submit", no_fork)
    with deadline(60), pytest.raises(batch.WorkerError, match="could not start"):
        batch.check_conditions(load_file(B747).conditions * 4, jobs=2, chunk=1)


def test_a_dead_worker_is_exit_3_with_the_reason_through_the_command(monkeypatch, run_cli, tmp_path):
    """The command with --jobs 2 on a file of several conditions: a killed worker is exit 3 and the reason."""
    text = B747.read_text()
    head, _, body = text.partition("conditions:\n")
    many = head + "conditions:\n" + "".join(body.replace("name: ", f"name: c{i} ", 1) for i in range(4))
    path = tmp_path / "four.yaml"
    path.write_text(many)
    assert run_cli(path).exit_code in (0, 1)  # the file itself is fine
    monkeypatch.setattr(batch, "cpus_available", lambda: 2)
    monkeypatch.setattr(batch, "_check_chunk", _killed_in_a_worker)
    from stabcheck import engine

    whole = engine.check_conditions  # one condition a chunk, so four chunks share the pool
    monkeypatch.setattr(engine, "check_conditions", lambda *a, chunk, jobs: whole(*a, chunk=1, jobs=jobs))
    with deadline(60):
        result = run_cli("--jobs", "2", path)
    assert result.exit_code == 3, result.stderr
    assert "WorkerError" in result.stderr and "died before its chunk was done" in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize("output_format", ["csv", "json"])
def test_an_envelope_spreads_its_chunks_over_jobs_with_the_bytes_of_jobs_1(
    monkeypatch, run_cli, tmp_path, output_format
):
    """A sweep's grid chunks and a Monte Carlo's sample chunks go to the --jobs processes (issue 25 item 5): the
    reports are those of --jobs 1, byte for byte."""
    from stabcheck.envelope import run

    text = (ROOT / "aircraft" / "navion-uncertain.yaml").read_text()
    assert "samples: 10000" in text and "    uncertainty:\n" in text
    uncertain = tmp_path / "uncertain.yaml"
    uncertain.write_text(
        text.replace("samples: 10000", "samples: 300").replace(
            "    uncertainty:\n", "    sweep:\n      coefficients.Cnp: [-0.0575, -0.03]\n    uncertainty:\n", 1
        )
    )
    monkeypatch.setattr(batch, "cpus_available", lambda: 2)
    monkeypatch.setattr(run, "CHUNK", 32)  # 84 grid points in 3 chunks; each point's 300 samples in 10
    submitted = []
    real = batch.LocalPool.submit
    monkeypatch.setattr(batch.LocalPool, "submit", lambda self, f, task: submitted.append(f) or real(self, f, task))
    for path in (ROOT / "aircraft" / "navion-envelope.yaml", uncertain):
        before = len(submitted)
        local = run_cli(path, "--format", output_format, "--jobs", "1")
        assert local.exit_code in (0, 1) and len(submitted) == before, local.stderr  # --jobs 1: no pool
        with deadline(120):
            spread = run_cli(path, "--format", output_format, "--jobs", "2")
        assert spread.exit_code == local.exit_code and spread.stdout_bytes == local.stdout_bytes
    assert {f.__name__ for f in submitted} == {"_grid_chunk", "_sample_chunk"}
    assert submitted.count(run._sample_chunk) == 20


# --- item 8b: values that overflow are errors at load, naming the key ----------------------------------------------

OVERFLOWS = [
    # (the tail of the condition, the key named, its line offset from the tail's first line, its column)
    ("    sweep:\n      coefficients.Clp: {from: -1e308, to: 1e308, steps: 3}\n", "sweep.coefficients.Clp", 1, 7),
    ("    sweep:\n      coefficients.Cnb: {from: -1.7e308, to: 1.7e308, steps: 2}\n", "sweep.coefficients.Cnb", 1, 7),
    (U10 + "      coefficients.CLa: {relative: 1e308}\n", "uncertainty.coefficients.CLa.relative", 2, 26),
    (
        U10 + "      coefficients.Cmq: {relative: 1e307, distribution: normal}\n",
        "uncertainty.coefficients.Cmq.relative",
        2,
        26,
    ),
    (U10 + "      coefficients.Cnb: {sigma: 1e308}\n", "uncertainty.coefficients.Cnb.sigma", 2, 26),
    (U10 + "      coefficients.Cnb: {from: -1.7e308, to: 1.7e308}\n", "uncertainty.coefficients.Cnb", 2, 7),
]


@pytest.mark.parametrize(("tail", "key", "offset", "column"), OVERFLOWS)
def test_a_value_that_overflows_is_exit_2_at_load_naming_the_key(run_cli, tmp_path, tail, key, offset, column):
    source, start = text(tail)
    path = tmp_path / "overflow.yaml"
    path.write_text(source)
    result = run_cli(path)
    assert result.exit_code == 2, result.stderr
    assert f"{path}:{start + offset}:{column}: conditions[0].{key}: " in result.stderr, result.stderr
    assert "overflows" in result.stderr and "Traceback" not in result.stderr


def test_a_range_to_near_the_largest_float_is_accepted_with_finite_values():
    """{from: 1, to: 1e308, steps: 3} does not overflow: its values are 1, 5e307 and 1e308 (not inf)."""
    sweep = envelope("    sweep:\n      V: {from: 1, to: 1e308, steps: 3}\n").sweep
    assert sweep.axes[0].values == pytest.approx((1.0, 5e307, 1e308), rel=1e-15)
    assert problems("    sweep:\n      V: {from: 1, to: 1e308, steps: 3}\n")[0] == []


def test_range_values_of_a_usual_range_are_unchanged():
    """The values of an ordinary range are the formula start + (stop - start) * i / (steps - 1) to the bit."""
    values = envelope("    sweep:\n      V: {from: 130, to: 260, steps: 14}\n").sweep.axes[0].values
    assert values == tuple(130 + 130 * i / 13 for i in range(14))


# --- item 8a: a run that cannot fit in memory is refused before any work ------------------------------------------

NAVION_ENVELOPE = ROOT / "aircraft/navion-envelope.yaml"


def test_a_run_beyond_the_memory_available_is_refused_before_any_work(monkeypatch, run_cli):
    from stabcheck.envelope import options

    needed = 84 * options.BYTES_PER_GRID_POINT  # the shipped file's 14 x 3 x 2 grid points
    monkeypatch.setattr(options, "memory_available", lambda: needed - 1)
    monkeypatch.setattr(batch, "check_chunks", lambda *a, **k: pytest.fail("work started before the refusal"))
    result = run_cli(NAVION_ENVELOPE)
    assert result.exit_code == 2, result.stderr
    assert f"about {needed / 1e9:.3g} GB of memory (84 grid points" in result.stderr
    assert f"{(needed - 1) / 1e9:.3g} GB is available" in result.stderr and "fewer steps" in result.stderr


@pytest.mark.parametrize("available", [84 * 45_000 * 100, None])
def test_a_run_that_fits_or_whose_memory_is_unknown_is_checked(monkeypatch, run_cli, available):
    from stabcheck.envelope import options

    reference = run_cli("--format", "json", NAVION_ENVELOPE)
    monkeypatch.setattr(options, "memory_available", lambda: available)
    result = run_cli("--format", "json", NAVION_ENVELOPE)
    assert result.exit_code == reference.exit_code and result.exit_code in (0, 1)
    assert result.stdout == reference.stdout


def test_memory_available_is_the_kernels_figure():
    from stabcheck.envelope.options import memory_available

    got = memory_available()
    physical = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    assert got is not None and 0 < got <= physical
    if os.path.exists("/proc/meminfo"):
        fields = dict(line.split(":", 1) for line in Path("/proc/meminfo").read_text().splitlines())
        expected = int(fields["MemAvailable"].split()[0]) * 1024
        assert abs(got - expected) < 0.2 * physical  # read a moment apart: the figure moves


def test_the_bytes_per_grid_point_is_not_an_underestimate(tmp_path):
    """The peak memory traced (tracemalloc) over checking the shipped envelope and writing its JSON report, per
    grid point, is within BYTES_PER_GRID_POINT."""
    import tracemalloc

    from stabcheck import engine
    from stabcheck.envelope.options import BYTES_PER_GRID_POINT

    engine.check_file(str(NAVION_ENVELOPE))  # imports and caches first
    tracemalloc.start()
    try:
        base = tracemalloc.get_traced_memory()[0]
        engine.Report((engine.check_file(str(NAVION_ENVELOPE)),)).to_json()
        peak = tracemalloc.get_traced_memory()[1] - base
    finally:
        tracemalloc.stop()
    assert 0.5 * BYTES_PER_GRID_POINT < peak / 84 <= BYTES_PER_GRID_POINT


# --- item 8c: the worst-case search's estimated time ----------------------------------------------------------------


def test_seconds_left_is_evaluations_times_time_per_evaluation_times_points_left():
    from stabcheck.envelope.options import seconds_left

    assert seconds_left(300, 0.002, 10) == pytest.approx(6.0)
    assert seconds_left(300, 0.002, 0) == 0.0


@pytest.mark.parametrize(
    ("seconds", "shown"),
    [(None, ""), (0.2, "worst case: about 1 s left"), (42.4, "worst case: about 42 s left"), (600, "about 10 min")],
)
def test_the_bar_shows_about_n_s_left(seconds, shown):
    from stabcheck.report.progress import about_left

    assert shown in about_left(seconds) and (shown == "") == (about_left(seconds) == "")


class _Told:
    """A Progress that records what it is told."""

    def __init__(self):
        self.left: list[float] = []
        self.at: list[float] = []

    def start(self, total):
        pass

    def advance(self, count):
        pass

    def stop(self):
        pass

    def remaining(self, seconds):
        import time

        self.left.append(seconds)
        self.at.append(time.perf_counter())


def test_worst_case_tells_its_estimate_after_each_stacked_evaluation(monkeypatch, tmp_path):
    """Four grid points searched together: after each stacked evaluation of their searches the estimate is the
    evaluations left in their budget x the time an evaluation has taken (it ends at 0), and the first estimate is
    the time the search then takes, within a factor 20."""
    import time

    from stabcheck import engine
    from stabcheck.config import default_config
    from stabcheck.envelope.options import EnvelopeOptions

    tail = "    sweep:\n      V: [150, 170, 190, 210]\n" + U10 + "      coefficients.Cnb: {relative: 0.3}\n"
    path = tmp_path / "worst.yaml"
    path.write_text(text(tail)[0])
    monkeypatch.setattr("stabcheck.envelope.run.SEARCH_ITERATIONS", 2)  # a short search: the estimate is the same
    monkeypatch.setattr("stabcheck.envelope.run.SEARCH_POPULATION", 3)
    import scipy.optimize  # noqa: F401 (imported before the first search, whose time is the estimate's)

    told = _Told()
    config = default_config()
    config = dataclasses.replace(config, rules={k: v for k, v in config.rules.items() if k == "spiral-time-to-double"})
    engine.check_file(str(path), config=config, envelope_options=EnvelopeOptions(worst_case=True, progress=told))
    end = time.perf_counter()
    assert len(told.left) >= 2 + 2 + 1  # the seeds, the initial population, two generations (then the polish), the end
    assert told.left[0] > 0 and told.left[-1] == 0.0
    took = end - told.at[0]
    assert took / 20 < told.left[0] < took * 20  # a shared machine's timings: only the order of magnitude


def test_no_estimate_without_worst_case(tmp_path):
    from stabcheck import engine
    from stabcheck.envelope.options import EnvelopeOptions

    tail = "    sweep:\n      V: [150, 170]\n" + U10 + "      coefficients.Cnb: {relative: 0.3}\n"
    path = tmp_path / "mc.yaml"
    path.write_text(text(tail)[0])
    told = _Told()
    engine.check_file(str(path), envelope_options=EnvelopeOptions(progress=told))
    assert told.left == []


def test_the_estimate_never_reaches_a_pipe():
    import io

    from stabcheck.report.progress import ProgressBar

    stream = io.StringIO()
    bar = ProgressBar(stream)
    bar.start(10_000)
    bar.remaining(42.0)
    bar.advance(10)
    bar.stop()
    assert stream.getvalue() == ""
