"""An ``asc drive --vary`` sweep as JSON: the swept path, one row per value, the passive
reference and the ranges where the active hysteresis stays below the passive one."""

from __future__ import annotations

from asc_sizing.output.json import dumps, tool
from asc_sizing.output.numbers import jsonable


def sweep_dict(s) -> dict:
    return jsonable(
        {
            "tool": tool(),
            "config": {"path": s.config_path},
            "vary": {"path": s.path, "unit": s.unit, "spec_value": s.spec_value},
            "manoeuvre": s.manoeuvre,
            "mode": s.mode,
            "rows": [{"value": x, **r} for x, r in zip(s.values, s.rows)],
            "passive": s.passive,
            "hysteresis_below_passive": [list(r) for r in s.hysteresis_below_passive()],
            "hysteresis_below_passive_method": "linear interpolation between grid points",
            "units": {
                "roll_at_target_deg": "deg",
                "hysteresis_width_deg": "deg",
                "roll_gradient_deg_per_mps2": "deg/(m/s^2)",
                "peak_roll_deg": "deg",
                "mean_power": "W",
                "moment_lag_ms": "ms",
            },
        }
    )


def render(s) -> str:
    return dumps(sweep_dict(s))
