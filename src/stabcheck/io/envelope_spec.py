"""The ``sweep:`` and ``uncertainty:`` keys of a flight condition (docs/envelopes.md §5), validated.

A *path* names one number of the condition: ``V``, ``rho``, ``altitude``, ``g``, ``CL``,
``alpha0``, ``gamma0``, ``mass.m|W|A|B|C|E`` or ``<block>.K`` for a key K of the derivative
block the condition uses (an optional key it does not write counts as its default 0).
Every problem is recorded on the Checker with its file line and column, before any work.

Decisions (also in CHANGELOG.md):
- A range ``{from, to, steps}`` is inclusive and evenly spaced; ``from > to`` is allowed and
  gives the values in the order written (descending); ``steps`` is a whole number >= 2 and
  at most 10^6 (one value is written as a list, ``[x]``); ``from == to`` is an error.
  A list is non-empty, of numbers, without repeats.
- ``rho`` and ``altitude`` are one quantity: a condition may vary one of them, not both;
  varying ``rho`` in a condition that writes ``altitude`` (or the reverse) replaces it at
  every point. Likewise ``mass.m`` and ``mass.W``.
- A path may be swept or uncertain, not both.
- ``uncertainty`` needs ``samples`` (whole number, 1 to 10^8); ``seed`` is a whole number
  >= 0, default 0. Each parameter is one of ``{relative: r}`` (uniform +-r|nominal|, or with
  ``distribution: normal`` sigma = r|nominal|), ``{from: a, to: b}`` (uniform on [min, max],
  either order) or ``{sigma: s}`` (normal about the nominal). ``relative`` needs a written,
  non-zero nominal; ``sigma`` needs a written nominal. A quantity that must be positive
  (V, rho, g, m, W, A, B, C) may not reach 0: a uniform ``relative`` must be < 1 there.
- A trim ``CL`` written in the condition together with a varied V, rho, altitude, mass.m or
  mass.W is an error unless ``CL`` is itself varied (swept or uncertain).
- Grid points x samples <= 10^8 per condition.
- Every value a range, a bound or a draw can take is a finite float: a range or a uniform
  ``from``/``to`` whose span overflows (``{from: -1e308, to: 1e308}``), or a ``relative`` or
  ``sigma`` whose box about the nominal overflows (nominal +- r|nominal|, +- SIGMAS sigma for a
  normal one), is an error at load naming the key.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from stabcheck.io.envelope_paths import (
    POSITIVE,
    SAME_QUANTITY,
    TRIM_PATHS,
    Context,
    check_path,
    check_value,
    nominal_values,
)
from stabcheck.io.problems import Checker, describe

MAX_CONDITIONS = 10**8  # grid points x samples, per condition and per run (docs/envelopes.md §5)
MAX_STEPS = 10**6  # values on one range axis
SIGMAS = 3.0  # a normal parameter is searched over mean +- 3 sigma (envelope.search)
DISTRIBUTIONS = ("uniform", "normal")
PARAMETER_KEYS = ("relative", "sigma", "from", "to", "distribution")


@dataclass(frozen=True, slots=True)
class Axis:
    path: str
    values: tuple[float, ...]


@dataclass(frozen=True, slots=True)
class SweepSpec:
    """Axes of a Cartesian grid, in the order written (the first axis varies slowest)."""

    axes: tuple[Axis, ...]

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(a.path for a in self.axes)

    @property
    def size(self) -> int:
        return math.prod(len(a.values) for a in self.axes)


@dataclass(frozen=True, slots=True)
class Parameter:
    """One uncertain number: ``distribution`` is uniform or normal; exactly one of ``relative``
    (a fraction of |nominal|), ``sigma`` (absolute, normal) or ``low``/``high`` (uniform) is set."""

    path: str
    distribution: str
    relative: float | None = None
    sigma: float | None = None
    low: float | None = None
    high: float | None = None


@dataclass(frozen=True, slots=True)
class UncertaintySpec:
    samples: int
    seed: int
    parameters: tuple[Parameter, ...]

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.path for p in self.parameters)


@dataclass(frozen=True, slots=True)
class Envelope:
    sweep: SweepSpec | None
    uncertainty: UncertaintySpec | None


def _whole(check: Checker, value: Any, where: tuple, lo: int, hi: int, what: str) -> int | None:
    if isinstance(value, bool) or not isinstance(value, int):
        check.fail(where, f"expected {what}, a whole number from {lo} to {hi:g}, found {describe(value)}")
        return None
    if not lo <= value <= hi:
        check.fail(where, f"expected {what}, a whole number from {lo} to {hi:g}, found {value}")
        return None
    return value


def parse_sweep(
    check: Checker, node: Any, path: tuple, condition: dict, context: Context | None = None
) -> SweepSpec | None:
    """The grid of a ``sweep:`` mapping at ``path``; None (with Problems recorded) when invalid."""
    context = context or Context()
    if not isinstance(node, dict) or not node:
        check.fail(path, f"expected a mapping of paths to lists or ranges (V: [40, 60]), found {describe(node)}")
        return None
    specs: list[tuple[str, tuple[float, ...] | _Range]] = []
    ok = True
    for key, value in node.items():
        where = (*path, key)
        name = check_path(check, key, where, condition, context)
        if name is None:
            ok = False
            continue
        other = SAME_QUANTITY.get(name)
        if other in node:
            check.fail(where, f"{name} and {other} are one quantity; sweep one of them")
            ok = False
            continue
        spec = _axis_spec(check, value, where, name, context)
        if spec is None:
            ok = False
        else:
            specs.append((name, spec))
    if not ok:
        return None
    size = math.prod(len(s) if isinstance(s, tuple) else s.steps for _, s in specs)
    if size > MAX_CONDITIONS:
        check.fail(path, f"the sweep has {size:.3g} grid points; at most {MAX_CONDITIONS:.0e} conditions in one run")
        return None
    axes = []
    for name, spec in specs:
        if isinstance(spec, tuple):
            axes.append(Axis(name, spec))
        else:
            start, stop, steps = spec.start, spec.stop, spec.steps
            axes.append(Axis(name, tuple(_range_value(start, stop, i, steps) for i in range(steps))))
    return SweepSpec(tuple(axes))


def _range_value(start: float, stop: float, i: int, steps: int) -> float:
    """Value i of an inclusive range; where (stop - start) * i overflows (a span near the largest float), the
    fraction is taken first (the usual order is kept elsewhere, so the values written before do not move)."""
    value = start + (stop - start) * i / (steps - 1)
    return value if math.isfinite(value) else start + (stop - start) * (i / (steps - 1))


def _overflows(check: Checker, where: tuple, start: float, stop: float) -> bool:
    """Record a problem when the span from ``start`` to ``stop`` is beyond the largest float."""
    if math.isfinite(stop - start):
        return False
    check.fail(where, f"the range from {start:g} to {stop:g} overflows: its span is beyond the largest float")
    return True


@dataclass(frozen=True, slots=True)
class _Range:
    """A range axis as written: ``{from: start, to: stop, steps: steps}``, inclusive."""

    start: float
    stop: float
    steps: int


def _axis_spec(
    check: Checker, value: Any, where: tuple, name: str, context: Context
) -> tuple[float, ...] | _Range | None:
    """A tuple of values (a list) or a _Range (a range); None when invalid."""
    if isinstance(value, list):
        if not value:
            check.fail(where, "expected one or more values, found an empty list")
            return None
        checked = [check_value(check, v, (*where, i), name, context) for i, v in enumerate(value)]
        numbers = [v for v in checked if v is not None]
        if len(numbers) != len(checked):
            return None
        for i, v in enumerate(numbers):
            if v in numbers[:i]:
                check.fail((*where, i), f"the value {v:g} is listed twice")
                return None
        return tuple(numbers)
    if not isinstance(value, dict):
        check.fail(where, f"expected a list of values or a range {{from, to, steps}}, found {describe(value)}")
        return None
    rng = check.mapping(value, where, ("from", "to", "steps"), ("from", "to", "steps"))
    if rng is None or not all(k in rng for k in ("from", "to", "steps")):
        return None
    start = check_value(check, rng["from"], (*where, "from"), name, context)
    stop = check_value(check, rng["to"], (*where, "to"), name, context)
    steps = _whole(check, rng["steps"], (*where, "steps"), 2, MAX_STEPS, "the number of values (one value: write [x])")
    if start is None or stop is None or steps is None:
        return None
    if start == stop:
        check.fail((*where, "to"), f"a range needs from != to (both {start:g}); for one value write [{start:g}]")
        return None
    if _overflows(check, where, start, stop):
        return None
    return _Range(start, stop, steps)


def parse_uncertainty(
    check: Checker, node: Any, path: tuple, condition: dict, context: Context | None = None
) -> UncertaintySpec | None:
    """The parameters of an ``uncertainty:`` mapping at ``path``; None (Problems recorded) when invalid."""
    context = context or Context()
    if not isinstance(node, dict) or not node:
        check.fail(path, f"expected a mapping with samples and uncertain parameters, found {describe(node)}")
        return None
    ok = True
    samples: int | None = None
    if "samples" not in node:
        check.fail(path, "missing required key samples (the number of Monte Carlo samples per grid point)")
        ok = False
    else:
        samples = _whole(check, node["samples"], (*path, "samples"), 1, MAX_CONDITIONS, "the number of samples")
    seed = _whole(check, node["seed"], (*path, "seed"), 0, 2**63 - 1, "the seed") if "seed" in node else 0
    ok = ok and samples is not None and seed is not None
    parameters: list[Parameter] = []
    keys = [k for k in node if k not in ("samples", "seed")]
    nominal = nominal_values(condition, [k for k in keys if isinstance(k, str)], context)
    for key in keys:
        where = (*path, key)
        name = check_path(check, key, where, condition, context)
        if name is None:
            ok = False
            continue
        if SAME_QUANTITY.get(name) in node:
            check.fail(where, f"{name} and {SAME_QUANTITY[name]} are one quantity; make one of them uncertain")
            ok = False
            continue
        parameter = _parameter(check, node[key], where, name, nominal.get(name), context)
        if parameter is None:
            ok = False
        else:
            parameters.append(parameter)
    if ok and not parameters:
        check.fail(path, "expected one or more uncertain parameters (such as coefficients.Cnb: {relative: 0.2})")
        ok = False
    if not ok or samples is None or seed is None:
        return None
    return UncertaintySpec(samples, seed, tuple(parameters))


def _parameter(
    check: Checker, value: Any, where: tuple, name: str, nominal: float | None, context: Context
) -> Parameter | None:
    spec = check.mapping(value, where, PARAMETER_KEYS)
    if spec is None:
        return None
    forms = [f for f in ("relative", "sigma", "from") if f in spec]
    if "to" in spec and "from" not in spec:
        forms.append("to")
    if len(forms) != 1:
        found = "none" if not forms else " and ".join(forms)
        check.fail(where, f"expected exactly one of relative, sigma or from/to, found {found}")
        return None
    form = forms[0]
    default = "normal" if form == "sigma" else "uniform"
    distribution = (
        check.text(spec["distribution"], (*where, "distribution"), DISTRIBUTIONS) if "distribution" in spec else default
    )
    if distribution is None:
        return None
    if form == "sigma" and distribution != "normal":
        check.fail(
            (*where, "distribution"), "sigma describes a normal distribution; for uniform give relative or from/to"
        )
        return None
    if form in ("from", "to"):
        return _range_parameter(check, spec, where, name, distribution, context)
    amount = check.number(spec[form], (*where, form), positive=True)
    if amount is None:
        return None
    if nominal is None:
        check.fail((*where, form), f"{name} has no value written in the condition to vary about; give from/to")
        return None
    if form == "relative" and nominal == 0:
        check.fail(
            (*where, form),
            f"the nominal {name} is 0, so a relative uncertainty is zero; give sigma (normal) or from/to (uniform)",
        )
        return None
    if name in POSITIVE and form == "relative" and distribution == "uniform" and amount >= 1:
        check.fail((*where, form), f"{name} must stay positive: relative must be < 1, found {amount:g}")
        return None
    spread = amount * abs(nominal) if form == "relative" else amount
    half_width = SIGMAS * spread if distribution == "normal" else spread
    if not all(
        math.isfinite(v) for v in (spread, half_width, nominal - half_width, nominal + half_width, 2 * half_width)
    ):
        box = f"nominal +- {SIGMAS:g} sigma" if distribution == "normal" else "nominal +- relative x |nominal|"
        check.fail((*where, form), f"{form} {amount:g} is too large: the range searched ({box}) overflows")
        return None
    if form == "relative":
        return Parameter(name, distribution, relative=amount)
    return Parameter(name, distribution, sigma=amount)


def _range_parameter(
    check: Checker, spec: dict, where: tuple, name: str, distribution: str, context: Context
) -> Parameter | None:
    if distribution != "uniform":
        check.fail(
            (*where, "distribution"), "a from/to range is uniform; for a normal distribution give sigma or relative"
        )
        return None
    if "from" not in spec or "to" not in spec:
        check.fail(where, "a range needs both from and to")
        return None
    start = check_value(check, spec["from"], (*where, "from"), name, context)
    stop = check_value(check, spec["to"], (*where, "to"), name, context)
    if start is None or stop is None:
        return None
    if start == stop:
        check.fail((*where, "to"), f"a range needs from != to (both {start:g})")
        return None
    if _overflows(check, where, start, stop):
        return None
    return Parameter(name, "uniform", low=min(start, stop), high=max(start, stop))


def parse_envelope(check: Checker, condition: dict, path: tuple, context: Context | None = None) -> Envelope:
    """Both keys of one condition at ``path`` (``("conditions", i)``), with the checks between them."""
    context = context or Context()
    sweep = None
    if "sweep" in condition:
        sweep = parse_sweep(check, condition["sweep"], (*path, "sweep"), condition, context)
    uncertainty = (
        parse_uncertainty(check, condition["uncertainty"], (*path, "uncertainty"), condition, context)
        if "uncertainty" in condition
        else None
    )
    swept = sweep.names if sweep else ()
    uncertain = uncertainty.names if uncertainty else ()
    for name in uncertain:
        clash = [s for s in swept if s in (name, SAME_QUANTITY.get(name))]
        if clash:
            check.fail(
                (*path, "uncertainty", name), f"{name} is swept ({clash[0]}); a path is swept or uncertain, not both"
            )
    written = [k for key in ("sweep", "uncertainty") if isinstance(condition.get(key), dict) for k in condition[key]]
    varied = (*swept, *uncertain, *(k for k in written if isinstance(k, str)))  # the CL check also on invalid keys
    trim = list(dict.fromkeys(p for p in varied if p in TRIM_PATHS))
    if "CL" in condition and trim and "CL" not in varied:
        check.fail(
            (*path, "CL"),
            f"a trim CL is written, but {trim[0]} is varied and the level-flight CL "
            "changes with it; remove CL (it is then recomputed at each point) or vary CL too",
        )
    if sweep and uncertainty and sweep.size * uncertainty.samples > MAX_CONDITIONS:
        check.fail(
            (*path, "uncertainty", "samples"),
            f"{sweep.size} grid points x {uncertainty.samples} samples = {sweep.size * uncertainty.samples:.3g} "
            f"conditions; at most {MAX_CONDITIONS:.0e} in one run",
        )
    return Envelope(sweep, uncertainty)
