"""One motion of N flight conditions through the numeric pipeline: the MotionStack of physics.stack.

``analyse_motion`` takes the rows of a ConditionStack that give one motion's derivatives through

    matrices (equations.py) -> M^-1 K -> roots and eigenvectors (eigenvectors.eig_stack; a row
    that fails gets a benign stand-in and its error) -> stability axes (axes.py) -> non-dimensional parameters
    (nondimensional.py) -> the notes' asymptotic roots (asymptotic.py) -> the scored naming
    (identification.identify_stack) -> characteristics per mode (characteristics.characteristics_modes)

and scatters the results back into arrays of all N rows (NaN, -1 or False where the motion is
absent). As physics.stack: a row gives the same numbers, to rounding, alone or in a larger stack.
References: docs/physics.md §1.1-1.6; the modules named above.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from stabcheck.physics import asymptotic, axes, equations, identification, nondimensional, shapes
from stabcheck.physics import rows as by_columns
from stabcheck.physics.characteristics import characteristics_modes
from stabcheck.physics.eigenvectors import eig_stack
from stabcheck.physics.failure import NO_CONVERGENCE, SINGULAR, Failure
from stabcheck.vocabulary import DUTCH_ROLL, MOTIONS, PHUGOID, ROLL_SPIRAL, ROLL_SUBSIDENCE, SHORT_PERIOD, SPIRAL

if TYPE_CHECKING:
    from stabcheck.physics.stack import ConditionStack


@dataclass
class MotionStack:
    """One motion of a StackAnalysis: roots (N, 4) [1/s], eigenvectors (N, 4, 4) (columns; ``vectors`` in the
    file's axes, ``stability_vectors`` with u, w or p, r rotated to stability axes; None when not kept), the
    naming (identification.StackAssignment), asymptotic roots per mode [1/s] and characteristics arrays per mode
    code."""

    motion: str
    present: np.ndarray
    roots: np.ndarray
    vectors: np.ndarray | None
    stability_vectors: np.ndarray | None
    assignment: identification.StackAssignment
    exact: dict
    asymptotic: dict
    phi_over_beta: np.ndarray | None = None
    stability_keys: tuple = ()


def _solve_rows(
    mass: np.ndarray, stiffness: np.ndarray, rows: np.ndarray, errors: dict
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """State matrices M^-1 K of the rows, eigenvalues and eigenvectors (physics.eigenvectors.eig_stack: LAPACK's
    roots, the vectors from them, LAPACK's vectors where those are not accurate); a row that fails gets a benign
    stand-in and its physics.failure.Failure in ``errors`` (row index -> Failure), so it affects no other row."""
    n = mass.shape[0]
    bad = np.zeros(n, bool)
    try:
        state = equations.state_matrix(mass, stiffness)
    except np.linalg.LinAlgError:
        state = np.empty_like(stiffness)
        for k in range(n):
            try:
                state[k] = equations.state_matrix(mass[k], stiffness[k])
            except np.linalg.LinAlgError as exc:
                bad[k] = True
                errors.setdefault(int(rows[k]), Failure(SINGULAR, str(exc)))
    finite = np.isfinite(state).all(axis=(1, 2))
    for j in np.flatnonzero(~finite & ~bad):
        try:
            np.linalg.eig(state[j])
        except np.linalg.LinAlgError as exc:
            errors.setdefault(int(rows[j]), Failure(NO_CONVERGENCE, str(exc)))
        bad[j] = True
    state[bad] = np.diag([-1.0, -2.0, -3.0, -4.0])
    try:
        values, vectors, _ = eig_stack(state)
    except np.linalg.LinAlgError:  # no convergence in some row: find it (each row as a stack of one)
        values = np.empty((n, 4), complex)
        vectors = np.empty((n, 4, 4), complex)
        for k in range(n):
            try:
                one = eig_stack(state[k : k + 1])
                values[k], vectors[k] = one[0][0], one[1][0]
            except np.linalg.LinAlgError as exc:
                errors.setdefault(int(rows[k]), Failure(NO_CONVERGENCE, str(exc)))
                bad[k] = True
                values[k], vectors[k] = np.nan, np.nan
    values = np.asarray(values, complex)
    vectors = np.asarray(vectors, complex)
    values[bad] = np.nan
    return values, vectors, bad


def _rotate(vectors: np.ndarray, alpha0: np.ndarray, rows: tuple) -> np.ndarray:
    """Eigenvectors with components ``rows`` rotated from body to stability axes (docs/physics.md §1.4); a row at
    alpha0 0 is unchanged (``vectors`` itself when every row is)."""
    level = alpha0 == 0
    if level.all():
        return vectors
    cos, sin = np.cos(alpha0)[:, None], np.sin(alpha0)[:, None]
    i, j = rows
    x, z = vectors[:, i], vectors[:, j]
    out = vectors.copy()
    out[:, i] = cos * x + sin * z
    out[:, j] = -sin * x + cos * z
    if level.any():
        out[level] = vectors[level]
    return out


def _phi_over_beta(motion: MotionStack, V: np.ndarray) -> np.ndarray:
    """|phi/beta|_d [rad/rad] of the Dutch roll from the eigenvector of its governing root (beta = v/V);
    NaN when the Dutch roll is not found or the ratio is not finite (shapes.phi_over_beta)."""
    mode = motion.assignment.mode
    member = mode == identification.Mode.DUTCH_ROLL
    roots = motion.roots
    # governing index: max over the members of (Im > 0, Re), the first on a tie
    key_im = np.where(member, (roots.imag > 0).astype(float), -np.inf)
    key_re = np.where(member, roots.real, -np.inf)
    best = np.zeros(len(V), int)
    for k in range(1, 4):
        better = (key_im[:, k] > key_im[np.arange(len(V)), best]) | (
            (key_im[:, k] == key_im[np.arange(len(V)), best]) & (key_re[:, k] > key_re[np.arange(len(V)), best])
        )
        best = np.where(better, k, best)
    vector = np.take_along_axis(motion.vectors, best[:, None, None], axis=2)[:, :, 0]
    ratio = shapes.phi_over_beta(vector, V)
    ok = by_columns.any4(member) & np.isfinite(ratio)
    return np.where(ok, np.abs(ratio), np.nan)


def analyse_motion(
    stack: ConditionStack, motion: str, t_star: np.ndarray, nd: dict, stability: dict, errors: dict, keep_vectors: bool
) -> tuple[MotionStack, np.ndarray]:
    n = stack.n
    f = stack.flight
    present = stack.present[motion]
    rows = np.flatnonzero(present)
    every = len(rows) == n
    sel = slice(None) if every else rows

    def pick(x: np.ndarray) -> np.ndarray:
        return x[sel]

    d = {k: pick(v) for k, v in stack.block(motion).items()}
    V, alpha0, gamma0, g, m = (pick(f[k]) for k in ("V", "alpha0", "gamma0", "g", "m"))
    rho, S, CL = pick(f["rho"]), pick(f["S"]), pick(f["CL"])
    U0, W0 = V * np.cos(alpha0), V * np.sin(alpha0)
    theta0 = alpha0 + gamma0
    if motion == MOTIONS[0]:
        B, c = pick(f["B"]), pick(f["c"])
        mass, stiffness = equations.longitudinal_matrices(d, m, B, U0, W0, theta0, g)
    else:
        A, C, E = pick(f["A"]), pick(f["C"]), pick(f["E"])
        mass, stiffness = equations.lateral_matrices(d, m, A, C, E, U0, W0, theta0, g)
    values, vectors, bad = _solve_rows(mass, stiffness, rows, errors)
    if motion == MOTIONS[0]:
        ds = axes.longitudinal_to_stability(d, alpha0)
        p = nondimensional.longitudinal_parameters(ds, m, B, rho, V, S, c)
        extra = {"B": B}
        svectors = _rotate(vectors, alpha0, (0, 1))
        ts = pick(t_star)
        ph_roots, ph_omega, ph_zeta = asymptotic.phugoid(p["xu"], p["zu"], CL)
        sp_roots, sp_omega, sp_zeta = asymptotic.short_period(p["zw"], p["mq"], p["mwdot"], p["mw"], p["mu_c"], p["b_"])
        with np.errstate(all="ignore"):
            targets = np.concatenate([ph_roots / ts[:, None], sp_roots / ts[:, None]], axis=1)
        scales = np.stack([1.0 / V, 1.0 / V, c / (2.0 * V), np.ones_like(V)], 1)
        formulas: dict[str, tuple[np.ndarray, np.ndarray | None, np.ndarray | None]]
        formulas = {PHUGOID: (ph_roots, ph_omega, ph_zeta), SHORT_PERIOD: (sp_roots, sp_omega, sp_zeta)}
    else:
        ds, A_s, C_s, E_s = axes.lateral_to_stability(d, A, C, E, alpha0)
        p = nondimensional.lateral_parameters(ds, m, A_s, C_s, rho, V, S, pick(f["b"]))
        extra = {"A": A_s, "C": C_s, "E": E_s}
        svectors = _rotate(vectors, alpha0, (1, 2))
        ts = pick(t_star)
        dr_roots, dr_omega = asymptotic.dutch_roll(p["nv"], p["mu_s"], p["c_"])
        rs = asymptotic.roll_subsidence(p["lv"], p["lp"], p["nv"], p["np"], p["a_"], p["c_"], CL)
        sm = asymptotic.spiral(p["lv"], p["lp"], p["lr"], p["nv"], p["np"], p["nr"], p["c_"], CL)
        rsq = asymptotic.roll_spiral_quadratic(
            p["lv"], p["lp"], p["lr"], p["nv"], p["np"], p["nr"], p["a_"], p["c_"], CL
        )
        with np.errstate(all="ignore"):
            targets = np.concatenate(
                [dr_roots / ts[:, None], rsq[..., :1] / ts[:, None], rsq[..., 1:] / ts[:, None]], axis=1
            )
        b = pick(f["b"])
        scales = np.stack([1.0 / V, b / (2.0 * V), b / (2.0 * V), np.ones_like(V)], 1)
        formulas = {
            DUTCH_ROLL: (dr_roots, dr_omega, None),
            ROLL_SUBSIDENCE: (rs, None, None),
            SPIRAL: (sm, None, None),
            ROLL_SPIRAL: (rsq, None, None),
        }
    for k, v in {**ds, **extra}.items():
        stability[k] = _scatter(np.asarray(v, float), rows, n, every)
    for k, v in p.items():
        nd[k] = _scatter(np.asarray(v, float), rows, n, every)
    scaled = svectors * scales[:, :, None]
    assignment = identification.identify_stack(motion, values, scaled, targets)
    scale = by_columns.greatest(np.abs(values))  # near-neutral is judged relative to the motion (characteristics.py)
    exact = characteristics_modes(
        values, assignment.mode, (*identification.BASE[motion], identification.COUPLED_CODE[motion]), scale
    )
    approx = {}
    for name, (roots_nd, omega, zeta) in formulas.items():
        approx[name] = asymptotic.asymptotic_arrays(
            roots_nd, ts, exact[identification.MODE_CODE[name]], omega, zeta, asymptotic.REASONS[name]
        )
    result = MotionStack(
        motion,
        present[sel] if every else np.ones(len(rows), bool),
        values,
        vectors,
        svectors,
        assignment,
        exact,
        approx,
    )
    result.stability_keys = (*ds, *extra)
    if motion == MOTIONS[1]:
        result.phi_over_beta = _phi_over_beta(result, V)
    if not keep_vectors:
        result.vectors = result.stability_vectors = None
    if not every:
        result = _scatter_motion(result, rows, n)
    return result, _scatter(bad, rows, n, every, False)


def _scatter(values: np.ndarray, rows: np.ndarray, n: int, every: bool, fill: bool | None = None) -> np.ndarray:
    """(n, ...) with ``values`` at ``rows`` and ``fill`` (default NaN) elsewhere; ``values`` itself when every row."""
    values = np.asarray(values)
    if every:
        return np.broadcast_to(values, (n,) + values.shape[1:]).copy() if values.ndim == 0 else values
    dtype = np.result_type(values.dtype, float) if fill is None else values.dtype
    out = np.full((n,) + values.shape[1:], np.nan if fill is None else fill, dtype=dtype)
    out[rows] = values
    return out


def _scatter_tree(x: Any, rows: np.ndarray, n: int) -> Any:
    if isinstance(x, dict):
        return {k: _scatter_tree(v, rows, n) for k, v in x.items()}
    if isinstance(x, np.ndarray) and x.ndim >= 1:
        fill = False if x.dtype == bool else (-1 if x.dtype.kind == "i" else np.nan)
        out = np.full((n,) + x.shape[1:], fill, dtype=x.dtype)
        out[rows] = x
        return out
    return x


def _scatter_motion(m: MotionStack, rows: np.ndarray, n: int) -> MotionStack:
    a = m.assignment
    names = [f.name for f in dataclasses.fields(a) if f.name not in ("motion", "pattern_codes")]
    fields = {k: _scatter_tree(getattr(a, k), rows, n) for k in names}
    fields["pattern_codes"] = a.pattern_codes
    fields["unidentified"][np.setdiff1d(np.arange(n), rows)] = True
    present = np.zeros(n, bool)
    present[rows] = True
    return MotionStack(
        m.motion,
        present,
        _scatter_tree(m.roots, rows, n),
        _scatter_tree(m.vectors, rows, n),
        _scatter_tree(m.stability_vectors, rows, n),
        identification.StackAssignment(a.motion, **fields),
        _scatter_tree(m.exact, rows, n),
        _scatter_tree(m.asymptotic, rows, n),
        _scatter_tree(m.phi_over_beta, rows, n),
        m.stability_keys,
    )
