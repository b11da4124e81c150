"""The example library aircraft/: every file runs, sound aircraft pass, failing examples fail as labelled.

Published values: the three reference cases (tests/data/reference/*.expected.yaml, each naming its
source and tolerance) are checked against the copies in aircraft/, so the library cannot drift from
the published data. Aircraft without published roots in the transcriptions read (Cessna 182, X-15)
are checked against physical ranges of each mode instead.
"""

from __future__ import annotations

import json
import re

import pytest
import yaml

from tests.conftest import REFERENCE, ROOT, nonempty

AIRCRAFT = ROOT / "aircraft"
FILES = nonempty(sorted(AIRCRAFT.rglob("*.yaml")), "example aircraft files")  # aircraft/avl/ too
EXPECT_FAIL = re.compile(r"^# expect-fail: ([a-z0-9-]+)\s*$", re.MULTILINE)
RULES = {
    "phugoid-stable",
    "short-period-stable",
    "short-period-period",
    "dutch-roll-not-divergent",
    "dutch-roll-period",
    "roll-damping",
    "roll-subsidence-stable",
    "spiral-time-to-double",
}
PUBLISHED = {"boeing-747-cruise": "etkin-747-cruise", "navion": "navion-nelson", "nt33a-approach": "nt33a-approach"}


def _expected_failures(path) -> set[str]:
    return set(EXPECT_FAIL.findall(path.read_text()))


def _report(run_cli, path):
    result = run_cli("--format", "json", path)
    assert result.exit_code in (0, 1), result.stderr
    return result.exit_code, json.loads(result.stdout)["files"][0]


def _checks(file_report) -> dict:
    (condition,) = file_report["conditions"]
    return {c["rule"]: c for c in condition["checks"]}


def _modes(file_report) -> dict:
    (condition,) = file_report["conditions"]
    return condition["modes"]


def test_library_holds_five_published_aircraft_two_failing_examples_and_every_form():
    assert FILES and any(p.parent.name == "avl" for p in FILES)
    sound = [p for p in FILES if not _expected_failures(p)]
    failing = [p for p in FILES if _expected_failures(p)]
    assert len(sound) >= 5 and len(failing) >= 2
    forms = {}
    for path in sound:
        (condition,) = yaml.safe_load(path.read_text())["conditions"]
        form = (
            "coefficients"
            if "avl" in condition
            else next(  # an AVL .st file gives coefficients
                k for k in ("derivatives", "concise", "coefficients") if k in condition
            )
        )
        forms.setdefault(form, []).append(path.stem)
    assert set(forms) == {"derivatives", "concise", "coefficients"}, forms


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_every_file_names_its_source_in_a_header_comment(path):
    text = path.read_text()
    assert text.startswith("#")
    assert re.search(r"^# (Data|FAILING EXAMPLE)", text, re.MULTILINE)
    assert _expected_failures(path) <= RULES


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_every_file_runs_and_fails_exactly_the_rules_its_header_names(run_cli, path):
    code, report = _report(run_cli, path)
    assert report["error"] is None
    failed = {rule for rule, check in _checks(report).items() if check["passed"] is False}
    assert failed == _expected_failures(path)
    assert code == (1 if failed else 0)


@pytest.mark.parametrize("name", sorted(PUBLISHED))
def test_library_copies_reproduce_the_published_results(run_cli, name):
    """Published roots or mode characteristics, tolerance from each .expected.yaml:
    747 Etkin & Reid (1996) sections 6.2, 6.7, 0.5 %; Navion Teper (1969) / Nelson (1998), 1 %;
    NT-33A Heffley & Jewell (1972) CR-2144, 1 % (phugoid damping 3 %)."""
    expected = yaml.safe_load((REFERENCE / f"{PUBLISHED[name]}.expected.yaml").read_text())
    _, report = _report(run_cli, AIRCRAFT / f"{name}.yaml")
    modes = _modes(report)
    rtol, overrides = expected["rtol"], expected.get("rtol_overrides", {})
    for mode, published in expected.get("eigenvalues", {}).items():
        re_, im = published if isinstance(published, list) else (published, 0.0)
        got_re, got_im = max(modes[mode]["exact"]["eigenvalues"], key=lambda z: z[1])
        assert got_re == pytest.approx(re_, rel=rtol), mode
        assert got_im == pytest.approx(im, rel=rtol, abs=1e-12), mode
    for mode, fields in expected.get("modes", {}).items():
        exact = modes[mode]["exact"]
        for key, value in fields.items():
            got = max(z[0] for z in exact["eigenvalues"]) if key == "eigenvalue" else exact[key]
            assert got == pytest.approx(value, rel=overrides.get(f"{mode}.{key}", rtol)), f"{mode}.{key}"


# Physical ranges for a conventional aircraft (Etkin & Reid 1996 ch. 6; MIL-F-8785C orders of
# magnitude): phugoid period tens of seconds to minutes, short period and Dutch roll periods of a few
# seconds, roll time constant under ~1.5 s. Wide on purpose: they catch a units or axes slip
# (a factor of g, 2V, or degrees for radians), not a rounding difference.
RANGES = {
    "phugoid": ("period", 20.0, 400.0),
    "short_period": ("period", 1.25, 10.0),
    "dutch_roll": ("period", 1.25, 10.0),
    "roll_subsidence": ("time_constant", 0.03, 1.5),
}


@pytest.mark.parametrize("name", ["cessna-182-cruise", "x15-mach2"])
def test_unpublished_roots_are_physically_sensible(run_cli, name):
    modes = _modes(_report(run_cli, AIRCRAFT / f"{name}.yaml")[1])
    for mode, (key, low, high) in RANGES.items():
        assert modes[mode]["identification"] == "normal", mode
        assert low <= modes[mode]["exact"][key] <= high, (mode, modes[mode]["exact"][key])


def test_cessna_182_roots_as_computed_from_roskam_data(run_cli):
    """Regression values from aircraft/cessna-182-cruise.yaml (Roskam Appendix B data, no published roots
    in the transcriptions): short period ωn 5.27 rad/s ζ 0.844, phugoid period 37.0 s, Dutch roll ωn
    3.25 rad/s, roll τ 0.077 s, spiral τ 55.8 s; 1 %."""
    exact = {m: v["exact"] for m, v in _modes(_report(run_cli, AIRCRAFT / "cessna-182-cruise.yaml")[1]).items()}
    assert exact["short_period"]["natural_frequency"] == pytest.approx(5.27, rel=0.01)
    assert exact["short_period"]["damping_ratio"] == pytest.approx(0.844, rel=0.01)
    assert exact["phugoid"]["period"] == pytest.approx(37.0, rel=0.01)
    assert exact["dutch_roll"]["natural_frequency"] == pytest.approx(3.25, rel=0.01)
    assert exact["roll_subsidence"]["time_constant"] == pytest.approx(0.0768, rel=0.01)
    assert exact["spiral"]["time_constant"] == pytest.approx(55.8, rel=0.01)


def test_failing_examples_report_the_measured_value_against_the_limit(run_cli):
    spiral = _checks(_report(run_cli, AIRCRAFT / "failing-spiral-divergence.yaml")[1])["spiral-time-to-double"]
    assert spiral["value"] == pytest.approx(15.5, rel=0.01) and spiral["limit"] == 20.0
    pio = _checks(_report(run_cli, AIRCRAFT / "failing-short-period-pio.yaml")[1])["short-period-period"]
    assert pio["value"] == pytest.approx(1.06, rel=0.01) and pio["limit"] == 1.25


def test_navion_from_avl_files_reproduces_the_navion(run_cli):
    """aircraft/avl/navion-avl.yaml restates navion.yaml's published numbers as AVL .st and .mass files:
    the same roots, to 1e-9 relative (only rounding differs)."""
    restated = _modes(_report(run_cli, AIRCRAFT / "avl" / "navion-avl.yaml")[1])
    original = _modes(_report(run_cli, AIRCRAFT / "navion.yaml")[1])
    for mode, value in original.items():
        for (a, b), (c, d) in zip(restated[mode]["exact"]["eigenvalues"], value["exact"]["eigenvalues"], strict=True):
            assert abs(complex(a, b) - complex(c, d)) <= 1e-9 * abs(complex(c, d)), mode


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_every_file_runs_under_the_mil_profile_without_cla(run_cli, path):
    """SPEC section 8: n/α from Zw where a file gives no CLa, so no example is refused (exit 2)."""
    result = run_cli("--profile", "mil-f-8785c", "--class", "III", "--category", "B", "--format", "json", path)
    assert result.exit_code in (0, 1), result.stderr
    (condition,) = json.loads(result.stdout)["files"][0]["conditions"]
    (frequency,) = [c for c in condition["checks"] if c["rule"] == "mil-short-period-frequency"]
    text = path.read_text()
    assert frequency["n_alpha_source"] == ("CLa" if "CLa:" in text or "avl:" in text else "Zw")  # AVL gives CLa
