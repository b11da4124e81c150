"""Each rule of profile `notes` (SPEC section 3), one case just inside and one just outside its limit."""

from __future__ import annotations

import math

import pytest

from stabcheck import config
from stabcheck.physics.analysis import AsymptoticResult, ConditionAnalysis, ModeResult
from stabcheck.physics.characteristics import characteristics
from stabcheck.rules import REGISTRY, run_profile

EPS = 1e-6


def analysis(nondimensional=None, **mode_roots):
    """A ConditionAnalysis holding only the given modes (roots in 1/s, None for unidentified)."""
    modes = {}
    for name, roots in mode_roots.items():
        exact = None if roots is None else characteristics(roots)
        modes[name] = ModeResult(
            name,
            exact,
            AsymptoticResult(None),
            "normal" if roots else "unidentified",
            note=None if roots else "lateral roots form 2 oscillatory pairs",
        )
    return ConditionAnalysis(None, 1.0, nondimensional or {}, {}, modes, None, None)


def verdict(rule_id, a):
    """One notes rule with its shipped limit."""
    rule = REGISTRY[rule_id]
    return rule.evaluate(a, rule, config.defaults()["rules"][rule_id], None)


def pair_with_period(period, sigma=-0.5):
    omega = 2 * math.pi / period
    return [complex(sigma, omega), complex(sigma, -omega)]


def test_notes_profile_has_the_eight_rules():
    assert tuple(config.defaults()["profiles"]["notes"]) == (
        "phugoid-stable",
        "short-period-stable",
        "short-period-period",
        "dutch-roll-not-divergent",
        "dutch-roll-period",
        "roll-damping",
        "roll-subsidence-stable",
        "spiral-time-to-double",
    )


@pytest.mark.parametrize("rule_id, mode", [("phugoid-stable", "phugoid"), ("short-period-stable", "short_period")])
def test_stable_rules_need_negative_real_part(rule_id, mode):
    assert verdict(rule_id, analysis(**{mode: [complex(-EPS, 0.1), complex(-EPS, -0.1)]})).passed is True
    neutral = verdict(rule_id, analysis(**{mode: [complex(0.0, 0.1), complex(0.0, -0.1)]}))
    assert neutral.passed is False
    unstable = verdict(rule_id, analysis(**{mode: [complex(EPS, 0.1), complex(EPS, -0.1)]}))
    assert unstable.passed is False and unstable.value == pytest.approx(EPS)
    assert "Re λ" in unstable.message and "≥ 0" in unstable.message


@pytest.mark.parametrize(
    "rule_id, mode", [("short-period-period", "short_period"), ("dutch-roll-period", "dutch_roll")]
)
def test_period_rules_at_125_s(rule_id, mode):
    inside = verdict(rule_id, analysis(**{mode: pair_with_period(1.25 + 1e-4)}))
    outside = verdict(rule_id, analysis(**{mode: pair_with_period(1.25 - 1e-4)}))
    assert inside.passed is True and outside.passed is False
    assert outside.message == "period 1.25 s < 1.25 s"  # 1.2499 s shown to 3 significant figures
    assert outside.value == pytest.approx(1.25 - 1e-4) and outside.limit == 1.25 and outside.unit == "s"


def test_period_message_shows_value_and_limit():
    check = verdict("short-period-period", analysis(short_period=pair_with_period(0.98)))
    assert check.message == "period 0.98 s < 1.25 s"


def test_non_oscillatory_short_period_passes_with_a_note():
    check = verdict("short-period-period", analysis(short_period=[-3.0, -0.5]))
    assert check.passed is True and "not oscillatory" in check.message and check.value is None


def test_dutch_roll_divergence():
    assert verdict("dutch-roll-not-divergent", analysis(dutch_roll=[complex(0.0, 1), complex(0.0, -1)])).passed
    check = verdict("dutch-roll-not-divergent", analysis(dutch_roll=[complex(EPS, 1), complex(EPS, -1)]))
    assert check.passed is False and "> 0" in check.message


def test_roll_damping_on_nondimensional_lp():
    assert verdict("roll-damping", analysis({"lp": -EPS})).passed is True
    assert verdict("roll-damping", analysis({"lp": 0.0})).passed is False
    assert verdict("roll-damping", analysis({"lp": EPS})).passed is False


def test_roll_subsidence_sign():
    assert verdict("roll-subsidence-stable", analysis(roll_subsidence=[-EPS])).passed is True
    assert verdict("roll-subsidence-stable", analysis(roll_subsidence=[EPS])).passed is False


def test_spiral_time_to_double_at_20_s():
    sigma_at_limit = math.log(2) / 20.0
    assert verdict("spiral-time-to-double", analysis(spiral=[sigma_at_limit * (1 - 1e-6)])).passed is True
    check = verdict("spiral-time-to-double", analysis(spiral=[sigma_at_limit * (1 + 1e-6)]))
    assert check.passed is False and check.value == pytest.approx(20.0, rel=1e-5)
    assert check.message == "time to double 20 s < 20 s"
    stable = verdict("spiral-time-to-double", analysis(spiral=[-0.01]))
    assert stable.passed is True and "stable" in stable.message


def test_unidentified_mode_fails_with_the_reason():
    check = verdict("dutch-roll-not-divergent", analysis(dutch_roll=None))
    assert check.passed is False
    assert "not identified" in check.message and "2 oscillatory pairs" in check.message


def test_absent_motion_is_not_evaluated():
    checks = run_profile(analysis(phugoid=[complex(-0.01, 0.1), complex(-0.01, -0.1)]))
    lateral = [c for c in checks if c.rule.startswith(("dutch", "roll", "spiral"))]
    assert lateral and all(c.passed is None for c in lateral)
    assert all("not evaluated" in c.message for c in lateral)


def test_limits_override():
    a = analysis(short_period=pair_with_period(1.5))
    default = {c.rule: c for c in run_profile(a)}["short-period-period"]
    stricter = config.merge({"rules": {"short-period-period": {"limit": 2.0}}})
    strict = {c.rule: c for c in run_profile(a, stricter)}["short-period-period"]
    assert default.passed is True and strict.passed is False and strict.limit == 2.0
