"""The README is the program's own output (issue: docs that cannot drift).

- A block after ``<!-- output: ARGS -->`` is exactly what ``stabcheck ARGS`` prints (trailing spaces aside), run
  from the repository root as a user would.
- A block after ``<!-- excerpt: ARGS -->`` is a JSON excerpt of that output: every key it shows is in the
  output with the value shown, numbers to the digits printed; ``"...": "..."`` and ``{}`` stand for the rest,
  a list shows the first items.
- Every ``stabcheck`` command in a ``sh`` block runs: exit 0 or 1 (the exit code its comment names, where it
  names one), never a usage, input or internal error, and the file it is told to write is written.
- The aircraft file of "The aircraft file (format 1)" loads and is the shipped 747; the configuration example
  is a valid configuration; the layers drawn are the import-linter contract's, in its order; every file of
  "Where things are" exists.
"""

from __future__ import annotations

import decimal
import json
import re
import shlex
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from stabcheck.cli import command

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib  # type: ignore[no-redef]
from tests.conftest import ROOT, nonempty

README = (ROOT / "README.md").read_text("utf-8")
FENCE = re.compile(r"^```(\w*)\n(.*?)^```\n", re.S | re.M)


def blocks(language: str | None = None) -> list[tuple[str, str, str]]:
    """(language, marker or '', text) of every fenced block, in order; the marker is the HTML comment on the
    line just above the fence."""
    out = []
    for match in FENCE.finditer(README):
        above = README[: match.start()].rstrip("\n").rsplit("\n", 1)[-1]
        marker = above if above.startswith("<!--") else ""
        if language is None or match.group(1) == language:
            out.append((match.group(1), marker, match.group(2)))
    return out


def run(*args: str):
    """``stabcheck ARGS`` in-process, as a user at an 80-column terminal without colour would see it on a pipe."""
    try:
        runner = CliRunner(mix_stderr=False)
    except TypeError:  # click >= 8.2 keeps them apart by default
        runner = CliRunner()
    return runner.invoke(command, list(args), catch_exceptions=False, env={"COLUMNS": "80", "NO_COLOR": "1"})


def marked(kind: str) -> list[tuple[str, str]]:
    """(ARGS, block text) of every block marked ``<!-- kind: ARGS -->``."""
    out = []
    for _, marker, text in blocks():
        found = re.fullmatch(rf"<!-- {kind}: (.+) -->", marker)
        if found:
            out.append((found.group(1), text))
    return out


@pytest.mark.parametrize(("args", "text"), nonempty(marked("output"), "README output blocks"))
def test_an_output_block_is_what_the_command_prints(args, text, monkeypatch):
    monkeypatch.chdir(ROOT)
    result = run(*shlex.split(args))
    assert result.exit_code in (0, 1), result.stderr
    got = [line.rstrip() for line in result.stdout.rstrip("\n").split("\n")]
    assert [line.rstrip() for line in text.rstrip("\n").split("\n")] == got


class Printed(decimal.Decimal):
    """A number as the README prints it: equal to a value that rounds to it at the digits printed."""

    def matches(self, value) -> bool:
        if isinstance(value, bool) or not isinstance(value, int | float):
            return False
        quantum = decimal.Decimal(1).scaleb(self.as_tuple().exponent)  # one unit of the last digit printed
        return abs(decimal.Decimal(value) - self) <= quantum / 2 * decimal.Decimal("1.000001")


def contained(shown, actual, where: str = "") -> None:
    """Assert the excerpt ``shown`` is in ``actual`` (see the module's docstring)."""
    if isinstance(shown, dict):
        assert isinstance(actual, dict), where
        for key, value in shown.items():
            if key == "...":
                continue
            assert key in actual, f"{where}.{key} is not in the output"
            contained(value, actual[key], f"{where}.{key}")
    elif isinstance(shown, list):
        assert isinstance(actual, list) and len(shown) <= len(actual), where
        for i, value in enumerate(shown):
            contained(value, actual[i], f"{where}[{i}]")
    elif isinstance(shown, Printed):
        assert shown.matches(actual), f"{where}: README {shown}, output {actual}"
    elif isinstance(shown, int) and not isinstance(shown, bool):
        assert Printed(shown).matches(actual), f"{where}: README {shown}, output {actual}"
    else:
        assert shown == actual, f"{where}: README {shown!r}, output {actual!r}"


@pytest.mark.parametrize(("args", "text"), nonempty(marked("excerpt"), "README JSON excerpts"))
def test_a_json_excerpt_is_part_of_the_commands_output(args, text, monkeypatch):
    monkeypatch.chdir(ROOT)
    result = run(*shlex.split(args))
    assert result.exit_code in (0, 1), result.stderr
    contained(json.loads(text, parse_float=Printed), json.loads(result.stdout))


def test_the_excerpt_check_can_fail():
    with pytest.raises(AssertionError):
        contained(json.loads('{"a": 0.0673}', parse_float=Printed), {"a": 0.06724})  # 0.0672 at those digits
    contained(json.loads('{"a": 0.0673}', parse_float=Printed), {"a": 0.06726})  # rounds to 0.0673
    with pytest.raises(AssertionError):
        contained({"b": 1}, {"a": 1})


def commands() -> list[str]:
    """Every ``stabcheck`` command line of the README's sh blocks."""
    out = []
    for _, _, text in blocks("sh"):
        out += [line for line in text.split("\n") if line.startswith("stabcheck ")]
    # --dask needs a running cluster: tests/test_dask.py runs the command against a LocalCluster of its own
    return [line for line in out if "--dask" not in line]


def _tier(line: str):
    """The picture and worst-case commands (several seconds each, drawn and searched by tests of their own) run in
    the slow tier."""
    slow = line.startswith(("stabcheck plot", "stabcheck map")) or "html" in line or "--worst-case" in line
    return pytest.param(line, marks=pytest.mark.slow) if slow else line


@pytest.mark.parametrize("line", nonempty([_tier(line) for line in commands()], "README commands"))
def test_every_command_in_the_readme_runs(line, tmp_path, monkeypatch):
    """In a copy of the examples (the commands write files beside them)."""
    shutil.copytree(ROOT / "aircraft", tmp_path / "aircraft")
    monkeypatch.chdir(tmp_path)
    command_text, _, comment = line.partition("  #")
    expected = re.search(r"\bexit (\d)\b", comment)
    command_text = command_text.split("|")[0]
    written = None
    if ">" in command_text:
        command_text, _, target = command_text.partition(">")
        written = target.strip()
    words = shlex.split(command_text)[1:]
    args = []
    for word in words:
        args += sorted(str(p) for p in Path().glob(word)) if "*" in word else [word]
    if "-o" in args:
        written = args[args.index("-o") + 1]
    if any(word.startswith(("plot", "map")) for word in args[:1]) or "html" in args:
        pytest.importorskip("matplotlib")
    if "parquet" in args:
        pytest.importorskip("pyarrow")
    result = run(*args)
    assert result.exit_code == (int(expected.group(1)) if expected else result.exit_code), result.stderr
    assert result.exit_code in (0, 1), f"{line}: exit {result.exit_code}\n{result.stderr}"
    if written and ">" in line:
        Path(written).write_text(result.stdout)
    if written:
        assert Path(written).stat().st_size > 0, f"{line}: nothing written to {written}"


def test_the_format_example_is_the_shipped_747(tmp_path, monkeypatch):
    """The aircraft file example loads, and its report is the shipped aircraft/boeing-747-cruise.yaml's."""
    (example,) = [text for _, _, text in blocks("yaml") if text.startswith("stabcheck: 1")]
    path = tmp_path / "example.yaml"
    path.write_text(example, "utf-8")
    monkeypatch.chdir(ROOT)
    shown, shipped = run("--format", "json", str(path)), run("--format", "json", "aircraft/boeing-747-cruise.yaml")
    assert shown.exit_code == shipped.exit_code == 0, shown.stderr
    (got,), (want,) = (json.loads(r.stdout)["files"][0]["conditions"] for r in (shown, shipped))
    assert got["modes"] == want["modes"] and got["checks"] == want["checks"]


def test_the_configuration_example_is_a_valid_configuration(tmp_path, monkeypatch):
    (example,) = [text for _, _, text in blocks("yaml") if text.startswith("profile:")]
    shutil.copy(ROOT / "aircraft" / "navion.yaml", tmp_path / "navion.yaml")
    (tmp_path / "stabcheck.yaml").write_text(example, "utf-8")
    monkeypatch.chdir(tmp_path)
    result = run("--format", "json", "--class", "I", "--category", "B", "navion.yaml")
    assert result.exit_code in (0, 1), result.stderr
    document = json.loads(result.stdout)
    assert document["profile"] == "mil-f-8785c"
    rules = [c["rule"] for c in document["files"][0]["conditions"][0]["checks"]]
    assert "short-period-period" in rules and "mil-roll-spiral" not in rules


def test_the_layers_drawn_are_the_contract():
    (drawing,) = [text for _, _, text in blocks("") if "text_safety  |  vocabulary" in text]
    contracts = tomllib.loads((ROOT / "pyproject.toml").read_text("utf-8"))["tool"]["importlinter"]["contracts"]
    (layers,) = [c["layers"] for c in contracts if c["type"] == "layers"]
    names = [name.strip() for layer in layers for name in layer.split("|")]
    # the drawing's names start left of column 45, their descriptions right of it
    words = [m.group() for line in drawing.split("\n") for m in re.finditer(r"\b[a-z_]+\b", line) if m.start() < 45]
    assert [w for w in words if w in names] == names


def test_every_file_where_things_are_exists():
    (tree,) = [text for _, _, text in blocks("") if text.startswith("src/stabcheck/")]
    stack: list[tuple[int, str]] = []
    seen = 0
    for line in tree.split("\n"):
        found = re.match(r"( *)([\w.]+(?:/[\w.]+)*/?)  ", line + "  ")
        if not found or not (found.group(2).endswith(("/", ".py"))):
            continue
        depth = len(found.group(1))
        stack = [(d, name) for d, name in stack if d < depth]
        path = ROOT.joinpath(*(name for _, name in stack), found.group(2))
        assert path.exists(), f"README lists {path.relative_to(ROOT)}, which does not exist"
        seen += 1
        if found.group(2).endswith("/"):
            stack.append((depth, found.group(2)))
    assert seen > 50


def rewrite_output_blocks() -> None:
    """Write each ``<!-- output: ARGS -->`` block anew from the program (``python -m tests.test_readme``, from the
    repository root); the JSON excerpts are edited by hand."""
    text = README
    for args, block in marked("output"):
        result = run(*shlex.split(args))
        fresh = "\n".join(line.rstrip() for line in result.stdout.rstrip("\n").split("\n")) + "\n"
        text = text.replace(
            f"<!-- output: {args} -->\n```\n{block}```\n", f"<!-- output: {args} -->\n```\n{fresh}```\n"
        )
    (ROOT / "README.md").write_text(text, "utf-8")


if __name__ == "__main__":
    rewrite_output_blocks()
