"""Drives of the bench scenarios: what the controller and the inverter ask of the motor each step.

A drive returns, for every step, the current command (within ``+/- I_max``) and the voltage
limit; the integrator turns them into the drive voltage (deadbeat current control, see
:mod:`asc_sizing.model._integrator`).

* :class:`VoltageStep`: the voltage is switched on and the drive only limits the current (the
  torque-rate test of Fig. 15). Lean, for large batches.
* :class:`BenchController`: a PID controller of the rotor angle ``theta = n*phi``, ``phi`` the
  output angle (the paper controls the actuator rotation angle, Sec. 3.4; on the bench, torque
  and angle are tied by the bar stiffness, so a torque command is the angle command
  ``phi_ref = T_ref/k_out``). Gains by pole placement (:func:`pid_gains`), conditional
  integration against wind-up, and the dead band and holding-current reduction of Sec. 3.5 and
  4.2 (:class:`HoldLogic`). Every setting is per scenario, so sine, hold and voltage-step rows
  (zero gains and a current bias of ``I_max``) can share one batch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


def pid_gains(J, D, c, f_c):
    """PID gains that put the three closed-loop poles of ``J*theta'' + D*theta' + c*theta = tau``
    at ``-2*pi*f_c``.

    The motor torque is ``tau = K_p*(b*theta_ref - theta) + K_i*integral(theta_ref - theta) -
    K_d*omega``; matching ``J*s**3 + (D + K_d)*s**2 + (c + K_p)*s + K_i = J*(s + omega_c)**3``
    gives ``K_d = 3*J*omega_c - D``, ``K_p = 3*J*omega_c**2 - c``, ``K_i = J*omega_c**3``
    (``K_p`` and ``K_d`` not below zero).

    Parameters
    ----------
    J : array_like
        Rotor inertia [kg*m^2].
    D : array_like
        Viscous coefficient [N*m*s/rad].
    c : array_like
        Bar stiffness seen at the motor while driving forward, ``k_out/(n**2*eta_p)`` [N*m/rad].
    f_c : array_like
        Closed-loop pole frequency [Hz].

    Returns
    -------
    K_p : ndarray
        [N*m/rad]
    K_i : ndarray
        [N*m/(rad*s)]
    K_d : ndarray
        [N*m*s/rad]
    """
    w_c = 2.0 * np.pi * np.asarray(f_c, dtype=float)
    J = np.asarray(J, dtype=float)
    K_p = np.maximum(3.0 * J * w_c**2 - c, 0.0)
    K_i = J * w_c**3
    K_d = np.maximum(3.0 * J * w_c - D, 0.0)
    return K_p, K_i, K_d


class VoltageStep:
    """Voltage ``V`` switched on at ``t = 0``, current limited to ``I_max``.

    Keeps the largest rotor speed seen (for the largest torque rate) and the last step in which
    the rotor turned.
    """

    def __init__(self, I_max, V):
        self.i_star = np.array(I_max, dtype=float)
        self.v_lim = np.array(V, dtype=float)
        self.omega_max = np.zeros_like(self.i_star)
        self.last_turning = np.full(self.i_star.shape, -1.0)  # step index

    def command(self, k, state):
        return self.i_star, self.v_lim

    def observe(self, k, state, u, turning):
        np.maximum(self.omega_max, state.omega, out=self.omega_max)
        if turning is True:
            self.last_turning.fill(k)
        else:
            np.maximum(self.last_turning, turning * float(k), out=self.last_turning)


@dataclass
class HoldLogic:
    """Dead band and holding-current reduction (Sec. 3.5, Sec. 4.2, Fig. 23), per scenario.

    Inside the hold window (steps ``[k_start, k_end)``, the target constant), once the rotor
    angle is within ``band`` of the target the controller stops correcting and holds the current
    it was commanding (``reduce = False``: "a constant current continued to flow"). With
    ``reduce = True`` it then lowers that current by ``rate_dt`` per step, relying on the gear's
    stuck band, until the bar starts to turn the rotor back (the angle falls ``slip`` behind the
    furthest angle reached since the hold began). It then restores the current it commanded
    in the last step the rotor stood still (the level at which the slip began), raised by the
    factor ``1 + margin``, and holds it. Leaving twice the band (hysteresis, so that a small slip
    at the edge of the band does not end the hold) hands control back to the PID controller, as
    does the end of the window; the hand-over is bumpless (the integrator is re-set so that the
    command does not jump). A row with ``k_start == k_end`` never holds.
    """

    k_start: np.ndarray  # (B,) int
    k_end: np.ndarray  # (B,) int
    reduce: np.ndarray  # (B,) bool
    band: np.ndarray  # (B,) rotor angle [rad]
    rate_dt: np.ndarray  # (B,) current decrement per step [A]
    slip: np.ndarray  # (B,) rotor angle [rad]
    margin: np.ndarray  # (B,) [-]
    held: np.ndarray = field(init=False)
    reducing: np.ndarray = field(init=False)
    started: np.ndarray = field(init=False)
    i_hold: np.ndarray = field(init=False)
    i_entry: np.ndarray = field(init=False)
    i_slip: np.ndarray = field(init=False)
    i_at_rest: np.ndarray = field(init=False)
    theta_peak: np.ndarray = field(init=False)
    direction: np.ndarray = field(init=False)

    def __post_init__(self):
        nb = self.k_start.shape[0]
        self.held = np.zeros(nb, dtype=bool)
        self.reducing = np.zeros(nb, dtype=bool)
        self.started = np.zeros(nb, dtype=bool)
        self.i_hold = np.zeros(nb)
        self.i_entry = np.full(nb, np.nan)
        self.i_slip = np.full(nb, np.nan)
        self.i_at_rest = np.zeros(nb)
        self.theta_peak = np.zeros(nb)
        self.direction = np.ones(nb)
        windowed = self.k_end > self.k_start
        self._k_min = int(self.k_start[windowed].min()) if windowed.any() else 0
        self._k_max = int(self.k_end[windowed].max()) if windowed.any() else 0


class BenchController:
    """PID control of the rotor angle, per scenario, with conditional integration and hold logic.

    Current command::

        i* = clip((K_p*(b*theta_ref - theta) + K_i*z - K_d*omega)/K_t + i_bias, -I_max, I_max)

    with ``z = integral(theta_ref - theta)``: derivative on the measured speed (no feedforward
    of the reference) and a setpoint weight ``b`` on the proportional path. ``b = 1`` is the
    plain PID; ``b = 0`` (I-PD) gives the closed loop ``omega_c**3/(s + omega_c)**3`` without a
    zero, so a monotone reference is followed without overshoot. The integral stops while the
    command or the drive voltage is at its limit in the direction of the error, and while the
    hold logic holds the current. A voltage-step row is a row with zero gains, ``i_bias =
    I_max`` and ``v_lim`` the step voltage.

    The rotor-angle reference is ``a_sine*sin(2*pi*k/M) + a_hold*hold_shape[k]`` at step ``k``.
    Probes: the largest rotor speed; the Fourier sums of the output torque over the samples
    ``k >= fourier_first``; the motor current at sample ``capture_k`` (end of the hold window).
    """

    def __init__(
        self,
        p,
        dt,
        gains,
        b,
        i_bias,
        v_lim,
        a_sine=None,
        M: int | None = None,
        a_hold=None,
        hold_shape=None,
        hold: HoldLogic | None = None,
        fourier_first: int | None = None,
        capture_k: int | None = None,
    ):
        self.K_t = np.asarray(p.K_t, dtype=float)
        self.I_max = np.asarray(p.I_max, dtype=float)
        self.n = np.asarray(p.n, dtype=float)
        self.dt = np.asarray(dt, dtype=float)
        self.K_p, self.K_i, self.K_d = (np.asarray(g, dtype=float) for g in gains)
        self.b = np.asarray(b, dtype=float)
        self.i_bias = np.asarray(i_bias, dtype=float)
        self.v_lim = np.asarray(v_lim, dtype=float)
        self.a_sine, self.M = a_sine, M
        self.a_hold, self.hold_shape = a_hold, hold_shape
        self.hold = hold
        self.fourier_first = fourier_first
        self.capture_k = capture_k
        nb = self.K_t.shape[0]
        self.z = np.zeros(nb)
        self.omega_max = np.zeros(nb)
        self.s_sum = np.zeros(nb)
        self.c_sum = np.zeros(nb)
        self.mean = np.zeros(nb)
        self.i_peak = np.zeros(nb)
        self.i_captured = np.full(nb, np.nan)
        self._e = np.zeros(nb)
        self._i_raw = np.zeros(nb)
        self._held = np.zeros(nb, dtype=bool)

    def reference(self, k: int):
        """Rotor-angle reference at step ``k`` [rad], shape (B,)."""
        ref = 0.0
        if self.a_sine is not None:
            ref = self.a_sine * math.sin(2.0 * math.pi * (k % self.M) / self.M)
        if self.a_hold is not None:
            ref = ref + self.a_hold * self.hold_shape[k]
        return ref

    def command(self, k, state):
        theta = state.theta
        theta_ref = self.reference(k)
        e = theta_ref - theta
        pd = self.K_p * (self.b * theta_ref - theta) - self.K_d * state.omega
        i_raw = (pd + self.K_i * self.z) / self.K_t + self.i_bias
        i_star = np.minimum(np.maximum(i_raw, -self.I_max), self.I_max)
        h = self.hold
        if h is not None and h._k_min <= k < h._k_max:
            i_star = self._hold(k, state, theta, e, pd, i_star)
        elif h is not None and np.count_nonzero(h.held):
            self._release(h.held, e, pd)
            h.held[:] = False
            self._held = h.held
        self._e, self._i_raw = e, i_raw
        return i_star, self.v_lim

    def _release(self, release, e, pd):
        """Bumpless hand-over: the PID command continues from the held current."""
        h = self.hold
        z_new = ((h.i_hold - self.i_bias) * self.K_t - pd) / np.where(self.K_i > 0, self.K_i, 1.0)
        self.z = np.where(release, z_new, self.z)

    def _hold(self, k, state, theta, e, pd, i_pid):
        h = self.hold
        in_window = (k >= h.k_start) & (k < h.k_end)
        enter = in_window & (np.abs(e) <= h.band) & ~h.held
        if np.count_nonzero(enter):
            first = enter & ~h.started
            h.i_hold = np.where(enter, i_pid, h.i_hold)
            h.i_entry = np.where(first, i_pid, h.i_entry)
            h.theta_peak = np.where(enter, theta, h.theta_peak)
            h.direction = np.where(enter, np.where(i_pid < 0, -1.0, 1.0), h.direction)
            h.reducing = np.where(first, h.reduce, h.reducing & ~enter)
            h.started |= first
        keep = in_window & (np.abs(e) <= 2.0 * h.band)
        release = h.held & ~keep
        if np.count_nonzero(release):
            self._release(release, e, pd)
        h.held = (h.held | enter) & keep
        active = h.held & h.reducing
        if np.count_nonzero(active):
            sgn = h.direction
            h.theta_peak = np.where(active, sgn * np.maximum(sgn * h.theta_peak, sgn * theta), h.theta_peak)
            h.i_at_rest = np.where(active & (state.omega == 0.0) | enter, h.i_hold, h.i_at_rest)
            slipped = active & (sgn * (h.theta_peak - theta) > h.slip)
            lowering = active & ~slipped
            h.i_slip = np.where(slipped, h.i_at_rest, h.i_slip)
            h.i_hold = np.where(slipped, h.i_at_rest * (1.0 + h.margin), h.i_hold)
            h.i_hold = np.where(lowering, sgn * np.maximum(sgn * h.i_hold - h.rate_dt, 0.0), h.i_hold)
            h.reducing = h.reducing & ~slipped
        self._held = h.held
        return np.where(h.held, np.minimum(np.maximum(h.i_hold, -self.I_max), self.I_max), i_pid)

    def observe(self, k, state, u, turning):
        e = self._e
        se = np.sign(e)
        freeze = (se * self._i_raw >= self.I_max) | (se * u >= self.v_lim) | self._held
        self.z = np.where(freeze, self.z, self.z + e * self.dt)
        np.maximum(self.omega_max, state.omega, out=self.omega_max)
        j = k + 1
        if self.fourier_first is not None and j >= self.fourier_first:
            ph = 2.0 * math.pi * (j % self.M) / self.M
            T = self.n * state.q
            self.s_sum += T * math.sin(ph)
            self.c_sum += T * math.cos(ph)
            self.mean += T
            np.maximum(self.i_peak, np.abs(state.i), out=self.i_peak)
        if j == self.capture_k:
            self.i_captured = state.i.copy()
