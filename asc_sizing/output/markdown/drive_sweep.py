"""An ``asc drive --vary`` sweep as Markdown."""

from __future__ import annotations

from asc_sizing.output.markdown import cell
from asc_sizing.output.wording.drive_sweep import findings, header, rows, title


def render(s) -> str:
    h = header(s)
    lines = [f"## {cell(title(s))}", "", "| " + " | ".join(cell(x) for x in h) + " |"]
    lines.append("| --- " + "| ---: " * (len(h) - 1) + "|")
    lines += ["| " + " | ".join(cell(x) for x in r) + " |" for r in rows(s)]
    lines += [""] + [f"- {cell(line)}" for line in findings(s)]
    return "\n".join(lines) + "\n"
