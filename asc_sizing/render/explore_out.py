"""``asc explore`` results: JSON rows, a boundary table for the terminal, Markdown."""

from __future__ import annotations

import json

from asc_sizing import __version__
from asc_sizing.render.numbers import fmt, jsonable


def explore_dict(r) -> dict:
    spec = r.spec_batch
    return jsonable(
        {
            "tool": {"name": "asc-sizing", "version": __version__},
            "config": {"path": r.config_path, "sha256": r.config_sha256},
            "vary": [
                {"path": a.path, "unit": a.ref.unit, "lo": a.lo, "hi": a.hi, "current": a.current} for a in r.axes
            ],
            "sample": r.sample,
            "seed": r.seed if r.sample == "sobol" else None,
            "points": int(r.points.shape[0]),
            "feasible_fraction": float(r.feasible.mean()),
            "spec_point": {
                "values": [a.current for a in r.axes],
                "passed": bool(spec.passed[0]),
                "failed": [f"{c.axle}.{c.id}" for c in spec.checks if not bool(c.passed[0])],
            },
            "boundary": r.boundary(),
            "rows": [
                {"values": [float(v) for v in r.points[j]], "passed": bool(r.feasible[j]), "failed": r.failed(j)}
                for j in range(r.points.shape[0])
            ],
        }
    )


def render_json(r) -> str:
    return json.dumps(explore_dict(r), indent=2, ensure_ascii=False) + "\n"


def _unit(a) -> str:
    return "" if a.ref.unit == "-" else f" [{a.ref.unit}]"


def _runs_text(runs) -> str:
    return ", ".join(f"{fmt(lo)}–{fmt(hi)}" if lo != hi else fmt(lo) for lo, hi in runs) or "none"


def summary_lines(r) -> list[str]:
    spec = r.spec_batch
    where = "inside" if bool(spec.passed[0]) else "outside"
    values = ", ".join(f"{a.path} = {fmt(a.current)}" for a in r.axes)
    return [
        f"{int(r.feasible.sum())} of {r.points.shape[0]} points pass every required check "
        f"({r.feasible.mean() * 100:.1f} %)",
        f"the spec's point ({values}) is {where} the feasible region",
    ]


def render_table(r):
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    parts = [Text("Design space — " + " × ".join(a.path for a in r.axes), style="bold")]
    if r.grid is not None:
        if len(r.axes) == 1:
            a = r.axes[0]
            parts.append(Text(f"passing {a.path}{_unit(a)}: {_runs_text(r.boundary()[0]['runs'])}"))
        else:
            a0, a1 = r.axes
            t = Table(title="Feasible region (grid values)", title_justify="left")
            t.add_column(f"{a0.path}{_unit(a0)}", justify="right")
            t.add_column(f"passing {a1.path}{_unit(a1)}", justify="left")
            for row in r.boundary():
                t.add_row(fmt(row["at"]), _runs_text(row["runs"]))
            parts.append(t)
    parts += [Text(line) for line in summary_lines(r)]
    return Group(*parts)


def render_markdown(r) -> str:
    out = ["# Design space — " + " × ".join(f"`{a.path}`" for a in r.axes), ""]
    if r.grid is not None and len(r.axes) == 2:
        a0, a1 = r.axes
        out += [f"| {a0.path}{_unit(a0)} | passing {a1.path}{_unit(a1)} |", "|---:|---|"]
        out += [f"| {fmt(row['at'])} | {_runs_text(row['runs'])} |" for row in r.boundary()]
        out.append("")
    elif r.grid is not None:
        a = r.axes[0]
        out += [f"passing {a.path}{_unit(a)}: {_runs_text(r.boundary()[0]['runs'])}", ""]
    out += [f"- {line}" for line in summary_lines(r)] + [""]
    return "\n".join(out)
