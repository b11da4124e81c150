"""Mode shapes: what each state does in a mode, from its eigenvector (docs/physics.md §1.5).

The eigenvector of a root is made dimensionless with the notes' scales
(u/V, w/V = alpha, q c/2V, theta; beta = v/V, p b/2V, r b/2V, phi) and divided
by its largest component, which so gets magnitude 1 and phase 0. Phases are in
degrees, in (-180, 180]; a component leads the reference by its phase.

The usual ratios are given with phase:
- Dutch roll: phi/beta [rad/rad], the roll-to-sideslip ratio |phi/beta| of
  MIL-F-8785C section 3.3.1.2 (there written |phi/beta|_d).
- Phugoid: (u/V)/theta [per rad], the speed change per radian of pitch
  attitude; near 90 deg phase lead of theta for the classical exchange of
  kinetic and potential energy (Lanchester).

References
----------
Etkin & Reid (1996), Dynamics of Flight, sections 6.4 (longitudinal mode
shapes, Fig. 6.4 and Table 6.2) and 6.8 (lateral, Table 6.6); MIL-F-8785C
section 3.3.1.2 for the use of |phi/beta|.
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass, field

import numpy as np

from stabcheck.vocabulary import DUTCH_ROLL, PHUGOID

LONGITUDINAL_COMPONENTS = ("u/V", "alpha", "q c/2V", "theta")
LATERAL_COMPONENTS = ("beta", "p b/2V", "r b/2V", "phi")


@dataclass(frozen=True, slots=True)
class Ratio:
    """A complex ratio of two state components: magnitude [-] and phase [deg] of numerator over denominator."""

    magnitude: float
    phase: float


@dataclass(frozen=True, slots=True)
class ModeShape:
    """A mode's normalised eigenvector.

    ``eigenvalue`` [1/s]: the root whose eigenvector this is (the pair's root
    with Im > 0, or the governing real root); ``components``: state name ->
    Ratio to the largest component; ``ratios``: the usual named ratios.
    """

    eigenvalue: complex
    components: dict
    ratios: dict = field(default_factory=dict)


def _ratio(z: complex) -> Ratio | None:
    if not (math.isfinite(z.real) and math.isfinite(z.imag)):
        return None
    phase = math.degrees(cmath.phase(z)) if abs(z) > 0 else 0.0
    return Ratio(abs(z), 180.0 if phase == -180.0 else phase)


def longitudinal_scales(V: float, c: float) -> np.ndarray:
    """Factors that make (u, w, q, theta) dimensionless: (1/V, 1/V, c/2V, 1)."""
    return np.array([1.0 / V, 1.0 / V, c / (2.0 * V), 1.0])


def lateral_scales(V: float, b: float) -> np.ndarray:
    """Factors that make (v, p, r, phi) dimensionless: (1/V, b/2V, b/2V, 1)."""
    return np.array([1.0 / V, b / (2.0 * V), b / (2.0 * V), 1.0])


def normalised_components(vector: np.ndarray, scales: np.ndarray, names: tuple[str, ...]) -> dict:
    """Each scaled component divided by the largest one: name -> Ratio (magnitude, phase [deg])."""
    scaled = np.asarray(vector, complex) * np.asarray(scales, float)
    reference = scaled[int(np.argmax(np.abs(scaled)))]
    if reference == 0:
        return {}
    return {name: _ratio(complex(z / reference)) for name, z in zip(names, scaled, strict=True)}


def phi_over_beta(vector: np.ndarray, V: float | np.ndarray) -> complex | np.ndarray:
    """phi/beta of lateral eigenvectors (v, p, r, phi) on the last axis, with beta = v/V. [rad/rad]

    The Dutch roll's roll-to-sideslip ratio; MIL-F-8785C limits use |phi/beta|.
    V true airspeed [m/s or ft/s] (a scalar, or one per vector). Infinite when the mode has no sideslip.
    The one place the ratio is computed: the mode shapes and the rules' |phi/beta|_d both read it.
    """
    vector = np.asarray(vector, complex)
    v, phi = vector[..., 0], vector[..., 3]
    with np.errstate(all="ignore"):
        beta = v / V
        ratio = np.where(beta != 0, phi / np.where(beta != 0, beta, 1.0), complex(math.inf, 0.0))
    return complex(ratio) if ratio.ndim == 0 else ratio


def speed_over_pitch(vector: np.ndarray, V: float) -> complex:
    """(u/V)/theta of a longitudinal eigenvector (u, w, q, theta). [1/rad]

    The phugoid's speed change per radian of pitch attitude. V true airspeed.
    """
    u, theta = complex(vector[0]), complex(vector[3])
    return (u / V) / theta if theta != 0 else complex(math.inf, 0.0)


def mode_shape(name: str, eigenvalue: complex, vector: np.ndarray, motion: str, V: float, length: float) -> ModeShape:
    """The shape of one mode from the eigenvector of ``eigenvalue``.

    motion: "longitudinal" (state u, w, q, theta; length = mean chord c) or
    "lateral" (state v, p, r, phi; length = span b). Ratios: "phi/beta" for the
    Dutch roll, "u/V per theta" for the phugoid.
    """
    vector = np.asarray(vector, complex)
    if motion == "longitudinal":
        components = normalised_components(vector, longitudinal_scales(V, length), LONGITUDINAL_COMPONENTS)
    else:
        components = normalised_components(vector, lateral_scales(V, length), LATERAL_COMPONENTS)
    ratios = {}
    if name == DUTCH_ROLL:
        ratios["phi/beta"] = _ratio(complex(phi_over_beta(vector, V)))
    elif name == PHUGOID:
        ratios["u/V per theta"] = _ratio(speed_over_pitch(vector, V))
    return ModeShape(complex(eigenvalue), components, {k: v for k, v in ratios.items() if v is not None})
