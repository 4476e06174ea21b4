"""A fleet-statistics result (``asc usage``) as JSON: the distributions, the jerk relation, the
targets they imply and the method."""

from __future__ import annotations

import math

from asc_sizing.constants import G0
from asc_sizing.output.json import dumps
from asc_sizing.output.numbers import rounded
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
    return {"targets": t, "provenance": provenance_data(r)}


def provenance_data(r: UsageResult) -> dict:
    """Where the targets come from: the logs, their extent and sample rate, each target's quantile
    with its bootstrap interval, the derivative filters, and whether the logs are synthetic."""
    p = r.params
    j = r.jerk_relation
    prov: dict = {
        "data_set": list(r.dataset),
        "logs": r.logs,
        "vehicles": r.vehicles,
        "trips": r.trips,
        "trips_skipped": r.trips_skipped,
        "distance_km": _num(r.distance_used / 1000.0, 6),
        "hours": _num(r.duration_used / 3600.0, 6),
        "min_speed_kmh": _num(p.min_speed * 3.6, 6),
    }
    if r.sample_rate is not None:
        prov["sample_rate_hz"] = dict(zip(("median", "min", "max"), (_num(x, 6) for x in r.sample_rate)))
    prov["design_steering_rate"] = {
        "quantile": p.design_quantile,
        "value": _num(r.design_steering_rate, 6),
        "ci95": [_num(x, 5) for x in r.design_ci95],
        "unit": "deg/s",
    }
    prov["normal_use_lateral_acceleration"] = {
        "quantile": p.normal_use_quantile,
        "value": _num(r.normal_use_lateral_acceleration, 6),
        "ci95": [_num(x, 5) for x in r.normal_use_ci95],
        "unit": "m/s^2",
    }
    prov["jerk_relation"] = {
        "events": j.events,
        "slope": _num(j.slope, 6),
        "intercept": _num(j.intercept, 6),
        "unit": "m/s^3 per deg/s",
        "at_design_ci95": [_num(x, 5) for x in j.at_design_ci95],
    }
    prov["bootstrap"] = {"resamples": p.bootstrap, "seed": p.seed, "unit": "trip"}
    steer, jerk = r.steering_filter(), r.jerk_filter()
    if steer is not None:
        prov["derivative"] = {"method": "savitzky-golay", "steering": steer.describe(), "jerk": jerk.describe()}
    prov["synthetic"] = r.synthetic
    if r.synthetic == "mixed":
        prov["synthetic_share"] = _num(r.synthetic_share, 6)
    if r.generator is not None:
        prov["generator"] = r.generator
    prov["tool"] = r.tool
    prov["date"] = r.date
    return prov


def _method(r: UsageResult) -> dict:
    """The settings, and the derivative filters as used at the median sample rate."""
    out = r.params.describe()
    steer, jerk = r.steering_filter(), r.jerk_filter()
    if steer is not None:
        out["derivative"] = {"method": "savitzky-golay", "steering": steer.describe(), "jerk": jerk.describe()}
    return out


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
        "method": _method(r),
        "notes": list(r.notes),
    }


def render(r: UsageResult) -> str:
    return dumps(to_dict(r), ensure_ascii=True)
