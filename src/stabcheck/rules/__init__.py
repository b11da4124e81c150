"""The rules and their profiles: an explicit registry, no discovery.

A rule is a ``Rule`` declaration (rules/base.py): id, mode, unit, source, summary,
its vectorised test ``evaluate_stack(inputs, rule, options, grading) -> Verdicts`` on N
conditions and the ``message`` of one row. The notes
rules are declarations in rules/notes.py; each MIL-F-8785C requirement is one
module of rules/mil/; the certification profiles' rules are in rules/certification.py.
Which rules a profile runs, and every rule's limits, are data (stabcheck/data/profiles.yaml,
read by stabcheck.config): a rule's limits live there only.

To add a rule: declare it (in rules/notes.py, or a module of its own listed in
``RULES`` below), give its options in profiles.yaml and list it in a profile.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

import numpy as np

from stabcheck import config as _config
from stabcheck.rules import ambiguity, certification, notes, safety
from stabcheck.rules.base import FAIL, NOT_EVALUATED, OMITTED, Check, Rule
from stabcheck.rules.mil import (
    dutch_roll,
    phugoid,
    roll_mode,
    roll_performance,
    roll_rate_oscillation,
    roll_spiral,
    short_period_damping,
    short_period_frequency,
    sideslip_excursion,
)
from stabcheck.rules.mil import spiral as mil_spiral
from stabcheck.rules.mil.levels import Grading, GradingStack

if TYPE_CHECKING:
    from stabcheck.rules.base import AnalysisView, Verdicts
    from stabcheck.rules.inputs import RuleInputs

RULES: tuple[Rule, ...] = (
    *notes.RULES,
    phugoid.RULE,
    short_period_damping.RULE,
    short_period_frequency.RULE,
    dutch_roll.RULE,
    roll_mode.RULE,
    mil_spiral.RULE,
    roll_spiral.RULE,
    roll_performance.RULE,
    roll_rate_oscillation.RULE,
    sideslip_excursion.RULE,
    *certification.RULES,
)
# The rules a configuration chooses (RULES), and the safety check (rules/safety.py), which every run adds.
REGISTRY: dict[str, Rule] = {rule.id: rule for rule in (*RULES, safety.RULE)}

__all__ = ["REGISTRY", "RULES", "Check", "Grading", "GradingStack", "Rule", "evaluate_rules", "needs", "reported"]


def evaluate_rules(inputs: RuleInputs, config: _config.Config, grading: GradingStack) -> list:
    """Every rule of ``config`` on N conditions (rules.inputs.RuleInputs), then the safety post-check of
    docs/physics.md §1.6 (rules/safety.py): one rules.base.Verdicts per rule, in the configuration's order,
    and last the safety check's, whatever the configuration enables.

    Where the naming of a motion has an ambiguous rival reading, each rule judges both readings
    (rules/ambiguity.py): the same verdict is the rule's verdict (the better-scored reading's value and
    margin); different verdicts fail, with the worse reading's value and margin."""
    verdicts = [
        ambiguity.judge(REGISTRY[rule_id], inputs, options, grading) for rule_id, options in config.rules.items()
    ]
    if inputs.controlled is not None:
        for v in verdicts:
            if v.rule.needs_controls:
                omit(v, ~inputs.controlled)
    return safety.enforce_safety(inputs, verdicts)


def omit(v: Verdicts, rows: np.ndarray) -> None:
    """Rows of a rule that needs control surfaces whose condition has none (rules.base.Rule.needs_controls): not
    evaluated and not reported (checks_of, reported)."""
    v.set(rows, passed=NOT_EVALUATED, value=np.nan, limit=np.nan, margin=np.nan, level=0, case=OMITTED)


def checks_of(verdicts: list, i: int, analysis: AnalysisView, config: _config.Config, grading: Grading) -> list[Check]:
    """The Check views of row ``i`` (messages written now); ``analysis`` is the row's ConditionAnalysis. The
    safety check is reported where it fails only."""
    return [
        v.check(i, analysis, config.rules.get(v.rule_id, {}), grading)
        for v in verdicts
        if (v.rule_id != safety.RULE.id or v.passed[i] == FAIL) and v.case[i] != OMITTED
    ]


def reported(verdicts: list) -> list:
    """The verdicts a report of these rows shows: every rule's but one omitted at every row (a rule that needs
    control surfaces, on conditions without any), and the safety check's where it fails at a row."""
    return [
        v
        for v in verdicts
        if (v.rule_id != safety.RULE.id or (v.passed == FAIL).any()) and not (v.case == OMITTED).all()
    ]


def needs(rule_ids: Iterable[str]) -> set:
    """The inputs (``class``, ``category``, ``CLa``) that the graded rules among ``rule_ids`` need."""
    return {item for rule_id in rule_ids for item in REGISTRY[rule_id].needs}
