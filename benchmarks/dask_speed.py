"""Monte Carlo speed per core, --jobs 1 against --dask on a LocalCluster of two workers (plain timing; not a test).

Run from the repository root, with the dask extra installed (pip install -e '.[dask]'):

    .venv/bin/python benchmarks/dask_speed.py                  # 400 000 samples of aircraft/navion-uncertain.yaml
    .venv/bin/python benchmarks/dask_speed.py --samples 100000

Runs the command as a subprocess (``stabcheck FILE --format csv``, stdout to /dev/null) on
aircraft/navion-uncertain.yaml with ``samples`` raised: once with 1 sample (the start-up), then with --jobs 1,
then with --dask against a LocalCluster(n_workers=2, threads_per_worker=1, processes=True) started here. Prints
the machine (nproc, load average), wall and CPU seconds of each run, conditions per second per core (the
samples over the CPU seconds of the process, or of the two workers as psutil reads them before and after, also
less what the idle workers spend, measured over IDLE_SECONDS before the run),
and what 10^9 conditions cost in core-hours at each speed.
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "aircraft" / "navion-uncertain.yaml"
STABCHECK = [sys.executable, "-m", "stabcheck"]
IDLE_SECONDS = 10


def _file(folder: Path, samples: int) -> Path:
    text = EXAMPLE.read_text()
    assert "samples: 10000" in text
    path = folder / f"navion-{samples}.yaml"
    path.write_text(text.replace("samples: 10000", f"samples: {samples}"))
    return path


def _run(path: Path, *options: str) -> tuple[float, float]:
    """(wall seconds, CPU seconds of the command's process) of one run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    began = time.perf_counter()
    done = subprocess.run([*STABCHECK, str(path), "--format", "csv", *options], stdout=subprocess.DEVNULL, check=False)
    wall = time.perf_counter() - began
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    assert done.returncode in (0, 1), f"exit {done.returncode}"
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def _worker_cpu(client) -> float:
    import psutil

    times = client.run(lambda: sum(psutil.Process().cpu_times()[:2]))
    return sum(times.values())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=400_000)
    samples = parser.parse_args().samples
    from distributed import Client, LocalCluster

    print(f"nproc {os.cpu_count()}, load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    with tempfile.TemporaryDirectory() as folder:
        one, big = _file(Path(folder), 1), _file(Path(folder), samples)
        start_wall, start_cpu = _run(one, "--jobs", "1")
        print(f"start-up (1 sample): {start_wall:.2f} s wall, {start_cpu:.2f} s CPU")
        wall, cpu = _run(big, "--jobs", "1")
        local = samples / (cpu - start_cpu)
        print(
            f"--jobs 1, {samples} samples: {wall:.2f} s wall, {cpu:.2f} s CPU; "
            f"{local:,.0f} conditions/s per core (CPU time less the start-up)"
        )
        with (
            LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster,
            Client(cluster) as client,
        ):
            _, dask_start = _run(one, "--dask", cluster.scheduler_address)  # and the workers import stabcheck once
            idle = _worker_cpu(client)
            time.sleep(IDLE_SECONDS)
            before = _worker_cpu(client)
            idle = (
                before - idle
            ) / IDLE_SECONDS  # CPU seconds a second the two idle workers spend (event loop, heartbeats)
            wall, cpu = _run(big, "--dask", cluster.scheduler_address)
            workers = _worker_cpu(client) - before
            remote, working = samples / workers, samples / max(workers - idle * wall, 1e-9)
            print(
                f"--dask (2 workers), {samples} samples: {wall:.2f} s wall, {cpu:.2f} s CPU in the command, "
                f"{workers:.2f} s CPU in the workers ({idle:.3f} s/s when idle); {remote:,.0f} conditions/s per "
                f"worker core ({working:,.0f} less the idle workers' own use); {samples / wall:,.0f} conditions/s "
                "for the cluster (wall)"
            )
        print(
            f"10^9 conditions: {1e9 / local / 3600:.1f} core-hours at the --jobs 1 speed, "
            f"{1e9 / remote / 3600:.1f} worker core-hours on Dask (plus the command's "
            f"{max(cpu - dask_start, 0.0) / samples * 1e9 / 3600:.2f} core-hours sending the chunks and gathering "
            "the results)"
        )


if __name__ == "__main__":
    main()
