"""U.S. Standard Atmosphere, 1976: density at a geometric altitude.

Supported range: geometric altitude -5 000 m to 86 000 m (-16 404 ft to
282 152 ft), the range over which the 1976 standard defines its seven
layers of linear temperature in geopotential altitude.

References
----------
U.S. Standard Atmosphere, 1976, NOAA-S/T 76-1562, Table 4 (layer bases and
lapse rates) and equations 23, 33a and 33b (geopotential altitude, pressure).
"""

from __future__ import annotations

from itertools import pairwise
from typing import overload

import numpy as np

G0 = 9.80665  # standard gravity [m/s^2]
R_STAR = 8.31432  # universal gas constant of the 1976 standard [J/(mol K)]
M0 = 0.0289644  # sea-level molar mass of air [kg/mol]
R_EARTH = 6_356_766.0  # effective earth radius for geopotential altitude [m]
P0 = 101_325.0  # sea-level pressure [Pa]
FOOT = 0.3048  # [m]
KNOT = 1852.0 / 3600.0  # [m/s], exact (the international nautical mile per hour)
SLUG_PER_FT3 = 0.3048**3 / 14.593902937  # one kg/m^3 in slug/ft^3

MIN_ALTITUDE_M = -5_000.0
MAX_ALTITUDE_M = 86_000.0

# (geopotential base altitude [m], base temperature [K], lapse rate [K/m]) for
# each layer from 0 m geopotential; Table 4 of the 1976 standard.
_LAYERS = (
    (0.0, 288.15, -0.0065),
    (11_000.0, 216.65, 0.0),
    (20_000.0, 216.65, 0.001),
    (32_000.0, 228.65, 0.0028),
    (47_000.0, 270.65, 0.0),
    (51_000.0, 270.65, -0.0028),
    (71_000.0, 214.65, -0.002),
)


def _base_pressures() -> tuple[float, ...]:
    pressures = [P0]
    for (h0, t0, lapse), (h1, _, _) in pairwise(_LAYERS):
        pressures.append(_layer_pressure(pressures[-1], t0, lapse, h1 - h0))
    return tuple(pressures)


@overload
def _layer_pressure(p_base: float, t_base: float, lapse: float, dh: float) -> float: ...
@overload
def _layer_pressure(p_base: float, t_base: float, lapse: float, dh: np.ndarray) -> np.ndarray: ...
def _layer_pressure(p_base: float, t_base: float, lapse: float, dh: np.ndarray | float) -> np.ndarray | float:
    """Pressure dh (a number or an array) above a layer base, 1976 standard eqs. 33a (lapse) and 33b (isothermal)."""
    if lapse == 0.0:
        return p_base * np.exp(-G0 * M0 * dh / (R_STAR * t_base))
    return p_base * (t_base / (t_base + lapse * dh)) ** (G0 * M0 / (R_STAR * lapse))


_BASE_PRESSURES = _base_pressures()


def altitude_range(units: str) -> tuple[int, int]:
    """(lowest, highest) altitude of the table in the file's units, whole metres or feet as the loader checks it."""
    scale = 1 / FOOT if units == "imperial" else 1.0
    return round(MIN_ALTITUDE_M * scale), round(MAX_ALTITUDE_M * scale)


@overload
def density_si(altitude_m: float) -> float: ...
@overload
def density_si(altitude_m: np.ndarray) -> np.ndarray: ...
def density_si(altitude_m: np.ndarray | float) -> np.ndarray | float:
    """Air density at a geometric altitude [kg/m^3]: a number, or a numpy array of many altitudes.

    Parameters
    ----------
    altitude_m : geometric altitude above mean sea level, -5 000 to 86 000. [m]

    Notes
    -----
    Geopotential altitude H = r0 h / (r0 + h) (eq. 23), then the layer's
    temperature T = Tb + L (H - Hb) and pressure (eqs. 33a/33b), and
    rho = P M0 / (R* T).
    """
    h_m = np.asarray(altitude_m, float)
    if not np.all((h_m >= MIN_ALTITUDE_M) & (h_m <= MAX_ALTITUDE_M)):
        raise ValueError(f"altitude {altitude_m} m is outside {MIN_ALTITUDE_M:.0f} to {MAX_ALTITUDE_M:.0f} m")
    h = R_EARTH * h_m / (R_EARTH + h_m)
    index = np.maximum(np.searchsorted([layer[0] for layer in _LAYERS], h, side="right") - 1, 0)
    density = np.empty_like(h)
    for i, (h0, t0, lapse) in enumerate(_LAYERS):
        here = index == i
        dh = h[here] - h0
        temperature = t0 + lapse * dh
        density[here] = _layer_pressure(_BASE_PRESSURES[i], t0, lapse, dh) * M0 / (R_STAR * temperature)
    return density if density.ndim else float(density)


@overload
def density(altitude: float, units: str) -> float: ...
@overload
def density(altitude: np.ndarray, units: str) -> np.ndarray: ...
def density(altitude: np.ndarray | float, units: str) -> np.ndarray | float:
    """Air density at a geometric altitude in the file's units [kg/m^3 or slug/ft^3]; a number or an array.

    ``units`` is ``"SI"`` (altitude in m) or ``"imperial"`` (altitude in ft).
    """
    if units == "imperial":
        return density_si(np.asarray(altitude, float) * FOOT) * SLUG_PER_FT3
    return density_si(altitude)


def altitude_si(density_kg_m3: np.ndarray | float) -> np.ndarray:
    """The geometric altitude [m] at which the standard's density is ``density_kg_m3`` [kg/m^3]: the inverse
    of density_si, layer by layer in closed form; NaN outside -5 000 to 86 000 m.

    Notes
    -----
    rho = P M0 / (R* T) falls with altitude in every layer, so the layer is the last whose base density is at
    least rho (the lowest layer reaches down to -5 000 m). In a layer of lapse L, rho / rho_b = (T / T_b)^-(1 +
    g0 M0 / (R* L)) (eq. 33a), so T = T_b (rho / rho_b)^(-1 / (1 + g0 M0 / (R* L))) and H = H_b + (T - T_b) / L;
    in an isothermal layer (eq. 33b) H = H_b - ln(rho / rho_b) R* T_b / (g0 M0). Then h = r0 H / (r0 - H) (eq. 23),
    within the table's range (rounding at its ends is clipped).
    """
    rho = np.asarray(density_kg_m3, float)
    base = np.array([p * M0 / (R_STAR * t0) for p, (_, t0, _) in zip(_BASE_PRESSURES, _LAYERS, strict=True)])
    with np.errstate(all="ignore"):
        index = np.clip(np.sum(base[None, :] >= rho.reshape(-1, 1), axis=1) - 1, 0, len(_LAYERS) - 1)
        h = np.full(rho.size, np.nan)
        flat = rho.reshape(-1)
        for i, (h0, t0, lapse) in enumerate(_LAYERS):
            here = index == i
            ratio = flat[here] / base[i]
            if lapse == 0.0:
                h[here] = h0 - np.log(ratio) * R_STAR * t0 / (G0 * M0)
            else:
                t = t0 * ratio ** (-1.0 / (1.0 + G0 * M0 / (R_STAR * lapse)))
                h[here] = h0 + (t - t0) / lapse
        z = R_EARTH * h / (R_EARTH - h)
        inside = (flat <= density_si(MIN_ALTITUDE_M)) & (flat >= density_si(MAX_ALTITUDE_M))
        z = np.where(inside, np.clip(z, MIN_ALTITUDE_M, MAX_ALTITUDE_M), np.nan)
    return z.reshape(rho.shape)


def altitude_of_density(rho: np.ndarray | float, units: str) -> np.ndarray:
    """The standard-atmosphere geometric altitude [m, in every unit system] of a density in the file's units
    [kg/m^3 or slug/ft^3]; NaN outside the table."""
    rho = np.asarray(rho, float)
    return altitude_si(rho / SLUG_PER_FT3 if units == "imperial" else rho)


def knots(value: float, units: str) -> float:
    """``value`` knots as a speed in the file's units (m/s for SI, ft/s for imperial)."""
    return value * KNOT / (FOOT if units == "imperial" else 1.0)
