"""Every bad input of SPEC section 2 gets one clear line per problem and exit 2 (SPEC 4.1).

Each row edits the 747 reference file (tests/data/reference/etkin-747-cruise.yaml,
whose line numbers the fragments name: 6 stabcheck, 9 units, 11-13 S c b, 15-19
W A B C E, 21 the condition, 22 V, 23 rho, 26 derivatives, 27 Xu, 28 Xw) or gives
a whole file, runs the command on it and asserts the exit code, a fragment of
stderr with FILE:LINE:COL, that every stderr line names the file, and that no
traceback is shown.
"""

from __future__ import annotations

import os

import pytest

from tests.conftest import REFERENCE, ROOT, within

BASE = (REFERENCE / "etkin-747-cruise.yaml").read_text()
NAVION = (REFERENCE / "navion-nelson.yaml").read_text()
ALIAS_BOMB = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{n}: &{n} [{', '.join([f'*{p}'] * 9)}]\n" for p, n in zip("abcdefg", "bcdefgh", strict=False)
)


def edit(*pairs, base=BASE) -> str:
    """The base text with each (old, new) replaced once; the old text must be there."""
    for old, new in pairs:
        assert old in base, old
        base = base.replace(old, new, 1)
    return base


CASES = [
    # unknown keys, with a suggestion
    (
        "unknown key",
        edit(("Xu: -1982.0", "Xuu: -1982.0")),
        "{f}:27:7: conditions[0].derivatives.Xuu: unknown key (did you mean Xu?)",
    ),
    ("unknown top key", edit(("units: SI", "unit: SI")), "{f}:9:1: unit: unknown key (did you mean units?)"),
    (
        "unknown choice",
        edit(("units: SI", "units: si")),
        "{f}:9:1: units: expected one of SI, imperial, found 'si' (did you mean SI?)",
    ),
    (
        "duplicate key",
        edit(("Xw: 4025.0", "Xw: 4025.0\n      Xw: 1.0")),
        "{f}:29:7: duplicate key 'Xw' (first on line 28)",
    ),
    # wrong types
    (
        "bool for a number",
        edit(("V: 235.9", "V: true")),
        "{f}:22:5: conditions[0].V: expected a number, found true (a boolean)",
    ),
    (
        "number with unit",
        edit(("V: 235.9", "V: 235.9 m/s")),
        "{f}:22:5: conditions[0].V: expected a number, found '235.9 m/s' (write plain numbers",
    ),
    ("quoted number", edit(("V: 235.9", 'V: "235.9"')), "{f}:22:5: conditions[0].V: expected a number, found '235.9'"),
    (
        "text for a name",
        edit(("aircraft: Boeing 747-100", "aircraft: 747")),
        "{f}:7:1: aircraft: expected text, found 747",
    ),
    (
        "list for a block",
        edit(("    derivatives:\n", "    derivatives: [1]\n    old:\n")),
        "{f}:26:5: conditions[0].derivatives: expected a mapping, found a list",
    ),
    (
        "condition not a mapping",
        edit(("  - name: cruise M0.8 40000 ft\n", "  - cruise\n  - name: x\n")),
        "{f}:21:5: conditions[0]: expected a mapping, found 'cruise'",
    ),
    (
        "conditions a mapping",
        edit(("  - name: cruise", "    name: cruise")),
        "{f}:20:1: conditions: expected a list of one or more flight conditions, found a mapping",
    ),
    (
        "conditions empty",
        BASE.split("conditions:")[0] + "conditions: []\n",
        "{f}:20:1: conditions: expected a list of one or more flight conditions, found an empty list",
    ),
    (
        "mapping key not a word",
        edit(("Xu: -1982.0", "? [Xu]\n      : -1982.0")),
        "{f}:27:9: a mapping key must be a plain word",
    ),
    # non-finite and overflowing numbers
    (
        "nan",
        edit(("Xu: -1982.0", "Xu: .nan")),
        "{f}:27:7: conditions[0].derivatives.Xu: expected a finite number, found nan",
    ),
    (
        "infinity",
        edit(("Xu: -1982.0", "Xu: -.inf")),
        "{f}:27:7: conditions[0].derivatives.Xu: expected a finite number",
    ),
    (
        "float overflow",
        edit(("Xu: -1982.0", "Xu: 1e400")),
        "{f}:27:7: conditions[0].derivatives.Xu: expected a finite number, found a number that overflows",
    ),
    (
        "huge integer",
        edit(("Xu: -1982.0", "Xu: " + "9" * 350)),
        "{f}:27:7: conditions[0].derivatives.Xu: expected a finite number, found an integer too large",
    ),
    (
        "giant integer",
        edit(("Xu: -1982.0", "Xu: " + "9" * 5000)),
        "{f}:27:7: conditions[0].derivatives.Xu: expected a finite number",
    ),
    (
        "area that underflows",
        edit(("S: 511.0", "S: 1e-320")),
        "{f}:11:3: reference.S: 9.99989e-321 makes rho V S underflow to zero",
    ),
    # non-positive values
    ("weight zero", edit(("W: 2.83176e6", "W: 0")), "{f}:15:3: mass.W: expected a positive number, found 0"),
    (
        "mass negative",
        edit(("W: 2.83176e6", "m: -288660")),
        "{f}:15:3: mass.m: expected a positive number, found -288660",
    ),
    (
        "A negative",
        edit(("A: 2.47e7", "A: -2.47e7")),
        "{f}:16:3: mass.A: expected a positive number, found -24700000.0",
    ),
    ("B zero", edit(("B: 4.49e7", "B: 0")), "{f}:17:3: mass.B: expected a positive number, found 0"),
    ("C negative", edit(("C: 6.73e7", "C: -1")), "{f}:18:3: mass.C: expected a positive number, found -1"),
    ("S zero", edit(("S: 511.0", "S: 0.0")), "{f}:11:3: reference.S: expected a positive number, found 0.0"),
    ("c negative", edit(("c: 8.324", "c: -8.324")), "{f}:12:3: reference.c: expected a positive number, found -8.324"),
    ("b zero", edit(("b: 59.64", "b: 0")), "{f}:13:3: reference.b: expected a positive number, found 0"),
    ("V zero", edit(("V: 235.9", "V: 0")), "{f}:22:5: conditions[0].V: expected a positive number, found 0"),
    (
        "rho negative",
        edit(("rho: 0.3045", "rho: -0.3045")),
        "{f}:23:5: conditions[0].rho: expected a positive number, found -0.3045",
    ),
    (
        "gamma0 out of range",
        edit(("g: 9.81", "g: 9.81\n    gamma0: 95")),
        "{f}:25:5: conditions[0].gamma0: expected a number from -89 to 89, found 95",
    ),
    # physics and exactly-one-of rules
    (
        "AC - E^2 <= 0",
        edit(("E: -2.12e6", "E: -5e7")),
        "{f}:21:5: conditions[0]: inertias are not physical: A C - E^2 = ",
    ),
    (
        "rho and altitude",
        edit(("rho: 0.3045", "rho: 0.3045\n    altitude: 12192")),
        "{f}:21:5: conditions[0]: expected exactly one of rho (density) and altitude (ISA), found both",
    ),
    (
        "neither rho nor altitude",
        edit(("    rho: 0.3045\n", "")),
        "{f}:21:5: conditions[0]: expected exactly one of rho (density) and altitude (ISA), found neither",
    ),
    (
        "m and W",
        edit(("W: 2.83176e6", "W: 2.83176e6\n  m: 288660")),
        "{f}:15:3: mass.W: expected exactly one of m (mass) and W (weight), found both",
    ),
    (
        "neither m nor W",
        edit(("  W: 2.83176e6\n", "")),
        "{f}:14:1: mass: expected exactly one of m (mass) and W (weight), found neither",
    ),
    (
        "partial longitudinal",
        edit(("      Mq: -1.521e7\n", "")),
        "{f}:26:5: conditions[0].derivatives: incomplete longitudinal derivatives: missing Mq",
    ),
    (
        "partial lateral",
        edit(("      Nr: -8.934e6\n", ""), ("      Lr: 9.923e6\n", "")),
        "{f}:26:5: conditions[0].derivatives: incomplete lateral derivatives: missing Lr, Nr",
    ),
    (
        "empty block",
        BASE.split("    derivatives:")[0] + "    derivatives: {}\n",
        "{f}:26:5: conditions[0].derivatives: expected longitudinal or lateral derivatives, found neither",
    ),
    (
        "B missing for longitudinal",
        edit(("  B: 4.49e7\n", "")),
        "{f}:20:5: conditions[0]: mass.B is needed for the longitudinal derivatives",
    ),
    # format version, axes and derivative blocks
    (
        "unsupported version",
        edit(("stabcheck: 1", "stabcheck: 2")),
        "{f}:6:1: stabcheck: expected file format version 1, found 2",
    ),
    (
        "version as text",
        edit(("stabcheck: 1", 'stabcheck: "1"')),
        "{f}:6:1: stabcheck: expected file format version 1, found '1' (write it as a number",
    ),
    (
        "version as bool",
        edit(("stabcheck: 1", "stabcheck: true")),
        "{f}:6:1: stabcheck: expected file format version 1, found true",
    ),
    (
        "coefficients in body axes",
        edit(("    CL: 0.41\n", "    CL: 0.41\n    axes: body\n    alpha0: 2.0\n"), base=NAVION),
        "{f}:25:5: conditions[0].axes: coefficients are stability-axis data",
    ),
    (
        "body axes without alpha0",
        edit(("    CL: 0.654\n", "    CL: 0.654\n    axes: body\n")),
        "{f}:26:5: conditions[0].axes: axes: body needs alpha0",
    ),
    (
        "alpha0 in stability axes",
        edit(("    CL: 0.654\n", "    CL: 0.654\n    alpha0: 2.0\n")),
        "{f}:26:5: conditions[0].alpha0: alpha0 applies only with axes: body",
    ),
    (
        "two derivative blocks",
        BASE + "    concise:\n      Xu: -0.0069\n",
        "{f}:21:5: conditions[0]: expected exactly one derivative block "
        "(derivatives, concise or coefficients), found derivatives, concise",
    ),
    (
        "no derivative block",
        BASE.split("    derivatives:")[0],
        "{f}:21:5: conditions[0]: expected exactly one derivative block "
        "(derivatives, concise or coefficients), found none",
    ),
    # files that are not aircraft YAML
    (
        "top level a list",
        "- stabcheck: 1\n- aircraft: x\n",
        "{f}:1:1: expected a mapping of aircraft keys (stabcheck: 1, aircraft: ...), found a list",
    ),
    (
        "top level a scalar",
        "just some text\n",
        "{f}:1:1: expected a mapping of aircraft keys (stabcheck: 1, aircraft: ...), found 'just some text'",
    ),
    ("empty file", "", "{f}:1:1: the file is empty"),
    ("only comments", "# stabcheck: 1\n", "{f}:1:1: the file is empty"),
    ("YAML syntax error", edit(("V: 235.9", "V: [235.9")), "{f}:23:8: YAML syntax error: "),
    ("tab indentation", edit(("    V: 235.9", "\tV: 235.9")), "{f}:22:1: YAML syntax error: "),
    ("two documents", BASE + "---\nstabcheck: 1\n", "{f}:44:1: YAML syntax error: but found another document"),
    (
        "python object tag",
        edit(("V: 235.9", "V: !!python/object/apply:os.system [echo]")),
        "{f}:22:8: unsupported tag 'tag:yaml.org,2002:python/object/apply:os.system'",
    ),
    ("local tag", edit(("V: 235.9", "V: !speed 235.9")), "{f}:22:8: unsupported tag '!speed'"),
    # explicit tags read by the YAML 1.2 core schema (yaml.org/spec/1.2.2 section 10.3.2), or rejected
    (
        "bool tag on yes",
        edit(("units: SI", 'units: SI\nclass: !!bool "yes"')),
        "{f}:10:8: !!bool 'yes' is not valid YAML 1.2",
    ),
    ("float tag on text", edit(("V: 235.9", 'V: !!float "abc"')), "{f}:22:8: !!float 'abc' is not valid YAML 1.2"),
    ("int tag on a fraction", edit(("V: 235.9", 'V: !!int "12.5"')), "{f}:22:8: !!int '12.5' is not valid YAML 1.2"),
    (
        "str tag on a number",
        edit(("V: 235.9", "V: !!str 235.9")),
        "{f}:22:5: conditions[0].V: expected a number, found '235.9'",
    ),
    ("unknown local tag", edit(("V: 235.9", "V: !foo 235.9")), "{f}:22:8: unsupported tag '!foo'"),
    # inertia singular within rounding, also after a condition's mass override
    # (A C = 1.66231e15; E^2 equals it to 5e-10)
    (
        "AC - E^2 within rounding",
        edit(("E: -2.12e6", "E: -40771436.07")),
        "{f}:21:5: conditions[0]: inertias are not physical: A C - E^2 = ",
    ),
    (
        "singular after the override",
        edit(("    V: 235.9", "    mass: {E: -40771436.07}\n    V: 235.9")),
        "(after this condition's mass override); from mass.A, mass.C, conditions[0].mass.E",
    ),
    # numbers that make the physics degenerate: input errors naming the key, never ZeroDivisionError or overflow
    (
        "speed that underflows",
        edit(("V: 235.9", "V: 1e-300")),
        "{f}:22:5: conditions[0].V: 1e-300 makes rho V S underflow to zero",
    ),
    (
        "chord that underflows",
        edit(("c: 8.324", "c: 1e-200")),
        "{f}:12:3: reference.c: 1e-200 makes rho V S c^2 underflow to zero",
    ),
    ("span that overflows", edit(("b: 59.64", "b: 1e200")), "{f}:13:3: reference.b: 1e+200 makes rho V S b^2 overflow"),
    (
        "speed that overflows",
        edit(("V: 235.9", "V: 1e160")),
        "{f}:22:5: conditions[0].V: 1e+160 makes rho V^2 S overflow",
    ),
    ("weight that underflows", edit(("W: 2.83176e6", "W: 1e-290")), "{f}:15:3: mass.W: "),
    (
        "mass that underflows to zero",
        edit(("W: 2.83176e6", "W: 5e-324")),
        "{f}:15:3: mass.W: gives m = 0: the physics is undefined",
    ),
    # other books' names for a key name the key (docs/file-format.md §2, "Typos")
    *(
        (
            f"{alias} for {key}",
            edit((f"  {key}: {value}", f"  {alias}: {value}")),
            f"{{f}}:{line}:3: mass.{alias}: unknown key (did you mean {key}?); expected one of m, W, A, B, C, E, avl",
        )
        for alias, key, value, line in (
            ("Ixx", "A", "2.47e7", 16),
            ("Iyy", "B", "4.49e7", 17),
            ("Izz", "C", "6.73e7", 18),
            ("Ixz", "E", "-2.12e6", 19),
        )
    ),
    *(
        (
            f"{alias} for {key}",
            edit((f"      {key}: {value}", f"      {alias}: {value}"), base=NAVION),
            f"{{f}}:{line}:7: conditions[0].coefficients.{alias}: unknown key (did you mean {key}?); expected one of "
            "CD, CLa,",
        )
        for alias, key, value, line in (
            ("CLalpha", "CLa", "4.44", 27),
            ("Cmalpha", "Cma", "-0.683", 29),
            ("Clbeta", "Clb", "-0.074", 33),
            ("Cnbeta", "Cnb", "0.0701", 34),
        )
    ),
    ("alias bomb", ALIAS_BOMB, "{f}:1:1: document too large: more than 250000 values with aliases expanded"),
    ("deep nesting", "a: " + "[" * 100 + "]" * 100 + "\n", "{f}:1:54: document nested more than 50 levels deep"),
    (
        "control character",
        "stabcheck: 1\naircraft: a\x01b\n",
        "{f}:2:12: YAML syntax error: control character #x0001 is not allowed",
    ),
    ("not UTF-8", b"stabcheck: 1\naircraft: Caf\xe9\n", "{f}:2:14: the file is not UTF-8 text (byte 0xe9)"),
    ("over the size limit", "# padding\n" * 110_000, "{f}: file is larger than 1000 kB; not an aircraft file"),
]


def check_stderr(result, fragment: str, path) -> None:
    assert "Traceback" not in result.stderr
    assert fragment in result.stderr, result.stderr
    for line in result.stderr.splitlines():  # one line per problem, each naming the file
        assert line.startswith(str(path)), line


@pytest.mark.parametrize("text, fragment", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_exits_2_with_a_located_message(run_cli, tmp_path, text, fragment):
    path = tmp_path / "aircraft.yaml"
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    result = run_cli(path)  # how fast a bad file is rejected is measured in benchmarks/test_speed.py
    assert result.exit_code == 2, result.stdout + result.stderr
    check_stderr(result, fragment.format(f=path), path)
    assert "every check passed" not in result.stdout


def test_the_edits_start_from_files_that_pass(run_cli, tmp_path):
    for name, text in (("747.yaml", BASE), ("navion.yaml", NAVION)):
        (tmp_path / name).write_text(text)
        assert run_cli(tmp_path / name).exit_code == 0


def test_directory_without_yaml_files(run_cli, tmp_path):
    (tmp_path / "notes.txt").write_text("not an aircraft")
    result = run_cli(tmp_path)
    assert result.exit_code == 2
    check_stderr(result, f"{tmp_path}: directory holds no *.yaml or *.yml file", tmp_path)


def test_directory_is_searched_and_a_bad_file_does_not_stop_the_good(run_cli, tmp_path):
    (tmp_path / "a-good.yaml").write_text(BASE)
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "b-bad.yml").write_text(edit(("V: 235.9", "V: fast")))
    result = run_cli(tmp_path)
    assert result.exit_code == 2
    assert "Boeing 747-100" in result.stdout and "8 passed" in result.stdout
    assert f"{tmp_path / 'sub' / 'b-bad.yml'}:22:5: conditions[0].V: expected a number, found 'fast'" in result.stderr


def test_missing_file(run_cli, tmp_path):
    path = tmp_path / "nope.yaml"
    result = run_cli(path)
    assert result.exit_code == 2
    check_stderr(result, f"{path}: cannot read the file: No such file or directory", path)


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="needs file permissions that bind the user")
def test_unreadable_file(run_cli, tmp_path):
    path = tmp_path / "locked.yaml"
    path.write_text(BASE)
    path.chmod(0)
    result = run_cli(path)
    assert result.exit_code == 2
    check_stderr(result, f"{path}: cannot read the file: Permission denied", path)


def test_key_with_a_newline_stays_on_one_line(run_cli, tmp_path):
    path = tmp_path / "aircraft.yaml"
    path.write_text(edit(("units: SI", '"un\\nits": SI')))
    result = run_cli(path)
    assert result.exit_code == 2
    check_stderr(result, f"{path}:9:1: 'un\\nits': unknown key", path)


def test_internal_error_exits_3_with_one_line_and_a_hint(run_cli, monkeypatch, tmp_path):
    from stabcheck import engine

    def broken(*_args, **_kwargs):
        raise RuntimeError("something\nbroke")

    monkeypatch.setattr(engine, "check_walk", broken)  # outside any one file's guard: the run's guard
    result = run_cli(tmp_path)
    assert result.exit_code == 3
    assert result.stderr == (
        "stabcheck: internal error: RuntimeError: something broke (run with --debug for the traceback)\n"
    )
    assert result.stdout == ""
    with pytest.raises(RuntimeError):
        run_cli("--debug", tmp_path)  # --debug lets the traceback through


def test_dev_zero_is_refused_at_once(run_cli):
    result = run_cli("/dev/zero")
    assert result.exit_code == 2
    check_stderr(result, "/dev/zero: a character device, not a regular file", "/dev/zero")


def test_a_fifo_is_refused_without_waiting_for_a_writer(tmp_path, run_cli):
    """In-process under a time limit (conftest.within): a reader that blocked on the FIFO fails the test instead
    of hanging the suite."""
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    with within(30):
        result = run_cli(fifo)
    assert result.exit_code == 2, result.stderr
    assert result.stderr.startswith(f"{fifo}: a named pipe (FIFO), not a regular file"), result.stderr


def test_a_swept_key_under_another_books_name_names_the_key(run_cli, tmp_path):
    text = (ROOT / "aircraft" / "navion-envelope.yaml").read_text()
    assert "      mass.W: [2400, 2750]\n" in text
    path = tmp_path / "swept.yaml"
    path.write_text(text.replace("      mass.W: [2400, 2750]\n", "      mass.Ixx: [1000, 1100]\n"))
    result = run_cli(path)
    assert result.exit_code == 2
    check_stderr(result, f"{path}:44:7: conditions[0].sweep.mass.Ixx: unknown path (did you mean mass.A?)", path)
