"""Turn a recorded :class:`~asc_sizing.bench.types.Trace` into measured items for the verdict.

``voltage_step`` -> ``torque_rate`` at the step voltage; ``current_limit`` -> ``torque`` at the
current; ``stiffness`` -> ``total_stiffness``; ``sine`` -> gain and phase lag per frequency
(Fig. 16), which the sheet does not require and the report lists for information.
"""

from __future__ import annotations

from dataclasses import dataclass

from asc_sizing.bench import extract
from asc_sizing.bench.types import Measurement, Trace


@dataclass(frozen=True)
class SinePoint:
    """Gain and phase lag of one sine segment (SI; lag in degrees)."""

    source: str
    frequency: float  # [Hz]
    gain: float | None  # output / input [N*m per input unit]
    lag: float | None  # [deg], positive when the output lags
    lag_se: float | None  # [deg]
    input_amplitude: float | None
    input_unit: str
    usable: bool
    detail: str


@dataclass(frozen=True)
class TraceReport:
    """What one trace gave: its measured items or sine points, with the trace's statistics."""

    file: str
    test: str
    actuator: str
    samples: int
    duration: float  # [s]
    spacing: tuple[float, float]  # smallest and largest sample interval [s]
    measurements: tuple[Measurement, ...]
    sine: tuple[SinePoint, ...]
    figures: dict  # SI by-products of the extraction (window, noise, R^2...)
    notes: tuple[str, ...]


def _measurement(trace: Trace, rid: str, res: extract.Extracted, condition: float | None, cond_text: str):
    detail = res.reason if not res.ok else "; ".join(res.notes)
    return Measurement(
        actuator=trace.actuator,
        id=rid,
        value=res.value,
        source=trace.file,
        condition=condition,
        condition_text=cond_text,
        uncertainty=res.se,
        usable=res.ok,
        detail=detail,
    )


def _sine_points(trace: Trace) -> list[SinePoint]:
    import numpy as np

    t = trace.t
    y = trace.channels["torque"]
    if trace.has("torque_ref"):
        u, unit = trace.channels["torque_ref"], "N*m"
    else:
        u, unit = trace.channels["voltage"], "V"
    segments = []
    if trace.has("frequency"):
        f = trace.channels["frequency"]
        edges = np.flatnonzero(np.diff(f) != 0) + 1
        bounds = [0, *edges.tolist(), t.size]
        for a, b in zip(bounds[:-1], bounds[1:]):
            segments.append((a, b, float(f[a])))
    else:
        segments.append((0, t.size, trace.conditions.get("frequency")))
    out = []
    for a, b, freq in segments:
        ts, us, ys = t[a:b], u[a:b], y[a:b]
        if freq and (ts[-1] - ts[0]) * freq >= 3.0:  # skip the first period: let the response settle
            keep = ts >= ts[0] + 1.0 / freq
            ts, us, ys = ts[keep], us[keep], ys[keep]
        res = extract.sine_response(ts, us, ys, freq)
        fr = res.info.get("frequency", freq or 0.0)
        out.append(
            SinePoint(
                source=f"{trace.file} ({fr:.4g} Hz)",
                frequency=fr,
                gain=res.info.get("gain") if res.ok else None,
                lag=res.value,
                lag_se=res.se,
                input_amplitude=res.info.get("input_amplitude"),
                input_unit=unit,
                usable=res.ok,
                detail=res.reason if not res.ok else "; ".join(res.notes),
            )
        )
    return out


def analyse_trace(trace: Trace) -> TraceReport:
    """Extract what the trace's test measures (see the module docstring)."""
    import numpy as np

    ch = trace.channels
    measurements: list[Measurement] = []
    sine: list[SinePoint] = []
    figures: dict = {}
    notes = list(trace.notes)
    if trace.test == "voltage_step":
        res = extract.torque_rate_max(trace.t, ch["torque"], ch.get("voltage"))
        v = trace.conditions["step_voltage"]
        measurements.append(_measurement(trace, "torque_rate", res, v, f"{v:.4g} V"))
        figures.update(res.info)
    elif trace.test == "current_limit":
        res = extract.torque_at_current_limit(
            trace.t, ch["torque"], ch.get("current"), trace.conditions.get("current_limit"), ch.get("voltage")
        )
        i_at = res.info.get("current", trace.conditions.get("current_limit"))
        measurements.append(_measurement(trace, "torque", res, i_at, f"{i_at:.4g} A" if i_at is not None else ""))
        figures.update(res.info)
    elif trace.test == "stiffness":
        res = extract.fit_stiffness(ch["angle"], ch["torque"])
        measurements.append(_measurement(trace, "total_stiffness", res, None, ""))
        figures.update(res.info)
    elif trace.test == "sine":
        sine = _sine_points(trace)
    dt = np.diff(trace.t)
    return TraceReport(
        file=trace.file,
        test=trace.test,
        actuator=trace.actuator,
        samples=int(trace.t.size),
        duration=float(trace.t[-1] - trace.t[0]),
        spacing=(float(dt.min()), float(dt.max())) if dt.size else (0.0, 0.0),
        measurements=tuple(measurements),
        sine=tuple(sine),
        figures=figures,
        notes=tuple(notes),
    )
