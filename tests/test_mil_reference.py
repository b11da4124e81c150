"""The mil-f-8785c profile on published aircraft, with the Levels worked out by hand.

Roots: Etkin & Reid (1996) sections 6.2 and 6.7 (747 cruise, within 0.5 %),
Nelson (1998) examples 4.3 and 5.3 (Navion, within 1 %); files in tests/data/reference.
"""

import math
from pathlib import Path

import pytest

from stabcheck.config import default_config
from stabcheck.engine import check_file

REFERENCE = Path(__file__).parent / "data" / "reference"


def levels(result) -> dict:
    assert result.error is None, result.error
    return {c.rule: c.level for c in result.conditions[0].checks}


@pytest.fixture
def boeing(tmp_path):
    """The 747 cruise with CLa: the file gives dimensional derivatives, so n/alpha needs the lift slope.

    CLa = 4.92 /rad from the file's Zw = -(1/2) rho V S (CLa + CD) = -90 300 N s/m with
    (1/2) rho V S = 18 353 kg/s, CD neglected (about 1 %; the CAP below is 45 % above its limit).
    """
    text = (REFERENCE / "etkin-747-cruise.yaml").read_text()
    text = text.replace("    g: 9.81\n", "    g: 9.81\n    CLa: 4.92\n")
    path = tmp_path / "b747.yaml"
    path.write_text(text)
    return path


def test_747_cruise_class_iii_category_b(boeing):
    # Worked by hand from Etkin's roots, Class III, Category B:
    # phugoid -0.003289 ± 0.06723j: zeta 0.0489 >= 0.04                        -> Level 1
    # short period -0.3719 ± 0.8875j: omega 0.962, zeta 0.386 in [0.30, 2.00]  -> Level 1
    # n/alpha = 0.3045 235.9^2 511 4.92 / (2 2.83176e6) = 7.52 g/rad,
    #   CAP = 0.962^2 / 7.52 = 0.123 in [0.085, 3.6] (Figure 2)               -> Level 1
    # Dutch roll -0.0330 ± 0.9466j: zeta 0.0349, zeta omega 0.0330 < 0.05 (L2), zeta >= 0, omega >= 0.4 -> Level 3
    # roll -0.5625: tau_R 1.78 s, > 1.4 and <= 3.0 (Table VII)                -> Level 2
    # spiral -0.0073: stable                                                    -> Level 1
    result = check_file(str(boeing), config=default_config("mil-f-8785c"), aircraft_class="III", category="B")
    assert levels(result) == {
        "mil-phugoid": 1,
        "mil-short-period-damping": 1,
        "mil-short-period-frequency": 1,
        "mil-dutch-roll": 3,
        "mil-roll-mode": 2,
        "mil-spiral": 1,
        "mil-roll-spiral": 1,
    }
    condition = result.conditions[0]
    assert condition.level == 3 and condition.passed is False
    frequency = next(c for c in condition.checks if c.rule == "mil-short-period-frequency")
    n_alpha = 0.3045 * 235.9**2 * 511.0 * 4.92 / (2 * 2.83176e6)
    assert f"n/α {n_alpha:.3g} g/rad" in frequency.message and abs(n_alpha - 7.52) < 0.01
    roll = next(c for c in condition.checks if c.rule == "mil-roll-mode")
    assert roll.value == pytest.approx(1 / 0.56248, rel=0.005)  # Etkin's roll root, 0.5 %


def test_747_passes_when_level_3_is_required(boeing):
    config = default_config("mil-f-8785c", required_level=3)
    result = check_file(str(boeing), config=config, aircraft_class="III", category="B")
    assert result.passed and result.conditions[0].level == 3


def test_navion_class_i_category_b_is_level_1():
    # Nelson's roots, Class I, Category B:
    # phugoid zeta 0.0801 >= 0.04; short period omega 3.61, zeta 0.698 in [0.30, 2.00];
    # n/alpha = 0.002378 176^2 184 4.44 / (2 2750) = 10.9 g/rad, CAP 3.61^2/10.9 = 1.19 in [0.085, 3.6];
    # Dutch roll zeta 0.204 >= 0.08, zeta omega 0.487 >= 0.15, omega 2.39 >= 0.4;
    # roll tau_R 1/8.435 = 0.119 s <= 1.4; spiral stable: every check Level 1.
    result = check_file(
        str(REFERENCE / "navion-nelson.yaml"), config=default_config("mil-f-8785c"), aircraft_class="I", category="B"
    )
    assert set(levels(result).values()) == {1}
    assert result.passed and result.conditions[0].level == 1
    n_alpha = 0.002378 * 176.0**2 * 184.0 * 4.44 / (2 * 2750.0)
    frequency = next(c for c in result.conditions[0].checks if c.rule == "mil-short-period-frequency")
    assert f"CAP {3.6083**2 / n_alpha:.3g}" in frequency.message  # Teper's omega_sp, 1 %
    assert math.isclose(n_alpha, 10.94, rel_tol=1e-3)


def test_missing_class_and_category_are_input_errors_but_a_missing_lift_slope_is_not():
    """SPEC section 8: without CLa, n/α comes from the stability-axis Zw, so only Class and Category are missing."""
    result = check_file(str(REFERENCE / "etkin-747-cruise.yaml"), config=default_config("mil-f-8785c"))
    assert result.error is not None and not result.conditions
    text = str(result.error)
    assert "class: missing" in text and "conditions[0].category: missing" in text and "CLa" not in text
