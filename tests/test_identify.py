"""Mode identification (SPEC section 1.6): every root named once, never mislabelled.

Aircraft are the Navion of shared/reference/navion-nelson.yaml (Nelson 1998) with
one coefficient changed; the named pattern files live in tests/data/patterns/.
"""

from __future__ import annotations

import itertools
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from stabcheck.engine import check_conditions
from stabcheck.io.aircraft_file import load_text
from stabcheck.physics.analysis import analyse
from stabcheck.physics.characteristics import is_real
from stabcheck.physics.identification import MODE_NAMES, identify_lateral
from stabcheck.physics.identification.content import CONTENT_WINDOWS, content_fractions
from stabcheck.physics.shapes import lateral_scales, longitudinal_scales
from tests.conftest import nonempty

PATTERNS = Path(__file__).parent / "data" / "patterns"
NAVION = (PATTERNS / "split-phugoid.yaml").read_text().replace("      Cmu: -0.2\n", "")
LONGITUDINAL = ("phugoid", "short_period", "third_oscillatory")


def navion(**coefficients):
    """The Navion condition with the given coefficients replaced or added."""
    text = NAVION
    for key, value in coefficients.items():
        if re.search(rf"\n\s+{key}: ", text):
            text = re.sub(rf"(\n\s+{key}: )[-0-9.e]+", rf"\g<1>{value}", text)
        else:
            text = text.replace("    coefficients:\n", f"    coefficients:\n      {key}: {value}\n")
    return analyse(load_text(text).conditions[0])


def labels(analysis, motion: str) -> dict:
    """Root index -> mode name, for one motion; asserts every root is named at most once."""
    out = {}
    for name, mode in analysis.modes.items():
        if (name in LONGITUDINAL) == (motion == "longitudinal"):
            for i in mode.indices:
                assert i not in out, f"root {i} named twice: {out[i]} and {name}"
                out[i] = name
    return out


def accounted_once(analysis, motion: str):
    result = analysis.longitudinal if motion == "longitudinal" else analysis.lateral
    named = labels(analysis, motion)
    assert sorted(list(named) + list(result.unidentified)) == [0, 1, 2, 3]


def pattern(roots) -> tuple:
    return tuple(sorted(bool(is_real(z)) for z in roots))


def followed(previous_roots, roots) -> tuple:
    """For each root, the index of the previous step's root it continues (least total distance)."""
    return min(
        itertools.permutations(range(4)),
        key=lambda order: sum(abs(roots[i] - previous_roots[order[i]]) for i in range(4)),
    )


PATTERN_FILES = nonempty(
    sorted(p for p in PATTERNS.glob("*.yaml") if not p.name.endswith(".expected.yaml")), "pattern files"
)


@pytest.mark.parametrize("path", PATTERN_FILES, ids=lambda p: p.stem)
def test_pattern_files_give_their_labels_and_checks(path):
    expected = yaml.safe_load(path.with_name(path.stem + ".expected.yaml").read_text())
    analysis = analyse(load_text(path.read_text(), str(path)).conditions[0])
    assert {n: m.identification for n, m in analysis.modes.items()} == expected["identification"]
    assert {n: len(m.indices) for n, m in analysis.modes.items()} == expected["roots"]
    assert sorted(n for n, m in analysis.modes.items() if m.ambiguous) == expected["ambiguous"]
    assert {c.rule: c.passed for c in check_conditions([analysis.condition])[0].checks} == expected["checks"]
    for motion in ("longitudinal", "lateral"):
        accounted_once(analysis, motion)


def test_a_divergent_mode_never_passes_in_the_pattern_files():
    for path in nonempty(PATTERNS.glob("*.yaml"), "pattern files"):
        if path.name.endswith(".expected.yaml"):
            continue
        analysis = analyse(load_text(path.read_text()).conditions[0])
        checks = {c.mode: c for c in check_conditions([analysis.condition])[0].checks if c.rule.endswith("stable")}
        for name, mode in analysis.modes.items():
            if mode.exact is not None and mode.exact.max_real_part > 0 and name in checks:
                assert checks[name].passed is False, (path.name, name)


SWEEPS = [
    ("Cma", np.concatenate([np.linspace(-0.683, -0.17, 6), np.linspace(-0.15, 0.25, 41)]), "longitudinal"),
    ("Cmq", np.linspace(-9.96, -500, 25), "longitudinal"),
    ("Cmu", np.linspace(0.0, -0.3, 25), "longitudinal"),
    ("Cnb", np.linspace(0.0701, -0.3, 38), "lateral"),
    ("Clp", np.linspace(-0.41, 0.2, 62), "lateral"),
]


@pytest.mark.parametrize("key, values, motion", SWEEPS, ids=[s[0] for s in SWEEPS])
def test_labels_change_only_where_the_root_pattern_changes(key, values, motion):
    previous = None
    for value in values:
        analysis = navion(**{key: round(float(value), 6)})
        accounted_once(analysis, motion)
        result = analysis.longitudinal if motion == "longitudinal" else analysis.lateral
        doubtful = bool(result.unidentified) or any(
            m.ambiguous for n, m in analysis.modes.items() if (n in LONGITUDINAL) == (motion == "longitudinal")
        )
        current = (pattern(result.roots), result.roots, labels(analysis, motion), doubtful)
        if previous is not None and previous[0] == current[0] and not (previous[3] or current[3]):
            order = followed(previous[1], current[1])
            for i in range(4):
                assert current[2].get(i) == previous[2].get(order[i]), f"{key} = {value}: label changed, same pattern"
        previous = current


@pytest.mark.slow
def test_sweeps_pass_through_every_named_pattern():
    seen = set()
    for key, values, _motion in SWEEPS:
        for value in values:
            seen |= {m.identification for m in navion(**{key: round(float(value), 6)}).modes.values()}
    assert {"normal", "split", "overdamped", "third-oscillatory", "divergent", "roll-spiral"} <= seen


def test_generated_aircraft_roots_named_once_and_in_content_order():
    """Random but physical Navion-like derivative sets (stable damping, signs of Table 4.4).

    Content weighs in the scored method; it must never put two modes in the wrong order by a wide
    margin (a short-period root with much more speed than a phugoid root, a roll root with much
    more sideslip than the Dutch roll) when another reading exists."""
    rng = np.random.default_rng(8785)
    for _ in range(60):
        draw = {
            "Cma": rng.uniform(-1.5, 0.1),
            "Cmq": rng.uniform(-40, -2),
            "Cmadot": rng.uniform(-10, 0),
            "CLa": rng.uniform(3, 6),
            "CYb": rng.uniform(-1.2, -0.2),
            "Clb": rng.uniform(-0.2, 0.02),
            "Cnb": rng.uniform(-0.02, 0.2),
            "Clp": rng.uniform(-0.8, -0.05),
            "Cnr": rng.uniform(-0.5, -0.02),
            "Clr": rng.uniform(0, 0.3),
            "Cnp": rng.uniform(-0.1, 0.02),
        }
        analysis = navion(**{k: round(v, 5) for k, v in draw.items()})
        scaling = (("longitudinal", longitudinal_scales(176.0, 5.7)), ("lateral", lateral_scales(176.0, 33.4)))
        for motion, scales in scaling:
            accounted_once(analysis, motion)
            result = analysis.longitudinal if motion == "longitudinal" else analysis.lateral
            named = labels(analysis, motion)
            assert not result.unidentified, draw
            fractions = {i: content_fractions(result.vectors[:, i] * scales, motion) for i in named}
            if motion == "longitudinal":
                ph = [fractions[i]["speed"] for i, n in named.items() if n == "phugoid"]
                sp = [fractions[i]["speed"] for i, n in named.items() if n == "short_period"]
                assert not (ph and sp) or max(sp) < min(ph) + 0.5, (draw, ph, sp)
            else:
                dr = [fractions[i]["sideslip"] for i, n in named.items() if n == "dutch_roll"]
                other = [fractions[i]["sideslip"] for i, n in named.items() if n != "dutch_roll"]
                assert not (dr and other) or max(other) < min(dr) + 0.5, (draw, dr, other)
    assert set(CONTENT_WINDOWS) <= set(range(len(MODE_NAMES)))


def test_four_real_lateral_roots_with_dutch_roll_content_are_an_overdamped_dutch_roll():
    # Synthetic eigenvectors (beta, p b/2V, r b/2V, phi), unit scales: sideslip-heavy for the two
    # middle roots, roll-rate-heavy for the fast root, yaw-and-bank for the slow one.
    roots = np.array([-6.0, -2.0, -0.9, -0.01], complex)
    vectors = np.array([[0.02, 1.0, 1.0, 0.01], [1.0, 0.3, 0.2, 0.001], [0.04, 0.8, 0.7, 0.05], [0.2, 0.5, 0.4, 1.0]])
    asymptotic = {"dutch_roll": [-1.8, -1.0], "roll_subsidence": [-5.0], "spiral": [-0.012]}
    result = identify_lateral(roots, vectors, asymptotic, np.ones(4))
    assert result.modes == {"dutch_roll": (1, 2), "roll_subsidence": (0,), "spiral": (3,)}
    assert result.identification["dutch_roll"] == "overdamped"


def test_content_weighs_but_does_not_veto_the_only_reading():
    # SPEC 1.6 completeness: one pair and two stable real roots are always named, even when the fast
    # root carries the sideslip (the old veto left all four unidentified). The pair is the Dutch roll,
    # the fast root the roll, the slow one the spiral: the roots match the asymptotic roots closely.
    roots = np.array([-0.5 + 2j, -0.5 - 2j, -6.0, -0.01], complex)
    vectors = np.array([[1.0, 1.0, 1.0, 0.01], [0.3, 0.3, 0.02, 0.001], [0.8, 0.8, 0.01, 0.05], [0.5, 0.5, 0.05, 1.0]])
    asymptotic = {"dutch_roll": [2j, -2j], "roll_subsidence": [-5.0], "spiral": [-0.012]}
    result = identify_lateral(roots, vectors, asymptotic, np.ones(4))
    assert result.unidentified == ()
    assert result.modes == {"dutch_roll": (0, 1), "roll_subsidence": (2,), "spiral": (3,)}


def test_mode_codes_index_the_vocabulary_names_in_their_fixed_order():
    # The naming arrays hold a mode as its index into MODE_NAMES (and a word as its index into WORDS): the order
    # is part of what the arrays mean, so it is written out here, independently of identification/mode_codes.py.
    from stabcheck import vocabulary
    from stabcheck.physics.identification import WORDS, Mode, Word

    assert MODE_NAMES == (
        "phugoid",
        "short_period",
        "third_oscillatory",
        "dutch_roll",
        "roll_subsidence",
        "spiral",
        "roll_spiral",
    )
    for code, name in (
        (Mode.PHUGOID, vocabulary.PHUGOID),
        (Mode.SHORT_PERIOD, vocabulary.SHORT_PERIOD),
        (Mode.THIRD_OSCILLATORY, vocabulary.THIRD_OSCILLATORY),
        (Mode.DUTCH_ROLL, vocabulary.DUTCH_ROLL),
        (Mode.ROLL_SUBSIDENCE, vocabulary.ROLL_SUBSIDENCE),
        (Mode.SPIRAL, vocabulary.SPIRAL),
        (Mode.ROLL_SPIRAL, vocabulary.ROLL_SPIRAL),
    ):
        assert MODE_NAMES[code] == name
    assert set(MODE_NAMES) == set(vocabulary.ALL_MODE_NAMES)
    assert WORDS == (
        "normal",
        "split",
        "overdamped",
        "third-oscillatory",
        "divergent",
        "roll-spiral",
        "near-repeated",
        "unidentified",
    )
    assert WORDS[Word.NEAR_REPEATED] == "near-repeated"
    # The codes are ints (they index and fill numpy arrays), and each enum holds every code once, in order.
    assert [int(m) for m in Mode] == list(range(-1, len(MODE_NAMES)))
    assert [int(w) for w in Word] == list(range(-1, len(WORDS)))
    assert [m.name.lower() for m in Mode if m >= 0] == list(MODE_NAMES)
    assert np.full(2, Word.NONE).dtype.kind == "i"
