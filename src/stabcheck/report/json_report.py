"""Findings to the JSON report of docs/output.md §4.2 (plain dicts for json.dumps)."""

from __future__ import annotations

import json
import math

from stabcheck import __version__
from stabcheck.physics.analysis import AsymptoticResult, ConditionAnalysis
from stabcheck.physics.characteristics import Characteristics
from stabcheck.report import applied_configs
from stabcheck.text_safety import json_safe
from stabcheck.vocabulary import EXTRA_MODE_NAMES, MODE_NAMES

SCHEMA = "stabcheck-report/1"


def number(x) -> float | None:
    """A finite float or None: no NaN or infinity ever reaches the report."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def eigenvalue_pairs(values) -> list:
    return [[number(z.real), number(z.imag)] for z in values]


def characteristics_dict(c: Characteristics | None) -> dict | None:
    if c is None:
        return None
    return {
        "eigenvalues": eigenvalue_pairs(c.eigenvalues),
        "natural_frequency": number(c.natural_frequency),
        "damping_ratio": number(c.damping_ratio),
        "period": number(c.period),
        "time_to_half": number(c.time_to_half),
        "time_to_double": number(c.time_to_double),
        "time_constant": number(c.time_constant),
    }


def asymptotic_dict(a: AsymptoticResult | None) -> dict | None:
    if a is None:
        return None
    out = characteristics_dict(a.characteristics) or dict.fromkeys(
        (
            "eigenvalues",
            "natural_frequency",
            "damping_ratio",
            "period",
            "time_to_half",
            "time_to_double",
            "time_constant",
        )
    )
    if a.natural_frequency is not None:
        out["natural_frequency"] = number(a.natural_frequency)
    if a.damping_ratio is not None:
        out["damping_ratio"] = number(a.damping_ratio)
    out["applicable"] = a.characteristics is not None and a.reason is None
    out["reason"] = a.reason
    out["error"] = number(a.error)
    return out


def ratio_dict(r) -> dict | None:
    return None if r is None else {"magnitude": number(r.magnitude), "phase_deg": number(r.phase)}


def shape_dict(shape) -> dict | None:
    """A mode shape (shapes.ModeShape): normalised components and named ratios, magnitude and phase [deg]."""
    if shape is None:
        return None
    return {
        "eigenvalue": eigenvalue_pairs([shape.eigenvalue])[0],
        "components": {k: ratio_dict(v) for k, v in shape.components.items()},
        "ratios": {k: ratio_dict(v) for k, v in shape.ratios.items()},
    }


def modes_dict(analysis: ConditionAnalysis) -> dict:
    out: dict[str, dict] = {}
    for name in MODE_NAMES + tuple(n for n in EXTRA_MODE_NAMES if n in analysis.modes):
        mode = analysis.modes.get(name)
        if mode is None:
            out[name] = {
                "exact": None,
                "asymptotic": None,
                "identification": "not-analysed",
                "note": "the file gives no derivatives for this motion",
            }
            continue
        out[name] = {
            "exact": characteristics_dict(mode.exact),
            "asymptotic": asymptotic_dict(mode.asymptotic),
            "identification": mode.identification,
            "note": mode.note,
            "ambiguous": list(mode.ambiguous),
            "shape": shape_dict(mode.shape),
        }
    return out


def check_dict(check) -> dict:
    return {
        "rule": check.rule,
        "passed": check.passed,
        "value": number(check.value),
        "limit": number(check.limit),
        "unit": check.unit,
        "message": check.message,
        "mode": check.mode,
        "source": check.source,
        "level": check.level,
        "margin": number(check.margin),
        "margin_unit": check.margin_unit,
        **{name: number(value) if isinstance(value, float) else value for name, value in check.details},
    }


def condition_dict(result, lazy: bool = False) -> dict:
    """The record of one condition; a swept or uncertain one's ``passed`` follows its points when they are streamed
    (it needs them all)."""
    analysis = result.analysis
    c = analysis.condition
    unidentified = []
    for motion in (analysis.longitudinal, analysis.lateral):
        if motion is not None:
            unidentified += [motion.roots[i] for i in motion.unidentified]
    out = _nominal_dict(result, analysis, c, unidentified)
    envelope = getattr(result, "envelope", None)
    if envelope is not None:
        from stabcheck.report.points_json import envelope_dict, later, streamed

        after = streamed(envelope)
        if after:
            del out["passed"]
        out.update(envelope_dict(envelope, lazy))
        if envelope.warning:
            out["warnings"].append(envelope.warning)
        if after:
            out["passed"] = later(lazy, lambda: result.passed)
    return out


def _nominal_dict(result, analysis, c, unidentified) -> dict:
    return {
        "name": c.name,
        "line": c.line,
        "passed": None if _streamed(result) else result.passed,  # a streamed envelope's follows its points
        "level": result.level,
        "flight": {
            "V": c.V,
            "rho": c.rho,
            "g": c.g,
            "CL": c.CL,
            "CL_given": c.CL_given,
            "axes": c.axes,
            "alpha0_deg": math.degrees(c.alpha0),
            "gamma0_deg": math.degrees(c.gamma0),
        },
        "analysed": {"longitudinal": analysis.longitudinal is not None, "lateral": analysis.lateral is not None},
        "nondimensional": {k: number(v) for k, v in analysis.nondimensional.items()},
        "stability_axes": {k: number(v) for k, v in analysis.stability.items()},
        "modes": modes_dict(analysis),
        "unidentified_roots": eigenvalue_pairs(unidentified),
        "checks": [check_dict(ch) for ch in result.checks],
        "warnings": [str(w) for w in analysis.warnings],
        "warnings_at": [warning_dict(w) for w in analysis.warnings],
        **({"avl": c.avl} if getattr(c, "avl", None) else {}),
        **({"controls": controls_dict(c.controls)} if getattr(c, "controls", ()) else {}),
        **({"transfer_functions": transfer_functions_dict(c)} if getattr(c, "controls", ()) else {}),
    }


def controls_dict(controls) -> dict:
    """{surface: {"longitudinal": {Xd, Zd, Md} | None, "lateral": {Yd, Ld, Nd} | None, "max": [negative, positive]
    [deg] | None, "rate" [deg/s], "lag", "delay" [s]}}: the surfaces applied, dimensional per radian in the file's
    units and axes (docs/output.md §4.2)."""
    return {
        s.name: {
            "longitudinal": None if s.longitudinal is None else {k: number(v) for k, v in s.longitudinal.items()},
            "lateral": None if s.lateral is None else {k: number(v) for k, v in s.lateral.items()},
            "max": None if s.max is None else [number(x) for x in s.max],
            "rate": number(s.rate),
            "lag": number(s.lag),
            "delay": number(s.delay),
        }
        for s in controls
    }


def transfer_functions_dict(condition) -> dict:
    """{surface: {output: {gain, zeros, poles}, "named_zeros": {...}}} (physics.transfer; docs/output.md §4.2)."""
    from stabcheck.physics import transfer

    out = {}
    for surface, functions in transfer.transfer_functions(condition).items():
        entry: dict = {
            output: {"gain": number(f.gain), "zeros": eigenvalue_pairs(f.zeros), "poles": eigenvalue_pairs(f.poles)}
            for output, f in functions.items()
        }
        entry["named_zeros"] = {name: number(value) for name, value in transfer.named_zeros(functions).items()}
        out[surface] = entry
    return out


def warning_dict(warning) -> dict:
    """A warning with where it points: the key path as written ('conditions[0].coefficients.Cmq'), line, column."""
    from stabcheck.io.problems import format_path

    return {
        "message": str(warning),
        "key": format_path(warning.path) or None,
        "line": warning.line,
        "column": warning.column,
    }


def error_dict(error) -> dict:
    first = error.problems[0]
    return {
        "message": first.format(error.filename),
        "line": first.line,
        "column": first.column,
        "file": first.file or error.filename,
        "problems": [
            {
                "message": p.message,
                "line": p.line,
                "column": p.column,
                "text": p.format(error.filename),
                "file": p.file or error.filename,
            }  # an AVL file the aircraft file names, else the file itself
            for p in error.problems
        ],
    }


def crash_dict(result) -> dict:
    """An internal error met while checking a file (exit 3): the file was not judged."""
    message = f"{result.path}: {result.crash}"
    return {
        "message": message,
        "line": None,
        "column": None,
        "internal": True,
        "problems": [{"message": result.crash, "line": None, "column": None, "text": message}],
    }


def json_report(results, profile: str = "notes") -> dict:
    """The JSON document of docs/output.md §4.2 as a value, every string safe to encode (text_safety.json_safe)."""
    return json_safe(document(results, profile))


def document(results, profile: str = "notes", lazy: bool = False) -> dict:
    """The JSON document of docs/output.md §4.2 as a value, strings as the files and results give them; ``lazy``:
    grid points as report.points_json.Items, built as they are written. In a document with a swept or uncertain
    condition whose points are streamed (made as they are written, not kept), each file's ``passed`` follows its
    conditions and the document's follows its files: they need every grid point (docs/output.md §4.2: the keys'
    order is not their meaning)."""
    from stabcheck.report.points_json import later

    swept = any(_streamed(c) for r in results for c in r.conditions)
    files = []
    for r in results:
        record = {
            "path": r.path,
            "config": list(r.config_files),
            "aircraft": r.aircraft.name if r.aircraft else None,
            "units": r.aircraft.units if r.aircraft else None,
            **({} if swept else {"passed": r.passed}),
            "error": error_dict(r.error) if r.error else (crash_dict(r) if r.crash else None),
            "conditions": [condition_dict(c, lazy) for c in r.conditions],
        }
        if swept:
            record["passed"] = later(lazy, lambda r=r: r.passed)
        files.append(record)
    out: dict = {
        "schema": SCHEMA,
        "stabcheck_version": __version__,
        "profile": profile,
        "config": applied_configs(results),
    }
    # never judged (nothing evaluated): no pass
    verdict = later(lazy, lambda: all(r.passed for r in results) and any(r.evaluated for r in results))
    if not swept:
        out["passed"] = verdict
    out["files"] = files
    if swept:
        out["passed"] = verdict
    return out


def _streamed(result) -> bool:
    """A condition whose envelope's points are made as the report reads them (report.points_json.streamed)."""
    envelope = getattr(result, "envelope", None)
    return envelope is not None and not envelope.points.kept


class Encoder(json.JSONEncoder):
    """json's encoder that makes a report.points_json.Later value when it reaches it."""

    def default(self, o):
        from stabcheck.report.points_json import Later

        if isinstance(o, Later):
            return o.make()
        return super().default(o)


def render_report(results, options) -> str:
    """The JSON document as text: json.dumps of json_report, indented, UTF-8 kept, never NaN. Registered in
    report.FORMATS."""
    return json.dumps(json_report(results, options.profile), indent=2, ensure_ascii=False, allow_nan=False) + "\n"


FLUSH = 1 << 16  # text pieces of the encoder held before they are handed to the sink


def write_report(results, options, sink) -> None:
    """The JSON document written to ``sink`` piece by piece (json.JSONEncoder.iterencode), each swept
    condition's grid points built part by part as they are written; the same text as render_report."""
    encoder = Encoder(indent=2, ensure_ascii=False, allow_nan=False)
    pieces: list[str] = []
    for piece in encoder.iterencode(json_safe(document(results, options.profile, lazy=True))):
        pieces.append(piece)
        if len(pieces) >= FLUSH:
            sink("".join(pieces))
            pieces.clear()
    pieces.append("\n")
    sink("".join(pieces))
