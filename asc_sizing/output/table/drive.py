"""The ``asc drive`` summary for the terminal: the run's figures, per axle and per road class."""

from __future__ import annotations

from asc_sizing.output.table import plain
from asc_sizing.output.wording.drive import AXLE_ROWS, ROAD_COLUMNS, ROWS, cell, model_rows, title


def render(s: dict):
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    main = Table(title=title(s), title_justify="left")
    main.add_column("item")
    main.add_column("value", justify="right")
    main.add_column("unit")
    for key, label, unit in ROWS:
        if s.get(key) is not None:
            main.add_row(*plain(label, cell(s[key]), unit))
    ax = Table(title="per axle", title_justify="left")
    ax.add_column("item")
    ax.add_column("front", justify="right")
    ax.add_column("rear", justify="right")
    ax.add_column("unit")
    for key, label, unit in AXLE_ROWS:
        ax.add_row(*plain(label, cell(s["axles"]["front"][key]), cell(s["axles"]["rear"][key]), unit))
    parts = [main, ax]
    rows = model_rows(s)
    if rows:
        md = Table(title="model values the paper does not give", title_justify="left")
        for c in ("item", "value", "unit", "source"):
            md.add_column(c, justify="right" if c == "value" else "left")
        for r in rows:
            md.add_row(*plain(*r))
        parts.append(md)
    if "roads" in s:
        rd = Table(title="per road class (Fig. 24)", title_justify="left")
        for key, header in ROAD_COLUMNS:
            rd.add_column(Text(header), justify="left" if key == "name" else "right")  # Text: "[m]" is no markup
        for r in s["roads"]:
            rd.add_row(*plain(*(cell(r[key]) for key, _ in ROAD_COLUMNS)))
        parts.append(rd)
    return Group(*parts)
