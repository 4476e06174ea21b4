"""JUnit XML for CI test reporting: one test case per requirement (``asc check``, ``asc diff``).

A passing requirement is a passing case, a failing one a ``<failure>``, a requirement without
bench evidence a ``<skipped>`` case (a ``<failure>`` under ``--strict``). No timestamps, so the
same input gives the same bytes.
"""

from __future__ import annotations

from dataclasses import dataclass

from asc_sizing.render.sheet_text import requirement_text


@dataclass(frozen=True)
class Case:
    classname: str
    name: str
    outcome: str  # "pass" | "fail" | "skip"
    message: str = ""
    text: str = ""


def junit_xml(suites: list[tuple[str, list[Case]]], name: str, properties: dict[str, str]) -> str:
    """Serialise ``suites`` (name, cases) as a ``<testsuites>`` document."""
    import xml.etree.ElementTree as ET

    root = ET.Element("testsuites", name=name)
    totals = {"tests": 0, "failures": 0, "skipped": 0}
    for suite_name, cases in suites:
        n_fail = sum(c.outcome == "fail" for c in cases)
        n_skip = sum(c.outcome == "skip" for c in cases)
        suite = ET.SubElement(
            root,
            "testsuite",
            name=suite_name,
            tests=str(len(cases)),
            failures=str(n_fail),
            errors="0",
            skipped=str(n_skip),
            time="0",
        )
        props = ET.SubElement(suite, "properties")
        for k, v in properties.items():
            ET.SubElement(props, "property", name=k, value=v)
        for c in cases:
            case = ET.SubElement(suite, "testcase", classname=c.classname, name=c.name, time="0")
            if c.outcome == "fail":
                ET.SubElement(case, "failure", message=c.message, type="requirement").text = c.text or c.message
            elif c.outcome == "skip":
                ET.SubElement(case, "skipped", message=c.message)
            if c.text and c.outcome != "fail":
                ET.SubElement(case, "system-out").text = c.text
        totals["tests"] += len(cases)
        totals["failures"] += n_fail
        totals["skipped"] += n_skip
    for k, v in totals.items():
        root.set(k, str(v))
    root.set("errors", "0")
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _check_case(r, strict: bool, prefix: str) -> Case:
    from asc_sizing.render.bench_check import margin_text, measured_text, row_status

    q = r.requirement
    required = f"{requirement_text(q)} {q.unit} ({q.condition_text})"
    st = row_status(r, strict)
    lines = [f"required {required}"]
    if r.decisive is not None:
        lines.append(f"measured {measured_text(r.decisive, q.unit)} ({r.decisive.measurement.source})")
        lines.append(f"margin {margin_text(r.margin, r.margin_pct, q.unit)}")
    for e in r.evidence:
        if e.detail:
            lines.append(f"{e.measurement.source} ({e.status}): {e.detail}")
    text = "\n".join(lines)
    cls = f"{prefix}.{r.actuator}"
    if st == "pass":
        return Case(cls, q.id, "pass", text=text)
    if r.status == "not_verified":
        msg = f"{q.label} ({r.actuator}) not verified: no usable bench measurement"
        return Case(cls, q.id, "fail" if strict else "skip", msg, text)
    msg = (
        f"{q.label} ({r.actuator}): measured {measured_text(r.decisive, q.unit)}, required {required}, "
        f"margin {margin_text(r.margin, r.margin_pct, q.unit)}"
    )
    return Case(cls, q.id, "fail", msg, text)


def render_check(report) -> str:
    """JUnit XML of an ``asc check`` report (:class:`~asc_sizing.sheet.verdict.CheckReport`)."""
    suites = []
    for actuator in dict.fromkeys(r.actuator for r in report.rows):
        cases = [_check_case(r, report.strict, "asc.check") for r in report.rows if r.actuator == actuator]
        suites.append((f"asc check: {actuator} actuator", cases))
    props = {"config": report.config_path, "config_sha256": report.config_sha256, "bench": " ".join(report.bench_files)}
    return junit_xml(suites, "asc check", props)


def render_diff(report) -> str:
    """JUnit XML of an ``asc diff`` report (:class:`~asc_sizing.sheet.diff.DiffReport`): one case
    per requirement, plus one per actuator for the new spec's own checks."""
    suites = []
    for actuator in dict.fromkeys(c.actuator for c in report.changes):
        cases = []
        for c in (c for c in report.changes if c.actuator == actuator):
            text = c.summary()
            if c.gate_failure:
                cases.append(Case(f"asc.diff.{actuator}", c.id, "fail", c.gate_failure, text))
            else:
                cases.append(Case(f"asc.diff.{actuator}", c.id, "pass", text=text))
        failing = [k for k in report.new_failing_checks if k.actuator == actuator]
        if failing:
            msg = "; ".join(f"{k.id}: {k.detail}" for k in failing)
            cases.append(Case(f"asc.diff.{actuator}", "sheet_checks", "fail", f"the new spec fails {msg}", msg))
        else:
            cases.append(Case(f"asc.diff.{actuator}", "sheet_checks", "pass", text="the new spec passes its checks"))
        suites.append((f"asc diff: {actuator} actuator", cases))
    props = {
        "base": report.base_path,
        "new": report.new_path,
        "base_sha256": report.base_sha256,
        "new_sha256": report.new_sha256,
    }
    return junit_xml(suites, "asc diff", props)
