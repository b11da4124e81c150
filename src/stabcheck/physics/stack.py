"""The analysis on stacks: N flight conditions as arrays, through the whole numeric pipeline at once.

A ``ConditionStack`` is a structure of arrays: one (N,) array per flight
quantity (V, rho, g, CL, alpha0, gamma0, m, A, B, C, E, S, c, b, CLa) and one
(N, keys) array of dimensional derivatives per motion, with a presence mask per
motion (NaN where absent). ``analyse_stack`` takes it through

    matrices (equations.py) -> M^-1 K -> roots and eigenvectors (eigenvectors.py) -> stability
    axes (axes.py) -> non-dimensional parameters (nondimensional.py) -> the notes'
    asymptotic roots (asymptotic.py) -> the scored naming (identification.identify_stack)
    -> characteristics per mode (characteristics.characteristics_stack)

as array operations, and returns a ``StackAnalysis``: arrays only. A row whose
equations cannot be solved (singular mass matrix, non-finite state matrix) is
marked in ``error`` and affects no other row. ``StackAnalysis.view(i)`` builds the
per-condition physics.analysis.ConditionAnalysis (modes, notes, shapes, warnings)
of row i on demand; the rules build the arrays they read from it (rules.inputs.RuleInputs.from_stack).

Each motion goes through the pipeline in physics.motion_stack (``analyse_motion``, its
``MotionStack``). A row's results do not depend on the other rows of its stack beyond rounding: a
condition analysed alone and inside a larger stack agree to a relative 1e-12 (tests/test_stack.py);
``analysis.analyse(condition)`` is a stack of one.

References: docs/physics.md §1.1-1.6; the modules named above.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import numpy as np

from stabcheck.numbers import optional_float
from stabcheck.physics import nondimensional
from stabcheck.physics import rows as by_columns
from stabcheck.physics.characteristics import characteristics_row
from stabcheck.physics.failure import NOT_FINITE, Failure
from stabcheck.physics.identification import MODE_CODE
from stabcheck.physics.motion_stack import analyse_motion
from stabcheck.vocabulary import LATERAL_KEYS, LONGITUDINAL_KEYS, MOTION_OF, MOTIONS

if TYPE_CHECKING:
    from stabcheck.model import FlightCondition
    from stabcheck.physics.analysis import ConditionAnalysis
    from stabcheck.physics.characteristics import Characteristics

# Default chunk: conditions analysed together, so memory does not grow with N.
CHUNK = 8_192
FLIGHT_FIELDS = ("V", "rho", "g", "CL", "alpha0", "gamma0", "m", "A", "B", "C", "E", "S", "c", "b", "CLa", "altitude_m")
KEYS = {MOTIONS[0]: LONGITUDINAL_KEYS, MOTIONS[1]: LATERAL_KEYS}
LONGITUDINAL_PARAMETERS = ("xu", "xw", "zu", "zw", "xq", "zq", "mu", "mw", "mq", "mwdot", "b_", "mu_c")
LATERAL_PARAMETERS = ("yv", "yp", "yr", "lv", "nv", "lp", "lr", "np", "nr", "a_", "c_", "mu_s")


@dataclass(frozen=True)  # no slots: __getattr__ reads the instance's __dict__
class ConditionStack:
    """N flight conditions as arrays (docs/physics.md §1.1 units: any consistent set; angles in rad).

    ``flight``: name -> (N,) float for every name of FLIGHT_FIELDS (NaN where not given: A, C, E
    without lateral derivatives, B or c without longitudinal ones, CLa, altitude_m: the standard-atmosphere
    altitude in metres whatever the units, model.FlightCondition.altitude_m); ``derivatives``: motion ->
    (N, keys) float in the order of vocabulary.LONGITUDINAL_KEYS / LATERAL_KEYS (NaN rows where
    absent); ``present``: motion -> (N,) bool. ``conditions``: the model.FlightCondition of each row
    when the stack was built from them (the views take names, lines and categories from there). A stack built
    from arrays (the points of a sweep or uncertainty, envelope.points.build_points) carries its condition's
    control surfaces in ``controls``: per surface (model.Control with its name and limits, {key: (N,)} of its
    dimensional longitudinal derivatives or None, the same for the lateral ones), and the file's ``units`` and
    aircraft ``speeds`` (model.FlightCondition.speeds), which ``condition(i)`` gives its rows.
    """

    flight: dict
    derivatives: dict
    present: dict
    conditions: tuple | None = None
    controls: tuple = ()
    units: str = "SI"
    speeds: dict = field(default_factory=dict)

    @property
    def n(self) -> int:
        return len(self.flight["V"])

    def __len__(self) -> int:
        return self.n

    def __getattr__(self, name: str) -> np.ndarray:
        flight = self.__dict__.get("flight")
        if flight is not None and name in flight:
            return flight[name]
        raise AttributeError(name)

    @classmethod
    def from_arrays(
        cls, derivatives: dict, conditions: tuple | None = None, **flight: float | np.ndarray
    ) -> ConditionStack:
        """A stack from arrays: ``derivatives`` motion -> {key: (N,)} (a motion absent: not given or None),
        ``flight`` the FLIGHT_FIELDS as scalars or (N,) arrays (broadcast)."""
        n = max(np.size(v) for v in [*flight.values(), *(x for d in derivatives.values() if d for x in d.values())])
        values = {
            name: np.broadcast_to(np.asarray(flight.get(name, np.nan), float), (n,)).copy() for name in FLIGHT_FIELDS
        }
        blocks, present = {}, {}
        for motion in MOTIONS:
            d = derivatives.get(motion)
            if d:
                blocks[motion] = np.stack([np.broadcast_to(np.asarray(d[k], float), (n,)) for k in KEYS[motion]], 1)
                present[motion] = np.ones(n, bool)
            else:
                blocks[motion] = np.full((n, len(KEYS[motion])), np.nan)
                present[motion] = np.zeros(n, bool)
        return cls(values, blocks, present, conditions)

    @classmethod
    def from_conditions(cls, conditions: Iterable[FlightCondition]) -> ConditionStack:
        """A stack of model.FlightCondition objects, in order."""
        conditions = tuple(conditions)
        n = len(conditions)
        rows: dict[str, list] = {name: [] for name in FLIGHT_FIELDS}
        blocks = {motion: np.full((n, len(KEYS[motion])), np.nan) for motion in MOTIONS}
        present = {motion: np.zeros(n, bool) for motion in MOTIONS}
        for i, c in enumerate(conditions):
            mass, ref = c.mass, c.reference
            for name, value in (
                ("V", c.V),
                ("rho", c.rho),
                ("g", c.g),
                ("CL", c.CL),
                ("alpha0", c.alpha0),
                ("gamma0", c.gamma0),
                ("m", mass.m),
                ("A", mass.A),
                ("B", mass.B),
                ("C", mass.C),
                ("E", mass.E),
                ("S", ref.S),
                ("c", ref.c),
                ("b", ref.b),
                ("CLa", c.CLa),
                ("altitude_m", c.altitude_m),
            ):
                rows[name].append(np.nan if value is None else value)
            for motion, d in zip(MOTIONS, (c.longitudinal, c.lateral), strict=True):
                if d is not None:
                    blocks[motion][i] = [d[k] for k in KEYS[motion]]
                    present[motion][i] = True
        flight = {name: np.array(v, float).reshape(n) for name, v in rows.items()}
        return cls(flight, blocks, present, conditions)

    def take(self, start: int, stop: int) -> ConditionStack:
        """Rows start:stop, as a stack of their own."""

        def rows(d: dict | None) -> dict | None:
            return None if d is None else {k: v[start:stop] for k, v in d.items()}

        return ConditionStack(
            {k: v[start:stop] for k, v in self.flight.items()},
            {k: v[start:stop] for k, v in self.derivatives.items()},
            {k: v[start:stop] for k, v in self.present.items()},
            None if self.conditions is None else self.conditions[start:stop],
            tuple((control, rows(lon), rows(lat)) for control, lon, lat in self.controls),
            self.units,
            self.speeds,
        )

    def controlled(self) -> np.ndarray:
        """(N,) bool: the row's condition has a control surface."""
        if self.conditions is not None:
            return np.array([bool(c.controls) for c in self.conditions], bool).reshape(self.n)
        return np.full(self.n, bool(self.controls))

    def block(self, motion: str) -> dict:
        """The derivatives of one motion: key -> (N,)."""
        return {k: self.derivatives[motion][:, j] for j, k in enumerate(KEYS[motion])}

    def condition(self, i: int) -> FlightCondition:
        """The model.FlightCondition of row i (built from the arrays for a generated stack)."""
        if self.conditions is not None:
            return self.conditions[i]
        from stabcheck.model import FlightCondition, Mass, Reference

        f = {k: float(v[i]) for k, v in self.flight.items()}
        opt = {k: optional_float(v) for k, v in f.items()}
        blocks = {
            m: (dict(zip(KEYS[m], map(float, self.derivatives[m][i]), strict=True)) if self.present[m][i] else None)
            for m in MOTIONS
        }

        def row(d: dict | None) -> dict | None:
            return None if d is None else {k: float(v[i]) for k, v in d.items()}

        controls = tuple(
            replace(control, longitudinal=row(lon), lateral=row(lat)) for control, lon, lat in self.controls
        )
        return FlightCondition(
            f"#{i}",
            f["V"],
            f["rho"],
            f["g"],
            f["CL"],
            f["alpha0"],
            f["gamma0"],
            "stability",
            Mass(f["m"], opt["A"], opt["B"], opt["C"], opt["E"] or 0.0),
            Reference(f["S"], opt["c"], opt["b"]),
            blocks[MOTIONS[0]],
            blocks[MOTIONS[1]],
            CLa=opt["CLa"],
            altitude_m=opt["altitude_m"],
            controls=controls,
            units=self.units,
            speeds=self.speeds,
        )


@dataclass
class StackAnalysis:
    """What analyse_stack computed for N conditions, arrays only (see the module docstring); ``n_alpha`` [g/rad] and
    ``n_alpha_source`` (N,) from normal_load_factor."""

    stack: ConditionStack
    t_star: np.ndarray
    nondimensional: dict
    stability: dict
    motions: dict
    n_alpha: np.ndarray  # (N,) n/α [g/rad] (physics.stack.normal_load_factor)
    n_alpha_source: np.ndarray  # (N,) which of N_ALPHA_SOURCES n/α came from
    error: np.ndarray  # (N,) bool: the row has a failure (``failure(i)`` says which), not a failing check
    errors: dict = field(default_factory=dict)  # row -> physics.failure.Failure: its equations cannot be solved
    non_finite: dict = field(default_factory=dict)  # row -> the name of its first non-finite result

    @property
    def n(self) -> int:
        return self.stack.n

    def failure(self, i: int) -> Failure | None:
        """Why row i cannot be reported (physics.failure): the equations cannot be solved, or an intermediate is
        not finite; None for a row that was analysed."""
        if i in self.errors:
            return self.errors[i]
        if i in self.non_finite:
            return Failure(NOT_FINITE, self.non_finite[i])
        return None

    def view(self, i: int) -> ConditionAnalysis:
        """The physics.analysis.ConditionAnalysis of row i, built from the arrays."""
        from stabcheck.physics.analysis import condition_view

        return condition_view(self, i)


def analyse_stack(stack: ConditionStack, keep_vectors: bool = True) -> StackAnalysis:
    """Exact and asymptotic modes of N conditions at once (see the module docstring).

    ``keep_vectors``: keep the eigenvectors (N, 4, 4) for the mode shapes of the views; the
    arrays-only path drops them once the naming has used them.
    """
    n = stack.n
    f = stack.flight
    errors: dict = {}
    with np.errstate(all="ignore"):  # overflow is judged on the results (non_finite)
        t_star = np.asarray(nondimensional.time_unit(f["m"], f["rho"], f["V"], f["S"]), float)
        nd: dict = {"t_star": t_star, "CL": f["CL"]}
        stability: dict = {}
        motions, bad = {}, np.zeros(n, bool)
        for motion in MOTIONS:
            if stack.present[motion].any():
                motions[motion], failed = analyse_motion(stack, motion, t_star, nd, stability, errors, keep_vectors)
                bad |= failed
    n_alpha, source = normal_load_factor(f, stability.get("Zw", np.full(n, np.nan)))
    result = StackAnalysis(stack, t_star, nd, stability, motions, n_alpha, source, bad, errors)
    result.non_finite = _non_finite(result)
    result.error = bad | np.isin(np.arange(n), list(result.non_finite))
    return result


# Where n/alpha came from (StackAnalysis.n_alpha_source codes; -1: neither was given).
N_ALPHA_SOURCES = ("CLa", "Zw")


def normal_load_factor(flight: dict, Zw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """n/alpha [g/rad] per condition and its source code (N_ALPHA_SOURCES index, -1 for none).

    rho V^2 S CL_alpha / (2 m g) from CL_alpha where given (MIL-F-8785C section 6.2.5), else -Zw V / (m g) from
    the stability-axis Zw (docs/file-format.md §8); NaN without either.
    """
    f = flight
    with np.errstate(all="ignore"):
        from_lift_slope = f["rho"] * f["V"] ** 2 * f["S"] * f["CLa"] / (2 * f["m"] * f["g"])
        from_normal_force = -Zw * f["V"] / (f["m"] * f["g"])
    given = ~np.isnan(f["CLa"])
    source = np.where(given, 0, np.where(np.isnan(Zw), -1, 1))
    return np.where(given, from_lift_slope, from_normal_force), source


def _non_finite(sa: StackAnalysis) -> dict:
    """Row -> the name of its first non-finite intermediate result (engine reports it), for rows that solved."""
    n = sa.n
    names = []
    checks = []
    for motion in MOTIONS:
        if motion in sa.motions:
            m = sa.motions[motion]
            checks.append(m.present & ~by_columns.all4(np.isfinite(m.roots)))
            names.append("an eigenvalue")
    present = {k: np.ones(n, bool) for k in ("t_star", "CL")}
    for motion, keys in (
        (MOTIONS[0], (*LONGITUDINAL_PARAMETERS, *LONGITUDINAL_KEYS, "B")),
        (MOTIONS[1], (*LATERAL_PARAMETERS, *LATERAL_KEYS, "A", "C", "E")),
    ):
        for k in keys:
            present.setdefault(k, sa.stack.present[motion])
    for name, value in {"t_star": sa.t_star, **sa.nondimensional, **sa.stability}.items():
        checks.append(present[name] & ~np.isfinite(value))
        names.append(name)
    out: dict = {}
    if not checks:
        return out
    flagged = np.zeros(n, bool)
    for check in checks:
        flagged |= check
    for i in np.flatnonzero(flagged):  # the first check that flags the row names it
        if int(i) not in sa.errors:
            out[int(i)] = next(name for name, check in zip(names, checks, strict=True) if check[i])
    return out


def chunks(n: int, size: int = CHUNK) -> Iterator[tuple[int, int]]:
    """(start, stop) of consecutive chunks of at most ``size`` rows."""
    for start in range(0, n, max(int(size), 1)):
        yield start, min(start + size, n)


def characteristics_of(sa: StackAnalysis, name: str, i: int) -> Characteristics | None:
    """The exact Characteristics view of mode ``name`` in row i, None when the mode was not found."""
    m = sa.motions.get(MOTION_OF[name])
    if m is None:
        return None
    chars = m.exact[MODE_CODE[name]]
    return characteristics_row(chars, i) if chars["count"][i] > 0 else None
