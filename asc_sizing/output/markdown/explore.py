"""The ``asc explore`` result as Markdown."""

from __future__ import annotations

from asc_sizing.output.markdown import code
from asc_sizing.output.numbers import fmt
from asc_sizing.output.wording.explore import axis_unit, runs_text, summary_lines


def render(r) -> str:
    out = ["# Design space — " + " × ".join(code(a.path) for a in r.axes), ""]
    if r.grid is not None and len(r.axes) == 2:
        a0, a1 = r.axes
        out += [f"| {a0.path}{axis_unit(a0)} | passing {a1.path}{axis_unit(a1)} |", "|---:|---|"]
        out += [f"| {fmt(row['at'])} | {runs_text(row['runs'])} |" for row in r.boundary()]
        out.append("")
    elif r.grid is not None:
        a = r.axes[0]
        out += [f"passing {a.path}{axis_unit(a)}: {runs_text(r.boundary()[0]['runs'])}", ""]
    out += [f"- {line}" for line in summary_lines(r)] + [""]
    return "\n".join(out)
