"""The transient model's figures for the requirement sheet, from one batch run of both axles.

Torque rate, torque at the current limit, 45-degree response frequency and holding-current
ratio: voltage steps, a sine sweep and the hold scenario share one run (:func:`model_results`),
so the default ``asc size`` stays fast. The sheet layer judges them; this module knows
nothing of the sheet.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.engine.holding import current_reduction_factor
from asc_sizing.gear import output_torque_from_motor
from asc_sizing.model._bench import (
    _hold_batch,
    _hold_currents,
    _hold_rows,
    _hold_timeline,
    _phase_lag,
    _run_rows,
    _sine_fourier,
    _sine_rows,
    _stall_time,
    _step_rows,
    crossing_frequency,
    sweep_grid,
)
from asc_sizing.model.params import _NAMES, ActuatorParams
from asc_sizing.schema.simulation import SimulationSpec

STEP_CHUNK = 4096  # parameter sets per integrator call of :func:`step_figures` (larger batches run slower: cache)


@dataclass(frozen=True)
class ModelResults:
    """Figures of the sheet's model checks for one or more actuators (arrays over ``axles``).

    Attributes
    ----------
    axles : float
        The actuators, in order
    test_voltage : float
        [V]
    supply_voltage : float
        [V]
    torque_rate : float
        Largest torque rate of a step at the test voltage [N*m/s]
    torque : float
        Torque at the end of a step at the supply voltage [N*m]
    at_current_limit : float
        That step ended stalled at the current limit
    torque_static : ``n*(eta_p*K_t*I_max - tau_b)`` [N*m]
    phase_45deg_frequency : float
        [Hz] (NaN: no crossing in the swept range)
    holding_current : float
        Without / with reduction [A], shape (axles, 2)
    holding_current_ratio : float
        [-]
    slip_current_ratio : float
        [-]
    eq18_ratio : float
        [-]
    hold_torque, sine_amplitude : numpy.ndarray
        Hold target and sine amplitude of each axle [N*m]
    n_steps : float
        Steps of the shared run
    """

    axles: tuple[str, ...]
    test_voltage: np.ndarray
    supply_voltage: np.ndarray
    torque_rate: np.ndarray
    torque: np.ndarray
    at_current_limit: np.ndarray
    torque_static: np.ndarray
    phase_45deg_frequency: np.ndarray
    holding_current: np.ndarray
    holding_current_ratio: np.ndarray
    slip_current_ratio: np.ndarray
    eq18_ratio: np.ndarray
    hold_torque: np.ndarray
    sine_amplitude: np.ndarray
    bandwidth: float
    n_steps: int
    step_dt: np.ndarray
    hold_dt: float


def model_results(
    params: ActuatorParams,
    axles: tuple[str, ...],
    settings: SimulationSpec,
    hold_torque=None,
    sine_amplitude=None,
    compiled: bool | None = None,
) -> ModelResults:
    """Run the sheet's scenarios for a flat batch ``params`` (one entry per axle) in one batch.

    The run has ``sine_cycles * sine_steps_per_period`` steps. Each voltage-step row takes
    1.3 times its estimated stall time over them (``settings.step_duration`` when set), each hold
    row its move and hold time (no return), each sine row ``sine_cycles`` periods.
    ``hold_torque`` and ``sine_amplitude`` [N*m] (one per axle) replace the settings' values.
    ``compiled`` chooses the kernel (:func:`asc_sizing.model._advance.advance`; the same numbers).
    """
    s = settings
    pf = params.flat()
    na = pf.K_t.shape[0]
    M, cycles = s.sine_steps_per_period, s.sine_cycles
    n_steps = M * cycles
    step = _voltage_steps(pf, s, n_steps)
    # sine sweep
    grid = np.asarray(sweep_grid(pf, s))  # (na, F)
    p_sine = pf.reshape((na, 1)).broadcast(grid.shape).reshape(grid.size)
    A = np.broadcast_to(np.asarray(s.sine_amplitude if sine_amplitude is None else sine_amplitude, float), (na,))
    T_hold = np.broadcast_to(np.asarray(s.hold_torque if hold_torque is None else hold_torque, float), (na,))
    A_rows = np.broadcast_to(A[:, None], grid.shape).ravel()
    sine = _sine_rows(p_sine, grid.ravel(), A_rows, M, cycles, s.controller_bandwidth)
    # hold without and with reduction, up to the end of the hold
    times = _hold_timeline(s, include_return=False, duration=None)
    shape_h, p_hold, (T_target, red) = _hold_batch(pf, T_hold)
    hold = _hold_rows(p_hold, T_target, red > 0.5, s, float(times[:2].sum() / n_steps), times, s.controller_bandwidth)
    run, ctrl, sl = _run_rows([step, sine, hold], n_steps, record=False, compiled=compiled)

    rate, torque, at_limit = _step_outputs(run, ctrl, sl["step"], step.params, na)
    lag = _phase_lag(*_sine_fourier(ctrl, sl["sine"], M)).reshape(grid.shape)
    f45 = crossing_frequency(grid, lag)
    i_hold, slip = _hold_currents(ctrl, sl["hold"], shape_h)
    p_eq18 = p_hold.take(np.arange(0, hold.size, 2))
    return ModelResults(
        axles=tuple(axles),
        test_voltage=np.asarray(pf.V_test),
        supply_voltage=np.asarray(pf.V),
        torque_rate=rate,
        torque=torque,
        at_current_limit=at_limit,
        torque_static=output_torque_from_motor(pf.K_t * pf.I_max, pf.n, pf.eta_p, pf.tau_b),
        phase_45deg_frequency=np.atleast_1d(f45),
        holding_current=np.atleast_2d(i_hold),
        holding_current_ratio=np.atleast_1d((i_hold[..., 1] / i_hold[..., 0]).ravel()),
        slip_current_ratio=np.atleast_1d(slip.ravel()),
        eq18_ratio=np.atleast_1d(current_reduction_factor(p_eq18.eta_p, p_eq18.eta_n)),
        hold_torque=np.array(T_hold),
        sine_amplitude=np.array(A),
        bandwidth=float(s.controller_bandwidth),
        n_steps=n_steps,
        step_dt=np.asarray(step.dt),
        hold_dt=float(hold.meta["dt"]),
    )


def _voltage_steps(pf: ActuatorParams, s: SimulationSpec, n_steps: int):
    """The voltage-step rows of the flat batch ``pf`` (``na`` sets): a step at the test voltage
    (torque rate), then one at the supply voltage (torque at the current limit), each over
    ``n_steps`` steps of 1.3 times its estimated stall time (``s.step_duration`` when set)."""
    p_step = ActuatorParams.stack([pf, pf])
    V = np.concatenate([pf.V_test, pf.V])
    duration = 1.3 * _stall_time(p_step, V) if s.step_duration is None else np.full(V.shape, s.step_duration)
    return _step_rows(p_step, V, np.maximum(duration, 0.1) / n_steps)


def _step_outputs(run, ctrl, st: slice, p_step: ActuatorParams, na: int):
    """Torque rate [N*m/s] of the test-voltage steps, output torque [N*m] at the end of the
    supply-voltage steps and whether those ended stalled at the current limit."""
    fin = run.final
    rate = (p_step.k_out / p_step.n * ctrl.omega_max[st])[:na]
    torque = (p_step.n * fin.q[st])[na:]
    settled = fin.omega[st][na:] == 0.0
    at_limit = settled & (np.abs(fin.i[st][na:]) >= p_step.I_max[na:] * (1.0 - 1e-9))
    return rate, torque, at_limit


@dataclass(frozen=True)
class StepFigures:
    """The voltage-step figures of :func:`step_figures`, one entry per parameter set.

    Attributes
    ----------
    torque_rate : numpy.ndarray
        Largest torque rate of the step at the test voltage [N*m/s]
    torque : numpy.ndarray
        Output torque at the end of the step at the supply voltage [N*m]
    at_current_limit : numpy.ndarray
        That step ended stalled at the current limit
    """

    torque_rate: np.ndarray
    torque: np.ndarray
    at_current_limit: np.ndarray


def step_figures(params: ActuatorParams, settings: SimulationSpec) -> StepFigures:
    """The voltage-step figures of each parameter set of the batch ``params``: the rows, step
    lengths and step count of :func:`model_results`, without its sine and hold rows.

    Each distinct parameter set runs once, in integrator calls of :data:`STEP_CHUNK` sets.
    """
    pf = params.flat()
    table = np.stack([np.asarray(getattr(pf, name), float) for name in _NAMES], axis=1)
    uniq, inv = np.unique(table, axis=0, return_inverse=True)
    inv = inv.ravel()
    n_steps = settings.sine_steps_per_period * settings.sine_cycles
    out = [np.empty(uniq.shape[0]), np.empty(uniq.shape[0]), np.empty(uniq.shape[0], bool)]
    for start in range(0, uniq.shape[0], STEP_CHUNK):
        block = uniq[start : start + STEP_CHUNK]
        p = ActuatorParams._derived(**{name: np.ascontiguousarray(block[:, i]) for i, name in enumerate(_NAMES)})
        step = _voltage_steps(p, settings, n_steps)
        run, ctrl, sl = _run_rows([step], n_steps, record=False)
        for x, y in zip(out, _step_outputs(run, ctrl, sl["step"], step.params, block.shape[0])):
            x[start : start + block.shape[0]] = y
    return StepFigures(*(x[inv] for x in out))


def config_model_results(cfg, hold_torque=None, sine_amplitude=None) -> ModelResults:
    """Model results of the actuators of ``cfg`` (front, rear or both) in one batch (what the
    sheet's model checks judge).

    The sheet builder calls this once per config and hands the result to each axle's checks.
    """
    settings = getattr(cfg, "simulation", None) or SimulationSpec()
    axles = cfg.axles
    params = ActuatorParams.stack([ActuatorParams.from_config(cfg, a) for a in axles])
    return model_results(params, axles, settings, hold_torque, sine_amplitude)
