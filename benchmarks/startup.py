"""Start-up of the command against ``python -c "import numpy"`` (not a test).

The commands run interleaved, one round after another, so a machine that slows down mid-run slows every
command alike; the figure is the median over rounds of each round's ratio to ``import numpy``.

Run: PYTHONPATH=src python benchmarks/startup.py [rounds]
"""

from __future__ import annotations

import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FILE = "aircraft/boeing-747-cruise.yaml"

COMMANDS = {
    "python -c pass": [sys.executable, "-c", "pass"],
    'python -c "import numpy"': [sys.executable, "-c", "import numpy"],
    'python -c "import numpy, yaml"': [sys.executable, "-c", "import numpy, yaml"],
    f"stabcheck --format json {FILE}": [sys.executable, "-m", "stabcheck", "--format", "json", FILE],
    f"stabcheck {FILE} (the table, with rich)": [sys.executable, "-m", "stabcheck", FILE],
}
FLOOR = 'python -c "import numpy"'
# Issue 21's limits, as ratios to FLOOR.
LIMITS = {f"stabcheck --format json {FILE}": 2.0, f"stabcheck {FILE} (the table, with rich)": 2.5}


def seconds(command: list[str]) -> float:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    start = time.perf_counter()
    subprocess.run(command, cwd=ROOT, env=env, capture_output=True, check=False)
    return time.perf_counter() - start


def main() -> None:
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 21
    # As an installed package runs: byte-compiled (PYTHONDONTWRITEBYTECODE would otherwise recompile every run).
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(ROOT / "src")], check=True)
    for command in COMMANDS.values():  # warm the file cache
        seconds(command)
    times: dict[str, list[float]] = {name: [] for name in COMMANDS}
    for _ in range(rounds):
        for name, command in COMMANDS.items():
            times[name].append(seconds(command))
    print(
        f"{platform.python_implementation()} {platform.python_version()}, {os.cpu_count()} cores; "
        f"median of {rounds} interleaved rounds"
    )
    for name, values in times.items():
        ratio = statistics.median(t / floor for t, floor in zip(values, times[FLOOR], strict=True))
        limit = f" (limit {LIMITS[name]:.1f}x)" if name in LIMITS else ""
        print(f"  {name}: {statistics.median(values) * 1e3:.0f} ms, {ratio:.2f}x import numpy{limit}")


if __name__ == "__main__":
    main()
