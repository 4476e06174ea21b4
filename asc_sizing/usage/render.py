"""Renderers of a :class:`~asc_sizing.usage.stats.UsageResult`: JSON, rich table, Markdown, and
the ``targets:`` fragment a spec takes in (``asc size SPEC --targets FILE``)."""

from __future__ import annotations

import json
import math

from asc_sizing.constants import G0
from asc_sizing.render.numbers import rounded
from asc_sizing.usage.params import quantile_key
from asc_sizing.usage.stats import Distribution, UsageResult


def _num(x: float, digits: int = 10):
    """A float rounded to ``digits`` significant digits (None for NaN) so JSON stays stable."""
    return None if x is None or not math.isfinite(x) else rounded(x, digits)


def _pair(p):
    return [_num(p[0]), _num(p[1])]


def _dist_json(d: Distribution) -> dict:
    return {
        "unit": d.unit,
        "mean": _num(d.mean),
        "mean_ci95": _pair(d.mean_ci95),
        "sd": _num(d.sd),
        "sd_ci95": _pair(d.sd_ci95),
        "rms": _num(d.rms),
        "max": _num(d.max),
        "quantiles": {k: _num(v) for k, v in d.quantiles.items()},
        "ci95": {k: _pair(v) for k, v in d.ci95.items()},
        "histogram": {
            "edges": [_num(e) for e in d.edges],
            "distance_share": [_num(s, 9) for s in d.distance_share],
            "overflow_share": _num(d.overflow_share, 9),
        },
    }


def targets_data(r: UsageResult) -> dict:
    """The ``targets:`` fragment as data (quantities as strings in the spec's syntax)."""
    p = r.params
    t: dict = {
        "normal_use_lateral_acceleration": f"{r.normal_use_lateral_acceleration:.5g} m/s^2",
        "design_steering_rate": f"{r.design_steering_rate:.5g} deg/s",
    }
    j = r.jerk_relation
    if math.isfinite(j.at_design_steering_rate) and j.at_design_steering_rate > 0:
        t["jerk_relation"] = {
            "steering_rate": f"{r.design_steering_rate:.5g} deg/s",
            "jerk": f"{j.at_design_steering_rate:.5g} m/s^3",
        }
    prov = {
        "data_set": list(r.dataset),
        "trips": r.trips,
        "distance_km": _num(r.distance_used / 1000.0, 6),
        "hours": _num(r.duration_used / 3600.0, 6),
        "normal_use_quantile": p.normal_use_quantile,
        "design_quantile": p.design_quantile,
        "min_speed_kmh": _num(p.min_speed * 3.6, 6),
        "tool": r.tool,
        "date": r.date,
    }
    return {"targets": t, "provenance": prov}


def targets_yaml(r: UsageResult) -> str:
    """The fragment as commented YAML text."""
    d = targets_data(r)
    t, pv = d["targets"], d["provenance"]
    lo, hi = r.normal_use_ci95
    dlo, dhi = r.design_ci95
    j = r.jerk_relation
    lines = [
        "# Targets derived from fleet drive logs by `asc usage` (docs/usage.md).",
        "# Take them into a spec with: asc size SPEC.yaml --targets THIS_FILE",
        "targets:",
        f"  normal_use_lateral_acceleration: {t['normal_use_lateral_acceleration']}"
        f"   # p{r.params.normal_use_quantile:g} of |a_y| (Fig. 5); 95 % CI {lo:.4g}-{hi:.4g} m/s^2",
        f"  design_steering_rate: {t['design_steering_rate']}"
        f"   # p{r.params.design_quantile:g} of |steering rate| (Fig. 9); 95 % CI {dlo:.4g}-{dhi:.4g} deg/s",
    ]
    if "jerk_relation" in t:
        jl, jh = j.at_design_ci95
        lines += [
            "  jerk_relation:   # Fig. 10: fitted line at the design steering rate",
            f"    steering_rate: {t['jerk_relation']['steering_rate']}",
            f"    jerk: {t['jerk_relation']['jerk']}"
            f"   # = {j.at_design_steering_rate / G0:.4g} g0/s; 95 % CI {jl:.4g}-{jh:.4g} m/s^3",
        ]
    else:
        lines.append("  # jerk_relation: not derived (too few steering events in the logs)")
    lines.append("provenance:")
    lines.append(f"  data_set: {json.dumps(pv['data_set'])}")
    for k in ("trips", "distance_km", "hours", "normal_use_quantile", "design_quantile", "min_speed_kmh"):
        lines.append(f"  {k}: {pv[k]}")
    lines.append(f"  tool: {json.dumps(pv['tool'])}")
    lines.append(f"  date: {json.dumps(pv['date'])}")
    return "\n".join(lines) + "\n"


def to_dict(r: UsageResult) -> dict:
    j = r.jerk_relation
    return {
        "tool": r.tool,
        "date": r.date,
        "dataset": list(r.dataset),
        "trips": r.trips,
        "trips_skipped": r.trips_skipped,
        "samples": r.samples,
        "samples_used": r.samples_used,
        "distance": _num(r.distance),
        "duration": _num(r.duration),
        "distance_used": _num(r.distance_used),
        "duration_used": _num(r.duration_used),
        "gaps": r.gaps,
        "units": {"distance": "m", "duration": "s"},
        "lateral_acceleration": _dist_json(r.lateral_acceleration),
        "steering_rate": _dist_json(r.steering_rate),
        "jerk_relation": {
            "unit": "m/s^3",
            "steering_rate_unit": "deg/s",
            "slope_unit": "m/s^3 per deg/s",
            "events": j.events,
            "slope": _num(j.slope),
            "slope_se": _num(j.slope_se),
            "slope_ci95": _pair(j.slope_ci95),
            "intercept": _num(j.intercept),
            "intercept_se": _num(j.intercept_se),
            "intercept_ci95": _pair(j.intercept_ci95),
            "residual_sd": _num(j.residual_sd),
            "design_steering_rate": _num(j.design_steering_rate),
            "at_design_steering_rate": _num(j.at_design_steering_rate),
            "at_design_ci95": _pair(j.at_design_ci95),
            "at_design_se": _num(j.at_design_se),
            "at_design_g0_per_s": _num(j.at_design_steering_rate / G0),
        },
        "targets": targets_data(r),
        "method": r.params.describe(),
        "notes": list(r.notes),
    }


def render_json(r: UsageResult) -> str:
    return json.dumps(to_dict(r), indent=2, sort_keys=False, allow_nan=False) + "\n"


def _rows(r: UsageResult):
    """(label, lateral, steering) rows of the summary table."""
    a, s = r.lateral_acceleration, r.steering_rate
    rows = [("mean", a.mean, a.mean_ci95, s.mean, s.mean_ci95), ("sd", a.sd, a.sd_ci95, s.sd, s.sd_ci95)]
    for k in a.quantiles:
        rows.append((k, a.quantiles[k], a.ci95[k], s.quantiles[k], s.ci95[k]))
    return rows


def _overview(r: UsageResult) -> list[str]:
    j = r.jerk_relation
    lo, hi = j.at_design_ci95
    return [
        f"data: {', '.join(r.dataset)}; {r.trips} trips ({r.trips_skipped} skipped), {r.samples} samples, "
        f"{r.distance_used / 1000:.1f} km and {r.duration_used / 3600:.2f} h above "
        f"{r.params.min_speed * 3.6:g} km/h",
        f"jerk relation (Fig. 10, {j.events} steering events): jerk = {j.intercept:.3g} m/s^3 + "
        f"{j.slope:.4g} m/s^3 per deg/s x steering rate",
        f"  at the design steering rate {j.design_steering_rate:.4g} deg/s: {j.at_design_steering_rate:.4g} m/s^3 "
        f"({j.at_design_steering_rate / G0:.3g} g0/s), 95 % CI {lo:.4g}-{hi:.4g}",
    ]


def render_table(r: UsageResult):
    from rich.console import Group
    from rich.markup import escape
    from rich.table import Table
    from rich.text import Text

    tab = Table(title="Real-world use (distance-weighted; 95 % intervals from a bootstrap over trips)")
    tab.add_column("statistic")
    tab.add_column(escape("|a_y| [m/s^2] (Fig. 5)"), justify="right")
    tab.add_column("95 % CI", justify="right")
    tab.add_column(escape("|steering rate| [deg/s] (Fig. 9)"), justify="right")
    tab.add_column("95 % CI", justify="right")
    for label, av, aci, sv, sci in _rows(r):
        tab.add_row(label, f"{av:.3f}", f"{aci[0]:.3f}-{aci[1]:.3f}", f"{sv:.1f}", f"{sci[0]:.1f}-{sci[1]:.1f}")
    parts = [Text(line) for line in _overview(r)]
    parts += [tab, Text("targets fragment:"), Text(targets_yaml(r).rstrip())]
    parts += [Text(f"note: {n}") for n in r.notes[:20]]
    if len(r.notes) > 20:
        parts.append(Text(f"... {len(r.notes) - 20} more notes (see --format json)"))
    return Group(*parts)


def render_markdown(r: UsageResult) -> str:
    out = ["# Real-world use from fleet logs", ""]
    out += [f"- {line.strip()}" for line in _overview(r)]
    out += [
        "",
        "| statistic | \\|a_y\\| [m/s^2] | 95 % CI | \\|steering rate\\| [deg/s] | 95 % CI |",
        "|---|---:|---:|---:|---:|",
    ]
    for label, av, aci, sv, sci in _rows(r):
        out.append(f"| {label} | {av:.3f} | {aci[0]:.3f}-{aci[1]:.3f} | {sv:.1f} | {sci[0]:.1f}-{sci[1]:.1f} |")
    out += ["", "## Targets", "", "```yaml", targets_yaml(r).rstrip(), "```", ""]
    if r.notes:
        out += ["## Notes", ""] + [f"- {n}" for n in r.notes] + [""]
    return "\n".join(out)


__all__ = ["render_json", "render_markdown", "render_table", "targets_yaml", "targets_data", "quantile_key"]
