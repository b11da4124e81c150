"""AVL's .st files (SPEC section 8); the .mass files are in test_avl_mass.py.

The Navion (aircraft/navion.yaml: Nelson 1998, examples 4.3 and 5.3) is written
out here in the layout of AVL 3.3x's ST command (AVL 3.30 User Primer; the
``name = value`` columns of its "Stability-axis derivatives..." section), read
back, and must give the YAML's numbers exactly and the same roots to 1e-9.
"""

from __future__ import annotations

import pytest

from stabcheck.io.aircraft_file import load_file, load_text
from stabcheck.io.avl import AvlError, missing_coefficients, read_st
from stabcheck.io.yaml12 import load
from stabcheck.physics.analysis import analyse
from tests.conftest import ROOT

NAVION = ROOT / "aircraft" / "navion.yaml"


def navion_data() -> dict:
    return load(NAVION.read_text()).data


def st_text(co: dict, reference: dict, CL: float, cd_rows: bool = True, alpha: float = 0.0) -> str:
    """An AVL ST output with these coefficients, laid out as AVL 3.3x writes it (F10.6 numbers)."""

    def v(key):
        return f"{float(co.get(key, 0.0)):10.6f}"

    cd = f" x' force CD |    CDa = {v('CDa')}    CDb = {v('zero')}\n" if cd_rows else ""
    cd_rates = f" x' force CD |    CDp = {v('zero')}    CDq = {v('zero')}    CDr = {v('zero')}\n" if cd_rows else ""
    return f"""\
 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: North American Navion
     # Surfaces =   4
     # Strips   =  84
     # Vortices = 1008

  Sref = {reference["S"]:9.4f}       Cref = {reference["c"]:9.5f}       Bref = {reference["b"]:9.4f}
  Xref =    0.0000       Yref =    0.0000       Zref =    0.0000

 Standard axis orientation,  X fwd, Z down

 Run case:  sea level 176 ft/s

  Alpha = {alpha:10.5f}     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.158     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =  -0.05000     Cltot =   0.00000     Cl'tot =   0.00000
  CYtot =   0.00000     Cmtot =   0.00000
  CZtot = {-CL:10.6f}     Cntot =   0.00000     Cn'tot =   0.00000

  CLtot = {CL:10.6f}
  CDtot = {co["CD"]:10.6f}
  CDvis =   0.03500     CDind =   0.01500
  CLff  =   0.41000     CDff  =   0.01500    | Trefftz
  CYff  =   0.00000         e =    0.7800    | Plane

 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa = {v("CLa")}    CLb = {v("zero")}
 y  force CY |    CYa = {v("zero")}    CYb = {v("CYb")}
{cd} x' mom.  Cl'|    Cla = {v("zero")}    Clb = {v("Clb")}
 y  mom.  Cm |    Cma = {v("Cma")}    Cmb = {v("zero")}
 z' mom.  Cn'|    Cna = {v("zero")}    Cnb = {v("Cnb")}

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp = {v("zero")}    CLq = {v("CLq")}    CLr = {v("zero")}
 y  force CY |    CYp = {v("CYp")}    CYq = {v("zero")}    CYr = {v("CYr")}
{cd_rates} x' mom.  Cl'|    Clp = {v("Clp")}    Clq = {v("zero")}    Clr = {v("Clr")}
 y  mom.  Cm |    Cmp = {v("zero")}    Cmq = {v("Cmq")}    Cmr = {v("zero")}
 z' mom.  Cn'|    Cnp = {v("Cnp")}    Cnq = {v("zero")}    Cnr = {v("Cnr")}


 Neutral point  Xnp =   1.234567

 Clb Cnr / Clr Cnb  =   1.233236    (  > 1 if spirally stable )
"""


def navion_st(cd_rows: bool = True) -> str:
    data = navion_data()
    condition = data["conditions"][0]
    return st_text(condition["coefficients"], data["reference"], condition["CL"], cd_rows)


def test_navion_coefficients_round_trip_exactly():
    data = navion_data()
    condition = data["conditions"][0]
    st = read_st(navion_st(), "navion.st")
    yaml_co = condition["coefficients"]
    for key, value in st.coefficients.items():  # every AVL value is the YAML's (or 0 where Nelson gives none)
        assert value == yaml_co.get(key, 0.0), key
    assert set(yaml_co) - set(st.coefficients) == {"Cmadot"}  # AVL is quasi-steady: no alpha-dot derivatives
    assert (st.CL, st.coefficients["CD"]) == (condition["CL"], yaml_co["CD"])
    assert st.reference == data["reference"]
    assert st.alpha == 0.0 and st.mach == 0.158 and st.span_efficiency == 0.78
    assert st.neutral_point == 1.234567 and st.spiral_ratio == 1.233236
    assert st.values["Cnb"] == yaml_co["Cnb"]  # the spiral line "... Clr Cnb = " does not overwrite Cnb
    assert st.lines["CLa"] == 36


def test_navion_from_avl_gives_the_same_roots():
    """AVL's coefficients plus the condition's own Cmadot, loaded as a coefficients block: roots equal to 1e-9."""
    data = navion_data()
    st = read_st(navion_st(), "navion.st")
    co = {**st.coefficients, "Cmadot": data["conditions"][0]["coefficients"]["Cmadot"]}
    text = (
        NAVION.read_text().split("    coefficients:")[0]
        + "    coefficients:\n"
        + "".join(f"      {k}: {v!r}\n" for k, v in co.items())
    )
    restated = analyse(load_text(text, "navion-avl.yaml").conditions[0])
    original = analyse(load_file(NAVION).conditions[0])
    for motion in ("longitudinal", "lateral"):
        for a, b in zip(
            sorted(getattr(restated, motion).roots, key=lambda z: (z.real, z.imag)),
            sorted(getattr(original, motion).roots, key=lambda z: (z.real, z.imag)),
            strict=True,
        ):
            assert abs(a - b) <= 1e-9 * abs(b)


def test_old_layout_without_cd_rows_asks_for_cda():
    st = read_st(navion_st(cd_rows=False), "navion.st")
    assert "CDa" not in st.coefficients
    assert missing_coefficients(st, set()) == ["CDa"]
    assert missing_coefficients(st, {"CDa"}) == []
    assert missing_coefficients(read_st(navion_st(), "navion.st"), set()) == []


# A run case laid out as AVL 3.36 writes it: control deflections in the header, control-derivative
# columns named by their header line, Trefftz-drag and span-efficiency rows, primed names in one row,
# a negative number glued to its "=", the neutral-point and spiral lines. Numbers chosen for the test.
REAL_LAYOUT = """\
 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: Trainer
     # Surfaces =   4
     # Strips   =  72
     # Vortices = 864

  Sref =  1.5000       Cref = 0.25000       Bref =  6.0000
  Xref = 0.08000       Yref =  0.0000       Zref =  0.0000

 Standard axis orientation,  X fwd, Z down

 Run case: cruise

  Alpha =   2.50000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.050     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =  -0.00210     Cltot =   0.00000     Cl'tot =   0.00000
  CYtot =   0.00000     Cmtot =  -0.00012
  CZtot =  -0.52100     Cntot =   0.00000     Cn'tot =   0.00000

  CLtot =   0.52000
  CDtot =   0.02310
  CDvis =   0.01200     CDind = 0.0111000
  CLff  =   0.51800     CDff  = 0.0110500    | Trefftz
  CYff  =   0.00000         e =    0.9312    | Plane

   flap            =   0.00000
   aileron         =   0.00000
   elevator        =  -1.20000

 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   5.120000    CLb =   0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.310000
 x' force CD |    CDa =   0.081000    CDb =   0.000000
 x' mom.  Cl'|   Cl'a =   0.000000   Cl'b =  -0.052000
 y  mom.  Cm |    Cma =  -1.100000    Cmb =-10.123456
 z' mom.  Cn'|    Cna =   0.000000    Cnb =   0.061000

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =   0.000000    CLq =   7.400000    CLr =   0.000000
 y  force CY |    CYp =  -0.120000    CYq =   0.000000    CYr =   0.250000
 x' force CD |    CDp =   0.000000    CDq =   0.000000    CDr =   0.000000
 x' mom.  Cl'|    Clp =  -0.520000    Clq =   0.000000    Clr =   0.130000
 y  mom.  Cm |    Cmp =   0.000000    Cmq = -13.200000    Cmr =   0.000000
 z' mom.  Cn'|    Cnp =  -0.041000    Cnq =   0.000000    Cnr =  -0.083000

                  flap         d01     aileron      d02     elevator     d03
                  ----------------    ----------------    ----------------
 z' force CL |   CLd01 =   0.021000   CLd02 =   0.000000   CLd03 =   0.006500
 y  force CY |   CYd01 =   0.000000   CYd02 =  -0.000300   CYd03 =   0.000000
 x' mom.  Cl'|   Cld01 =   0.000000   Cld02 =  -0.004100   Cld03 =   0.000000
 y  mom.  Cm |   Cmd01 =  -0.002200   Cmd02 =   0.000000   Cmd03 =  -0.022000
 z' mom.  Cn'|   Cnd01 =   0.000000   Cnd02 =   0.000210   Cnd03 =   0.000000
 Trefftz drag| CDffd01 =   0.000350 CDffd02 =   0.000000 CDffd03 =   0.000060
 span eff.   |    ed01 =   0.010000    ed02 =   0.000000    ed03 =  -0.001000

 Neutral point  Xnp =   0.123400

 Clb Cnr / Clr Cnb  =   0.541215    (  > 1 if spirally stable )
"""


def test_real_layout_parses():
    st = read_st(REAL_LAYOUT, "trainer.st")
    assert st.coefficients == {
        "CLa": 5.12,
        "CDa": 0.081,
        "Cma": -1.1,
        "CLq": 7.4,
        "Cmq": -13.2,
        "CYb": -0.31,
        "Clb": -0.052,
        "Cnb": 0.061,
        "CYp": -0.12,
        "Clp": -0.52,
        "Cnp": -0.041,
        "CYr": 0.25,
        "Clr": 0.13,
        "Cnr": -0.083,
        "CD": 0.0231,
    }
    assert st.values["Cmb"] == -10.123456  # glued to its "="
    assert st.CL == 0.52 and st.alpha == 2.5 and st.mach == 0.05
    assert st.reference == {"S": 1.5, "c": 0.25, "b": 6.0} and st.reference_point == (0.08, 0.0, 0.0)
    assert set(st.controls) == {"flap", "aileron", "elevator"}
    assert st.controls["elevator"] == {
        "CL": 0.0065,
        "CY": 0.0,
        "Cl": 0.0,
        "Cm": -0.022,
        "Cn": 0.0,
        "CDff": 0.00006,
        "e": -0.001,
    }
    assert st.controls["aileron"]["Cl"] == -0.0041
    assert st.neutral_point == 0.1234 and st.spiral_ratio == 0.541215 and st.span_efficiency == 0.9312
    assert missing_coefficients(st, set()) == []


def test_control_names_written_before_their_slots():
    text = REAL_LAYOUT.replace(
        "                  flap         d01     aileron      d02     elevator     d03",
        "                  d01  flap           d02  aileron        d03  elevator",
    )
    assert set(read_st(text, "trainer.st").controls) == {"flap", "aileron", "elevator"}


def test_malformed_number_names_the_file_and_line():
    text = navion_st().replace("CLa =   4.440000", "CLa =   4.44x000")
    with pytest.raises(AvlError) as caught:
        read_st(text, "navion.st")
    (problem,) = caught.value.problems
    assert (problem.line, problem.file) == (36, "navion.st")
    assert str(caught.value).startswith("navion.st:36:") and "'4.44x000'" in str(caught.value)


def test_overflowed_number_is_an_error():
    with pytest.raises(AvlError, match=r"^trainer.st:53:45: .*Cmq =.*\*\*\*"):
        read_st(REAL_LAYOUT.replace("Cmq = -13.200000", "Cmq = **********"), "trainer.st")


def test_missing_section_and_values():
    with pytest.raises(AvlError, match=r"no 'Stability-axis derivatives\.\.\.' section"):
        read_st(navion_st().split(" Stability-axis")[0], "navion.st")
    with pytest.raises(AvlError, match="missing Cnr"):
        read_st(navion_st().replace("Cnr =", "Cxx ="), "navion.st")
    with pytest.raises(AvlError, match="missing CLtot"):
        read_st(navion_st().replace("  CLtot =", "  CLfoo ="), "navion.st")


def test_two_run_cases_in_one_file_are_refused():
    with pytest.raises(AvlError, match="more than one run case"):
        read_st(navion_st() + navion_st(), "navion.st")


def test_body_axis_output_is_not_read():
    body = " Geometry-axis derivatives...\n x force CX  |    CXu =  -0.017458    CXv =  -0.000069\n"
    with pytest.raises(AvlError, match="SB command"):
        read_st(body, "case.sb")
    st = read_st(body + navion_st(), "navion.st")  # an SB block before the ST one is skipped
    assert "CXu" not in st.values and st.coefficients["CLa"] == 4.44
