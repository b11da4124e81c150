"""What the rules read: a StackAnalysis as the arrays every rule and the safety post-check judge.

``RuleInputs.from_stack`` reads a physics.stack.StackAnalysis (arrays only); ``RuleInputs.from_analyses``
builds the same arrays from per-condition analyses (physics.analysis.ConditionAnalysis or a stand-in),
for rules judged outside a stack. n/alpha comes from CL_alpha when given, else from the stability-axis
Zw (docs/file-format.md §8; MIL-F-8785C section 6.2.5); |phi/beta|_d from the Dutch roll's eigenvector.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.physics import rows as by_columns
from stabcheck.physics.characteristics import characteristics_stack
from stabcheck.physics.identification import BASE, MODE_CODE, MODE_NAMES
from stabcheck.vocabulary import ALL_MODE_NAMES, DUTCH_ROLL, MOTION_OF, MOTIONS

if TYPE_CHECKING:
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
    ``lp`` [-], ``Nv`` (stability axes) and ``n_alpha`` [g/rad] (N,), NaN where unknown;
    ``phi_over_beta`` (N,) |phi/beta|_d of the Dutch roll, NaN where unknown; ``view(i)`` the
    per-condition analysis the messages read (notes of modes not identified).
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
    n_alpha_source: np.ndarray | None = None

    @classmethod
    def from_stack(cls, sa: StackAnalysis) -> RuleInputs:
        n = sa.n
        modes: dict = {}
        motion: dict = {}
        roots: dict = {}
        owner: dict = {}
        unidentified: dict = {}
        empty = characteristics_stack(np.full((n, 1), np.nan + 0j), np.zeros((n, 1), bool))
        to_name = np.array([ALL_MODE_NAMES.index(name) for name in MODE_NAMES])
        for name in ALL_MODE_NAMES:
            m = sa.motions.get(MOTION_OF[name])
            if m is None:
                modes[name] = ModeArrays(np.zeros(n, bool), np.zeros(n, bool), np.zeros(n, bool), empty)
                continue
            code = MODE_CODE[name]
            chars = m.exact[code]
            found = chars["count"] > 0
            base = code in BASE[m.motion]
            modes[name] = ModeArrays(
                m.present & (True if base else found), found, m.assignment.ambiguous[:, code], chars
            )
        for name in MOTIONS:
            m = sa.motions.get(name)
            motion[name] = np.zeros(n, bool) if m is None else m.present
            roots[name] = np.full((n, 4), np.nan + 0j) if m is None else m.roots
            root_modes = np.full((n, 4), -1) if m is None else m.assignment.mode
            owner[name] = np.where(root_modes >= 0, to_name[np.clip(root_modes, 0, None)], -1)
            unidentified[name] = (
                np.zeros(n, bool) if m is None else (m.present & by_columns.any4(np.asarray(root_modes < 0)))
            )
        f = sa.stack.flight
        Zw = sa.stability.get("Zw", _nan(n))
        with np.errstate(all="ignore"):
            from_lift_slope = f["rho"] * f["V"] ** 2 * f["S"] * f["CLa"] / (2 * f["m"] * f["g"])
            from_normal_force = -Zw * f["V"] / (f["m"] * f["g"])
        given = ~np.isnan(f["CLa"])
        n_alpha = np.where(given, from_lift_slope, from_normal_force)
        source = np.where(given, 0, np.where(np.isnan(Zw), -1, 1))
        lat = sa.motions.get(MOTIONS[1])
        nan = _nan(n)
        lp = sa.nondimensional.get("lp", nan)
        Nv = sa.stability.get("Nv", nan)
        phi = nan if lat is None else lat.phi_over_beta
        return cls(n, modes, motion, roots, owner, unidentified, lp, Nv, n_alpha, phi, sa.view, source)

    @classmethod
    def from_analyses(cls, analyses) -> RuleInputs:
        """The same arrays from per-condition analyses (physics.analysis.ConditionAnalysis or a stand-in with
        ``modes``, ``longitudinal``, ``lateral``, ``nondimensional``, ``stability``, ``condition``)."""
        analyses = list(analyses)
        n = len(analyses)
        modes = {}
        for name in ALL_MODE_NAMES:
            results = [a.modes.get(name) for a in analyses]
            present = np.array([r is not None for r in results], bool)
            found = np.array([r is not None and r.exact is not None for r in results], bool)
            ambiguous = np.array([r is not None and bool(r.ambiguous) for r in results], bool)
            pair = np.full((n, 2), np.nan + 0j)
            member = np.zeros((n, 2), bool)
            for i, r in enumerate(results):
                if r is not None and r.exact is not None:
                    values = list(r.exact.eigenvalues)[:2]
                    pair[i, : len(values)] = values
                    member[i, : len(values)] = True
            chars = characteristics_stack(pair, member)
            for i, r in enumerate(results):  # the objects' own fields are what the rules judge
                if r is not None and r.exact is not None:
                    e = r.exact
                    for key, value in (
                        ("natural_frequency", e.natural_frequency),
                        ("damping_ratio", e.damping_ratio),
                        ("period", e.period),
                        ("time_to_half", e.time_to_half),
                        ("time_to_double", e.time_to_double),
                        ("time_constant", e.time_constant),
                    ):
                        chars[key][i] = np.nan if value is None else value
                    chars["oscillatory"][i] = e.oscillatory
                    chars["sigma"][i] = e.max_real_part
            modes[name] = ModeArrays(present, found, ambiguous, chars)
        motion = {}
        roots = {}
        owner = {}
        unidentified = {}
        for name in MOTIONS:
            objects = [getattr(a, name, None) for a in analyses]
            motion[name] = np.array([o is not None for o in objects], bool)
            roots[name] = np.full((n, 4), np.nan + 0j)
            owner[name] = np.full((n, 4), -1)
            unidentified[name] = np.zeros(n, bool)
            for i, (a, o) in enumerate(zip(analyses, objects, strict=True)):
                if o is None:
                    continue
                found_roots = tuple(getattr(o, "roots", ()))
                roots[name][i, : len(found_roots)] = found_roots
                unidentified[name][i] = bool(getattr(o, "unidentified", ()))
                for mode_name, result in a.modes.items():
                    if MOTION_OF.get(mode_name) == name:
                        for k in result.indices:
                            owner[name][i, k] = ALL_MODE_NAMES.index(mode_name)
        lp = np.array([getattr(a, "nondimensional", {}).get("lp", np.nan) for a in analyses], float)
        Nv = np.array([getattr(a, "stability", {}).get("Nv", np.nan) for a in analyses], float)
        loads = [_n_alpha(getattr(a, "condition", None), getattr(a, "stability", {})) for a in analyses]
        n_alpha = np.array([value for value, _ in loads], float)
        source = np.array([code for _, code in loads], int)
        phi = np.array([_roll_to_sideslip(a) for a in analyses], float)
        return cls(n, modes, motion, roots, owner, unidentified, lp, Nv, n_alpha, phi, lambda i: analyses[i], source)


# Where n/alpha came from (RuleInputs.n_alpha_source codes; -1: neither was given).
N_ALPHA_SOURCES = ("CLa", "Zw")


def _n_alpha(condition, stability: dict) -> tuple[float, int]:
    """(n/alpha [g/rad], source code): rho V^2 S CL_alpha / (2 m g) from CL_alpha (MIL-F-8785C section 6.2.5),
    else -Zw V / (m g) from the stability-axis Zw (docs/file-format.md §8); (NaN, -1) without either."""
    c = condition
    if c is None:
        return np.nan, -1
    if getattr(c, "CLa", None) is not None:
        return float(np.float64(c.rho) * np.float64(c.V) ** 2 * c.reference.S * c.CLa / (2 * c.mass.m * c.g)), 0
    Zw = stability.get("Zw")
    if Zw is None:
        return np.nan, -1
    return float(-Zw * c.V / (c.mass.m * c.g)), 1


def _roll_to_sideslip(analysis) -> float:
    """|phi/beta|_d of an analysis' Dutch roll (its mode shape, else its eigenvector); NaN when unknown."""
    from stabcheck.physics import shapes

    mode = analysis.modes.get(DUTCH_ROLL)
    if mode is None or mode.exact is None:
        return np.nan
    shape = getattr(mode, "shape", None)
    ratio = shape.ratios.get("phi/beta") if shape is not None else None
    if ratio is not None:
        return ratio.magnitude
    lateral = getattr(analysis, "lateral", None)
    if not mode.indices or lateral is None or getattr(lateral, "vectors", None) is None:
        return np.nan
    roots = lateral.roots
    governing = max(mode.indices, key=lambda i: (roots[i].imag > 0, roots[i].real))
    magnitude = abs(shapes.phi_over_beta(lateral.vectors[:, governing], analysis.condition.V))
    return magnitude if math.isfinite(magnitude) else np.nan
