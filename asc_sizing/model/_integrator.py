"""Fixed-step integrator of the actuator on the bench (both bar ends fixed).

Method
------
The state of every scenario is the motor current ``i`` [A], the rotor speed ``omega`` [rad/s]
and ``q = tau_f/n = k_out*theta/n**2`` [N*m], the bar torque referred to the motor (rotor angle
``theta = q/kappa``, ``kappa = k_out/n**2``; output angle ``theta/n``; output torque ``n*q``).
Over one step of length ``dt`` the drive voltage ``u`` is held constant (the drive is sampled,
like a digital controller). While the rotor turns in direction ``s`` the gear's load on the
motor is the threshold of that direction (:func:`~asc_sizing.gear.turning_threshold`),
which is linear in ``q`` on each branch of Table 5:
``tau_w = g*(q + s*tau_b)`` with ``g = 1/eta_p`` while the motor drives the bar
(``s*q + tau_b >= 0``) and ``g = eta_n`` while the bar drives the motor. On a branch the model
(Eqs. 20-27 in the rotor frame, see :mod:`asc_sizing.model._motor`)

    L*di/dt = u - R*i - K_e*omega
    J*domega/dt = K_t*i - D*omega - g*(q + s*tau_b)
    dq/dt = kappa*omega

is linear with constant inputs, and the step is its exact solution (zero-order-hold
discretization; the matrix exponential of each branch is computed once per parameter set). The
step size is therefore set only by the events the step cannot resolve: changes of gear branch
and of stick/slip, the current limit, and the sampling of the controller. The default steps
come from the convergence study in ``benchmarks/model_bench.py`` (docs/simulate.md).

Gear modes (Table 5 with the stuck band of :mod:`asc_sizing.gear`):

* turning (``omega != 0``): branch and direction as above, taken at the start of the step;
* stuck (``omega == 0``): the rotor stays put while the motor torque ``K_t*i`` lies inside
  ``[backdrive, push]`` for the present ``q``; only the current evolves
  (``L*di/dt = u - R*i``). Outside the band the gear breaks away in that direction at the
  start of the step (the lossless torque ``q`` lies inside the band, so the direction is
  ``sign(K_t*i - q)``);
* a turning rotor whose speed changes sign within a step stops at the end of the step
  (``omega = 0``) and the band decides the next step; the kinetic energy it had left is booked
  as gear loss. Stick and slip therefore cannot chatter: a rotor is either exactly at rest or
  turning against the threshold of its direction.

Current limit and voltage limit: the drive sets ``u`` so that the current at the end of the
step equals the commanded current (deadbeat current control), the command being clipped to
``+/- I_max`` and ``u`` to ``+/- V``. For a voltage step this is the supply voltage until the
current would exceed ``I_max``, then the voltage that holds the current at the limit.

Batches: every quantity is an array over the batch (parameter sets, voltages, frequencies); a
step costs a fixed number of numpy operations whatever the batch size, fewest while every rotor
of the batch turns on the same gear branch.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.gear import branch_slopes, drives_load, stuck_band
from asc_sizing.model import _zoh
from asc_sizing.model._motor import rotor_frame_system
from asc_sizing.model.params import ActuatorParams


# ---------------------------------------------------------------------------- matrix functions
def expm(M: np.ndarray) -> np.ndarray:
    """Matrix exponential of a batch of small square matrices, ``M`` of shape ``(..., m, m)``.

    Scaling and squaring with the diagonal (6, 6) Pade approximant: each matrix is scaled by
    ``2**-s`` until its 1-norm is at most 1/2, where the approximant's relative error is below
    ``4e-16``, and the result squared ``s`` times.
    """
    M = np.asarray(M, dtype=float)
    norm = np.abs(M).sum(axis=-2).max(axis=-1)
    s = np.maximum(0, np.ceil(np.log2(np.maximum(norm, 1e-300) / 0.5))).astype(int)
    A = M / (2.0**s)[..., None, None]
    q = 6
    c = [1.0]
    for k in range(1, q + 1):
        c.append(c[-1] * (q - k + 1) / (k * (2 * q - k + 1)))
    eye = np.broadcast_to(np.eye(M.shape[-1]), M.shape)
    A2 = A @ A
    A4 = A2 @ A2
    A6 = A4 @ A2
    U = A @ (c[1] * eye + c[3] * A2 + c[5] * A4)
    V = c[0] * eye + c[2] * A2 + c[4] * A4 + c[6] * A6
    E = np.linalg.solve(V - U, V + U)
    for k in range(int(s.max(initial=0))):
        square = s > k
        if np.all(square):
            E = E @ E
        else:
            E = np.where(square[..., None, None], E @ E, E)
    return E


def gramian(F: np.ndarray, C: np.ndarray, h) -> np.ndarray:
    """``W = integral_0^h expm(F.T*s) @ C @ expm(F*s) ds`` for a batch of matrices.

    Used for the exact integral of a quadratic form along a step (copper loss ``R*i**2``). The
    integral is evaluated on a short base interval by 6-point Gauss-Legendre quadrature and
    extended by doubling, ``W(2t) = W(t) + expm(F*t).T @ W(t) @ expm(F*t)``, which only adds
    positive semidefinite terms and stays accurate for stiff ``F``.

    Parameters
    ----------
    F : ndarray, shape (B, m, m)
    C : ndarray, shape (m, m) or (B, m, m), symmetric
    h : array_like, shape (B,)
        Interval lengths.
    """
    F = np.asarray(F, dtype=float)
    h = np.broadcast_to(np.asarray(h, dtype=float), F.shape[:-2])
    norm = np.abs(F).sum(axis=-2).max(axis=-1) * h
    doublings = int(max(0, np.ceil(np.log2(max(float(norm.max(initial=0.0)), 1e-300) / 0.25))))
    h0 = h / 2.0**doublings
    nodes, weights = np.polynomial.legendre.leggauss(6)
    W = np.zeros(F.shape)
    for x, wgt in zip(nodes, weights):
        s = 0.5 * h0 * (x + 1.0)
        E = expm(F * s[..., None, None])
        W = W + (0.5 * h0 * wgt)[..., None, None] * (np.swapaxes(E, -1, -2) @ C @ E)
    Phi = expm(F * h0[..., None, None])
    for _ in range(doublings):
        W = W + np.swapaxes(Phi, -1, -2) @ W @ Phi
        Phi = Phi @ Phi
    return W


# ---------------------------------------------------------------------------- discretization
class _Branch:
    """Exact step of a turning rotor on one gear branch (load slope ``g``), per scenario.

    ``C`` (3, 3, B), ``Gu`` (3, B) and ``Gc`` (3, B) take the start ``(i, omega, q)``, the drive
    voltage ``u`` and ``c = s*tau_b`` to the end of the step (:mod:`asc_sizing.model._zoh`). For the
    energy terms, on first use: ``charge`` (B, 5), the charge ``integral(i dt)`` of the step from
    ``xi = (i, omega, q, u, c)``, and ``W(0)``, ``W(1)``, which give ``integral(i**2 dt) = xi @ W(0)
    @ xi`` and ``integral(omega**2 dt)``.
    """

    def __init__(self, p: ActuatorParams, dt: np.ndarray, g: np.ndarray, kappa: np.ndarray, exponentials=None):
        nb = dt.shape[0]
        self.g = np.broadcast_to(np.asarray(g, dtype=float), (nb,))
        self._p, self._dt, self._kappa = p, dt, kappa
        X, s, sigma = _zoh.branch_inputs(p.R_total, p.L, p.K_t, p.K_e, p.J, p.D, self.g, kappa, dt)
        coef = _zoh.branch_coefficients(X, s, sigma, exponentials)
        # loop coefficients, contiguous per row: end (i, omega, q) from (i, omega, q), u and c
        self.C = np.ascontiguousarray(coef[0:9].reshape(3, 3, nb))
        self.Gu = np.ascontiguousarray(coef[9:12])
        self.Gc = np.ascontiguousarray(coef[12:15])
        self._M: np.ndarray | None = None
        self._charge: np.ndarray | None = None
        self._W: dict[int, np.ndarray] = {}

    def _augmented(self) -> np.ndarray:
        """The generator ``M`` (B, 6, 6) of ``(i, omega, q, Q)`` with the inputs ``(u, c)``."""
        if self._M is None:
            p = self._p
            A, Bm = rotor_frame_system(p.R_total, p.L, p.K_t, p.K_e, p.J, p.D)
            nb = self._dt.shape[0]
            J = np.asarray(p.J, dtype=float)
            M = np.zeros((nb, 6, 6))
            M[:, 0:2, 0:2] = A
            M[:, 0, 4] = Bm[:, 0, 0]  # u
            M[:, 1, 2] = -self.g / J  # load slope on q
            M[:, 1, 5] = -self.g / J  # constant part of the load
            M[:, 2, 1] = self._kappa  # dq/dt = kappa*omega
            M[:, 3, 0] = 1.0  # dQ/dt = i
            self._M = M
        return self._M

    @property
    def charge(self) -> np.ndarray:
        """Charge of the step from ``xi = (i, omega, q, u, c)``, (B, 5) [A*s per unit of xi]."""
        if self._charge is None:
            E = expm(self._augmented() * self._dt[:, None, None])
            self._charge = np.concatenate([E[:, 3, 0:3], E[:, 3, 4:6]], axis=1)
        return self._charge

    def W(self, index: int) -> np.ndarray:
        if index not in self._W:
            M = self._augmented()
            F = np.zeros((M.shape[0], 5, 5))
            F[:, 0:3, 0:3] = M[:, 0:3, 0:3]
            F[:, 0:3, 3:5] = M[:, 0:3, 4:6]
            C = np.zeros((5, 5))
            C[index, index] = 1.0
            self._W[index] = gramian(F, C, self._dt)
        return self._W[index]


class Discretization:
    """Exact zero-order-hold steps of the rotor-frame model for each scenario of a flat batch.

    ``forward`` and ``reverse`` (:class:`_Branch`) are the turning rotor on the two gear
    branches (load slopes ``1/eta_p`` and ``eta_n``). Stuck rotor, ``zeta = (i, u)``: the end
    current and charge are ``S @ zeta``, ``integral(i**2 dt) = zeta @ W_s @ zeta``. Gramians are
    computed on first use (only energy accounting needs them).
    """

    def __init__(self, p: ActuatorParams, dt: np.ndarray, exponentials=None):
        self.dt = np.asarray(dt, dtype=float)  # (B,) [s]
        self.kappa = np.asarray(p.k_out, dtype=float) / np.asarray(p.n, dtype=float) ** 2
        g_forward, g_reverse = branch_slopes(np.asarray(p.eta_p, dtype=float), np.asarray(p.eta_n, dtype=float))
        self.forward = _Branch(p, self.dt, g_forward, self.kappa, exponentials)
        self.reverse = _Branch(p, self.dt, g_reverse, self.kappa, exponentials)
        nb = self.dt.shape[0]
        self.S = _zoh.stuck_matrix((exponentials or _zoh.exponentials)(*_zoh.stuck_inputs(p.R_total, p.L, self.dt)))
        self._Fs = np.zeros((nb, 2, 2))
        self._Fs[:, 0, 0] = -np.asarray(p.R_total) / p.L
        self._Fs[:, 0, 1] = 1.0 / np.asarray(p.L)
        self._W_s: np.ndarray | None = None

    @property
    def W_s(self) -> np.ndarray:
        if self._W_s is None:
            C = np.zeros((2, 2))
            C[0, 0] = 1.0
            self._W_s = gramian(self._Fs, C, self.dt)
        return self._W_s


def discretize(p: ActuatorParams, dt: np.ndarray, exponentials=None) -> Discretization:
    """Zero-order-hold matrices for a flat batch ``p`` (1-D fields) and steps ``dt`` [s].

    ``exponentials`` evaluates the step exponentials (:func:`asc_sizing.model._zoh.exponentials`,
    or the compiled loop of :mod:`asc_sizing.model._kernel`, which gives the same bits)."""
    return Discretization(p, dt, exponentials)


# ---------------------------------------------------------------------------- the run
class State:
    """State of a flat batch at one instant (arrays of shape (B,)).

    The integrator carries the bar torque referred to the motor, ``q = k_out*theta/n**2``
    [N*m], instead of the angle; ``theta`` [rad] is derived on access.
    """

    __slots__ = ("i", "omega", "q", "kappa")

    def __init__(self, i, omega, q, kappa):
        self.i = i  # motor current [A]
        self.omega = omega  # rotor speed [rad/s]
        self.q = q  # k_out*theta/n**2 [N*m]
        self.kappa = kappa  # k_out/n**2 [N*m/rad]

    @property
    def theta(self) -> np.ndarray:
        """Rotor angle [rad]."""
        return self.q / self.kappa

    @classmethod
    def rest(cls, kappa) -> State:
        nb = np.shape(kappa)[0]
        return cls(np.zeros(nb), np.zeros(nb), np.zeros(nb), kappa)


@dataclass
class Record:
    """Time series of a run: states at the ``N + 1`` instants, inputs of the ``N`` steps."""

    i: np.ndarray  # (N+1, B) [A]
    omega: np.ndarray  # (N+1, B) [rad/s]
    q: np.ndarray  # (N+1, B) k_out*theta/n**2 [N*m]
    u: np.ndarray  # (N, B) drive voltage held over each step [V]
    direction: np.ndarray  # (N, B) +1/-1 turning direction of the step, 0 stuck
    forward: np.ndarray  # (N, B) bool: gear branch of a turning step (True: motor drives the bar)
    stick_loss: np.ndarray  # (N, B) kinetic energy left when the rotor stopped in the step [J]
    kappa: np.ndarray  # (B,) [N*m/rad]

    @property
    def turning(self) -> np.ndarray:
        return self.direction != 0.0

    @property
    def theta(self) -> np.ndarray:
        """Rotor angle [rad], (N+1, B)."""
        return self.q / self.kappa


@dataclass
class Run:
    """Outcome of :func:`integrate`: the final state and, if recorded, the time series."""

    params: ActuatorParams  # flat
    disc: Discretization
    n_steps: int
    final: State
    record: Record | None = None


def _uniform(s: np.ndarray) -> float:
    """+1 or -1 when every entry of ``s`` has that value, else 0 (also for an empty ``s``)."""
    if s.size == 0:
        return 0.0
    lo, hi = float(s.min()), float(s.max())
    return lo if lo == hi and lo != 0.0 else 0.0


STUCK, FORWARD, REVERSE = 0, 1, 2  # row modes: stuck gear, turning on the forward / reverse branch
PARTIAL_GATHER_MIN_ROWS = 256  # above this batch size a few changed rows are gathered one by one


def mode_tables(disc: Discretization) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Step coefficients of every mode side by side along the last axis.

    Row ``b`` in mode ``m`` is column ``m*B + b``: ``C`` (3, 3, 3B) takes the start
    ``(i, omega, q)`` to the end of the step, ``Gu`` (3, 3B) the drive voltage and ``Gc`` (3, 3B)
    the loss term ``s*tau_b``. The stuck mode holds the rotor (``L*di/dt = u - R*i``, ``q`` stays).
    """
    nb = disc.dt.shape[0]
    F, Rv = disc.forward, disc.reverse
    C_tab = np.zeros((3, 3, 3 * nb))
    C_tab[0, 0, :nb] = disc.S[:, 0, 0]
    C_tab[2, 2, :nb] = 1.0
    C_tab[:, :, nb : 2 * nb], C_tab[:, :, 2 * nb :] = F.C, Rv.C
    Gu_tab = np.zeros((3, 3 * nb))
    Gu_tab[0, :nb] = disc.S[:, 0, 1]
    Gu_tab[:, nb : 2 * nb], Gu_tab[:, 2 * nb :] = F.Gu, Rv.Gu
    Gc_tab = np.zeros((3, 3 * nb))
    Gc_tab[:, nb : 2 * nb], Gc_tab[:, 2 * nb :] = F.Gc, Rv.Gc
    return C_tab, Gu_tab, Gc_tab


def new_record(n_steps: int, nb: int, kappa: np.ndarray, X: np.ndarray) -> Record:
    """An empty :class:`Record` of ``n_steps`` steps whose first instant is ``X = (i, omega, q)``."""
    rec = Record(
        i=np.empty((n_steps + 1, nb)),
        omega=np.empty((n_steps + 1, nb)),
        q=np.empty((n_steps + 1, nb)),
        u=np.empty((n_steps, nb)),
        direction=np.empty((n_steps, nb)),
        forward=np.empty((n_steps, nb), dtype=bool),
        stick_loss=np.empty((n_steps, nb)),
        kappa=kappa,
    )
    rec.i[0], rec.omega[0], rec.q[0] = X
    return rec


class _Stepper:
    """The bookkeeping of :func:`integrate` for one flat batch, one named method per part of a step.

    Attributes that change during the run: ``X``/``Y`` (two (3, B) buffers taking turns: the
    state at the start and at the end of a step), ``s`` (turning direction, 0 at rest),
    ``push``/``back`` (stuck band of the resting rotors, ``(+inf, -inf)`` for the turning ones),
    ``moving``/``n_moving`` (rotors turning at the start of the step), ``s_all`` (+1/-1 when every
    rotor turns that way, else 0), ``cols`` (the table column of every row) and the coefficient
    buffers ``C``, ``Gu``, ``Gc`` gathered for them.
    """

    def __init__(self, p: ActuatorParams, disc: Discretization, state: State):
        nb = self.nb = disc.dt.shape[0]
        self.kappa = disc.kappa
        self.X, self.Y = np.zeros((3, nb)), np.zeros((3, nb))
        self.X[0], self.X[1], self.X[2] = state.i, state.omega, state.q
        self.a_s = np.ascontiguousarray(disc.S[:, 0, 0])
        self.b_s = np.ascontiguousarray(disc.S[:, 0, 1])
        self.K_t, self.J = p.K_t, np.asarray(p.J)
        self.eta_p, self.eta_n = (np.broadcast_to(np.asarray(x, dtype=float), (nb,)) for x in (p.eta_p, p.eta_n))
        self.has_tau_b = bool(np.any(p.tau_b))
        self.tau_b = np.broadcast_to(np.asarray(p.tau_b, dtype=float), (nb,)) if self.has_tau_b else 0.0
        self.C_tab, self.Gu_tab, self.Gc_tab = mode_tables(disc)
        rows = np.arange(nb)
        self.col_mode = (rows + STUCK * nb, rows + FORWARD * nb, rows + REVERSE * nb)
        self.C, self.Gu, self.Gc = np.empty((3, 3, nb)), np.empty((3, nb)), np.empty((3, nb))
        self.cols = None
        self.Ru = np.empty((3, nb))
        self.tm, self.d, self.u, self.nv = (np.empty(nb) for _ in range(4))
        self.up, self.down = np.empty(nb, dtype=bool), np.empty(nb, dtype=bool)
        self.uu = np.broadcast_to(self.u, (3, nb))  # u on every row, for Gu*u
        # gear branch of every row, two buffers: this step's and the one the present coefficients
        # were gathered for (valid while no rotor broke away or stopped since)
        self.fwd_new, self.fwd_rows = np.empty(nb, dtype=bool), np.empty(nb, dtype=bool)
        self.rows_valid = False
        self.flips = np.empty(nb, dtype=bool)
        self.moving = self.X[1] != 0.0
        self.n_moving = np.count_nonzero(self.moving)
        self.s = np.where(self.moving, np.copysign(1.0, self.X[1]), 0.0)
        self.s_all = _uniform(self.s)
        self.push, self.back = np.full(nb, np.inf), np.full(nb, -np.inf)
        if self.n_moving < nb:
            self.rest_band(np.flatnonzero(~self.moving), self.X[2])

    def rest_band(self, idx: np.ndarray, q: np.ndarray) -> None:
        """Stuck band of the rotors ``idx`` that rest at ``q``: push and backdrive thresholds."""
        tb = self.tau_b[idx] if self.has_tau_b else 0.0
        self.push[idx], self.back[idx] = stuck_band(q[idx], self.eta_p[idx], self.eta_n[idx], tb)

    def break_away(self) -> int:
        """Resting rotors whose motor torque left the stuck band start turning that way; returns
        how many did."""
        i = self.X[0]
        np.multiply(self.K_t, i, out=self.tm)
        np.greater(self.tm, self.push, out=self.up)
        np.less(self.tm, self.back, out=self.down)
        breaks = self.up | self.down
        n_breaks = np.count_nonzero(breaks)
        if n_breaks:
            self.s += self.up
            self.s -= self.down
            self.push[breaks], self.back[breaks] = np.inf, -np.inf
            self.breaks = breaks
        return n_breaks

    def stuck_step(self, i_star, v_lim) -> np.ndarray:
        """Every rotor stuck and staying stuck: only the currents change (in place); returns ``u``."""
        i, u = self.X[0], self.u
        alpha = self.a_s * i
        np.subtract(i_star, alpha, out=u)
        u /= self.b_s
        np.minimum(u, v_lim, out=u)
        np.maximum(u, -v_lim, out=u)
        np.multiply(self.b_s, u, out=i)
        i += alpha
        return u

    def select_modes(self, turning):
        """Gear branch of the turning rotors (the motor drives the bar when ``s*q + tau_b >= 0``)
        and the table column of every row; returns ``(fwd, columns)``."""
        q = self.X[2]
        s_all = self.s_all
        if s_all != 0.0 and not self.has_tau_b and (q.min() >= 0.0 if s_all > 0 else q.max() <= 0.0):
            self.rows_valid = False
            return True, self.col_mode[FORWARD]  # every rotor on the forward branch
        fwd = self.fwd_new
        np.copyto(fwd, drives_load(self.s, q, self.tau_b))
        if self.rows_valid and not np.count_nonzero(np.not_equal(fwd, self.fwd_rows, out=self.flips)):
            return fwd, self.cols  # no row changed its mode
        n_fwd = np.count_nonzero(fwd)
        nb, col_mode = self.nb, self.col_mode
        if n_fwd == nb or n_fwd == 0:
            cols = col_mode[FORWARD] if n_fwd else col_mode[REVERSE]
        else:
            cols = np.where(fwd, col_mode[FORWARD], col_mode[REVERSE])
        if turning is not True:
            cols = np.where(turning, cols, col_mode[STUCK])
        self.fwd_new, self.fwd_rows = self.fwd_rows, self.fwd_new
        self.rows_valid = True
        return fwd, cols

    def gather(self, new_cols) -> None:
        """Coefficients of the rows' new columns: all rows at once (small batches, or many rows
        changed), else only the rows that changed (a large batch whose rotors stall one by one)."""
        cols = self.cols
        self.cols = new_cols
        changed = True if cols is None else new_cols != cols
        n_changed = self.nb if cols is None else np.count_nonzero(changed)
        if self.nb <= PARTIAL_GATHER_MIN_ROWS or 8 * n_changed > self.nb:
            self.C_tab.take(new_cols, axis=2, out=self.C)
            self.Gu_tab.take(new_cols, axis=1, out=self.Gu)
            if self.has_tau_b:
                self.Gc_tab.take(new_cols, axis=1, out=self.Gc)
        elif n_changed:
            self.gather_rows(np.flatnonzero(changed), new_cols)

    def gather_rows(self, idx: np.ndarray, new_cols: np.ndarray) -> None:
        """Coefficients of the rows ``idx`` only."""
        sel = new_cols[idx]
        self.C[:, :, idx] = self.C_tab[:, :, sel]
        self.Gu[:, idx] = self.Gu_tab[:, sel]
        if self.has_tau_b:
            self.Gc[:, idx] = self.Gc_tab[:, sel]

    def advance(self, command, k: int, now: State) -> np.ndarray:
        """The step of every row with its coefficients: the state without the drive voltage, the
        voltage that brings the current to the command (clipped to the limit), then its part;
        returns ``u``."""
        X, Y, u = self.X, self.Y, self.u
        # Y = (C[:, 0]*i + C[:, 1]*omega) + C[:, 2]*q, summed in this order whatever the batch size
        # (einsum's order depends on the operands' sizes and strides)
        C, Ru = self.C, self.Ru
        np.multiply(C[:, 0], X[0], out=Y)
        np.multiply(C[:, 1], X[1], out=Ru)
        Y += Ru
        np.multiply(C[:, 2], X[2], out=Ru)
        Y += Ru
        if self.has_tau_b:
            Y += self.Gc * (self.s * self.tau_b)
        i_star, v_lim = command(k, now)
        np.subtract(i_star, Y[0], out=u)
        u /= self.Gu[0]
        np.minimum(u, v_lim, out=u)
        np.maximum(u, np.negative(v_lim, out=self.nv), out=u)
        np.multiply(self.Gu, self.uu, out=self.Ru)
        Y += self.Ru
        return u

    def still_turning(self) -> np.ndarray:
        """Rows whose rotor turns the same way at the end of the step (stuck rows have ``s = 0``)."""
        y_w = self.Y[1]
        if self.s_all > 0.0:
            return y_w > 0.0
        if self.s_all < 0.0:
            return y_w < 0.0
        return self.s * y_w > 0.0

    def stop(self, stopped: np.ndarray) -> None:
        """Rotors that stopped in the step rest at their new ``q`` from the next step on."""
        self.rest_band(np.flatnonzero(stopped), self.Y[2])
        self.s[stopped] = 0.0
        self.s_all = 0.0
        self.rows_valid = False


def integrate(
    p: ActuatorParams,
    disc: Discretization,
    drive,
    n_steps: int,
    record: bool = True,
    state: State | None = None,
    progress=None,
) -> Run:
    """Advance a flat batch ``n_steps`` fixed steps under ``drive``.

    ``drive`` provides ``command(k, state) -> (i_star, v_lim)`` (current command, already within
    ``+/- I_max``, and the voltage limit, arrays of shape (B,)) and
    ``observe(k, state, u, turning)`` after each step (``turning``: bool array, the rotor turned
    during the step, or ``True``/``False`` when every rotor of the batch did/did not). ``state``
    is updated in place; a drive that keeps a value must copy it. ``progress(k)`` (optional) is
    called every 256 steps. A drive with ``constant_command = True`` commands the same every step
    and observes nothing new once the state stops changing: when every rotor rests and a step
    leaves the currents as they were, the rest of the run repeats that step and is filled in at
    once.

    A step (the methods of :class:`_Stepper`; the tests state the same method row by row in plain
    floats and hold the two equal bit for bit, and :mod:`asc_sizing.model._kernel` is the same
    method compiled):

    1. :meth:`~_Stepper.break_away` - resting rotors whose motor torque left the stuck band
       start turning; when every rotor rests and stays, :meth:`~_Stepper.stuck_step` moves the
       currents only;
    2. :meth:`~_Stepper.select_modes` - gear branch and mode (table column) of every row, and
       :meth:`~_Stepper.gather` of their coefficients when a mode changed;
    3. :meth:`~_Stepper.advance` - the state from the coefficients, the drive voltage from the
       predicted current;
    4. :meth:`~_Stepper.still_turning` and :meth:`~_Stepper.stop` - rotors whose speed changed
       sign stop and take the stuck band of their new ``q``.

    A step costs a fixed number of numpy operations, which for the small batches of the sheet's
    checks matters more than their size; the bookkeeping keeps the number small: the stuck band
    is computed once when a rotor comes to rest; the turning direction and the set of turning
    rotors change only when rotors break away or stop; between those events a row changes its
    mode only when its gear branch flips; while every rotor turns the same way with no loss
    constant the branch test is two comparisons.
    """
    nb = disc.dt.shape[0]
    kappa = disc.kappa
    st = state if state is not None else State.rest(kappa)
    sp = _Stepper(p, disc, st)
    rec = new_record(n_steps, nb, kappa, sp.X) if record else None
    now = State(sp.X[0], sp.X[1], sp.X[2], kappa)
    command, observe = drive.command, drive.observe
    steady = getattr(drive, "constant_command", False)
    count = np.count_nonzero
    for k in range(n_steps):
        n_turn = sp.n_moving
        turning = True if n_turn == nb else sp.moving
        if n_turn < nb:  # 1. break-away
            n_breaks = sp.break_away()
            if not n_turn and not n_breaks:
                i_before = sp.X[0].copy() if steady else None
                i_star, v_lim = command(k, now)
                u = sp.stuck_step(i_star, v_lim)
                if rec is not None:
                    rec.u[k] = u
                    rec.direction[k] = 0.0
                    rec.forward[k] = True
                    rec.stick_loss[k] = 0.0
                    rec.i[k + 1], rec.omega[k + 1], rec.q[k + 1] = sp.X
                observe(k, now, u, False)
                if steady and np.array_equal(sp.X[0], i_before):
                    # a fixed point: every rotor rests and the currents no longer change, so every
                    # later step repeats this one (the segment in closed form)
                    if rec is not None:
                        rec.u[k + 1 :] = u
                        rec.direction[k + 1 :] = 0.0
                        rec.forward[k + 1 :] = True
                        rec.stick_loss[k + 1 :] = 0.0
                        rec.i[k + 2 :], rec.omega[k + 2 :], rec.q[k + 2 :] = (x[None, :] for x in sp.X)
                    break
                if progress is not None and (k & 255) == 255:
                    progress(k + 1)
                continue
            if n_breaks:
                n_turn += n_breaks
                turning = True if n_turn == nb else sp.moving | sp.breaks
                sp.s_all = _uniform(sp.s) if n_turn == nb else 0.0
                sp.rows_valid = False
        fwd, new_cols = sp.select_modes(turning)  # 2. modes and coefficients
        if new_cols is not sp.cols:
            sp.gather(new_cols)
        u = sp.advance(command, k, now)  # 3. the step
        keep = sp.still_turning()  # 4. stop
        n_keep = count(keep)
        y_w = sp.Y[1]
        if rec is not None:
            rec.u[k] = u
            rec.direction[k] = sp.s
            rec.forward[k] = np.logical_and(fwd, turning)
            rec.stick_loss[k] = np.where(keep, 0.0, 0.5 * sp.J * y_w * y_w) * turning
        if n_keep < nb:
            y_w *= keep
        if n_keep < n_turn:
            sp.stop(~keep if turning is True else turning & ~keep)
        sp.X, sp.Y = sp.Y, sp.X
        now.i, now.omega, now.q = sp.X
        sp.moving, sp.n_moving = keep, n_keep
        if rec is not None:
            rec.i[k + 1], rec.omega[k + 1], rec.q[k + 1] = sp.X
        observe(k, now, u, turning)
        if progress is not None and (k & 255) == 255:
            progress(k + 1)
    if progress is not None:
        progress(n_steps)
    final = State(sp.X[0].copy(), sp.X[1].copy(), sp.X[2].copy(), kappa)
    return Run(params=p, disc=disc, n_steps=n_steps, final=final, record=rec)


# ---------------------------------------------------------------------------- energy
@dataclass(frozen=True)
class Energy:
    """Energy terms of a recorded run, per scenario [J].

    ``electrical`` is the energy the drive delivers to the motor terminals (``u*i``), net of
    what flows back; ``regenerated`` is the part that flowed back (power ``u*i < 0``, counted
    per step). The balance is ``electrical = copper + gear + viscous + d_spring + d_kinetic +
    d_magnetic``.
    """

    electrical: np.ndarray
    regenerated: np.ndarray
    copper: np.ndarray
    gear: np.ndarray
    viscous: np.ndarray
    d_spring: np.ndarray
    d_kinetic: np.ndarray
    d_magnetic: np.ndarray

    @property
    def residual(self) -> np.ndarray:
        return self.electrical - (
            self.copper + self.gear + self.viscous + self.d_spring + self.d_kinetic + self.d_magnetic
        )


def _quadratic(W, xi):
    return np.einsum("nbj,bjk,nbk->nb", xi, W, xi)


def step_energies(run: Run) -> dict[str, np.ndarray]:
    """Per-step energy terms of a recorded run, arrays of shape (N, B) [J], exact for the
    stepped trajectory (quadratic forms of the Gramians)."""
    rec, disc, p = run.record, run.disc, run.params
    if rec is None:
        raise ValueError("energy terms need a recorded run (record=True)")
    kappa = disc.kappa
    c = rec.direction * np.asarray(p.tau_b, dtype=float)
    xi = np.stack([rec.i[:-1], rec.omega[:-1], rec.q[:-1], rec.u, c], axis=-1)  # (N, B, 5)
    zeta = xi[..., [0, 3]]
    turning, fwd = rec.turning, rec.forward
    F, R = disc.forward, disc.reverse
    charge_t = np.where(fwd, np.einsum("bj,nbj->nb", F.charge, xi), np.einsum("bj,nbj->nb", R.charge, xi))
    charge = np.where(turning, charge_t, np.einsum("bj,nbj->nb", disc.S[:, 1, :], zeta))
    i2_t = np.where(fwd, _quadratic(F.W(0), xi), _quadratic(R.W(0), xi))
    i2 = np.where(turning, i2_t, _quadratic(disc.W_s, zeta))
    w2 = np.where(turning, np.where(fwd, _quadratic(F.W(1), xi), _quadratic(R.W(1), xi)), 0.0)
    q0, q1 = rec.q[:-1], rec.q[1:]
    d_spring = (q1**2 - q0**2) / (2.0 * kappa)
    g = np.where(fwd, F.g, R.g)
    work_in = g * ((q1**2 - q0**2) / 2.0 + c * (q1 - q0)) / kappa  # integral of tau_w*omega
    gear = np.where(turning, work_in - d_spring, 0.0) + rec.stick_loss
    return {
        "electrical": rec.u * charge,
        "copper": np.asarray(p.R_total) * i2,
        "viscous": np.asarray(p.D) * w2,
        "gear": gear,
        "d_spring": d_spring,
        "charge": charge,
    }


def energy(run: Run, start: int = 0, stop: int | None = None) -> Energy:
    """Energy terms of a recorded run over steps ``start:stop`` (default: the whole run)."""
    rec, p = run.record, run.params
    e = step_energies(run)
    sl = slice(start, stop)
    s0, s1 = start, (run.n_steps if stop is None else stop)
    return Energy(
        electrical=e["electrical"][sl].sum(axis=0),
        regenerated=np.maximum(-e["electrical"][sl], 0.0).sum(axis=0),
        copper=e["copper"][sl].sum(axis=0),
        gear=e["gear"][sl].sum(axis=0),
        viscous=e["viscous"][sl].sum(axis=0),
        d_spring=e["d_spring"][sl].sum(axis=0),
        d_kinetic=0.5 * np.asarray(p.J) * (rec.omega[s1] ** 2 - rec.omega[s0] ** 2),
        d_magnetic=0.5 * np.asarray(p.L) * (rec.i[s1] ** 2 - rec.i[s0] ** 2),
    )
