"""A chunk of grid points kept as arrays (docs/envelopes.md §5): what the reports read without an object per point.

envelope/run.py checks the valid points of a sweep chunk as one stack (batch.check_chunks) and keeps
the checked chunk in a GridColumns. The verdicts, Levels, failed rules and worst points, and the cells
of the CSV and JSON reports, come from its arrays; ``point(i)`` builds grid point i's
envelope.results.PointResult (modes, and checks with their messages) only when a report asks for it
(the table, the CI formats, a picture). Both read the same arrays, so they give the same numbers bit
for bit.

Memory: a GridColumns keeps what the arrays' readers need (the verdicts, the naming codes, each mode's
characteristics: about 1 kB per point) and the points' ConditionStack; the analysis (eigenvectors,
every reading's cost, non-dimensional parameters: about 6 kB per point) is kept from its construction only until
``release()`` (envelope.results.Points releases each part once its summary is counted, or once a report has
written it). ``point(i)`` after that checks the chunk again (the analysis is deterministic and each row independent
of the others: tests/test_stack.py), keeps it until ``release()``, and builds the point from it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from stabcheck.envelope.grid import point_name
from stabcheck.envelope.results import PointMode, PointResult
from stabcheck.physics import identification as codes
from stabcheck.physics.stack import characteristics_of
from stabcheck.rules import checks_of, reported
from stabcheck.rules.base import FAIL, NOT_EVALUATED
from stabcheck.vocabulary import EXTRA_MODE_NAMES, MODES_OF, MOTIONS, WORSE_THAN_3

UNIDENTIFIED_WORD = codes.WORDS[codes.Word.UNIDENTIFIED]
QUANTITIES = ("natural_frequency", "damping_ratio", "period", "time_to_half", "time_to_double", "time_constant")
EXACT_KEYS = ("count", "eigenvalues", *QUANTITIES)  # what the reports read of a mode's characteristics


def analysis_failure(sa, k: int) -> str | None:
    """Why checked row k is a failed grid point (physics.stack.StackAnalysis.failure, in the words of
    physics.failure), None when it is not."""
    failure = sa.failure(k)
    return None if failure is None else str(failure)


class _LazyView:
    """Row i's physics.analysis.ConditionAnalysis, built only when a message reads it (most do not)."""

    __slots__ = ("_analysis", "_i", "_view")

    def __init__(self, analysis, i: int):
        self._analysis, self._i, self._view = analysis, i, None

    def __getattr__(self, name):
        if self._view is None:
            self._view = self._analysis.view(self._i)
        return getattr(self._view, name)


class GridColumns:
    """``rows`` (n, k) grid points at the swept paths ``names`` of condition ``base``; ``problems`` point ->
    why it is not a valid flight condition; ``checked`` the batch.CheckedChunk of the valid points (None when
    there is none), ``index`` the point of each checked row."""

    def __init__(
        self,
        base: str,
        names: tuple,
        rows: np.ndarray,
        problems: dict,
        checked,
        index: np.ndarray,
        min_probability: float,
    ):
        self.base, self.names, self.rows, self.min_probability = base, tuple(names), rows, min_probability
        self.row = np.full(len(rows), -1, np.intp)  # the checked row of each point, -1 for none
        self.problems = dict(problems)
        self.checks: list = []  # every rule's rules.base.Verdicts, by checked row
        self._tables: list = []
        self._checked: Any = None
        self._again: tuple | None = None  # (stack, config, grading) to check the chunk again
        if checked is not None:
            self.row[index] = np.arange(len(index))
            sa = checked.analysis
            for k in sorted({*sa.errors, *sa.non_finite}):
                self.row[index[k]] = -1
                self.problems[int(index[k])] = analysis_failure(sa, k)
            self.checks = reported(checked.verdicts)
            self._tables = _mode_tables(sa)
            self._again = (sa.stack, checked.config, checked.grading)
            self._checked = checked  # kept until release(): the points read before it are built without a new check
        self.ok = self.row >= 0  # points with modes and checks
        self._verdicts: list | None = None
        self._levels: list | None = None
        self._modes: dict | None = None

    def __len__(self) -> int:
        return len(self.rows)

    # -- arrays ------------------------------------------------------------------------------------------------

    @property
    def rule_ids(self) -> list[str]:
        """The rules checked at these points, in the configuration's order ([] when no point was checked)."""
        if not self.ok.any():
            return []
        return [v.rule_id for v in self.checks]

    def verdicts(self) -> list:
        """Per rule (rule id, passed (n,) int8, value (n,), margin (n,), margin unit (n,) list): the rule's
        final verdict at every point; NOT_EVALUATED and NaN at a point without checks."""
        if self._verdicts is not None:
            return self._verdicts
        out: list = []
        self._verdicts = out
        if not self.rule_ids:
            return out
        take = np.where(self.ok, self.row, 0)
        for v in self.checks:
            passed = np.where(self.ok, v.passed[take], NOT_EVALUATED).astype(np.int8)
            value, margin = (np.where(self.ok, x[take], np.nan) for x in (v.value, v.margin))
            units = [v.units[u] for u in v.margin_unit[take].tolist()]
            out.append((v.rule_id, passed, value, margin, units))
        return out

    def failed(self) -> np.ndarray:
        """(n, rules) bool: the rule fails at the point."""
        verdicts = self.verdicts()
        if not verdicts:
            return np.zeros((len(self), 0), bool)
        return np.stack([v[1] == FAIL for v in verdicts], axis=1)

    def passed(self) -> np.ndarray:
        """(n,) bool: a valid point at which no check fails (PointResult.passed without uncertainty)."""
        return self.ok & ~self.failed().any(axis=1)

    def levels(self) -> list:
        """Per point the worst Level of its graded checks (engine.ConditionResult.level), None where none."""
        if self._levels is not None:
            return self._levels
        out: list = [None] * len(self)
        self._levels = out
        if not self.rule_ids:
            return out
        take = np.where(self.ok, self.row, 0)
        level = np.stack([v.level[take].astype(np.int64) for v in self.checks], axis=1)
        failed_without = np.stack([(v.passed[take] == FAIL) & (v.level[take] == 0) for v in self.checks], axis=1).any(
            axis=1
        )
        graded = self.ok & (level > 0).any(axis=1)
        worst = np.where(failed_without, WORSE_THAN_3, level.max(axis=1))
        for i in np.flatnonzero(graded).tolist():
            out[i] = int(worst[i])
        return out

    def failed_rules(self) -> list[list[str]]:
        """Per point the rules that fail there, in the configuration's order."""
        failed = self.failed()
        rules = self.rule_ids
        out: list[list[str]] = [[] for _ in range(len(self))]
        for i, j in zip(*np.nonzero(failed), strict=True):
            out[int(i)].append(rules[int(j)])
        return out

    def point_names(self) -> list[str]:
        """envelope.grid.point_name of every point, each axis's value written once per distinct value."""
        if len(self) == 0 or not self.names:
            return [point_name(self.base, self.names, row) for row in self.rows]
        words = []
        for name, column in zip(self.names, self.rows.T, strict=True):
            written = {float(v): point_name("", (name,), (v,))[1:] for v in np.unique(column).tolist()}
            words.append([written[v] for v in column.tolist()])
        return [" ".join(parts) for parts in zip([self.base] * len(self), *words, strict=True)]

    def mode_columns(self) -> dict:
        """Mode name -> (keyed (n,) bool: the point reports the mode; has (n,) bool: it has exact roots;
        characteristics arrays by checked row (physics.characteristics.characteristics_stack) or None;
        identification (n,) list of words), in the order the points report their modes."""
        if self._modes is not None:
            return self._modes
        out: dict = {}
        self._modes = out
        take = np.where(self.ok, self.row, 0)
        for table in self._tables:
            present = self.ok & table.present[take]
            lost = table.unidentified[take]
            found_at = table.found[take] & ~lost[:, None]
            word_at = table.word[take]
            for name in table.names + EXTRA_MODE_NAMES:
                code = codes.MODE_NAMES.index(name)
                keyed = present & found_at[:, code] if name in EXTRA_MODE_NAMES else present
                if not keyed.any():
                    continue
                chars = table.exact[name]
                has = keyed & found_at[:, code] & (chars["count"][take] > 0)
                word = [
                    codes.WORDS[w] if w != codes.Word.NONE and not lo else UNIDENTIFIED_WORD
                    for w, lo in zip(word_at[:, code].tolist(), lost.tolist(), strict=True)
                ]
                out[name] = (keyed, has, chars, word)
        return out

    def worst_points(self) -> dict:
        """rule -> (key, point) of the least nominal margin (a failure without a margin: -inf; the first point of
        equal keys), rules in the order first judged (envelope.results.PointList.worst_points). A check not
        evaluated, or one that passes without a margin, is not judged."""
        found = []
        for position, (rule, passed, _, margin, _) in enumerate(self.verdicts()):
            judged = (passed != NOT_EVALUATED) & ~(np.isnan(margin) & (passed != FAIL))
            if not judged.any():
                continue
            where = np.flatnonzero(judged)
            key = np.where(np.isnan(margin[where]), -np.inf, margin[where])
            k = int(np.argmin(key))  # the first of equal keys
            found.append((int(where[0]), position, rule, float(key[k]), int(where[k])))
        return {rule: (key, i) for _, _, rule, key, i in sorted(found)}

    # -- one point as an object --------------------------------------------------------------------------------

    def _checked_again(self):
        """The chunk checked again (batch.check_chunks, as envelope.run first checked it), kept until release()."""
        if self._checked is None:
            from stabcheck import batch

            assert self._again is not None  # a point with checks comes from a checked chunk
            stack, config, grading = self._again
            (self._checked,) = batch.check_chunks(stack, config, grading, chunk=stack.n)
        return self._checked

    def release(self) -> None:
        """Drop the chunk checked again for ``point`` (Points releases each part once it has been read)."""
        self._checked = None

    def point(self, i: int) -> PointResult:
        """Grid point i as a PointResult (its checks' messages written now)."""
        row = self.rows[i]
        values = {n: float(v) for n, v in zip(self.names, row, strict=True)}
        name = point_name(self.base, self.names, row)
        k = int(self.row[i])
        if k < 0:
            return PointResult(name, values, problem=self.problems[i], min_probability=self.min_probability)
        checked = self._checked_again()
        sa = checked.analysis
        checks = tuple(checks_of(checked.verdicts, k, _LazyView(sa, k), checked.config, checked.grading.row(k)))
        return PointResult(
            name,
            values,
            _record_modes(sa, self._tables, k),
            checks,
            self.levels()[i],
            min_probability=self.min_probability,
        )


@dataclass(frozen=True, slots=True)
class _Naming:
    """One analysed motion of a checked chunk, by row: ``present``, mode ``found`` (n, codes) and identification
    ``word`` (n, codes) codes, ``unidentified``, and each of its modes' exact characteristics (count,
    eigenvalues and the quantities of characteristics_row): what physics.identification.readings._assignment_of and
    physics.stack.characteristics_of read of a row, as arrays."""

    names: tuple
    present: np.ndarray
    found: np.ndarray
    word: np.ndarray
    unidentified: np.ndarray
    exact: dict


def _mode_tables(sa) -> list[_Naming]:
    """The _Naming of each analysed motion of a StackAnalysis."""
    out = []
    for motion_name in MOTIONS:
        motion = sa.motions.get(motion_name)
        if motion is None:
            continue
        a = motion.assignment
        own = (*codes.BASE[motion_name], codes.COUPLED_CODE[motion_name])
        found = np.zeros((sa.n, len(codes.MODE_NAMES)), bool)
        for code in own:
            found[:, code] = (a.mode == code).any(axis=1)
        names = MODES_OF[motion_name]
        exact = {codes.MODE_NAMES[code]: {k: motion.exact[code][k] for k in EXACT_KEYS} for code in own}
        out.append(
            _Naming(
                names, motion.present.copy(), found, np.asarray(a.word).astype(np.int8), a.unidentified.copy(), exact
            )
        )
    return out


def _record_modes(sa, tables: list[_Naming], i: int) -> dict:
    """Mode name -> PointMode of checked row i as the analysis view gives them (physics.analysis._mode_views:
    the motions in order, each motion's modes then the extra mode it found; exact characteristics where the
    mode has roots, identification word or "unidentified")."""
    out = {}
    for table in tables:
        if not table.present[i]:
            continue
        unidentified = bool(table.unidentified[i])
        has = [False] * len(codes.MODE_NAMES) if unidentified else table.found[i].tolist()
        words = table.word[i].tolist()
        for name in table.names + tuple(n for n in EXTRA_MODE_NAMES if has[codes.MODE_NAMES.index(n)]):
            code = codes.MODE_NAMES.index(name)
            word = words[code]
            identification = codes.WORDS[word] if word != codes.Word.NONE and not unidentified else UNIDENTIFIED_WORD
            out[name] = PointMode(characteristics_of(sa, name, i) if has[code] else None, identification)
    return out
