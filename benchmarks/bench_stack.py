"""The stacked engine against LAPACK, side by side in one run (plain timing; not a test).

Run from the repository root:

    PYTHONPATH=src python benchmarks/bench_stack.py            # 10^5 for speed, 10^6 for memory and --jobs
    PYTHONPATH=src python benchmarks/bench_stack.py --quick    # 10^4 / 10^5, a minute
    PYTHONPATH=src python benchmarks/bench_stack.py --speed    # 1. and 2. only, 7 interleaved rounds

Prints the machine (nproc, CPU model, numpy version, BLAS), then:
1. the whole in-process pipeline (matrices -> roots and eigenvectors (physics.eigenvectors) -> naming -> asymptotic ->
   characteristics -> notes rules -> safety post-check; engine.evaluate_stack) on 100 000 perturbed
   747 conditions, against numpy.linalg.eigvals of the same two state-matrix stacks;
2. the same under the MIL-F-8785C profile;
3. peak memory (ru_maxrss of a fresh process) of 10^6 conditions against 10^4, chunks generated and
   reduced as they go (engine.evaluate_chunks);
4. jobs 4 against jobs 1 on 10^6 conditions (the speed-up depends on the free cores).
"""

from __future__ import annotations

import os
import platform
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from stabcheck import engine
from stabcheck.config import default_config
from stabcheck.io.aircraft_file import load_file
from stabcheck.physics import eigenvectors, equations
from stabcheck.physics.stack import CHUNK, ConditionStack, chunks
from stabcheck.rules import Grading

CASE = ROOT / "aircraft" / "boeing-747-cruise.yaml"


def perturbed_747(n: int, seed: int = 0) -> ConditionStack:
    """n 747 cruise conditions, every derivative scaled by an independent uniform factor in [0.8, 1.2]."""
    c = load_file(CASE).conditions[0]
    rng = np.random.default_rng(seed)
    lon = {k: v * rng.uniform(0.8, 1.2, n) for k, v in c.longitudinal.items()}
    lat = {k: v * rng.uniform(0.8, 1.2, n) for k, v in c.lateral.items()}
    m, r = c.mass, c.reference
    return ConditionStack.from_arrays(
        {"longitudinal": lon, "lateral": lat},
        V=c.V,
        rho=c.rho,
        g=c.g,
        CL=c.CL,
        alpha0=c.alpha0,
        gamma0=c.gamma0,
        m=m.m,
        A=m.A,
        B=m.B,
        C=m.C,
        E=m.E,
        S=r.S,
        c=r.c,
        b=r.b,
        CLa=4.92,
    )


def state_matrices(stack: ConditionStack):
    f = stack.flight
    U0, W0, theta0 = f["V"] * np.cos(f["alpha0"]), f["V"] * np.sin(f["alpha0"]), f["alpha0"] + f["gamma0"]
    lon = equations.longitudinal_matrices(stack.block("longitudinal"), f["m"], f["B"], U0, W0, theta0, f["g"])
    lat = equations.lateral_matrices(stack.block("lateral"), f["m"], f["A"], f["C"], f["E"], U0, W0, theta0, f["g"])
    return np.linalg.solve(*lon), np.linalg.solve(*lat)


def machine() -> str:
    model = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    blas = os.environ.get("OPENBLAS_CORETYPE")
    return (
        f"machine: nproc {os.cpu_count()}, CPU {model}, numpy {np.__version__}, Python {platform.python_version()}"
        + (f", OPENBLAS_CORETYPE={blas}" if blas else "")
    )


def interleaved(functions: dict, rounds: int) -> dict[str, list[float]]:
    """Each function timed once a round, round after round, so a machine that slows down mid-run slows all alike."""
    times: dict[str, list[float]] = {name: [] for name in functions}
    for _ in range(rounds):
        for name, function in functions.items():
            start = time.perf_counter()
            function()
            times[name].append(time.perf_counter() - start)
    return times


def speed(n: int, repeats: int = 3) -> None:
    """Rows 1 and 2: each figure is the median over rounds of that round's ratio to eigvals, timed beside it."""
    stack = perturbed_747(n)
    lon, lat = state_matrices(stack)
    pieces = [state[start:stop] for state in (lon, lat) for start, stop in chunks(n)]  # as the pipeline takes them
    configs = {
        profile: (default_config(profile), grading)
        for profile, grading in (("notes", None), ("mil-f-8785c", Grading("III", "B")))
    }
    functions = {
        "eigvals": lambda: (np.linalg.eigvals(lon), np.linalg.eigvals(lat)),
        "eig": lambda: (np.linalg.eig(lon), np.linalg.eig(lat)),
        "vectors": lambda: [eigenvectors.eig_stack(piece) for piece in pieces],
        **{profile: (lambda c=c, g=g: engine.evaluate_stack(stack, c, g)) for profile, (c, g) in configs.items()},
    }
    functions["eigvals"]()  # warm-up: first calls allocate
    times = interleaved(functions, repeats)
    floor = times["eigvals"]

    def figure(name: str) -> str:
        best = min(times[name])
        ratio = statistics.median(t / f for t, f in zip(times[name], floor, strict=True))
        return f"{best / n * 1e6:.1f} µs/condition (best of {repeats}), {ratio:.1f}x eigvals (median of rounds)"

    print(
        f"numpy.linalg.eigvals of the two {n}-matrix stacks: {min(floor):.3f} s "
        f"({min(floor) / n * 1e6:.1f} µs/condition, best of {repeats} rounds)"
    )
    print(f"numpy.linalg.eig (LAPACK's eigenvectors, for comparison): {figure('eig')}")
    fallback = [float(eigenvectors.eig_stack(state)[2].mean()) for state in (lon, lat)]
    print(
        f"eigvals and eigenvectors from the roots (physics.eigenvectors, the pipeline's, in chunks of {CHUNK}): "
        f"{figure('vectors')}; LAPACK's eig on {fallback[0]:.2%} (longitudinal), "
        f"{fallback[1]:.2%} (lateral) of the rows"
    )
    for profile in configs:
        print(f"pipeline, profile {profile}: {figure(profile)}")


def run_many(n: int, jobs: int) -> tuple[float, int]:
    """evaluate_chunks over n generated conditions, reduced as they go: (seconds, conditions passing)."""
    config = default_config("notes")
    chunks = (perturbed_747(min(CHUNK, n - start), seed=start) for start in range(0, n, CHUNK))
    start = time.perf_counter()
    passing = sum(int(r.passed.sum()) for r in engine.evaluate_chunks(chunks, config, jobs=jobs))
    return time.perf_counter() - start, passing


def child(n: int, jobs: int) -> None:
    seconds, passing = run_many(n, jobs)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB on Linux
    print(f"{seconds} {peak} {passing}")


def in_child(n: int, jobs: int = 1) -> tuple[float, int]:
    out = subprocess.run(
        [sys.executable, __file__, "--child", str(n), str(jobs)], capture_output=True, text=True, check=True
    ).stdout.split()
    return float(out[0]), int(out[1])


def main() -> None:
    if sys.argv[1:2] == ["--child"]:
        child(int(sys.argv[2]), int(sys.argv[3]))
        return
    quick = "--quick" in sys.argv
    print(machine())
    if "--speed" in sys.argv:
        speed(100_000, repeats=7)
        return
    speed(10_000 if quick else 100_000)
    small, large = (10_000, 100_000) if quick else (10_000, 1_000_000)
    _, small_peak = in_child(small)
    large_seconds, large_peak = in_child(large)
    print(
        f"peak memory (ru_maxrss): {small} conditions {small_peak / 1024:.0f} MiB, {large} conditions "
        f"{large_peak / 1024:.0f} MiB: {large_peak / small_peak:.2f}x"
    )
    four_seconds, _ = in_child(large, 4)
    print(
        f"{large} conditions: jobs 1 {large_seconds:.1f} s, jobs 4 {four_seconds:.1f} s: "
        f"{large_seconds / four_seconds:.2f}x faster on {os.cpu_count()} cores"
    )


if __name__ == "__main__":
    main()
