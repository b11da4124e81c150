"""AVL's .mass files (SPEC section 8): totals, units and the product of inertia's sign.

Mass totals are worked by hand in the comments; the inertia rotation is checked against
physics/axes.py and the published 747 values (Etkin & Reid 1996; Heffley & Jewell).
"""

from __future__ import annotations

import math

import pytest

from stabcheck.io import avl
from stabcheck.io.avl import AvlError, read_mass
from stabcheck.physics import axes

# AVL axes: x aft, y right, z up. Items, after the multiplier and adder lines are applied:
#   nose      m 2 at (0, 0, 0)
#   tail      m 2 at (4, 0, 1)                       (written 1.0 3.0 0 1 under "* 2 ..." and "+ 0 1")
#   fuselage  m 4 at (2, 0, 0.5), a box 1 x 3 x 0.5 (x, y, z): own Ixx = 4(3^2 + 0.5^2)/12 = 37/12,
#             Iyy = 4(1 + 0.25)/12 = 5/12, Izz = 4(1 + 9)/12 = 10/3, own Ixz = 0.1
#   wings     m 1 at (2, +-2, 0.5)
# M = 10; x_cg = (0 + 8 + 8 + 2 + 2)/10 = 2; z_cg = (0 + 2 + 2 + 0.5 + 0.5)/10 = 0.5; y_cg = 0.
# About the c.g.: nose (-2, 0, -0.5), tail (2, 0, 0.5), box (0, 0, 0), wings (0, +-2, 0):
#   Ixx = 37/12 + 2(0.25) + 2(0.25) + 2(1)(4)            = 145/12
#   Iyy = 5/12 + 2(4 + 0.25) + 2(4 + 0.25)               = 209/12
#   Izz = 10/3 + 2(4) + 2(4) + 2(1)(4)                   = 82/3
#   Ixz = 0.1 + 2(-2)(-0.5) + 2(2)(0.5)                  = 4.1,   Ixy = Iyz = 0
MASS = (
    """\
#  test aircraft: point masses and a box
!  lengths in m, masses in kg
Lunit = 1.0 m
Munit = 1.0 kg
Tunit = 1.0 s
g   = 9.81
rho = 1.225
#  mass   x     y     z      Ixx     Iyy    Izz   [  Ixy   Ixz   Iyz ]
   2.0    0.0   0.0   0.0    0       0      0                           ! nose
*  2.     1.    1.    1.     2.      2.     2.       2.    2.    2.
+  0.     1.    0.    0.
   1.0    3.0   0.0   1.0                                               ! tail
   2.0    1.0   0.0   0.5  IXX IYY IZZ  0.0  0.05   0.0     ! fuselage box
*  1.
   1.0    1.0   2.0   0.5                                               ! right wing
   1.0    1.0  -2.0   0.5                                               ! left wing
""".replace("IXX", repr(37 / 24))
    .replace("IYY", repr(5 / 24))
    .replace("IZZ", repr(10 / 6))
)


def test_mass_totals_worked_by_hand():
    m = read_mass(MASS, "test.mass")
    assert m.items == 5 and m.mass == 10.0
    assert m.cg == pytest.approx((2.0, 0.0, 0.5), abs=1e-15)
    assert m.Ixx == pytest.approx(145 / 12, rel=1e-14)
    assert m.Iyy == pytest.approx(209 / 12, rel=1e-14)
    assert m.Izz == pytest.approx(82 / 3, rel=1e-14)
    assert m.Ixz == pytest.approx(4.1, rel=1e-14)
    assert m.Ixy == 0.0 and m.Iyz == 0.0
    assert (m.g, m.rho) == (9.81, 1.225)


def test_mass_units_to_si_and_imperial():
    # 1000 g at x = +-10 in: M = 2 kg; Iyy = Izz = 2 (1 kg)(0.254 m)^2 = 0.129032 kg m^2.
    text = "Lunit = 0.0254 m\nMunit = 0.001 kg\n1000 10 0 0\n1000 -10 0 0 ! other\n"
    m = read_mass(text, "inches.mass")
    assert m.mass == pytest.approx(2.0, rel=1e-15) and m.Iyy == pytest.approx(0.129032, rel=1e-12)
    imperial = m.imperial()
    # 1 slug = 14.5939029 kg and 1 slug ft^2 = 1.35581795 kg m^2 (NIST SP 811, Appendix B.8).
    assert imperial["m"] == pytest.approx(2.0 / 14.5939029, rel=1e-8)
    assert imperial["B"] == pytest.approx(0.129032 / 1.35581795, rel=1e-8)
    # Lunit in feet, Munit in slugs: the same item in imperial units comes back as written.
    m = read_mass("Lunit = 1 ft\nMunit = 1 slug\n3.0 2.0 0 1.0\n1.0 -6.0 0 -3.0\n", "ft.mass")
    assert m.imperial()["m"] == pytest.approx(4.0, rel=1e-14)
    # c.g. x = 0, z = 0; Ixz = 3(2)(1) + 1(-6)(-3) = 24 slug ft^2
    assert m.imperial()["E"] == pytest.approx(24.0, rel=1e-14)


def test_product_of_inertia_sign_two_point_masses():
    """AVL's Ixz (x aft, z up) is the file's E (x forward, z down) with the same sign.

    Two 1 kg masses, one forward and low, one aft and high (a tail fin), c.g. between them.
    AVL axes: forward-low at (x, z) = (-1, -1), aft-high at (1, 1); body axes x_b = -x, z_b = -z:
    forward-low at (1, 1), aft-high at (-1, -1). E = sum m x_b z_b = 1 + 1 = +2 kg m^2,
    positive as for an airliner's fin above and behind the c.g. (747 body-axis Ixz > 0, SPEC 1.4).
    """
    m = read_mass("Lunit = 1 m\nMunit = 1 kg\n1 -1 0 -1 ! nose low\n1 1 0 1 ! fin high\n", "two.mass")
    body = [(1.0, 1.0, 1.0), (1.0, -1.0, -1.0)]  # (m, x_b, z_b)
    assert m.Ixz == sum(mass * x * z for mass, x, z in body) == 2.0
    assert m.si()["E"] == 2.0
    # Mirror the fin below the axis: the sign flips.
    m = read_mass("Lunit = 1 m\nMunit = 1 kg\n1 -1 0 1\n1 1 0 -1\n", "two.mass")
    assert m.Ixz == -2.0


def test_inertia_in_stability_axes():
    # Agrees with the loader's rotation (axes.lateral_to_stability) ...
    A, C, E = 2.0e7, 6.0e7, 1.3e6
    zeros = dict.fromkeys(("Yv", "Yp", "Yr", "Lv", "Lp", "Lr", "Nv", "Np", "Nr"), 0.0)
    _, A_s, C_s, E_s = axes.lateral_to_stability(zeros, A, C, E, math.radians(4.6))
    expected = (float(A_s), float(C_s), float(E_s))
    assert avl.inertia_in_stability_axes(A, C, E, 4.6) == pytest.approx(expected, rel=1e-12)
    # ... and with the published 747 values: Etkin & Reid's stability-axis A = 2.47e7, C = 6.73e7,
    # E = -2.12e6 kg m^2 turned back by alpha0 = 4.6 deg give Heffley & Jewell's body-axis
    # Ixz = +970 056 slug ft^2 (x 1.35581795 kg m^2) to the 3 digits of Etkin's table (1.5 %).
    _, _, E_body = avl.inertia_in_stability_axes(2.47e7, 6.73e7, -2.12e6, -4.6)
    assert E_body == pytest.approx(970056 * 1.35581795, rel=0.015)


@pytest.mark.parametrize(
    "text, line, message",
    [
        ("Lunit = 1 m\nMunit = 1 kg\n1 2 x 0\n", 3, "expected a number, found 'x'"),
        ("Lunit = 1 m\nMunit = 1 kg\n1 2 3\n", 3, "expected 4 to 10 numbers"),
        ("Lunit = 1 m\nMunit = 1 kg\nLumit = 2 m\n1 0 0 0\n", 3, "unknown parameter 'Lumit'"),
        ("Lunit = 1 furlong\nMunit = 1 kg\n1 0 0 0\n", 1, "Lunit: expected a unit name"),
        ("Lunit = 1 m\nMunit = 1 kg\n* 1 2 y\n1 0 0 0\n", 3, "expected a number, found 'y'"),
        ("Lunit = 1 m\nMunit = 1 kg\n# nothing\n", None, "no mass rows"),
        ("Lunit = 1 m\nMunit = 1 kg\n-1 0 0 0\n", None, "total mass is -1"),
    ],
)
def test_mass_errors_name_the_file_and_line(text, line, message):
    with pytest.raises(AvlError) as caught:
        read_mass(text, "bad.mass")
    (problem,) = caught.value.problems
    assert problem.line == line and problem.file == "bad.mass" and message in problem.message
    assert str(caught.value).startswith(f"bad.mass:{line}:" if line else "bad.mass:")
