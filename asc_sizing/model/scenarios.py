"""Bench scenarios of the transient model, both bar ends fixed (Fig. 14).

* :func:`simulate_step`: voltage step, torque against time, largest torque rate, torque at the
  current limit (Table 4, Fig. 15).
* :func:`simulate_sine` and :func:`sine_sweep`: sinusoidal torque command through the PID angle
  controller, gain and phase against frequency, frequency at 45 degrees of lag (Fig. 16).
* :func:`simulate_hold`: move to a target angle and hold it, without and with the
  holding-current reduction (Sec. 3.5, 4.2, Figs. 21 and 23; Eq. 18).

Every function takes an :class:`~asc_sizing.model.params.ActuatorParams` whose fields may be
arrays, and scenario inputs (voltage, frequency) that broadcast against them: the batch shape of
the result is the broadcast shape. Settings left ``None`` come from
:class:`~asc_sizing.schema.simulation.SimulationSpec` defaults or the ``settings`` passed in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from asc_sizing.engine.holding import current_reduction_factor
from asc_sizing.gear import backdrive_threshold, output_torque_from_motor, push_threshold
from asc_sizing.model._advance import advance
from asc_sizing.model._bench import (
    _flat_batch,
    _hold_batch,
    _hold_currents,
    _hold_rows,
    _hold_timeline,
    _phase_lag,
    _Rows,
    _run_rows,
    _settings,
    _sine_fourier,
    _sine_rows,
    _stall_time,
    crossing_frequency,
    sweep_grid,
)
from asc_sizing.model._control import BenchController, VoltageStep
from asc_sizing.model._integrator import Energy, Run, energy
from asc_sizing.model._motor import commutated_currents
from asc_sizing.model.params import ActuatorParams
from asc_sizing.schema.simulation import SimulationSpec


def _shaped(x: np.ndarray, shape: tuple[int, ...]):
    """Reshape a flat per-scenario array to the batch shape; a 0-d result becomes a float/bool."""
    out = np.reshape(x, shape + np.shape(x)[1:])
    return out[()] if out.ndim == 0 else out


# ---------------------------------------------------------------------------- time series
@dataclass(frozen=True)
class Series:
    """Time series of a recorded scenario; arrays of shape ``batch + (N + 1,)`` (time last).

    Every column of a row describes the instant ``t``: the states (currents, speed, angle,
    torque), the drive voltage applied from ``t`` on (held over the step that starts at ``t``;
    the last row repeats the last step), and the electrical power ``u*i`` and supply current
    ``u*i/V`` that voltage and the current at ``t`` give. (The exact energy of each step, which
    the summaries report, is the integral over the step, not the power at its start.)

    Attributes
    ----------
    t : ndarray
        Time [s]
    supply_voltage : ndarray
        Supply voltage [V]
    drive_voltage : ndarray
        DC-equivalent voltage the inverter applies [V]
    I_uv : ndarray
        Currents of the three line-pair circuits (Eqs. 20-22) [A]
    I_vw : ndarray
        Currents of the three line-pair circuits (Eqs. 20-22) [A]
    I_wu : ndarray
        Currents of the three line-pair circuits (Eqs. 20-22) [A]
    motor_current : ndarray
        Motor current, ``tau_m = K_t*i`` [A]
    supply_current : ndarray
        Current drawn from the supply (lossless inverter) [A]
    motor_speed : ndarray
        Rotor speed [rad/s]
    output_angle : ndarray
        Output angle, flexspline against housing [rad]
    output_torque : ndarray
        Bar torque on the output [N*m]
    electrical_power : ndarray
        Power into the motor terminals [W] (negative: regenerating)
    """

    t: np.ndarray
    supply_voltage: np.ndarray
    drive_voltage: np.ndarray
    I_uv: np.ndarray
    I_vw: np.ndarray
    I_wu: np.ndarray
    motor_current: np.ndarray
    supply_current: np.ndarray
    motor_speed: np.ndarray
    output_angle: np.ndarray
    output_torque: np.ndarray
    electrical_power: np.ndarray

    COLUMNS = (
        ("t", "s"),
        ("supply_voltage", "V"),
        ("drive_voltage", "V"),
        ("I_uv", "A"),
        ("I_vw", "A"),
        ("I_wu", "A"),
        ("motor_current", "A"),
        ("supply_current", "A"),
        ("motor_speed", "rad/s"),
        ("output_angle", "rad"),
        ("output_torque", "N*m"),
        ("electrical_power", "W"),
    )


def _series(run: Run, V_supply: np.ndarray, shape: tuple[int, ...], rows: slice = slice(None)) -> Series:
    rec, dt = run.record, run.disc.dt[rows]
    p = run.params.take(np.arange(run.disc.dt.shape[0])[rows])
    N = run.n_steps
    k = np.arange(N + 1)
    t = k[None, :] * dt[:, None]  # (B, N+1)
    u = np.concatenate([rec.u[:, rows], rec.u[-1:, rows]], axis=0).T
    i = rec.i[:, rows].T
    power = u * i  # at t: the voltage applied from t on and the current at t (0 W at rest)
    theta = rec.theta[:, rows].T
    I3 = commutated_currents(i, theta, np.asarray(p.p)[:, None])

    def sh(x):
        return np.reshape(x, shape + (N + 1,))

    V = np.broadcast_to(V_supply[:, None], t.shape)
    return Series(
        t=sh(t),
        supply_voltage=sh(V),
        drive_voltage=sh(u),
        I_uv=sh(I3[0]),
        I_vw=sh(I3[1]),
        I_wu=sh(I3[2]),
        motor_current=sh(i),
        supply_current=sh(power / V),
        motor_speed=sh(rec.omega.T),
        output_angle=sh(theta / np.asarray(p.n)[:, None]),
        output_torque=sh(theta * (np.asarray(p.k_out) / np.asarray(p.n))[:, None]),
        electrical_power=sh(power),
    )


def _energy_shaped(e: Energy, shape) -> Energy:
    return Energy(**{name: _shaped(getattr(e, name), shape) for name in Energy.__dataclass_fields__})


# ---------------------------------------------------------------------------- step
@dataclass(frozen=True)
class StepResult:
    """Voltage step with both bar ends fixed (Table 4, Fig. 15). Arrays have the batch shape.

    Attributes
    ----------
    voltage : float or ndarray
        Step voltage [V]
    dt : float
        Integration step [s]
    duration : float
        Simulated time [s]
    torque_rate_max : float or ndarray
        Largest output torque rate ``k_out*omega/n`` [N*m/s]
    torque_final : float or ndarray
        Output torque at the end [N*m]
    current_final : float or ndarray
        Motor current at the end [A]
    at_current_limit : bool or ndarray of bool
        The rotor ended at rest with the current at the limit
    settled : bool or ndarray of bool
        The rotor ended at rest (stuck gear)
    settle_time : float or ndarray
        End of the last step in which the rotor turned [s]
    torque_static_limit : float or ndarray
        Quasi-static torque at the current limit, ``n*(eta_p*K_t*I_max - tau_b)`` (Eq. 16 with
        Table 5), for comparison [N*m]
    series : Series or None
        Time series (``record=True``)
    energy : Energy or None
        Energy terms over the run (``record=True``)
    """

    voltage: np.ndarray | float
    dt: float
    duration: float
    torque_rate_max: np.ndarray | float
    torque_final: np.ndarray | float
    current_final: np.ndarray | float
    at_current_limit: np.ndarray | bool
    settled: np.ndarray | bool
    settle_time: np.ndarray | float
    torque_static_limit: np.ndarray | float
    series: Series | None = None
    energy: Energy | None = None
    run: Run | None = None


def default_step_duration(params: ActuatorParams, voltage=None) -> float:
    """Default length of a voltage step [s]: 1.3 times the longest estimated stall time of the
    batch (the time constant of the torque-speed line, see :func:`_stall_time`), at least 0.1 s."""
    _, pf, (V,) = _flat_batch(params, params.V_test if voltage is None else voltage)
    return float(max(0.1, 1.3 * float(np.max(_stall_time(pf, V)))))


def step_run_length(params: ActuatorParams, voltage, duration=None, dt=None, settings: SimulationSpec | None = None):
    """Duration and step of a voltage-step run as ``asc simulate step`` chooses them.

    Parameters
    ----------
    params : ActuatorParams
        The actuator (single set or batch).
    voltage : array_like
        Step voltage(s) [V].
    duration : float, optional
        Simulated time [s]; default ``settings.step_duration`` or :func:`default_step_duration`.
    dt : float, optional
        Integration step [s]; default ``settings.step_dt``.
    settings : SimulationSpec, optional

    Returns
    -------
    duration : float
        [s]
    dt : float
        [s]
    """
    s = settings or SimulationSpec()
    dur = duration if duration is not None else (s.step_duration or default_step_duration(params, voltage))
    return dur, (dt if dt is not None else s.step_dt)


def sine_cycles_for_duration(duration: float | None, sweep_frequencies, frequencies=()) -> int | None:
    """Periods of a sine run that lasts about ``duration`` [s] at the lowest frequency [Hz] of the
    sweep and of ``frequencies``, at least 2; None (the settings' ``sine_cycles``) without a duration."""
    if duration is None:
        return None
    lowest = min(float(np.min(sweep_frequencies)), min(frequencies) if len(frequencies) else math.inf)
    return max(2, int(round(duration * lowest)))


def recorded_frequencies(frequencies, sweep: SweepResult) -> list[float]:
    """Frequencies [Hz] whose time series ``asc simulate sine`` records: the ones asked for, else
    the sweep's 45-degree frequency when the lag crosses 45 degrees (else none)."""
    if frequencies:
        return [float(f) for f in frequencies]
    f45 = float(np.ravel(sweep.phase_45deg_frequency)[0])
    return [f45] if math.isfinite(f45) else []


def hold_run_length(settings: SimulationSpec, duration: float | None = None) -> float:
    """Simulated time of a hold run [s]: ``duration``, else move + hold + return + rest of ``settings``."""
    s = settings
    return (
        duration if duration is not None else (s.hold_move_time + s.hold_time + s.hold_return_time + s.hold_rest_time)
    )


def simulate_step(
    params: ActuatorParams,
    voltage=None,
    duration: float | None = None,
    dt: float | None = None,
    record: bool = True,
    settings: SimulationSpec | None = None,
    progress=None,
    compiled: bool | None = None,
) -> StepResult:
    """Switch ``voltage`` onto the motor at ``t = 0`` with both bar ends fixed.

    Parameters
    ----------
    params : ActuatorParams
        Actuator(s); fields may be arrays.
    voltage : array_like, optional
        Step voltage [V]; broadcasts against ``params``. Default ``params.V_test``.
    duration : float, optional
        Simulated time [s]. Default ``settings.step_duration``, or when that is not set
        :func:`default_step_duration` (long enough for every rotor of the batch to stall).
    dt : float, optional
        Integration step [s]. Default ``settings.step_dt``.
    record : bool
        Keep the time series and energy terms (memory ``~ 100 bytes * batch * steps``).
    settings : SimulationSpec, optional
    progress : callable, optional
        ``progress(steps_done)``.
    compiled : bool, optional
        The compiled kernel (True), the numpy integrator (False) or by the run's cost (None); the
        numbers are the same (:func:`asc_sizing.model._advance.advance`).

    Returns
    -------
    StepResult
    """
    s = _settings(settings)
    dt = float(s.step_dt if dt is None else dt)
    volts = params.V_test if voltage is None else voltage
    if duration is None:
        duration = s.step_duration if s.step_duration is not None else default_step_duration(params, volts)
    duration = float(duration)
    if not (dt > 0 and duration > 0):
        raise ValueError("dt and duration must be positive")
    shape, pf, (V,) = _flat_batch(params, volts)
    if np.any(V <= 0):
        raise ValueError("the step voltage must be positive")
    n_steps = max(1, int(round(duration / dt)))
    drive = VoltageStep(pf.I_max, V)
    run = advance(pf, np.full(V.shape, dt), drive, n_steps, record=record, progress=progress, compiled=compiled)
    fin = run.final
    settled = fin.omega == 0.0
    return StepResult(
        voltage=_shaped(V, shape),
        dt=dt,
        duration=n_steps * dt,
        torque_rate_max=_shaped(pf.k_out / pf.n * drive.omega_max, shape),
        torque_final=_shaped(pf.n * fin.q, shape),
        current_final=_shaped(fin.i, shape),
        at_current_limit=_shaped(settled & (np.abs(fin.i) >= pf.I_max * (1.0 - 1e-9)), shape),
        settled=_shaped(settled, shape),
        settle_time=_shaped((drive.last_turning + 1) * dt, shape),
        torque_static_limit=_shaped(output_torque_from_motor(pf.K_t * pf.I_max, pf.n, pf.eta_p, pf.tau_b), shape),
        series=_series(run, V, shape) if record else None,
        energy=_energy_shaped(energy(run), shape) if record else None,
        run=run,
    )


@dataclass(frozen=True)
class StepTraces:
    """Voltage steps with only the output torque and the motor current kept (no energy terms).

    Attributes
    ----------
    t : ndarray
        Time from the step, shape (N + 1,) [s]
    torque : ndarray
        Output torque, shape ``batch + (N + 1,)`` [N*m]
    current : ndarray
        Motor current, shape ``batch + (N + 1,)`` [A]
    torque_rate_max : ndarray
        Largest torque rate, batch shape [N*m/s]
    torque_final : ndarray
        Output torque at the end, batch shape [N*m]
    """

    t: np.ndarray
    torque: np.ndarray
    current: np.ndarray
    torque_rate_max: np.ndarray
    torque_final: np.ndarray


def step_traces(params: ActuatorParams, voltage, duration: float, dt: float, compiled=None, what="transient model"):
    """:func:`simulate_step` keeping only torque and current: the same run and the same numbers
    (``torque``, ``current``, ``torque_rate_max``, ``torque_final`` equal those of its result), for
    callers that run many steps (the bench identification).

    Parameters
    ----------
    params : ActuatorParams
        Actuator(s); fields may be arrays.
    voltage : array_like
        Step voltage [V]; broadcasts against ``params``.
    duration : float
        Simulated time [s].
    dt : float
        Integration step [s].
    compiled : bool, optional
        As in :func:`simulate_step`.
    what : str
        What runs, for the notice of a long run without numba.

    Returns
    -------
    StepTraces
    """
    shape, pf, (V,) = _flat_batch(params, voltage)
    n_steps = max(1, int(round(float(duration) / dt)))
    drive = VoltageStep(pf.I_max, V)
    run = advance(pf, np.full(V.shape, dt), drive, n_steps, compiled=compiled, what=what)
    kn = np.broadcast_to(np.asarray(pf.k_out) / np.asarray(pf.n), V.shape)
    return StepTraces(
        t=np.arange(n_steps + 1) * dt,
        torque=(run.record.theta.T * kn[:, None]).reshape(shape + (n_steps + 1,)),
        current=run.record.i.T.reshape(shape + (n_steps + 1,)),
        torque_rate_max=(kn * drive.omega_max).reshape(shape),
        torque_final=(pf.n * run.final.q).reshape(shape),
    )


# ---------------------------------------------------------------------------- sine
@dataclass(frozen=True)
class SineResult:
    """Response to ``T_ref = amplitude*sin(2*pi*f*t)`` (Fig. 16). Arrays have the batch shape.

    ``gain`` and ``phase_lag`` are those of the fundamental of the output torque over the last
    simulated period against the command; ``phase_lag > 0`` means the torque lags.

    Attributes
    ----------
    frequency : float or ndarray
        Command frequency [Hz]
    amplitude : float
        Command amplitude [N*m]
    gain : float or ndarray
        Torque amplitude / command amplitude [-]
    phase_lag : float or ndarray
        Phase lag of the torque [deg]
    torque_amplitude : float or ndarray
        Amplitude of the fundamental [N*m]
    torque_offset : float or ndarray
        Mean torque over the measured period [N*m]
    current_peak : float or ndarray
        Largest |motor current| in the measured period [A]
    dt : float or ndarray
        Integration step of each scenario [s]
    steps_per_period : int
        Integration steps per period [-]
    cycles : int
        Periods simulated [-]
    bandwidth : float
        Controller pole frequency f_c [Hz]
    series : Series or None
        Time series (``record=True``)
    """

    frequency: np.ndarray | float
    amplitude: float
    gain: np.ndarray | float
    phase_lag: np.ndarray | float
    torque_amplitude: np.ndarray | float
    torque_offset: np.ndarray | float
    current_peak: np.ndarray | float
    dt: np.ndarray | float
    steps_per_period: int
    cycles: int
    bandwidth: float
    series: Series | None = None
    run: Run | None = None


def _sine_settings(s: SimulationSpec, f: np.ndarray, amplitude, cycles, steps_per_period, dt, bandwidth):
    A = float(s.sine_amplitude if amplitude is None else amplitude)
    cycles = int(s.sine_cycles if cycles is None else cycles)
    f_c = float(s.controller_bandwidth if bandwidth is None else bandwidth)
    if np.any(f <= 0) or A <= 0 or cycles < 2 or f_c <= 0:
        raise ValueError("frequency, amplitude and bandwidth must be positive and cycles at least 2")
    if dt is not None:
        if dt <= 0:
            raise ValueError("dt must be positive")
        M = max(16, int(math.ceil(1.0 / (float(f.min()) * float(dt)) - 1e-9)))
    else:
        M = int(s.sine_steps_per_period if steps_per_period is None else steps_per_period)
    return A, cycles, M, f_c


def _sine_result(ctrl: BenchController, sl: slice, rows: _Rows, shape, series=None, run=None) -> SineResult:
    M = rows.meta["M"]
    A = rows.meta["amplitude"]
    a, b = _sine_fourier(ctrl, sl, M)
    amp = np.hypot(a, b)
    return SineResult(
        frequency=_shaped(rows.meta["frequency"], shape),
        amplitude=A,
        gain=_shaped(amp / A, shape),
        phase_lag=_shaped(_phase_lag(a, b), shape),
        torque_amplitude=_shaped(amp, shape),
        torque_offset=_shaped(ctrl.mean[sl] / M, shape),
        current_peak=_shaped(ctrl.i_peak[sl], shape),
        dt=_shaped(rows.dt, shape),
        steps_per_period=M,
        cycles=rows.meta["cycles"],
        bandwidth=rows.meta["bandwidth"],
        series=series,
        run=run,
    )


def simulate_sine(
    params: ActuatorParams,
    frequency,
    amplitude: float | None = None,
    cycles: int | None = None,
    steps_per_period: int | None = None,
    dt: float | None = None,
    bandwidth: float | None = None,
    record: bool = True,
    settings: SimulationSpec | None = None,
    progress=None,
    compiled: bool | None = None,
) -> SineResult:
    """Sinusoidal torque command ``amplitude*sin(2*pi*frequency*t)`` through the PID angle
    controller (:class:`~asc_sizing.model._control.BenchController`, ``b = 1``), with the
    supply-voltage and current limits active.

    Every frequency runs ``cycles`` whole periods of ``steps_per_period`` steps, so its step is
    ``1/(frequency*steps_per_period)``. Given ``dt``, ``steps_per_period`` is the least that
    keeps every step at or below ``dt``.

    Parameters
    ----------
    params : ActuatorParams
    frequency : array_like
        Command frequency [Hz]; broadcasts against ``params``.
    amplitude : float, optional
        Command amplitude [N*m]. Default ``settings.sine_amplitude``.
    cycles : int, optional
        Periods simulated (default ``settings.sine_cycles``).
    steps_per_period : int, optional
        Integration steps per period (default ``settings.sine_steps_per_period``).
    dt : float, optional
        Largest integration step [s].
    bandwidth : float, optional
        Controller pole frequency f_c [Hz]. Default ``settings.controller_bandwidth``.
    record : bool
    settings : SimulationSpec, optional
    progress : callable, optional
    compiled : bool, optional
        As in :func:`simulate_step`.

    Returns
    -------
    SineResult
    """
    s = _settings(settings)
    shape, pf, (f,) = _flat_batch(params, frequency)
    A, cycles, M, f_c = _sine_settings(s, f, amplitude, cycles, steps_per_period, dt, bandwidth)
    rows = _sine_rows(pf, f, A, M, cycles, f_c)
    run, ctrl, sl = _run_rows([rows], cycles * M, record, progress, compiled)
    series = _series(run, pf.V, shape, sl["sine"]) if record else None
    return _sine_result(ctrl, sl["sine"], rows, shape, series, run)


@dataclass(frozen=True)
class SweepResult:
    """Gain and phase against frequency and the frequency of 45 degrees of lag (Fig. 16).

    ``frequency``, ``gain``, ``phase_lag`` have shape ``batch + (F,)``, ascending in frequency;
    ``phase_45deg_frequency`` has the batch shape (NaN where the lag does not cross 45 degrees in
    the swept range). It interpolates the lag quadratically in log-frequency through the three
    simulated frequencies nearest the first crossing.
    """

    frequency: np.ndarray
    gain: np.ndarray
    phase_lag: np.ndarray
    phase_45deg_frequency: np.ndarray | float
    amplitude: float
    steps_per_period: int
    cycles: int
    bandwidth: float


def sine_sweep(
    params: ActuatorParams,
    frequencies=None,
    amplitude: float | None = None,
    settings: SimulationSpec | None = None,
    progress=None,
    **sine_options,
) -> SweepResult:
    """Run :func:`simulate_sine` over a frequency grid in one batch and locate 45 degrees of lag.

    Parameters
    ----------
    params : ActuatorParams
    frequencies : array_like, optional
        Ascending grid [Hz], shape ``(F,)`` or ``batch + (F,)``. Default :func:`sweep_grid`.
    amplitude : float, optional
        Command amplitude [N*m].
    settings : SimulationSpec, optional
        Scenario settings (default: the spec's defaults).
    progress : callable, optional
        Called with the number of steps done (see :func:`~asc_sizing.model._integrator.integrate`).
    **sine_options : dict
        Passed to :func:`simulate_sine` (``cycles``, ``steps_per_period``, ``dt``, ``bandwidth``).
    """
    bshape = params.batch_shape
    grid = sweep_grid(params, settings) if frequencies is None else np.asarray(frequencies, dtype=float)
    grid = np.broadcast_to(grid, bshape + grid.shape[-1:])
    if grid.shape[-1] < 2 or np.any(np.diff(grid, axis=-1) <= 0):
        raise ValueError("frequencies must be ascending along the last axis, at least two of them")
    p = params.broadcast(bshape).reshape(bshape + (1,))
    res = simulate_sine(p, grid, amplitude, record=False, settings=settings, progress=progress, **sine_options)
    lag = np.asarray(res.phase_lag)
    f45 = crossing_frequency(grid, lag)
    return SweepResult(
        frequency=np.array(grid),
        gain=np.asarray(res.gain),
        phase_lag=lag,
        phase_45deg_frequency=f45[()] if np.ndim(f45) == 0 else f45,
        amplitude=res.amplitude,
        steps_per_period=res.steps_per_period,
        cycles=res.cycles,
        bandwidth=res.bandwidth,
    )


# ---------------------------------------------------------------------------- hold
@dataclass(frozen=True)
class HoldResult:
    """Move to a target, hold, return (Figs. 21, 23). Arrays have shape ``batch + (2,)``: index 0
    without, index 1 with the holding-current reduction; scalars per batch element otherwise.

    Attributes
    ----------
    torque : float or ndarray
        Output torque at the target [N*m]
    holding_current : ndarray
        Motor current at the end of the hold [A], ``(..., 2)``
    holding_current_ratio : float or ndarray
        Reduced / unreduced holding current [-] (Eq. 18 predicts ``eta_p*eta_n``; the logic adds its margin)
    slip_current_ratio : float or ndarray
        Current at which the bar began to turn the rotor back / current on reaching the dead band [-]
    threshold_ratio : float or ndarray
        Backdrive / push threshold of the gear at the target torque [-] (``eta_p*eta_n`` for ``tau_b = 0``)
    eq18_ratio : ``eta_p*eta_n`` [-]
    energy : Energy or None
        Energy terms over the whole run, fields of shape ``(..., 2)`` [J] (``record=True``)
    hold_energy : Energy or None
        Energy terms over the hold window, fields of shape ``(..., 2)`` [J]
    dt : float
        Integration step [s]
    times : (move, hold, return, rest) durations [s]
    bandwidth : float
        Controller pole frequency f_c [Hz]
    series : Series or None
        Time series, shape ``batch + (2, N + 1)`` (``record=True``)
    """

    torque: np.ndarray | float
    holding_current: np.ndarray
    holding_current_ratio: np.ndarray | float
    slip_current_ratio: np.ndarray | float
    threshold_ratio: np.ndarray | float
    eq18_ratio: np.ndarray | float
    dt: float
    times: tuple[float, float, float, float]
    bandwidth: float
    energy: Energy | None = None
    hold_energy: Energy | None = None
    series: Series | None = None
    run: Run | None = None


def _hold_result(ctrl: BenchController, sl: slice, rows: _Rows, shape, run: Run | None, record: bool) -> HoldResult:
    """``shape`` is ``batch + (2,)``."""
    pf = rows.params
    i_end, slip = _hold_currents(ctrl, sl, shape)
    base = shape[:-1]
    T_b = (pf.k_out * rows.a_hold / pf.n).reshape(shape)[..., 0].ravel()
    pb = pf.take(np.arange(0, rows.size, 2))
    hp = push_threshold(T_b, pb.n, pb.eta_p, pb.eta_n, pb.tau_b)
    hm = backdrive_threshold(T_b, pb.n, pb.eta_p, pb.eta_n, pb.tau_b)
    k1, k2, k3, n_steps = rows.meta["k"]
    dt = rows.meta["dt"]
    e_all = e_hold = series = None
    if record:
        e_all = energy(run)
        e_hold = energy(run, k1, k2)
        e_all = _energy_shaped(Energy(**{f: getattr(e_all, f)[sl] for f in Energy.__dataclass_fields__}), shape)
        e_hold = _energy_shaped(Energy(**{f: getattr(e_hold, f)[sl] for f in Energy.__dataclass_fields__}), shape)
        series = _series(run, pf.V, shape, sl)
    return HoldResult(
        torque=_shaped(T_b, base),
        holding_current=i_end,
        holding_current_ratio=_shaped((i_end[..., 1] / i_end[..., 0]).ravel(), base),
        slip_current_ratio=_shaped(slip.ravel(), base),
        threshold_ratio=_shaped(hm / hp, base),
        eq18_ratio=_shaped(current_reduction_factor(pb.eta_p, pb.eta_n), base),
        dt=dt,
        times=(k1 * dt, (k2 - k1) * dt, (k3 - k2) * dt, (n_steps - k3) * dt),
        bandwidth=rows.meta["bandwidth"],
        energy=e_all,
        hold_energy=e_hold,
        series=series,
        run=run,
    )


def simulate_hold(
    params: ActuatorParams,
    torque=None,
    dt: float | None = None,
    duration: float | None = None,
    bandwidth: float | None = None,
    include_return: bool = True,
    record: bool = True,
    settings: SimulationSpec | None = None,
    progress=None,
    compiled: bool | None = None,
) -> HoldResult:
    """Move the output to the angle of ``torque`` (bar ends fixed), hold it, and return to zero,
    once without and once with the holding-current reduction, both in one batch.

    The controller is :class:`~asc_sizing.model._control.BenchController` with ``b = 0`` (I-PD),
    so the move ends without overshoot and the dead band is reached while pushing.

    Parameters
    ----------
    params : ActuatorParams
    torque : array_like, optional
        Output torque at the target [N*m]; the target angle is ``torque/k_out``. Default
        ``settings.hold_torque``.
    dt : float, optional
        Integration step [s]. Default ``settings.hold_dt``.
    duration : float, optional
        Total time [s]; scales the move, hold, return and rest times of ``settings`` together.
    bandwidth : float, optional
        Controller pole frequency f_c [Hz].
    include_return : bool
        Simulate the return to zero and the rest after it (``False``: stop at the end of the
        hold; the holding currents need no more).
    record : bool
        Keep the time series and energy terms.
    settings : SimulationSpec, optional
    progress : callable, optional
    compiled : bool, optional
        As in :func:`simulate_step`.

    Returns
    -------
    HoldResult
    """
    s = _settings(settings)
    dt = float(s.hold_dt if dt is None else dt)
    f_c = float(s.controller_bandwidth if bandwidth is None else bandwidth)
    times = _hold_timeline(s, include_return, duration)
    if dt <= 0 or np.any(times[:2] <= 0) or (include_return and times[2] <= 0) or f_c <= 0:
        raise ValueError("dt, bandwidth and the move, hold and return times must be positive")
    shape, pf, (T_target, red) = _hold_batch(params, s.hold_torque if torque is None else torque)
    rows = _hold_rows(pf, T_target, red > 0.5, s, dt, times, f_c)
    run, ctrl, sl = _run_rows([rows], rows.meta["k"][3], record, progress, compiled)
    return _hold_result(ctrl, sl["hold"], rows, shape, run, record)
