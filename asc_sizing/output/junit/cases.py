"""The test case and the ``<testsuites>`` document every JUnit form is written as."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Case:
    classname: str
    name: str
    outcome: str  # "pass" | "fail" | "skip"
    message: str = ""
    text: str = ""


def junit_xml(suites: list[tuple[str, list[Case]]], name: str, properties: dict[str, str]) -> str:
    """Serialise ``suites`` (name, cases) as a ``<testsuites>`` document. Every string passes the
    XML escaper (:func:`asc_sizing.output.escape.xml`; the element tree escapes markup)."""
    import xml.etree.ElementTree as ET

    from asc_sizing.output.escape import xml

    name = xml(name)
    properties = {xml(k): xml(v) for k, v in properties.items()}
    suites = [
        (xml(s), [Case(xml(c.classname), xml(c.name), c.outcome, xml(c.message), xml(c.text)) for c in cases])
        for s, cases in suites
    ]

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
