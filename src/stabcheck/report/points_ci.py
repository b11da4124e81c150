"""What the CI formats say about a swept or uncertain condition (docs/envelopes.md §5): why a rule fails at a grid
point.

``rule_outcomes(point)`` gives, per rule judged at the point, (passed, message): the nominal check's
message, then "P(pass) 0.93 < 0.95 (930 of 1000 samples)" when the probability is too low, then the
worst case ("worst case margin -0.00045 1/s at coefficients.Cnb=0.0911 ..., found by search") when it
failed. github.py annotates each failing (point, rule); junit.py writes one test case per rule per point.
"""

from __future__ import annotations

from stabcheck.envelope.results import ALL_RULES
from stabcheck.report.numbers import margin_text, shown


def values_text(values: dict) -> str:
    return " ".join(f"{k}={shown(v, 'g')}" for k, v in values.items())


def rule_outcomes(point) -> dict:
    """rule -> (passed: bool | None, message) at one grid point; a point that is not valid fails as "point"."""
    if point.problem is not None:
        return {"point": (False, f"not a valid flight condition: {point.problem}")}
    out = {}
    for check in point.checks:
        passed, parts = check.passed, [check.message]
        probability = point.probability.get(check.rule)
        if probability is not None and probability.p is not None:
            p, low, high = probability.interval
            below = p < point.min_probability
            parts.append(
                f"P(pass) {shown(p, '.4g')} [{shown(low, '.4g')}, {shown(high, '.4g')}] of {probability.n} samples"
                + (f" < {shown(point.min_probability, 'g')}" if below else "")
            )
            if below:
                passed = False
        worst = point.worst.get(check.rule)
        if worst is not None:
            margin = (
                "none (fails without a margin)"
                if worst.margin is None
                else margin_text(worst.margin, worst.margin_unit, worst.value, worst.limit, worst.unit)
            )
            parts.append(f"worst case margin {margin} at {values_text(worst.values)}, found by {worst.found_by}")
            if worst.failed:
                passed = False
        out[check.rule] = (passed, "; ".join(parts))
    return out


def all_text(point) -> str:
    probability = point.probability.get(ALL_RULES)
    return "" if probability is None or probability.p is None else f"P(all rules pass) {shown(probability.p, '.4g')}"
