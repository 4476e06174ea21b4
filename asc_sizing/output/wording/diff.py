"""Words of an ``asc diff`` report that the table and Markdown forms share: old and new
requirement, the change, the bench evidence and the gate's verdict line."""

from __future__ import annotations

from asc_sizing.output.numbers import fmt
from asc_sizing.sheet.diff import DiffReport, RequirementChange, coverage_text
from asc_sizing.sheet.wording import requirement_line


def old_new(c: RequirementChange) -> tuple[str, str]:
    """The old and the new requirement in words (``-`` where there is none)."""
    return (requirement_line(c.old) if c.old else "-", requirement_line(c.new) if c.new else "-")


def delta_text(c: RequirementChange) -> str:
    """The change of the value with its unit, absolute and in per cent (``+65 N*m (+11.1 %)``;
    ``-`` when the value did not change)."""
    if c.delta is None or "value" not in c.what:
        return "-"
    pct = f" ({c.delta_pct:+.1f} %)" if c.delta_pct is not None else ""
    return f"{'+' if c.delta >= 0 else ''}{fmt(c.delta)} {c.req.unit}{pct}"


def coverage_cell(c: RequirementChange, report: DiffReport) -> str:
    """Whether the bench records still cover the new requirement."""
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
