"""The coupled drive loop: body roll and both actuators, one fixed step per control period.

:func:`drive_loop` is written in the subset of Python that numba compiles: scalar arithmetic on
numpy arrays and calls of the Table 5 relations of :mod:`asc_sizing.gear` (compiled with it).
:func:`loop` returns it either as it is (the reference path, run by
CPython) or compiled by numba (the fast path, cached on disk); both run the same source, the
same operations in the same order, and a test holds their results together. numba is an
optional extra (``fast``: ``pip install -e '.[fast]'`` in a clone), imported only here.

Step (``dt`` = control period; the step matrices come from :mod:`asc_sizing.drive.discrete`)
-----------------------------------------------------------------------------------------------
1. Gear mode of each actuator at the start of the step (the rules of
   :mod:`asc_sizing.model._integrator`): a resting rotor breaks away when the motor torque
   ``K_t*i`` leaves the stuck band ``[backdrive, push]`` of the present bar torque (Table 5
   solved for ``tau_w``, :func:`asc_sizing.gear.turning_threshold`); a turning rotor is on
   the forward branch when ``s*q + tau_b >= 0``. A passive (held) actuator never breaks away.
2. The state at the end of the step with zero drive voltage, from the exact step matrix of the
   mode pair; the angle controller and hold logic give each current command; the deadbeat drive
   voltage ``u = (i* - i_end(0))/d(i_end)/du`` clipped to ``+/- V``; the end state.
3. A rotor whose speed changed sign in the step stops (``omega = 0``); its kinetic energy is
   booked as gear loss. Integral action, accumulators, records.

Controller (per actuator, rotor angle ``theta = q/kappa - n*(phi - phi_u)/gamma``, reference ``theta*``)
----------------------------------------------------------------------------------------------
``i* = clip((K_p*(b*theta* - theta) + K_i*z - K_d*omega)/K_t, +/- I_max)``, ``z`` the integral
of ``theta* - theta`` (frozen while a limit acts in the direction of the error or the current is
held). Hold logic (Sec. 3.5, 4.2): while the target is constant (it moved by at most ``still``
in the step) and the angle is within ``band`` of it, the controller holds the current it was
commanding; with reduction it lowers it by ``rate_dt`` per step until the bar turns the rotor
back by ``slip`` from the furthest angle reached, then holds ``(1 + margin)`` times the current
of the last step at rest. Leaving ``2*band`` or a moving target hands back to the PID
controller (bumpless).
"""

from __future__ import annotations

import numpy as np

from asc_sizing.gear import drives_load, stuck_band

# parameter columns of the (2, NP) actuator table
R, L, KT, J, N, ETA_P, ETA_N, TAU_B, KAPPA, V, I_MAX, GAMMA = range(12)
KP, KI, KD, B, BAND, RATE_DT, SLIP, MARGIN, STILL, DT = range(12, 22)
NP = 22
# channels of the decimated record
REC_PHI, REC_TH0, REC_TH1, REC_T0, REC_T1, REC_I0, REC_I1, REC_P0, REC_P1, REC_H0, REC_H1 = range(11)
N_REC = 11
# accumulator columns per (segment, axle): net electrical energy, regenerated energy, sum i^2*dt,
# steps held, duration, largest |i|
ACC_E, ACC_REGEN, ACC_I2, ACC_HELD, ACC_TIME, ACC_IPEAK = range(6)
N_ACC = 6


def drive_loop(T, P, theta_ref, a_y, segment, passive, reduce, acc, rec, rec_every, X, U, S, MODE, STICK):
    """Run the coupled loop over ``a_y.shape[0]`` steps from rest.

    Parameters
    ----------
    T : ndarray (9, ns + 4, ns + 5)
        Step matrices of the nine mode pairs (``3*mode_front + mode_rear``; 0 stuck, 1 forward,
        2 reverse): end ``(i0, w0, q0, i1, w1, q1, phi, phi', [phi_u0, phi_u1,] Q0, Q1, Theta0,
        Theta1)`` from the start state (``ns`` = 8, or 10 with compliant tyres) and the inputs
        ``(u0, u1, c0, c1, a_y)``.
    P : ndarray (2, NP)
        Actuator and controller parameters (columns named at the top of this module).
    theta_ref : ndarray (N, 2)
        Rotor-angle reference of each step [rad].
    a_y : ndarray (N,)
        Lateral acceleration held over each step [m/s^2].
    segment : ndarray (N,) int64
        Accumulator row of each step (road class; 0 for a single manoeuvre).
    passive, reduce : int
        1: actuators held (normal stabilizers); 1: holding-current reduction on.
    acc : ndarray (n_segments, 2, N_ACC)
        Accumulators, added to.
    rec : ndarray (ceil(N/rec_every), N_REC)
        Decimated record: state at the start of every ``rec_every``-th step, power of that step.
    X, U, S, MODE, STICK : ndarray
        Full record (shapes (N+1, ns), (N, 2), (N, 2), (N, 2), (N, 2)) when ``X.shape[0] > 0``:
        states, drive voltages, turning directions, gear modes, stick losses [J].
    """
    n_steps = a_y.shape[0]
    full = X.shape[0] > 0
    ns = T.shape[2] - 5  # states: 8, or 10 with the axle rolls of compliant tyres
    x = np.zeros(ns)
    y = np.zeros(ns + 2)  # end state and charges (the rotor turns of T serve the energy terms)
    phu = np.zeros(2)  # axle roll on the tyres (0 with rigid tyres)
    s = np.zeros(2)  # turning direction, 0 at rest
    mode = np.zeros(2, dtype=np.int64)
    z = np.zeros(2)
    held = np.zeros(2, dtype=np.int64)
    reducing = np.zeros(2, dtype=np.int64)
    i_hold = np.zeros(2)
    i_rest = np.zeros(2)
    th_peak = np.zeros(2)
    dirn = np.ones(2)
    e_k = np.zeros(2)
    i_raw = np.zeros(2)
    i_cmd = np.zeros(2)
    u = np.zeros(2)
    if full:
        for j in range(ns):
            X[0, j] = 0.0
    for k in range(n_steps):
        ay = a_y[k]
        seg = segment[k]
        phi = x[6]
        if ns > 8:
            phu[0] = x[8]
            phu[1] = x[9]
        # 1. gear modes
        for a in range(2):
            if s[a] == 0.0 and passive == 0:
                tm = P[a, KT] * x[3 * a]
                push, back = stuck_band(x[3 * a + 2], P[a, ETA_P], P[a, ETA_N], P[a, TAU_B])
                if tm > push:
                    s[a] = 1.0
                elif tm < back:
                    s[a] = -1.0
            if s[a] == 0.0:
                mode[a] = 0
            elif drives_load(s[a], x[3 * a + 2], P[a, TAU_B]):
                mode[a] = 1
            else:
                mode[a] = 2
        Tm = T[3 * mode[0] + mode[1]]
        c0 = s[0] * P[0, TAU_B]
        c1 = s[1] * P[1, TAU_B]
        # 2. end state without drive voltage
        for r in range(ns + 2):
            acc_r = Tm[r, ns + 2] * c0 + Tm[r, ns + 3] * c1 + Tm[r, ns + 4] * ay
            for j in range(ns):
                acc_r += Tm[r, j] * x[j]
            y[r] = acc_r
        # controller and hold logic
        for a in range(2):
            base = 3 * a
            if passive != 0:
                i_cmd[a] = 0.0
                i_raw[a] = 0.0
                e_k[a] = 0.0
                continue
            kap = P[a, KAPPA]
            theta = x[base + 2] / kap - P[a, N] * (phi - phu[a]) / P[a, GAMMA]
            w = x[base + 1]
            tr = theta_ref[k, a]
            tr_prev = theta_ref[k - 1, a] if k > 0 else tr
            e = tr - theta
            e_k[a] = e
            pd = P[a, KP] * (P[a, B] * tr - theta) - P[a, KD] * w
            raw = (pd + P[a, KI] * z[a]) / P[a, KT]
            i_raw[a] = raw
            imax = P[a, I_MAX]
            cmd = min(max(raw, -imax), imax)
            still = abs(tr - tr_prev) <= P[a, STILL]
            band = P[a, BAND]
            if held[a] != 0 and (abs(e) > 2.0 * band or not still):
                held[a] = 0
                if P[a, KI] > 0.0:
                    z[a] = (i_hold[a] * P[a, KT] - pd) / P[a, KI]
            if held[a] == 0 and abs(e) <= band and still:
                held[a] = 1
                i_hold[a] = cmd
                i_rest[a] = cmd
                th_peak[a] = theta
                dirn[a] = -1.0 if cmd < 0.0 else 1.0
                reducing[a] = reduce
            if held[a] != 0:
                if reducing[a] != 0:
                    sg = dirn[a]
                    th_peak[a] = sg * max(sg * th_peak[a], sg * theta)
                    if w == 0.0:
                        i_rest[a] = i_hold[a]
                    if sg * (th_peak[a] - theta) > P[a, SLIP]:
                        i_hold[a] = i_rest[a] * (1.0 + P[a, MARGIN])
                        reducing[a] = 0
                    else:
                        i_hold[a] = sg * max(sg * i_hold[a] - P[a, RATE_DT], 0.0)
                cmd = min(max(i_hold[a], -imax), imax)
            i_cmd[a] = cmd
        # deadbeat drive voltages
        for a in range(2):
            base = 3 * a
            ua = (i_cmd[a] - y[base]) / Tm[base, ns + a]
            va = P[a, V]
            u[a] = min(max(ua, -va), va)
        for r in range(ns + 2):
            y[r] += Tm[r, ns] * u[0] + Tm[r, ns + 1] * u[1]
        # 3. stops, integral action, accumulators
        for a in range(2):
            base = 3 * a
            stick = 0.0
            if s[a] != 0.0 and s[a] * y[base + 1] <= 0.0:
                stick = 0.5 * P[a, J] * y[base + 1] * y[base + 1]
                y[base + 1] = 0.0
                if full:
                    S[k, a] = s[a]
                s[a] = 0.0
            elif full:
                S[k, a] = s[a]
            if full:
                U[k, a] = u[a]
                MODE[k, a] = mode[a]
                STICK[k, a] = stick
            if passive == 0 and held[a] == 0:
                e = e_k[a]
                se = 1.0 if e > 0.0 else (-1.0 if e < 0.0 else 0.0)
                if not (se * i_raw[a] >= P[a, I_MAX] or se * u[a] >= P[a, V]):
                    z[a] += e * P[a, DT]
            energy = u[a] * y[ns + a]
            dt = P[a, DT]
            acc[seg, a, ACC_E] += energy
            if energy < 0.0:
                acc[seg, a, ACC_REGEN] -= energy
            i_end = y[base]
            acc[seg, a, ACC_I2] += i_end * i_end * dt
            acc[seg, a, ACC_HELD] += held[a] * dt
            acc[seg, a, ACC_TIME] += dt
            if abs(i_end) > acc[seg, a, ACC_IPEAK]:
                acc[seg, a, ACC_IPEAK] = abs(i_end)
        if k % rec_every == 0:
            j = k // rec_every
            rec[j, REC_PHI] = phi
            for a in range(2):
                base = 3 * a
                rec[j, REC_TH0 + a] = (x[base + 2] / P[a, KAPPA] - P[a, N] * (phi - phu[a]) / P[a, GAMMA]) / P[a, N]
                rec[j, REC_T0 + a] = P[a, N] * x[base + 2]
                rec[j, REC_I0 + a] = x[base]
                rec[j, REC_P0 + a] = u[a] * y[ns + a] / P[a, DT]
                rec[j, REC_H0 + a] = held[a]
        for j in range(ns):
            x[j] = y[j]
        if full:
            for j in range(ns):
                X[k + 1, j] = x[j]


def lowpass(x, alpha, out):
    """First-order low-pass ``out[k] = out[k-1] + alpha*(x[k] - out[k-1])``, ``out[-1] = x[0]``."""
    prev = x[0] if x.shape[0] else 0.0
    for k in range(x.shape[0]):
        prev = prev + alpha * (x[k] - prev)
        out[k] = prev


_COMPILED: dict[str, object] = {}


def numba_available() -> bool:
    """Whether the compiled path can be used (numba importable)."""
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


def loop(name: str = "drive_loop", compiled: bool | None = None):
    """The kernel ``name`` (``drive_loop`` or ``lowpass``): compiled by numba when ``compiled``
    is True (or None and numba is installed), else the Python function itself."""
    fn = {"drive_loop": drive_loop, "lowpass": lowpass}[name]
    if compiled is None:
        compiled = numba_available()
    if not compiled:
        return fn
    if name not in _COMPILED:
        from asc_sizing import _fast

        numba = _fast.import_numba()
        _fast.register_gear()
        _COMPILED[name] = numba.njit(cache=True, nogil=True)(fn)
    return _COMPILED[name]
