"""The bench model's stepping loop as one compiled kernel: integrator, gear modes and drive.

:func:`bench_steps` advances a flat batch of bench scenarios over a range of fixed steps. It is
written in the subset of Python that numba compiles (scalar arithmetic on numpy arrays and calls
of functions that are themselves compiled: the Table 5 relations of :mod:`asc_sizing.gear` and the
step exponentials of :mod:`asc_sizing.model._zoh`); :func:`compiled` returns it compiled (cached on
disk), and the same source runs, slowly, as plain Python. Scenarios are the inner loop and every
decision (break-away, gear branch, stop, hold logic) is taken per scenario on scalars.

It is the method of :func:`asc_sizing.model._integrator.integrate` with the drives of
:mod:`asc_sizing.model._control`, operation for operation: the numpy path stays the reference, and
the tests hold the two to the same numbers bit for bit (the sign of a zero aside), so which one
runs never changes a result. :mod:`asc_sizing.model._advance` chooses and packs the arguments.

One step of scenario ``b`` (state ``i, omega, q``, turning direction ``s``, 0 at rest):

1. at rest, break away when ``K_t*i`` leaves the stuck band (:func:`asc_sizing.gear.stuck_band`);
2. turning: the branch of :func:`asc_sizing.gear.drives_load` and its step coefficients, else the
   stuck coefficients (current only); the state without drive voltage (plus the loss term
   ``Gc*s*tau_b`` when the batch has a loss constant);
3. the drive's current command and voltage limit (voltage step, bench controller with hold logic,
   or a replayed command), the deadbeat voltage clipped to the limit, the end state;
4. a turning rotor whose speed did not keep its sign stops (its kinetic energy is the stick loss)
   and takes the stuck band of its new ``q``; the drive observes the end state.

The scenarios are stepped in blocks of :data:`BLOCK` over the whole range of steps, so that a
block's tables stay in the cache. In a voltage step a rotor that rests with a current that no
longer changes has reached a fixed point: every later step repeats its last one, and the kernel
only records it (a block whose rotors all rest is done when nothing is recorded).
"""

from __future__ import annotations

import numpy as np

from asc_sizing.gear import drives_load, stuck_band
from asc_sizing.model._zoh import coefficients_row

# columns of the coefficient table ``tab`` (B, 32): one scenario's coefficients side by side
CF, GUF, GCF = 0, 9, 12  # forward branch: C (9, row-major), Gu (3), Gc (3)
CR, GUR, GCR = 15, 24, 27  # reverse branch
AS, BS = 30, 31  # stuck: end current from the current and from the voltage
N_TAB = 32
# columns of the parameter table ``par`` (B, 8)
P_KT, P_J, P_ETA_P, P_ETA_N, P_TAU_B, P_KAPPA, P_N, P_IMAX = range(8)
N_PAR = 8
# columns of the controller table ``ctl`` (B, 9)
C_KP, C_KI, C_KD, C_B, C_IBIAS, C_VLIM, C_DT, C_ASINE, C_AHOLD = range(9)
N_CTL = 9
# columns of the hold-logic table ``hld`` (B, 8)
H_KSTART, H_KEND, H_REDUCE, H_BAND, H_BAND2, H_RATE, H_SLIP, H_MARGIN1 = range(8)
N_HLD = 8
# columns of the state ``st`` (B, 8)
S_I, S_W, S_Q, S_S, S_PUSH, S_BACK, S_U, S_STILL = range(8)
N_ST = 8
# columns of the drive state ``dst`` (B, 7)
D_Z, D_WMAX, D_SSUM, D_CSUM, D_MEAN, D_IPEAK, D_ICAP = range(7)
D_LAST = 0  # voltage step: the last step in which the rotor turned (row 0, unused by that drive)
N_DST = 7
# columns of the hold state ``hst`` (B, 9)
HS_HELD, HS_REDUCING, HS_STARTED, HS_IHOLD, HS_IENTRY, HS_ISLIP, HS_IREST, HS_TPEAK, HS_DIR = range(9)
N_HST = 9
# entries of the integer settings ``opt``
O_KIND, O_HAS_TAU_B, O_M, O_HAS_SINE, O_HAS_HOLD_SHAPE, O_FOURIER, O_CAPTURE, O_KMIN, O_KMAX, O_HAS_HOLD = range(10)
O_RECORD = 10  # any record array has rows
N_OPT = 11
VOLTAGE_STEP, CONTROLLER, REPLAY = 0, 1, 2  # kinds of drive
BLOCK = 128  # scenarios stepped together over a range of steps (their tables stay in the cache)


def bench_steps(k0, k1, opt, tab, par, ctl, hld, st, dst, hst, sin_tab, cos_tab, hold_shape, cmd_i, cmd_v, rec, turned):
    """Advance every scenario from step ``k0`` to step ``k1`` (exclusive), in place.

    Parameters
    ----------
    k0 : int
        First step.
    k1 : int
        Step to stop before.
    opt : ndarray of int64, shape (N_OPT,)
        Settings: drive kind, whether the batch has a loss constant, steps per sine period, whether
        a sine and a hold reference are present, first sample of the Fourier sums (-1: none),
        sample of the current capture (-1: none), window of the hold logic, whether it is present,
        whether anything is recorded.
    tab : ndarray, shape (B, N_TAB)
        Step coefficients of the three modes.
    par : ndarray, shape (B, N_PAR)
        ``K_t`` [N*m/A], ``J`` [kg*m^2], ``eta_p``, ``eta_n`` [-], ``tau_b`` [N*m], ``kappa``
        [N*m/rad], ``n`` [-], ``I_max`` [A].
    ctl : ndarray, shape (B, N_CTL)
        Controller gains ``K_p, K_i, K_d``, setpoint weight, current bias [A], voltage limit [V],
        step [s], sine and hold amplitudes of the rotor-angle reference [rad].
    hld : ndarray, shape (B, N_HLD)
        Hold window (steps), reduction on/off, dead band and twice it [rad], current decrement per
        step [A], slip [rad], ``1 + margin``.
    st : ndarray, shape (B, N_ST)
        Integrator state (updated): ``i, omega, q, s``, stuck band, last drive voltage, settled.
    dst : ndarray, shape (B, N_DST)
        Drive state (updated): integral, largest speed, Fourier sums, mean torque, peak current,
        captured current (voltage step: row 0 the last step in which the rotor turned).
    hst : ndarray, shape (B, N_HST)
        Hold-logic state (updated).
    sin_tab : ndarray, shape (M,)
        ``sin(2*pi*m/M)``.
    cos_tab : ndarray, shape (M,)
        ``cos(2*pi*m/M)``.
    hold_shape : ndarray, shape (>= k1,)
        Shape of the hold reference per step.
    cmd_i : ndarray, shape (N, B)
        Replayed current command [A] (drive kind REPLAY; else empty).
    cmd_v : ndarray, shape (N, B)
        Replayed voltage limit [V].
    rec : tuple of ndarray
        ``i, omega, q`` (N + 1, B), ``u, direction, stick_loss`` (N, B) and ``forward`` (N, B) of
        bool; an array with no rows is not recorded.
    turned : ndarray of bool, shape (k1 - k0,)
        Scratch: whether any scenario turned in each step.
    """
    nb = tab.shape[0]
    rec_f = rec[6]
    keep_f = rec_f.shape[0] > 0
    for k in range(k0, k1):
        turned[k - k0] = False
    for b0 in range(0, nb, BLOCK):
        b1 = min(nb, b0 + BLOCK)
        tables = (tab, par, ctl, hld, st, dst, hst)
        _block(k0, k1, b0, b1, opt, tables, sin_tab, cos_tab, hold_shape, cmd_i, cmd_v, rec, turned)
    if keep_f:
        for k in range(k0, k1):
            if not turned[k - k0]:
                for b in range(nb):
                    rec_f[k, b] = True  # a step of a batch at rest (the numpy path marks it forward)


def _block(k0, k1, b0, b1, opt, tables, sin_tab, cos_tab, hold_shape, cmd_i, cmd_v, rec, turned):
    """Steps ``k0`` to ``k1`` of the scenarios ``b0`` to ``b1`` (one block, whose tables stay in cache)."""
    tab, par, ctl, hld, st, dst, hst = tables
    kind = opt[O_KIND]
    has_tau_b = opt[O_HAS_TAU_B] != 0
    m_sine = opt[O_M]
    has_sine = opt[O_HAS_SINE] != 0
    has_shape = opt[O_HAS_HOLD_SHAPE] != 0
    fourier_first = opt[O_FOURIER]
    capture_k = opt[O_CAPTURE]
    k_min = opt[O_KMIN]
    k_max = opt[O_KMAX]
    has_hold = opt[O_HAS_HOLD] != 0
    recording = opt[O_RECORD] != 0
    rec_i, rec_w, rec_q, rec_u, rec_d, rec_l, rec_f = rec
    keep_i = rec_i.shape[0] > 0
    keep_w = rec_w.shape[0] > 0
    keep_q = rec_q.shape[0] > 0
    keep_u = rec_u.shape[0] > 0
    keep_d = rec_d.shape[0] > 0
    keep_l = rec_l.shape[0] > 0
    keep_f = rec_f.shape[0] > 0
    for k in range(k0, k1):
        any_turning = False
        all_still = True
        j = k + 1
        in_window = has_hold and k_min <= k < k_max
        fourier = fourier_first >= 0 and j >= fourier_first
        sn = 0.0
        cs = 0.0
        if fourier:
            sn = sin_tab[j % m_sine]
            cs = cos_tab[j % m_sine]
        ref_sine = 0.0
        if has_sine:
            ref_sine = sin_tab[k % m_sine]
        ref_shape = hold_shape[k] if has_shape else 0.0
        for b in range(b0, b1):
            if kind == VOLTAGE_STEP and st[b, S_STILL] != 0.0:
                # a fixed point: the rotor rests and the current no longer changes, so the step
                # repeats the last one (the drive observes nothing new)
                if recording:
                    _repeat(k, b, st, rec)
                continue
            i = st[b, S_I]
            w = st[b, S_W]
            q = st[b, S_Q]
            s = st[b, S_S]
            tb = par[b, P_TAU_B]
            # 1. break-away
            if s == 0.0:
                tm = par[b, P_KT] * i
                if tm > st[b, S_PUSH]:
                    s = 1.0
                elif tm < st[b, S_BACK]:
                    s = -1.0
                if s != 0.0:
                    st[b, S_PUSH] = np.inf
                    st[b, S_BACK] = -np.inf
            turning = s != 0.0
            # 2. mode and the state without drive voltage
            forward = False
            if turning:
                any_turning = True
                forward = drives_load(s, q, tb)
                r0 = CF if forward else CR
                y0 = (tab[b, r0] * i + tab[b, r0 + 1] * w) + tab[b, r0 + 2] * q
                y1 = (tab[b, r0 + 3] * i + tab[b, r0 + 4] * w) + tab[b, r0 + 5] * q
                y2 = (tab[b, r0 + 6] * i + tab[b, r0 + 7] * w) + tab[b, r0 + 8] * q
                if has_tau_b:
                    c = s * tb
                    rc = GCF if forward else GCR
                    y0 = y0 + tab[b, rc] * c
                    y1 = y1 + tab[b, rc + 1] * c
                    y2 = y2 + tab[b, rc + 2] * c
                ru = GUF if forward else GUR
                g0 = tab[b, ru]
                g1 = tab[b, ru + 1]
                g2 = tab[b, ru + 2]
            else:
                y0 = tab[b, AS] * i
                y1 = 0.0 * w
                y2 = q
                g0 = tab[b, BS]
                g1 = 0.0
                g2 = 0.0
            # 3. the drive
            e = 0.0
            pd = 0.0
            i_raw = 0.0
            if kind == VOLTAGE_STEP:
                i_star = par[b, P_IMAX]
                v_lim = ctl[b, C_VLIM]
            elif kind == REPLAY:
                i_star = cmd_i[k, b]
                v_lim = cmd_v[k, b]
            else:
                kappa = par[b, P_KAPPA]
                theta_ref = ref_sine * ctl[b, C_ASINE] if has_sine else 0.0
                if has_shape:
                    theta_ref = theta_ref + ref_shape * ctl[b, C_AHOLD]
                b_ref = ctl[b, C_B] * theta_ref
                theta = q / kappa
                e = theta_ref - theta
                pd = (b_ref - theta) * ctl[b, C_KP] - ctl[b, C_KD] * w
                i_raw = (ctl[b, C_KI] * dst[b, D_Z] + pd) / par[b, P_KT] + ctl[b, C_IBIAS]
                i_max = par[b, P_IMAX]
                i_star = min(max(i_raw, -i_max), i_max)
                v_lim = ctl[b, C_VLIM]
                if in_window:
                    i_star = _hold(k, b, hld, hst, dst, ctl, par, e, pd, theta, w, i_star)
                elif has_hold and hst[b, HS_HELD] != 0.0:
                    _release(b, hst, dst, ctl, par, pd)
                    hst[b, HS_HELD] = 0.0
            u = (i_star - y0) / g0
            u = min(u, v_lim)
            u = max(u, -v_lim)
            y0 = y0 + g0 * u
            y1 = y1 + g1 * u
            y2 = y2 + g2 * u
            # 4. stop
            stick = 0.0
            s_step = s
            if turning and not s * y1 > 0.0:
                stick = 0.5 * par[b, P_J] * y1 * y1
                y1 = y1 * 0.0
                s = 0.0
                push, back = stuck_band(y2, par[b, P_ETA_P], par[b, P_ETA_N], tb)
                st[b, S_PUSH] = push
                st[b, S_BACK] = back
            st[b, S_I] = y0
            st[b, S_W] = y1
            st[b, S_Q] = y2
            st[b, S_S] = s
            if (not turning) and y0 == i:  # at rest, the current unchanged: a fixed point from now on
                st[b, S_U] = u
                st[b, S_STILL] = 1.0
            else:
                all_still = False
            if recording:
                if keep_u:
                    rec_u[k, b] = u
                if keep_d:
                    rec_d[k, b] = s_step
                if keep_f:
                    rec_f[k, b] = forward
                if keep_l:
                    rec_l[k, b] = stick
                if keep_i:
                    rec_i[j, b] = y0
                if keep_w:
                    rec_w[j, b] = y1
                if keep_q:
                    rec_q[j, b] = y2
            # the drive observes the end of the step
            if kind == VOLTAGE_STEP:
                dst[b, D_WMAX] = max(dst[b, D_WMAX], y1)
                if turning:
                    dst[b, D_LAST] = float(k)
                else:
                    dst[b, D_LAST] = max(dst[b, D_LAST], 0.0)
            elif kind == CONTROLLER:
                se = 1.0 if e > 0.0 else (-1.0 if e < 0.0 else 0.0)
                frozen = se * i_raw >= par[b, P_IMAX] or se * u >= ctl[b, C_VLIM]
                if has_hold and hst[b, HS_HELD] != 0.0:
                    frozen = True
                if not frozen:
                    dst[b, D_Z] = dst[b, D_Z] + e * ctl[b, C_DT]
                dst[b, D_WMAX] = max(dst[b, D_WMAX], y1)
                if fourier:
                    torque = par[b, P_N] * y2
                    dst[b, D_SSUM] = dst[b, D_SSUM] + torque * sn
                    dst[b, D_CSUM] = dst[b, D_CSUM] + torque * cs
                    dst[b, D_MEAN] = dst[b, D_MEAN] + torque
                    dst[b, D_IPEAK] = max(dst[b, D_IPEAK], abs(y0))
                if j == capture_k:
                    dst[b, D_ICAP] = y0
        if any_turning:
            turned[k - k0] = True
        if kind == VOLTAGE_STEP and all_still and not recording:
            return  # every scenario of the block is at its fixed point


def _repeat(k, b, st, rec):
    """Record step ``k`` of a scenario at its fixed point: the values of the step before."""
    rec_i, rec_w, rec_q, rec_u, rec_d, rec_l, rec_f = rec
    if rec_u.shape[0] > 0:
        rec_u[k, b] = st[b, S_U]
    if rec_d.shape[0] > 0:
        rec_d[k, b] = 0.0
    if rec_f.shape[0] > 0:
        rec_f[k, b] = False
    if rec_l.shape[0] > 0:
        rec_l[k, b] = 0.0
    if rec_i.shape[0] > 0:
        rec_i[k + 1, b] = st[b, S_I]
    if rec_w.shape[0] > 0:
        rec_w[k + 1, b] = st[b, S_W]
    if rec_q.shape[0] > 0:
        rec_q[k + 1, b] = st[b, S_Q]


def _release(b, hst, dst, ctl, par, pd):
    """Bumpless hand-over from the held current back to the PID controller."""
    ki = ctl[b, C_KI]
    dst[b, D_Z] = ((hst[b, HS_IHOLD] - ctl[b, C_IBIAS]) * par[b, P_KT] - pd) / (ki if ki > 0.0 else 1.0)


def _hold(k, b, hld, hst, dst, ctl, par, e, pd, theta, w, i_pid):
    """Dead band and holding-current reduction of scenario ``b`` at step ``k`` (inside the batch's
    hold window); returns the current command (Sec. 3.5, 4.2;
    :class:`asc_sizing.model._control.HoldLogic`)."""
    in_row = hld[b, H_KSTART] <= k < hld[b, H_KEND]
    abs_e = abs(e)
    held = hst[b, HS_HELD] != 0.0
    enter = in_row and abs_e <= hld[b, H_BAND] and not held
    if enter:
        first = hst[b, HS_STARTED] == 0.0
        hst[b, HS_IHOLD] = i_pid
        if first:
            hst[b, HS_IENTRY] = i_pid
        hst[b, HS_TPEAK] = theta
        hst[b, HS_DIR] = -1.0 if i_pid < 0.0 else 1.0
        hst[b, HS_REDUCING] = hld[b, H_REDUCE] if first else 0.0
        if first:
            hst[b, HS_STARTED] = 1.0
    keep = in_row and abs_e <= hld[b, H_BAND2]
    release = held and not keep
    if release:
        _release(b, hst, dst, ctl, par, pd)
    if enter or release:
        held = (held or enter) and keep
        hst[b, HS_HELD] = 1.0 if held else 0.0
    if held and hst[b, HS_REDUCING] != 0.0:
        sg = hst[b, HS_DIR]
        hst[b, HS_TPEAK] = sg * max(sg * hst[b, HS_TPEAK], sg * theta)
        if w == 0.0 or enter:
            hst[b, HS_IREST] = hst[b, HS_IHOLD]
        if sg * (hst[b, HS_TPEAK] - theta) > hld[b, H_SLIP]:
            hst[b, HS_ISLIP] = hst[b, HS_IREST]
            hst[b, HS_IHOLD] = hst[b, HS_IREST] * hld[b, H_MARGIN1]
            hst[b, HS_REDUCING] = 0.0
        else:
            hst[b, HS_IHOLD] = sg * max(sg * hst[b, HS_IHOLD] - hld[b, H_RATE], 0.0)
    if held:
        i_max = par[b, P_IMAX]
        return min(max(hst[b, HS_IHOLD], -i_max), i_max)
    return i_pid


def exponentials(X, s, out):
    """:func:`asc_sizing.model._zoh.coefficients_row` of every column of ``X`` (15, B) into ``out``."""
    for b in range(X.shape[1]):
        r = coefficients_row(
            (
                X[0, b],
                X[1, b],
                X[2, b],
                X[3, b],
                X[4, b],
                X[5, b],
                X[6, b],
                X[7, b],
                X[8, b],
                X[9, b],
                X[10, b],
                X[11, b],
                X[12, b],
                X[13, b],
                X[14, b],
            ),
            s[b],
        )
        for j in range(15):
            out[j, b] = r[j]


_COMPILED: dict[str, object] = {}
_HELPERS_REGISTERED = False


def compiled(name: str):
    """The kernel ``name`` (``bench_steps`` or ``exponentials``) compiled by numba (cached on disk).

    numba is imported here and nowhere else in the model; the functions it calls are registered
    as compilable first. Raises ImportError when numba is not installed.
    """
    global _HELPERS_REGISTERED
    if name not in _COMPILED:
        from asc_sizing._fast import import_numba

        numba = import_numba()
        from numba.extending import register_jitable

        if not _HELPERS_REGISTERED:
            from asc_sizing import _fast
            from asc_sizing.model import _zoh

            _fast.register_gear()
            for fn in (_zoh.mm3, _zoh.mv3, _zoh.lu3, _zoh.solve3, _zoh.comb3, _zoh.pade, _zoh.square):
                register_jitable(fn)
            register_jitable(_zoh.coefficients_row)
            for fn in (_hold, _release, _repeat, _block):
                register_jitable(fn)
            _HELPERS_REGISTERED = True
        fn = {"bench_steps": bench_steps, "exponentials": exponentials}[name]
        _COMPILED[name] = numba.njit(cache=True, nogil=True, error_model="numpy")(fn)
    return _COMPILED[name]
