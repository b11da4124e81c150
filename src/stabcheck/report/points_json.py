"""The JSON of a swept or uncertain condition (docs/envelopes.md §5): ``sweep``, ``uncertainty`` and compact ``points``.

Each point: ``{"name", "values", "passed", "level", "problem", "modes": {mode: {eigenvalues, natural_frequency,
damping_ratio, period, time_to_half, time_to_double, time_constant, identification}}, "checks": [{rule, passed,
value, margin}], "probability": {rule: {p, low, high, n}, "all": {...}}, "redrawn", "worst": {rule: {margin,
margin_unit, values, failed, found_by, sampled_margin, missed_by_sampling, value, limit, unit}}}``: ``value`` and
``limit`` the rule's quantity there, in ``unit`` (a period rule's period in s; its margin is a frequency). The
full record of docs/output.md §4.2 is the nominal condition's only.
"""

from __future__ import annotations

import numpy as np

from stabcheck.report.json_report import characteristics_dict, number
from stabcheck.rules.base import FAIL, NOT_EVALUATED, PASS
from stabcheck.text_safety import json_safe

QUANTITIES = ("natural_frequency", "damping_ratio", "period", "time_to_half", "time_to_double", "time_constant")


def probability_dict(probability) -> dict:
    p, low, high = probability.interval
    return {"p": number(p), "low": number(low), "high": number(high), "n": probability.n, "passes": probability.passes}


def worst_dict(worst) -> dict:
    return {
        "margin": number(worst.margin),
        "margin_unit": worst.margin_unit,
        "values": {k: number(v) for k, v in worst.values.items()},
        "failed": worst.failed,
        "found_by": worst.found_by,
        "sampled_margin": number(worst.sampled_margin),
        "missed_by_sampling": worst.missed_by_sampling,
        "value": number(worst.value),
        "limit": number(worst.limit),
        "unit": worst.unit,
    }


def point_dict(point) -> dict:
    modes = {}
    for name, mode in point.modes.items():
        record = characteristics_dict(mode.exact) or dict.fromkeys(("eigenvalues", *QUANTITIES))
        modes[name] = {**record, "identification": mode.identification}
    out = {
        "name": point.name,
        "values": {k: number(v) for k, v in point.values.items()},
        "passed": point.passed,
        "level": point.level,
        "problem": point.problem,
        "failed_rules": point.failed_rules,
        "modes": modes,
        "checks": [
            {"rule": c.rule, "passed": c.passed, "value": number(c.value), "margin": number(c.margin)}
            for c in point.checks
        ],
    }
    if point.probability:
        out["probability"] = {rule: probability_dict(p) for rule, p in point.probability.items()}
        out["redrawn"] = point.redrawn
    if point.worst:
        out["worst"] = {rule: worst_dict(w) for rule, w in point.worst.items()}
    return out


def _numbers(values) -> list:
    """number() of each float of ``values``: None where not finite."""
    out = values.tolist()
    for i in np.flatnonzero(~np.isfinite(values)).tolist():
        out[i] = None
    return out


_PASSED = {PASS: True, FAIL: False, NOT_EVALUATED: None}


def column_point_dicts(part) -> list[dict]:
    """point_dict of every point of an envelope.columns.GridColumns, from its arrays (no PointResult)."""
    n = len(part)
    take = np.where(part.ok, part.row, 0)
    names, rows = part.point_names(), part.rows
    columns = [_numbers(rows[:, j]) for j in range(rows.shape[1])]
    values = (
        [dict(zip(part.names, row, strict=True)) for row in zip(*columns, strict=True)]
        if columns
        else [{} for _ in range(n)]
    )
    passed, levels, failed = part.passed().tolist(), part.levels(), part.failed_rules()
    modes = []
    for name, (keyed, has, chars, words) in part.mode_columns().items():
        count = chars["count"][take].tolist()
        eigenvalues = chars["eigenvalues"][take]
        pairs = [_numbers(eigenvalues.real[:, j]) for j in range(eigenvalues.shape[1])]
        imag = [_numbers(eigenvalues.imag[:, j]) for j in range(eigenvalues.shape[1])]
        quantities = [_numbers(chars[q][take]) for q in QUANTITIES]
        modes.append((name, keyed.tolist(), has.tolist(), count, pairs, imag, quantities, words))
    checks = [
        (rule, [_PASSED[v] for v in verdict.tolist()], _numbers(value), _numbers(margin))
        for rule, verdict, value, margin, _ in part.verdicts()
    ]
    ok = part.ok.tolist()
    out = []
    for i in range(n):
        record: dict = {
            "name": names[i],
            "values": values[i],
            "passed": passed[i],
            "level": levels[i],
            "problem": part.problems.get(i),
            "failed_rules": failed[i],
            "modes": {},
            "checks": [],
        }
        if ok[i]:
            found = record["modes"]
            for name, keyed, has, count, real, imag, quantities, words in modes:
                if not keyed[i]:
                    continue
                if has[i]:
                    mode = {
                        "eigenvalues": [[real[j][i], imag[j][i]] for j in range(count[i])],
                        **{q: quantities[k][i] for k, q in enumerate(QUANTITIES)},
                    }
                else:
                    mode = dict.fromkeys(("eigenvalues", *QUANTITIES))
                mode["identification"] = words[i]
                found[name] = mode
            record["checks"] = [
                {"rule": rule, "passed": verdict[i], "value": value[i], "margin": margin[i]}
                for rule, verdict, value, margin in checks
            ]
        out.append(record)
    return out


class Items(list):
    """A JSON array of ``count`` items that ``make()`` yields when json's encoder walks it (a swept condition's
    grid points, built part by part as they are written), each made safe to encode (text_safety.json_safe).
    A list to the encoder, which takes its length and iterates it; nothing is stored in it."""

    def __init__(self, make, count: int):
        super().__init__()
        self.make, self.length = make, count

    def __len__(self) -> int:
        return self.length

    def __bool__(self) -> bool:
        return self.length > 0

    def __iter__(self):
        return map(json_safe, self.make())


def _point_records(envelope):
    for part in envelope.points.stream_parts():
        yield from column_point_dicts(part) if hasattr(part, "mode_columns") else map(point_dict, part.points)


class Later:
    """A value of the JSON document made when the encoder reaches it (report.json_report.Encoder): what follows a
    swept condition's points and is known only once they are made (its summary, the verdicts)."""

    __slots__ = ("make",)

    def __init__(self, make):
        self.make = make


def envelope_dict(envelope, lazy: bool = False) -> dict:
    """The keys a swept or uncertain condition adds to its record; ``lazy``: the points as an Items that builds
    their records part by part as they are written. Points streamed (not kept: envelope.results.Points) are made
    as they are written, so what sums them up (``uncertainty``, ``points_passed``) follows them, as Later values."""
    after = streamed(envelope)
    out: dict = {"sweep": {path: list(values) for path, values in envelope.axes}}
    if envelope.parameters and not after:
        out["uncertainty"] = _uncertainty_dict(envelope)
    if not after:
        out["points_passed"] = envelope.passed
    if envelope.axes:
        out["nominal_on_grid"] = envelope.off_grid is None
    if lazy:
        out["points"] = Items(lambda: _point_records(envelope), len(envelope.points))
    else:
        out["points"] = list(_point_records(envelope))
    if envelope.parameters and after:
        out["uncertainty"] = later(lazy, lambda: _uncertainty_dict(envelope))
    if after:
        out["points_passed"] = later(lazy, lambda: envelope.passed)
    return out


def streamed(envelope) -> bool:
    """The envelope's points are made as a report reads them, once (envelope.results.Points, not kept)."""
    return envelope is not None and not envelope.points.kept


def later(lazy: bool, make):
    """``make()`` now, or (``lazy``) a Later that makes it, safe to encode, when the encoder reaches it."""
    return Later(lambda: json_safe(make())) if lazy else make()


def _uncertainty_dict(envelope) -> dict:
    return {
        "parameters": list(envelope.parameters),
        "samples": envelope.samples,
        "seed": envelope.seed,
        "min_probability": envelope.min_probability,
        "worst_case": envelope.worst_case,
        "redrawn": envelope.summary.redrawn,
    }
