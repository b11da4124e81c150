"""Envelopes through the command (SPEC section 5): grid points, P(pass), worst case, exit codes, CSV, JUnit.

Expected values come from outside the code under test: conditions written out by hand and checked as
files of their own, spiral roots of 4x4 matrices built in tests/test_envelope_search.py from SPEC 1.1 and
Etkin & Reid Table 4.5, and a boundary found here by bisection on those roots.
"""

from __future__ import annotations

import io
import json
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from tests.conftest import ROOT
from tests.test_envelope_grid import COEFFICIENTS, HEAD, by_hand
from tests.test_envelope_search import spiral_roots

NAVION = HEAD + "  - name: cruise\n    V: 176.0\n    rho: 0.002378\n    g: 32.2\n    CL: 0.41\n" + COEFFICIENTS
LN2 = math.log(2)


def write(tmp_path, name: str, text: str):
    path = tmp_path / name
    path.write_text(text)
    return path


def report(run_cli, *args) -> tuple[int, dict]:
    result = run_cli("--format", "json", *args)
    return result.exit_code, json.loads(result.stdout)


def test_every_grid_point_equals_the_condition_written_by_hand_through_the_command(run_cli, tmp_path):
    """Each point record of the command's JSON has the roots, name and verdicts of the same condition written
    out by hand (tests/test_envelope_grid.by_hand) and checked by the command as its own file."""
    swept = (
        HEAD
        + "  - name: cruise\n    V: 176.0\n    altitude: 0\n    g: 32.2\n"
        + COEFFICIENTS
        + "    sweep:\n      V: [150, 200]\n      altitude: [0, 5000]\n      mass.W: [2400]\n"
    )
    code, doc = report(run_cli, write(tmp_path, "swept.yaml", swept))
    assert code == 0
    condition = doc["files"][0]["conditions"][0]
    assert condition["sweep"] == {"V": [150.0, 200.0], "altitude": [0.0, 5000.0], "mass.W": [2400.0]}
    points = condition["points"]
    assert [p["values"] for p in points] == [
        {"V": V, "altitude": h, "mass.W": 2400.0} for V in (150.0, 200.0) for h in (0.0, 5000.0)
    ]
    for i, point in enumerate(points):
        V, h = point["values"]["V"], point["values"]["altitude"]
        name = f"cruise V={V:g} altitude={h:g} mass.W=2400"
        code, hand = report(run_cli, write(tmp_path, f"hand{i}.yaml", by_hand(name, V, h, 2400.0)))
        expected = hand["files"][0]["conditions"][0]
        assert point["name"] == expected["name"] == name
        assert code == 0 and point["passed"] is expected["passed"] is True
        for mode, record in point["modes"].items():
            assert record["eigenvalues"] == expected["modes"][mode]["exact"]["eigenvalues"], mode
            assert record["identification"] == expected["modes"][mode]["identification"]
        assert point["checks"] == [{k: c[k] for k in ("rule", "passed", "value", "margin")} for c in expected["checks"]]


def test_a_sweep_that_fails_at_one_point_exits_1_and_names_the_point(run_cli, tmp_path):
    """Clb = 0 (no dihedral effect) is aircraft/failing-spiral-divergence.yaml: t2 15.5 s < 20 s, so that point
    alone fails spiral-time-to-double; the written Clb = -0.074 passes."""
    path = write(tmp_path, "clb.yaml", NAVION + "    sweep:\n      coefficients.Clb: [-0.074, 0.0]\n")
    code, doc = report(run_cli, path)
    assert code == 1
    condition = doc["files"][0]["conditions"][0]
    assert all(c["passed"] for c in condition["checks"])  # the nominal passes; the sweep fails the condition
    assert condition["passed"] is False and doc["passed"] is False
    first, second = condition["points"]
    assert first["passed"] is True and second["failed_rules"] == ["spiral-time-to-double"]
    t2 = LN2 / spiral_roots(np.array([0.0701]), np.array([0.0]))[0]
    spiral = second["modes"]["spiral"]["time_to_double"]
    assert spiral == pytest.approx(t2, rel=1e-6) and spiral < 20
    assert run_cli(path).exit_code == 1

    junit = ET.fromstring(run_cli("--format", "junit", path).stdout)
    cases = {c.get("name"): c for c in junit.iter("testcase")}
    assert len(cases) == 8 + 2 * 8  # the nominal's 8 rules, and 8 per grid point
    failed = [name for name, case in cases.items() if case.find("failure") is not None]
    assert failed == ["spiral-time-to-double [coefficients.Clb=0]"]
    assert cases["spiral-time-to-double [coefficients.Clb=-0.074]"].find("failure") is None

    github = run_cli("--format", "github", path).stdout.splitlines()
    errors = [line for line in github if line.startswith("::error")]
    assert len(errors) == 1 and "cruise coefficients.Clb=0" in errors[0] and "spiral-time-to-double" in errors[0]


def test_a_point_that_is_not_a_valid_condition_fails_with_its_problem(run_cli, tmp_path):
    """mass.E = 5000 slug ft^2 makes A C - E^2 = 1048 x 3530 - 5000^2 < 0: that point fails (exit 1, not 2)."""
    code, doc = report(run_cli, write(tmp_path, "e.yaml", NAVION + "    sweep:\n      mass.E: [0, 5000]\n"))
    assert code == 1
    good, bad = doc["files"][0]["conditions"][0]["points"]
    assert good["passed"] is True and bad["passed"] is False
    assert "inertias are not physical" in bad["problem"] and bad["checks"] == []


def spiral_boundary() -> float:
    """Clb at which the Navion's spiral doubles in exactly 20 s (margin ln2/20 - lambda = 0), by bisection on
    the exact 4x4 roots; more negative Clb (more dihedral effect) passes."""

    def margin(clb):
        return LN2 / 20 - spiral_roots(np.array([0.0701]), np.array([clb]))[0]

    lo, hi = -0.074, 0.0
    assert margin(lo) > 0 > margin(hi)
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if margin(mid) > 0 else (lo, mid)
    return (lo + hi) / 2


def uniform_clb(samples: int) -> str:
    return (
        NAVION + f"    uncertainty:\n      samples: {samples}\n      seed: 3\n"
        "      coefficients.Clb: {from: -0.04, to: 0.0}\n"
    )


def check_probability(run_cli, tmp_path, samples: int, tolerance: float) -> None:
    boundary = spiral_boundary()
    true = (boundary - -0.04) / 0.04  # P(Clb < boundary), Clb uniform on [-0.04, 0]
    assert 0.6 < true < 0.8  # the boundary (about -0.0122) is well inside the range
    code, doc = report(run_cli, write(tmp_path, "u.yaml", uniform_clb(samples)))
    point = doc["files"][0]["conditions"][0]["points"][0]
    found = point["probability"]["spiral-time-to-double"]
    assert found["n"] == samples and found["low"] <= found["p"] <= found["high"]
    assert abs(found["p"] - true) < tolerance
    assert point["probability"]["all"]["p"] == found["p"]  # no other rule fails over this range
    assert point["probability"]["phugoid-stable"]["p"] == 1.0
    assert code == 1 and point["failed_rules"] == ["spiral-time-to-double"]  # P(pass) about 0.7 < 0.95


def test_a_probability_with_a_known_answer(run_cli, tmp_path):
    """1000 samples: the standard error is at most 0.016, so 0.05 is a 3-sigma check."""
    check_probability(run_cli, tmp_path, 1000, 0.05)


@pytest.mark.slow
def test_a_probability_with_a_known_answer_10000_samples(run_cli, tmp_path):
    """10 000 samples (the issue's check): within 0.02 of the true fraction (4 standard errors)."""
    check_probability(run_cli, tmp_path, 10_000, 0.02)


def test_p_pass_below_the_threshold_exits_1_and_the_threshold_decides(run_cli, tmp_path):
    """About 70 % of Clb in [-0.04, 0] pass the spiral rule: below 0.95 (exit 1), above 0.5 (exit 0)."""
    path = write(tmp_path, "u.yaml", uniform_clb(200))
    assert run_cli(path).exit_code == 1
    assert run_cli("--min-probability", "0.5", path).exit_code == 0
    result = run_cli("--min-probability", "1.5", path)
    assert result.exit_code == 2 and "1.5" in result.stderr


def uncertain_navion(tmp_path, samples: int | None):
    text = (ROOT / "aircraft" / "navion-uncertain.yaml").read_text()
    if samples is not None:
        assert "samples: 10000" in text
        text = text.replace("samples: 10000", f"samples: {samples}")
    return write(tmp_path, "navion-uncertain.yaml", text)


def check_worst_case(run_cli, path) -> None:
    """aircraft/navion-uncertain.yaml: every sample passes (P(pass) = 1 >= 0.95, exit 0); the corner of most Cnb,
    least |Clb| and least |Cnr| (+30 %, -70 %, -30 % of 0.0701, -0.074, -0.125) doubles in 19.7 s < 20 s
    (spiral_roots, built in the tests), which only the search finds: exit 1 with --worst-case."""
    corner = np.array([0.0701 * 1.3, -0.074 * 0.3, -0.125 * 0.7])
    t2 = LN2 / spiral_roots(*(np.array([c]) for c in corner))[0]
    assert 19 < t2 < 20
    code, doc = report(run_cli, path)
    assert code == 0
    point = doc["files"][0]["conditions"][0]["points"][0]
    assert point["probability"]["spiral-time-to-double"]["p"] == 1.0 and "worst" not in point
    code, doc = report(run_cli, "--worst-case", path)
    assert code == 1
    point = doc["files"][0]["conditions"][0]["points"][0]
    assert point["failed_rules"] == ["spiral-time-to-double"]
    worst = point["worst"]["spiral-time-to-double"]
    assert worst["failed"] and worst["found_by"] == "search" and worst["missed_by_sampling"]
    found = [worst["values"][k] for k in ("coefficients.Cnb", "coefficients.Clb", "coefficients.Cnr")]
    np.testing.assert_allclose(found, corner, rtol=1e-3)
    assert worst["margin"] == pytest.approx(LN2 / 20 - LN2 / t2, abs=2e-5)
    assert worst["margin_unit"] == "1/s"
    assert all(not w["failed"] for rule, w in point["worst"].items() if rule != "spiral-time-to-double")


@pytest.mark.slow
def test_the_worst_case_fails_only_through_the_search(run_cli, tmp_path):
    """The example file with 200 samples instead of 10 000 (the corner holds about 1 sample in 100 000)."""
    check_worst_case(run_cli, uncertain_navion(tmp_path, 200))


@pytest.mark.slow
def test_the_uncertain_navion_example_as_shipped(run_cli, tmp_path):
    check_worst_case(run_cli, ROOT / "aircraft" / "navion-uncertain.yaml")


def test_the_searches_run_together_find_the_worst_cases_found_one_at_a_time(run_cli, tmp_path, monkeypatch):
    """--worst-case on two grid points with three uncertain parameters (one normal): every rule's search at every
    grid point run together (envelope.search.worst_cases, one stack per evaluation) gives what one search at a
    time gives (THREADS = 1: each stack holds the points of one rule's search at one grid point, as the searches
    ran before they were stacked): the same exit code, verdicts, failed rules, P(pass), found_by, evaluations and
    messages exactly, and the same worst-case margins and values to 1e-9 relative."""
    text = uncertain_navion(tmp_path, 100).read_text().replace("    CL: 0.41\n", "")
    text = text.replace("coefficients.Cnr: {relative: 0.3}", "coefficients.Cnr: {sigma: 0.02}")
    path = write(
        tmp_path, "grid.yaml", text.replace("    uncertainty:", "    sweep:\n      V: [150, 200]\n    uncertainty:")
    )
    calls = []
    import stabcheck.envelope.run as run

    monkeypatch.setattr(run, "SEARCH_ITERATIONS", 8)  # shorter searches, the same code

    stack_arrays = run._stack_arrays
    monkeypatch.setattr(run, "_stack_arrays", lambda *a: calls.append(len(a[2])) or stack_arrays(*a))
    code, together = report(run_cli, "--worst-case", path)
    stacked = len(calls)
    monkeypatch.setattr("stabcheck.envelope.search.THREADS", 1)
    code_alone, alone = report(run_cli, "--worst-case", path)
    assert stacked < (len(calls) - stacked) / 8  # every rule's search (eight) in the same stacks
    assert code == code_alone
    points = [c["points"] for c in (together["files"][0]["conditions"][0], alone["files"][0]["conditions"][0])]
    assert len(points[0]) == len(points[1]) == 2
    for a, b in zip(*points, strict=True):
        worst_a, worst_b = a.pop("worst"), b.pop("worst")
        assert a == b
        assert list(worst_a) == list(worst_b) and len(worst_a) >= 5
        for rule, w in worst_a.items():
            v = worst_b[rule]
            for key in ("margin", "sampled_margin"):
                assert w.pop(key) == pytest.approx(v.pop(key), rel=1e-9, abs=1e-300)
            assert w.pop("values") == pytest.approx(v.pop("values"), rel=1e-9)
            assert w == v
    assert together["passed"] == alone["passed"]


def test_csv_is_one_row_per_grid_point_and_pandas_reads_it(run_cli):
    pandas = pytest.importorskip("pandas")
    result = run_cli("--format", "csv", ROOT / "aircraft" / "navion-envelope.yaml")
    assert result.exit_code == 0 and result.stderr == ""
    frame = pandas.read_csv(io.StringIO(result.stdout))
    assert len(frame) == 14 * 3 * 2
    expected = [(V, h, W) for V in range(130, 261, 10) for h in (0, 5000, 10000) for W in (2400, 2750)]
    assert [tuple(r) for r in frame[["V", "altitude", "mass.W"]].itertuples(index=False)] == expected
    assert frame["passed"].all() and frame["spiral-time-to-double.passed"].all()
    assert frame["short_period.natural_frequency"].dtype.kind == "f"
    # The short period's frequency rises with speed at fixed altitude and weight (omega_sp ~ V, notes eq. 9).
    sea = frame[(frame["altitude"] == 0) & (frame["mass.W"] == 2750)]
    assert sea["short_period.natural_frequency"].is_monotonic_increasing
    assert (frame["roll-damping.margin"] > 0).all()


def test_no_progress_output_when_stderr_is_not_a_terminal(run_cli, tmp_path):
    """300 grid points is a long run (report.progress.LONG_RUN), but the test's stderr is not a terminal."""
    from stabcheck.report.progress import LONG_RUN, ProgressBar, wanted

    path = write(
        tmp_path,
        "long.yaml",
        NAVION.replace("    CL: 0.41\n", "") + "    sweep:\n      V: {from: 150, to: 200, steps: 300}\n",
    )
    assert LONG_RUN <= 300
    result = run_cli("--format", "csv", path)
    assert result.exit_code == 0 and result.stderr == ""

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    assert wanted(Terminal(), LONG_RUN) and not wanted(Terminal(), LONG_RUN - 1)
    assert not wanted(io.StringIO(), 10**6)
    silent = io.StringIO()
    bar = ProgressBar(silent)
    bar.start(10**6)
    bar.advance(10)
    bar.stop()
    assert silent.getvalue() == ""


def test_the_run_limit_counts_every_file_before_any_work(run_cli, tmp_path):
    """Two files of 6e7 samples each are each within 1e8, together over it: exit 2 at once, nothing evaluated."""
    text = NAVION + "    uncertainty:\n      samples: 60000000\n      coefficients.Cnb: {relative: 0.1}\n"
    a, b = write(tmp_path, "a.yaml", text), write(tmp_path, "b.yaml", text)
    plain = write(tmp_path, "plain.yaml", NAVION)
    result = run_cli("--format", "json", a, b, plain)
    assert result.exit_code == 2
    files = json.loads(result.stdout)["files"]
    assert [f["error"] is not None for f in files] == [True, True, False]
    assert "at most 1e+08" in files[0]["error"]["message"] and files[2]["passed"] is True


def clb_at_twenty_seconds() -> float:
    """The Clb where the Navion's spiral doubles in 20 s (Cnb 0.0701): bisection on spiral_roots (built in the
    tests from SPEC 1.1); between it and 0 the spiral doubles faster and spiral-time-to-double fails."""
    low, high = -0.074, 0.0  # passes at -0.074 (t2 > 20 s or stable), fails at 0 (15.5 s)
    for _ in range(60):
        middle = (low + high) / 2
        t2 = LN2 / spiral_roots(np.array([0.0701]), np.array([middle]))[0]
        low, high = (middle, high) if not 0 < t2 < 20 else (low, middle)
    return (low + high) / 2


def test_the_worst_case_covers_every_sample_even_beyond_three_sigma(run_cli, tmp_path):
    """Clb normal with sigma such that the spiral fails only 3.3 sigma above the nominal: a few of 20 000 samples
    fail there (beyond the 3-sigma box), P(pass) stays above 0.95. The worst case covers them (issue 23.5): its
    box reaches the sampled extremes, sampled_margin is the least margin of every sample (computed here from
    the 4x4 roots of each sample), failed is true and the exit code 1; the table's worst-case row of the spiral
    shows its time to double."""
    from stabcheck.envelope.sampling import draw
    from stabcheck.io.envelope_spec import Parameter, UncertaintySpec

    threshold = clb_at_twenty_seconds()
    sigma = (threshold + 0.074) / 3.3
    samples = 20_000
    text = NAVION + f"    uncertainty:\n      samples: {samples}\n      seed: 3\n"
    text += f"      coefficients.Clb: {{sigma: {sigma!r}, distribution: normal}}\n"
    path = write(tmp_path, "clb-normal.yaml", text)
    spec = UncertaintySpec(samples, 3, (Parameter("coefficients.Clb", "normal", sigma=sigma),))
    clb = draw(spec, {"coefficients.Clb": -0.074})[0]["coefficients.Clb"]
    margins = LN2 / 20 - spiral_roots(np.full(samples, 0.0701), clb)
    failing = int(np.sum(margins < 0))
    assert 0 < failing < 0.05 * samples and clb.max() > -0.074 + 3 * sigma  # samples beyond the 3-sigma box fail
    code, doc = report(run_cli, "--worst-case", path)
    assert code == 1
    point = doc["files"][0]["conditions"][0]["points"][0]
    assert point["probability"]["spiral-time-to-double"]["n"] == samples
    assert point["probability"]["spiral-time-to-double"]["p"] == pytest.approx(1 - failing / samples)
    worst = point["worst"]["spiral-time-to-double"]
    assert worst["sampled_margin"] == pytest.approx(margins.min(), abs=1e-9)
    assert worst["failed"] is True and worst["margin"] <= worst["sampled_margin"] + 1e-12
    assert worst["values"]["coefficients.Clb"] >= clb.max() - 1e-9 * abs(clb.max())  # the least |Clb| drawn
    assert point["failed_rules"] == ["spiral-time-to-double"]
    table = run_cli("--worst-case", path)
    assert table.exit_code == 1
    lines = table.stdout.splitlines()
    (first,) = [i for i, line in enumerate(lines) if "spiral-time-to-double" in line and "by " in line]
    cell = [lines[first]]  # the worst-case cell wraps onto lines whose other cells are empty
    for line in lines[first + 1 :]:
        if not line.startswith(" ") or not line.strip():
            break
        cell.append(line.strip())
    row = " ".join(cell)
    t2 = LN2 / spiral_roots(np.array([0.0701]), np.array([worst["values"]["coefficients.Clb"]]))[0]
    assert f"time to double {t2:.3g} s < 20 s" in row, row


def test_a_nominal_off_the_grid_counts_and_the_table_says_so(run_cli, tmp_path):
    """docs/envelopes.md §5: the written values are checked as the nominal condition and count for the verdict.
    Cma = +0.2 as written (statically unstable in pitch) while every grid point has Cma -0.9 or -0.5: the grid
    passes, the file fails,
    and the table and JSON say the nominal is off the grid. Written on the grid, the same nominal adds no line."""
    swept = (
        HEAD
        + "  - name: cruise\n    V: 176.0\n    altitude: 0\n    g: 32.2\n"
        + COEFFICIENTS.replace("Cma: -0.683", "Cma: 0.2")
        + "    sweep:\n      V: [150, 200]\n      coefficients.Cma: [-0.9, -0.5]\n"
    )
    assert "Cma: 0.2" in swept
    path = write(tmp_path, "off.yaml", swept)
    code, doc = report(run_cli, path)
    condition = doc["files"][0]["conditions"][0]
    assert code == 1 and condition["points_passed"] is True and condition["nominal_on_grid"] is False
    assert [c["rule"] for c in condition["checks"] if c["passed"] is False]  # the nominal's own failure
    table = run_cli(path)
    assert table.exit_code == 1
    text = " ".join(table.stdout.split())
    assert "4 of 4 grid points passed" in text
    assert "the written values (V=176 coefficients.Cma=0.2) are not a grid point" in text
    assert "counts too, and failed" in text
    on = write(
        tmp_path, "on.yaml", swept.replace("V: [150, 200]", "V: [150, 176]").replace("[-0.9, -0.5]", "[-0.9, 0.2]")
    )
    code, doc = report(run_cli, on)
    condition = doc["files"][0]["conditions"][0]
    assert code == 1 and condition["points_passed"] is False and condition["nominal_on_grid"] is True
    assert "not a grid point" not in run_cli(on).stdout
