"""``asc tolerance`` results: JSON, a table for the terminal, Markdown."""

from __future__ import annotations

import json

from asc_sizing import __version__
from asc_sizing.render.numbers import fmt, jsonable


def tolerance_dict(r) -> dict:
    return jsonable(
        {
            "tool": {"name": "asc-sizing", "version": __version__},
            "config": {"path": r.config_path, "sha256": r.config_sha256},
            "samples": r.samples,
            "seed": r.seed,
            "sampler": "scrambled Sobol (scipy.stats.qmc), inverse-CDF mapped",
            "sobol_base": r.sobol_base,
            "parameters": [
                {
                    "path": p.path,
                    "distribution": p.distribution,
                    "nominal": p.nominal,
                    ("sd" if p.distribution == "normal" else "plus_minus"): p.scale,
                    "unit": p.unit,
                    "bounds": [p.lo, p.hi],
                }
                for p in r.parameters
            ],
            "sheet": {
                "pass_probability": r.sheet_pass_probability,
                "ci95": list(r.sheet_ci95),
                "worst_case_pass": r.worst_case_pass,
            },
            "checks": list(r.checks),
        }
    )


def render_json(r) -> str:
    return json.dumps(tolerance_dict(r), indent=2, ensure_ascii=False) + "\n"


def _pct(x: float) -> str:
    return f"{x * 100:.4g} %"


def _short(path: str) -> str:
    return path.removeprefix("actuators.")


def _tornado_rows(c: dict, top: int = 3) -> list[str]:
    """The largest swings of the margin: ``path: margin at low … at high bound``."""
    swing = sorted(c["tornado"], key=lambda t: -abs(t["margin_high"] - t["margin_low"]))
    return [
        f"{_short(t['path'])} {fmt(t['margin_low'])} … {fmt(t['margin_high'])}"
        for t in swing[:top]
        if t["margin_high"] != t["margin_low"]
    ]


def _sobol_rows(c: dict, top: int = 3) -> list[str]:
    if not c["sobol"]:
        return []
    items = sorted(c["sobol"].items(), key=lambda kv: -kv[1]["total"])[:top]
    return [f"{_short(p)} {s['first']:.2f} / {s['total']:.2f}" for p, s in items if s["total"] > 0.005]


def headline(r) -> list[str]:
    lo, hi = r.sheet_ci95
    wc = {None: "not computed (too many toleranced values)", True: "every check passes", False: "a check fails"}
    return [
        f"{r.samples} samples (seed {r.seed}), Sobol indices from {r.sobol_base} x ({len(r.parameters)} + 2) runs",
        f"P(every required check passes) = {_pct(r.sheet_pass_probability)} (95 % CI {_pct(lo)} – {_pct(hi)})",
        f"worst-case corners: {wc[r.worst_case_pass]}",
    ]


def render_table(r):
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    t = Table(title="Tolerance analysis", title_justify="left", title_style="bold")
    for name, justify in (
        ("Check", "left"),
        ("P(pass)", "right"),
        ("95 % CI", "right"),
        ("P5 / P50 / P95", "right"),
        ("Unit", "left"),
        ("Worst case", "left"),
    ):
        t.add_column(name, justify=justify, no_wrap=True)
    for c in r.checks:
        p = c["percentiles"]
        wc = c.get("worst_case")
        wc_text = "-" if wc is None else ("pass" if wc["passed"] else f"FAIL, margin {fmt(wc['margin'])}")
        t.add_row(
            f"{c['axle']}.{c['id']}",
            _pct(c["pass_probability"]),
            f"{_pct(c['ci95'][0])} – {_pct(c['ci95'][1])}",
            f"{fmt(p['p5'])} / {fmt(p['p50'])} / {fmt(p['p95'])}",
            c["unit"],
            wc_text,
        )
    sens = Table(
        title="Sensitivity of each check's margin: Sobol first / total order; tornado: margin at the low … high bound",
        title_justify="left",
    )
    sens.add_column("Check", no_wrap=True)
    sens.add_column("Sobol first / total")
    sens.add_column("Tornado (margin, check's unit)")
    for c in r.checks:
        sob, tor = _sobol_rows(c), _tornado_rows(c)
        if sob or tor:
            sens.add_row(f"{c['axle']}.{c['id']}", "\n".join(sob) or "-", "\n".join(tor) or "-")
    return Group(*[Text(x) for x in headline(r)], t, sens)


def render_markdown(r) -> str:
    out = ["# Tolerance analysis", ""] + [f"- {x}" for x in headline(r)] + [""]
    out += [
        "| Check | P(pass) | 95 % CI | P5 / P50 / P95 | Unit | Sobol first / total | Tornado (margin) |",
        "|---|---:|---:|---:|---|---|---|",
    ]
    for c in r.checks:
        p = c["percentiles"]
        out.append(
            f"| {c['axle']}.{c['id']} | {_pct(c['pass_probability'])} | {_pct(c['ci95'][0])} – {_pct(c['ci95'][1])} "
            f"| {fmt(p['p5'])} / {fmt(p['p50'])} / {fmt(p['p95'])} | {c['unit']} "
            f"| {'<br>'.join(_sobol_rows(c)) or '-'} | {'<br>'.join(_tornado_rows(c)) or '-'} |"
        )
    out.append("")
    return "\n".join(out)
