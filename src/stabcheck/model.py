"""The aircraft as the numeric core sees it: frozen values in one consistent set of units.

The loader (aircraft.py) builds these from a file, converting every derivative
form into dimensional derivatives in the file's axes and every angle into
radians; nothing downstream reads YAML.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from stabcheck.io.envelope_source import EnvelopeSource


@dataclass(frozen=True, slots=True)
class Mass:
    """m [kg or slug]; A, B, C = Ixx, Iyy, Izz and E = Ixz [kg m^2 or slug ft^2], file axes."""

    m: float
    A: float | None
    B: float | None
    C: float | None
    E: float = 0.0


@dataclass(frozen=True, slots=True)
class Reference:
    """Wing area S [m^2 or ft^2], mean chord c and span b [m or ft]."""

    S: float
    c: float | None
    b: float | None


@dataclass(frozen=True, slots=True)
class InputWarning:
    """A warning about a value in the file: the message (naming key, value and likely cause), the key path as
    written (``('conditions', 0, 'coefficients', 'Cmq')``) and its 1-based line and column (None when unknown).

    ``str()`` is the message, so a renderer that only prints text needs nothing more.
    """

    message: str
    path: tuple = ()
    line: int | None = None
    column: int | None = None

    def __str__(self) -> str:
        return self.message


@dataclass(frozen=True, slots=True)
class Control:
    """One control surface of a condition (docs/file-format.md §10), its derivatives dimensional in the file's axes
    and units, per radian of deflection (sign convention of Etkin & Reid 1996 §4.4).

    ``longitudinal`` maps Xd, Zd [force/rad], Md [moment/rad] and ``lateral`` Yd, Ld, Nd, or is None when the
    surface does not act on that motion; ``max`` the deflection limits (negative, positive) [deg], ``rate``
    [deg/s], ``lag`` the actuator's first-order time constant and ``delay`` its pure delay [s], None when not given.
    """

    name: str
    longitudinal: dict | None
    lateral: dict | None
    max: tuple[float, float] | None = None
    rate: float | None = None
    lag: float | None = None
    delay: float | None = None


@dataclass(frozen=True, slots=True)
class FlightCondition:
    """One trimmed flight condition.

    V true airspeed [m/s or ft/s]; rho density [kg/m^3 or slug/ft^3]; g [m/s^2 or
    ft/s^2]; CL trim lift coefficient [-]; alpha0 trim incidence of the file's
    axes and gamma0 flight-path angle [rad]. ``longitudinal`` and ``lateral`` map
    dynamics.LONGITUDINAL_KEYS / LATERAL_KEYS to dimensional derivatives in the
    file's axes, or are None when the file gives none for that motion. ``category`` is the
    MIL-F-8785C flight-phase Category (vocabulary.CATEGORIES) and ``CLa`` the lift-curve slope
    [1/rad], when the file gives them; ``envelope`` the condition's ``sweep``/``uncertainty``
    (io.envelope_source.EnvelopeSource), None for a single point.
    ``warnings``: InputWarning values found by the loader (plausibility); ``marks``
    maps a dimensional derivative key to (key path as written, line, column), so a
    warning on a stability-axis value points at the key the user wrote.
    ``avl``: what the condition took from AVL files (docs/file-format.md §8; io.avl_links.summary_of), None without
    them. ``altitude_m``: the standard-atmosphere geometric altitude [m, whatever the file's units] of the
    condition, the written ``altitude`` or else the altitude of its density (io.atmosphere.altitude_of_density),
    None when unknown (a record changed with ``dataclasses.replace`` keeps it: set it too). ``controls``: its
    control surfaces (Control), in the file's order, () without any. ``units``: the file's system, ``SI`` or
    ``imperial`` (m g is then a weight in N or lbf). ``speeds``: the aircraft's MIL-F-8785C speeds the file gives
    (vocabulary.SPEED_KEYS -> speed in the file's units, as V), {} without them.
    """

    name: str
    V: float
    rho: float
    g: float
    CL: float
    alpha0: float
    gamma0: float
    axes: str
    mass: Mass
    reference: Reference
    longitudinal: dict | None
    lateral: dict | None
    line: int | None = None
    CL_given: bool = False
    category: str | None = None
    CLa: float | None = None
    envelope: EnvelopeSource | None = None
    warnings: tuple = ()
    marks: dict = field(default_factory=dict)
    avl: dict | None = None
    altitude_m: float | None = None
    controls: tuple[Control, ...] = ()
    units: str = "SI"
    speeds: dict = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class Aircraft:
    """A checked file: its name, units, flight conditions and MIL-F-8785C Class (vocabulary.CLASSES)."""

    name: str
    units: str
    conditions: tuple
    source: str | None = None
    path: str | None = None
    aircraft_class: str | None = None
