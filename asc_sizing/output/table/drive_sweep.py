"""An ``asc drive --vary`` sweep for the terminal: one row per value, the passive reference, the
range where the active hysteresis stays below the passive one."""

from __future__ import annotations

from asc_sizing.output.table import plain
from asc_sizing.output.wording.drive_sweep import findings, header, rows, title


def render(s):
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    t = Table(title=title(s), title_justify="left")
    for k, h in enumerate(header(s)):
        t.add_column(Text(h), justify="right" if k else "left")
    for r in rows(s):
        t.add_row(*plain(*r))
    return Group(t, *(Text(line) for line in findings(s)))
