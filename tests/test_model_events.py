"""The fixed step against ``scipy.integrate.solve_ivp`` with events on the hybrid continuous model,
and the order at which it converges.

Reference models (written here, not taken from the package): the continuous equations of the
rotor-frame model with an ideal current source, the gear on one branch per phase, and events for
every change of phase (current limit reached or lost, rotor stopped), LSODA at rtol 1e-12. The
fixed step reaches the event only at a step boundary and holds the voltage over a step, so it
converges to the continuous model as the step shrinks; the errors and orders below are measured.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from asc_sizing.model import ActuatorParams, simulate_step
from asc_sizing.model._integrator import State, discretize, integrate
from asc_sizing.schema.loader import load_config


def solve_ivp(*args, **kwargs):
    """``scipy.integrate.solve_ivp``, imported on first use so that collecting the tests stays light."""
    return pytest.importorskip("scipy.integrate").solve_ivp(*args, **kwargs)


TOL = {"method": "LSODA", "rtol": 1e-12, "atol": 1e-12}


@pytest.fixture(scope="module")
def front() -> ActuatorParams:
    return ActuatorParams.from_config(load_config(None)[0], "front")


def _constants(p):
    names = ("R_total", "L", "K_t", "K_e", "J", "D", "n", "k_out", "eta_p", "eta_n", "tau_b", "I_max")
    c = {k: float(getattr(p, k)) for k in names}
    c["kappa"] = c["k_out"] / c["n"] ** 2
    return c


def _orders(errors):
    return [math.log2(abs(a / b)) for a, b in zip(errors, errors[1:])]


def current_limited_step(c, V):
    """Voltage step with both bar ends fixed: voltage phase until ``i = I_max``, current phase while
    ``V >= R*I_max + K_e*omega``, the rotor stops when the bars balance it (the gear then sticks).
    Forward branch throughout (``tau_b = 0``): load ``q/eta_p``. Returns (largest torque rate
    [N*m/s], final torque [N*m])."""
    R, L, K_t, K_e, J, D, kappa = (c[k] for k in ("R_total", "L", "K_t", "K_e", "J", "D", "kappa"))
    I_max, eta_p = c["I_max"], c["eta_p"]

    def voltage(t, y):
        i, w, q = y
        return [(V - R * i - K_e * w) / L, (K_t * i - D * w - q / eta_p) / J, kappa * w]

    def current(t, y):
        i, w, q = y
        return [0.0, (K_t * I_max - D * w - q / eta_p) / J, kappa * w]

    def reach_limit(t, y):
        return y[0] - I_max

    def lose_limit(t, y):
        return V - R * I_max - K_e * y[1]

    def stop(t, y):
        return y[1] if t > 0 else 1.0

    def peak(t, y):  # the largest speed: acceleration through zero
        return K_t * min(y[0], I_max) - D * y[1] - y[2] / eta_p

    reach_limit.terminal = lose_limit.terminal = stop.terminal = True
    reach_limit.direction, lose_limit.direction, stop.direction, peak.direction = 1, -1, -1, -1
    t, y, phase, w_max = 0.0, [0.0, 0.0, 0.0], "voltage", 0.0
    for _ in range(10):
        f, events = (voltage, (reach_limit, stop, peak)) if phase == "voltage" else (current, (lose_limit, stop, peak))
        sol = solve_ivp(f, (t, 5.0), y, events=events, **TOL)
        peaks = sol.y_events[2][:, 1] if sol.t_events[2].size else []
        w_max = max([w_max, float(sol.y[1].max()), *peaks])
        if sol.t_events[1].size:
            return c["k_out"] / c["n"] * w_max, c["n"] * float(sol.y_events[1][0][2])
        t, y = float(sol.t_events[0][0]), [float(v) for v in sol.y_events[0][0]]
        phase = "current" if phase == "voltage" else "voltage"
        if phase == "current":
            y[0] = c["I_max"]
    raise AssertionError("the reference did not stop")


@pytest.mark.slow  # a convergence study: LSODA at rtol 1e-12 and three step sizes
def test_current_limited_step_converges_at_second_order(front):
    c = _constants(front)
    rate_ref, T_ref = current_limited_step(c, 17.5)
    dts = [1e-3, 5e-4, 2.5e-4]
    runs = [simulate_step(front, 17.5, dt=dt, duration=1.5, record=False) for dt in dts]
    assert all(bool(r.at_current_limit) for r in runs)
    e_T = [float(r.torque_final) / T_ref - 1.0 for r in runs]
    e_rate = [float(r.torque_rate_max) / rate_ref - 1.0 for r in runs]
    # measured: final torque -1.13e-3, -3.04e-4, -7.73e-5 (orders 1.90, 1.97); the largest torque
    # rate within 2.5e-5 (sampled at the steps)
    assert abs(e_T[0]) < 1.3e-3 and abs(e_T[-1]) < 1e-4
    assert all(1.8 < q < 2.1 for q in _orders(e_T))
    assert max(abs(e) for e in e_rate) < 3e-5
    # the default step (2 ms) is 0.37 % off on the final torque
    default = simulate_step(front, 17.5, duration=1.5, record=False)
    assert abs(float(default.torque_final) / T_ref - 1.0) < 4e-3


class _ConstantCurrent:
    def __init__(self, i, V):
        self.i, self.V = np.array([i]), np.array([V])

    def command(self, k, state):
        return self.i, self.V

    def observe(self, k, state, u, turning):
        pass


@pytest.mark.slow  # a convergence study: LSODA at rtol 1e-12 and three step sizes
def test_hold_release_with_stuck_and_reverse_events_converges(front):
    """The bars hold 500 N*m at the push threshold; the current drops to 70 % of the backdrive
    threshold, the bars drive the motor back on the reverse branch (load ``eta_n*(q - tau_b)``),
    and the rotor stops again inside the stuck band. Reference: the reverse phase from the
    release to the stop event."""
    p = front.replace(tau_b=0.3)
    c = _constants(p)
    n, K_t, J, D, kappa = (c[k] for k in ("n", "K_t", "J", "D", "kappa"))
    eta_p, eta_n, tau_b = c["eta_p"], c["eta_n"], c["tau_b"]
    q0 = 500.0 / n
    i_hold = (q0 + tau_b) / eta_p / K_t  # at the push threshold
    i_release = 0.7 * eta_n * (q0 - tau_b) / K_t

    def reverse(t, y):
        w, q = y
        return [(K_t * i_release - D * w - eta_n * (q - tau_b)) / J, kappa * w]

    def stop(t, y):
        return y[0] if t > 0 else -1.0

    stop.terminal, stop.direction = True, 1
    sol = solve_ivp(reverse, (0.0, 1.0), [0.0, q0], events=(stop,), **TOL)
    q_end = float(sol.y_events[0][0][1])
    assert eta_n * (q_end - tau_b) <= K_t * i_release <= (q_end + tau_b) / eta_p  # it stays stuck
    T_ref = n * q_end  # 236.0 N*m
    errors = []
    for dt in (1e-3, 5e-4, 2.5e-4):
        pf = p.flat()
        disc = discretize(pf, np.array([dt]))
        state = State(np.array([i_hold]), np.array([0.0]), np.array([q0]), disc.kappa)
        run = integrate(pf, disc, _ConstantCurrent(i_release, 17.5), int(round(0.4 / dt)), state=state)
        d = run.record.direction[:, 0]
        assert d[0] == 0.0 and np.any(d == -1.0) and d[-1] == 0.0  # stuck, reverse, stuck
        assert not run.record.forward[d != 0.0].any()  # the bars drove the motor throughout
        errors.append(n * float(run.final.q[0]) / T_ref - 1.0)
    # measured: 2.39e-2, 6.16e-3, 1.35e-3 (orders 1.96, 2.19)
    assert errors[0] < 3e-2 and errors[-1] < 2e-3
    assert all(1.7 < q < 2.4 for q in _orders(errors))
