"""The ``asc explore`` result for the terminal."""

from __future__ import annotations

from asc_sizing.output.numbers import fmt
from asc_sizing.output.wording.explore import axis_unit, runs_text, summary_lines


def render(r):
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    parts = [Text("Design space — " + " × ".join(a.path for a in r.axes), style="bold")]
    if r.grid is not None:
        if len(r.axes) == 1:
            a = r.axes[0]
            parts.append(Text(f"passing {a.path}{axis_unit(a)}: {runs_text(r.boundary()[0]['runs'])}"))
        else:
            a0, a1 = r.axes
            t = Table(title="Feasible region (grid values)", title_justify="left")
            t.add_column(Text(f"{a0.path}{axis_unit(a0)}"), justify="right")  # a unit in [], not markup
            t.add_column(Text(f"passing {a1.path}{axis_unit(a1)}"), justify="left")
            for row in r.boundary():
                t.add_row(fmt(row["at"]), runs_text(row["runs"]))
            parts.append(t)
    parts += [Text(line) for line in summary_lines(r)]
    return Group(*parts)
