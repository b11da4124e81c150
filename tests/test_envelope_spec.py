"""The sweep: and uncertainty: grammar (SPEC section 5): every error with file:line:col, and the specs it builds.

Expected values are written by hand from the SPEC text; line numbers count the lines of the
text built here (the condition's sweep/uncertainty keys start at line START).
"""

from __future__ import annotations

import math

import pytest

from stabcheck.io.atmosphere import density
from stabcheck.io.envelope_paths import Context, nominal_values
from stabcheck.io.envelope_spec import MAX_CONDITIONS, Parameter, parse_envelope
from stabcheck.io.problems import Checker
from stabcheck.io.yaml12 import load

HEAD = """stabcheck: 1
aircraft: Navion
units: imperial
reference: {S: 184.0, c: 5.7, b: 33.4}
mass: {W: 2750.0, A: 1048.0, B: 3000.0, C: 3530.0}
conditions:
  - name: cruise
    V: 176.0
    rho: 0.002378
"""
LON = "      CD: 0.05\n      CLa: 4.44\n      CDa: 0.33\n      Cma: -0.683\n      Cmq: -9.96\n"
LAT = (
    "      CYb: -0.564\n      Clb: -0.074\n      Cnb: 0.0701\n      Clp: -0.410\n      Cnp: -0.0575\n"
    "      Clr: 0.107\n      Cnr: -0.125\n"
)


U10 = "    uncertainty:\n      samples: 10\n"


def text(tail: str, cl: bool = False, lon: bool = True) -> tuple[str, int]:
    """The file, and the line number of the first line of ``tail``."""
    body = HEAD + ("    CL: 0.41\n" if cl else "") + "    coefficients:\n" + (LON if lon else "") + LAT
    return body + tail, body.count("\n") + 1


def problems(tail: str, **options) -> tuple[list[str], int]:
    source, start = text(tail, **options)
    document = load(source)
    check = Checker(document)
    data = document.data
    context = Context("imperial", data["mass"], data["reference"])
    parse_envelope(check, data["conditions"][0], ("conditions", 0), context)
    return [p.format("f.yaml") for p in check.problems], start


def envelope(tail: str, **options):
    source, _ = text(tail, **options)
    document = load(source)
    check = Checker(document)
    data = document.data
    result = parse_envelope(
        check, data["conditions"][0], ("conditions", 0), Context("imperial", data["mass"], data["reference"])
    )
    assert check.problems == []
    return result


# (id, tail, options, line offset from the tail's first line, column, expected text after "path: ")
CASES = [
    (
        "unknown path",
        "    sweep:\n      Vv: [1]\n",
        {},
        1,
        7,
        "conditions[0].sweep.Vv: unknown path (did you mean V?); this condition can take V, rho, altitude, g, CL",
    ),
    (
        "unknown block key",
        "    sweep:\n      coefficients.Cnbb: [1]\n",
        {},
        1,
        7,
        "unknown path (did you mean coefficients.Cnb?)",
    ),
    (
        "other block",
        "    sweep:\n      derivatives.Nv: [1]\n",
        {},
        1,
        7,
        "the condition's derivatives are a coefficients block, not derivatives",
    ),
    (
        "absent motion",
        "    sweep:\n      coefficients.Cma: [-0.5]\n",
        {"lon": False},
        1,
        7,
        "gives no derivatives of the motion coefficients.Cma belongs to",
    ),
    ("alpha0 in stability axes", "    sweep:\n      alpha0: [1, 2]\n", {}, 1, 7, "alpha0 applies only with axes: body"),
    (
        "steps 0",
        "    sweep:\n      V: {from: 100, to: 200, steps: 0}\n",
        {},
        1,
        31,
        "conditions[0].sweep.V.steps: expected the number of values (one value: write [x]), a whole number from 2",
    ),
    ("steps not whole", "    sweep:\n      V: {from: 100, to: 200, steps: 2.5}\n", {}, 1, 31, "found 2.5"),
    ("steps boolean", "    sweep:\n      V: {from: 100, to: 200, steps: true}\n", {}, 1, 31, "found true (a boolean)"),
    ("steps too many", "    sweep:\n      V: {from: 100, to: 200, steps: 2000000}\n", {}, 1, 31, "found 2000000"),
    ("range missing steps", "    sweep:\n      V: {from: 100, to: 200}\n", {}, 1, 7, "missing required key steps"),
    ("from equals to", "    sweep:\n      V: {from: 100, to: 100, steps: 3}\n", {}, 1, 22, "a range needs from != to"),
    ("empty list", "    sweep:\n      V: []\n", {}, 1, 7, "expected one or more values, found an empty list"),
    ("empty sweep", "    sweep: {}\n", {}, 0, 5, "conditions[0].sweep: expected a mapping of paths"),
    (
        "repeated value",
        "    sweep:\n      V: [100, 120, 100]\n",
        {},
        1,
        21,
        "conditions[0].sweep.V[2]: the value 100 is",
    ),
    ("negative speed", "    sweep:\n      V: [100, -5]\n", {}, 1, 16, "expected a positive number, found -5"),
    (
        "altitude off the table",
        "    sweep:\n      altitude: [0, 400000]\n",
        {},
        1,
        21,
        "expected a number from -16404 to 282152, found 400000",
    ),
    ("text value", "    sweep:\n      V: [100, fast]\n", {}, 1, 16, "expected a number, found 'fast'"),
    (
        "rho and altitude",
        "    sweep:\n      rho: [0.002]\n      altitude: [0]\n",
        {},
        1,
        7,
        "rho and altitude are one quantity",
    ),
    (
        "m and W",
        "    sweep:\n      mass.m: [80]\n      mass.W: [2500]\n",
        {},
        1,
        7,
        "mass.m and mass.W are one quantity",
    ),
    (
        "too many grid points",
        ("    sweep:\n      V: {from: 100, to: 200, steps: 100000}\n      g: {from: 32, to: 33, steps: 10000}\n"),
        {},
        0,
        5,
        "1e+09 grid points; at most 1e+08",
    ),
    (
        "negative samples",
        "    uncertainty:\n      samples: -5\n      coefficients.Cnb: {relative: 0.2}\n",
        {},
        1,
        7,
        "conditions[0].uncertainty.samples: expected the number of samples, a whole number from 1 to 1e+08, found -5",
    ),
    (
        "zero samples",
        "    uncertainty:\n      samples: 0\n      coefficients.Cnb: {relative: 0.2}\n",
        {},
        1,
        7,
        "found 0",
    ),
    (
        "missing samples",
        "    uncertainty:\n      coefficients.Cnb: {relative: 0.2}\n",
        {},
        0,
        5,
        "missing required key samples",
    ),
    (
        "seed not whole",
        U10 + "      seed: 1.5\n      coefficients.Cnb: {relative: 0.2}\n",
        {},
        2,
        7,
        "conditions[0].uncertainty.seed: expected the seed, a whole number from 0",
    ),
    ("negative seed", U10 + "      seed: -1\n      coefficients.Cnb: {relative: 0.2}\n", {}, 2, 7, "found -1"),
    ("no parameters", U10, {}, 0, 5, "expected one or more uncertain parameters"),
    (
        "unknown distribution",
        U10 + ("      coefficients.Cnb: {relative: 0.2, distribution: normall}\n"),
        {},
        2,
        41,
        "expected one of uniform, normal, found 'normall' (did you mean normal?)",
    ),
    (
        "relative and sigma",
        U10 + "      coefficients.Cnb: {relative: 0.2, sigma: 0.01}\n",
        {},
        2,
        7,
        "expected exactly one of relative, sigma or from/to, found relative and sigma",
    ),
    (
        "relative and from",
        U10 + ("      coefficients.Cnb: {relative: 0.2, from: 0.05, to: 0.09}\n"),
        {},
        2,
        7,
        "found relative and from",
    ),
    ("to without from", U10 + "      coefficients.Cnb: {to: 0.09}\n", {}, 2, 7, "a range needs both from and to"),
    ("from without to", U10 + "      coefficients.Cnb: {from: 0.05}\n", {}, 2, 7, "a range needs both from and to"),
    (
        "sigma uniform",
        U10 + ("      coefficients.Cnb: {sigma: 0.01, distribution: uniform}\n"),
        {},
        2,
        39,
        "sigma describes a normal",
    ),
    (
        "range normal",
        U10 + ("      coefficients.Cnb: {from: 0.05, to: 0.09, distribution: normal}\n"),
        {},
        2,
        48,
        "a from/to range is uniform",
    ),
    (
        "unknown parameter key",
        U10 + "      coefficients.Cnb: {relativ: 0.2}\n",
        {},
        2,
        26,
        "unknown key (did you mean relative?)",
    ),
    (
        "normal relative, nominal 0",
        U10 + ("      coefficients.CYp: {relative: 0.2, distribution: normal}\n"),
        {},
        2,
        26,
        "the nominal coefficients.CYp is 0, so a relative uncertainty is zero",
    ),
    (
        "uniform relative, nominal 0",
        U10 + "      coefficients.CYp: {relative: 0.2}\n",
        {},
        2,
        26,
        "the nominal coefficients.CYp is 0",
    ),
    (
        "negative relative",
        U10 + "      coefficients.Cnb: {relative: -0.2}\n",
        {},
        2,
        26,
        "expected a positive number, found -0.2",
    ),
    ("speed through zero", U10 + "      V: {relative: 1.5}\n", {}, 2, 11, "V must stay positive: relative must be < 1"),
    (
        "sigma without a written value",
        U10 + "      altitude: {sigma: 100}\n",
        {},
        2,
        18,
        "altitude has no value written in the condition",
    ),
    (
        "swept and uncertain",
        (
            "    sweep:\n      coefficients.Cnb: [0.05, 0.07]\n    uncertainty:\n      samples: 10\n"
            "      coefficients.Cnb: {relative: 0.2}\n"
        ),
        {},
        4,
        7,
        "a path is swept or uncertain, not both",
    ),
    (
        "rho swept, altitude uncertain",
        (
            "    sweep:\n      rho: [0.002, 0.0023]\n    uncertainty:\n      samples: 10\n"
            "      altitude: {from: 0, to: 1000}\n"
        ),
        {},
        4,
        7,
        "altitude is swept (rho)",
    ),
    (
        "too many conditions",
        (
            "    sweep:\n      V: {from: 100, to: 200, steps: 10000}\n    uncertainty:\n"
            "      samples: 100000\n      coefficients.Cnb: {relative: 0.2}\n"
        ),
        {},
        3,
        7,
        "10000 grid points x 100000 samples = 1e+09 conditions; at most 1e+08",
    ),
]


@pytest.mark.parametrize(
    ("tail", "options", "offset", "column", "expected"), [c[1:] for c in CASES], ids=[c[0] for c in CASES]
)
def test_each_error_names_file_line_column_and_path(tail, options, offset, column, expected):
    found, start = problems(tail, **options)
    assert found, "expected a problem"
    assert found[0].startswith(f"f.yaml:{start + offset}:{column}: "), found
    assert expected in found[0], found


@pytest.mark.parametrize(
    "varied",
    ["V: [150, 176]", "rho: [0.002, 0.002378]", "altitude: [0, 1000]", "mass.W: [2500, 2750]", "mass.m: [80, 85]"],
)
def test_a_written_trim_cl_with_a_varied_trim_quantity_is_an_error(varied):
    found, _start = problems(f"    sweep:\n      {varied}\n", cl=True)
    cl_line = HEAD.count("\n") + 1
    assert found[-1].startswith(f"f.yaml:{cl_line}:5: conditions[0].CL: a trim CL is written, but "), found
    assert "remove CL (it is then recomputed at each point) or vary CL too" in found[-1]


def test_a_written_cl_is_fine_when_cl_is_varied_too_or_nothing_trim_related_varies():
    assert problems("    sweep:\n      V: [150, 176]\n      CL: [0.41, 0.6]\n", cl=True)[0] == []
    assert problems("    sweep:\n      coefficients.Cnb: [0.05, 0.07]\n", cl=True)[0] == []
    assert (
        problems(
            "    uncertainty:\n      samples: 5\n      V: {from: 150, to: 176}\n      CL: {relative: 0.1}\n", cl=True
        )[0]
        == []
    )


def test_a_valid_sweep_keeps_the_written_order_and_descending_ranges():
    result = envelope(
        "    sweep:\n      V: {from: 200, to: 100, steps: 3}\n      altitude: [0, 1500, 3000]\n"
        "      mass.W: [2400, 2750]\n"
    )
    assert result.sweep.names == ("V", "altitude", "mass.W")
    assert result.sweep.axes[0].values == (200.0, 150.0, 100.0)
    assert result.sweep.size == 18
    assert result.uncertainty is None


def test_a_valid_uncertainty_gives_each_form_its_distribution():
    result = envelope(
        "    uncertainty:\n      samples: 100\n      seed: 7\n"
        "      coefficients.Cnb: {relative: 0.2}\n"
        "      coefficients.Clb: {relative: 0.3, distribution: normal}\n"
        "      coefficients.Cmq: {from: -8, to: -12}\n"
        "      coefficients.Cnr: {sigma: 0.01}\n"
    )
    u = result.uncertainty
    assert (u.samples, u.seed) == (100, 7)
    assert u.parameters == (
        Parameter("coefficients.Cnb", "uniform", relative=0.2),
        Parameter("coefficients.Clb", "normal", relative=0.3),
        Parameter("coefficients.Cmq", "uniform", low=-12.0, high=-8.0),
        Parameter("coefficients.Cnr", "normal", sigma=0.01),
    )


def test_optional_block_keys_and_defaults_have_nominal_values():
    """Nominal values as written, defaults as SPEC section 2 gives them; the level-flight CL from
    CL = 2 W cos(gamma0) / (rho V^2 S) with the file's numbers (W = 2750 lbf, rho = 0.002378, V = 176, S = 184)."""
    source, _ = text("")
    data = load(source).data
    context = Context("imperial", data["mass"], data["reference"])
    nominal = nominal_values(
        data["conditions"][0],
        ["coefficients.Cnb", "coefficients.CYp", "g", "gamma0", "mass.E", "mass.W", "mass.m", "CL", "V"],
        context,
    )
    assert nominal["coefficients.Cnb"] == 0.0701
    assert nominal["coefficients.CYp"] == 0.0
    assert nominal["g"] == 32.174 and nominal["gamma0"] == 0.0 and nominal["mass.E"] == 0.0
    assert nominal["mass.W"] == 2750.0
    assert nominal["mass.m"] == pytest.approx(2750.0 / 32.174, rel=1e-12)
    assert nominal["CL"] == pytest.approx(2 * 2750.0 / (0.002378 * 176.0**2 * 184.0), rel=1e-12)
    assert nominal["V"] == 176.0
    altitude = {"name": "x", "V": 176.0, "altitude": 1000.0}
    assert nominal_values(altitude, ["CL"], context)["CL"] == pytest.approx(
        2 * 2750.0 / (density(1000.0, "imperial") * 176.0**2 * 184.0), rel=1e-12
    )


def test_the_limit_is_checked_before_any_grid_is_built():
    """10^5 x 10^4 values would take 8 GB as a grid; the error comes first, and fast."""
    found, _ = problems(
        "    sweep:\n      V: {from: 100, to: 200, steps: 100000}\n      g: {from: 32, to: 33, steps: 10000}\n"
    )
    assert len(found) == 1 and f"{MAX_CONDITIONS:.0e}" in found[0]
    assert math.isclose(1e9, 100000 * 10000)


CONCISE_BODY = """stabcheck: 1
aircraft: T
units: SI
reference: {S: 20.0, c: 2.0, b: 10.0}
mass: {m: 1000.0, A: 1000.0, B: 2000.0, C: 3000.0}
conditions:
  - name: body
    V: 60.0
    rho: 1.2
    axes: body
    alpha0: 3.0
    concise: {primed: true, Yv: -0.2, Lbeta: -5.0, Lp: -4.0, Lr: 1.0, Nbeta: 3.0, Np: -0.1, Nr: -0.5}
    sweep:
"""


@pytest.mark.parametrize(
    ("key", "expected"),
    [
        (
            "concise.Nv",
            "f.yaml:14:7: conditions[0].sweep.concise.Nv: the concise block gives Nbeta, not Nv; vary concise.Nbeta",
        ),
        ("concise.primed", "f.yaml:14:7: conditions[0].sweep.concise.primed: concise.primed is not a number"),
        ("concise.Mq", "gives no derivatives of the motion concise.Mq belongs to"),
    ],
)
def test_sideslip_forms_and_options_of_a_concise_block(key, expected):
    source = CONCISE_BODY + f"      {key}: [1.0]\n"
    document = load(source)
    check = Checker(document)
    parse_envelope(check, document.data["conditions"][0], ("conditions", 0), Context("SI", document.data["mass"]))
    assert len(check.problems) == 1 and expected in check.problems[0].format("f.yaml")


def test_body_axes_take_alpha0_and_sideslip_forms_as_written():
    source = CONCISE_BODY + "      alpha0: [2, 4]\n      concise.Nbeta: [2.0, 4.0]\n      concise.Yp: [0.1]\n"
    document = load(source)
    check = Checker(document)
    result = parse_envelope(check, document.data["conditions"][0], ("conditions", 0), Context("SI"))
    assert check.problems == []
    assert result.sweep.names == ("alpha0", "concise.Nbeta", "concise.Yp")  # Yp: optional, absent, default 0
