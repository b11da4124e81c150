"""Derivative forms (SPEC section 2.1): each conversion against a hand-worked value, and one
aircraft in every form giving the same modes."""

from __future__ import annotations

import numpy as np
import pytest

from stabcheck.io import forms
from stabcheck.io.aircraft_file import load_file
from stabcheck.physics.analysis import analyse
from tests.conftest import DATA, REFERENCE

NAVION = {
    "CD": 0.05,
    "CLa": 4.44,
    "CDa": 0.33,
    "Cma": -0.683,
    "Cmadot": -4.36,
    "Cmq": -9.96,
    "CYb": -0.564,
    "Clb": -0.074,
    "Cnb": 0.0701,
    "Clp": -0.410,
    "Cnp": -0.0575,
    "Clr": 0.107,
    "Cnr": -0.125,
}


def test_coefficients_longitudinal_by_hand():
    """Navion (Nelson 1998 ex. 4.3), rho 0.002378 slug/ft^3, V 176 ft/s, S 184 ft^2, c 5.7 ft, CL 0.41:
    h = rho V S/2 = 0.002378*176*184/2 = 38.505 slug/s; k = h/2 = 19.252
    Xu = h(-2 CD) = -3.8505; Xw = h(CL - CDa) = 38.505*0.08 = 3.0804; Zu = h(-2 CL) = -31.574
    Zw = h(-CLa - CD) = -38.505*4.49 = -172.89; Mw = h c Cma = 38.505*5.7*(-0.683) = -149.90
    Mq = k c^2 Cmq = 19.252*32.49*(-9.96) = -6230.0; Mwdot = rho S c^2 Cmadot/4 = 0.002378*184*32.49*(-4.36)/4
       = -15.496"""
    d = forms.coefficients_longitudinal(NAVION, 0.002378, 176.0, 184.0, 5.7, 0.41)
    hand = {
        "Xu": -3.8505,
        "Xw": 3.0804,
        "Zu": -31.574,
        "Zw": -172.89,
        "Mw": -149.90,
        "Mq": -6230.0,
        "Mwdot": -15.496,
        "Zq": 0.0,
        "Mu": 0.0,
    }
    for key, value in hand.items():
        assert d[key] == pytest.approx(value, rel=2e-4, abs=1e-12), key


def test_coefficients_optional_terms_by_hand():
    """CTu, CDu, CLu, CLq, CLadot, Cmu with h = 38.505, k = 19.252, c = 5.7, rho S c/4 = 0.62350:
    Xu = h(-0.1 - 0.02 + 0.05) = -2.6953; Zu = h(-0.82 - 0.3) = -43.125; Zq = -k c CLq = -19.252*5.7*3.9 = -427.97
    Zwdot = -rho S c CLadot/4 = -0.62350*1.7 = -1.0600; Mu = h c Cmu = 38.505*5.7*0.01 = 2.1948"""
    co = dict(NAVION, CTu=0.05, CDu=0.02, CLu=0.3, CLq=3.9, CLadot=1.7, Cmu=0.01)
    d = forms.coefficients_longitudinal(co, 0.002378, 176.0, 184.0, 5.7, 0.41)
    hand = {"Xu": -2.6953, "Zu": -43.125, "Zq": -427.97, "Zwdot": -1.0600, "Mu": 2.1948}
    for key, value in hand.items():
        assert d[key] == pytest.approx(value, rel=2e-4), key


def test_coefficients_lateral_by_hand():
    """b = 33.4 ft, b^2 = 1115.56: Yv = h CYb = -21.717; Lv = h b Clb = -95.168; Nv = h b Cnb = 90.152;
    Lp = k b^2 Clp = 19.252*1115.56*(-0.41) = -8805.6; Nr = k b^2 Cnr = -2684.6;
    Yp = k b CYp = 19.252*33.4*0.1 = 64.30"""
    d = forms.coefficients_lateral(dict(NAVION, CYp=0.1), 0.002378, 176.0, 184.0, 33.4)
    hand = {"Yv": -21.717, "Lv": -95.168, "Nv": 90.152, "Lp": -8805.6, "Nr": -2684.6, "Yp": 64.30, "Yr": 0.0}
    for key, value in hand.items():
        assert d[key] == pytest.approx(value, rel=2e-4, abs=1e-12), key


def test_concise_primed_by_hand():
    """NT-33A (CR-2144 table II-7): Lbeta' = -5.49, Nbeta' = 0.667 per rad, V = 228 ft/s,
    A = 12 700, C = 32 001, E = 480 slug ft^2.
    Lv' = -5.49/228 = -0.024079, Nv' = 0.667/228 = 0.0029254
    Lv = A Lv' - E Nv' = -305.80 - 1.404 = -307.21; Nv = C Nv' - E Lv' = 93.616 + 11.558 = 105.17"""
    d = forms.concise_lateral(
        {"Yv": -0.125, "Lbeta": -5.49, "Nbeta": 0.667, "Lp": -2.03, "Lr": 0.641, "Np": -0.116, "Nr": -0.207},
        366.75,
        12700.0,
        32001.0,
        480.0,
        228.0,
        True,
    )
    assert d["Lv"] == pytest.approx(-307.21, rel=2e-4)
    assert d["Nv"] == pytest.approx(105.17, rel=2e-4)
    assert d["Yv"] == pytest.approx(-0.125 * 366.75)


def test_primed_round_trip():
    """L' = (C L + E N)/(AC - E^2), N' = (A N + E L)/(AC - E^2) recovers the primed values."""
    A, C, E = 12700.0, 32001.0, 480.0
    primed = {"Yv": 0.0, "Lv": -0.024, "Nv": 0.003, "Lp": -2.03, "Lr": 0.641, "Np": -0.116, "Nr": -0.207}
    d = forms.concise_lateral(primed, 1.0, A, C, E, 228.0, True)
    for rate in "vpr":
        L, N = d["L" + rate], d["N" + rate]
        assert pytest.approx(primed["L" + rate]) == (C * L + E * N) / (A * C - E * E)
        assert pytest.approx(primed["N" + rate]) == (A * N + E * L) / (A * C - E * E)


def test_concise_longitudinal_scales_by_mass_and_pitch_inertia():
    d = forms.concise_longitudinal({"Xu": -0.04, "Zwdot": 0.01, "Mw": -0.008, "Mwdot": -0.0015}, 366.75, 20700.0)
    assert d["Xu"] == pytest.approx(-0.04 * 366.75)
    assert d["Zwdot"] == pytest.approx(0.01 * 366.75)  # Zwdot concise is dimensionless
    assert d["Mw"] == pytest.approx(-0.008 * 20700.0)
    assert d["Mwdot"] == pytest.approx(-0.0015 * 20700.0)


def _roots(path):
    analysis = analyse(load_file(path).conditions[0])
    return np.sort_complex(np.array(analysis.longitudinal.roots + analysis.lateral.roots))


@pytest.mark.parametrize(
    "family, files",
    [
        ("Navion", ["reference/navion-nelson.yaml", "navion-derivatives.yaml", "navion-concise.yaml"]),
        ("NT-33A", ["reference/nt33a-approach.yaml", "nt33a-derivatives.yaml", "nt33a-concise-unprimed.yaml"]),
    ],
)
def test_one_aircraft_in_every_form_gives_the_same_modes(family, files):
    """The files in tests/data were converted from the reference case and written to 7 figures."""
    reference = _roots(DATA / files[0])
    for name in files[1:]:
        assert np.allclose(_roots(DATA / name), reference, rtol=1e-5), name


def test_reference_forms_are_what_they_say():
    assert "coefficients" in (REFERENCE / "navion-nelson.yaml").read_text()
    assert "primed: true" in (REFERENCE / "nt33a-approach.yaml").read_text()
