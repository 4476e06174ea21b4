"""A fleet-statistics result (``asc usage``) as Markdown."""

from __future__ import annotations

from asc_sizing.output.escape import code_block, markdown
from asc_sizing.output.wording.usage import overview, rows
from asc_sizing.output.yaml.usage import targets_yaml
from asc_sizing.usage.stats import UsageResult


def render(r: UsageResult) -> str:
    out = ["# Real-world use from fleet logs", ""]
    out += [f"- {markdown(line.strip(), table=False)}" for line in overview(r)]
    out += [
        "",
        "| statistic | \\|a_y\\| [m/s^2] | 95 % CI | \\|steering rate\\| [deg/s] | 95 % CI |",
        "|---|---:|---:|---:|---:|",
    ]
    for label, av, aci, sv, sci in rows(r):
        out.append(f"| {label} | {av:.3f} | {aci[0]:.3f}-{aci[1]:.3f} | {sv:.1f} | {sci[0]:.1f}-{sci[1]:.1f} |")
    try:
        targets = code_block(targets_yaml(r).rstrip(), "yaml")
    except ValueError as exc:  # a target that is only a lower bound is not written
        targets = f"No targets fragment: {markdown(str(exc), table=False)}."
    out += ["", "## Targets", "", targets, ""]
    if r.notes:
        out += ["## Notes", ""] + [f"- {markdown(n, table=False)}" for n in r.notes] + [""]
    return "\n".join(out)
