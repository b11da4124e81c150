"""One presentation of a mode everywhere (issue 26.3, docs/output.md §4.3): the HTML page and the table show the
same time by the same name (τ for a stable real root, t½ for a stable oscillatory mode, t2 for a divergent
root), a period rule's margin in seconds beside its frequency margin, and the spiral's worst-case row its time
to double. The expected values are computed here from the JSON report's eigenvalues."""

from __future__ import annotations

import json
import math
import re
from html.parser import HTMLParser

import pytest
from click.testing import CliRunner

from stabcheck.cli import command
from stabcheck.report.html import _worst_rows as html_worst_rows
from stabcheck.report.numbers import doubling_text, margin_text, shown
from tests.conftest import ROOT

CESSNA = "aircraft/cessna-182-cruise.yaml"
DIVERGENT = "aircraft/failing-spiral-divergence.yaml"
ENVELOPE = "aircraft/navion-envelope.yaml"
LABELS = {
    "phugoid": "phugoid",
    "short_period": "short period",
    "dutch_roll": "Dutch roll",
    "roll_subsidence": "roll subsidence",
    "spiral": "spiral",
}


def _invoke(*args: str):
    try:
        runner = CliRunner(mix_stderr=False)
    except TypeError:  # click >= 8.2 keeps them apart by default
        runner = CliRunner()
    return runner.invoke(command, list(args), catch_exceptions=False, env={"NO_COLOR": "1"})


@pytest.fixture(scope="module")
def output(tmp_path_factory):
    """output(format, path) -> the command's report of ``path`` (run from the repository's root) in ``format``
    ("json", "table", "html"; the HTML page written with -o and read back), run once per module: the tests
    only read the reports, so each is computed once and shared."""
    folder = tmp_path_factory.mktemp("reports")
    reports: dict = {}

    def report(output_format: str, path: str) -> str:
        if (output_format, path) not in reports:
            with pytest.MonkeyPatch.context() as patch:
                patch.chdir(ROOT)
                if output_format == "html":
                    out = folder / f"{len(reports)}.html"
                    assert _invoke("--format", "html", "-o", str(out), path).exit_code in (0, 1)
                    text = out.read_text("utf-8")
                else:
                    text = _invoke("--format", output_format, path).stdout
            reports[output_format, path] = text
        return reports[output_format, path]

    return report


class Rows(HTMLParser):
    """The cells of every row of the tables of one class."""

    def __init__(self, table_class: str):
        super().__init__()
        self.table_class, self.inside, self.rows, self.cell = table_class, False, [], None

    def handle_starttag(self, tag, attrs):
        if tag == "table":
            self.inside = dict(attrs).get("class") == self.table_class
        elif self.inside and tag == "tr":
            self.rows.append([])
        elif self.inside and tag == "td":
            self.cell = ""

    def handle_endtag(self, tag):
        if tag == "table":
            self.inside = False
        elif tag == "td" and self.cell is not None:
            self.rows[-1].append(self.cell)
            self.cell = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data


def html_rows(page: str, table_class: str) -> list[list[str]]:
    parser = Rows(table_class)
    parser.feed(page)
    return [row for row in parser.rows if row]


def expected_time(eigenvalues) -> str:
    """τ = -1/σ for a stable real root, t½ = ln 2/|σ| for a stable pair, t2 = ln 2/σ for a divergent root."""
    sigma = max(re_ for re_, _ in eigenvalues)
    if sigma > 0:
        return f"t2 {shown(math.log(2) / sigma, '.3g')}"
    if all(im == 0 for _, im in eigenvalues):
        return f"τ {shown(-1 / sigma, '.3g')}"
    return f"t½ {shown(math.log(2) / -sigma, '.3g')}"


@pytest.mark.parametrize("path", [CESSNA, DIVERGENT])
def test_the_html_page_and_the_table_show_each_modes_time_by_the_same_name(path, output):
    document = json.loads(output("json", path))
    modes = document["files"][0]["conditions"][0]["modes"]
    html = {(row[0], row[1]): row[-1] for row in html_rows(output("html", path), "modes")}
    table = output("table", path)
    for name, label in LABELS.items():
        eigenvalues = modes[name]["exact"]["eigenvalues"]
        want = expected_time(eigenvalues)
        assert html[(label, "exact")] == want, name
        (row,) = [line for line in table.splitlines() if line.startswith(label) and " exact " in line]
        assert row.endswith(want), (name, row)


def test_the_cessnas_roll_mode_reads_tau_in_both(output):
    document = json.loads(output("json", CESSNA))
    (root,) = document["files"][0]["conditions"][0]["modes"]["roll_subsidence"]["exact"]["eigenvalues"]
    tau = shown(-1 / root[0], ".3g")
    (row,) = [r for r in html_rows(output("html", CESSNA), "modes") if r[:2] == ["roll subsidence", "exact"]]
    assert row[-1] == f"τ {tau}" == "τ 0.0768"
    assert shown(math.log(2) / -root[0], ".3g") not in " ".join(row)  # not its time to half (0.0533)


def test_a_period_rules_margin_is_in_seconds_beside_the_frequency(output):
    document = json.loads(output("json", ENVELOPE))
    condition = document["files"][0]["conditions"][0]
    limit = {c["rule"]: c["limit"] for c in condition["checks"]}["short-period-period"]
    worst = min(
        condition["points"],
        key=lambda p: {c["rule"]: c["margin"] for c in p["checks"]}["short-period-period"],
    )
    (_, im), _ = worst["modes"]["short_period"]["eigenvalues"]
    seconds = shown(2 * math.pi / abs(im) - limit, ".3g")  # the period there, less the limit
    line = next(line for line in output("table", ENVELOPE).splitlines() if line.startswith("worst short-period-period"))
    assert f"margin {seconds} s (" in line and "rad/s)" in line
    cells = {row[1]: row[2] for row in html_rows(output("html", ENVELOPE), "worst-cases")}
    assert re.fullmatch(rf"{re.escape(seconds)} s \([\d.]+ rad/s\)", cells["short-period-period"])


def test_the_spirals_worst_case_row_gives_its_time_to_double(output):
    document = json.loads(output("json", ENVELOPE))
    condition = document["files"][0]["conditions"][0]
    worst = min(
        condition["points"],
        key=lambda p: {c["rule"]: c["margin"] for c in p["checks"]}["spiral-time-to-double"],
    )
    ((sigma, _),) = worst["modes"]["spiral"]["eigenvalues"]
    assert sigma < 0  # the shipped envelope's spiral is stable everywhere: it has no time to double
    want = f"spiral stable: no time to double (τ {shown(-1 / sigma, '.3g')} s)"
    line = next(line for line in output("table", ENVELOPE).splitlines() if line.startswith("worst spiral"))
    assert line.endswith(want)
    cells = {row[1]: row[2] for row in html_rows(output("html", ENVELOPE), "worst-cases")}
    assert cells["spiral-time-to-double"].endswith(want)
    sigma = 0.0448  # a divergent spiral: t2 = ln 2/σ
    assert doubling_text(math.log(2) / sigma, None, None) == f"t2 {shown(math.log(2) / sigma, '.3g')} s"


def test_the_margin_text():
    assert margin_text(2.44, "rad/s", 2.42, 1.25, "s") == "1.17 s (2.44 rad/s)"
    assert margin_text(-0.3, "rad/s", 1.0, 1.25, "s") == "-0.25 s (-0.3 rad/s)"  # a failing period rule
    assert margin_text(4.67, "1/s", -4.67, 0.0, "1/s") == "4.67 1/s"
    assert margin_text(0.102, "-", -0.102, 0.0, "-") == "0.102"
    assert margin_text(0.0434, "1/s", None, 20.0, "s") == "0.0434 1/s"  # a stable spiral: no time to double
    assert margin_text(None, "1/s") == "no margin (not judged)"


def test_the_undamped_dutch_roll_approximation_reads_the_same_in_both(output):
    (row,) = [r for r in html_rows(output("html", CESSNA), "modes") if r[:2] == ["Dutch roll", "notes"]]
    assert row[4] == "—¹"  # ζ: the notes' eq. 11 has no damping term, as the table says, not a ζ of 0
    (line,) = [line for line in output("table", CESSNA).splitlines() if "—¹" in line]
    assert line.split()[:2] == ["notes", "0±3.05j"] and row[2] == "0±3.05j"
    assert "has no damping term; ζ is not estimated" in output("html", CESSNA)


def test_an_uncertainty_searchs_period_margin_is_in_seconds_too(tmp_path, monkeypatch):
    """The worst case of a period rule over the uncertainty box: its margin in seconds beside the frequency, the
    period there being the one of the same condition written out as a file and loaded."""
    monkeypatch.chdir(ROOT)
    text = (ROOT / "aircraft/navion-uncertain.yaml").read_text().replace("samples: 10000", "samples: 200")
    path = tmp_path / "uncertain.yaml"
    path.write_text(text)
    document = json.loads(_invoke("--worst-case", "--format", "json", str(path)).stdout)
    worst = document["files"][0]["conditions"][0]["points"][0]["worst"]["dutch-roll-period"]
    assert worst["unit"] == "s" and worst["margin_unit"] == "rad/s" and worst["limit"] == 1.25
    fixed = text.split("    uncertainty:")[0]
    for key, value in worst["values"].items():  # the worst case's values written into the file
        name = key.split(".")[1]
        fixed, count = re.subn(rf"(\b{name}: )[-\d.e]+", rf"\g<1>{value!r}", fixed)
        assert count == 1, name
    (tmp_path / "worst.yaml").write_text(fixed)
    loaded = json.loads(_invoke("--format", "json", str(tmp_path / "worst.yaml")).stdout)
    (_, im), _ = loaded["files"][0]["conditions"][0]["modes"]["dutch_roll"]["exact"]["eigenvalues"]
    assert worst["value"] == pytest.approx(2 * math.pi / abs(im), rel=1e-9)
    seconds = shown(worst["value"] - worst["limit"], ".3g")
    table = _invoke("--worst-case", str(path)).stdout
    (line,) = [line for line in table.splitlines() if line.startswith("dutch-roll-period ")]
    assert f"margin {seconds} s ({shown(worst['margin'], '.3g')} rad/s) by search" in line
    rows, _ = html_worst_rows(document["files"][0]["conditions"][0])  # the HTML page's worst-case rows
    (row,) = [row for row in rows if row[1] == "dutch-roll-period"]
    assert row[2] == f"{seconds} s ({shown(worst['margin'], '.3g')} rad/s)"
