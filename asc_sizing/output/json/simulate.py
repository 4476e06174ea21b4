"""The summary of a bench scenario (``asc simulate``) as JSON: one JSON-ready dict per scenario
(step, sine, hold) and the document that carries it.

Output is deterministic: keys in a fixed order, floats rounded to 10 significant digits,
non-finite values written as ``null``.
"""

from __future__ import annotations

import hashlib
import math

import numpy as np

from asc_sizing.model.scenarios import HoldResult, SineResult, StepResult, SweepResult
from asc_sizing.output.json import dumps, tool
from asc_sizing.output.numbers import rounded

UNITS = {
    "voltage": "V",
    "frequency": "Hz",
    "torque_rate_max": "N*m/s",
    "torque_final": "N*m",
    "torque_static_limit": "N*m",
    "current_final": "A",
    "settle_time": "s",
    "phase_45deg_frequency": "Hz",
    "gain": "-",
    "phase_lag": "deg",
    "holding_current": "A",
    "holding_current_ratio": "-",
    "energy": "J",
    "torque": "N*m",
}


def num(x) -> float | None:
    """A float rounded to 10 significant digits; None for NaN and infinities."""
    x = float(x)
    return rounded(x) + 0.0 if math.isfinite(x) else None  # + 0.0: no "-0"


def _per_case(values, n: int):
    """Scalar when there is one case, else a list (one value per case, in order)."""
    vals = [num(v) if not isinstance(v, (bool, np.bool_)) else bool(v) for v in np.ravel(values)[:n]]
    return vals[0] if n == 1 else vals


def _energy_dict(e, index) -> dict:
    return {
        "electrical": num(e.electrical[index]),
        "regenerated": num(e.regenerated[index]),
        "copper": num(e.copper[index]),
        "gear": num(e.gear[index]),
        "viscous": num(e.viscous[index]),
        "d_spring": num(e.d_spring[index]),
        "d_kinetic": num(e.d_kinetic[index]),
        "d_magnetic": num(e.d_magnetic[index]),
    }


# ---------------------------------------------------------------------------- summaries
def step_summary(res: StepResult, config: str, axle: str) -> dict:
    V = np.ravel(res.voltage)
    n = V.size
    cases = []
    for j in range(n):
        case = {
            "voltage": num(V[j]),
            "torque_rate_max": num(np.ravel(res.torque_rate_max)[j]),
            "torque_final": num(np.ravel(res.torque_final)[j]),
            "current_final": num(np.ravel(res.current_final)[j]),
            "at_current_limit": bool(np.ravel(res.at_current_limit)[j]),
            "settled": bool(np.ravel(res.settled)[j]),
            "settle_time": num(np.ravel(res.settle_time)[j]),
        }
        if res.energy is not None:
            case["energy"] = _energy_dict(res.energy, j if np.ndim(res.energy.electrical) else ())
        cases.append(case)
    return {
        "scenario": "step",
        "config": config,
        "axle": axle,
        "dt": num(res.dt),
        "duration": num(res.duration),
        "torque_rate_max": _per_case(res.torque_rate_max, n),
        "torque_final": _per_case(res.torque_final, n),
        "torque_static_limit": num(np.ravel(res.torque_static_limit)[0]),
        "cases": cases,
        "units": {k: UNITS[k] for k in ("voltage", "torque_rate_max", "torque_final", "current_final", "energy")},
    }


def sine_summary(sweep: SweepResult, cases: SineResult | None, config: str, axle: str) -> dict:
    out = {
        "scenario": "sine",
        "config": config,
        "axle": axle,
        "amplitude": num(sweep.amplitude),
        "controller_bandwidth": num(sweep.bandwidth),
        "steps_per_period": int(sweep.steps_per_period),
        "cycles": int(sweep.cycles),
        "phase_45deg_frequency": num(np.ravel(sweep.phase_45deg_frequency)[0]),
        "sweep": [
            {"frequency": num(f), "gain": num(g), "phase_lag": num(p)}
            for f, g, p in zip(np.ravel(sweep.frequency), np.ravel(sweep.gain), np.ravel(sweep.phase_lag))
        ],
    }
    if cases is not None:
        f = np.ravel(cases.frequency)
        out["cases"] = [
            {
                "frequency": num(f[j]),
                "gain": num(np.ravel(cases.gain)[j]),
                "phase_lag": num(np.ravel(cases.phase_lag)[j]),
                "torque_amplitude": num(np.ravel(cases.torque_amplitude)[j]),
                "torque_offset": num(np.ravel(cases.torque_offset)[j]),
                "current_peak": num(np.ravel(cases.current_peak)[j]),
                "dt": num(np.ravel(cases.dt)[j]),
            }
            for j in range(f.size)
        ]
    out["units"] = {k: UNITS[k] for k in ("frequency", "gain", "phase_lag", "phase_45deg_frequency")}
    return out


def hold_summary(res: HoldResult, config: str, axle: str) -> dict:
    I = np.ravel(res.holding_current)
    out = {
        "scenario": "hold",
        "config": config,
        "axle": axle,
        "torque": num(res.torque),
        "dt": num(res.dt),
        "times": {
            "move": num(res.times[0]),
            "hold": num(res.times[1]),
            "return": num(res.times[2]),
            "rest": num(res.times[3]),
        },
        "controller_bandwidth": num(res.bandwidth),
        "holding_current": {"without_reduction": num(I[0]), "with_reduction": num(I[1])},
        "holding_current_ratio": num(res.holding_current_ratio),
        "slip_current_ratio": num(res.slip_current_ratio),
        "threshold_ratio": num(res.threshold_ratio),
        "eq18_ratio": num(res.eq18_ratio),
    }
    if res.energy is not None:

        def pair(values) -> dict:
            return {"without_reduction": num(values[0]), "with_reduction": num(values[1])}

        out["energy"] = pair(res.energy.electrical)
        out["hold_energy"] = pair(res.hold_energy.electrical)
        out["copper_loss"] = pair(res.energy.copper)
        out["regenerated_energy"] = pair(res.energy.regenerated)
        out["energy_terms"] = {
            "without_reduction": _energy_dict(res.energy, 0),
            "with_reduction": _energy_dict(res.energy, 1),
        }
    out["units"] = {"torque": "N*m", "holding_current": "A", "holding_current_ratio": "-", "energy": "J"}
    return out


def document(summary: dict, raw: bytes) -> dict:
    """A scenario summary with the ``tool`` and ``config`` blocks every JSON output carries
    (``raw``: the spec's bytes, for its sha256)."""
    doc = {"tool": tool(), "config": {"path": summary["config"], "sha256": hashlib.sha256(raw).hexdigest()}}
    doc.update((k, v) for k, v in summary.items() if k != "config")
    return doc


def render(doc: dict) -> str:
    """The :func:`document` as JSON text."""
    return dumps(doc, ensure_ascii=True)
