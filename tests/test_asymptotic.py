"""The notes' asymptotic formulas (eqs. 8, 9, 11, 12, 13) against values worked by hand.

Case: Boeing 747 cruise, tests/data/reference/etkin-747-cruise.yaml (Etkin & Reid
1996, Tables 6.1 and 6.6). Working, to four figures:

    m = W/g = 2.83176e6 / 9.81 = 288 661 kg
    q* = rho V S = 0.3045 * 235.9 * 511.0 = 36 706 kg/s;  t* = m/q* = 7.864 s
    xu = Xu/q* = -1982/36706 = -0.05400        zu = -25950/36706 = -0.7070
    zw = -90300/36706 = -2.460                 mw = Mw/(q* c) = -156300/(36706*8.324) = -0.5116
    mq = Mq/(q* c^2) = -1.521e7/(36706*69.29) = -5.980
    mwdot = Mwdot/(rho S c^2) = -17020/(0.3045*511*69.29) = -1.579
    b_ = B/(m c^2) = 4.49e7/(288661*69.29) = 2.245;  mu_c = m/(rho S c) = 222.9
    Phugoid (eq. 8): Omega = (-zu CL/2)^1/2 = (0.7070*0.327)^1/2 = 0.4808; zeta = 0.05400/(2*0.4808) = 0.05616
        omega_n = Omega/t* = 0.4808/7.864 = 0.06114 rad/s
    Short period (eq. 9): Omega^2 = (222.9*0.5116 + 5.980*2.460)/2.245 = (114.0 + 14.71)/2.245 = 57.34
        Omega = 7.572; zeta = (2.460 + (5.980 + 1.579)/2.245)/(2*7.572) = (2.460 + 3.367)/15.14 = 0.3848
        omega_n = 7.572/7.864 = 0.9629 rad/s
    Lateral, b = 59.64 m: nv = Nv/(q* b) = 213000/(36706*59.64) = 0.09730
        lv = -306200/(36706*59.64) = -0.1399;  lp = Lp/(q* b^2) = -1.075e7/(36706*3557) = -0.08234
        lr = 0.07600;  np = -0.01018;  nr = -0.06843
        a_ = A/(m b^2) = 2.47e7/(288661*3557) = 0.02406;  c_ = 6.73e7/(288661*3557) = 0.06555
        mu_s = m/(rho S b) = 31.11
    Dutch roll (eq. 11): Omega = (31.11*0.09730/0.06555)^1/2 = 6.795; omega = 6.795/7.864 = 0.8641 rad/s
    D = (-lp) nv + (-lv)(c_ CL/2 - np) = 0.08234*0.09730 + 0.1399*(0.06555*0.327 + 0.01018) = 0.01243
    Roll (eq. 12): Lambda = -D/(a_ nv) = -0.01243/(0.02406*0.09730) = -5.312; lambda = -0.6754 1/s
    Spiral (eq. 13): Lambda = -(0.327)(lv nr - lr nv)/D
        = -0.327*((-0.1399)(-0.06843) - 0.07600*0.09730)/0.01243 = -0.05724; lambda = -0.007278 1/s
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from stabcheck.io.aircraft_file import load_file
from stabcheck.physics import asymptotic
from stabcheck.physics.analysis import analyse
from tests.conftest import REFERENCE

HAND = 2e-3  # the working above carries four figures


@pytest.fixture(scope="module")
def b747():
    return analyse(load_file(REFERENCE / "etkin-747-cruise.yaml").conditions[0])


def test_nondimensional_parameters_by_hand(b747):
    nd = b747.nondimensional
    expected = {
        "t_star": 7.864,
        "xu": -0.05400,
        "zu": -0.7070,
        "zw": -2.460,
        "mw": -0.5116,
        "mq": -5.980,
        "mwdot": -1.579,
        "b_": 2.245,
        "mu_c": 222.9,
        "nv": 0.09730,
        "lv": -0.1399,
        "lp": -0.08234,
        "lr": 0.07600,
        "np": -0.01018,
        "nr": -0.06843,
        "a_": 0.02406,
        "c_": 0.06555,
        "mu_s": 31.11,
    }
    for key, value in expected.items():
        assert nd[key] == pytest.approx(value, rel=HAND), key


def test_phugoid_eq8_by_hand(b747):
    a = b747.modes["phugoid"].asymptotic
    assert a.natural_frequency == pytest.approx(0.06114, rel=HAND)
    assert a.damping_ratio == pytest.approx(0.05616, rel=HAND)


def test_short_period_eq9_by_hand(b747):
    a = b747.modes["short_period"].asymptotic
    assert a.natural_frequency == pytest.approx(0.9629, rel=HAND)
    assert a.damping_ratio == pytest.approx(0.3848, rel=HAND)


def test_dutch_roll_eq11_by_hand(b747):
    a = b747.modes["dutch_roll"].asymptotic
    assert a.natural_frequency == pytest.approx(0.8641, rel=HAND)
    root = max(a.characteristics.eigenvalues, key=lambda z: z.imag)
    assert root.real == 0.0  # undamped at this order


def test_roll_eq12_and_spiral_eq13_by_hand(b747):
    roll = b747.modes["roll_subsidence"].asymptotic.characteristics.eigenvalues[0]
    spiral = b747.modes["spiral"].asymptotic.characteristics.eigenvalues[0]
    assert roll.real == pytest.approx(-0.6754, rel=HAND)
    assert spiral.real == pytest.approx(-0.007278, rel=HAND)


def test_asymptotic_error_is_reported_against_exact(b747):
    """Short period: eq. 9 is within 1 % of the exact root for the 747 (Etkin & Reid section 6.2)."""
    assert b747.modes["short_period"].asymptotic.error < 0.01
    sp = b747.modes["phugoid"].asymptotic
    exact = max(b747.modes["phugoid"].exact.eigenvalues, key=lambda z: z.imag)
    approx = max(sp.characteristics.eigenvalues, key=lambda z: z.imag)
    assert sp.error == pytest.approx(abs(approx - exact) / abs(exact), rel=1e-12)


def test_roll_spiral_quadratic_roots_are_near_eqs_12_and_13():
    """The notes: the large root is about eq. 12 and the small one eq. 13 (747 values above).

    The quadratic's roots, -5.254 and -0.05792, differ from the separated forms by about 1 %.
    """
    roots = asymptotic.roll_spiral_quadratic(
        -0.1399, -0.08234, 0.07600, 0.09730, -0.01018, -0.06843, 0.02406, 0.06555, 0.654
    )
    large, small = sorted(roots.real, key=abs, reverse=True)
    assert large == pytest.approx(-5.312, rel=0.02)
    assert small == pytest.approx(-0.05724, rel=0.02)
    product = (-0.1399 * -0.06843 - 0.07600 * 0.09730) * 0.327 / (0.02406 * 0.09730)
    assert large * small == pytest.approx(product, rel=HAND)


def test_negative_radicand_gives_real_roots_and_no_frequency():
    """SPEC 1.3: when the radicand is negative the quadratic still has two real roots."""
    roots, omega, zeta = asymptotic.short_period(zw=-2.0, mq=-6.0, mwdot=-1.0, mw=0.2, mu_c=200.0, b_=2.0)
    assert math.isnan(float(omega)) and math.isnan(float(zeta))
    assert np.all(roots.imag == 0)
    product = roots[0] * roots[1]  # constant term (zw mq - mw mu_c)/b_ = (12 - 40)/2
    assert product.real == pytest.approx(-14.0)


def test_undefined_dutch_roll_when_nv_negative():
    roots, omega = asymptotic.dutch_roll(nv=-0.05, mu_s=30.0, c_=0.06)
    assert math.isnan(float(omega))
    assert sorted(roots.real) == pytest.approx([-5.0, 5.0])


def test_zero_denominator_is_nan_not_an_error():
    assert math.isnan(float(asymptotic.roll_subsidence(lv=-0.1, lp=-0.08, nv=0.0, np_=0.0, a_=0.02, c_=0.06, CL=0.6)))
    assert math.isnan(float(asymptotic.spiral(lv=0.0, lp=0.0, lr=0.07, nv=0.1, np_=0.0, nr=-0.07, c_=0.06, CL=0.6)))


def test_formulas_take_stacks():
    xu = np.array([-0.054, -0.02])
    zu = np.array([-0.707, -0.9])
    roots, omega, _zeta = asymptotic.phugoid(xu, zu, 0.654)
    assert roots.shape == (2, 2) and omega.shape == (2,)
    assert omega[1] == pytest.approx(math.sqrt(0.9 * 0.327))
