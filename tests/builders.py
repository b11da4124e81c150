"""Builders of analyses from chosen roots, for the MIL-F-8785C rule tests (not a test module).

Each helper makes the smallest ConditionAnalysis stand-in a rule reads: the
named mode with exact characteristics from chosen roots, the condition's
flight data, and a lateral motion marker.
"""

import math
from types import SimpleNamespace

from stabcheck import config
from stabcheck.physics.analysis import AsymptoticResult, ModeResult
from stabcheck.physics.characteristics import characteristics
from stabcheck.rules import REGISTRY
from stabcheck.rules.mil.levels import Grading


def pair(zeta: float, omega: float) -> list:
    """The two roots of s^2 + 2 zeta omega s + omega^2 (|zeta| < 1). [1/s]"""
    sigma, damped = -zeta * omega, omega * math.sqrt(1 - zeta * zeta)
    return [complex(sigma, damped), complex(sigma, -damped)]


def analysis(mode: str, roots, n_alpha: float = 10.0, phi_over_beta: float | None = 0.1):
    """An analysis holding one mode; n/alpha [g/rad] = CLa with rho = 2, V = S = m = g = 1."""
    shape = None
    if phi_over_beta is not None:
        shape = SimpleNamespace(ratios={"phi/beta": SimpleNamespace(magnitude=phi_over_beta, phase=0.0)})
    result = ModeResult(mode, characteristics(roots), AsymptoticResult(None), "normal", (0, 1), None, (), shape)
    condition = SimpleNamespace(
        rho=2.0, V=1.0, g=1.0, reference=SimpleNamespace(S=1.0), mass=SimpleNamespace(m=1.0), CLa=n_alpha
    )
    return SimpleNamespace(
        modes={mode: result}, condition=condition, lateral=SimpleNamespace(unidentified=()), longitudinal=None
    )


def run(rule_id: str, analysis, category: str = "B", aircraft_class: str = "I", required_level: int = 1):
    """One graded rule with its shipped options."""
    rule = REGISTRY[rule_id]
    options = config.defaults()["rules"][rule_id]
    return rule.evaluate(analysis, rule, options, Grading(aircraft_class, category, required_level))


def outside_level(limits, k: int, looser) -> int:
    """The Level just beyond the Level-k limit: the next Level whose limit is looser, else 4 (worse than 3)."""
    for j in range(k + 1, len(limits) + 1):
        if limits[j - 1] is None or looser(limits[j - 1], limits[k - 1]):
            return j
    return 4


def inside_level(limits, k: int) -> int:
    """The Level just inside the Level-k limit: the best Level sharing that limit (tables repeat limits)."""
    return min(j for j in range(1, k + 1) if limits[j - 1] == limits[k - 1])
