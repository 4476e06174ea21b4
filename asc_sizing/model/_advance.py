"""One entry point for a bench-model run: the compiled kernel or the numpy integrator, same numbers.

:func:`advance` discretizes a flat batch and advances it under a drive
(:class:`~asc_sizing.model._control.VoltageStep`, :class:`~asc_sizing.model._control.BenchController`
or :class:`Replay`). It runs :func:`asc_sizing.model._kernel.bench_steps` compiled when the run is
long enough to pay for numba's import (:func:`asc_sizing._fast.use_compiled`), else the numpy
reference :func:`asc_sizing.model._integrator.integrate`; the two give the same bits (the sign of
a zero aside), so a result never depends on the path. The kernel leaves the drive's probes
(largest speed, Fourier sums, hold currents, ...) in the drive object, as the numpy path does.
"""

from __future__ import annotations

import math

import numpy as np

from asc_sizing import _fast
from asc_sizing.gear import stuck_band
from asc_sizing.model._control import BenchController, VoltageStep
from asc_sizing.model._integrator import Run, State, discretize, integrate, new_record
from asc_sizing.model.params import ActuatorParams

# numpy path, CPU time per step [s]: a fixed cost and a cost per scenario (measured, 2 cores)
NUMPY_STEP_COST = {"voltage_step": (15e-6, 15e-9), "controller": (40e-6, 50e-9), "replay": (15e-6, 15e-9)}
PROGRESS_CHUNK = 1 << 20  # scenario-steps between progress calls of the kernel


class Replay:
    """A drive that replays a current command and a voltage limit per step and scenario.

    Parameters
    ----------
    i_star : ndarray, shape (N, B)
        Current command of every step [A], within ``+/- I_max``.
    v_lim : ndarray, shape (N, B)
        Voltage limit of every step [V].
    """

    def __init__(self, i_star, v_lim):
        self.i_star = np.ascontiguousarray(i_star, dtype=float)
        self.v_lim = np.ascontiguousarray(v_lim, dtype=float)

    def command(self, k, state):
        return self.i_star[k], self.v_lim[k]

    def observe(self, k, state, u, turning):
        pass


def _kind(drive) -> str | None:
    if isinstance(drive, VoltageStep):
        return "voltage_step"
    if isinstance(drive, BenchController):
        return "controller"
    if isinstance(drive, Replay):
        return "replay"
    return None


def numpy_seconds(kind: str, n_rows: int, n_steps: int) -> float:
    """Estimated CPU time of the numpy path [s] (:data:`NUMPY_STEP_COST`)."""
    fixed, per_row = NUMPY_STEP_COST[kind]
    return n_steps * (fixed + per_row * n_rows)


def _compiled_exponentials(X: np.ndarray, s: np.ndarray) -> np.ndarray:
    from asc_sizing.model import _kernel

    out = np.empty(X.shape)
    _kernel.compiled("exponentials")(np.ascontiguousarray(X), np.ascontiguousarray(s, dtype=np.int64), out)
    return out


def advance(
    p: ActuatorParams,
    dt,
    drive,
    n_steps: int,
    record: bool = True,
    state: State | None = None,
    progress=None,
    compiled: bool | None = None,
    what: str = "transient model",
) -> Run:
    """Discretize the flat batch ``p`` with steps ``dt`` [s] and advance it ``n_steps`` under ``drive``.

    Parameters
    ----------
    p : ActuatorParams
        Flat batch (1-D fields or scalars).
    dt : array_like, shape (B,)
        Step of every scenario [s].
    drive : VoltageStep, BenchController or Replay
        The drive (its probes are updated in place).
    n_steps : int
        Steps.
    record : bool
        Keep the time series (:class:`~asc_sizing.model._integrator.Record`).
    state : State, optional
        Initial state (default at rest).
    progress : callable, optional
        ``progress(steps_done)``.
    compiled : bool, optional
        True: the compiled kernel; False: the numpy integrator; None: by the estimated cost.
    what : str
        What runs, for the notice of a long run without numba.

    Returns
    -------
    Run
    """
    dt = np.ascontiguousarray(np.asarray(dt, dtype=float))
    kind = _kind(drive)
    if compiled is None:
        compiled = kind is not None and _fast.use_compiled(numpy_seconds(kind, dt.shape[0], n_steps), what)
    if not compiled or kind is None:
        return integrate(p, discretize(p, dt), drive, n_steps, record=record, state=state, progress=progress)
    disc = discretize(p, dt, exponentials=_compiled_exponentials)
    return _run_kernel(p, disc, drive, kind, n_steps, record, state, progress)


def _full(x, nb: int) -> np.ndarray:
    return np.broadcast_to(np.asarray(x, dtype=float), (nb,))


def _run_kernel(p, disc, drive, kind, n_steps, record, state, progress) -> Run:
    from asc_sizing.model import _kernel as K  # noqa: N812 (the kernel's table names, K.CF, K.S_I, ...)

    nb = disc.dt.shape[0]
    kappa = disc.kappa
    st0 = state if state is not None else State.rest(kappa)
    tab = np.empty((nb, K.N_TAB))
    tab[:, K.CF : K.CF + 9] = (disc.forward.C.reshape(9, nb)).T
    tab[:, K.GUF : K.GUF + 3] = (disc.forward.Gu).T
    tab[:, K.GCF : K.GCF + 3] = (disc.forward.Gc).T
    tab[:, K.CR : K.CR + 9] = (disc.reverse.C.reshape(9, nb)).T
    tab[:, K.GUR : K.GUR + 3] = (disc.reverse.Gu).T
    tab[:, K.GCR : K.GCR + 3] = (disc.reverse.Gc).T
    tab[:, K.AS] = disc.S[:, 0, 0]
    tab[:, K.BS] = disc.S[:, 0, 1]
    has_tau_b = bool(np.any(p.tau_b))
    par = np.empty((nb, K.N_PAR))
    par[:, K.P_KT] = _full(p.K_t, nb)
    par[:, K.P_J] = _full(p.J, nb)
    par[:, K.P_ETA_P] = _full(p.eta_p, nb)
    par[:, K.P_ETA_N] = _full(p.eta_n, nb)
    par[:, K.P_TAU_B] = _full(p.tau_b, nb) if has_tau_b else 0.0
    par[:, K.P_KAPPA] = _full(kappa, nb)
    par[:, K.P_N] = _full(p.n, nb)
    par[:, K.P_IMAX] = _full(p.I_max, nb)
    st = np.zeros((nb, K.N_ST))
    st[:, K.S_I], st[:, K.S_W], st[:, K.S_Q] = st0.i, st0.omega, st0.q
    moving = st[:, K.S_W] != 0.0
    st[:, K.S_S] = np.where(moving, np.copysign(1.0, st[:, K.S_W]), 0.0)
    push, back = stuck_band(st[:, K.S_Q], par[:, K.P_ETA_P], par[:, K.P_ETA_N], par[:, K.P_TAU_B])
    st[:, K.S_PUSH] = np.where(moving, np.inf, push)
    st[:, K.S_BACK] = np.where(moving, -np.inf, back)
    opt = np.zeros(K.N_OPT, dtype=np.int64)
    opt[K.O_HAS_TAU_B] = has_tau_b
    opt[K.O_FOURIER] = opt[K.O_CAPTURE] = -1
    opt[K.O_M] = 1
    ctl = np.zeros((nb, K.N_CTL))
    dst = np.zeros((nb, K.N_DST))
    hld = np.zeros((1, K.N_HLD))
    hst = np.zeros((1, K.N_HST))
    sin_tab = cos_tab = hold_shape = np.zeros(1)
    cmd_i = cmd_v = np.zeros((0, nb))
    if kind == "voltage_step":
        opt[K.O_KIND] = K.VOLTAGE_STEP
        par[:, K.P_IMAX] = _full(drive.i_star, nb)
        ctl[:, K.C_VLIM] = _full(drive.v_lim, nb)
        dst[:, K.D_WMAX] = drive.omega_max
        dst[:, K.D_LAST] = drive.last_turning
    elif kind == "replay":
        opt[K.O_KIND] = K.REPLAY
        cmd_i, cmd_v = drive.i_star, drive.v_lim
    else:
        opt[K.O_KIND] = K.CONTROLLER
        hld, hst, sin_tab, cos_tab, hold_shape = _pack_controller(K, drive, nb, n_steps, opt, par, ctl, dst)
    rec = new_record(n_steps, nb, kappa, st[:, 0:3].T) if record else None
    empty2 = np.zeros((0, nb))
    if rec is not None:
        arrays = (rec.i, rec.omega, rec.q, rec.u, rec.direction, rec.stick_loss, rec.forward)
    else:
        arrays = (empty2, empty2, empty2, empty2, empty2, empty2, np.zeros((0, nb), dtype=bool))
    opt[K.O_RECORD] = rec is not None
    steps = K.compiled("bench_steps")
    chunk = n_steps if progress is None else max(256, PROGRESS_CHUNK // max(nb, 1))
    turned = np.zeros(min(chunk, n_steps), dtype=bool)
    k = 0
    while k < n_steps:
        k1 = min(n_steps, k + chunk)
        steps(k, k1, opt, tab, par, ctl, hld, st, dst, hst, sin_tab, cos_tab, hold_shape, cmd_i, cmd_v, arrays, turned)
        k = k1
        if progress is not None:
            progress(k)
    if kind == "voltage_step":
        drive.omega_max[...] = dst[:, K.D_WMAX]
        drive.last_turning[...] = dst[:, K.D_LAST]
    elif kind == "controller":
        _unpack_controller(K, drive, dst, hst)
    final = State(st[:, K.S_I].copy(), st[:, K.S_W].copy(), st[:, K.S_Q].copy(), kappa)
    return Run(params=p, disc=disc, n_steps=n_steps, final=final, record=rec)


def _pack_controller(K, ctrl: BenchController, nb, n_steps, opt, par, ctl, dst):
    """Settings and state of a :class:`BenchController` in the kernel's tables."""
    par[:, K.P_IMAX] = _full(ctrl.I_max, nb)
    par[:, K.P_KT] = _full(ctrl.K_t, nb)
    par[:, K.P_N] = _full(ctrl.n, nb)
    ctl[:, K.C_KP], ctl[:, K.C_KI], ctl[:, K.C_KD] = (_full(g, nb) for g in (ctrl.K_p, ctrl.K_i, ctrl.K_d))
    ctl[:, K.C_B] = _full(ctrl.b, nb)
    ctl[:, K.C_IBIAS] = _full(ctrl.i_bias, nb)
    ctl[:, K.C_VLIM] = _full(ctrl.v_lim, nb)
    ctl[:, K.C_DT] = _full(ctrl.dt, nb)
    sin_tab = cos_tab = np.zeros(1)
    if ctrl.a_sine is not None or ctrl.fourier_first is not None:
        M = int(ctrl.M)
        opt[K.O_M] = M
        sin_tab = np.array([math.sin(2.0 * math.pi * (m % M) / M) for m in range(M)])
        cos_tab = np.array([math.cos(2.0 * math.pi * (m % M) / M) for m in range(M)])
    if ctrl.a_sine is not None:
        opt[K.O_HAS_SINE] = 1
        ctl[:, K.C_ASINE] = _full(ctrl.a_sine, nb)
    hold_shape = np.zeros(1)
    if ctrl.a_hold is not None:
        opt[K.O_HAS_HOLD_SHAPE] = 1
        ctl[:, K.C_AHOLD] = _full(ctrl.a_hold, nb)
        hold_shape = np.ascontiguousarray(ctrl.hold_shape, dtype=float)
        if hold_shape.shape[0] < n_steps:
            raise ValueError("the hold reference is shorter than the run")
    if ctrl.fourier_first is not None:
        opt[K.O_FOURIER] = int(ctrl.fourier_first)
    if ctrl.capture_k is not None:
        opt[K.O_CAPTURE] = int(ctrl.capture_k)
    dst[:, K.D_Z] = ctrl.z
    dst[:, K.D_WMAX] = ctrl.omega_max
    dst[:, K.D_SSUM], dst[:, K.D_CSUM] = ctrl._sc_sum
    dst[:, K.D_MEAN] = ctrl.mean
    dst[:, K.D_IPEAK] = ctrl.i_peak
    dst[:, K.D_ICAP] = ctrl.i_captured
    h = ctrl.hold
    hld = np.zeros((1, K.N_HLD))
    hst = np.zeros((1, K.N_HST))
    if h is not None:
        opt[K.O_HAS_HOLD] = 1
        opt[K.O_KMIN], opt[K.O_KMAX] = h._k_min, h._k_max
        hld = np.empty((nb, K.N_HLD))
        hld[:, K.H_KSTART], hld[:, K.H_KEND] = h.k_start, h.k_end
        hld[:, K.H_REDUCE] = h.reduce
        hld[:, K.H_BAND], hld[:, K.H_BAND2] = _full(h.band, nb), _full(h._band2, nb)
        hld[:, K.H_RATE], hld[:, K.H_SLIP] = _full(h.rate_dt, nb), _full(h.slip, nb)
        hld[:, K.H_MARGIN1] = _full(h._margin1, nb)
        hst = np.empty((nb, K.N_HST))
        hst[:, K.HS_HELD], hst[:, K.HS_REDUCING], hst[:, K.HS_STARTED] = h.held, h.reducing, h.started
        hst[:, K.HS_IHOLD], hst[:, K.HS_IENTRY], hst[:, K.HS_ISLIP] = h.i_hold, h.i_entry, h.i_slip
        hst[:, K.HS_IREST], hst[:, K.HS_TPEAK], hst[:, K.HS_DIR] = h.i_at_rest, h.theta_peak, h.direction
    return hld, hst, sin_tab, cos_tab, hold_shape


def _unpack_controller(K, ctrl: BenchController, dst, hst) -> None:
    """The kernel's drive state back into the controller (its probes, as the numpy path leaves them)."""
    ctrl.z = dst[:, K.D_Z].copy()
    ctrl.omega_max = dst[:, K.D_WMAX].copy()
    ctrl._sc_sum = np.stack([dst[:, K.D_SSUM], dst[:, K.D_CSUM]])
    ctrl.mean = dst[:, K.D_MEAN].copy()
    ctrl.i_peak = dst[:, K.D_IPEAK].copy()
    ctrl.i_captured = dst[:, K.D_ICAP].copy()
    h = ctrl.hold
    if h is not None:
        h.held = hst[:, K.HS_HELD] != 0.0
        h.reducing = hst[:, K.HS_REDUCING] != 0.0
        h.started = hst[:, K.HS_STARTED] != 0.0
        h.i_hold, h.i_entry, h.i_slip = hst[:, K.HS_IHOLD].copy(), hst[:, K.HS_IENTRY].copy(), hst[:, K.HS_ISLIP].copy()
        h.i_at_rest, h.theta_peak, h.direction = (
            hst[:, K.HS_IREST].copy(),
            hst[:, K.HS_TPEAK].copy(),
            hst[:, K.HS_DIR].copy(),
        )
        ctrl._held = h.held
        ctrl._n_held = int(np.count_nonzero(h.held))
