"""The ``asc diff`` report as Markdown (a CI job summary)."""

from __future__ import annotations

from asc_sizing.output.markdown import cell, code
from asc_sizing.output.wording.diff import coverage_cell, delta_text, old_new, verdict_line
from asc_sizing.sheet.diff import DiffReport


def render(report: DiffReport) -> str:
    out = [f"## asc diff: {'PASS' if report.passed else 'FAIL'}", ""]
    out += [f"{code(report.base_path)} → {code(report.new_path)}", ""]
    changed = [c for c in report.changes if c.changed]
    if changed:
        out += [
            "| Actuator | Requirement | Old | New | Delta | Change | Bench evidence |",
            "|---|---|---|---|---:|---|---|",
        ]
        for c in changed:
            old, new = old_new(c)
            out.append(
                f"| {c.actuator} | {c.req.label} | {cell(old)} | {cell(new)} | {delta_text(c)} | {c.direction} | "
                f"{cell(coverage_cell(c, report))} |"
            )
    else:
        out.append("No requirement changed.")
    out.append("")
    if report.check_changes:
        out += ["| Actuator | Check | Old | New | Detail |", "|---|---|---|---|---|"]
        for k in report.check_changes:
            out.append(f"| {k.actuator} | {k.id} | {k.old} | {k.new} | {cell(k.detail)} |")
        out.append("")
    if report.reasons:
        out += ["**The gate fails because:**", ""]
        out += [f"- {cell(r)}" for r in report.reasons]
        out.append("")
    out += [f"**{verdict_line(report)}**", ""]
    return "\n".join(out)
