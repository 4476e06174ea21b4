"""The requirement sheet as GitHub-flavoured Markdown (fits a CI job summary)."""

from __future__ import annotations

from asc_sizing.output.markdown import cell, code
from asc_sizing.output.wording.hints import hint_lines
from asc_sizing.output.wording.sheet import computed_text, requirement_text, status, verdict_line
from asc_sizing.sheet import Sheet


def render(sheet: Sheet) -> str:
    out = [f"# Requirement sheet — {code(sheet.config_path)}", ""]
    for a in sheet.actuators:
        out += [f"## {a.axle.capitalize()} actuator", ""]
        out += ["| Item | Requirement | Computed | Unit | Condition | Source |", "|---|---:|---:|---|---|---|"]
        for r in a.requirements:
            req = requirement_text(r) + (" (override)" if r.override else "")
            src = r.source + (f"; override: {r.override_reason}" if r.override else "")
            src += f"; inputs: {r.provenance}" if r.provenance else ""
            out.append(
                f"| {r.label} | {req} | {computed_text(r)} | {r.unit} | {cell(r.condition_text)} | {cell(src)} |"
            )
        out += ["", "| Check | Result | Value | Limit | Unit | Detail |", "|---|---|---:|---:|---|---|"]
        for c in a.checks:
            v = "-" if c.value is None else f"{c.value:.4g}"
            lim = "-" if c.limit is None else f"{c.limit:.4g}"
            out.append(f"| {c.id} | {status(c, sheet.strict)} | {v} | {lim} | {c.unit} | {cell(c.detail)} |")
        out.append("")
    out += [f"**{verdict_line(sheet)}**", ""]
    hints = hint_lines(sheet)
    if hints:
        out += [f"- {line.strip()}" for line in hints] + [""]
    return "\n".join(out)
