"""The ``asc check`` report as Markdown (a CI job summary): the verdict table, evidence notes,
traces, the frequency response and the model against the bench."""

from __future__ import annotations

from asc_sizing.output.markdown import cell, code
from asc_sizing.output.numbers import fmt
from asc_sizing.output.wording.check import (
    STATUS_MARK,
    comparison_cells,
    margin_text,
    measured_text,
    response_text,
    row_status,
    spec_text,
    trace_result_text,
    value_text,
    verdict_line,
)
from asc_sizing.output.wording.sheet import requirement_text
from asc_sizing.sheet.verdict import CheckReport


def identification_markdown(reports) -> list[str]:
    out = []
    for r in reports:
        out += [f"### Model against bench ({r.actuator})", ""]
        if r.values:
            out += ["| Parameter | Identified | Spec | Method | From |", "|---|---:|---:|---|---|"]
            for v in r.values:
                source = code(v.source, table=True)
                out.append(f"| {v.name} | {value_text(v)} | {spec_text(v)} | {cell(v.method)} | {source} |")
            out.append("")
        if r.comparisons:
            out += [
                "| Record | Figure | Measured | Model (spec) | Model (identified) | RMS torque error (spec / ident.) |",
                "|---|---|---:|---:|---:|---:|",
            ]
            for c in r.comparisons:
                meas, spec, fit, rms = comparison_cells(c)
                out.append(f"| {code(c.source, table=True)} | {c.figure} | {meas} | {spec} | {fit} | {rms} |")
            out.append("")
        out += [f"- {cell(n)}" for n in r.notes]
        if r.notes:
            out.append("")
    return out


def render(report: CheckReport) -> str:
    out = [f"## asc check: {'PASS' if report.passed else 'FAIL'}", ""]
    files = ", ".join(code(f) for f in report.bench_files)
    out += [f"Config {code(report.config_path)} (sha256 `{report.config_sha256[:12]}`); bench data {files}.", ""]
    out += [
        "| Actuator | Requirement | Required | Condition | Measured | Margin | Status |",
        "|---|---|---:|---|---:|---:|---|",
    ]
    for r in report.rows:
        q = r.requirement
        out.append(
            f"| {r.actuator} | {q.label} | {requirement_text(q)} {q.unit} | {cell(q.condition_text)} | "
            f"{measured_text(r.decisive, q.unit)} | {margin_text(r.margin, r.margin_pct, q.unit)} | "
            f"{STATUS_MARK[row_status(r, report.strict)]} |"
        )
    out += ["", f"**{verdict_line(report)}**", ""]
    details = [(r, e) for r in report.rows for e in r.evidence if e.detail or e.status == "unusable"]
    if details:
        out += ["<details><summary>Evidence notes</summary>", ""]
        for r, e in details:
            out.append(
                f"- {r.actuator} {r.requirement.id} ({cell(e.measurement.source)}, {e.status}): {cell(e.detail)}"
            )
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
                code(t.file, table=True),
                t.test,
                t.actuator,
                str(t.samples),
                f"{fmt(t.duration)} s",
                cell(trace_result_text(t)),
            )
            out.append("| " + " | ".join(cells) + " |")
        out.append("")
    for s in report.response:
        out += [f"{response_text(s)}.", ""]
    if report.identification is not None:
        out += identification_markdown(report.identification)
    return "\n".join(out)
