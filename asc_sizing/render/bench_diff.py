"""``asc diff`` results: terminal table, JSON and Markdown (a CI job summary).

The JUnit form is in :mod:`asc_sizing.render.junit`.
"""

from __future__ import annotations

import json

from asc_sizing import __version__
from asc_sizing.render.bench_check import plain
from asc_sizing.render.numbers import fmt, jsonable
from asc_sizing.sheet.diff import DiffReport, RequirementChange, coverage_text
from asc_sizing.sheet.wording import requirement_line

_DIR_STYLE = {"tightened": "bold yellow", "loosened": "cyan", "added": "bold yellow", "removed": "cyan"}


def _req_dict(r) -> dict | None:
    if r is None:
        return None
    return {"value": r.value, "tolerance": r.tolerance, "kind": r.kind, "unit": r.unit, "condition": r.condition_text}


def _cov_dict(cov) -> dict | None:
    if cov is None:
        return None
    return {
        "status": cov.status,
        "measured": cov.measured,
        "margin": cov.margin,
        "margin_pct": cov.margin_pct,
        "detail": coverage_text(cov),
    }


def _change_dict(c: RequirementChange) -> dict:
    return {
        "actuator": c.actuator,
        "id": c.id,
        "label": c.req.label,
        "changed": c.changed,
        "direction": c.direction,
        "what": list(c.what),
        "old": _req_dict(c.old),
        "new": _req_dict(c.new),
        "delta": c.delta,
        "delta_pct": c.delta_pct,
        "bench_old": _cov_dict(c.old_coverage),
        "bench_new": _cov_dict(c.coverage),
        "gate_failure": c.gate_failure or None,
    }


def report_dict(report: DiffReport) -> dict:
    doc = {
        "tool": {"name": "asc-sizing", "version": __version__},
        "command": "diff",
        "base": {"path": report.base_path, "sha256": report.base_sha256},
        "new": {"path": report.new_path, "sha256": report.new_sha256},
        "bench": list(report.bench_files),
        "strict": report.strict,
        "requirements": [_change_dict(c) for c in report.changes],
        "check_changes": [
            {"actuator": k.actuator, "id": k.id, "old": k.old, "new": k.new, "detail": k.detail}
            for k in report.check_changes
        ],
        "new_failing_checks": [
            {"actuator": k.actuator, "id": k.id, "detail": k.detail} for k in report.new_failing_checks
        ],
        "reasons": list(report.reasons),
        "verdict": report.verdict,
    }
    return jsonable(doc)


def render_json(report: DiffReport) -> str:
    return json.dumps(report_dict(report), indent=2, ensure_ascii=False) + "\n"


def _old_new(c: RequirementChange) -> tuple[str, str]:
    return (requirement_line(c.old) if c.old else "-", requirement_line(c.new) if c.new else "-")


def _delta(c: RequirementChange) -> str:
    if c.delta is None or "value" not in c.what:
        return "-"
    pct = f" ({c.delta_pct:+.1f} %)" if c.delta_pct is not None else ""
    return f"{'+' if c.delta >= 0 else ''}{fmt(c.delta)}{pct}"


def _coverage(c: RequirementChange, report: DiffReport) -> str:
    if not report.bench_given:
        return "not assessed (no --bench)"
    cov = c.coverage
    if cov is None:
        return "-"
    return f"{cov.status.replace('_', ' ')}: {coverage_text(cov)}"


def verdict_line(report: DiffReport) -> str:
    n = sum(c.changed for c in report.changes)
    word = "PASS" if report.passed else "FAIL"
    if report.passed:
        return f"Gate: {word} ({n} requirement(s) changed)"
    return f"Gate: {word} ({len(report.reasons)} reason(s))"


def _md(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", "<br>")


def render_markdown(report: DiffReport) -> str:
    out = [f"## asc diff: {'PASS' if report.passed else 'FAIL'}", ""]
    out += [f"`{report.base_path}` → `{report.new_path}`", ""]
    changed = [c for c in report.changes if c.changed]
    if changed:
        out += [
            "| Actuator | Requirement | Old | New | Delta | Change | Bench evidence |",
            "|---|---|---|---|---:|---|---|",
        ]
        for c in changed:
            old, new = _old_new(c)
            out.append(
                f"| {c.actuator} | {c.req.label} | {_md(old)} | {_md(new)} | {_delta(c)} | {c.direction} | "
                f"{_md(_coverage(c, report))} |"
            )
    else:
        out.append("No requirement changed.")
    out.append("")
    if report.check_changes:
        out += ["| Actuator | Check | Old | New | Detail |", "|---|---|---|---|---|"]
        for k in report.check_changes:
            out.append(f"| {k.actuator} | {k.id} | {k.old} | {k.new} | {_md(k.detail)} |")
        out.append("")
    if report.reasons:
        out += ["**The gate fails because:**", ""]
        out += [f"- {_md(r)}" for r in report.reasons]
        out.append("")
    out += [f"**{verdict_line(report)}**", ""]
    return "\n".join(out)


def render_table(report: DiffReport):
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    parts = [Text(f"Spec change — {report.base_path} → {report.new_path}", style="bold")]
    changed = [c for c in report.changes if c.changed]
    if changed:
        t = Table(expand=False)
        for name, justify in (
            ("Actuator", "left"),
            ("Item", "left"),
            ("Old", "right"),
            ("New", "right"),
            ("Delta", "right"),
            ("Change", "left"),
            ("Bench evidence", "left"),
        ):
            t.add_column(name, justify=justify, no_wrap=name in ("Actuator", "Change"))
        for c in changed:
            old, new = _old_new(c)
            t.add_row(
                *plain(
                    c.actuator,
                    c.req.label,
                    old,
                    new,
                    _delta(c),
                    Text(c.direction, style=_DIR_STYLE.get(c.direction, "")),
                    _coverage(c, report),
                )
            )
        parts += [Text(""), t]
    else:
        parts.append(Text("No requirement changed."))
    if report.check_changes:
        ct = Table(title="Checks whose verdict changed", title_justify="left", title_style="bold", expand=False)
        for name in ("Actuator", "Check", "Old", "New", "Detail"):
            ct.add_column(name, no_wrap=name != "Detail")
        for k in report.check_changes:
            ct.add_row(*plain(k.actuator, k.id, k.old, k.new, k.detail))
        parts.append(ct)
    for r in report.reasons:
        parts.append(Text(f"  ✗ {r}", style="red"))
    parts.append(Text(verdict_line(report), style="bold green" if report.passed else "bold red"))
    return Group(*parts)
