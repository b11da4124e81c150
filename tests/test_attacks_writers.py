"""Attacks on what stabcheck writes (issue 22, items 5, 6, 7, 11, 12): each test builds the attack.

Pictures, maps and exports go through the one writer of every report (io.safe_files.write_atomic):
never onto a FIFO, a link, an input file; whole or not at all, also under SIGTERM and a file-size
limit. Exported Python is data; CSV and JUnit parse back cell by cell; HTML figures never collide.
"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from tests.conftest import ROOT, within

NAVION = ROOT / "aircraft" / "navion.yaml"
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "PYTHONDONTWRITEBYTECODE": "1"}


def leftovers(folder) -> list[str]:
    """Temporary files of the writer left in ``folder``."""
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


# ---- item 6: pictures, maps and .mat files are written like reports ----

WRITERS = [
    ("plot", "out.png"),
    ("plot", "out.svg"),
    ("map", "out.svg"),
    ("map --format json", "out.json"),
    ("export", "out.mat"),
    ("export --format python", "out.py"),
]
# The picture as SVG goes through the same writer as the PNG, after seconds of drawing: its cases are slow.
SLOW_WRITERS = {("plot", "out.svg")}


def writer_cases(extra=None) -> list:
    """WRITERS as parameters (each with ``extra``'s item when given), those of SLOW_WRITERS marked slow."""
    cases = [(*w, e) for w, e in zip(WRITERS, extra, strict=True)] if extra is not None else WRITERS
    return [pytest.param(*c, marks=pytest.mark.slow) if c[:2] in SLOW_WRITERS else c for c in cases]


def command(kind: str, target) -> list[str]:
    steps = ["--steps", "20"] if kind.startswith("map") else []  # a coarse map: these tests are about the writing
    return [*kind.split(), str(NAVION), *steps, "-o", str(target)]


@pytest.mark.parametrize(("kind", "name"), writer_cases())
def test_a_fifo_target_is_refused_at_once(tmp_path, run_cli, kind, name):
    """In-process under a time limit (conftest.within): a write that blocked on the FIFO fails the test
    instead of hanging the suite."""
    fifo = tmp_path / name
    os.mkfifo(fifo)
    with within(60):
        result = run_cli(*command(kind, fifo))
    assert result.exit_code == 2, result.stderr
    assert result.stderr.startswith(f"stabcheck: cannot write {fifo}: a named pipe (FIFO); not replaced")
    assert "Traceback" not in result.stderr and leftovers(tmp_path) == []


@pytest.mark.parametrize(("kind", "name"), writer_cases())
def test_a_symbolic_link_target_leaves_the_file_it_points_to_untouched(tmp_path, run_cli, kind, name):
    victim = tmp_path / "victim.txt"
    victim.write_text("precious\n")
    link = tmp_path / name
    link.symlink_to(victim)
    result = run_cli(*command(kind, link))
    assert result.exit_code == 2, result.stderr
    assert f"cannot write {link}: a symbolic link; not replaced" in result.stderr
    assert victim.read_text() == "precious\n" and link.is_symlink() and leftovers(tmp_path) == []


@pytest.mark.parametrize("kind", ["plot", "map", "export"])
def test_an_input_file_is_never_the_target_even_by_a_hard_link(tmp_path, run_cli, kind):
    source = tmp_path / "navion.yaml"
    source.write_text(NAVION.read_text())
    suffix = ".mat" if kind == "export" else ".svg"
    hard = tmp_path / f"same{suffix}"
    os.link(source, hard)
    result = run_cli(kind, source, "-o", hard)
    assert result.exit_code == 2, result.stderr
    assert str(hard) in result.stderr and "Traceback" not in result.stderr
    assert source.read_text() == NAVION.read_text() and os.path.samefile(source, hard)


@pytest.mark.parametrize(("kind", "name", "folder"), writer_cases(["file.txt", "missing"] * 3))
def test_a_folder_that_cannot_hold_the_file_is_exit_2_with_the_path(tmp_path, run_cli, kind, name, folder):
    """As root chmod stops nothing: the folder is a regular file (ENOTDIR), or missing."""
    (tmp_path / "file.txt").write_text("x\n")
    for target in [tmp_path / folder / name]:
        result = run_cli(*command(kind, target))
        assert result.exit_code == 2, result.stderr
        assert result.stderr.startswith(f"stabcheck: cannot write {target}: "), result.stderr
        assert "Traceback" not in result.stderr and "internal error" not in result.stderr


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into a read-only folder; the ENOTDIR case covers root")
@pytest.mark.parametrize(("kind", "name"), writer_cases())
def test_a_read_only_folder_is_exit_2_with_the_path(tmp_path, run_cli, kind, name):
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o555)
    try:
        result = run_cli(*command(kind, folder / name))
    finally:
        folder.chmod(0o755)
    assert result.exit_code == 2 and f"cannot write {folder / name}: Permission denied" in result.stderr


def test_a_picture_over_the_file_size_limit_fails_and_the_old_picture_stays(tmp_path):
    """RLIMIT_FSIZE below the picture's size: without SIGXFSZ ignored the kernel kills the process (and a
    direct write leaves half a file); the writer fails with exit 2, the old file and no temporary file stay."""
    out = tmp_path / "poles.png"
    out.write_bytes(b"old picture")
    script = (
        "import resource, sys\n"
        "import matplotlib.font_manager\n"  # the font cache written before the limit
        "from stabcheck.cli import main\n"
        "resource.setrlimit(resource.RLIMIT_FSIZE, (4096, resource.RLIM_INFINITY))\n"
        "sys.argv = ['stabcheck', 'plot', sys.argv[1], '-o', sys.argv[2]]\n"
        "main()\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", script, str(NAVION), str(out)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
        env=ENV,
    )
    assert result.returncode == 2, (result.returncode, result.stderr)
    assert result.stderr.startswith(f"stabcheck: cannot write {out}: File too large"), result.stderr
    assert out.read_bytes() == b"old picture" and leftovers(tmp_path) == []


def test_sigterm_during_a_write_removes_the_temporary_file_and_keeps_the_old_one(tmp_path):
    """The signal arrives while the report is half written (the sink sends it to its own process)."""
    out = tmp_path / "report.json"
    out.write_text("old report\n")
    script = (
        "import os, signal, sys, time\n"
        "from stabcheck.io.safe_files import write_atomic\n"
        "def pieces(sink):\n"
        "    sink('half of a report')\n"
        "    os.kill(os.getpid(), signal.SIGTERM)\n"
        "    time.sleep(30)\n"
        "    sink(' and the rest')\n"
        "write_atomic(sys.argv[1], pieces)\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", script, str(out)], capture_output=True, text=True, timeout=60, check=False, env=ENV
    )
    assert result.returncode == 143, result.stderr
    assert out.read_text() == "old report\n" and leftovers(tmp_path) == []


def test_sigterm_to_a_running_plot_leaves_no_temporary_file(tmp_path):
    """End to end: SIGTERM at several moments of `stabcheck plot`; whatever the moment, no temporary file."""
    import signal
    import time

    for delay in (0.5, 1.5, 3.0):
        out = tmp_path / "cloud.png"
        process = subprocess.Popen(
            [sys.executable, "-m", "stabcheck", "plot", str(ROOT / "aircraft" / "navion-uncertain.yaml"), "-o", out],
            env=ENV,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        time.sleep(delay)
        process.send_signal(signal.SIGTERM)
        process.wait(timeout=60)
        assert leftovers(tmp_path) == []


# ---- item 5: exported Python is data, not code ----

PAYLOAD_NAMES = {
    # each would create PWNED-<n> in the working folder if the export let it run as code
    "aircraft": 'Navion """; open("PWNED-1", "w").close(); """ # x\n\'\'\'; open("PWNED-2", "w").close() \\',
    "first": 'M0.8 """; open("PWNED-3","w").close() #\r\n= , \\',
    "second": 'x\'); open("PWNED-4", "w").close(); (\'::a.b',
}


def hostile_navion(tmp_path, names=PAYLOAD_NAMES):
    """navion.yaml with two conditions and names that break out of a docstring, a comment or a string."""
    import json

    head, condition = NAVION.read_text().split("conditions:\n")
    head = head.replace("aircraft: North American Navion", "aircraft: " + json.dumps(names["aircraft"]))
    conditions = [condition.replace("name: sea level 176 ft/s", "name: " + json.dumps(names[key])) for key in names]
    path = tmp_path / "hostile.yaml"
    path.write_text(head + "conditions:\n" + "".join(conditions[1:]))
    return path


STUB_CONTROL = """\
class StateSpace:
    def __init__(self, A, B, C, D, states, outputs, inputs, name):
        self.A, self.states, self.outputs, self.inputs, self.name = A, states, outputs, inputs, name


def ss(A, B, C, D, **keywords):
    return StateSpace(A, B, C, D, **keywords)
"""


def test_exported_python_runs_no_name_as_code(tmp_path, run_cli):
    """The exported module runs (against a stand-in control module) and creates no file; every name comes
    back from its literals exactly as the aircraft file spells it."""
    import json

    from stabcheck.api import load

    path = hostile_navion(tmp_path)
    aircraft = load(path)
    work = tmp_path / "run"
    work.mkdir()
    (work / "control.py").write_text(STUB_CONTROL)
    result = run_cli("export", "--format", "python", "-o", work / "hostile_ss.py", path)
    assert result.exit_code == 0, result.stderr
    source = (work / "hostile_ss.py").read_text()
    compile(source, "hostile_ss.py", "exec")
    probe = (
        "import json, hostile_ss as m\n"
        "print(json.dumps([m.AIRCRAFT, m.conditions, [[*k, s.name] for k, s in m.systems.items()], m.__doc__]))\n"
    )
    ran = subprocess.run(
        [sys.executable, "-c", probe], cwd=work, capture_output=True, text=True, timeout=60, check=False, env=ENV
    )
    assert ran.returncode == 0, ran.stderr
    assert sorted(p.name for p in work.iterdir() if p.name.startswith("PWNED")) == []
    name, conditions, systems, doc = json.loads(ran.stdout)
    assert name == aircraft.name == PAYLOAD_NAMES["aircraft"]
    assert conditions == [c.name for c in aircraft.conditions] == [PAYLOAD_NAMES["first"], PAYLOAD_NAMES["second"]]
    expected = [
        [c.name, motion, f"condition_{n}_{motion}"]
        for n, c in enumerate(aircraft.conditions, 1)
        for motion in ("longitudinal", "lateral")
    ]
    assert systems == expected
    assert all(value.isidentifier() for *_, value in systems)  # python-control 0.10 refuses a "."
    assert "PWNED" not in doc


def test_no_name_reaches_a_comment_or_the_docstring(tmp_path, run_cli):
    """Every line holding a name is an assignment of literals: tokenize finds the names only in STRING tokens."""
    import io
    import tokenize

    source = run_cli("export", "--format", "python", hostile_navion(tmp_path)).stdout
    for token in tokenize.generate_tokens(io.StringIO(source).readline):
        if token.type in (tokenize.COMMENT, tokenize.NAME):
            assert "PWNED" not in token.string and token.string != "open", token


SHIPPED = sorted((ROOT / "aircraft").rglob("*.yaml"))


@pytest.mark.skipif(
    __import__("importlib").util.find_spec("control") is None,
    reason="python-control is not installed (pip install control; stabcheck does not depend on it)",
)
@pytest.mark.parametrize(
    "path",
    # x15-mach2 ("Mach 2.0") in the default run; every other shipped file in the slow tier
    [pytest.param(p, marks=() if p.name == "x15-mach2.yaml" else pytest.mark.slow) for p in SHIPPED],
    ids=lambda p: p.name,
)
def test_exported_script_runs_under_python_control_with_the_checks_roots(tmp_path, run_cli, path):
    """Each shipped file's export run as a script by the real python-control (four have a "." in a condition
    name, which control 0.10 refuses in a system name): its poles are numpy's eigenvalues of the exported A
    and the roots the check reports."""
    import json

    import numpy as np

    from tests.test_export import assert_same, reported_roots

    script = tmp_path / "exported_ss.py"
    assert run_cli("export", "--format", "python", "-o", script, path).exit_code == 0
    probe = (
        "import json, runpy, control\n"
        f"m = runpy.run_path({str(script)!r})\n"
        "print(json.dumps([[k[1], [[z.real, z.imag] for z in control.poles(s)]] for k, s in m['systems'].items()]))\n"
    )
    ran = subprocess.run(
        [sys.executable, "-c", probe], cwd=tmp_path, capture_output=True, text=True, timeout=120, check=False, env=ENV
    )
    assert ran.returncode == 0, ran.stderr
    poles = [(motion, [complex(*z) for z in zs]) for motion, zs in json.loads(ran.stdout)]
    exported = json.loads(run_cli("export", path).stdout)["conditions"]
    matrices = [(m, np.array(c[m]["A"])) for c in exported for m in ("longitudinal", "lateral") if m in c]
    assert [m for m, _ in poles] == [m for m, _ in matrices] and poles
    for (_, found), (_, A) in zip(poles, matrices, strict=True):
        assert_same(found, np.linalg.eigvals(A))
    reported = [
        (m, roots[m]) for roots in reported_roots(run_cli, path) for m in ("longitudinal", "lateral") if m in roots
    ]
    for (_, found), (_, expected) in zip(poles, reported, strict=True):
        assert_same(found, expected, tolerance=1e-8)


# ---- item 7: CSV and JUnit stay well-formed whatever a name contains ----

FORMULA_NAMES = {
    "aircraft": '=HYPERLINK("http://x","y")\rpassed=false,"',
    "first": "@SUM(A1)\nfile,aircraft\r",
    "second": '-2+3, "quoted"\r\n\ttab',
}


def test_csv_parses_back_cell_by_cell_and_no_cell_is_a_formula(tmp_path, run_cli):
    import csv
    import io

    from stabcheck.api import load

    path = hostile_navion(tmp_path, FORMULA_NAMES)
    bad = tmp_path / "bad.yaml"
    bad.write_text("stabcheck: 1\naircraft: =1+1\n")
    result = run_cli("--format", "csv", path, bad)
    assert result.exit_code == 2, result.stderr
    # stdout_bytes: click's Result.stdout turns every CRLF into LF
    rows = list(csv.reader(io.StringIO(result.stdout_bytes.decode("utf-8"), newline="")))
    header, body = rows[0], rows[1:]
    assert all(len(row) == len(header) for row in body)
    records = [dict(zip(header, row, strict=True)) for row in body]
    assert [r["file"] for r in records] == [str(path), str(path), str(bad)]  # the bad file has its own row
    aircraft = load(path)
    for record, condition in zip(records, aircraft.conditions, strict=False):
        assert record["aircraft"] == "'" + aircraft.name and record["condition"] == "'" + condition.name
        assert record["passed"] in ("true", "false")
    assert records[2]["passed"] == "false" and str(bad) in records[2]["problem"]
    for record in records:
        for key, cell in record.items():
            if cell[:1] in ("=", "+", "-", "@", "\t", "\r"):
                float(cell)  # only a number may begin so
            assert key in header


@pytest.mark.parametrize(
    ("text", "cell"),
    [
        ("=1+1", "'=1+1"),
        ("+1", "+1"),
        ("-0.5", "-0.5"),
        ("-1e-3", "-1e-3"),
        ("-inf", "-inf"),
        ("-1+1", "'-1+1"),
        ("@x", "'@x"),
        ("\t1", "'\t1"),
        ("\r1", "'\r1"),
        ("a=1", "a=1"),
        ("", ""),
    ],
)
def test_spreadsheet_cell_neutralises_formulas_not_numbers(text, cell):
    from stabcheck.text_safety import spreadsheet_cell

    assert spreadsheet_cell(text) == cell


def test_a_lone_cr_in_a_name_is_quoted_in_csv(tmp_path, run_cli):
    import csv
    import io

    path = hostile_navion(tmp_path, {"aircraft": "a\rb", "first": "c\rd", "second": "e,f"})
    text = run_cli("--format", "csv", path).stdout_bytes.decode("utf-8")
    rows = list(csv.reader(io.StringIO(text, newline="")))
    assert [row[1:3] for row in rows[1:]] == [["a\rb", "c\rd"], ["a\rb", "e,f"]]


def test_junit_grid_point_cases_escape_names(tmp_path, run_cli):
    """A swept condition whose name holds a control character XML forbids and a newline: the document parses
    and every attribute is one line."""
    import xml.etree.ElementTree as ET

    source = (ROOT / "aircraft" / "navion-envelope.yaml").read_text()
    assert "name: envelope" in source
    path = tmp_path / "swept.yaml"
    path.write_text(source.replace("name: envelope", 'name: "env\\x01\\x1b[31m\\nFORGED"', 1))
    result = run_cli("--format", "junit", path)
    assert result.exit_code in (0, 1), result.stderr
    root = ET.fromstring(result.stdout.encode("utf-8"))
    cases = root.findall(".//testcase")
    assert len(cases) > 8  # the grid points' cases are there
    for element in root.iter():
        for value in element.attrib.values():
            assert "\n" not in value and "\x1b" not in value and "\x01" not in value
    assert any("\\n" in case.get("classname", "") for case in cases)


def test_envelope_table_and_diff_table_escape_names(tmp_path, run_cli):
    """A name holding a newline and an ANSI escape never starts a line of its own in the envelope table or the
    diff table (a forged "every check passed" or CI command)."""
    source = (ROOT / "aircraft" / "navion-envelope.yaml").read_text()
    path = tmp_path / "swept.yaml"
    path.write_text(source.replace("name: envelope", 'name: "env\\n::stop-commands::x\\x1b[2J"', 1))
    table = run_cli(path)
    assert table.exit_code in (0, 1), table.stderr
    other = hostile_navion(tmp_path, {"aircraft": "n", "first": "a\n::error::forged", "second": "b\x1b[2J"})
    changed = tmp_path / "changed.yaml"
    changed.write_text(other.read_text().replace("V: 176.0", "V: 150.0"))
    diff = run_cli("diff", other, changed)
    assert diff.exit_code in (0, 1), diff.stderr
    for text in (table.stdout, diff.stdout):
        assert "\x1b" not in text
        assert not any(line.startswith("::") for line in text.splitlines())


# ---- item 12: HTML figures keyed by position, never by name ----


def test_html_gives_each_condition_its_own_figure_whatever_the_names(tmp_path, run_cli):
    """Two conditions of one name (different speeds, so different pole maps) and one named like another's
    envelope key: each section inlines its own pole map, and the report does not crash."""
    pytest.importorskip("matplotlib")
    import re

    head, condition = NAVION.read_text().split("conditions:\n")
    speeds = ("176.0", "150.0", "120.0")
    names = ("same", "same", "same::envelope")
    blocks = [
        condition.replace("name: sea level 176 ft/s", f"name: {n!r}").replace("V: 176.0", f"V: {v}")
        for n, v in zip(names, speeds, strict=True)
    ]
    path = tmp_path / "twins.yaml"
    path.write_text(head + "conditions:\n" + "".join(blocks))
    out = tmp_path / "report.html"
    result = run_cli("--format", "html", "-o", out, path)
    assert result.exit_code in (0, 1), result.stderr
    page = out.read_text()
    sections = page.split('<section class="condition">')[1:]
    assert len(sections) == 3
    figures = [re.findall(r"<figure>(.*?)</figure>", s, re.S) for s in sections]
    assert all(len(f) == 1 for f in figures)
    assert len({f[0] for f in figures}) == 3  # three different pole maps
    for section, v in zip(sections, ("176", "150", "120"), strict=True):
        assert f"V {v}" in section


# ---- item 11: AVL files as they come ----

AVL = ROOT / "aircraft" / "avl"


def avl_copy(tmp_path, mass_text=None, st_text=None):
    """The shipped AVL example copied into tmp_path, with the .mass or .st text replaced."""
    for name in ("navion-avl.yaml", "navion.mass", "navion.st"):
        (tmp_path / name).write_text((AVL / name).read_text())
    if mass_text is not None:
        (tmp_path / "navion.mass").write_text(mass_text)
    if st_text is not None:
        (tmp_path / "navion.st").write_text(st_text)
    return tmp_path / "navion-avl.yaml"


def test_a_mass_file_without_unit_lines_is_read_with_avls_defaults_and_a_warning(tmp_path):
    """No Lunit, Munit, Tunit: AVL's 1.0 of each, read as 1 m, 1 kg, 1 s; the SI totals are the file's
    numbers, and a warning names each assumption."""
    from stabcheck.io.avl import read_mass

    mass = read_mass("g = 9.81\n1000 0.5 0 0 100 200 300\n200 -2.0 0 0\n", "plain.mass")
    cg = (1000 * 0.5 + 200 * -2.0) / 1200
    assert mass.mass == 1200 and mass.cg[0] == pytest.approx(cg)
    assert mass.Iyy == pytest.approx(200 + 1000 * (0.5 - cg) ** 2 + 200 * (-2.0 - cg) ** 2)
    assert mass.g == pytest.approx(9.81) and mass.length_unit == 1.0 and mass.mass_unit == 1.0
    assert len(mass.warnings) == 3
    for key, meaning in (("Lunit", "1 m"), ("Munit", "1 kg"), ("Tunit", "1 s")):
        assert any(f"no {key} line" in w and f"default {key} = 1.0, taken as {meaning}" in w for w in mass.warnings)
    assert read_mass("Lunit = 1 m\nMunit = 1 kg\nTunit = 1 s\n1 0 0 0\n", "x.mass").warnings == ()


def test_a_condition_shows_the_mass_files_unit_assumption(tmp_path, run_cli):
    text = (AVL / "navion.mass").read_text()
    for line in ("Lunit = 1.0 ft\n", "Munit = 1.0 slug\n"):
        assert line in text
        text = text.replace(line, "")
    import json

    result = run_cli("--format", "json", avl_copy(tmp_path, mass_text=text))
    assert result.exit_code in (0, 1), result.stderr
    warnings = json.dumps(json.loads(result.stdout)["files"][0]["conditions"][0]["warnings"])
    assert "no Lunit line" in warnings and "no Munit line" in warnings and "Tunit" not in warnings


def test_notes_after_avls_output_are_not_read_and_a_warning_says_so(tmp_path, run_cli):
    """The user's notes after the spiral line (AVL's last line) hold name = value pairs that would be read as a
    second run case (Alpha twice) or as derivatives; they are not read, and the check equals the shipped one."""
    import json

    st = (AVL / "navion.st").read_text()
    notes = "\n\nMy notes, 2026-12-21:\n  Alpha =  9.0   (try this next)\n  Cnb = 0.5 if the fin is enlarged\n"
    path = avl_copy(tmp_path, st_text=st + notes)
    from stabcheck.io.avl import read_st

    read = read_st(st + notes, "navion.st")
    assert read.values == read_st(st, "navion.st").values
    assert len(read.warnings) == 1 and "is not read" in read.warnings[0]
    line = len(st.splitlines()) + 3  # the first non-blank line of the notes
    assert read.warnings[0].startswith(f"navion.st:{line}: ")
    noted = run_cli("--format", "json", path)
    shipped = run_cli("--format", "json", AVL / "navion-avl.yaml")
    assert noted.exit_code == shipped.exit_code == 0, noted.stderr
    a, b = json.loads(noted.stdout)["files"][0], json.loads(shipped.stdout)["files"][0]
    assert a["conditions"][0]["modes"] == b["conditions"][0]["modes"]
    assert any("is not read" in w for w in json.dumps(a["conditions"][0]["warnings"]).split("\\n"))


def test_the_avl_readers_stay_within_the_complexity_limit():
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "ruff",
            "check",
            "--select",
            "C901",
            "--config",
            "lint.mccabe.max-complexity=15",
            str(ROOT / "src" / "stabcheck" / "io" / "avl"),
        ],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    if "No module named ruff" in result.stderr:
        pytest.skip("ruff is not installed")
    assert result.returncode == 0, result.stdout
