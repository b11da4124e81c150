"""Exact modes of the published reference cases against their published values.

The cases and their expected values are copies of the team's reference set
(tests/data/reference); each .expected.yaml names its source and tolerance.
"""

from __future__ import annotations

import pytest
import yaml

from stabcheck.io.aircraft_file import load_file
from stabcheck.physics.analysis import analyse
from tests.conftest import REFERENCE, nonempty

CASES = nonempty(
    sorted(p.stem for p in REFERENCE.glob("*.yaml") if not p.name.endswith(".expected.yaml")), "reference cases"
)


def _analysis(case):
    return analyse(load_file(REFERENCE / f"{case}.yaml").conditions[0])


def _expected(case):
    return yaml.safe_load((REFERENCE / f"{case}.expected.yaml").read_text())


def test_all_three_cases_are_present():
    assert CASES == ["etkin-747-cruise", "navion-nelson", "nt33a-approach"]


def test_747_roots_match_etkin_and_reid():
    """Etkin & Reid (1996) eqs. 6.2,2-6.2,3 and 6.7,2-6.7,3; 0.5 % on real and imaginary parts."""
    expected = _expected("etkin-747-cruise")
    rtol = expected["rtol"]
    analysis = _analysis("etkin-747-cruise")
    for mode, written in expected["eigenvalues"].items():
        published = complex(*written) if isinstance(written, list) else complex(written)
        root = max(analysis.modes[mode].exact.eigenvalues, key=lambda z: z.imag)
        assert root.real == pytest.approx(published.real, rel=rtol), mode
        if published.imag:
            assert root.imag == pytest.approx(published.imag, rel=rtol), mode
            assert abs(root) == pytest.approx(abs(published), rel=rtol), mode
        else:
            assert root.imag == 0.0


@pytest.mark.parametrize("case", ["navion-nelson", "nt33a-approach"])
def test_mode_characteristics_match_published(case):
    """Navion: Teper (1969) CR-96008 / Nelson (1998), 1 %. NT-33A: Heffley & Jewell (1972) CR-2144, 1 %
    (phugoid damping 3 %)."""
    expected = _expected(case)
    overrides = expected.get("rtol_overrides", {})
    analysis = _analysis(case)
    for mode, fields in expected["modes"].items():
        exact = analysis.modes[mode].exact
        for key, published in fields.items():
            tol = overrides.get(f"{mode}.{key}", expected["rtol"])
            got = exact.max_real_part if key == "eigenvalue" else getattr(exact, key)
            assert got == pytest.approx(published, rel=tol), f"{mode}.{key}"


@pytest.mark.parametrize("case", CASES)
def test_reference_cases_pass_every_notes_rule(case):
    """Each .expected.yaml says: all pass under profile notes."""
    from stabcheck.engine import check_conditions

    assert _expected(case)["checks"] == "all pass under profile notes"
    checks = check_conditions([_analysis(case).condition])[0].checks
    assert [c.rule for c in checks if c.passed is not True] == []
