"""JUnit XML of an ``asc size`` sheet: per actuator, one case per requirement row and one per check."""

from __future__ import annotations

from asc_sizing.output.junit.cases import Case, junit_xml
from asc_sizing.output.wording.sheet import check_relation, computed_text, requirement_text


def _requirement_case(r, axle: str) -> Case:
    lines = [f"{r.label}: {requirement_text(r)} {r.unit} ({r.condition_text})"]
    if r.computed is not None:
        lines.append(f"computed {computed_text(r)} {r.unit}")
    if r.override:
        lines.append(f"override: {r.override_reason}")
    lines.append(f"source: {r.source}")
    if r.provenance:
        lines.append(f"inputs: {r.provenance}")
    return Case(f"asc.size.{axle}.requirement", r.id, "pass", text="\n".join(lines))


def _check_case(c, axle: str, strict: bool) -> Case:
    relation = check_relation(c)
    text = f"{relation}: {c.detail}" if relation else c.detail
    cls = f"asc.size.{axle}.check"
    if c.fails(strict):
        return Case(cls, c.id, "fail", f"{c.id} ({axle}) fails: {text}", text)
    if c.passed is False:
        return Case(cls, c.id, "skip", f"warning, fails under --strict: {text}", text)
    return Case(cls, c.id, "pass", text=text)


def render(sheet) -> str:
    """JUnit XML of a :class:`~asc_sizing.sheet.Sheet`: per actuator, one case per requirement row
    (the row and its source; it passes) and one per sheet check."""
    suites = []
    for a in sheet.actuators:
        cases = [_requirement_case(r, a.axle) for r in a.requirements]
        cases += [_check_case(c, a.axle, sheet.strict) for c in a.checks]
        suites.append((f"asc size: {a.axle} actuator", cases))
    props = {"config": sheet.config_path, "config_sha256": sheet.config_sha256}
    return junit_xml(suites, "asc size", props)
