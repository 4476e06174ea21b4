"""The ``asc tolerance`` result as Markdown."""

from __future__ import annotations

from asc_sizing.output.escape import markdown
from asc_sizing.output.wording.tolerance import (
    SOBOL_NOTE,
    headline,
    pct,
    percentiles_text,
    sobol_rows,
    tornado_rows,
    unit_of,
    worst_case_text,
)


def render(r) -> str:
    out = ["# Tolerance analysis", ""] + [f"- {markdown(x, table=False)}" for x in headline(r)] + [""]
    out += [
        "| Check | P(pass) | 95 % CI | Value P5 / P50 / P95 | Margin P5 / P50 / P95 | Worst case "
        "| Sobol first / total [95 % CI] | Tornado (margin) |",
        "|---|---:|---:|---:|---:|---|---|---|",
    ]
    for c in r.checks:
        unit = unit_of(c)
        out.append(
            f"| {c['axle']}.{c['id']} | {pct(c['pass_probability'])} | {pct(c['ci95'][0])} – {pct(c['ci95'][1])} "
            f"| {percentiles_text(c['percentiles'], unit)} | {percentiles_text(c['margin_percentiles'], unit)} "
            f"| {worst_case_text(c)} | {'<br>'.join(sobol_rows(c)) or '-'} | {'<br>'.join(tornado_rows(c)) or '-'} |"
        )
    out += ["", SOBOL_NOTE, ""]
    return "\n".join(out)
