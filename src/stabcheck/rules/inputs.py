"""What the rules read: a StackAnalysis as the arrays every rule and the safety post-check judge.

``RuleInputs.from_stack`` reads a physics.stack.StackAnalysis (arrays only); a single condition is a stack
of one. The quantities are physics': n/alpha is physics.stack.normal_load_factor's (from CL_alpha when
given, else from the stability-axis Zw; docs/file-format.md §8, MIL-F-8785C section 6.2.5), |phi/beta|_d the
Dutch roll's eigenvector ratio (physics.shapes.phi_over_beta).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.physics import rows as by_columns
from stabcheck.physics.characteristics import characteristics_modes, characteristics_stack
from stabcheck.physics.identification import BASE, COUPLED_CODE, MODE_CODE, MODE_NAMES
from stabcheck.physics.nondimensional import static_coefficients
from stabcheck.vocabulary import ALL_MODE_NAMES, MOTION_OF, MOTIONS

if TYPE_CHECKING:
    from stabcheck.model import FlightCondition
    from stabcheck.physics.motion_stack import MotionStack
    from stabcheck.physics.stack import StackAnalysis


def _nan(n: int) -> np.ndarray:
    return np.full(n, np.nan)


@dataclass
class ModeArrays:
    """One mode in N conditions, as the rules read it: ``present`` (the mode is in the analysis' modes:
    its motion was analysed, or the coupled mode was found), ``found`` (exact characteristics known),
    ``ambiguous``, and the characteristics_stack arrays ``chars``."""

    present: np.ndarray
    found: np.ndarray
    ambiguous: np.ndarray
    chars: dict


@dataclass
class RuleInputs:
    """The arrays every rule and the safety post-check read, for N conditions.

    ``modes``: mode name -> ModeArrays (all seven names); ``motion``: motion -> (N,) analysed;
    ``roots`` motion -> (N, 4) [1/s] and ``owner`` motion -> (N, 4) mode name index into
    vocabulary.ALL_MODE_NAMES (-1 unidentified); ``unidentified`` motion -> (N,) some root unnamed;
    ``lp`` [-], ``Nv`` (stability axes) and ``n_alpha`` [g/rad] (N,), NaN where unknown, with
    ``n_alpha_source`` (N,) its physics.stack.N_ALPHA_SOURCES code (-1: none);
    ``phi_over_beta`` (N,) |phi/beta|_d of the Dutch roll, NaN where unknown; ``view(i)`` the
    per-condition analysis the messages read (notes of modes not identified); ``static`` the static-stability
    coefficients of physics.nondimensional.static_coefficients (Cma, CLa, CLa_source, Cnb, Clb; NaN where the
    motion is absent) and ``altitude_m`` (N,) the standard-atmosphere altitude [m], NaN where unknown;
    ``condition(i)`` the model.FlightCondition of row i (its control surfaces, for the rules that simulate a
    control input: rules/mil/roll_performance.py; physics.stack.ConditionStack.condition, built from the arrays
    for the points of a sweep), None only for inputs built without a stack; ``controlled`` (N,) whether the row's
    condition has any control surface (ConditionStack.controlled; None: every row).

    ``from_stack(sa)`` reads the best-scored reading of each motion, with the identification's near-tie flags
    in ``ambiguous``; ``readings(sa)`` gives the two readings the rules judge where a near tie has a rival
    (docs/physics.md §1.6, property 3): the best and the rival, each with no ambiguity flag.
    """

    n: int
    modes: dict
    motion: dict
    roots: dict
    owner: dict
    unidentified: dict
    lp: np.ndarray
    Nv: np.ndarray
    n_alpha: np.ndarray
    phi_over_beta: np.ndarray
    view: object
    n_alpha_source: np.ndarray
    static: dict
    altitude_m: np.ndarray
    alternatives: tuple[RuleInputs, RuleInputs] | None = None
    condition: Callable[[int], FlightCondition] | None = None
    controlled: np.ndarray | None = None

    def readings_of(self) -> tuple[RuleInputs, RuleInputs] | None:
        """(best, rival) of ``readings``, or None when no row has an ambiguous rival reading."""
        return self.alternatives

    @classmethod
    def readings(cls, sa: StackAnalysis) -> tuple[RuleInputs, RuleInputs] | None:
        """(best, rival): the rule inputs under the best-scored reading and under the ambiguous rival reading of
        each motion (the best one where a motion has no rival), neither with an ambiguity flag; None when no row
        of any motion has a rival."""
        if not any((m.assignment.rival >= 0).any() for m in sa.motions.values()):
            return None
        return cls.from_stack(sa, reading="best"), cls.from_stack(sa, reading="rival")

    @classmethod
    def from_stack(cls, sa: StackAnalysis, reading: str | None = None) -> RuleInputs:
        """The inputs of the best-scored reading (``reading`` None: with the near-tie flags; "best": without;
        "rival": the ambiguous rival reading where there is one, without flags)."""
        n = sa.n
        modes: dict = {}
        motion: dict = {}
        roots: dict = {}
        owner: dict = {}
        unidentified: dict = {}
        rival_chars: dict = {}  # motion -> the characteristics arrays under the rival reading
        empty = characteristics_stack(np.full((n, 1), np.nan + 0j), np.zeros((n, 1), bool))
        to_name = np.array([ALL_MODE_NAMES.index(name) for name in MODE_NAMES])
        for name in ALL_MODE_NAMES:
            m = sa.motions.get(MOTION_OF[name])
            if m is None:
                modes[name] = ModeArrays(np.zeros(n, bool), np.zeros(n, bool), np.zeros(n, bool), empty)
                continue
            code = MODE_CODE[name]
            if reading == "rival" and m.motion not in rival_chars:
                rival_chars[m.motion] = _rival_chars(m)
            chars = (m.exact if reading != "rival" else rival_chars[m.motion])[code]
            found = chars["count"] > 0
            base = code in BASE[m.motion]
            flag = m.assignment.ambiguous[:, code] if reading is None else np.zeros(n, bool)
            modes[name] = ModeArrays(m.present & (True if base else found), found, flag, chars)
        for name in MOTIONS:
            m = sa.motions.get(name)
            motion[name] = np.zeros(n, bool) if m is None else m.present
            roots[name] = np.full((n, 4), np.nan + 0j) if m is None else m.roots
            root_modes = (
                np.full((n, 4), -1) if m is None else (rival_codes(m) if reading == "rival" else m.assignment.mode)
            )
            owner[name] = np.where(root_modes >= 0, to_name[np.clip(root_modes, 0, None)], -1)
            unidentified[name] = (
                np.zeros(n, bool) if m is None else (m.present & by_columns.any4(np.asarray(root_modes < 0)))
            )
        lat = sa.motions.get(MOTIONS[1])
        nan = _nan(n)
        lp = sa.nondimensional.get("lp", nan)
        Nv = sa.stability.get("Nv", nan)
        phi = nan if lat is None else lat.phi_over_beta
        alternatives = cls.readings(sa) if reading is None else None
        f = sa.stack.flight
        static = static_coefficients(sa.nondimensional, f["CLa"])
        altitude = f.get("altitude_m", nan)
        return cls(
            n,
            modes,
            motion,
            roots,
            owner,
            unidentified,
            lp,
            Nv,
            sa.n_alpha,
            phi,
            sa.view,
            sa.n_alpha_source,
            static,
            altitude,
            alternatives,
            sa.stack.condition,
            sa.stack.controlled(),
        )


def rival_codes(m: MotionStack) -> np.ndarray:
    """(N, 4) the mode code of each root under the ambiguous rival reading of a physics.motion_stack.MotionStack
    (the best reading's where a row has no rival)."""
    a = m.assignment
    has = a.rival >= 0
    rival = a.pattern_codes[np.clip(a.pattern, 0, None), np.clip(a.rival, 0, None)]
    return np.where(has[:, None], rival, a.mode)


def _rival_chars(m: MotionStack) -> dict:
    """The characteristics arrays per mode code under the rival reading (as physics.motion_stack computes the best
    reading's)."""
    with np.errstate(all="ignore"):
        scale = by_columns.greatest(np.abs(m.roots))
        return characteristics_modes(m.roots, rival_codes(m), (*BASE[m.motion], COUPLED_CODE[m.motion]), scale)
