"""Numbers as the reports show them: never a negative zero (issue 23.7), in the table, the HTML and the JSON.

The formatter is held against float formatting with the sign dropped by hand; the outputs of a file whose
written values are negative zeros (a sweep of Clb over [-0.0, -0.074], Cnp written -0.0) are searched for a
number token whose value is zero and whose text has a minus sign.
"""

from __future__ import annotations

import json
import math
import re

import pytest

from stabcheck.report.numbers import shown
from tests.test_envelope_grid import COEFFICIENTS, HEAD

NUMBER = re.compile(r"[-+]?\d+(?:\.\d*)?(?:e[-+]?\d+)?")


@pytest.mark.parametrize(
    "x, spec, text",
    [
        (-0.0, ".3g", "0"),
        (-0.0, "g", "0"),
        (-0.0, ".4g", "0"),
        (-0.0004, ".2f", "0.00"),
        (-0.4, ".0f", "0"),
        (-0.0, ".3e", "0.000e+00"),
        (-0.0, "+.4g", "+0"),
        (0.0, "+.4g", "+0"),
        (-0.6, ".0f", "-1"),
        (-1e-300, ".3g", "-1e-300"),
        (-0.00123, ".3g", "-0.00123"),
        (-math.inf, ".3g", "-inf"),
        (2.5, ".3g", "2.5"),
    ],
)
def test_shown_is_format_without_a_negative_zero(x, spec, text):
    assert shown(x, spec) == text
    if text.lstrip("+-") != "inf":
        assert float(text) == float(format(x, spec))  # the same number, only the sign of a zero dropped


def negative_zeros(text: str) -> list[str]:
    """Every number token in ``text`` that is a zero written with a minus sign."""
    return [t for t in NUMBER.findall(text) if t.startswith("-") and float(t) == 0.0]


def test_the_helper_finds_negative_zeros():
    assert negative_zeros("margin -0 1/s, Clb=-0.0 and -0e+00 but not -0.01, 0 or x15-mach2") == [
        "-0",
        "-0.0",
        "-0e+00",
    ]


def zero_file(tmp_path):
    text = (
        HEAD
        + "  - name: cruise\n    V: 176.0\n    rho: 0.002378\n    g: 32.2\n    CL: 0.41\n"
        + COEFFICIENTS.replace("Cnp: -0.0575", "Cnp: -0.0")
        + "    sweep:\n      coefficients.Clb: [-0.0, -0.074]\n"
    )
    assert "Cnp: -0.0" in text
    path = tmp_path / "zeros.yaml"
    path.write_text(text)
    return path


def test_no_report_shows_a_negative_zero(run_cli, tmp_path):
    path = zero_file(tmp_path)
    table = run_cli(path)
    assert table.exit_code in (0, 1) and "Clb" in table.stdout
    assert negative_zeros(table.stdout) == []
    document = run_cli("--format", "json", path)
    data = json.loads(document.stdout)
    assert [p["values"]["coefficients.Clb"] for p in data["files"][0]["conditions"][0]["points"]] == [0.0, -0.074]
    assert negative_zeros(document.stdout) == []
    html = run_cli("--format", "html", "-o", tmp_path / "report.html", path)
    assert html.exit_code in (0, 1), html.stderr
    page = (tmp_path / "report.html").read_text()
    assert "Clb" in page
    # the HTML's inline SVG has path data ("M-0 …") of its own: only the text outside tags is read
    assert negative_zeros(re.sub(r"<[^>]*>", " ", page)) == []
