"""Words of an ``asc check`` report that the table, Markdown and JUnit forms share: the status of a
row, the required, measured and margin cells, the verdict line, a trace's result in one line and
the identified parameters' cells."""

from __future__ import annotations

from asc_sizing.output.numbers import fmt
from asc_sizing.output.wording.sheet import requirement_text
from asc_sizing.sheet.verdict import CheckReport, Evidence, RequirementCheck

STATUS_WORD = {"pass": "PASS", "fail": "FAIL", "not_verified": "not verified", "unusable": "unusable"}
STATUS_MARK = {"pass": "✅ pass", "fail": "❌ fail", "not_verified": "⚠️ not verified", "unusable": "unusable"}


def row_status(r: RequirementCheck, strict: bool) -> str:
    """Status word of a row; ``not verified`` is a failure under ``--strict``."""
    if r.status == "not_verified" and strict:
        return "fail"
    return r.status


def required_text(q) -> str:
    """``Min. 585 N*m at 40 A``: the effective requirement with its unit and numeric condition."""
    text = f"{requirement_text(q)} {q.unit}"
    return f"{text} {q.condition.text}" if q.condition is not None else text


def margin_text(mg: float | None, pct: float | None, unit: str) -> str:
    if mg is None:
        return "-"
    s = f"{'+' if mg >= 0 else ''}{fmt(mg)} {unit}"
    if pct is not None:
        s += f" ({pct:+.1f} %)"
    return s


def measured_text(e: Evidence | None, unit: str) -> str:
    if e is None or e.measured is None:
        return "-"
    s = f"{fmt(e.measured)}"
    if e.uncertainty:
        s += f" ± {fmt(e.uncertainty, 2)}"
    return f"{s} {unit}"


def summary_counts(rows, strict: bool) -> dict[str, int]:
    counts = {"pass": 0, "fail": 0, "not_verified": 0}
    for r in rows:
        counts[r.status] += 1
    if strict:
        counts["fail"] += counts["not_verified"]
        counts["not_verified"] = 0
    return counts


def verdict_line(report: CheckReport) -> str:
    c = summary_counts(report.rows, report.strict)
    word = "PASS" if report.passed else "FAIL"
    parts = [f"{c['pass']} passed", f"{c['fail']} failed"]
    if c["not_verified"]:
        parts.append(f"{c['not_verified']} not verified")
    if report.strict:
        parts.append("strict: not verified counts as failed")
    return f"Verdict: {word} ({', '.join(parts)})"


def si_unit(rid: str) -> str:
    """SI unit of a measured item (``torque_rate`` -> ``N*m/s``)."""
    from asc_sizing.bench.types import MEASURED_UNITS

    return MEASURED_UNITS[rid]


def sheet_unit(rid: str) -> tuple[str, float]:
    """The unit a measured item is shown in, the sheet's (stiffness in N*m/deg, as Table 2), and
    the factor from its SI value: ``("N*m/deg", pi/180)`` for ``total_stiffness``."""
    from asc_sizing.requirements import REQUIREMENTS

    si = si_unit(rid)
    shown = REQUIREMENTS[rid].unit
    if shown == si:
        return si, 1.0
    from asc_sizing.units import to_si

    return shown, 1.0 / to_si(f"1 {shown}", si)


def gain_text(gain: float | None, input_unit: str) -> str:
    """A sine segment's gain: dimensionless where output and command are both torques
    (``0.998``), else output torque per command unit (``12.1 N*m/deg``)."""
    return fmt(gain) if input_unit == "N*m" else f"{fmt(gain)} N*m/{input_unit}"


def trace_result_text(t) -> str:
    """What a trace gave, in one line: each measured item (in the sheet's unit), or each sine
    segment's gain and lag."""
    parts = []
    for m in t.measurements:
        if m.usable:
            u, k = sheet_unit(m.id)
            val = f"{fmt(m.value * k)}" + (f" ± {fmt(m.uncertainty * k, 2)}" if m.uncertainty else "")
            cond = f" at {m.condition_text}" if m.condition_text else ""
            parts.append(f"{m.id} = {val} {u}{cond}")
        else:
            parts.append(f"{m.id}: {m.detail}")
    for p in t.sine:
        if p.usable:
            parts.append(f"{fmt(p.frequency)} Hz: gain {gain_text(p.gain, p.input_unit)}, lag {fmt(p.lag)} deg")
        else:
            parts.append(f"{fmt(p.frequency)} Hz: {p.detail}")
    return "; ".join(parts)


def response_text(s) -> str:
    """``Frequency response (front): 45 deg phase lag at 3.1 Hz``."""
    f45 = f"{fmt(s.f_45)} Hz" if s.f_45 is not None else f"not bracketed ({s.note})"
    return f"Frequency response ({s.actuator}): 45 deg phase lag at {f45}"


# ---------------------------------------------------------------- identification (model against bench)
def value_text(v) -> str:
    """An identified value with its standard error and unit."""
    s = fmt(v.value)
    if v.se is not None:
        s += f" ± {fmt(v.se, 2)}"
    return s if v.unit == "-" else f"{s} {v.unit}"


def spec_text(v) -> str:
    """The spec's value of an identified parameter."""
    if v.spec is None:
        return "-"
    return fmt(v.spec) if v.unit == "-" else f"{fmt(v.spec)} {v.unit}"


def comparison_cells(c) -> tuple[str, str, str, str]:
    """Measured, model (spec), model (identified) and the RMS torque errors of one record."""
    unit = f" {c.unit}"
    meas = "-" if c.measured is None else fmt(c.measured) + unit
    spec = "-" if c.model_spec is None else fmt(c.model_spec) + unit
    fit = "-" if c.model_fit is None else fmt(c.model_fit) + unit
    rms = "-"
    if c.rms_spec is not None:
        rms = f"{fmt(c.rms_spec, 3)} / " + ("-" if c.rms_fit is None else fmt(c.rms_fit, 3)) + " N*m"
    return meas, spec, fit, rms
