"""Model checks for the requirement sheet (``asc size``): the transient model's torque rate,
torque at the current limit, 45-degree response frequency and holding-current ratio.

All four come from one batch run of both axles (voltage steps, a sine sweep and the hold
scenario share the run, :func:`model_results`), so the default ``asc size`` stays fast.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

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
from asc_sizing.model.params import ActuatorParams
from asc_sizing.model.spec import SimulationSpec
from asc_sizing.sheet import Check, Requirement, ge_word


@dataclass(frozen=True)
class ModelResults:
    """Figures of the sheet's model checks for one or more actuators (arrays over ``axles``).

    Attributes
    ----------
    axles : the actuators, in order
    test_voltage, supply_voltage : [V]
    torque_rate : largest torque rate of a step at the test voltage [N*m/s]
    torque : torque at the end of a step at the supply voltage [N*m]
    at_current_limit : that step ended stalled at the current limit
    torque_static : ``n*(eta_p*K_t*I_max - tau_b)`` [N*m]
    phase_45deg_frequency : [Hz] (NaN: no crossing in the swept range)
    holding_current : without / with reduction [A], shape (axles, 2)
    holding_current_ratio, slip_current_ratio, eq18_ratio : [-]
    hold_torque : [N*m]
    n_steps : steps of the shared run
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
    hold_torque: float
    sine_amplitude: float
    bandwidth: float
    n_steps: int
    step_dt: np.ndarray
    hold_dt: float


def model_results(params: ActuatorParams, axles: tuple[str, ...], settings: SimulationSpec) -> ModelResults:
    """Run the sheet's scenarios for a flat batch ``params`` (one entry per axle) in one batch.

    The run has ``sine_cycles * sine_steps_per_period`` steps. Each voltage-step row takes
    1.3 times its estimated stall time over them (``settings.step_duration`` when set), each hold
    row its move and hold time (no return), each sine row ``sine_cycles`` periods.
    """
    s = settings
    pf = params.flat()
    na = pf.K_t.shape[0]
    M, cycles = s.sine_steps_per_period, s.sine_cycles
    n_steps = M * cycles
    # voltage steps: test voltage (torque rate), supply voltage (torque at the current limit)
    p_step = ActuatorParams.stack([pf, pf])
    V = np.concatenate([pf.V_test, pf.V])
    duration = 1.3 * _stall_time(p_step, V) if s.step_duration is None else np.full(V.shape, s.step_duration)
    step = _step_rows(p_step, V, np.maximum(duration, 0.1) / n_steps)
    # sine sweep
    grid = np.asarray(sweep_grid(pf, s))  # (na, F)
    p_sine = pf.reshape((na, 1)).broadcast(grid.shape).reshape(grid.size)
    sine = _sine_rows(p_sine, grid.ravel(), s.sine_amplitude, M, cycles, s.controller_bandwidth)
    # hold without and with reduction, up to the end of the hold
    times = _hold_timeline(s, include_return=False, duration=None)
    shape_h, p_hold, (T_target, red) = _hold_batch(pf, s.hold_torque)
    hold = _hold_rows(p_hold, T_target, red > 0.5, s, float(times[:2].sum() / n_steps), times, s.controller_bandwidth)
    run, ctrl, sl = _run_rows([step, sine, hold], n_steps, record=False)

    kn = p_step.k_out / p_step.n
    fin = run.final
    st = sl["step"]
    rate = (kn * ctrl.omega_max[st])[:na]
    torque = (p_step.n * fin.q[st])[na:]
    settled = fin.omega[st][na:] == 0.0
    at_limit = settled & (np.abs(fin.i[st][na:]) >= pf.I_max * (1.0 - 1e-9))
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
        torque_static=pf.n * (pf.eta_p * pf.K_t * pf.I_max - pf.tau_b),
        phase_45deg_frequency=np.atleast_1d(f45),
        holding_current=np.atleast_2d(i_hold),
        holding_current_ratio=np.atleast_1d((i_hold[..., 1] / i_hold[..., 0]).ravel()),
        slip_current_ratio=np.atleast_1d(slip.ravel()),
        eq18_ratio=np.atleast_1d(p_eq18.eta_p * p_eq18.eta_n),
        hold_torque=float(s.hold_torque),
        sine_amplitude=float(s.sine_amplitude),
        bandwidth=float(s.controller_bandwidth),
        n_steps=n_steps,
        step_dt=np.asarray(step.dt),
        hold_dt=float(hold.meta["dt"]),
    )


def config_model_results(cfg) -> ModelResults:
    """Model results of both axles of ``cfg`` in one batch (what :func:`model_checks` judges).

    The sheet builder calls this once per config and hands the result to each axle's
    :func:`model_checks`.
    """
    from asc_sizing.spec.models import AXLES

    settings = getattr(cfg, "simulation", None) or SimulationSpec()
    params = ActuatorParams.stack([ActuatorParams.from_config(cfg, a) for a in AXLES])
    return model_results(params, AXLES, settings)


def _g(x: float) -> str:
    return "n/a" if x is None or not math.isfinite(x) else f"{x:.4g}"


def model_checks(
    cfg, axle: str, requirements: dict[str, Requirement], results: ModelResults | None = None
) -> list[Check]:
    """The transient model's checks of one actuator for the requirement sheet.

    ``requirements`` maps requirement ids to rows; ``"torque"`` [N*m] and ``"torque_rate"``
    [N*m/s] are used (their effective ``value``). ``results`` is the batch of both axles from
    :func:`config_model_results`; without it the batch is run here.

    Returns
    -------
    list of Check
        ``torque_rate_model`` and ``torque_model`` (required), ``response_45deg`` and
        ``holding_current_ratio`` (info).
    """
    res = results if results is not None else config_model_results(cfg)
    j = res.axles.index(axle)
    checks: list[Check] = []
    rate_req = requirements["torque_rate"].value
    rate = float(res.torque_rate[j])
    checks.append(
        Check(
            id="torque_rate_model",
            passed=rate >= rate_req,
            value=rate,
            limit=rate_req,
            unit="N*m/s",
            detail=f"transient model, {_g(res.test_voltage[j])} V step with both bar ends fixed (Fig. 15): largest "
            f"k_out*omega/n = {_g(rate)} N*m/s {ge_word(rate >= rate_req)} torque-rate requirement "
            f"{_g(rate_req)} N*m/s",
        )
    )
    T_req = requirements["torque"].value
    T = float(res.torque[j])
    where = (
        "stalled at the current limit"
        if bool(res.at_current_limit[j])
        else "did not stall at the current limit (the supply voltage limits the current)"
    )
    checks.append(
        Check(
            id="torque_model",
            passed=T >= T_req,
            value=T,
            limit=T_req,
            unit="N*m",
            detail=f"transient model, {_g(res.supply_voltage[j])} V step, {where}: output torque {_g(T)} N*m "
            f"{ge_word(T >= T_req)} "
            f"torque requirement {_g(T_req)} N*m (quasi-static n*(eta_p*K_t*I_max - tau_b) = "
            f"{_g(res.torque_static[j])} N*m)",
        )
    )
    f45 = float(res.phase_45deg_frequency[j])
    checks.append(
        Check(
            id="response_45deg",
            passed=None,
            value=f45 if math.isfinite(f45) else None,
            limit=None,
            unit="Hz",
            detail=f"transient model, +/-{_g(res.sine_amplitude)} N*m sine through the PID angle controller "
            f"(poles at {_g(res.bandwidth)} Hz), voltage and current limits active (Fig. 16): the torque lags "
            + (f"45 deg at {_g(f45)} Hz" if math.isfinite(f45) else "45 deg outside the swept frequency range"),
            level="info",
        )
    )
    i0, i1 = (float(x) for x in res.holding_current[j])
    ratio = float(res.holding_current_ratio[j])
    checks.append(
        Check(
            id="holding_current_ratio",
            passed=None,
            value=ratio if math.isfinite(ratio) else None,
            limit=None,
            unit="-",
            detail=f"transient model, holding {_g(res.hold_torque)} N*m: {_g(i0)} A without and {_g(i1)} A with the "
            f"current reduction (Sec. 3.5), ratio {_g(ratio)}; the bar began to slip at "
            f"{_g(res.slip_current_ratio[j])} of the holding current, Eq. (18) gives eta_p*eta_n = "
            f"{_g(res.eq18_ratio[j])}",
            level="info",
        )
    )
    return checks
