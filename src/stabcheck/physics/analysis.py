"""One flight condition, analysed: exact and asymptotic modes, side by side.

The per-condition objects the reports and rules read (ConditionAnalysis,
MotionResult, ModeResult, AsymptoticResult), built as views of one row of a
physics.stack.StackAnalysis: the numbers are computed once, on stacks
(physics/stack.py); ``analyse(condition)`` is a stack of one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import cast

import numpy as np

from stabcheck.model import FlightCondition, InputWarning
from stabcheck.numbers import optional_float
from stabcheck.physics import asymptotic, shapes, stack
from stabcheck.physics.characteristics import Characteristics, characteristics_row
from stabcheck.physics.identification import Assignment
from stabcheck.physics.motion_stack import MotionStack
from stabcheck.vocabulary import EXTRA_MODE_NAMES, LATERAL, LONGITUDINAL, MODES_OF, ROLL_SPIRAL

# (key, sign that is suspicious, what it means); judged on stability-axis values (docs/file-format.md §2).
SIGN_WARNINGS = (
    ("Xu", 1, "Xu > 0: drag falls as speed rises"),
    ("Zw", 1, "Zw > 0: lift falls as incidence rises"),
    ("Mw", 1, "Mw > 0: statically unstable in pitch"),
    ("Mq", 1, "Mq > 0: pitch damping is negative"),
    ("Nv", -1, "Nv < 0: directionally unstable (weathercock)"),
    ("Lp", 1, "Lp > 0: roll damping is negative"),
    ("Nr", 1, "Nr > 0: yaw damping is negative"),
)


@dataclass(frozen=True, slots=True)
class AsymptoticResult:
    """The notes' approximation to one mode, in dimensional form.

    ``characteristics`` of the approximate roots (None when not applicable);
    ``natural_frequency`` and ``damping_ratio`` from the formula where it is
    defined; ``error``: |lambda_asymptotic - lambda_exact| / |lambda_exact| of the
    governing roots; ``reason`` says why a formula does not apply.
    """

    characteristics: Characteristics | None
    natural_frequency: float | None = None
    damping_ratio: float | None = None
    error: float | None = None
    reason: str | None = None


@dataclass(frozen=True, slots=True)
class ModeResult:
    """A named mode: exact characteristics (None when the root was not found), asymptotic, identification.

    ``ambiguous``: the modes it could not be separated from (its rules then fail);
    ``shape``: the mode shape (shapes.ModeShape), None when the mode was not found.
    """

    name: str
    exact: Characteristics | None
    asymptotic: AsymptoticResult
    identification: str
    indices: tuple = ()
    note: str | None = None
    ambiguous: tuple = ()
    shape: shapes.ModeShape | None = None


@dataclass(frozen=True, slots=True)
class MotionResult:
    """Exact roots [1/s] and eigenvectors (columns, state order of equations.py; None when a stack was analysed
    without them) of one motion."""

    roots: tuple
    vectors: np.ndarray | None
    unidentified: tuple = ()
    note: str | None = None


@dataclass(frozen=True, slots=True)
class ConditionAnalysis:
    """Everything computed for one flight condition; renderers and rules only read it.

    ``n_alpha`` [g/rad] (physics.stack.normal_load_factor) and ``phi_over_beta`` |phi/beta|_d [rad/rad] of the
    Dutch roll: the stack's values of the row, None where unknown.
    """

    condition: FlightCondition
    t_star: float
    nondimensional: dict
    stability: dict
    modes: dict
    longitudinal: MotionResult | None
    lateral: MotionResult | None
    warnings: tuple = field(default_factory=tuple)
    n_alpha: float | None = None
    phi_over_beta: float | None = None


def _sign_warning(condition: FlightCondition, key: str, text: str, value: float) -> InputWarning:
    """A sign warning on the stability-axis ``key``, placed on the key as the file writes it (Cmq, not Mq)."""
    path, line, column = condition.marks.get(key, ((), condition.line, None))
    written = path[-1] if path else None
    source = "" if written in (None, key) else f", set by {written}"
    return InputWarning(f"{text} (stability-axis {key} = {value:.4g}{source})", tuple(path), line, column)


def _asymptotic_view(arrays: dict | None, i: int) -> AsymptoticResult:
    """Row i of a mode's asymptotic arrays (physics.asymptotic.asymptotic_arrays) as an AsymptoticResult."""
    if arrays is None:
        return AsymptoticResult(None, reason=asymptotic.NO_APPROXIMATION)
    if not arrays["defined"][i]:
        return AsymptoticResult(None, reason=arrays["reason"] or asymptotic.UNDEFINED)
    frequency = optional_float(arrays["frequency"][i])
    reason = None if frequency is not None or not arrays["formula"] else arrays["reason"]
    return AsymptoticResult(
        characteristics_row(arrays["chars"], i),
        frequency,
        optional_float(arrays["damping"][i]),
        optional_float(arrays["error"][i]),
        reason,
    )


def _mode_views(
    sa: stack.StackAnalysis, motion: MotionStack, i: int, V: float, length: float, assignment: Assignment
) -> dict:
    """ModeResult per mode of one motion in row i, with identification, ambiguity and shape."""
    out = {}
    names = MODES_OF[motion.motion]
    roots = tuple(complex(z) for z in motion.roots[i])
    vectors = None if motion.stability_vectors is None else motion.stability_vectors[i]
    for name in names + tuple(n for n in EXTRA_MODE_NAMES if n in assignment.modes):
        indices = assignment.modes.get(name, ())
        exact = stack.characteristics_of(sa, name, i) if name in assignment.modes else None
        shape = None
        if indices and vectors is not None:
            governing = max(indices, key=lambda k: (roots[k].imag > 0, roots[k].real))
            shape = shapes.mode_shape(name, roots[governing], vectors[:, governing], motion.motion, V, length)
        note = assignment.notes.get(name) or (None if indices else assignment.note)
        out[name] = ModeResult(
            name,
            exact,
            _asymptotic_view(motion.asymptotic.get(name), i),
            assignment.identification.get(name, "unidentified"),
            indices,
            note,
            assignment.ambiguous.get(name, ()),
            shape,
        )
    return out


def condition_view(sa: stack.StackAnalysis, i: int) -> ConditionAnalysis:
    """Row i of a StackAnalysis as the ConditionAnalysis the reports and rules read."""
    c = sa.stack.condition(i)
    t_star = float(sa.t_star[i])
    nd = {"t_star": t_star, "CL": c.CL}
    stability: dict = {}
    modes: dict = {}
    motions: dict[str, MotionResult | None] = {}
    for motion_name, keys, _extra, length in (
        (LONGITUDINAL, stack.LONGITUDINAL_PARAMETERS, ("B",), c.reference.c),
        (LATERAL, stack.LATERAL_PARAMETERS, ("A", "C", "E"), c.reference.b),
    ):
        motion = sa.motions.get(motion_name)
        if motion is None or not motion.present[i]:
            motions[motion_name] = None
            continue
        for k in motion.stability_keys:
            stability[k] = float(sa.stability[k][i])
        if motion_name == LONGITUDINAL:
            stability["B"] = c.mass.B
        nd.update({k: float(sa.nondimensional[k][i]) for k in keys})
        assignment = motion.assignment.assignment(i)
        vectors = None if motion.vectors is None else motion.vectors[i]
        motions[motion_name] = MotionResult(
            tuple(complex(z) for z in motion.roots[i]), vectors, assignment.unidentified, assignment.note
        )
        # The loader requires reference.c with a longitudinal block and reference.b with a lateral one.
        modes.update(_mode_views(sa, motion, i, c.V, cast(float, length), assignment))
    warnings = []
    if ROLL_SPIRAL in modes and modes[ROLL_SPIRAL].exact is not None:
        warnings.append(
            InputWarning(
                "roll–spiral oscillation present: roll-subsidence-stable and "
                "spiral-time-to-double judge the coupled pair (SPEC 1.6)"
            )
        )
    warnings.extend(c.warnings)
    for key, sign, text in SIGN_WARNINGS:
        if key in stability and stability[key] * sign > 0:
            warnings.append(_sign_warning(c, key, text, stability[key]))
    lateral = sa.motions.get(LATERAL)
    ratio = None if lateral is None or lateral.phi_over_beta is None else lateral.phi_over_beta[i]
    return ConditionAnalysis(
        c,
        t_star,
        nd,
        stability,
        modes,
        motions[LONGITUDINAL],
        motions[LATERAL],
        tuple(warnings),
        optional_float(sa.n_alpha[i]),
        optional_float(ratio),
    )


def analyse(condition: FlightCondition) -> ConditionAnalysis:
    """Exact and asymptotic modes of one flight condition: a stack of one (physics.stack.analyse_stack).

    Raises numpy.linalg.LinAlgError when its equations cannot be solved.
    """
    sa = stack.analyse_stack(stack.ConditionStack.from_conditions([condition]))
    if 0 in sa.errors:
        raise np.linalg.LinAlgError(sa.errors[0].detail)  # LAPACK's own words, as numpy raised them
    return sa.view(0)
