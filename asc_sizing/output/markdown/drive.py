"""The ``asc drive`` summary as Markdown."""

from __future__ import annotations

from asc_sizing.output.escape import markdown
from asc_sizing.output.markdown import cell as cell_md
from asc_sizing.output.wording.drive import AXLE_ROWS, ROAD_COLUMNS, ROWS, cell, model_rows, title


def render(s: dict) -> str:
    lines = [f"## {markdown(title(s), table=False)}", "", "| item | value | unit |", "| --- | ---: | --- |"]
    for key, label, unit in ROWS:
        if s.get(key) is not None:
            lines.append(f"| {label} | {cell(s[key])} | {unit} |")
    lines += ["", "| per axle | front | rear | unit |", "| --- | ---: | ---: | --- |"]
    for key, label, unit in AXLE_ROWS:
        lines.append(f"| {label} | {cell(s['axles']['front'][key])} | {cell(s['axles']['rear'][key])} | {unit} |")
    rows = model_rows(s)
    if rows:
        lines += ["", "| model value | value | unit | source |", "| --- | ---: | --- | --- |"]
        lines += [f"| {a} | {b} | {c} | {cell_md(d)} |" for a, b, c, d in rows]
    if "roads" in s:
        lines += [
            "",
            "| " + " | ".join(header for _, header in ROAD_COLUMNS) + " |",
            "| --- |" + " ---: |" * (len(ROAD_COLUMNS) - 1),
        ]
        for r in s["roads"]:
            lines.append("| " + " | ".join(cell(r[key]) for key, _ in ROAD_COLUMNS) + " |")
    return "\n".join(lines) + "\n"
