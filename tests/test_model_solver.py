"""The fixed-step integrator: against solve_ivp on Eqs. (20)-(27), step convergence, energy balance."""

from __future__ import annotations

import numpy as np
import pytest

from asc_sizing.model import (
    ActuatorParams,
    commutated_currents,
    commutated_voltages,
    expm,
    push_threshold,
    quadrature_voltage,
    rotor_frame_currents,
    simulate_hold,
    simulate_step,
    three_phase_derivatives,
    torque_loss,
    turning_threshold,
)
from asc_sizing.model._control import VoltageStep
from asc_sizing.model._integrator import State, discretize, gramian, integrate, step_energies
from asc_sizing.schema.loader import load_config


def solve_ivp(*args, **kwargs):
    """``scipy.integrate.solve_ivp``, imported on first use so that collecting the tests stays light."""
    from scipy.integrate import solve_ivp as solve

    return solve(*args, **kwargs)


def scipy_expm(m):
    """``scipy.linalg.expm``, imported on first use."""
    from scipy.linalg import expm as scipy_expm

    return scipy_expm(m)


@pytest.fixture(scope="module")
def front() -> ActuatorParams:
    cfg, _, _ = load_config(None)
    return ActuatorParams.from_config(cfg, "front")


@pytest.fixture(scope="module")
def both() -> ActuatorParams:
    cfg, _, _ = load_config(None)
    return ActuatorParams.stack([ActuatorParams.from_config(cfg, a) for a in ("front", "rear")])


def test_expm_matches_scipy():
    rng = np.random.default_rng(3)
    M = rng.standard_normal((6, 5, 5)) * np.array([0.1, 1.0, 3.0, 10.0, 30.0, 100.0])[:, None, None]
    ours = expm(M)
    ref = np.array([scipy_expm(m) for m in M])
    np.testing.assert_allclose(ours, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())


def test_gramian_matches_van_loan():
    """Reference: Van Loan's block exponential, ``expm(h*[[-F.T, C], [0, F]]) = [[., G], [0, E]]``
    gives ``integral_0^h expm(F.T*s) C expm(F*s) ds = E.T @ G`` with one (scipy) ``expm`` call.
    Measured agreement 5e-13 relative per entry; asserted to 1e-11."""
    F = np.array([[[-2990.0, -1500.0, 1e4, 0.0], [765.0, 0.0, 0.0, -5102.0], [0, 0, 0, 0], [0, 0, 0, 0.0]]])
    C = np.diag([1.0, 0.0, 0.0, 0.0])
    h = 0.002
    W = gramian(F, C, np.array([h]))[0]
    M = np.zeros((8, 8))
    M[:4, :4], M[:4, 4:], M[4:, 4:] = -F[0].T, C, F[0]
    E = scipy_expm(M * h)
    ref = E[4:, 4:].T @ E[:4, 4:]
    np.testing.assert_allclose(W, ref, rtol=1e-11, atol=1e-13 * np.abs(ref).max())


def test_agrees_with_solve_ivp_on_the_three_phase_equations(front):
    """No mode switching: the rotor turns forward throughout and the current stays below the
    limit (10 V < R*I_max). Reference: Eqs. (20)-(27) in phase coordinates, LSODA, rtol 1e-10."""
    p = front.replace(tau_b=0.3)
    V, i0, w0, th0, dt, t_end = 10.0, 10.0, 30.0, 5.0, 0.002, 0.3

    def rhs(t, y):
        I, w, th = y[0:3], y[3], y[4]
        i_q, _ = rotor_frame_currents(I[0], I[1], I[2], th, p.p)
        Vk = commutated_voltages(V, quadrature_voltage(p.p, w, p.L, i_q), th, p.p)
        tau_w = push_threshold(p.k_out * th / p.n, p.n, p.eta_p, p.eta_n, p.tau_b)
        dI, dw, dth = three_phase_derivatives(I, w, th, Vk, -tau_w, p.R_total, p.L, p.K_t, p.K_e, p.p, p.J, p.D)
        return np.concatenate([dI, [dw, dth]])

    n = int(round(t_end / dt))
    ts = np.arange(n + 1) * dt
    y0 = np.concatenate([commutated_currents(i0, th0, p.p), [w0, th0]])
    sol = solve_ivp(rhs, (0.0, ts[-1]), y0, method="LSODA", t_eval=ts, rtol=1e-10, atol=1e-10)
    assert sol.status == 0
    pf = p.flat()
    kappa = pf.k_out / pf.n**2
    run = integrate(
        pf,
        discretize(pf, np.array([dt])),
        VoltageStep(pf.I_max, np.array([V])),
        n,
        state=State(np.array([i0]), np.array([w0]), kappa * th0, kappa),
    )
    assert run.record.turning.all() and np.all(run.record.i < pf.I_max)
    T_ref = p.k_out / p.n * sol.y[4]
    T_fs = p.k_out / p.n * run.record.theta[:, 0]
    rate_ref = p.k_out / p.n * sol.y[3]
    rate_fs = p.k_out / p.n * run.record.omega[:, 0]
    i_ref = rotor_frame_currents(sol.y[0], sol.y[1], sol.y[2], sol.y[4], p.p)[0]
    # the step is exact on this path (one gear branch, no limit): what remains is LSODA's error at
    # rtol 1e-10 (measured 7e-13 on the torque, 8e-11 on the current), asserted to 1e-9
    assert np.max(np.abs(T_fs - T_ref)) < 1e-9 * T_ref.max()
    assert rate_fs.max() == pytest.approx(rate_ref.max(), rel=1e-9)
    assert T_fs[-1] == pytest.approx(T_ref[-1], rel=1e-9)
    assert np.max(np.abs(run.record.i[:, 0] - i_ref)) < 1e-9 * np.abs(i_ref).max()


@pytest.mark.slow  # an accuracy study at a tenth of the default step (or two step sizes)
def test_halving_the_default_step_changes_rate_and_torque_by_less_than_half_a_percent(both):
    V = np.array([17.0, 17.0])
    coarse = simulate_step(both, V, duration=3.6, record=False)
    fine = simulate_step(both, V, duration=3.6, dt=coarse.dt / 2, record=False)
    assert np.all(coarse.settled) and np.all(fine.settled)
    np.testing.assert_allclose(coarse.torque_rate_max, fine.torque_rate_max, rtol=5e-3)
    np.testing.assert_allclose(coarse.torque_final, fine.torque_final, rtol=5e-3)


def _gear_loss_from_eq30_31(run):
    """Gear loss of a recorded run from Table 5 (corrected signs), independent of the stepping:
    the loss power ``delta_tau*omega`` with ``delta_tau`` from Eqs. (30)-(31) at the wave-generator
    torque the gear transmits, integrated by the trapezoidal rule over the samples, plus the
    kinetic energy a stopping rotor leaves in the stuck band."""
    rec, p = run.record, run.params
    q, w = rec.q, rec.omega
    direction = np.sign(w)
    tau_w = turning_threshold(q, direction, p.eta_p, p.eta_n, p.tau_b)
    power = torque_loss(tau_w, w, p.eta_p, p.eta_n, p.tau_b) * w
    dt = run.disc.dt
    return (0.5 * (power[1:] + power[:-1]) * dt).sum(axis=0) + rec.stick_loss.sum(axis=0)


# tau_b = 0.6 (the gear-loss branch) in the default tier; the loss-free case in the slow tier
@pytest.mark.parametrize("tau_b", [pytest.param(0.0, marks=pytest.mark.slow), 0.6])
def test_energy_balance_voltage_step(front, tau_b):
    res = simulate_step(front.replace(tau_b=tau_b), [11.0, 17.0], dt=2e-4)
    e = res.energy
    gear = _gear_loss_from_eq30_31(res.run)
    balance = e.copper + gear + e.d_spring + e.d_kinetic + e.d_magnetic + e.viscous
    # the trapezoidal rule at 0.2 ms against the exact quadratic forms: measured 4e-7 on the gear
    # loss and 3e-8 on the balance
    np.testing.assert_allclose(gear, e.gear, rtol=2e-6)
    np.testing.assert_allclose(balance, e.electrical, rtol=2e-7)
    # the exact bookkeeping closes to rounding
    np.testing.assert_allclose(e.residual, 0.0, atol=1e-9 * np.max(e.electrical))
    assert np.all(e.gear > 0) and np.all(e.copper > 0)


@pytest.mark.slow  # an accuracy study at a tenth of the default step (or two step sizes)
def test_energy_balance_hold_with_backdrive_and_regeneration(front):
    res = simulate_hold(front.replace(tau_b=0.2), dt=2e-4)
    e = res.energy
    gear = _gear_loss_from_eq30_31(res.run)
    balance = e.copper + gear + e.d_spring + e.d_kinetic + e.d_magnetic + e.viscous
    # trapezoidal gear loss against the exact terms: measured 8e-7 (the break-away steps)
    np.testing.assert_allclose(balance, e.electrical, rtol=5e-6)
    np.testing.assert_allclose(e.residual, 0.0, atol=1e-9 * np.max(e.electrical))
    assert np.all(e.regenerated > 1.0)  # the bar drives the motor on the return
    # the gear is dissipative step by step, up to the steps in which a rotor breaks away and stops
    # again (the step is taken on one branch): those add up to less than 1e-5 of the loss
    steps = step_energies(res.run)["gear"]
    assert np.all(-np.minimum(steps, 0.0).sum(axis=0) < 1e-5 * steps.sum(axis=0))
