"""The Rule declaration, what every rule returns (Check), and what rules share, on stacks of conditions.

A rule judges N conditions at once: ``evaluate_stack(inputs, rule, options, grading) -> Verdicts``
reads the arrays of rules.inputs.RuleInputs and returns per-condition arrays (passed, value,
limit, margin, Level, and a ``case`` code saying which message applies); ``message(verdicts, i,
analysis, options, grading)`` writes the message of one row, only when a report asks for it. A single
condition is a stack of one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

import numpy as np

from stabcheck.numbers import optional_float
from stabcheck.vocabulary import (
    LABEL,
    MOTION_OF,
    PHUGOID,
    ROLL_SPIRAL,
    ROLL_SUBSIDENCE,
    SHORT_PERIOD,
    SPIRAL,
    THIRD_OSCILLATORY,
)

if TYPE_CHECKING:
    from stabcheck.rules.inputs import RuleInputs
    from stabcheck.rules.mil.levels import Grading


class AnalysisView(Protocol):
    """What a message reads of a condition's physics.analysis.ConditionAnalysis (a view that builds it when first
    read will do)."""

    @property
    def modes(self) -> dict: ...


# Case codes every rule shares (rule-specific cases are >= 0).
ABSENT = -1  # the motion is absent from the file: not evaluated
NOT_FOUND = -2  # the mode could not be identified: fails
AMBIGUOUS = -3  # the mode could not be separated from another: fails
OMITTED = -4  # a rule that needs control surfaces, on a condition without any: not reported at all
# passed codes
PASS, FAIL, NOT_EVALUATED = 1, 0, -1


@dataclass(frozen=True, slots=True)
class Rule:
    """A rule's declarative head and its vectorised test.

    ``id`` as in profiles.yaml; ``mode`` the mode it judges (vocabulary mode name, None for a
    derivative rule); ``unit`` of its value; ``source`` the paragraph it comes from; ``summary`` one
    line for people; ``evaluate_stack`` the test on N conditions and ``message`` the text of one row;
    ``graded`` rules report a MIL-F-8785C Level and ``needs`` the inputs they need (``class``,
    ``category``, ``CLa``); ``details(verdicts, i)`` (name, value) pairs a check adds to its JSON.
    ``needs_controls``: the rule simulates a control input, so a condition with no control surface at all (no
    ``controls`` block and none from AVL) does not get the rule (rules.evaluate_rules, case OMITTED: no row in
    its report), and the file is checked exactly as before control inputs existed.
    Limits are never here: they are options in data/profiles.yaml.
    """

    id: str
    mode: str | None
    unit: str
    source: str
    summary: str
    evaluate_stack: Callable
    message: Callable
    graded: bool = False
    needs: tuple = ()
    details: Callable | None = None
    needs_controls: bool = False


@dataclass(frozen=True, slots=True)
class Check:
    """One rule's verdict on one flight condition.

    ``passed`` is None when the rule was not evaluated (its motion is absent from
    the file); ``value`` and ``limit`` are in ``unit``; ``message`` shows both;
    ``margin`` is the signed distance from the boundary in ``margin_unit``, positive
    when passing (docs/rules.md §6); ``level`` the MIL-F-8785C Level of a graded rule;
    ``details`` (name, value) pairs of inputs the rule derived, each a key of the JSON check
    (e.g. ("n_alpha_source", "Zw")).
    """

    rule: str
    passed: bool | None
    value: float | None
    limit: float | None
    unit: str
    message: str
    mode: str | None = None
    source: str = ""
    level: int | None = None
    margin: float | None = None
    margin_unit: str | None = None
    details: tuple = ()


@dataclass
class Verdicts:
    """One rule on N conditions, as arrays.

    ``passed`` (N,) PASS, FAIL or NOT_EVALUATED; ``value``, ``limit``, ``margin`` (N,) float, NaN for
    none; ``level`` (N,) int, 0 for none; ``case`` (N,) the message case; ``unit`` and ``margin_unit``
    (N,) indices into ``units``; ``extra`` named (N,) arrays the message reads; ``suffixes`` the safety
    post-check's additions: (mask (N,), an object whose ``text(i)`` says why).
    """

    rule_id: str
    passed: np.ndarray
    value: np.ndarray
    limit: np.ndarray
    margin: np.ndarray
    level: np.ndarray
    case: np.ndarray
    unit: np.ndarray
    margin_unit: np.ndarray
    units: list
    extra: dict = field(default_factory=dict)
    suffixes: list = field(default_factory=list)
    base: Verdicts | None = None

    @property
    def rule(self) -> Rule:
        from stabcheck.rules import REGISTRY

        return REGISTRY[self.rule_id]

    def before_changes(self) -> None:
        """Keep the rule's own verdicts (what its messages describe) before a post-check changes them."""
        if self.base is None:
            self.base = Verdicts(
                self.rule_id,
                self.passed.copy(),
                self.value.copy(),
                self.limit.copy(),
                self.margin.copy(),
                self.level.copy(),
                self.case,
                self.unit.copy(),
                self.margin_unit.copy(),
                self.units,
                self.extra,
            )

    @classmethod
    def empty(cls, rule: Rule, n: int) -> Verdicts:
        units = [rule.unit, None]
        return cls(
            rule.id,
            np.full(n, NOT_EVALUATED, np.int8),
            np.full(n, np.nan),
            np.full(n, np.nan),
            np.full(n, np.nan),
            np.zeros(n, np.int8),
            np.full(n, ABSENT, np.int8),
            np.zeros(n, np.int8),
            np.ones(n, np.int8),
            units,
        )

    def code(self, unit: str | None) -> int:
        """The index of ``unit`` in ``units`` (added when new)."""
        if unit not in self.units:
            self.units.append(unit)
        return self.units.index(unit)

    def set(
        self,
        mask: np.ndarray,
        passed: np.ndarray | float | None = None,
        value: np.ndarray | float | None = None,
        limit: np.ndarray | float | None = None,
        margin: np.ndarray | float | None = None,
        level: np.ndarray | float | None = None,
        case: np.ndarray | float | None = None,
        unit: str | None = "",
        margin_unit: str | None = "",
    ) -> None:
        """Fill the rows of ``mask`` (arrays or scalars; an omitted field is left as it is)."""
        mask = np.asarray(mask, bool)
        for name, x in (
            ("passed", passed),
            ("value", value),
            ("limit", limit),
            ("margin", margin),
            ("level", level),
            ("case", case),
        ):
            if x is not None:
                target = getattr(self, name)
                target[mask] = np.broadcast_to(x, target.shape)[mask]
        if unit != "":
            self.unit[mask] = self.code(unit)
        if margin_unit != "":
            self.margin_unit[mask] = self.code(margin_unit)

    @property
    def n(self) -> int:
        return len(self.passed)

    def check(self, i: int, analysis: AnalysisView, options: dict, grading: Grading) -> Check:
        """The Check view of row i, its message written now (``analysis``: the row's ConditionAnalysis)."""
        case = int(self.case[i])
        rule = self.rule
        if case < 0:
            message = shared_message(rule, case, analysis)
        else:
            message = rule.message(self.base or self, i, analysis, options, grading)
        for mask, why in self.suffixes:
            if mask[i]:
                message += f"; but {why.text(i)}"
        passed = {PASS: True, FAIL: False}.get(int(self.passed[i]))
        level = int(self.level[i]) or None
        details = () if rule.details is None or case < 0 else rule.details(self.base or self, i)
        return Check(
            rule.id,
            passed,
            optional_float(self.value[i]),
            optional_float(self.limit[i]),
            self.units[self.unit[i]],
            message,
            rule.mode,
            rule.source,
            level,
            optional_float(self.margin[i]),
            self.units[self.margin_unit[i]],
            details,
        )


def shared_message(rule: Rule, case: int, analysis: AnalysisView) -> str:
    """The messages of the shared cases: motion absent, mode not identified, mode ambiguous."""
    mode = rule.mode
    if case == ABSENT:
        motion = "lateral" if mode is None else MOTION_OF[mode]
        return f"not evaluated: the file gives no {motion} derivatives"
    assert mode is not None  # only rules that judge a mode find it missing
    result = analysis.modes.get(mode)  # None: a mode only the rival reading has (rules/ambiguity.py)
    note = None if result is None else result.note
    if case == NOT_FOUND:
        return f"{LABEL[mode]} not identified: {note or 'the roots could not be assigned'}"
    return f"{LABEL[mode]} not identified: {note or 'ambiguous roots'}"


def select(mask: np.ndarray, a: dict, b: dict) -> dict:
    """Characteristics arrays of ``a`` where ``mask``, else of ``b``."""
    out = {}
    for k, x in b.items():
        m = np.asarray(mask).reshape((-1,) + (1,) * (np.ndim(x) - 1))
        out[k] = np.where(m, a[k], x)
    return out


def find_mode(inputs: RuleInputs, rule: Rule, limit: float = np.nan) -> tuple[Verdicts, np.ndarray, dict, np.ndarray]:
    """The rows where the rule can judge its mode, the judged mode's characteristics, and whether it is the
    coupled roll-spiral pair (docs/physics.md §1.6: the roll and spiral rules judge the pair when the two have joined).

    Returns (verdicts with the shared cases filled: a motion absent gives ``passed`` NOT_EVALUATED, a mode
    not identified or ambiguous a failing row; ok (N,) bool; chars; coupled (N,) bool).
    """
    mode = inputs.modes[rule.mode]
    v = Verdicts.empty(rule, inputs.n)
    coupled = np.zeros(inputs.n, bool)
    chars = mode.chars
    if rule.mode in (ROLL_SUBSIDENCE, SPIRAL):
        pair = inputs.modes[ROLL_SPIRAL]
        coupled = pair.found & ~pair.ambiguous & ~mode.found
        chars = select(coupled, pair.chars, mode.chars)
    absent = ~mode.present & ~coupled
    not_found = ~absent & ~mode.found & ~coupled
    ambiguous = ~absent & ~not_found & ~coupled & mode.ambiguous
    v.set(absent, limit=limit)
    v.set(not_found, passed=FAIL, limit=limit, case=NOT_FOUND)
    v.set(ambiguous, passed=FAIL, limit=limit, case=AMBIGUOUS)
    return v, ~(absent | not_found | ambiguous), chars, coupled


def stability_margin(inputs: RuleInputs, rule: Rule, chars: dict, coupled: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The largest Re(lambda) [1/s] of the judged mode, or of the third oscillatory mode that took one of its
    roots when that one is larger; and the message suffix code: 0 none, 1 roll-spiral pair, 2 third mode.

    A divergent third oscillatory pair fails phugoid-stable and short-period-stable (docs/physics.md §1.6).
    """
    sigma = chars["sigma"]
    suffix = np.where(coupled, 1, 0)
    if rule.mode in (PHUGOID, SHORT_PERIOD):
        third = inputs.modes[THIRD_OSCILLATORY]
        take = third.found & (third.chars["sigma"] >= sigma)
        sigma = np.where(take, third.chars["sigma"], sigma)
        suffix = np.where(take, 2, suffix)
    return sigma, suffix


SUFFIX = ("", " (roll–spiral oscillation present: judged on the coupled pair)", " (third oscillatory mode)")


def frequency_and_damping(chars: dict) -> tuple[np.ndarray, np.ndarray]:
    """omega_n [rad/s] and zeta [-] of a second-order mode, from a pair or from two real roots (arrays).

    Two real roots l1, l2 of one sign are the factors of s^2 + 2 zeta omega_n s +
    omega_n^2: omega_n = (l1 l2)^(1/2), zeta = -(l1 + l2) / (2 omega_n) (|zeta| >= 1).
    NaN for a single root or two roots of opposite sign (no such form).
    """
    e = chars["eigenvalues"]
    r0, r1 = e[:, 0].real, e[:, 1].real
    with np.errstate(all="ignore"):
        product = r0 * r1
        two = (chars["count"] == 2) & (product > 0)
        omega = np.sqrt(np.where(two, product, np.nan))
        zeta = -(r0 + r1) / (2 * omega)
    oscillatory = chars["oscillatory"]
    return (
        np.where(oscillatory, chars["natural_frequency"], np.where(two, omega, np.nan)),
        np.where(oscillatory, chars["damping_ratio"], np.where(two, zeta, np.nan)),
    )
