"""--dask ADDRESS (issue 25 item 5): the chunks of a sweep and of a Monte Carlo sent to a Dask cluster give the
bytes --jobs 1 gives, in every output format tested; without dask.distributed, with an address that answers
nothing or with --jobs too the command says why (exit 2, no traceback); a worker that dies fails the run (exit 3).

The cluster is a LocalCluster of two worker processes, one thread each, started once for the module; the runs
are small (a few seconds of work) and cut into many chunks (envelope.run.CHUNK lowered), so the chunks run on
both workers and come back out of order.
"""

from __future__ import annotations

import builtins
import os
import signal

import pytest

from stabcheck import batch
from stabcheck.envelope import run
from tests.conftest import ROOT

distributed = pytest.importorskip("distributed", reason="dask.distributed is not installed (pip install '.[dask]')")

PARENT = os.getpid()
ENVELOPE = ROOT / "aircraft" / "navion-envelope.yaml"  # 84 grid points
UNCERTAIN = ROOT / "aircraft" / "navion-uncertain.yaml"  # 10 000 samples at one point


@pytest.fixture(scope="module")
def address():
    """The scheduler of a LocalCluster of two worker processes. A chunk that kills its worker is not given to
    another (allowed-failures 0), so the dying-worker test is quick."""
    import dask

    with (
        dask.config.set({"distributed.scheduler.allowed-failures": 0}),
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0", worker_dashboard_address=":0"
        ) as cluster,
    ):
        yield cluster.scheduler_address


def _both(run_cli, address, monkeypatch, *args) -> tuple:
    """The run with --jobs 1 and with --dask ADDRESS (both Ran), and the names of the chunk functions the second
    sent to the cluster."""
    sent: list = []
    real = batch.DaskPool.submit
    monkeypatch.setattr(batch.DaskPool, "submit", lambda self, f, task: sent.append(f.__name__) or real(self, f, task))
    local = run_cli(*args, "--jobs", "1")
    assert not sent
    return local, run_cli(*args, "--dask", address), sent


@pytest.mark.parametrize("output_format", ["csv", "json", "table"])
def test_a_sweep_on_the_cluster_is_byte_identical_to_jobs_1(run_cli, address, monkeypatch, output_format):
    monkeypatch.setattr(run, "CHUNK", 9)  # 84 grid points in 10 chunks
    local, cluster, sent = _both(run_cli, address, monkeypatch, ENVELOPE, "--format", output_format)
    assert local.exit_code == cluster.exit_code == 0, cluster.stderr
    assert sent == ["_check_chunk"] + ["_grid_chunk"] * 10  # the nominal condition, then the grid's chunks
    assert local.stdout_bytes.count(b"\n") > (10 if output_format == "table" else 84)  # every grid point was judged
    assert cluster.stdout_bytes == local.stdout_bytes


def _uncertain_sweep(tmp_path):
    """aircraft/navion-uncertain.yaml at 300 samples, swept over two values of Cnp: 600 conditions."""
    text = UNCERTAIN.read_text()
    assert "samples: 10000" in text and "    uncertainty:\n" in text
    text = text.replace("samples: 10000", "samples: 300").replace(
        "    uncertainty:\n", "    sweep:\n      coefficients.Cnp: [-0.0575, -0.03]\n    uncertainty:\n", 1
    )
    path = tmp_path / "uncertain-sweep.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize("output_format", ["csv", "json"])
def test_a_monte_carlo_on_the_cluster_is_byte_identical_to_jobs_1(
    run_cli, address, monkeypatch, tmp_path, output_format
):
    monkeypatch.setattr(run, "CHUNK", 32)  # each point's 300 samples in 10 chunks
    local, cluster, sent = _both(run_cli, address, monkeypatch, _uncertain_sweep(tmp_path), "--format", output_format)
    assert local.exit_code == cluster.exit_code, cluster.stderr
    assert sent == ["_check_chunk"] + ["_sample_chunk"] * 20
    assert local.exit_code in (0, 1)  # judged
    assert (b"p_low" if output_format == "csv" else b'"probability"') in local.stdout_bytes  # a Monte Carlo ran
    assert cluster.stdout_bytes == local.stdout_bytes


def test_the_chunks_ran_on_the_workers(address, monkeypatch):
    """The sample chunks are computed in the workers' processes, not in this one."""
    pool = batch.DaskPool.connect(address)
    try:
        pids = list(batch.ordered(os.getpid, [()] * 8, pool))
    finally:
        pool.close()
    assert len(pids) == 8 and PARENT not in pids


def test_without_dask_distributed_the_command_says_how_to_install_it(run_cli, monkeypatch):
    real = builtins.__import__

    def no_distributed(name, *args, **kwargs):
        if name == "distributed" or name.startswith("distributed."):
            raise ImportError(f"No module named {name!r}")
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_distributed)
    result = run_cli(ENVELOPE, "--dask", "tcp://127.0.0.1:8786")
    assert result.exit_code == 2, result.stderr
    assert "--dask needs dask.distributed: install it with pip install 'stabcheck[dask]'" in result.stderr
    assert "Traceback" not in result.stderr and result.stdout == ""


def test_an_address_that_answers_nothing_is_exit_2_without_a_traceback(run_cli, monkeypatch):
    import socket

    with socket.socket() as bound:  # a port of this machine that nobody listens on
        bound.bind(("127.0.0.1", 0))
        port = bound.getsockname()[1]
    monkeypatch.setattr(batch, "DASK_CONNECT_SECONDS", 1)
    result = run_cli(ENVELOPE, "--dask", f"tcp://127.0.0.1:{port}")
    assert result.exit_code == 2, result.stderr
    assert f"--dask tcp://127.0.0.1:{port}: cannot reach the Dask scheduler" in result.stderr
    assert "Traceback" not in result.stderr and result.stdout == ""


@pytest.mark.parametrize("address_text", ["nonsense", "tcp://host-without-port", "http://127.0.0.1:8786"])
def test_an_address_that_is_not_one_is_exit_2(run_cli, address_text):
    result = run_cli(ENVELOPE, "--dask", address_text)
    assert result.exit_code == 2, result.stderr
    assert f"--dask {address_text}: not the address of a Dask scheduler" in result.stderr
    assert "Traceback" not in result.stderr


def test_dask_with_jobs_is_a_usage_error(run_cli):
    result = run_cli(ENVELOPE, "--dask", "tcp://127.0.0.1:8786", "--jobs", "2")
    assert result.exit_code == 2
    assert "--dask and --jobs cannot be given together" in result.stderr


def _killed_in_a_worker(*task):
    """The chunk function of a worker that is killed by a signal (never this process: only in a Dask worker)."""
    try:
        distributed.get_worker()
    except ValueError:
        raise AssertionError("the chunk ran in the test's process, not on the cluster") from None
    os.kill(os.getpid(), signal.SIGKILL)


def test_a_worker_that_dies_fails_the_run_with_exit_3(run_cli, address, monkeypatch, tmp_path):
    """Last in the module: the killed worker's nanny starts it again, the other worker is untouched."""
    monkeypatch.setattr(run, "CHUNK", 32)
    monkeypatch.setattr(run, "_sample_chunk", _killed_in_a_worker)
    result = run_cli(_uncertain_sweep(tmp_path), "--format", "json", "--dask", address)
    assert result.exit_code == 3, result.stderr
    assert "WorkerError" in result.stderr and "died before its chunk was done" in result.stderr
    assert "Traceback" not in result.stderr
