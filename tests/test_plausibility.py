"""Plausibility warnings (io/plausibility.py): key, value and likely cause, on the line of the key as written.

Bases: the Navion (Nelson 1998, imperial, coefficients per radian) and the 747 (Etkin & Reid 1996, SI,
dimensional); each case edits one value into a typical mistake. Neither base gives any warning.
"""

from __future__ import annotations

import pytest

from stabcheck.io.aircraft_file import load_text
from stabcheck.model import InputWarning
from stabcheck.physics.analysis import analyse
from tests.conftest import REFERENCE

NAVION = (REFERENCE / "navion-nelson.yaml").read_text()
B747 = (REFERENCE / "etkin-747-cruise.yaml").read_text()


def line_of(text: str, fragment: str) -> int:
    """1-based line of the first line containing ``fragment`` (independent of the loader's marks)."""
    return next(i for i, line in enumerate(text.splitlines(), 1) if fragment in line)


def warnings_of(text: str) -> tuple:
    return load_text(text, "f.yaml").conditions[0].warnings


def test_the_published_files_give_no_warning():
    assert warnings_of(NAVION) == () and warnings_of(B747) == ()


CASES = [
    # base, (old, new), key as written, words the message must hold
    (NAVION, ("CLa: 4.44", "CLa: 0.0775"), "CLa", ("CLa = 0.0775 /rad", "per degree", "4.44")),
    (NAVION, ("Cmq: -9.96", "Cmq: -0.174"), "Cmq", ("Cmq = -0.174", "Cma = -0.683", "per degree")),
    (
        NAVION.replace("Cnb: 0.0701", "Cnb: 0.00122"),
        ("Clb: -0.074", "Clb: -0.0013"),
        "Clb",
        ("Clb = -0.0013", "Cnb = 0.00122", "per degree"),
    ),  # both per degree; one alone is not warned
    (NAVION, ("CL: 0.41", "CL: 0.6"), "CL", ("CL = 0.6", "0.406", "level-flight")),
    (NAVION, ("rho: 0.002378", "rho: 1.225"), "rho", ("rho = 1.225 slug/ft³", "kg/m³")),
    (B747, ("rho: 0.3045", "rho: 2.0"), "rho", ("rho = 2 kg/m³", "slug/ft³")),
    (B747, ("V: 235.9", "V: 2500000"), "V", ("V = 2.5e+06 m/s", "speed range")),
    (B747, ("W: 2.83176e6", "m: 5.0e7"), "m", ("m = 5e+07 kg", "mass")),
    (B747, ("B: 4.49e7", "B: 4.49e3"), "B", ("B = 4490", "radius of gyration", "slug ft² or kg m²")),
]


@pytest.mark.parametrize("base, change, key, words", CASES, ids=[c[2] + " " + c[1][1] for c in CASES])
def test_each_mistake_is_warned_about_on_its_line(base, change, key, words):
    text = base.replace(*change, 1)
    assert text != base
    found = [w for w in warnings_of(text) if w.path[-1] == key]
    assert len(found) == 1, warnings_of(text)
    warning = found[0]
    assert isinstance(warning, InputWarning) and warning.line == line_of(text, change[1])
    for word in words:
        assert word in warning.message, warning.message


def test_an_si_altitude_in_feet_is_questioned():
    text = B747.replace("rho: 0.3045", "altitude: 40000", 1).replace("    CL: 0.654\n", "", 1)
    (warning,) = [w for w in warnings_of(text) if w.path[-1] == "altitude"]
    assert "is this in feet?" in warning.message and warning.line == line_of(text, "altitude: 40000")


def test_one_small_lateral_coefficient_alone_is_not_warned():
    assert warnings_of(NAVION.replace("Clb: -0.074", "Clb: -0.0013", 1)) == ()


def test_a_cl_off_by_less_than_20_percent_is_not_warned():
    # level-flight CL of the Navion: 2 (2750 lbf) / (0.002378 slug/ft³ (176 ft/s)² 184 ft²) = 0.4058
    assert warnings_of(NAVION.replace("CL: 0.41", "CL: 0.48", 1)) == ()  # 18 % above
    assert len(warnings_of(NAVION.replace("CL: 0.41", "CL: 0.49", 1))) == 1  # 21 % above


def test_sign_warnings_point_at_the_coefficient_as_written():
    text = NAVION.replace("Cmq: -9.96", "Cmq: 9.96", 1)
    analysis = analyse(load_text(text, "f.yaml").conditions[0])
    (warning,) = [w for w in analysis.warnings if "Mq > 0" in str(w)]
    assert warning.path[-1] == "Cmq" and warning.line == line_of(text, "Cmq: 9.96")
    assert "set by Cmq" in warning.message


def test_warnings_travel_to_the_analysis():
    text = NAVION.replace("CLa: 4.44", "CLa: 0.0775", 1)
    analysis = analyse(load_text(text, "f.yaml").conditions[0])
    assert any(w.path[-1] == "CLa" for w in analysis.warnings)
