"""``asc check`` results: terminal table, JSON and Markdown (a CI job summary).

The JUnit form is in :mod:`asc_sizing.render.junit`.
"""

from __future__ import annotations

import json

from asc_sizing import __version__
from asc_sizing.render.numbers import fmt, jsonable
from asc_sizing.render.sheet_text import requirement_text
from asc_sizing.sheet.verdict import CheckReport, Evidence, RequirementCheck

STATUS_WORD = {"pass": "PASS", "fail": "FAIL", "not_verified": "not verified", "unusable": "unusable"}
STATUS_MARK = {"pass": "✅ pass", "fail": "❌ fail", "not_verified": "⚠️ not verified", "unusable": "unusable"}
_STYLE = {"pass": "bold green", "fail": "bold red", "not_verified": "yellow", "unusable": "dim"}

# units of the by-products a trace extraction reports (asc_sizing.bench.extract)
FIGURE_UNITS = {
    "window": "s",
    "t_at": "s",
    "noise": "N*m",
    "rise_time": "s",
    "mean_rate": "N*m/s",
    "offset": "N*m",
    "current": "A",
    "intercept": "N*m",
    "r2": "-",
    "rms": "N*m",
    "samples": "-",
    "angle_span": "rad",
}


def plain(*cells):
    """Table cells as rich Text, so that brackets in file names and units are not read as markup."""
    from rich.text import Text

    return [Text(c) if isinstance(c, str) else c for c in cells]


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


def _evidence_dict(e: Evidence) -> dict:
    return {
        "source": e.measurement.source,
        "written": e.measurement.written or None,
        "status": e.status,
        "measured": e.measured,
        "uncertainty": e.uncertainty,
        "margin": e.margin,
        "margin_pct": e.margin_pct,
        "condition": e.measurement.condition_text,
        "detail": e.detail,
    }


def _row_dict(r: RequirementCheck, strict: bool) -> dict:
    q = r.requirement
    return {
        "actuator": r.actuator,
        "id": q.id,
        "label": q.label,
        "kind": q.kind,
        "required": q.value,
        "tolerance": q.tolerance,
        "unit": q.unit,
        "condition": q.condition_text,
        "status": row_status(r, strict),
        "measured": r.measured,
        "uncertainty": r.decisive.uncertainty if r.decisive else None,
        "margin": r.margin,
        "margin_pct": r.margin_pct,
        "evidence": [_evidence_dict(e) for e in r.evidence],
    }


def trace_dicts(report: CheckReport) -> list[dict]:
    out = []
    for t in report.traces:
        out.append(
            {
                "file": t.file,
                "test": t.test,
                "actuator": t.actuator,
                "samples": t.samples,
                "duration": t.duration,
                "spacing": list(t.spacing),
                "figures": {k: {"value": v, "unit": FIGURE_UNITS.get(k, "-")} for k, v in sorted(t.figures.items())},
                "items": [
                    {
                        "id": m.id,
                        "value": m.value,
                        "uncertainty": m.uncertainty,
                        "unit": _si_unit(m.id),
                        "condition": m.condition_text,
                        "usable": m.usable,
                        "detail": m.detail,
                    }
                    for m in t.measurements
                ],
                "sine": [
                    {
                        "frequency": p.frequency,
                        "gain": p.gain,
                        "gain_unit": f"N*m/{p.input_unit}",
                        "phase_lag_deg": p.lag,
                        "phase_lag_se_deg": p.lag_se,
                        "input_amplitude": p.input_amplitude,
                        "usable": p.usable,
                        "detail": p.detail,
                    }
                    for p in t.sine
                ],
                "notes": list(t.notes),
            }
        )
    return out


def _si_unit(rid: str) -> str:
    from asc_sizing.bench.types import MEASURED_UNITS

    return MEASURED_UNITS[rid]


def report_dict(report: CheckReport) -> dict:
    doc = {
        "tool": {"name": "asc-sizing", "version": __version__},
        "command": "check",
        "config": {"path": report.config_path, "sha256": report.config_sha256},
        "bench": list(report.bench_files),
        "strict": report.strict,
        "requirements": [_row_dict(r, report.strict) for r in report.rows],
        "traces": trace_dicts(report),
        "response": [
            {"actuator": s.actuator, "f_45_hz": s.f_45, "phase_lag_target_deg": 45.0, "note": s.note}
            for s in report.response
        ],
        "summary": summary_counts(report.rows, report.strict),
        "verdict": report.verdict,
    }
    if report.identification is not None:
        from asc_sizing.render.bench_identify import identification_dict

        doc["identification"] = identification_dict(report.identification)
    return jsonable(doc)


def render_json(report: CheckReport) -> str:
    return json.dumps(report_dict(report), indent=2, ensure_ascii=False) + "\n"


def _md(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", "<br>")


def trace_result_text(t) -> str:
    parts = []
    for m in t.measurements:
        if m.usable:
            u = _si_unit(m.id)
            val = f"{fmt(m.value)}" + (f" ± {fmt(m.uncertainty, 2)}" if m.uncertainty else "")
            cond = f" at {m.condition_text}" if m.condition_text else ""
            parts.append(f"{m.id} = {val} {u}{cond}")
        else:
            parts.append(f"{m.id}: {m.detail}")
    for p in t.sine:
        if p.usable:
            parts.append(f"{fmt(p.frequency)} Hz: gain {fmt(p.gain)} N*m/{p.input_unit}, lag {fmt(p.lag)} deg")
        else:
            parts.append(f"{fmt(p.frequency)} Hz: {p.detail}")
    return "; ".join(parts)


def render_markdown(report: CheckReport) -> str:
    out = [f"## asc check: {'PASS' if report.passed else 'FAIL'}", ""]
    files = ", ".join(f"`{f}`" for f in report.bench_files)
    out += [f"Config `{report.config_path}` (sha256 `{report.config_sha256[:12]}`); bench data {files}.", ""]
    out += [
        "| Actuator | Requirement | Required | Condition | Measured | Margin | Status |",
        "|---|---|---:|---|---:|---:|---|",
    ]
    for r in report.rows:
        q = r.requirement
        out.append(
            f"| {r.actuator} | {q.label} | {requirement_text(q)} {q.unit} | {_md(q.condition_text)} | "
            f"{measured_text(r.decisive, q.unit)} | {margin_text(r.margin, r.margin_pct, q.unit)} | "
            f"{STATUS_MARK[row_status(r, report.strict)]} |"
        )
    out += ["", f"**{verdict_line(report)}**", ""]
    details = [(r, e) for r in report.rows for e in r.evidence if e.detail or e.status == "unusable"]
    if details:
        out += ["<details><summary>Evidence notes</summary>", ""]
        for r, e in details:
            out.append(f"- {r.actuator} {r.requirement.id} ({e.measurement.source}, {e.status}): {_md(e.detail)}")
        out += ["", "</details>", ""]
    if report.traces:
        out += [
            "### Traces",
            "",
            "| File | Test | Actuator | Samples | Duration | Result |",
            "|---|---|---|---:|---:|---|",
        ]
        for t in report.traces:
            cells = (
                f"`{t.file}`",
                t.test,
                t.actuator,
                str(t.samples),
                f"{fmt(t.duration)} s",
                _md(trace_result_text(t)),
            )
            out.append("| " + " | ".join(cells) + " |")
        out.append("")
    for s in report.response:
        f45 = f"{fmt(s.f_45)} Hz" if s.f_45 is not None else f"not bracketed ({s.note})"
        out += [f"Frequency response ({s.actuator}): 45 deg phase lag at {f45}.", ""]
    if report.identification is not None:
        from asc_sizing.render.bench_identify import identification_markdown

        out += identification_markdown(report.identification)
    return "\n".join(out)


def render_table(report: CheckReport):
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    parts = [Text(f"Bench check — {report.config_path}", style="bold")]
    parts.append(Text("bench data: " + ", ".join(report.bench_files), style="dim"))
    tables = []
    for actuator in dict.fromkeys(r.actuator for r in report.rows):
        t = Table(title=f"{actuator.capitalize()} actuator", title_justify="left", title_style="bold", expand=False)
        for name, justify in (("Item", "left"), ("Required", "right"), ("Measured", "right"), ("Margin", "right")):
            t.add_column(name, justify=justify, no_wrap=name == "Item")
        t.add_column("Status", no_wrap=True)
        for r in (r for r in report.rows if r.actuator == actuator):
            q = r.requirement
            st = row_status(r, report.strict)
            t.add_row(
                *plain(
                    q.id,
                    required_text(q),
                    measured_text(r.decisive, q.unit),
                    margin_text(r.margin, r.margin_pct, q.unit),
                    Text(STATUS_WORD[st], style=_STYLE[st]),
                )
            )
        tables.append(t)
    parts += [Text(""), *tables]
    notes = Text()
    for r in report.rows:
        for e in r.evidence:
            if e.detail:
                notes.append(f"  {r.actuator} {r.requirement.id} ", style="bold")
                notes.append(f"{e.measurement.source} ({e.status}): {e.detail}\n", style="dim")
    if notes.plain:
        parts += [Text("Notes", style="bold"), notes]
    if report.traces:
        tt = Table(title="Traces", title_justify="left", title_style="bold", expand=False)
        for name in ("File", "Test", "Actuator", "Samples", "Duration", "Result"):
            tt.add_column(name, no_wrap=name not in ("Result", "File"))
        for tr in report.traces:
            tt.add_row(
                *plain(tr.file, tr.test, tr.actuator, str(tr.samples), f"{fmt(tr.duration)} s", trace_result_text(tr))
            )
        parts += [tt]
    for s in report.response:
        f45 = f"{fmt(s.f_45)} Hz" if s.f_45 is not None else f"not bracketed ({s.note})"
        parts.append(Text(f"Frequency response ({s.actuator}): 45 deg phase lag at {f45}"))
    if report.identification is not None:
        from asc_sizing.render.bench_identify import identification_table

        parts += identification_table(report.identification)
    parts.append(Text(verdict_line(report), style="bold green" if report.passed else "bold red"))
    return Group(*parts)
