"""The table never hides or garbles numbers (table.py, modes.py near-neutral roots)."""

from __future__ import annotations

import io
import math
import re
from types import SimpleNamespace

import numpy as np
from rich.console import Console

from stabcheck import engine
from stabcheck.physics.characteristics import NEUTRAL_TOLERANCE, characteristics_row, characteristics_stack
from stabcheck.report.table import FOOTNOTE, _time, _unidentified_rows, fmt_error, render, summary
from tests.conftest import DATA, REFERENCE

B747 = REFERENCE / "etkin-747-cruise.yaml"


def table_text(paths, width: int = 100) -> str:
    buffer = io.StringIO()
    render(
        engine.check_paths([str(p) for p in paths]),
        Console(file=buffer, width=width, markup=False, highlight=False, soft_wrap=False),
    )
    return buffer.getvalue()


def test_the_asymptotic_error_is_capped():
    assert fmt_error(None) == "" and fmt_error(0.054) == "5%" and fmt_error(9.99) == "999%"
    assert fmt_error(1e15) == ">999%"


def test_a_near_neutral_root_is_neutral_not_a_divergence():
    # spiral root 2e-16 beside a roll root of -1 1/s: rounding, not a time to double of ln2/2e-16 = 3.5e15 s
    def characteristics(roots, scale=None):  # one row of characteristics_stack
        return characteristics_row(characteristics_stack(np.array([roots]), scale=scale), 0)

    raw = characteristics([2e-16 + 0j])
    assert raw.time_to_double == math.log(2) / 2e-16  # without the motion's scale it would be judged divergent
    neutral = characteristics([2e-16 + 0j], scale=[1.0])
    assert neutral.neutral and neutral.max_real_part == 0.0 and neutral.time_to_double is None
    assert _time(neutral) == "neutral"
    kept = characteristics([10 * NEUTRAL_TOLERANCE + 0j], scale=[1.0])  # above the tolerance: a real (slow) divergence
    assert not kept.neutral and kept.time_to_double == math.log(2) / (10 * NEUTRAL_TOLERANCE)


def test_a_narrow_terminal_never_cuts_a_number():
    wide, narrow = table_text([B747], 200), table_text([B747], 60)
    assert "…" not in narrow
    numbers = re.compile(r"-?\d+\.\d+(?:e[-+]\d+)?(?:±\d+\.?\d*(?:e[-+]\d+)?j)?")
    assert set(numbers.findall(wide)) == set(numbers.findall(narrow))  # every number whole, wrapped or not


def test_the_dutch_roll_approximation_has_a_footnote_instead_of_zeta_0():
    text = table_text([B747])
    assert FOOTNOTE in text
    (row,) = [line for line in text.splitlines() if line.lstrip().startswith("notes") and "—¹" in line]
    assert " 0 " not in row.split("—¹")[0][-4:]


def test_unidentified_roots_are_still_shown():
    motion = SimpleNamespace(
        roots=(complex(-0.5, 2.0), complex(-0.5, -2.0), -3.0 + 0j, -0.01 + 0j), unidentified=(0, 1)
    )
    rows = _unidentified_rows(SimpleNamespace(longitudinal=motion, lateral=None))
    assert [(str(r[0]), r[2]) for r in rows] == [("unidentified", "-0.5±2j")]


def test_the_summary_names_the_files_that_failed_or_could_not_be_checked(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("stabcheck: 1\n")
    results = engine.check_paths([str(B747), str(DATA / "failing-spiral.yaml"), str(bad)])
    text = summary(results)
    assert f"failed: {DATA / 'failing-spiral.yaml'}" in text
    assert f"could not be checked: {bad}" in text
    assert str(B747) not in text
