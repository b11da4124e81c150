"""Envelope speed through the command (issue 13): a sweep and a Monte Carlo on one point, ``--format csv``.

Prints the time per condition end to end (start-up included, then subtracted using a one-point run)
beside the LAPACK floor: numpy.linalg.eigvals on the same number of longitudinal and lateral 4x4
matrices, measured in the same run; then the peak memory (ru_maxrss) of the sweep's command with
``--format csv`` and ``--format json`` at POINTS and at 10 x POINTS grid points. Not part of the test suite.

First (issue 25), a 200 x 200 sweep of the Navion's Cnb and Clb (40 000 grid points) written with ``--format csv``
and ``--format parquet -o FILE`` (start-up subtracted), each against numpy.linalg.eigvals on the same two stacks:
the longitudinal and lateral state matrices of those 40 000 points as the analysis builds them, timed in the same
run (the ratio; issue 25's target is at most 4). ``--sweep`` runs only that part.

Run: PYTHONPATH=src python benchmarks/envelope_speed.py [POINTS] [SAMPLES]   (defaults 10000 and 1000000)
     PYTHONPATH=src python benchmarks/envelope_speed.py --sweep
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).parent.parent
TEMPLATE = (
    (ROOT / "aircraft" / "navion-uncertain.yaml").read_text().split("    uncertainty:")[0].replace("    CL: 0.41\n", "")
)


def command(text: str, output_format: str = "csv") -> float:
    """Seconds for ``stabcheck --format FORMAT -o FILE`` on an aircraft file of ``text``."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "case.yaml"
        path.write_text(text)
        target = str(Path(folder) / f"o.{output_format}")
        start = time.perf_counter()
        done = subprocess.run(
            [sys.executable, "-m", "stabcheck", "--format", output_format, "-o", target, str(path)],
            capture_output=True,
            text=True,
            check=False,
        )
        elapsed = time.perf_counter() - start
        if done.returncode not in (0, 1):
            raise SystemExit(done.stderr)
        return elapsed


PEAK = (
    "import resource, subprocess, sys; subprocess.run(sys.argv[1:], capture_output=True); "
    "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)"
)


def peak_kib(text: str, output_format: str) -> int:
    """Peak resident memory [KiB] of ``stabcheck --format FORMAT -o FILE`` on an aircraft file of ``text``."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "case.yaml"
        path.write_text(text)
        out = subprocess.run(
            [
                sys.executable,
                "-c",
                PEAK,
                sys.executable,
                "-m",
                "stabcheck",
                "--format",
                output_format,
                "-o",
                str(Path(folder) / "o.txt"),
                str(path),
            ],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        return int(out.split()[-1])


def lapack_floor(n: int) -> float:
    """Seconds for eigvals of n longitudinal and n lateral 4x4 matrices (random, well conditioned)."""
    rng = np.random.default_rng(0)
    stacks = [rng.normal(size=(n, 4, 4)) - 3 * np.eye(4) for _ in range(2)]
    start = time.perf_counter()
    for stack in stacks:
        np.linalg.eigvals(stack)
    return time.perf_counter() - start


SWEEP_STEPS = 200  # Cnb x Clb: 40 000 grid points
CNB_CLB = (
    "    sweep:\n      coefficients.Cnb: {{from: 0.02, to: 0.12, steps: {n}}}\n"
    "      coefficients.Clb: {{from: -0.1, to: 0.02, steps: {n}}}\n"
)


def state_stacks(text: str) -> list:
    """The state matrices (n, 4, 4) the analysis of every grid point of the file ``text`` builds (one stack per
    motion and chunk of physics.stack), recorded from physics.equations.state_matrix."""
    from stabcheck.envelope.grid import grid_chunk
    from stabcheck.envelope.points import build_points
    from stabcheck.io.aircraft_file import load_text
    from stabcheck.physics import motion_stack
    from stabcheck.physics.stack import analyse_stack

    condition = load_text(text).conditions[0]
    sweep = condition.envelope.envelope.sweep
    built = build_points(condition, sweep.names, grid_chunk(sweep, 0, sweep.size))
    stacks = []
    real = motion_stack.equations.state_matrix

    def recorded(mass, stiffness):
        state = real(mass, stiffness)
        stacks.append(state)
        return state

    motion_stack.equations.state_matrix = recorded
    try:
        analyse_stack(built.stack, keep_vectors=False)
    finally:
        motion_stack.equations.state_matrix = real
    return stacks


def eigvals_seconds(stacks: list, repeat: int = 3) -> float:
    """The least of ``repeat`` timings of numpy.linalg.eigvals over every stack."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        for stack in stacks:
            np.linalg.eigvals(stack)
        best = min(best, time.perf_counter() - start)
    return best


def sweep_against_eigvals(steps: int = SWEEP_STEPS) -> None:
    """A steps x steps sweep written as CSV and as Parquet, each against eigvals of its own state matrices."""
    text = TEMPLATE + CNB_CLB.format(n=steps)
    stacks = state_stacks(text)
    points = steps * steps
    formats = ["csv"]
    try:
        import pyarrow  # noqa: F401

        formats.append("parquet")
    except ImportError:
        print("parquet: not measured (pyarrow is not installed: pip install 'stabcheck[arrow]')")
    startup = {f: command(TEMPLATE, f) for f in formats}
    for output_format in formats:
        total = command(text, output_format)
        floor = eigvals_seconds(stacks)
        work = total - startup[output_format]
        print(
            f"sweep of {points} grid points, --format {output_format} -o FILE: {total:.2f} s "
            f"({work:.2f} s after the start-up of {startup[output_format]:.2f} s); numpy.linalg.eigvals on its "
            f"{len(stacks)} stacks of state matrices ({sum(len(s) for s in stacks)} 4x4): {floor:.3f} s; "
            f"ratio {work / floor:.1f}"
        )


def main() -> None:
    if sys.argv[1:] == ["--sweep"]:
        sweep_against_eigvals()
        return
    sweep_against_eigvals()
    points = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    samples = int(sys.argv[2]) if len(sys.argv) > 2 else 1_000_000
    startup = command(TEMPLATE)
    sweep = TEMPLATE + f"    sweep:\n      V: {{from: 130, to: 260, steps: {points}}}\n"
    monte_carlo = (
        TEMPLATE + f"    uncertainty:\n      samples: {samples}\n      seed: 1\n"
        "      coefficients.Cnb: {relative: 0.3}\n      coefficients.Clb: {relative: 0.7}\n"
        "      coefficients.Cnr: {relative: 0.3}\n"
    )
    print(f"start-up (one condition): {startup:.2f} s")
    for label, text, n in (("sweep", sweep, points), ("Monte Carlo", monte_carlo, samples)):
        total = command(text)
        floor = lapack_floor(n)
        per = (total - startup) / n
        print(
            f"{label}: {n} conditions in {total:.1f} s: {1e6 * per:.0f} us per condition; "
            f"LAPACK floor {1e6 * floor / n:.2f} us per condition (two 4x4 eigvals); ratio {per * n / floor:.0f}"
        )
    for output_format in ("csv", "json"):
        small, large = (
            peak_kib(TEMPLATE + f"    sweep:\n      V: {{from: 130, to: 260, steps: {k}}}\n", output_format)
            for k in (points, 10 * points)
        )
        print(
            f"peak memory, sweep --format {output_format}: {points} points {small / 1024:.0f} MiB, {10 * points} "
            f"points {large / 1024:.0f} MiB ({(large - small) / 9 / points:.2f} KiB per further point)"
        )


if __name__ == "__main__":
    main()
