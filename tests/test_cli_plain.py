"""cli.plain, the click-free parser of ``stabcheck FILE... [options]``, against click's ``check`` (cli.check).

Whenever cli.plain takes an argument list it must give ``run_check`` exactly the keywords click gives; every
other list must be left to click. Then the two paths, run as commands, must print the same bytes.
"""

from __future__ import annotations

import os
import random
import subprocess
import sys

import click
import pytest

from stabcheck.cli import check as click_check
from stabcheck.cli import command
from stabcheck.cli.plain import DEFAULTS, FLAGS, SUBCOMMANDS, VALUED, parse
from tests.conftest import DATA, REFERENCE, ROOT

B747 = str(REFERENCE / "etkin-747-cruise.yaml")


def _click_keywords(args) -> dict | None:
    """The keywords click's check passes to run_check (with ``debug``), or None for a usage error or help."""
    seen: dict = {}

    def fake_guarded(debug, work):
        seen["debug"] = debug
        work()

    def fake_run_check(*positional):
        names = (
            "paths",
            "output_format",
            "output",
            "profile",
            "aircraft_class",
            "category",
            "required_level",
            "config_file",
            "exclude",
            "nondimensional",
            "shapes",
            "worst_case",
            "min_probability",
            "jobs",
        )
        seen.update(zip(names, positional, strict=True))
        return 0

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(click_check, "guarded", fake_guarded)
        patch.setattr(click_check, "run_check", fake_run_check)
        try:
            command.main(list(args), prog_name="stabcheck", standalone_mode=False)
        except (click.ClickException, click.exceptions.Exit):
            return None
    return seen


def test_the_subcommands_and_defaults_are_clicks():
    assert set(SUBCOMMANDS) == set(command.commands)
    options = {p.opts[0]: p for p in command.commands["check"].params if isinstance(p, click.Option)}
    for flag, keyword in FLAGS.items():
        assert options[flag].is_flag and options[flag].name == keyword
    for option, (keyword, _) in VALUED.items():
        assert options[option].name == keyword and not options[option].is_flag
    assert set(DEFAULTS) == {p.name for p in command.commands["check"].params if p.expose_value} - {"paths"}


def test_one_file_gives_clicks_keywords_the_defaults_included():
    assert parse([B747]) == _click_keywords([B747]) == {**DEFAULTS, "paths": (B747,)}


# Tokens click accepts, then tokens it refuses or that cli.plain leaves to it.
_VALID = [
    ["a.yaml"],
    ["dir/"],
    ["-"],
    ["check"],
    ["plot"],
    ["--format", "json"],
    ["--format", "table"],
    ["--format", "junit"],
    ["--format=csv"],
    ["--profile", "mil-f-8785c"],
    ["--profile", "notes"],
    ["--class", "I"],
    ["--class", "IV"],
    ["--category", "B"],
    ["--required-level", "2"],
    ["--required-level", "02"],
    ["--required-level=3"],
    ["--jobs", "0"],
    ["--jobs", "4"],
    ["--jobs=2"],
    ["--min-probability", "0.5"],
    ["--min-probability", ".9"],
    ["--min-probability", "1"],
    ["--min-probability=0.99"],
    ["--exclude", "build*"],
    ["--exclude", "*.yml"],
    ["--exclude=x"],
    ["--worst-case"],
    ["--nondimensional"],
    ["--shapes"],
    ["--debug"],
]
_OTHER = [
    ["--format", "xml"],
    ["--format="],
    ["--format"],
    ["--profile", "MIL"],
    ["--class", "V"],
    ["--category", "b"],
    ["--required-level", "4"],
    ["--required-level", " 2"],
    ["--jobs", "-1"],
    ["--jobs", "1.5"],
    ["--jobs", "+2"],
    ["--min-probability", "1.5"],
    ["--min-probability", "nan"],
    ["--min-probability", "1e-1"],
    ["--exclude="],
    ["--exclude"],
    ["--debug=1"],
    ["-o", "out.json"],
    ["--output=out.json"],
    ["--config", "stabcheck.yaml"],
    ["--schema"],
    ["--help"],
    ["-h"],
    ["--version"],
    ["--"],
    ["--bogus"],
    ["-x"],
    ["--form", "json"],
]


def test_on_generated_argument_lists_plain_gives_clicks_keywords_or_leaves_them_to_click(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)  # --config / -o paths are never found here; click judges them either way
    rng = random.Random(12)
    taken = 0
    for _ in range(3000):
        pick = [rng.choice(_OTHER if rng.random() < 0.05 else _VALID) for _ in range(rng.randint(0, 6))]
        args = [token for tokens in pick for token in tokens]
        ours = parse(args)
        if ours is None:
            continue
        taken += 1
        assert ours == _click_keywords(args), args
    assert taken > 500  # the parser is exercised, not always handing over


@pytest.mark.parametrize(
    "args",
    [
        [],
        ["check", B747],
        ["--help"],
        [B747, "-h"],
        ["--version"],
        ["--schema"],
        [B747, "-o", "x.json"],
        [B747, "--config", "c.yaml"],
        ["--", B747],
        [B747, "--format", "json", "--format", "csv"],
        [B747, "--bogus"],
        [B747, "--jobs", "+2"],
        [B747, "--min-probability", "nan"],
        [B747, "--format"],
        ["--format", "json"],
    ],
)
def test_what_plain_leaves_to_click(args):
    assert parse(args) is None


def _run(args, **env):
    environment = {**os.environ, "PYTHONPATH": str(ROOT / "src"), **env}
    return subprocess.run(
        [sys.executable, "-m", "stabcheck", *args], cwd=ROOT, env=environment, capture_output=True, check=False
    )


@pytest.mark.parametrize(
    ("args", "code"),
    [
        (["--format", "json", B747], 0),
        ([str(DATA / "failing-spiral.yaml"), "--nondimensional", "--shapes"], 1),
        (["--format", "junit", str(REFERENCE)], 0),
        (["--profile", "mil-f-8785c", "--class", "I", "--category", "B", "--format", "github", str(DATA)], 1),
        (["--format", "csv", "--exclude", "*envelope*", "aircraft"], 1),  # the failing examples fail
        ([str(DATA / "no-such-file.yaml"), B747], 2),
    ],
)
def test_the_plain_path_and_clicks_print_the_same_bytes(args, code):
    assert parse(args) is not None
    plain, through_click = _run(args), _run(["check", *args])
    assert (plain.returncode, plain.stdout, plain.stderr) == (
        through_click.returncode,
        through_click.stdout,
        through_click.stderr,
    )
    assert plain.returncode == code
    assert plain.stdout.strip()  # a report, on every path (the missing file is named on stderr beside it)


@pytest.mark.parametrize(
    ("args", "text"),
    [
        (["--format", "json", B747], "Re λ"),  # the messages' lambda
        ([B747], "Boeing 747-100 — "),  # the table's title
    ],
)
def test_a_stdout_that_cannot_encode_the_report_gets_utf8_on_both_paths(args, text):
    plain, through_click = _run(args, PYTHONIOENCODING="ascii"), _run(["check", *args], PYTHONIOENCODING="ascii")
    assert plain.returncode == through_click.returncode == 0, plain.stderr
    assert plain.stdout == through_click.stdout
    assert text.encode() in plain.stdout
    assert plain.stdout == _run(args, PYTHONIOENCODING="utf-8").stdout  # the same bytes a UTF-8 stdout gets
