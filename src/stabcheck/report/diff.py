"""Two design revisions side by side (docs/file-format.md §8, ``stabcheck diff OLD NEW``).

``compare(old, new)`` turns two engine.FileResult into a ``Diff``: conditions matched
by name (the rest by position, said so), per mode the exact characteristics of both
with Δωn, Δζ, ΔT, Δτ, ΔT2 (new − old), and the rules whose verdict or MIL-F-8785C
Level changed. Renderers (table, json, github) only read a Diff. ``Diff.exit_code``:
2 when a file could not be checked, 1 when a rule that passed in OLD fails in NEW,
0 otherwise.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

from stabcheck.report.github import command
from stabcheck.report.json_report import characteristics_dict, number
from stabcheck.report.numbers import shown
from stabcheck.text_safety import json_safe, printable
from stabcheck.vocabulary import ALL_MODE_NAMES, LABEL

SCHEMA = "stabcheck-diff/1"
DIFF_FORMATS = ("table", "json", "github")
# Compared quantities: (attribute of physics.characteristics.Characteristics, JSON key of Δ, label, unit).
QUANTITIES = (
    ("natural_frequency", "natural_frequency", "ωn", "rad/s"),
    ("damping_ratio", "damping_ratio", "ζ", ""),
    ("period", "period", "T", "s"),
    ("time_constant", "time_constant", "τ", "s"),
    ("time_to_double", "time_to_double", "T2", "s"),
)
_WORD = {True: "pass", False: "fail", None: "not evaluated"}


@dataclass(frozen=True, slots=True)
class ModeDelta:
    """One mode in both revisions: exact characteristics (None when absent or not identified) and
    ``deltas`` quantity -> new − old [its unit], None where either value is absent."""

    mode: str
    old: object
    new: object
    deltas: dict


@dataclass(frozen=True, slots=True)
class VerdictChange:
    """A rule whose verdict (passed True/False/None) or Level differs between the revisions."""

    rule: str
    old_passed: bool | None
    new_passed: bool | None
    old_level: int | None
    new_level: int | None
    old_message: str | None
    new_message: str | None

    @property
    def regression(self) -> bool:
        """Passed in OLD, fails in NEW: the change that fails ``stabcheck diff``."""
        return self.old_passed is True and self.new_passed is False

    @property
    def improvement(self) -> bool:
        return self.old_passed is False and self.new_passed is True


@dataclass(frozen=True, slots=True)
class ConditionDiff:
    """A pair of matched conditions; ``matched_by`` "name" or "position"; ``line`` of the NEW condition."""

    old_name: str
    new_name: str
    matched_by: str
    modes: tuple
    changes: tuple
    old_level: int | None
    new_level: int | None
    line: int | None


@dataclass(frozen=True, slots=True)
class Diff:
    """What changed from ``old_path`` to ``new_path``; ``errors`` (path, text) of files that could not be checked."""

    old_path: str
    new_path: str
    profile: str
    conditions: tuple = ()
    unmatched_old: tuple = ()
    unmatched_new: tuple = ()
    errors: tuple = ()

    @property
    def regressions(self) -> list[tuple[ConditionDiff, VerdictChange]]:
        return [(c, v) for c in self.conditions for v in c.changes if v.regression]

    @property
    def improvements(self) -> list[tuple[ConditionDiff, VerdictChange]]:
        return [(c, v) for c in self.conditions for v in c.changes if v.improvement]

    @property
    def exit_code(self) -> int:
        return 2 if self.errors else (1 if self.regressions else 0)


def _delta(old, new, attribute: str) -> float | None:
    a = None if old is None else number(getattr(old, attribute))
    b = None if new is None else number(getattr(new, attribute))
    return None if a is None or b is None else b - a


def _modes(old, new) -> tuple:
    names = [n for n in ALL_MODE_NAMES if n in old.modes or n in new.modes]
    out = []
    for name in names:
        a = getattr(old.modes.get(name), "exact", None)
        b = getattr(new.modes.get(name), "exact", None)
        out.append(ModeDelta(name, a, b, {key: _delta(a, b, attr) for attr, key, _, _ in QUANTITIES}))
    return tuple(out)


def _changes(old, new) -> tuple:
    before = {c.rule: c for c in old.checks}
    after = {c.rule: c for c in new.checks}
    out = []
    for rule in [*before, *(r for r in after if r not in before)]:
        a, b = before.get(rule), after.get(rule)
        passed = (getattr(a, "passed", None), getattr(b, "passed", None))
        levels = (getattr(a, "level", None), getattr(b, "level", None))
        if passed[0] != passed[1] or levels[0] != levels[1]:
            out.append(VerdictChange(rule, *passed, *levels, getattr(a, "message", None), getattr(b, "message", None)))
    return tuple(out)


def _pairs(old: tuple, new: tuple) -> tuple[list, list, list]:
    """(old, new, "name" | "position") pairs: equal names first, then the rest in order; and the leftovers."""
    new_names = [c.name for c in new]
    pairs, rest_old, taken = [], [], set()
    for a in old:
        if a.name in new_names and new_names.index(a.name) not in taken:
            j = new_names.index(a.name)
            taken.add(j)
            pairs.append((a, new[j], "name"))
        else:
            rest_old.append(a)
    rest_new = [c for j, c in enumerate(new) if j not in taken]
    pairs += [(a, b, "position") for a, b in zip(rest_old, rest_new, strict=False)]
    n = min(len(rest_old), len(rest_new))
    return pairs, rest_old[n:], rest_new[n:]


def compare(old, new, profile: str = "notes") -> Diff:
    """The Diff of two engine.FileResult (OLD first)."""
    errors = tuple((r.path, str(r.error)) for r in (old, new) if r.error is not None)
    if errors:
        return Diff(old.path, new.path, profile, errors=errors)
    pairs, left_old, left_new = _pairs(old.conditions, new.conditions)
    conditions = tuple(
        ConditionDiff(a.name, b.name, how, _modes(a, b), _changes(a, b), a.level, b.level, b.analysis.condition.line)
        for a, b, how in pairs
    )
    return Diff(
        old.path, new.path, profile, conditions, tuple(c.name for c in left_old), tuple(c.name for c in left_new)
    )


# --- renderers ---------------------------------------------------------------------------------------------------


def _fmt(x, sign: bool = False) -> str:
    if x is None:
        return "—"
    return shown(x, "+.4g") if sign else shown(x, ".4g")


def _verdict(passed, level) -> str:
    return _WORD[passed] + ("" if level is None else f" (Level {level})")


def _level(level) -> str:
    return "none" if level is None else ("worse than 3" if level == 4 else str(level))


def render_table(diff: Diff) -> str:
    """Plain text for a terminal or a CI log, within 80 columns; names and messages through text_safety.printable."""
    return "".join(printable(line) + "\n" for line in _table_lines(diff))


def _table_lines(diff: Diff) -> list[str]:
    """The table's lines, each escaped whole by render_table: a name's own newline stays inside its line."""
    lines = [f"stabcheck diff: {diff.old_path} -> {diff.new_path} (profile {diff.profile})"]
    for path, _text in diff.errors:
        lines.append(f"cannot compare: {path} could not be checked (see stderr)")
    for c in diff.conditions:
        title = c.new_name if c.old_name == c.new_name else f"{c.old_name!r} -> {c.new_name!r}"
        lines += [
            "",
            f"condition {title} (matched by {c.matched_by})",
            f"{'mode':<17}{'':<9}{'old':>12}{'new':>12}{'Δ':>13}",
        ]
        for m in c.modes:
            label = LABEL[m.mode]
            for attr, key, name, unit in QUANTITIES:
                a, b = (None if x is None else number(getattr(x, attr)) for x in (m.old, m.new))
                if a is None and b is None:
                    continue
                quantity = f"{name} {unit}".strip()
                lines.append(f"{label:<17}{quantity:<9}{_fmt(a):>12}{_fmt(b):>12}{_fmt(m.deltas[key], True):>13}")
                label = ""
        if c.old_level != c.new_level:
            lines.append(f"Level: {_level(c.old_level)} -> {_level(c.new_level)}")
        if c.changes:
            lines.append("verdicts that changed:")
            for v in c.changes:
                before, after = _verdict(v.old_passed, v.old_level), _verdict(v.new_passed, v.new_level)
                lines.append(f"  {v.rule}: {before} -> {after}")
                lines.append(f"    old: {v.old_message or '—'}")
                lines.append(f"    new: {v.new_message or '—'}")
        else:
            lines.append("no verdict changed")
    for name in diff.unmatched_old:
        lines.append(f"only in {diff.old_path}: condition {name!r}")
    for name in diff.unmatched_new:
        lines.append(f"only in {diff.new_path}: condition {name!r}")
    lines += ["", _summary(diff)]
    return lines


def _summary(diff: Diff) -> str:
    if diff.errors:
        return f"stabcheck diff: {len(diff.errors)} file(s) could not be checked"
    return (
        f"stabcheck diff: {len(diff.conditions)} condition(s), {len(diff.regressions)} rule(s) pass -> fail, "
        f"{len(diff.improvements)} fail -> pass"
    )


def as_dict(diff: Diff) -> dict:
    """The JSON document (plain dicts for json.dumps; Δ = new − old, null where either is absent)."""
    conditions = []
    for c in diff.conditions:
        modes = {
            m.mode: {
                "old": characteristics_dict(m.old),
                "new": characteristics_dict(m.new),
                "delta": {k: number(v) for k, v in m.deltas.items()},
            }
            for m in c.modes
        }
        changes = [
            {
                "rule": v.rule,
                "old": {"passed": v.old_passed, "level": v.old_level, "message": v.old_message},
                "new": {"passed": v.new_passed, "level": v.new_level, "message": v.new_message},
                "regression": v.regression,
                "improvement": v.improvement,
            }
            for v in c.changes
        ]
        conditions.append(
            {
                "old": c.old_name,
                "new": c.new_name,
                "matched_by": c.matched_by,
                "line": c.line,
                "level": {"old": c.old_level, "new": c.new_level},
                "modes": modes,
                "changes": changes,
            }
        )
    return {
        "schema": SCHEMA,
        "old": diff.old_path,
        "new": diff.new_path,
        "profile": diff.profile,
        "errors": [{"path": p, "message": t} for p, t in diff.errors],
        "conditions": conditions,
        "unmatched": {"old": list(diff.unmatched_old), "new": list(diff.unmatched_new)},
        "regressions": len(diff.regressions),
        "improvements": len(diff.improvements),
        "exit_code": diff.exit_code,
    }


def render_json(diff: Diff) -> str:
    return json.dumps(json_safe(as_dict(diff)), indent=2, ensure_ascii=False, allow_nan=False) + "\n"


def render_github(diff: Diff) -> str:
    """``::error`` on NEW's condition line for each rule that went from pass to fail, ``::notice`` for each
    that went from fail to pass, ``::error`` for a file that could not be checked; then a summary line."""
    lines = [command("error", text, path, title="stabcheck diff: input error") for path, text in diff.errors]
    for c, v in diff.regressions:
        message = f"{c.new_name}: {v.rule} passed in {diff.old_path}, fails now: {v.new_message}"  # command escapes
        lines.append(command("error", message, diff.new_path, c.line, title=f"stabcheck diff {v.rule}"))
    for c, v in diff.improvements:
        message = f"{c.new_name}: {v.rule} failed in {diff.old_path}, passes now: {v.new_message}"
        lines.append(command("notice", message, diff.new_path, c.line, title=f"stabcheck diff {v.rule}"))
    lines.append(printable(_summary(diff)))
    return "\n".join(lines) + "\n"


RENDERERS = {"table": render_table, "json": render_json, "github": render_github}


def render(format_name: str, diff: Diff) -> str:
    """The Diff as text in ``format_name`` (DIFF_FORMATS)."""
    return RENDERERS[format_name](diff)
