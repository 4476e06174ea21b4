"""Renderers of the ``asc drive`` summary: rich table and Markdown (JSON is the summary itself)."""

from __future__ import annotations

import json

ROWS = (
    ("roll_at_target_deg", "roll at target a_y", "deg"),
    ("target_roll_deg", "target roll", "deg"),
    ("roll_gradient_deg_per_mps2", "roll gradient (below blend start)", "deg/(m/s^2)"),
    ("hysteresis_width_deg", "hysteresis width", "deg"),
    ("peak_lateral_acceleration", "peak lateral acceleration", "m/s^2"),
    ("peak_roll_deg", "peak roll", "deg"),
    ("mean_power", "mean electrical power", "W"),
    ("energy", "net electrical energy", "J"),
    ("regenerated_energy", "regenerated energy", "J"),
    ("peak_current", "peak current", "A"),
    ("rms_current", "rms current (both axles)", "A"),
    ("holding_share", "holding share (both axles)", "-"),
    ("distance", "distance", "m"),
    ("energy_per_distance", "energy per distance", "Wh/km"),
    ("hydraulic_baseline_power", "hydraulic baseline", "W"),
    ("hydraulic_ratio", "hydraulic / electric power", "-"),
)
AXLE_ROWS = (
    ("mean_power", "W"),
    ("energy", "J"),
    ("regenerated_energy", "J"),
    ("peak_current", "A"),
    ("rms_current", "A"),
    ("holding_share", "-"),
    ("peak_torque", "N*m"),
)


def _fmt(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def _title(s: dict) -> str:
    return f"asc drive: {s['manoeuvre']} ({s['mode']}, {s['duration']:.4g} s)"


def to_json(s: dict) -> str:
    return json.dumps(s, indent=2) + "\n"


def to_table(s: dict):
    from rich.console import Group
    from rich.table import Table

    main = Table(title=_title(s), title_justify="left")
    main.add_column("item")
    main.add_column("value", justify="right")
    main.add_column("unit")
    for key, label, unit in ROWS:
        if s.get(key) is not None:
            main.add_row(label, _fmt(s[key]), unit)
    ax = Table(title="per axle", title_justify="left")
    ax.add_column("item")
    ax.add_column("front", justify="right")
    ax.add_column("rear", justify="right")
    ax.add_column("unit")
    for key, unit in AXLE_ROWS:
        ax.add_row(key, _fmt(s["axles"]["front"][key]), _fmt(s["axles"]["rear"][key]), unit)
    parts = [main, ax]
    if "roads" in s:
        rd = Table(title="per road class (Fig. 24)", title_justify="left")
        for c in ("road", "distance [m]", "duration [s]", "mean power [W]", "peak a_y [m/s^2]"):
            rd.add_column(c, justify="left" if c == "road" else "right")
        for r in s["roads"]:
            rd.add_row(
                r["name"],
                _fmt(r["distance"]),
                _fmt(r["duration"]),
                _fmt(r["mean_power"]),
                _fmt(r["peak_lateral_acceleration"]),
            )
        parts.append(rd)
    return Group(*parts)


def to_markdown(s: dict) -> str:
    lines = [f"## {_title(s)}", "", "| item | value | unit |", "| --- | ---: | --- |"]
    for key, label, unit in ROWS:
        if s.get(key) is not None:
            lines.append(f"| {label} | {_fmt(s[key])} | {unit} |")
    lines += ["", "| per axle | front | rear | unit |", "| --- | ---: | ---: | --- |"]
    for key, unit in AXLE_ROWS:
        lines.append(f"| {key} | {_fmt(s['axles']['front'][key])} | {_fmt(s['axles']['rear'][key])} | {unit} |")
    if "roads" in s:
        lines += [
            "",
            "| road | distance [m] | duration [s] | mean power [W] | peak a_y [m/s^2] |",
            "| --- | ---: | ---: | ---: | ---: |",
        ]
        for r in s["roads"]:
            lines.append(
                f"| {r['name']} | {_fmt(r['distance'])} | {_fmt(r['duration'])} | {_fmt(r['mean_power'])} | "
                f"{_fmt(r['peak_lateral_acceleration'])} |"
            )
    return "\n".join(lines) + "\n"
