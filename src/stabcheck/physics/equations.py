"""The two linear 4x4 systems of small perturbations (docs/physics.md §1.1).

Written ``M x' = K x`` and solved as ``x' = M^-1 K x``. Every argument may be
an array: a stack of n flight conditions gives matrices of shape (n, 4, 4).
Units are any consistent set (SI or slug-ft-s); derivatives are dimensional,
in the axes the trim velocity components U0, W0 belong to.

References
----------
Lecture notes, eqs. 5 and 6, generalised to body axes, climbing flight,
acceleration derivatives and Ixz as in Etkin & Reid (1996), Dynamics of
Flight, eqs. 4.9,18 and 4.9,19.
"""

from __future__ import annotations

import numpy as np

from stabcheck.vocabulary import LATERAL_KEYS, LATERAL_STATE, LONGITUDINAL_KEYS, LONGITUDINAL_STATE

__all__ = ["LATERAL_KEYS", "LATERAL_STATE", "LONGITUDINAL_KEYS", "LONGITUDINAL_STATE"]


def _matrix(rows: list) -> np.ndarray:
    """Stack nested lists of broadcastable arrays into an array (..., n, n)."""
    arrays = np.broadcast_arrays(*(np.asarray(x, dtype=float) for row in rows for x in row))
    n = len(rows)
    return np.stack(arrays, -1).reshape(arrays[0].shape + (n, n))


def longitudinal_matrices(
    d: dict,
    m: np.ndarray | float,
    B: np.ndarray | float,
    U0: np.ndarray | float,
    W0: np.ndarray | float,
    theta0: np.ndarray | float,
    g: np.ndarray | float,
) -> tuple[np.ndarray, np.ndarray]:
    """Mass and stiffness matrices of the longitudinal motion, state (u, w, q, theta).

    Parameters
    ----------
    d : the 15 derivatives of LONGITUDINAL_KEYS. [force/velocity, force/(rad/s), ...]
    m : mass. [kg or slug]
    B : pitch moment of inertia Iyy. [kg m^2 or slug ft^2]
    U0, W0 : trim velocity components along x and z. [m/s or ft/s]
    theta0 : trim pitch attitude alpha0 + gamma0. [rad]
    g : gravitational acceleration. [m/s^2 or ft/s^2]

    Notes
    -----
    m u' - Xu' u' - Xw' w' = Xu u + Xw w + (Xq - m W0) q - m g cos(theta0) theta
    m w' - Zu' u' - Zw' w' = Zu u + Zw w + (Zq + m U0) q - m g sin(theta0) theta
    B q' - Mu' u' - Mw' w' = Mu u + Mw w + Mq q;   theta' = q
    """
    zero, one = np.zeros_like(np.asarray(m, float)), np.ones_like(np.asarray(m, float))
    mass = _matrix(
        [
            [m - d["Xudot"], -d["Xwdot"], zero, zero],
            [-d["Zudot"], m - d["Zwdot"], zero, zero],
            [-d["Mudot"], -d["Mwdot"], B, zero],
            [zero, zero, zero, one],
        ]
    )
    stiffness = _matrix(
        [
            [d["Xu"], d["Xw"], d["Xq"] - m * W0, -m * g * np.cos(theta0)],
            [d["Zu"], d["Zw"], d["Zq"] + m * U0, -m * g * np.sin(theta0)],
            [d["Mu"], d["Mw"], d["Mq"], zero],
            [zero, zero, one, zero],
        ]
    )
    return mass, stiffness


def lateral_matrices(
    d: dict,
    m: np.ndarray | float,
    A: np.ndarray | float,
    C: np.ndarray | float,
    E: np.ndarray | float,
    U0: np.ndarray | float,
    W0: np.ndarray | float,
    theta0: np.ndarray | float,
    g: np.ndarray | float,
) -> tuple[np.ndarray, np.ndarray]:
    """Mass and stiffness matrices of the lateral motion, state (v, p, r, phi).

    Parameters
    ----------
    d : the 9 derivatives of LATERAL_KEYS.
    A, C : roll and yaw moments of inertia Ixx, Izz; E : product of inertia Ixz.
        [kg m^2 or slug ft^2]
    U0, W0, theta0, g : as for longitudinal_matrices.

    Notes
    -----
    m v' = Yv v + (Yp + m W0) p + (Yr - m U0) r + m g cos(theta0) phi
    A p' - E r' = Lv v + Lp p + Lr r;   C r' - E p' = Nv v + Np p + Nr r
    phi' = p + r tan(theta0)
    """
    zero, one = np.zeros_like(np.asarray(m, float)), np.ones_like(np.asarray(m, float))
    mass = _matrix(
        [
            [m, zero, zero, zero],
            [zero, A, -E, zero],
            [zero, -E, C, zero],
            [zero, zero, zero, one],
        ]
    )
    stiffness = _matrix(
        [
            [d["Yv"], d["Yp"] + m * W0, d["Yr"] - m * U0, m * g * np.cos(theta0)],
            [d["Lv"], d["Lp"], d["Lr"], zero],
            [d["Nv"], d["Np"], d["Nr"], zero],
            [zero, one, np.tan(theta0), zero],
        ]
    )
    return mass, stiffness


# A 3 x 3 block with |det| below this fraction of Hadamard's bound (the product of its rows' lengths) is
# near singular: Cramer's rule would lose the digits LU with pivoting keeps, so LAPACK solves that row.
NEAR_SINGULAR = 2.0**-30


def state_matrix(mass: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """x' = M^-1 K x: the state matrix, shape (..., 4, 4) [1/s]; numpy.linalg.LinAlgError for a singular M.

    Both mass matrices of this module have the form [[M3, 0], [0, 1]] (the last state is an attitude
    whose equation has no inertia term), so M^-1 K is M3^-1 K[0:3] above K[3]. M3^-1 is adj(M3) / det(M3)
    (Cramer's rule; Horn & Johnson, Matrix Analysis, 2nd ed., section 0.8.2), written out entry by entry
    with +, - and * of doubles, so a row gives the same bits alone or in any stack, and a stack of n costs
    about 40 array operations instead of n LAPACK calls. A row whose M3 is near singular (|det| at most
    NEAR_SINGULAR times Hadamard's bound, or not finite) and a mass matrix of any other form are solved by
    numpy.linalg.solve, which raises for a singular one as before.
    """
    mass, stiffness = np.asarray(mass, float), np.asarray(stiffness, float)
    if mass.shape[-2:] != (4, 4) or mass.shape != stiffness.shape or not _bordered(mass):
        return np.linalg.solve(mass, stiffness)
    shape = mass.shape
    mass, stiffness = mass.reshape(-1, 4, 4), stiffness.reshape(-1, 4, 4)
    (a, b, c), (d, e, f), (g, h, i) = [[mass[:, r, k] for k in range(3)] for r in range(3)]
    # cofactors C_rk = (-1)^(r+k) det(M3 without row r and column k); adj(M3)[k][r] = C_rk
    cof = (
        (e * i - f * h, f * g - d * i, d * h - e * g),
        (c * h - b * i, a * i - c * g, b * g - a * h),
        (b * f - c * e, c * d - a * f, a * e - b * d),
    )
    out = np.empty(mass.shape)
    with np.errstate(all="ignore"):
        det = a * cof[0][0] + b * cof[0][1] + c * cof[0][2]
        bound = np.sqrt((a * a + b * b + c * c) * (d * d + e * e + f * f) * (g * g + h * h + i * i))
        for r in range(3):
            out[:, r, :] = (
                cof[0][r][:, None] * stiffness[:, 0, :]
                + cof[1][r][:, None] * stiffness[:, 1, :]
                + cof[2][r][:, None] * stiffness[:, 2, :]
            ) / det[:, None]
    out[:, 3, :] = stiffness[:, 3, :]
    suspect = ~(np.abs(det) > NEAR_SINGULAR * bound)  # NaN included
    if suspect.any():
        out[suspect] = np.linalg.solve(mass[suspect], stiffness[suspect])
    return out.reshape(shape)


def _bordered(mass: np.ndarray) -> bool:
    """Whether every matrix of the stack is [[M3, 0], [0, 1]]: last row and column (0, 0, 0, 1)."""
    return bool(np.all(mass[..., 3, :3] == 0) and np.all(mass[..., :3, 3] == 0) and np.all(mass[..., 3, 3] == 1))


def eigen(state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues [1/s] and unit eigenvectors (columns) of a stack of state matrices."""
    return np.linalg.eig(state)
