"""Bench scenarios against the paper (Table 4, Figs. 15, 16, Eq. 18) and the stuck band."""

from __future__ import annotations

import numpy as np
import pytest

from asc_sizing.model import (
    ActuatorParams,
    backdrive_threshold,
    push_threshold,
    simulate_hold,
    simulate_sine,
    simulate_step,
    sine_sweep,
)
from asc_sizing.model._integrator import State, discretize, integrate
from asc_sizing.schema.loader import load_config

BENCH_TORQUE_RATE = 1595.0  # Table 4, at 17 V [N*m/s]
BENCH_TORQUE = 665.0  # Table 4, at 40 A [N*m]


@pytest.fixture(scope="module")
def front() -> ActuatorParams:
    cfg, _, _ = load_config(None)
    return ActuatorParams.from_config(cfg, "front")


def test_paper_parameters_give_the_bench_torque_rate_within_5_percent(front):
    res = simulate_step(front, 17.0, record=False)
    assert abs(res.torque_rate_max / BENCH_TORQUE_RATE - 1.0) < 0.05
    # the torque rate is bounded by the no-load speed V/K_e against the bar
    no_load = front.k_out * 17.0 / (front.n * front.K_e)
    assert 0.97 * no_load < res.torque_rate_max < no_load
    # the rotor stalls at the current limit, a little above the quasi-static torque (overshoot)
    assert res.at_current_limit
    assert 1.0 < res.torque_final / res.torque_static_limit < 1.05


def test_torque_rate_grows_linearly_with_voltage_fig15(front):
    V = np.array([8.0, 11.0, 14.0, 17.0, 20.0])
    rate = np.asarray(simulate_step(front, V, duration=0.3, record=False).torque_rate_max)
    slope, offset = np.polyfit(V, rate, 1)
    assert abs(offset) < 0.02 * rate[3]
    np.testing.assert_allclose(rate, slope * V + offset, rtol=0.01)


def _calibrate(front, field: str, grid: np.ndarray) -> tuple[float, np.ndarray]:
    """The value of ``field`` at which the 17.5 V step stalls at Table 4's 665 N*m, interpolated
    on one batch over ``grid`` (0.5 ms steps, converged to 0.1 %), and the torques on the grid."""
    res = simulate_step(front.replace(**{field: grid}), 17.5, dt=5e-4, duration=2.0, record=False)
    assert np.all(res.at_current_limit)
    T = res.torque_final
    order = np.argsort(T)
    return float(np.interp(BENCH_TORQUE, T[order], grid[order])), T


def test_loss_constant_for_the_bench_torque_and_what_it_costs_in_torque_rate(front):
    """Derive (not assume) the tau_b, or else the eta_p, that gives Table 4's 665 N*m at 40 A, and
    check what each does to the torque rate. Stated results: docs/paper-reproduction.md."""
    grid = np.linspace(1.10, 1.25, 16)
    tau_b, T = _calibrate(front, "tau_b", grid)
    # locally the stalled torque falls by n per N*m of tau_b, as in the quasi-static Eq. (28)
    np.testing.assert_allclose(np.diff(T) / np.diff(grid), -float(front.n), rtol=1e-3)
    # the rotor arrives at the stall with kinetic energy and winds the bars further than the
    # quasi-static tau_b = eta_p*K_t*I - T/n (1.055 N*m) says, so the model needs a larger loss
    quasi_static = 0.73 * 0.15 * 40.0 - BENCH_TORQUE / 200.0
    assert quasi_static == pytest.approx(1.055, abs=1e-12)
    assert tau_b > quasi_static + 0.1
    assert tau_b == pytest.approx(1.171, abs=1e-3)  # the docs' figure
    res = simulate_step(front.replace(tau_b=tau_b), [17.0, 17.5], dt=5e-4, duration=2.0, record=False)
    assert res.torque_final[1] == pytest.approx(BENCH_TORQUE, rel=1e-4)  # the interpolation closes
    # a constant loss that large also slows the rotor: 20 % below the bench torque rate
    assert res.torque_rate_max[0] == pytest.approx(1273.9, rel=1e-3)  # regression golden (docs: 1274)
    # a lower forward efficiency with tau_b = 0 reaches both bench figures
    eta_p, T = _calibrate(front, "eta_p", np.linspace(0.52, 0.56, 9))
    assert np.all(np.diff(T) > 0)
    assert eta_p < (BENCH_TORQUE / 200.0) / (0.15 * 40.0)  # below the quasi-static 0.554, same reason
    assert eta_p == pytest.approx(0.5374, abs=5e-4)  # the docs' figure
    res = simulate_step(front.replace(eta_p=eta_p), [17.0, 17.5], dt=5e-4, duration=2.0, record=False)
    assert res.torque_final[1] == pytest.approx(BENCH_TORQUE, rel=1e-4)
    assert abs(res.torque_rate_max[0] / BENCH_TORQUE_RATE - 1.0) < 0.03


class _ConstantCurrent:
    def __init__(self, i_star, V):
        self.i_star, self.V = i_star, V

    def command(self, k, state):
        return self.i_star, self.V

    def observe(self, k, state, u, turning):
        pass


def test_stuck_band_holds_inside_and_turns_outside(front):
    """Bar preloaded to 400 N*m, rotor at rest, motor current held constant."""
    T0, tau_b = 400.0, 0.3
    p = front.replace(tau_b=tau_b)
    hp = push_threshold(T0, p.n, p.eta_p, p.eta_n, tau_b) / p.K_t
    hm = backdrive_threshold(T0, p.n, p.eta_p, p.eta_n, tau_b) / p.K_t
    currents = np.array([hm * 0.99, hm * 1.001, 0.5 * (hm + hp), hp * 0.999, hp * 1.01])
    pf = p.replace(K_t=np.full(currents.size, p.K_t)).flat()
    kappa = pf.k_out / pf.n**2
    q0 = np.full(currents.size, T0 / p.n)
    run = integrate(
        pf,
        discretize(pf, np.full(currents.size, 1e-3)),
        _ConstantCurrent(currents, np.full(currents.size, p.V)),
        300,
        state=State(currents.copy(), np.zeros(currents.size), q0.copy(), kappa),
    )
    T_end = p.n * run.final.q
    assert np.all(T_end[1:4] == T0)  # inside the band: not a bit of motion
    assert T_end[0] < T0 - 1.0  # below the backdrive threshold the bar turns the rotor back
    assert T_end[4] > T0 + 1.0  # above the push threshold the motor turns the bar
    assert not run.record.turning[:, 1:4].any()


def test_batch_equals_single_runs(front):
    K_t = np.array([0.14, 0.15, 0.16])
    batch = simulate_step(front.replace(K_t=K_t), record=False)
    for j, k in enumerate(K_t):
        single = simulate_step(front.replace(K_t=float(k)), record=False, duration=batch.duration)
        assert batch.torque_rate_max[j] == pytest.approx(single.torque_rate_max, rel=1e-12)
        assert batch.torque_final[j] == pytest.approx(single.torque_final, rel=1e-12)


def test_series_columns_and_phase_currents(front):
    res = simulate_step(front, duration=0.2)
    s = res.series
    assert s.t.shape == s.output_torque.shape == (101,)
    amplitude = np.sqrt((s.I_uv**2 + s.I_vw**2 + s.I_wu**2) / 1.5)
    np.testing.assert_allclose(amplitude, 2.0 / 3.0 * np.abs(s.motor_current), rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(s.I_uv + s.I_vw + s.I_wu, 0.0, atol=1e-9)
    np.testing.assert_allclose(s.output_torque, front.k_out * s.output_angle, rtol=1e-12)
    np.testing.assert_allclose(s.supply_current * s.supply_voltage, s.electrical_power, rtol=1e-12)


def test_series_rows_describe_one_instant(front):
    """Every column of a row is at its time: at rest (t = 0, every current 0) no power is drawn,
    and the power is the drive voltage applied from t times the current at t. Integrated over the
    run (trapezoid rule), it gives the exact electrical energy of the summary to within the
    error of the rule."""
    res = simulate_step(front, duration=0.2, dt=2e-5)
    s = res.series
    assert s.motor_current[0] == s.I_uv[0] == s.I_vw[0] == s.I_wu[0] == 0.0
    assert s.electrical_power[0] == 0.0 and s.supply_current[0] == 0.0
    np.testing.assert_allclose(s.electrical_power, s.drive_voltage * s.motor_current, rtol=1e-12)
    e_rule = float(np.sum(0.5 * (s.electrical_power[1:] + s.electrical_power[:-1]) * np.diff(s.t)))
    assert e_rule == pytest.approx(float(np.ravel(res.energy.electrical)[0]), rel=0.01)


def test_hold_reduction_finds_the_backdrive_threshold_eq18(front):
    cfg, _, _ = load_config(None)
    margin = cfg.simulation.hold_margin
    for tau_b in (0.0, 0.4):
        res = simulate_hold(front.replace(tau_b=tau_b), include_return=False, record=False)
        assert res.slip_current_ratio == pytest.approx(res.threshold_ratio, rel=0.015)
        assert res.holding_current_ratio == pytest.approx(res.slip_current_ratio * (1 + margin), rel=0.015)
        # without reduction the current stays at the push level reached on the way in
        hp = push_threshold(res.torque, front.n, front.eta_p, front.eta_n, tau_b) / front.K_t
        assert 0.95 * hp < res.holding_current[0] <= hp
    assert res.eq18_ratio == pytest.approx(front.eta_p * front.eta_n)


def test_hold_energy_with_and_without_reduction(front):
    res = simulate_hold(front)
    assert res.hold_energy.electrical[1] < 0.4 * res.hold_energy.electrical[0]
    assert res.energy.electrical[1] < res.energy.electrical[0]
    assert np.all(res.energy.regenerated > 0.0)
    # on the return the bar drives the motor: power flows back
    assert res.series.electrical_power.min() < 0.0


def test_sine_small_amplitude_matches_the_linear_closed_loop(front):
    """Lossless gear, 20 N*m: no limit is reached and the loop is linear, so the response is the
    closed loop (K_p*s + K_i)/(J*(s + omega_c)**3) of the PID design."""
    p = front.replace(eta_p=1.0, eta_n=1.0)
    f = np.array([0.5, 2.0, 4.0])
    res = simulate_sine(p, f, amplitude=20.0, steps_per_period=1600, record=False)
    w_c = 2 * np.pi * 5.0
    J, kappa = p.J, p.k_out / p.n**2
    K_p, K_i = 3 * J * w_c**2 - kappa, J * w_c**3
    s = 2j * np.pi * f
    H = (K_p * s + K_i) / (J * (s + w_c) ** 3)
    np.testing.assert_allclose(res.gain, np.abs(H), rtol=5e-3)
    np.testing.assert_allclose(res.phase_lag, -np.degrees(np.angle(H)), atol=0.3)


def test_sine_45deg_frequency_converges_in_the_step(front):
    grid = np.array([2.2, 2.6, 3.0, 3.4])
    coarse = sine_sweep(front, grid, steps_per_period=400)
    fine = sine_sweep(front, grid, steps_per_period=800)
    assert coarse.phase_45deg_frequency == pytest.approx(fine.phase_45deg_frequency, rel=0.01)
    # the lag rises with frequency once the voltage limits the torque rate
    assert np.all(np.diff(fine.phase_lag) > 0)


def test_run_lengths_of_asc_simulate(front):
    from types import SimpleNamespace

    from asc_sizing.model import SimulationSpec
    from asc_sizing.model.scenarios import (
        default_step_duration,
        hold_run_length,
        recorded_frequencies,
        sine_cycles_for_duration,
        step_run_length,
    )

    s = SimulationSpec()
    assert step_run_length(front, 17.0, settings=s) == (default_step_duration(front, 17.0), s.step_dt)
    assert step_run_length(front, 17.0, 0.4, 1e-3, s) == (0.4, 1e-3)
    # periods: duration x the lowest frequency (sweep or recorded), at least two
    assert sine_cycles_for_duration(None, [1.0, 2.0]) is None
    assert sine_cycles_for_duration(10.0, [0.5, 2.0]) == 5
    assert sine_cycles_for_duration(10.0, [0.5, 2.0], [0.3]) == 3
    assert sine_cycles_for_duration(1.0, [0.5, 2.0]) == 2
    sweep = SimpleNamespace(phase_45deg_frequency=np.array([2.8]))
    assert recorded_frequencies([1.0, 3.0], sweep) == [1.0, 3.0]
    assert recorded_frequencies(None, sweep) == [2.8]
    assert recorded_frequencies(None, SimpleNamespace(phase_45deg_frequency=np.array([np.nan]))) == []
    total = s.hold_move_time + s.hold_time + s.hold_return_time + s.hold_rest_time
    assert hold_run_length(s) == total and hold_run_length(s, 1.5) == 1.5
