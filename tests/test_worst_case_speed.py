"""The worst-case search's cost (issue 25.4): at most 0.3 s a grid point for the Navion with three uncertain
parameters, every rule's search at every grid point stacked (envelope.search.worst_cases).

Measured as a ratio to a floor taken in the same run, numpy.linalg.eigvals of two 4x4 stacks (longitudinal and
lateral) a condition, as benchmarks/envelope_speed.py does: the search's seconds a grid point over the floor's
seconds a condition may be at most 0.3 s / 4.5 us (the quickest floor the README records, 4.5 us a condition),
so that on a machine as quick as that the search costs at most 0.3 s a grid point, and on a slower or busier one
the bound follows the floor.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from tests.conftest import ROOT

POINTS = 16
BOUND_SECONDS = 0.3  # a grid point, at the README's quickest floor
FLOOR_SECONDS = 4.5e-6  # numpy eigvals of the two 4x4 matrices of one condition, the README's quickest


def floor_per_condition(n: int = 20_000) -> float:
    """Seconds a condition for numpy.linalg.eigvals of n longitudinal and n lateral 4x4 matrices (best of 3)."""
    rng = np.random.default_rng(0)
    stacks = [rng.normal(size=(n, 4, 4)) - 3 * np.eye(4) for _ in range(2)]
    best = np.inf
    for _ in range(3):
        start = time.perf_counter()
        for stack in stacks:
            np.linalg.eigvals(stack)
        best = min(best, time.perf_counter() - start)
    return best / n


@pytest.mark.slow
def test_the_worst_case_search_costs_at_most_0_3_s_a_grid_point_at_the_floor(tmp_path):
    import scipy.optimize  # imported before the timing: a run imports them once
    import scipy.stats  # noqa: F401

    from stabcheck.engine import check_file
    from stabcheck.envelope.options import EnvelopeOptions

    text = (ROOT / "aircraft" / "navion-uncertain.yaml").read_text().replace("    CL: 0.41\n", "")
    text = text.replace("samples: 10000", "samples: 200")
    text = text.replace(
        "    uncertainty:", f"    sweep:\n      V: {{from: 150, to: 230, steps: {POINTS}}}\n    uncertainty:"
    )
    path = tmp_path / "navion-grid-uncertain.yaml"
    path.write_text(text)

    def seconds(worst_case: bool) -> tuple[float, object]:
        start = time.perf_counter()
        result = check_file(str(path), envelope_options=EnvelopeOptions(worst_case=worst_case))
        return time.perf_counter() - start, result

    seconds(False)  # the imports of a first run
    floor_before = floor_per_condition()
    without = min(seconds(False)[0] for _ in range(2))
    with_search, result = seconds(True)
    floor = (floor_before + floor_per_condition()) / 2
    points = list(result.conditions[0].envelope.points)
    assert len(points) == POINTS and all(len(p.worst) == 8 for p in points)
    per_point = (with_search - without) / POINTS
    ratio = per_point / floor
    print(f"search {per_point:.3f} s a grid point, floor {1e6 * floor:.2f} us a condition, ratio {ratio:.0f}")
    assert ratio <= BOUND_SECONDS / FLOOR_SECONDS, (per_point, floor)
