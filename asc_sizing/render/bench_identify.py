"""Model-vs-bench section of ``asc check``: identified parameters and per-record comparison."""

from __future__ import annotations

from asc_sizing.render.bench_check import plain
from asc_sizing.render.numbers import fmt


def _value_text(v) -> str:
    s = fmt(v.value)
    if v.se is not None:
        s += f" ± {fmt(v.se, 2)}"
    return s if v.unit == "-" else f"{s} {v.unit}"


def _spec_text(v) -> str:
    if v.spec is None:
        return "-"
    return fmt(v.spec) if v.unit == "-" else f"{fmt(v.spec)} {v.unit}"


def _cmp_cells(c) -> tuple[str, str, str, str]:
    unit = f" {c.unit}"
    meas = "-" if c.measured is None else fmt(c.measured) + unit
    spec = "-" if c.model_spec is None else fmt(c.model_spec) + unit
    fit = "-" if c.model_fit is None else fmt(c.model_fit) + unit
    rms = "-"
    if c.rms_spec is not None:
        rms = f"{fmt(c.rms_spec, 3)} / " + ("-" if c.rms_fit is None else fmt(c.rms_fit, 3)) + " N*m"
    return meas, spec, fit, rms


def identification_dict(reports) -> list[dict]:
    return [
        {
            "actuator": r.actuator,
            "parameters": [
                {
                    "name": v.name,
                    "value": v.value,
                    "se": v.se,
                    "unit": v.unit,
                    "spec": v.spec,
                    "method": v.method,
                    "source": v.source,
                }
                for v in r.values
            ],
            "comparisons": [
                {
                    "source": c.source,
                    "figure": c.figure,
                    "unit": c.unit,
                    "measured": c.measured,
                    "model_spec": c.model_spec,
                    "model_fit": c.model_fit,
                    "rms_torque_spec": c.rms_spec,
                    "rms_torque_fit": c.rms_fit,
                    "detail": c.detail,
                }
                for c in r.comparisons
            ],
            "notes": list(r.notes),
        }
        for r in reports
    ]


def _md(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", "<br>")


def identification_markdown(reports) -> list[str]:
    out = []
    for r in reports:
        out += [f"### Model against bench ({r.actuator})", ""]
        if r.values:
            out += ["| Parameter | Identified | Spec | Method | From |", "|---|---:|---:|---|---|"]
            for v in r.values:
                out.append(f"| {v.name} | {_value_text(v)} | {_spec_text(v)} | {_md(v.method)} | `{_md(v.source)}` |")
            out.append("")
        if r.comparisons:
            out += [
                "| Record | Figure | Measured | Model (spec) | Model (identified) | RMS torque error (spec / ident.) |",
                "|---|---|---:|---:|---:|---:|",
            ]
            for c in r.comparisons:
                meas, spec, fit, rms = _cmp_cells(c)
                out.append(f"| `{_md(c.source)}` | {c.figure} | {meas} | {spec} | {fit} | {rms} |")
            out.append("")
        out += [f"- {_md(n)}" for n in r.notes]
        if r.notes:
            out.append("")
    return out


def identification_table(reports) -> list:
    from rich.table import Table
    from rich.text import Text

    parts = []
    for r in reports:
        if r.values:
            t = Table(title=f"Identified from the bench ({r.actuator})", title_justify="left", title_style="bold")
            for name, justify in (
                ("Parameter", "left"),
                ("Identified", "right"),
                ("Spec", "right"),
                ("Method", "left"),
            ):
                t.add_column(name, justify=justify, no_wrap=name != "Method")
            for v in r.values:
                t.add_row(*plain(v.name, _value_text(v), _spec_text(v), f"{v.method} [{v.source}]"))
            parts.append(t)
        if r.comparisons:
            t = Table(title=f"Model against records ({r.actuator})", title_justify="left", title_style="bold")
            for name in ("Record", "Figure", "Measured", "Model spec", "Model ident.", "RMS torque spec/ident."):
                t.add_column(name, justify="left" if name in ("Record", "Figure") else "right")
            for c in r.comparisons:
                t.add_row(*plain(c.source, c.figure, *_cmp_cells(c)))
            parts.append(t)
        for n in r.notes:
            parts.append(Text(f"  note: {n}", style="dim"))
    return parts
