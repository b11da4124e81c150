"""Speed benchmarks (pytest-benchmark); not part of the test suite.

Run: .venv/bin/pip install -e '.[bench]' && .venv/bin/python -m pytest benchmarks
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np

from stabcheck.engine import check_conditions
from stabcheck.io.aircraft_file import load_file
from stabcheck.physics import equations

CASE = Path(__file__).parent.parent / "tests" / "data" / "reference" / "etkin-747-cruise.yaml"


def test_load_one_file(benchmark):
    benchmark(load_file, CASE)


def test_analyse_and_check_one_condition(benchmark):
    condition = load_file(CASE).conditions[0]
    benchmark(lambda: check_conditions([condition])[0].checks)


def test_exact_roots_of_10000_conditions(benchmark):
    """The vectorised core on a sweep: 10 000 longitudinal systems in one call."""
    condition = load_file(CASE).conditions[0]
    n = 10_000
    d = {k: np.full(n, v) for k, v in condition.longitudinal.items()}
    d["Mw"] = np.linspace(-3e5, -1e4, n)
    m, B = condition.mass.m, condition.mass.B

    def sweep():
        mass, stiffness = equations.longitudinal_matrices(d, m, B, condition.V, 0.0, 0.0, condition.g)
        return np.linalg.eigvals(equations.state_matrix(mass, stiffness))

    roots = benchmark(sweep)
    assert roots.shape == (n, 4)


def test_command_start_to_finish(benchmark):
    """One file through the installed command, JSON out: Python start-up plus numpy dominate."""
    benchmark.pedantic(
        lambda: subprocess.run(
            [sys.executable, "-m", "stabcheck", "--format", "json", str(CASE)], check=True, capture_output=True
        ),
        rounds=5,
        iterations=1,
    )


def test_bad_inputs_are_rejected_quickly(tmp_path):
    """Moved from tests/test_bad_inputs.py: the slowest bad inputs (alias bomb, size limit, deep nesting)
    are rejected by the command in well under a second each; a wall-clock bound belongs here, not in the suite."""
    import time

    from click.testing import CliRunner
    from tests.test_bad_inputs import CASES

    from stabcheck.cli import command

    slowest = 0.0
    for _name, text, _fragment in CASES:
        path = tmp_path / "aircraft.yaml"
        path.write_bytes(text if isinstance(text, bytes) else text.encode())
        start = time.perf_counter()
        result = CliRunner().invoke(command, [str(path)])
        slowest = max(slowest, time.perf_counter() - start)
        assert result.exit_code == 2
    assert slowest < 1.0, f"slowest bad input took {slowest:.2f} s"


def test_whole_pipeline_on_10000_conditions(benchmark):
    """engine.evaluate_stack on 10 000 perturbed 747 conditions: matrices to every notes rule's verdict."""
    from stabcheck import engine
    from stabcheck.config import default_config

    sys.path.insert(0, str(Path(__file__).parent))
    from bench_stack import perturbed_747

    stack = perturbed_747(10_000)
    config = default_config()
    result = benchmark(engine.evaluate_stack, stack, config)
    assert result.n == 10_000
