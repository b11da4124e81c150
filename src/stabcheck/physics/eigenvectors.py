"""Eigenvectors of a stack of real 4 x 4 state matrices from their roots: a column of adj(A - lambda I).

``numpy.linalg.eig`` returns LAPACK's eigenvectors (dgeev: Hessenberg QR, then back-substitution in
the Schur form), which costs about two thirds again as much as the roots alone (``numpy.linalg.eigvals``).
For a simple root lambda of A, B = A - lambda I has rank 3 and the adjugate identity

    B adj(B) = det(B) I = 0

makes every column of adj(B) an eigenvector of A for lambda, or zero (Horn & Johnson, Matrix
Analysis, 2nd ed., section 0.8.2: rank adj(B) = 1 when rank B = n - 1, and then adj(B) = c v w^T with
v, w the right and left eigenvectors). Column j of adj(B) is the cofactors of row j of B,
C_jk = (-1)^(j+k) det(B without row j and column k): here j = 3, by Laplace expansion along row 2 of
the 2 x 2 minors of rows 0 and 1. Column 3 is c w_3 v: it vanishes only when the left eigenvector has
no last component. In stabcheck's state matrices row 3 is the kinematic row (theta' = q;
phi' = p + r tan theta0) and w_3 carries the gravity terms, so column 3 is the well-scaled one. A root
where it is not accurate takes LAPACK's vectors (below), so the choice costs only speed.

All arithmetic is real (A is real; B's imaginary part is -Im(lambda) on the diagonal only), with +, -
and * of IEEE doubles, each rounded once, element by element, on one contiguous array per root slot:
a row gives the same bits alone or in any stack, on any machine (no fused multiply-add: numpy's
complex product may fuse). The second root of a conjugate pair takes the conjugate of the first's
vector (A is real), which is not computed again where every row of the stack has a pair there.

Scale as LAPACK's (dgeev): unit Euclidean norm, the component of greatest modulus real (here also
positive; LAPACK leaves its sign). Every consumer in stabcheck is invariant under a complex scale of
a vector: the content fractions (physics.identification.content: ratios of magnitudes), the mode shapes
(physics.shapes: components divided by the largest), phi/beta (a ratio of two components) and the
rotation to stability axes (motion_stack._rotate: linear in the vector).

A root is accepted when (s = max(max_ij |A_ij|, max_k |lambda_k|) of its row [1/s]):

- it is apart from the other roots, min_k |lambda - lambda_k| >= GAP s: a near-repeated or defective
  root (a Jordan block: numpy.linalg.eigvals splits it by about sqrt(eps) s) has an ill-determined
  eigenvector (its error grows as 1 / gap; Golub & Van Loan, Matrix Computations, 4th ed., 7.2.4);
- the column is not negligible, ||adj col|| >= TINY s^3 (it is 0 at an exact multiple root);
- the residual of the unit vector v is small, ||A v - lambda v|| <= RESIDUAL s: v is an exact
  eigenvector of A + E with ||E|| = ||A v - lambda v|| (Golub & Van Loan, 7.1.6 and 7.6.1, the
  backward error of an approximate eigenvector, as for inverse iteration).

``eig_stack`` gives a row with any root not accepted the roots and vectors of ``numpy.linalg.eig``:
a rule on that row's numbers only.

Units: A [1/s] (x' = A x), lambda [1/s]; vectors dimensionless, in the state of A.
"""

from __future__ import annotations

import numpy as np

# Acceptance thresholds, dimensionless, against the scale s of the row (see the module docstring).
GAP = 1e-6
TINY = 1e-12
RESIDUAL = 1e-12

# A complex array as (re, im); im None is a real value.
_Pair = tuple[np.ndarray, np.ndarray | None]


def _mul(x: _Pair, y: _Pair) -> _Pair:
    """Product of (re, im) pairs; im None is a real value (a product with it costs fewer operations)."""
    xr, xi = x
    yr, yi = y
    if xi is None and yi is None:
        return xr * yr, None
    if xi is None:
        return xr * yr, xr * yi
    if yi is None:
        return xr * yr, xi * yr
    return xr * yr - xi * yi, xr * yi + xi * yr


def _sub(x: _Pair, y: _Pair) -> _Pair:
    """x - y on (re, im) pairs."""
    xr, xi = x
    yr, yi = y
    im = xi if yi is None else (-yi if xi is None else xi - yi)
    return xr - yr, im


def _add(x: _Pair, y: _Pair) -> _Pair:
    """x + y on (re, im) pairs."""
    xr, xi = x
    yr, yi = y
    im = xi if yi is None else (yi if xi is None else xi + yi)
    return xr + yr, im


def _cofactors_of_row3(a: list, lam_re: np.ndarray, lam_im: np.ndarray) -> list:
    """(C_30, C_31, C_32, C_33) of B = A - lambda I as (re, im) pairs of (N,) arrays: column 3 of adj(B).

    ``a``: entries A_rc [1/s] as a[r][c], (N,) arrays (one per matrix of the stack); lam_re, lam_im (N,)
    [1/s], one root of each matrix. C_3k = (-1)^(3+k) det(B[0:3, columns other than k]), the 3 x 3 determinant by
    expansion along its last row (row 2 of B) with the 2 x 2 minors of rows 0 and 1:
    det = B_2,c0 m(c1, c2) - B_2,c1 m(c0, c2) + B_2,c2 m(c0, c1), m(p, q) = B_0p B_1q - B_0q B_1p."""
    diagonal = [(a[r][r] - lam_re, -lam_im) for r in range(3)]

    def entry(r: int, c: int) -> _Pair:
        return diagonal[r] if r == c else (a[r][c], None)

    minor = {
        (p, q): _sub(_mul(entry(0, p), entry(1, q)), _mul(entry(0, q), entry(1, p)))
        for p in range(4)
        for q in range(p + 1, 4)
    }
    out = []
    for k in range(4):
        c0, c1, c2 = (c for c in range(4) if c != k)
        first, second, third = (
            _mul(entry(2, c0), minor[c1, c2]),
            _mul(entry(2, c1), minor[c0, c2]),
            _mul(entry(2, c2), minor[c0, c1]),
        )
        if k % 2:  # (-1)^(3+k) = +1
            out.append(_add(_sub(first, second), third))
        else:  # -det = second - first - third
            out.append(_sub(_sub(second, first), third))
    return out


def _unit(column: list) -> tuple[list, list, np.ndarray]:
    """The column (4 (re, im) pairs of (N,) arrays) scaled as LAPACK's: re, im (4 lists of (N,)), its norm (N,)."""
    re = [x for x, _ in column]
    im = [np.zeros_like(x) if y is None else y for x, y in column]
    modulus = [x * x + y * y for x, y in zip(re, im, strict=True)]
    top, top_modulus = np.zeros(re[0].shape, np.int8), modulus[0]  # the first of greatest modulus
    top_re, top_im = re[0], im[0]
    for k in range(1, 4):
        better = modulus[k] > top_modulus
        top = np.where(better, k, top)
        top_modulus = np.where(better, modulus[k], top_modulus)
        top_re, top_im = np.where(better, re[k], top_re), np.where(better, im[k], top_im)
    with np.errstate(all="ignore"):
        length = np.sqrt(modulus[0] + modulus[1] + modulus[2] + modulus[3])
        pm = np.sqrt(top_modulus) * length
        sr, si = top_re / pm, -top_im / pm  # times conj(p) / (|p| |v|): p real positive, |v| 1
        ur = [x * sr - y * si for x, y in zip(re, im, strict=True)]
        ui = [np.where(top == k, 0.0, x * si + y * sr) for k, (x, y) in enumerate(zip(re, im, strict=True))]
    return ur, ui, length


def _accepted(
    a: list, lam_re: np.ndarray, lam_im: np.ndarray, scale: np.ndarray, vr: list, vi: list, length: np.ndarray
) -> np.ndarray:
    """(N,) True where ||adj col|| = ``length`` >= TINY s^3 and ||A v - lambda v|| <= RESIDUAL s, with
    s = ``scale`` [1/s] and v = vr + i vi (4 states) of unit norm (NaN compares False: not accepted)."""
    total = np.zeros(lam_re.shape)
    for i in range(4):
        rr = a[i][0] * vr[0] + a[i][1] * vr[1] + a[i][2] * vr[2] + a[i][3] * vr[3] - (lam_re * vr[i] - lam_im * vi[i])
        ri = a[i][0] * vi[0] + a[i][1] * vi[1] + a[i][2] * vi[2] + a[i][3] * vi[3] - (lam_re * vi[i] + lam_im * vr[i])
        total = total + (rr * rr + ri * ri)
    with np.errstate(all="ignore"):
        return (length >= TINY * scale**3) & (np.sqrt(total) <= RESIDUAL * scale)


def _gaps(lam: np.ndarray) -> np.ndarray:
    """(4, N): min over the other roots of |lambda_i - lambda_k| [1/s], roots lam (4, N) complex."""
    re, im = lam.real, lam.imag
    gap = np.full(lam.shape, np.inf)
    for i in range(4):
        for k in range(i + 1, 4):
            dr, di = re[i] - re[k], im[i] - im[k]
            d = np.sqrt(dr * dr + di * di)
            gap[i] = np.minimum(gap[i], d)
            gap[k] = np.minimum(gap[k], d)
    return gap


def adjugate_vectors(state: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit eigenvectors (N, 4 states, 4 roots) of real matrices ``state`` (N, 4, 4) [1/s] for their roots
    ``values`` (N, 4) [1/s], and a mask (N, 4) of the roots accepted (see the module docstring); a root not
    accepted may have any vector, NaN included."""
    state = np.asarray(state, float)
    values = np.asarray(values, complex)
    n = state.shape[0]
    entries = np.ascontiguousarray(state.reshape(n, 16).T)  # (16, N): A_rc at 4 r + c, each a contiguous row
    a = [[entries[4 * r + c] for c in range(4)] for r in range(4)]
    lam = np.ascontiguousarray(values.T)  # (4, N)
    lam_re, lam_im = np.ascontiguousarray(lam.real), np.ascontiguousarray(lam.imag)
    with np.errstate(all="ignore"):
        scale = np.maximum(np.abs(entries).max(axis=0), np.sqrt(lam_re * lam_re + lam_im * lam_im).max(axis=0))
    vectors = np.empty((4, 4, n), complex)  # (state, root, N)
    ok = _gaps(lam) >= GAP * scale
    accepted = np.empty((4, n), bool)
    for k in range(4):
        # the second root of a pair (eigvals gives it after the first, Im < 0, the exact conjugate) takes the
        # conjugate of the first's vector: a rule on the row's roots alone; not computed when every row has it
        second = (lam_im[k] < 0) & (lam[k] == lam[k - 1].conj()) if k else np.zeros(n, bool)
        if k and second.all():
            vectors[:, k] = vectors[:, k - 1].conj()
            accepted[k] = accepted[k - 1]
            continue
        vr, vi, length = _unit(_cofactors_of_row3(a, lam_re[k], lam_im[k]))
        accepted[k] = _accepted(a, lam_re[k], lam_im[k], scale, vr, vi, length)
        for i in range(4):
            vectors[i, k].real, vectors[i, k].imag = vr[i], vi[i]
        if second.any():
            vectors[:, k, second] = vectors[:, k - 1, second].conj()
            accepted[k, second] = accepted[k - 1, second]
    return vectors.transpose(2, 0, 1), (ok & accepted).T


def eig_stack(state: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Roots (N, 4) [1/s], unit eigenvectors (N, 4 states, 4 roots) and the fallback mask (N,) of real 4 x 4
    matrices ``state`` (N, 4, 4) [1/s].

    Roots by ``numpy.linalg.eigvals``, vectors by ``adjugate_vectors``; a row with any root not accepted
    takes its roots and vectors from ``numpy.linalg.eig`` (``fallback`` True there). Raises
    numpy.linalg.LinAlgError as those do (no convergence).
    """
    values = np.asarray(np.linalg.eigvals(state), complex)
    vectors, ok = adjugate_vectors(state, values)
    fallback = np.logical_not(ok.all(axis=1))
    if fallback.any():
        vectors = np.array(vectors)  # a copy, contiguous as (N, 4, 4), to write the fallback rows into
        roots, columns = np.linalg.eig(state[fallback])
        values[fallback] = roots
        vectors[fallback] = columns
    return values, vectors, fallback
