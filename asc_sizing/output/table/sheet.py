"""The requirement sheet for the terminal: a compact Table-2-style table per actuator, numbered
source notes under it, then the checks, each with its equation and substituted numbers."""

from __future__ import annotations

from asc_sizing.output.numbers import fmt
from asc_sizing.output.table.layout import Group, Padding, Table, Text
from asc_sizing.output.wording.hints import hint_lines
from asc_sizing.output.wording.sheet import (
    basis_text,
    check_relation,
    computed_text,
    requirement_text,
    status,
    verdict_line,
)
from asc_sizing.sheet import Sheet

_STYLE = {"PASS": "bold green", "FAIL": "bold red", "WARN": "bold yellow", "info": "cyan"}


def render(sheet: Sheet):
    parts = [Text(f"Requirement sheet — {sheet.config_path}", style="bold")]
    for a in sheet.actuators:
        t = Table(title=f"{a.axle.capitalize()} actuator", title_justify="left", title_style="bold", expand=False)
        for name, justify in (
            ("Item", "left"),
            ("Requirement", "right"),
            ("Computed", "right"),
            ("Unit", "left"),
            ("Condition", "left"),
            ("Ref", "left"),
        ):
            t.add_column(name, justify=justify, no_wrap=name != "Condition")
        notes = Text()
        for k, r in enumerate(a.requirements, start=1):
            req = requirement_text(r) + (" ⚑" if r.override else "")
            t.add_row(r.label, req, computed_text(r), r.unit, r.condition_text, f"[{k}]")
            notes.append(f"[{k}] ", style="bold")
            notes.append(r.source)
            b = basis_text(r)
            if b:
                notes.append(f"; {b}", style="dim")
            if r.override:
                notes.append("\n    ⚑ override ", style="yellow")
                notes.append(f"{fmt(r.value)} {r.unit} (computed {computed_text(r)}): {r.override_reason}")
            if r.provenance:
                notes.append("\n    ↳ ", style="cyan")
                notes.append(r.provenance)
            notes.append("\n")
        checks = Text()
        for c in a.checks:
            s = status(c, sheet.strict)
            checks.append(f"{s:>4} ", style=_STYLE[s])
            checks.append(c.id, style="bold")
            rel = check_relation(c)
            if rel:
                checks.append(f"  {rel}")
            checks.append(f"\n     {c.detail}\n", style="dim")
        parts += [Text(""), t, Padding(notes, (0, 0, 0, 1)), Text("Checks", style="bold"), checks]
    parts += [Text(verdict_line(sheet), style="bold green" if sheet.passed else "bold red")]
    parts += [Text(line, style="yellow") for line in hint_lines(sheet)]
    return Group(*parts)
