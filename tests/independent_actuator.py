"""A reduced actuator model written for the tests, independent of ``asc_sizing.model``.

Explicit Euler at a small step over three states (motor current i, motor speed w, motor angle
q), bars fixed so that the output torque is ``T = k_out*q/n``. Its own gear-loss form: the
forward efficiency acts on the motor torque less a Coulomb friction of the motor bearings, a
constant loss tau_b acts on the wave-generator side, the gear sticks when the rotor stops until
the push (forward) or the load (backward, reverse efficiency eta_r) overcomes it. At rest after a
forward push the output torque is ``n*(eta_p*(K_t*i - tau_c) - tau_b)``: the effective loss
constant that Eq. (28) sees is ``tau_b + eta_p*tau_c``.

Features the package's model lacks, each optional: Coulomb friction ``tau_c``, cogging ripple
at the slot frequency, PWM current ripple on the current sensor, a first-order anti-alias lag of
the torque sensor, a sensor offset and a drifting offset. Noise is added by the caller.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Truth:
    R: float = 0.36  # ohm (stall current 17 V / 0.36 ohm = 47 A)
    L: float = 1.0e-4  # H
    K_t: float = 0.15  # N*m/A (= K_e in SI)
    J: float = 1.96e-4  # kg*m^2, motor side
    n: float = 200.0
    k_out: float = 2807.5  # N*m/rad, bars fixed
    eta_p: float = 0.73
    eta_r: float = 0.51
    tau_b: float = 1.05  # N*m, wave-generator side
    tau_c: float = 0.0  # N*m, motor-bearing Coulomb friction
    cogging: float = 0.0  # N*m, amplitude of the cogging ripple
    slots: int = 12  # cogging periods per motor revolution
    I_max: float | None = None  # drive current limit [A]; None: no limit

    @property
    def tau_b_effective(self) -> float:
        return self.tau_b + self.eta_p * self.tau_c


def step(truth: Truth, V: float = 17.0, duration: float = 1.2, t_step: float = 0.1, dt: float = 2e-5):
    """Voltage step at ``t_step``; returns (t, output torque [N*m], motor current [A]) at every
    integration step."""
    R, L, K, J, n = truth.R, truth.L, truth.K_t, truth.J, truth.n
    k_m = truth.k_out / n  # output torque per motor angle, divided by n below
    N = int(round(duration / dt)) + 1
    T_out = np.empty(N)
    I_out = np.empty(N)
    i = w = q = 0.0
    for k in range(N):
        t = k * dt
        T = k_m * q  # output torque
        T_out[k] = T
        I_out[k] = i
        u = V if t >= t_step else 0.0
        di = (u - R * i - K * w) / L
        if truth.I_max is not None and i >= truth.I_max and di > 0:
            di, i = 0.0, truth.I_max  # the drive lowers its voltage to hold the limit
        tm = K * i + truth.cogging * math.sin(truth.slots * q)
        load = T / n
        push = truth.eta_p * (tm - truth.tau_c) - truth.tau_b - load
        back = truth.eta_r * load - truth.tau_b - (tm + truth.tau_c)
        if w > 0.0 or (w == 0.0 and push > 0.0):
            acc = push / J
        elif w < 0.0 or (w == 0.0 and back > 0.0):
            acc = -back / J
        else:
            acc = 0.0
        w_new = w + dt * acc
        if w != 0.0 and w_new * w < 0.0:
            w_new = 0.0  # the rotor stops; the gear sticks until a push or the load moves it
        i += dt * di
        q += dt * w
        w = w_new
    return np.arange(N) * dt, T_out, I_out


def sample(t, x, fs: float, jitter: float = 0.0, rng=None):
    """Values of a finely integrated signal at a sample rate ``fs`` (linear interpolation), with
    an optional clock jitter (fraction of the interval)."""
    ts = np.arange(t[0], t[-1], 1.0 / fs)
    if jitter and rng is not None:
        ts = ts + rng.uniform(-jitter, jitter, ts.size) / fs
        ts = np.sort(ts)
    return ts, np.interp(ts, t, x)


def lowpass(t, x, fc: float):
    """First-order low-pass (an anti-alias filter) of cut-off ``fc`` [Hz], exact for a held input."""
    y = np.empty_like(x)
    y[0] = x[0]
    a = np.exp(-2 * math.pi * fc * np.diff(t))
    for k in range(1, x.size):
        y[k] = a[k - 1] * y[k - 1] + (1 - a[k - 1]) * x[k]
    return y


def csv_text(ts, columns: dict, meta: dict) -> str:
    """A trace CSV: ``# key: value`` lines, a header, one row per sample."""
    head = "".join(f"# {k}: {v}\n" for k, v in meta.items())
    names = ["time [s]", *columns]
    data = np.column_stack([ts, *columns.values()])
    rows = "\n".join(",".join(f"{v:.6g}" for v in row) for row in data)
    return head + ",".join(names) + "\n" + rows + "\n"
