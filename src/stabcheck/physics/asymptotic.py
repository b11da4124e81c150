"""The lecture notes' asymptotic approximations to the five modes (docs/physics.md §1.3).

Each function takes non-dimensional parameters (nondimensional.py), arrays
allowed, and returns non-dimensional roots Lambda = lambda t*. Where a formula
is undefined the value is NaN; ``REASONS`` says why, per mode. ``asymptotic_arrays`` turns one mode's
roots into what the analysis keeps of them: dimensional roots, characteristics, the error against the
exact roots.

References
----------
Lecture notes eqs. 8 (phugoid), 9 (short period), 11 (Dutch roll), 12 (roll
subsidence) and 13 (spiral), after Graham (1999), "Asymptotic analysis of the
classical aircraft stability equations", Aeronautical Journal, pp. 95-103;
misprints corrected as listed in docs/physics.md §1.3.
"""

from __future__ import annotations

import numpy as np

from stabcheck.physics.characteristics import characteristics_stack
from stabcheck.vocabulary import DUTCH_ROLL, PHUGOID, ROLL_SPIRAL, ROLL_SUBSIDENCE, SHORT_PERIOD, SPIRAL


def quadratic_roots(a: np.ndarray | float, b: np.ndarray | float, c: np.ndarray | float) -> np.ndarray:
    """Both roots of a x^2 + b x + c = 0, shape (..., 2), complex; NaN where a = 0.

    The larger-magnitude root first, computed without cancellation.
    """
    a, b, c = (np.asarray(x, dtype=complex) for x in (a, b, c))
    with np.errstate(all="ignore"):
        root = np.sqrt(b * b - 4 * a * c)
        sign = np.where(np.real(np.conj(b) * root) >= 0, 1.0, -1.0)
        q = -0.5 * (b + sign * root)
        first = q / a
        second = np.where(q != 0, c / np.where(q != 0, q, 1), 0.0)
        out = np.stack([first, second], -1)
    return np.where((a == 0)[..., None], np.nan + 0j, out)


def phugoid(
    xu: np.ndarray | float, zu: np.ndarray | float, CL: np.ndarray | float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Phugoid (eq. 8): roots of Lambda^2 - xu Lambda - zu CL/2 = 0.

    Returns (roots, Omega, zeta): Omega_ph = (-zu CL/2)^(1/2), zeta_ph = -xu / (2 Omega_ph),
    NaN where -zu CL/2 <= 0.
    """
    roots = quadratic_roots(1.0, -np.asarray(xu, float), -np.asarray(zu, float) * CL / 2)
    with np.errstate(all="ignore"):
        radicand = -np.asarray(zu, float) * CL / 2
        omega = np.where(radicand > 0, np.sqrt(np.abs(radicand)), np.nan)
        zeta = -np.asarray(xu, float) / (2 * omega)
    return roots, omega, zeta


def short_period(
    zw: np.ndarray | float,
    mq: np.ndarray | float,
    mwdot: np.ndarray | float,
    mw: np.ndarray | float,
    mu_c: np.ndarray | float,
    b_: np.ndarray | float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Short period (eq. 9): Lambda^2 - (zw + (mq + mwdot)/b_) Lambda + (zw mq - mw mu_c)/b_ = 0.

    Returns (roots, Omega, zeta): Omega_sp = ((mu_c (-mw) + mq zw)/b_)^(1/2),
    zeta_sp = -(zw + (mq + mwdot)/b_) / (2 Omega_sp); NaN where the radicand is <= 0.
    """
    zw, mq, mwdot, mw = (np.asarray(x, float) for x in (zw, mq, mwdot, mw))
    linear = -(zw + (mq + mwdot) / b_)
    constant = (zw * mq - mw * mu_c) / b_
    roots = quadratic_roots(1.0, linear, constant)
    with np.errstate(all="ignore"):
        omega = np.where(constant > 0, np.sqrt(np.abs(constant)), np.nan)
        zeta = linear / (2 * omega)
    return roots, omega, zeta


def dutch_roll(
    nv: np.ndarray | float, mu_s: np.ndarray | float, c_: np.ndarray | float
) -> tuple[np.ndarray, np.ndarray]:
    """Dutch roll (eq. 11): c_ Lambda^2 + mu_s nv = 0, undamped at this order.

    Returns (roots, Omega): Omega_dr = (mu_s nv / c_)^(1/2), NaN where nv <= 0 (the
    roots are then real: a directional divergence).
    """
    nv = np.asarray(nv, float)
    roots = quadratic_roots(c_, 0.0, mu_s * nv)
    with np.errstate(all="ignore"):
        omega = np.where(nv > 0, np.sqrt(np.abs(mu_s * nv / c_)), np.nan)
    return roots, omega


def roll_spiral_quadratic(
    lv: np.ndarray | float,
    lp: np.ndarray | float,
    lr: np.ndarray | float,
    nv: np.ndarray | float,
    np_: np.ndarray | float,
    nr: np.ndarray | float,
    a_: np.ndarray | float,
    c_: np.ndarray | float,
    CL: np.ndarray | float,
) -> np.ndarray:
    """Both roots of a_ nv L^2 + [lv (np - c_ CL/2) - lp nv] L + (lv nr - lr nv) CL/2 = 0.

    The large root approximates roll subsidence, the small one the spiral; complex
    roots mean a coupled roll-spiral oscillation.
    """
    return quadratic_roots(
        a_ * np.asarray(nv, float),
        lv * (np_ - c_ * CL / 2) - lp * nv,
        (lv * nr - lr * nv) * CL / 2,
    )


def _roll_spiral_denominator(
    lv: np.ndarray | float,
    lp: np.ndarray | float,
    nv: np.ndarray | float,
    np_: np.ndarray | float,
    c_: np.ndarray | float,
    CL: np.ndarray | float,
) -> np.ndarray:
    return (-np.asarray(lp, float)) * nv + (-np.asarray(lv, float)) * (c_ * CL / 2 - np_)


def roll_subsidence(
    lv: np.ndarray | float,
    lp: np.ndarray | float,
    nv: np.ndarray | float,
    np_: np.ndarray | float,
    a_: np.ndarray | float,
    c_: np.ndarray | float,
    CL: np.ndarray | float,
) -> np.ndarray:
    """Roll subsidence (eq. 12): Lambda_rs = -[(-lp) nv + (-lv)(c_ CL/2 - np)] / (a_ nv).

    NaN where nv = 0.
    """
    with np.errstate(all="ignore"):
        nv = np.asarray(nv, float)
        value = -_roll_spiral_denominator(lv, lp, nv, np_, c_, CL) / (a_ * nv)
    return np.where(nv != 0, value, np.nan)


def spiral(
    lv: np.ndarray | float,
    lp: np.ndarray | float,
    lr: np.ndarray | float,
    nv: np.ndarray | float,
    np_: np.ndarray | float,
    nr: np.ndarray | float,
    c_: np.ndarray | float,
    CL: np.ndarray | float,
) -> np.ndarray:
    """Spiral (eq. 13): Lambda_sm = -(CL/2)(lv nr - lr nv) / [(-lp) nv + (-lv)(c_ CL/2 - np)].

    NaN where the denominator is zero.
    """
    denominator = _roll_spiral_denominator(lv, lp, nv, np_, c_, CL)
    with np.errstate(all="ignore"):
        value = -(CL / 2) * (lv * nr - lr * nv) / denominator
    return np.where(denominator != 0, value, np.nan)


# --- one mode's approximation in N conditions, as physics.stack keeps it -----------------------------------------

# Asymptotic reasons, per mode (docs/physics.md §1.3), as the report prints them.
REASONS = {
    PHUGOID: "Omega_ph = (-zu CL/2)^(1/2) needs -zu CL > 0; the quadratic's real roots are shown",
    SHORT_PERIOD: "Omega_sp needs mu_c(-mw) + mq zw > 0; the quadratic's real roots are shown",
    DUTCH_ROLL: "Omega_dr = (mu_s nv/c)^(1/2) needs nv > 0; the real roots are shown",
    ROLL_SUBSIDENCE: "eq. 12 is undefined: nv = 0",
    SPIRAL: "eq. 13 is undefined: (-lp) nv + (-lv)(c CL/2 - np) = 0",
    ROLL_SPIRAL: "the roll-spiral quadratic is undefined: nv = 0",
}
UNDEFINED = "the formula is undefined for these derivatives"
NO_APPROXIMATION = "the notes give no approximation"


def _divide(roots_nd: np.ndarray, t_star: np.ndarray) -> np.ndarray:
    """lambda = Lambda / t*, part by part (as Python divides a complex by a float). [1/s]"""
    with np.errstate(all="ignore"):
        return (roots_nd.real / t_star[:, None]) + 1j * (roots_nd.imag / t_star[:, None])


def asymptotic_arrays(
    roots_nd: np.ndarray,
    t_star: np.ndarray,
    exact: dict | None,
    omega: np.ndarray | None = None,
    zeta: np.ndarray | None = None,
    reason: str = "",
) -> dict:
    """The notes' approximation to one mode in N conditions (physics.analysis.AsymptoticResult as arrays).

    ``defined`` (N,) the roots are finite; ``chars`` characteristics of the approximate roots;
    ``frequency`` omega/t* [rad/s] and ``damping`` [-] (NaN when not given or not finite);
    ``error`` |lambda_a - lambda| / |lambda| of the governing roots (NaN when not known).
    """
    roots_nd = np.asarray(roots_nd, complex)
    roots_nd = roots_nd.reshape(len(t_star), -1)
    roots = _divide(roots_nd, t_star)
    defined = np.all(np.isfinite(roots.real) & np.isfinite(roots.imag), axis=1)
    chars = characteristics_stack(np.where(defined[:, None], roots, -1.0))
    n = len(t_star)
    error = np.full(n, np.nan)
    if exact is not None:
        e, k = exact["eigenvalues"], exact["count"]
        # target: the exact root with the largest (Im, Re), the first on a tie
        take_second = (k >= 2) & (
            (e[:, 1].imag > e[:, 0].imag) | ((e[:, 1].imag == e[:, 0].imag) & (e[:, 1].real > e[:, 0].real))
        )
        target = np.where(take_second, e[:, 1], e[:, 0])
        a, m = chars["eigenvalues"], chars["count"]
        with np.errstate(invalid="ignore"):
            d = a - target[:, None]
            distance = np.hypot(d.real, d.imag)
            second = (m >= 2) & (distance[:, 1] < distance[:, 0])
            nearest = np.where(second, a[:, 1], a[:, 0])
            scale = np.hypot(target.real, target.imag)
            gap = nearest - target
            value = np.hypot(gap.real, gap.imag) / np.where(scale > 0, scale, 1.0)
        error = np.where(defined & (k > 0) & (scale > 0), value, np.nan)
    with np.errstate(all="ignore"):
        frequency = np.full(n, np.nan) if omega is None else np.asarray(omega, float) / t_star
        damping = np.full(n, np.nan) if zeta is None else np.broadcast_to(np.asarray(zeta, float), (n,))
    frequency = np.where(np.isfinite(frequency), frequency, np.nan)
    damping = np.where(np.isfinite(damping), damping, np.nan)
    # reason shown: undefined roots; or a formula's frequency that is not defined
    return {
        "defined": defined,
        "chars": chars,
        "frequency": frequency,
        "damping": damping,
        "error": error,
        "formula": omega is not None,
        "reason": reason,
    }
