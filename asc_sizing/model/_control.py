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
    the rotor turned. The command is the same every step (``constant_command``), so a run whose
    rotors all rest with steady currents has reached a fixed point
    (:func:`~asc_sizing.model._integrator.integrate`).
    """

    constant_command = True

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
        # rows inside the window at every step of [k_min, k_max) when the windowed rows share one
        # window (else None: the window is tested row by row)
        shared = np.all(self.k_start[windowed] == self._k_min) and np.all(self.k_end[windowed] == self._k_max)
        self._window = windowed if shared else None
        self._band2 = 2.0 * self.band
        self._margin1 = 1.0 + self.margin
        if shared:
            # the dead band and twice it, -inf outside the window: no row outside can be within it
            self._band_in = np.where(windowed, self.band, -np.inf)
            self._band2_in = np.where(windowed, self._band2, -np.inf)


def _and_not(a: np.ndarray, b: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """``a & ~b`` of bool arrays in one operation (``True > False`` is the only true case)."""
    return np.greater(a, b, out=out)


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

    A step of a small batch costs mostly the number of numpy operations, not their size, so the
    controller works in preallocated buffers, takes the reference (and ``b*theta_ref``) of
    ``REFERENCE_BLOCK`` steps at a time, keeps both Fourier sums in one array, and skips the hold
    logic's bookkeeping while no row holds or enters the hold. The arithmetic of every value is
    the one written above, operation for operation.
    """

    REFERENCE_BLOCK = 64  # steps of reference computed at a time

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
        # Fourier sums of the output torque against sin and cos, one (2, B) array
        self._sc_sum = np.zeros((2, nb))
        self._sin_cos = None  # (M, 2, 1): sin and cos of the phase of every sample of a period
        self.mean = np.zeros(nb)
        self.i_peak = np.zeros(nb)
        self.i_captured = np.full(nb, np.nan)
        self._e = np.zeros(nb)
        self._i_raw = np.zeros(nb)
        self._held = np.zeros(nb, dtype=bool)
        self._n_held = 0
        self._active, self._n_active = self._held, 0  # rows that hold and reduce
        self._sgn_one = True  # every hold direction is +1
        self._neg_I_max = -self.I_max
        # buffers of one step
        self._theta, self._pd, self._i_star, self._tmp = (np.empty(nb) for _ in range(4))
        # reference block: steps [_ref_k0, _ref_k0 + len(_ref))
        self._ref_k0 = 0
        self._ref = self._bref = np.empty((0, nb))

    @property
    def s_sum(self) -> np.ndarray:
        """Sum of ``T*sin(phase)`` over the measured samples, ``T`` the output torque [N*m]."""
        return self._sc_sum[0]

    @property
    def c_sum(self) -> np.ndarray:
        """Sum of ``T*cos(phase)`` over the measured samples [N*m]."""
        return self._sc_sum[1]

    def reference(self, k: int):
        """Rotor-angle reference at step ``k`` [rad], shape (B,)."""
        ref = 0.0
        if self.a_sine is not None:
            ref = self.a_sine * math.sin(2.0 * math.pi * (k % self.M) / self.M)
        if self.a_hold is not None:
            ref = ref + self.a_hold * self.hold_shape[k]
        return ref

    def _reference_block(self, k0: int) -> None:
        """:meth:`reference` (rows ``_ref``) and ``b*reference`` (rows ``_bref``) of the steps
        from ``k0`` on, the same arithmetic element by element."""
        steps = self.REFERENCE_BLOCK
        if self.hold_shape is not None:
            steps = max(1, min(steps, self.hold_shape.shape[0] - k0))
        ref = np.zeros((steps, 1))
        if self.a_sine is not None:
            ks = range(k0, k0 + steps)
            sines = np.array([math.sin(2.0 * math.pi * (k % self.M) / self.M) for k in ks])
            ref = sines[:, None] * self.a_sine
        if self.a_hold is not None:
            ref = ref + self.hold_shape[k0 : k0 + steps, None] * self.a_hold
        self._ref_k0 = k0
        self._ref = np.broadcast_to(ref, (steps, self.K_t.shape[0]))
        self._bref = self.b * self._ref

    def command(self, k, state):
        j = k - self._ref_k0
        if not 0 <= j < self._ref.shape[0]:
            self._reference_block(k)
            j = 0
        theta_ref, b_ref = self._ref[j], self._bref[j]
        theta = np.divide(state.q, state.kappa, out=self._theta)
        e = np.subtract(theta_ref, theta, out=self._e)
        # pd = K_p*(b*theta_ref - theta) - K_d*omega
        pd = np.subtract(b_ref, theta, out=self._pd)
        pd *= self.K_p
        pd -= np.multiply(self.K_d, state.omega, out=self._tmp)
        # i_raw = (pd + K_i*z)/K_t + i_bias
        i_raw = np.multiply(self.K_i, self.z, out=self._i_raw)
        i_raw += pd
        i_raw /= self.K_t
        i_raw += self.i_bias
        i_star = np.maximum(i_raw, self._neg_I_max, out=self._i_star)
        np.minimum(i_star, self.I_max, out=i_star)
        h = self.hold
        if h is not None and h._k_min <= k < h._k_max:
            self._hold(k, state, theta, e, pd, i_star)
        elif self._n_held:
            self._release(h.held, e, pd)
            h.held[:] = False
            self._held = h.held
            self._n_held = self._n_active = 0
        return i_star, self.v_lim

    def _release(self, release, e, pd):
        """Bumpless hand-over: the PID command continues from the held current."""
        h = self.hold
        z_new = ((h.i_hold - self.i_bias) * self.K_t - pd) / np.where(self.K_i > 0, self.K_i, 1.0)
        self.z = np.where(release, z_new, self.z)

    def _hold(self, k, state, theta, e, pd, i_pid):
        """Hold logic of step ``k``; writes the held current into ``i_pid`` where a row holds.

        The rows that hold and reduce (``_active``) are counted again only when a row enters,
        leaves or slips; while every direction is +1 the ``sgn*`` products (exact for +1) are
        left out.
        """
        h = self.hold
        abs_e = np.abs(e)
        if h._window is not None:
            enter = abs_e <= h._band_in
        else:
            in_window = (k >= h.k_start) & (k < h.k_end)
            enter = abs_e <= h.band
            enter &= in_window
        _and_not(enter, h.held, out=enter)
        n_enter = np.count_nonzero(enter)
        if not n_enter and not self._n_held:
            return  # nobody holds, nobody starts to
        if n_enter:
            first = _and_not(enter, h.started)
            h.i_hold = np.where(enter, i_pid, h.i_hold)
            h.i_entry = np.where(first, i_pid, h.i_entry)
            h.theta_peak = np.where(enter, theta, h.theta_peak)
            h.direction = np.where(enter, np.where(i_pid < 0, -1.0, 1.0), h.direction)
            h.reducing = np.where(first, h.reduce, _and_not(h.reducing, enter))
            h.started |= first
            self._sgn_one = bool(np.all(h.direction == 1.0))
        if h._window is not None:
            keep = abs_e <= h._band2_in
        else:
            keep = abs_e <= h._band2
            keep &= in_window
        release = _and_not(h.held, keep)
        n_release = np.count_nonzero(release)
        if n_release:
            self._release(release, e, pd)
        if n_enter or n_release:
            h.held = (h.held | enter) & keep
            self._held = h.held
            self._n_held = np.count_nonzero(h.held)
            if not self._n_held:
                self._n_active = 0
                return
            self._active = h.held & h.reducing
            self._n_active = np.count_nonzero(self._active)
        if self._n_active:
            active = self._active
            sgn = None if self._sgn_one else h.direction
            if sgn is None:
                peak = np.maximum(h.theta_peak, theta)
            else:
                peak = sgn * np.maximum(sgn * h.theta_peak, sgn * theta)
            np.copyto(h.theta_peak, peak, where=active)
            at_rest = active & (state.omega == 0.0)
            if n_enter:
                at_rest |= enter
            np.copyto(h.i_at_rest, h.i_hold, where=at_rest)
            slipped = h.theta_peak - theta if sgn is None else sgn * (h.theta_peak - theta)
            slipped = slipped > h.slip
            slipped &= active
            if np.count_nonzero(slipped):
                lowering = _and_not(active, slipped)
                h.i_slip = np.where(slipped, h.i_at_rest, h.i_slip)
                h.i_hold = np.where(slipped, h.i_at_rest * h._margin1, h.i_hold)
                h.reducing = _and_not(h.reducing, slipped)
                self._active = h.held & h.reducing
                self._n_active = np.count_nonzero(self._active)
            else:
                lowering = active
            if sgn is None:
                lowered = np.maximum(h.i_hold - h.rate_dt, 0.0)
            else:
                lowered = sgn * np.maximum(sgn * h.i_hold - h.rate_dt, 0.0)
            np.copyto(h.i_hold, lowered, where=lowering)
        held_current = np.minimum(np.maximum(h.i_hold, self._neg_I_max), self.I_max)
        np.copyto(i_pid, held_current, where=h.held)

    def observe(self, k, state, u, turning):
        e = self._e
        se = np.sign(e)
        # the integral stops while the command or the voltage is at its limit in the direction of
        # the error, and while the current is held
        freeze = (se * self._i_raw >= self.I_max) | (se * u >= self.v_lim)
        if self._n_held:
            freeze |= self._held
        self.z = np.where(freeze, self.z, self.z + e * self.dt)
        np.maximum(self.omega_max, state.omega, out=self.omega_max)
        j = k + 1
        if self.fourier_first is not None and j >= self.fourier_first:
            if self._sin_cos is None:
                phases = [2.0 * math.pi * (m % self.M) / self.M for m in range(self.M)]
                self._sin_cos = np.array([[[math.sin(ph)], [math.cos(ph)]] for ph in phases])
            T = self.n * state.q
            self._sc_sum += T * self._sin_cos[j % self.M]
            self.mean += T
            np.maximum(self.i_peak, np.abs(state.i), out=self.i_peak)
        if j == self.capture_k:
            self.i_captured = state.i.copy()
