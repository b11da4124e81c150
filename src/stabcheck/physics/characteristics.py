"""Eigenvalues to mode characteristics (docs/physics.md §1.5).

For an oscillatory pair lambda = sigma +/- j omega: natural frequency
omega_n = |lambda| [rad/s], damping ratio zeta = -sigma/omega_n, damped period
T = 2 pi / omega [s]. For any root: time to half ln2/(-sigma) when sigma < 0,
time to double ln2/sigma when sigma > 0 [s]. For a real root: time constant
tau = -1/lambda [s] when lambda < 0. No damping ratio for real roots: a zeta of
+/-1 for a real root misleads. Signs are kept, so an unstable mode says so.

References
----------
Lecture notes section 1.4 ("periodic time"); MIL-F-8785C section 6.2.1 (time to
double amplitude T2 = 0.693/sigma).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from stabcheck.numbers import optional_float
from stabcheck.physics import rows as by_columns

LN2 = math.log(2.0)
# A root whose imaginary part is below this fraction of its modulus is real.
REAL_TOLERANCE = 1e-9
# A real part below this fraction of the motion's largest |lambda| is rounding, not a mode: it is set to 0 and the
# root is neutral (a 4x4 eigenvalue is accurate to about 1e-16 |lambda|max times its condition number, so 1e-10
# leaves a wide margin; a physical spiral root is 1e-3 of the roll root or more, far above it).
NEUTRAL_TOLERANCE = 1e-10


def natural_frequency(eigenvalue: complex | np.ndarray) -> np.ndarray | float:
    """omega_n = |lambda|. [rad/s]"""
    return np.abs(eigenvalue)


def damping_ratio(eigenvalue: complex | np.ndarray) -> np.ndarray | float:
    """zeta = -Re(lambda) / |lambda|. [-]"""
    eigenvalue = np.asarray(eigenvalue, complex)
    with np.errstate(all="ignore"):
        return -eigenvalue.real / np.abs(eigenvalue)


def damped_period(eigenvalue: complex | np.ndarray) -> np.ndarray | float:
    """T = 2 pi / |Im(lambda)|; inf for a real root. [s]"""
    with np.errstate(divide="ignore"):
        return 2 * np.pi / np.abs(np.asarray(eigenvalue, complex).imag)


def is_real(eigenvalue: complex | np.ndarray, tolerance: float = REAL_TOLERANCE) -> np.ndarray | np.bool_:
    """True where |Im(lambda)| <= tolerance |lambda|."""
    eigenvalue = np.asarray(eigenvalue, complex)
    return np.abs(eigenvalue.imag) <= tolerance * np.abs(eigenvalue)


@dataclass(frozen=True, slots=True)
class Characteristics:
    """What a mode's roots mean to a pilot; every time in s, frequency in rad/s.

    ``eigenvalues`` [1/s]: both roots of a pair, or each real root. The other
    fields describe the governing root (the pair's, or the real root with the
    largest real part) and are None where they do not apply.
    """

    eigenvalues: tuple
    natural_frequency: float | None
    damping_ratio: float | None
    period: float | None
    time_to_half: float | None
    time_to_double: float | None
    time_constant: float | None

    @property
    def oscillatory(self) -> bool:
        return self.period is not None

    @property
    def neutral(self) -> bool:
        """Whether the governing root lies on the imaginary axis (within rounding, see NEUTRAL_TOLERANCE)."""
        return self.max_real_part == 0.0

    @property
    def max_real_part(self) -> float:
        """The largest real part of the mode's roots. [1/s]"""
        return max(z.real for z in self.eigenvalues)


def characteristics_stack(roots: np.ndarray, member: np.ndarray | None = None, scale: np.ndarray | None = None) -> dict:
    """Characteristics of one mode in each of N conditions, as arrays (NaN where a field does not apply).

    ``roots`` (N, K) [1/s]; ``member`` (N, K) bool, the roots of the mode (at most two per row; default all).
    Returns ``count`` (N,) roots in the mode; ``eigenvalues`` (N, 2) the mode's roots as Characteristics
    lists them (a pair as (governing, its conjugate); real roots with Im set to 0; sorted by (-Im, -Re);
    NaN padding); ``oscillatory`` (N,) bool; ``governing`` (N,) complex; ``sigma`` (N,) the largest
    Re(lambda) [1/s]; ``natural_frequency`` [rad/s], ``damping_ratio`` [-], ``period``, ``time_to_half``,
    ``time_to_double``, ``time_constant`` [s].

    ``scale`` (N,) [1/s]: the largest |lambda| of the motion the roots belong to; a real part within
    NEUTRAL_TOLERANCE * scale of zero is taken as 0 (neutral: no time to half, double or time constant), so a
    root of 2e-16 relative to the motion is not reported as a divergence with a time to double of 3e15 s.
    """
    roots = np.asarray(roots, complex)
    n, k = roots.shape
    if member is not None and n > 1 and not np.any(member):
        # No row holds the mode: every row's arrays are those of an empty row, whatever its roots.
        one = characteristics_stack(roots[:1], np.zeros((1, k), bool))
        return {key: np.repeat(value, n, axis=0) for key, value in one.items()}
    if member is None and k <= 2:
        return _every_root(_prepared(roots, scale))
    member = np.ones((n, k), bool) if member is None else np.asarray(member, bool)
    return _characteristics(_prepared(roots, scale), member)


def _prepared(roots: np.ndarray, scale: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """What characteristics_stack needs of the roots alone, whatever the mode: (real (N, K) bool, snapped (N, K)
    the roots with rounding real parts set to 0 and real roots' Im set to 0)."""
    if scale is not None:
        rounding = np.abs(roots.real) <= NEUTRAL_TOLERANCE * np.asarray(scale, float).reshape(-1, 1)
        roots = np.where(rounding, 1j * roots.imag, roots)
    real = np.asarray(is_real(roots))
    return real, np.where(real, roots.real + 0j, roots)


def characteristics_modes(
    roots: np.ndarray, mode: np.ndarray, codes: Iterable[int], scale: np.ndarray | None = None
) -> dict:
    """characteristics_stack of each mode code in ``codes``: code -> arrays, ``mode`` (N, K) the code of each root.

    The same arrays as ``characteristics_stack(roots, mode == code, scale)`` for each code, the work on the
    roots alone done once.
    """
    roots = np.asarray(roots, complex)
    prepared = _prepared(roots, scale)
    out = {}
    for code in codes:
        member = mode == code
        out[code] = characteristics_stack(roots, member) if not member.any() else _characteristics(prepared, member)
    return out


def _every_root(prepared: tuple) -> dict:
    """_characteristics with every one of K <= 2 roots in the mode (the same arrays, without the member search)."""
    real, snapped = prepared
    n, k = snapped.shape
    count = np.full(n, k, np.int64)
    pair = (~real[:, 0] & ~real[:, 1]) if k == 2 else np.zeros(n, bool)
    first = snapped[:, 0].copy()
    second = snapped[:, 1].copy() if k == 2 else np.full(n, np.nan + 0j)
    return _from_members(first, second, count, pair)


def _characteristics(prepared: tuple, member: np.ndarray) -> dict:
    real, snapped = prepared
    n = member.shape[0]
    count = by_columns.count(member)
    pair = (count == 2) & (by_columns.count(member & ~real) == 2)
    # The first two members of each row, in index order (a mode holds one or two roots).
    rows = np.arange(n)
    first_index = np.argmax(member, axis=1)
    rest = member.copy()
    rest[rows, first_index] = False
    first = np.where(member[rows, first_index], snapped[rows, first_index], np.nan)
    second = snapped[rows, np.argmax(rest, axis=1)]
    second = np.where(count >= 2, second, np.nan + 0j)
    return _from_members(first, second, count, pair)


def _from_members(first: np.ndarray, second: np.ndarray, count: np.ndarray, pair: np.ndarray) -> dict:
    """The arrays of characteristics_stack from each row's first two member roots (NaN when absent)."""
    n = count.shape[0]
    with np.errstate(all="ignore"):
        # governing root: of a pair the one with the larger Im; else the larger Re (the first on a tie)
        pair_first = first.imag >= second.imag
        real_first = ~(second.real > first.real)
        governing = np.where(pair, np.where(pair_first, first, second), np.where(real_first, first, second))
        governing = np.where(count >= 2, governing, first)
        a = np.where(pair, governing, first)
        b = np.where(pair, np.conj(governing), second)
        swap = (count >= 2) & ((-b.imag < -a.imag) | ((-b.imag == -a.imag) & (-b.real < -a.real)))
        eigenvalues = np.stack([np.where(swap, b, a), np.where(swap, a, b)], axis=1)
        sigma = governing.real
        modulus = natural_frequency(np.ascontiguousarray(governing))
        nan = np.full(n, np.nan)
        out = {
            "count": count,
            "eigenvalues": eigenvalues,
            "oscillatory": pair,
            "governing": governing,
            "sigma": sigma,
            "natural_frequency": np.where(pair, modulus, nan),
            "damping_ratio": np.where(pair, damping_ratio(np.ascontiguousarray(governing)), nan),
            "period": np.where(pair, damped_period(np.ascontiguousarray(governing)), nan),
            "time_to_half": np.where(sigma < 0, LN2 / -sigma, nan),
            "time_to_double": np.where(sigma > 0, LN2 / sigma, nan),
            "time_constant": np.where(~pair & (sigma < 0), -1.0 / sigma, nan),
        }
    out["sigma"] = np.where(count > 0, sigma, np.nan)
    return out


def characteristics_row(arrays: dict, i: int) -> Characteristics:
    """The Characteristics view of row ``i`` of characteristics_stack arrays."""
    count = int(arrays["count"][i])
    return Characteristics(
        eigenvalues=tuple(complex(z) for z in arrays["eigenvalues"][i, :count]),
        natural_frequency=optional_float(arrays["natural_frequency"][i]),
        damping_ratio=optional_float(arrays["damping_ratio"][i]),
        period=optional_float(arrays["period"][i]),
        time_to_half=optional_float(arrays["time_to_half"][i]),
        time_to_double=optional_float(arrays["time_to_double"][i]),
        time_constant=optional_float(arrays["time_constant"][i]),
    )
