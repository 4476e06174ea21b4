"""Bench rows of the transient model: the per-scenario settings of voltage-step, sine and hold
rows, and the batch run that drives several kinds of rows with one controller.

Shared by the scenarios (:mod:`asc_sizing.model.scenarios`) and the sheet's model checks
(:mod:`asc_sizing.model.checks`), which runs the rows of every scenario of both axles in one batch;
the checks need none of the scenarios' result types, so they import only this module.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from asc_sizing.gear import active_torque_from_motor
from asc_sizing.model._advance import advance
from asc_sizing.model._control import BenchController, HoldLogic, pid_gains
from asc_sizing.model.params import ActuatorParams
from asc_sizing.schema.simulation import SimulationSpec

_DEFAULTS = SimulationSpec()


def _settings(settings: SimulationSpec | None) -> SimulationSpec:
    return _DEFAULTS if settings is None else settings


def _flat_batch(params: ActuatorParams, *inputs) -> tuple[tuple[int, ...], ActuatorParams, list[np.ndarray]]:
    shape = np.broadcast_shapes(params.batch_shape, *(np.shape(x) for x in inputs))
    size = int(np.prod(shape)) if shape else 1
    flat = params.broadcast(shape).reshape(size)
    arrays = [np.ascontiguousarray(np.broadcast_to(np.asarray(x, dtype=float), shape)).reshape(size) for x in inputs]
    return shape, flat, arrays


# ---------------------------------------------------------------------------- bench rows
@dataclass
class _Rows:
    """Per-scenario settings of one kind of bench row, flat arrays of length ``B``."""

    kind: str  # "step", "sine" or "hold"
    params: ActuatorParams
    dt: np.ndarray
    gains: tuple[np.ndarray, np.ndarray, np.ndarray]
    b: np.ndarray
    i_bias: np.ndarray
    v_lim: np.ndarray
    a_sine: np.ndarray
    a_hold: np.ndarray
    hold: dict | None = None  # HoldLogic fields
    meta: dict | None = None

    @property
    def size(self) -> int:
        return self.dt.shape[0]


def _forward_stiffness(p: ActuatorParams):
    return np.asarray(p.k_out) / (np.asarray(p.n) ** 2 * np.asarray(p.eta_p))


def _stall_time(p: ActuatorParams, V: np.ndarray) -> np.ndarray:
    """Rough time for a voltage step to stall the rotor against the bar [s].

    Along the torque-speed line the output torque approaches the voltage-limited stall torque
    ``T_v = n*eta_p*K_t*V/R`` with the time constant ``T_v/r_0``, ``r_0 = k_out*V/(n*K_e)`` the
    no-load torque rate; the current limit stops it at ``T_i = n*eta_p*K_t*I_max``. Returns the
    time to reach ``T_i`` (or three time constants when ``T_i >= T_v``).
    """
    T_v = active_torque_from_motor(p.eta_p, p.n, p.K_t * V / p.R_total)  # Eq. (16) at the stall current
    T_i = active_torque_from_motor(p.eta_p, p.n, p.K_t * p.I_max)  # Eq. (16) at the current limit
    tau = T_v / (p.k_out * V / (p.n * p.K_e))
    ratio = np.where(T_i < T_v, T_v / np.maximum(T_v - T_i, 1e-12 * T_v), np.exp(3.0))
    return tau * np.log(ratio)


def _step_rows(pf: ActuatorParams, V: np.ndarray, dt: np.ndarray) -> _Rows:
    zero = np.zeros(V.shape)
    return _Rows("step", pf, dt, (zero, zero, zero), zero, np.asarray(pf.I_max, float), V, zero, zero)


def _sine_rows(pf: ActuatorParams, f: np.ndarray, A: float, M: int, cycles: int, f_c: float) -> _Rows:
    theta_amp = pf.n * A / pf.k_out
    gains = pid_gains(pf.J, pf.D, _forward_stiffness(pf), f_c)
    zero = np.zeros(f.shape)
    return _Rows(
        "sine",
        pf,
        1.0 / (f * M),
        gains,
        np.ones(f.shape),
        zero,
        np.asarray(pf.V, float),
        theta_amp,
        zero,
        meta={"frequency": f, "M": M, "cycles": cycles, "amplitude": A, "bandwidth": f_c},
    )


def _hold_timeline(s: SimulationSpec, include_return: bool, duration: float | None):
    times = np.array([s.hold_move_time, s.hold_time, s.hold_return_time, s.hold_rest_time], dtype=float)
    if duration is not None:
        times = times * float(duration) / times.sum()
    if not include_return:
        times[2:] = 0.0
    return times


def _hold_rows(
    pf: ActuatorParams,
    T_target: np.ndarray,
    reduce: np.ndarray,
    s: SimulationSpec,
    dt: float,
    times: np.ndarray,
    f_c: float,
) -> _Rows:
    nb = T_target.shape[0]
    k1 = max(1, int(round(times[0] / dt)))
    k2 = k1 + max(1, int(round(times[1] / dt)))
    k3 = k2 + (max(1, int(round(times[2] / dt))) if times[2] > 0 else 0)
    n_steps = k3 + int(round(times[3] / dt))
    t = np.arange(n_steps + 1) * dt
    shape = _min_jerk(t / (k1 * dt))
    if k3 > k2:
        shape = shape - _min_jerk((t - k2 * dt) / ((k3 - k2) * dt))
    zero = np.zeros(nb)
    hold = {
        "k_start": np.full(nb, k1),
        "k_end": np.full(nb, k2),
        "reduce": reduce,
        "band": pf.n * s.hold_dead_band,
        "rate_dt": np.full(nb, s.hold_reduction_rate * dt),
        "slip": pf.n * s.hold_slip,
        "margin": np.full(nb, s.hold_margin),
    }
    return _Rows(
        "hold",
        pf,
        np.full(nb, dt),
        pid_gains(pf.J, pf.D, _forward_stiffness(pf), f_c),
        zero,
        zero,
        np.asarray(pf.V, float),
        zero,
        pf.n * T_target / pf.k_out,
        hold=hold,
        meta={"k": (k1, k2, k3, n_steps), "shape": shape, "dt": dt, "bandwidth": f_c},
    )


def _run_rows(rows: list[_Rows], n_steps: int, record: bool, progress=None, compiled: bool | None = None):
    """One batch run of several kinds of rows; returns the run, the controller, and a slice per
    row kind. ``compiled``: the compiled kernel (True), the numpy integrator (False) or by the
    run's cost (None; :func:`asc_sizing.model._advance.advance`)."""
    slices, start = {}, 0
    for r in rows:
        slices[r.kind] = slice(start, start + r.size)
        start += r.size
    pf = ActuatorParams.stack([r.params for r in rows])

    def cat(get):
        return np.concatenate([np.asarray(get(r), dtype=float) for r in rows])

    sine = next((r for r in rows if r.kind == "sine"), None)
    hold_rows = next((r for r in rows if r.kind == "hold"), None)
    hold = None
    hold_shape = None
    capture_k = None
    if hold_rows is not None:
        fields_ = {}
        for name in ("k_start", "k_end", "reduce", "band", "rate_dt", "slip", "margin"):
            parts = [r.hold[name] if r.hold is not None else np.zeros(r.size) for r in rows]
            fields_[name] = np.concatenate([np.asarray(x) for x in parts])
        fields_["k_start"] = fields_["k_start"].astype(int)
        fields_["k_end"] = fields_["k_end"].astype(int)
        fields_["reduce"] = fields_["reduce"].astype(bool)
        hold = HoldLogic(**fields_)
        shape = hold_rows.meta["shape"]
        hold_shape = np.concatenate([shape, np.full(max(0, n_steps + 1 - shape.size), shape[-1])])
        capture_k = hold_rows.meta["k"][1]
    ctrl = BenchController(
        pf,
        cat(lambda r: r.dt),
        tuple(cat(lambda r, j=j: r.gains[j]) for j in range(3)),
        cat(lambda r: r.b),
        cat(lambda r: r.i_bias),
        cat(lambda r: r.v_lim),
        a_sine=cat(lambda r: r.a_sine) if sine is not None else None,
        M=sine.meta["M"] if sine is not None else None,
        a_hold=cat(lambda r: r.a_hold) if hold_rows is not None else None,
        hold_shape=hold_shape,
        hold=hold,
        fourier_first=(sine.meta["cycles"] - 1) * sine.meta["M"] + 1 if sine is not None else None,
        capture_k=capture_k,
    )
    if progress is None:  # report the run's steps (a bar on a terminal when it lasts)
        from asc_sizing import progress as reporting

        label = f"transient model, {pf.K_t.size} run(s): " + ", ".join(r.kind for r in rows)
        with reporting.task(label, n_steps) as bar:
            run = advance(pf, ctrl.dt, ctrl, n_steps, record=record, progress=bar.to, compiled=compiled)
    else:
        run = advance(pf, ctrl.dt, ctrl, n_steps, record=record, progress=progress, compiled=compiled)
    return run, ctrl, slices


def crossing_frequency(f, lag, level: float = 45.0):
    """First frequency at which ``lag`` rises through ``level``, along the last axis.

    Quadratic interpolation in ``log(f)`` through the bracketing pair and the nearer of their
    neighbours (linear when only two points exist); NaN where the lag does not cross.

    Parameters
    ----------
    f : array_like, shape (..., F)
        Ascending frequencies [Hz].
    lag : array_like, shape (..., F)
        Phase lag [deg].
    level : float
        Lag to find [deg].

    Returns
    -------
    ndarray, shape (...)
        [Hz]
    """
    f = np.asarray(f, dtype=float)
    lag = np.asarray(lag, dtype=float)
    x = np.log(f)
    above = lag >= level
    idx = np.argmax(above, axis=-1)
    ok = above.any(axis=-1) & (idx > 0)
    nF = f.shape[-1]
    j1 = np.clip(idx, 1, nF - 1)
    j0 = j1 - 1
    out = np.full(j1.shape, np.nan)
    for pos in np.ndindex(j1.shape):
        if not ok[pos]:
            continue
        a, b = int(j0[pos]), int(j1[pos])
        xs, ys = x[pos], lag[pos]
        if nF >= 3:
            c = a - 1 if (a - 1 >= 0 and (b + 1 >= nF or xs[a] - xs[a - 1] <= xs[b + 1] - xs[b])) else b + 1
            c = min(max(c, 0), nF - 1)
            idxs = sorted({a, b, c})
        else:
            idxs = [a, b]
        if len(idxs) == 3:
            coef = np.polyfit(xs[idxs], ys[idxs], 2)
            coef[-1] -= level
            roots = np.roots(coef)
            real = roots[np.isreal(roots)].real
            inside = real[(real >= xs[a] - 1e-12) & (real <= xs[b] + 1e-12)]
            if inside.size:
                out[pos] = math.exp(float(inside.min()))
                continue
        t = (level - ys[a]) / (ys[b] - ys[a]) if ys[b] != ys[a] else 0.0
        out[pos] = math.exp(xs[a] + t * (xs[b] - xs[a]))
    return out


def sweep_grid(params: ActuatorParams, settings: SimulationSpec | None = None) -> np.ndarray:
    """Default frequency grid of :func:`sine_sweep` [Hz], shape ``batch + (F,)``.

    ``settings.sine_sweep_points`` frequencies log-spaced from ``sine_frequency_min`` to
    ``sine_frequency_max``, the same for every parameter set.
    """
    s = _settings(settings)
    grid = np.geomspace(s.sine_frequency_min, s.sine_frequency_max, s.sine_sweep_points)
    return np.broadcast_to(grid, params.batch_shape + grid.shape)


def _min_jerk(x):
    """Minimum-jerk ramp 0 -> 1 on x in [0, 1] (constant outside)."""
    x = np.clip(x, 0.0, 1.0)
    return x**3 * (10.0 - 15.0 * x + 6.0 * x**2)


def _hold_batch(params: ActuatorParams, torque):
    base_shape = np.broadcast_shapes(params.batch_shape, np.shape(torque))
    p2 = params.broadcast(base_shape).reshape(base_shape + (1,))
    return _flat_batch(p2, np.asarray(torque, dtype=float)[..., None], np.array([0.0, 1.0]))


# ---------------------------------------------------------------------------- figures of the rows
def _sine_fourier(ctrl: BenchController, sl: slice, M: int) -> tuple[np.ndarray, np.ndarray]:
    """Fourier coefficients of the fundamental of the output torque over the measured period of
    the sine rows ``sl`` (``M`` steps per period): ``(a, b)`` of ``a*sin + b*cos`` [N*m]."""
    return 2.0 / M * ctrl.s_sum[sl], 2.0 / M * ctrl.c_sum[sl]


def _phase_lag(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Phase lag [deg] of the torque ``a*sin + b*cos`` behind the command ``sin``."""
    return -np.degrees(np.arctan2(b, a))


def _hold_currents(ctrl: BenchController, sl: slice, shape) -> tuple[np.ndarray, np.ndarray]:
    """Holding currents of the hold rows ``sl`` at the end of the hold window [A], shape ``shape``
    (``batch + (2,)``: without, with the reduction), and the slip current ratio of the rows with
    the reduction, current at which the bar began to slip / current on reaching the dead band [-],
    shape ``batch``."""
    i_end = np.abs(ctrl.i_captured[sl]).reshape(shape)
    h = ctrl.hold
    slip = (np.abs(h.i_slip[sl]) / np.abs(h.i_entry[sl])).reshape(shape)[..., 1]
    return i_end, slip
