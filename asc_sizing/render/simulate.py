"""Summaries (JSON-ready dicts, rich tables) and CSV time series of the bench scenarios.

Output is deterministic: keys in a fixed order, floats rounded to 10 significant digits,
non-finite values written as ``null`` (JSON) or ``nan`` (CSV).
"""

from __future__ import annotations

import io
import math

import numpy as np

from asc_sizing.model.scenarios import HoldResult, Series, SineResult, StepResult, SweepResult
from asc_sizing.render.numbers import rounded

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


# ---------------------------------------------------------------------------- tables
def _fmt(x, digits: int = 4) -> str:
    if x is None:
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    x = float(x)
    if not math.isfinite(x):
        return "-"
    return f"{x:.{digits}g}"


def summary_table(summary: dict):
    """A rich renderable for a summary dict of any scenario."""
    from rich.console import Group
    from rich.table import Table

    sc = summary["scenario"]
    title = f"asc simulate {sc} - {summary['axle']} actuator ({summary['config']})"
    parts = []
    if sc == "step":
        t = Table(title=title, title_justify="left")
        for col in ("V [V]", "max rate [N*m/s]", "torque [N*m]", "current [A]", "at limit", "stall time [s]"):
            t.add_column(col, justify="right")
        for c in summary["cases"]:
            t.add_row(
                _fmt(c["voltage"]),
                _fmt(c["torque_rate_max"]),
                _fmt(c["torque_final"]),
                _fmt(c["current_final"]),
                _fmt(c["at_current_limit"]),
                _fmt(c["settle_time"]) if c["settled"] else "-",  # "-": no stall within the run
            )
        parts.append(t)
        parts.append(
            f"quasi-static torque at the current limit n*(eta_p*K_t*I_max - tau_b): "
            f"{_fmt(summary['torque_static_limit'])} N*m; step {_fmt(summary['dt'] * 1e3)} ms, "
            f"{_fmt(summary['duration'])} s"
        )
    elif sc == "sine":
        t = Table(title=title, title_justify="left")
        for col in ("frequency [Hz]", "gain [-]", "phase lag [deg]"):
            t.add_column(col, justify="right")
        for row in summary["sweep"]:
            t.add_row(_fmt(row["frequency"]), _fmt(row["gain"]), _fmt(row["phase_lag"]))
        parts.append(t)
        f45 = summary["phase_45deg_frequency"]
        parts.append(
            f"+/-{_fmt(summary['amplitude'])} N*m command, PID poles at {_fmt(summary['controller_bandwidth'])} Hz, "
            f"{summary['steps_per_period']} steps per period, {summary['cycles']} periods: "
            + (f"45 deg of lag at {_fmt(f45)} Hz" if f45 is not None else "the lag does not cross 45 deg in the sweep")
        )
    else:
        t = Table(title=title, title_justify="left")
        t.add_column("")
        t.add_column("without reduction", justify="right")
        t.add_column("with reduction", justify="right")
        hc = summary["holding_current"]
        t.add_row("holding current [A]", _fmt(hc["without_reduction"]), _fmt(hc["with_reduction"]))
        for key, label in (
            ("energy", "electrical energy [J]"),
            ("hold_energy", "  of it while holding [J]"),
            ("copper_loss", "copper loss [J]"),
            ("regenerated_energy", "regenerated [J]"),
        ):
            if key in summary:
                t.add_row(label, _fmt(summary[key]["without_reduction"]), _fmt(summary[key]["with_reduction"]))
        parts.append(t)
        parts.append(
            f"holding {_fmt(summary['torque'])} N*m: current ratio {_fmt(summary['holding_current_ratio'])}; the bar "
            f"began to slip at {_fmt(summary['slip_current_ratio'])} of the holding current; gear band "
            f"backdrive/push {_fmt(summary['threshold_ratio'])}; Eq. (18) eta_p*eta_n = {_fmt(summary['eq18_ratio'])}"
        )
    return Group(*parts)


# ---------------------------------------------------------------------------- CSV
def series_csv(series: Series, case_name: str, case_unit: str, case_values) -> str:
    """Time series as CSV: one row per sample, the case parameter first, units in the header.

    ``series`` arrays have shape ``(cases, N + 1)`` (or ``(N + 1,)`` for one case);
    ``case_values`` holds the case parameter of each row of the batch.
    """
    cols = [(name, unit) for name, unit in Series.COLUMNS]
    data = [np.atleast_2d(np.asarray(getattr(series, name), dtype=float)) for name, _ in cols]
    cases = np.ravel(np.asarray(case_values, dtype=float))
    buf = io.StringIO()
    buf.write(",".join([f"{case_name} [{case_unit}]"] + [f"{name} [{unit}]" for name, unit in cols]) + "\n")
    n_cases, n_t = data[0].shape
    for c in range(n_cases):
        block = np.column_stack([np.full(n_t, cases[c])] + [d[c] for d in data]) + 0.0  # no "-0"
        np.savetxt(buf, block, fmt="%.10g", delimiter=",", newline="\n")
    return buf.getvalue()
