"""The ``asc tolerance`` result for the terminal."""

from __future__ import annotations

from asc_sizing.output.table import plain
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


def render(r):
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    t = Table(title="Tolerance analysis", title_justify="left", title_style="bold")
    for name, justify in (
        ("Check", "left"),
        ("P(pass)", "right"),
        ("95 % CI", "right"),
        ("Value P5 / P50 / P95", "right"),
        ("Margin P5 / P50 / P95", "right"),
        ("Worst case", "left"),
    ):
        t.add_column(name, justify=justify, no_wrap=True)
    for c in r.checks:
        unit = unit_of(c)
        t.add_row(
            *plain(
                f"{c['axle']}.{c['id']}",
                pct(c["pass_probability"]),
                f"{pct(c['ci95'][0])} – {pct(c['ci95'][1])}",
                percentiles_text(c["percentiles"], unit),
                percentiles_text(c["margin_percentiles"], unit),
                worst_case_text(c),
            )
        )
    sens = Table(
        title="Sensitivity of each check's margin: Sobol first / total order [95 % CI]; tornado: margin at the "
        "low … high bound, in the check's unit",
        title_justify="left",
    )
    sens.add_column("Check", no_wrap=True)
    sens.add_column("Sobol first / total [95 % CI]")
    sens.add_column("Tornado (margin)")
    for c in r.checks:
        sob, tor = sobol_rows(c), tornado_rows(c)
        if sob or tor:
            sens.add_row(*plain(f"{c['axle']}.{c['id']}", "\n".join(sob) or "-", "\n".join(tor) or "-"))
    return Group(*[Text(x) for x in headline(r)], t, sens, Text(SOBOL_NOTE, style="dim"))
