"""The coupled drive loop: body roll and both actuators of a batch of scenarios, one fixed step per
control period.

:func:`drive_steps` advances a batch of scenarios (spec variants, sweep points, the passive
reference) over a block of steps. It is written in the subset of Python that numba compiles:
scalar arithmetic on flat sequences and calls of the Table 5 relations of :mod:`asc_sizing.gear`.
:func:`loop` returns it compiled by numba (the fast path, cached on disk) or as it is; the
reference path runs that same source in CPython on lists of Python floats
(:mod:`asc_sizing.drive.batch` converts), where each element costs a list look-up instead of a
numpy scalar; the sequences are indexed one level at a time (``T[s][pair][j][r]``), which both
numba and CPython do fast. Both paths do the same operations in the same order, and a test holds them
together bit for bit. numba is an optional extra (``fast``: ``pip install -e '.[fast]'`` in a clone), imported
only here.

Scenarios are the inner loop (blocks of :data:`BLOCK`, whose step matrices stay in the cache,
stepped together over the block of steps); every decision (break-away, gear branch, stop, hold
logic) is taken per scenario on scalars. Independent scenarios interleave in the processor, where
one scenario alone waits on its own chain of dependent operations.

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

Layout of the nested sequences (``S`` scenarios, ``ns`` states, ``K`` steps in the block)
----------------------------------------------------------------------------------------
* ``T`` (S, 9, ns + 5, ns + 2): per scenario and mode pair (``3*mode_front + mode_rear``; 0 stuck,
  1 forward, 2 reverse) the step matrix by columns: column ``j`` holds the end ``(x, Q0, Q1)``
  per unit of start state ``j`` (``ns`` of them), then per unit of ``u0, u1, c0, c1, a_y``.
* ``P`` (S, 2, NP): actuator and controller parameters (columns named below).
* ``sc`` (S, N_SC) integers: the scenario's input rows, switches, length and record layout.
* ``a_y``, ``segment`` (rows, K): lateral acceleration [m/s^2] and accumulator row of each step.
* ``theta`` (rows, K + 1, 2): rotor-angle references [rad], the step before the block first.
* ``st`` (S, NST): the state carried from block to block; ``sc`` also carries the next recorded step.
* ``acc`` (S, n_segments, 2, N_ACC): accumulators, added to.
* ``rec`` (rows, channels): decimated record, the channels of ``rec_cols`` (an ndarray in both paths).
"""

from __future__ import annotations

from asc_sizing.gear import drives_load, stuck_band

# parameter columns of the (2, NP) actuator table of a scenario
R, L, KT, J, N, ETA_P, ETA_N, TAU_B, KAPPA, V, I_MAX, GAMMA = range(12)
KP, KI, KD, B, BAND, RATE_DT, SLIP, MARGIN, STILL, DT = range(12, 22)
NP = 22
# channels of the decimated record: roll angle [rad], output angles [rad], bar torques [N*m],
# currents [A], electrical powers [W], hold flags
REC_PHI, REC_TH0, REC_TH1, REC_T0, REC_T1, REC_I0, REC_I1, REC_P0, REC_P1, REC_H0, REC_H1 = range(11)
N_REC = 11
# accumulator columns per (segment, axle): net electrical energy, regenerated energy, sum i^2*dt,
# time held, duration, largest |i|, largest |bar torque| over the recorded steps
ACC_E, ACC_REGEN, ACC_I2, ACC_HELD, ACC_TIME, ACC_IPEAK, ACC_TPEAK = range(7)
N_ACC = 7
# integer columns of a scenario: rows of its a_y / segment and theta blocks, passive, reduction,
# steps of its drive, steps between records, first record row, accumulator rows (segments)
SC_AY, SC_TH, SC_PASSIVE, SC_REDUCE, SC_STEPS, SC_REC_EVERY, SC_REC_AT, SC_REC_NEXT = range(8)
N_SC = 8
# state of a scenario: x (ns <= 10 entries), then per actuator a block of NA: turning direction
# (0 at rest), integral of the angle error, held, reducing, held current, current at rest,
# furthest angle while held, direction of the held current
NX = 10
A_DIR, A_Z, A_HELD, A_RED, A_IHOLD, A_IREST, A_TPEAK, A_DIRN = range(8)
NA = 8
NST = NX + 2 * NA
PHI_X = 6  # roll angle in x (then its rate; the axle rolls at 8, 9 with compliant tyres)
BLOCK = 16  # scenarios stepped together over a block of steps


def drive_steps(k0, k1, s0, s1, ns, T, P, sc, a_y, segment, theta, st, acc, rec, rec_cols, y, X, U, SD, MODE, STICK):
    """Advance scenarios ``s0`` to ``s1`` (exclusive) from step ``k0`` to ``k1`` (exclusive), in place.

    Parameters
    ----------
    k0, k1 : int
        Steps of the block; a scenario stops at its own length ``sc[s][SC_STEPS]``.
    s0, s1 : int
        Scenarios to advance.
    ns : int
        States of the roll plane: 8, or 10 with the axle rolls of compliant tyres.
    T, P, sc, a_y, segment, theta, st, acc :
        Nested sequences in the layout of the module docstring (``st``, ``acc`` and ``sc`` updated).
    rec : ndarray (rows, channels)
        Decimated record, updated: scenario ``s`` writes row ``sc[s][SC_REC_AT] + k//rec_every``
        at every step ``k`` that ``rec_every = sc[s][SC_REC_EVERY]`` divides (the state at the
        start of the step, the power of the step).
    rec_cols : sequence of int (N_REC,)
        Column of each channel in ``rec``, -1 for a channel not kept.
    y : sequence of float (>= ns + 2)
        Scratch.
    X, U, SD, MODE, STICK : ndarray
        Full record of a single scenario, every step (shapes (N + 1, ns), (N, 2), (N, 2), (N, 2),
        (N, 2)): states, drive voltages, turning directions, gear modes, stick losses [J]; with
        no rows when not kept.
    """
    keep_full = X.shape[0] > 0
    for b0 in range(s0, s1, BLOCK):
        b1 = min(s1, b0 + BLOCK)
        for k in range(k0, k1):
            i = k - k0
            for s in range(b0, b1):
                si = sc[s]
                if k >= si[SC_STEPS]:
                    continue
                passive = si[SC_PASSIVE]
                reduce = si[SC_REDUCE]
                ay = a_y[si[SC_AY]][i]
                seg = segment[si[SC_AY]][i]
                th = theta[si[SC_TH]]  # the previous step's reference at i, this step's at i + 1
                x = st[s]
                Ps = P[s]
                phi = x[PHI_X]
                phu0 = 0.0
                phu1 = 0.0
                if ns > 8:
                    phu0 = x[8]
                    phu1 = x[9]
                # 1. gear modes
                pair = 0
                for a in range(2):
                    pa = Ps[a]
                    oa = NX + a * NA
                    sa = x[oa + A_DIR]
                    if sa == 0.0 and passive == 0:
                        tm = pa[KT] * x[3 * a]
                        push, back = stuck_band(x[3 * a + 2], pa[ETA_P], pa[ETA_N], pa[TAU_B])
                        if tm > push:
                            sa = 1.0
                        elif tm < back:
                            sa = -1.0
                        x[oa + A_DIR] = sa
                    m = 0
                    if sa != 0.0:
                        m = 1 if drives_load(sa, x[3 * a + 2], pa[TAU_B]) else 2
                    pair = 3 * pair + m
                Tm = T[s][pair]  # the mode pair's step matrix, by columns
                c0 = x[NX + A_DIR] * Ps[0][TAU_B]
                c1 = x[NX + NA + A_DIR] * Ps[1][TAU_B]
                # 2. end state without drive voltage (in the order of the sum over the start state
                # and the inputs)
                t0, t1, t2, t3, t4, t5, t6, t7 = Tm[0], Tm[1], Tm[2], Tm[3], Tm[4], Tm[5], Tm[6], Tm[7]
                x0, x1, x2, x3, x4, x5, x6, x7 = x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7]
                tc0, tc1, tay = Tm[ns + 2], Tm[ns + 3], Tm[ns + 4]
                if ns == 8:
                    for r in range(10):
                        y[r] = (
                            tc0[r] * c0
                            + tc1[r] * c1
                            + tay[r] * ay
                            + t0[r] * x0
                            + t1[r] * x1
                            + t2[r] * x2
                            + t3[r] * x3
                            + t4[r] * x4
                            + t5[r] * x5
                            + t6[r] * x6
                            + t7[r] * x7
                        )
                else:
                    t8, t9 = Tm[8], Tm[9]
                    x8, x9 = x[8], x[9]
                    for r in range(12):
                        y[r] = (
                            tc0[r] * c0
                            + tc1[r] * c1
                            + tay[r] * ay
                            + t0[r] * x0
                            + t1[r] * x1
                            + t2[r] * x2
                            + t3[r] * x3
                            + t4[r] * x4
                            + t5[r] * x5
                            + t6[r] * x6
                            + t7[r] * x7
                            + t8[r] * x8
                            + t9[r] * x9
                        )
                # controller and hold logic: current commands, raw commands and angle errors
                cmd0 = cmd1 = raw0 = raw1 = e0 = e1 = 0.0
                if passive == 0:
                    for a in range(2):
                        pa = Ps[a]
                        oa = NX + a * NA
                        phua = phu0 if a == 0 else phu1
                        theta_a = x[3 * a + 2] / pa[KAPPA] - pa[N] * (phi - phua) / pa[GAMMA]
                        w = x[3 * a + 1]
                        tr = th[i + 1][a]
                        tr_prev = th[i][a] if k > 0 else tr
                        e = tr - theta_a
                        pd = pa[KP] * (pa[B] * tr - theta_a) - pa[KD] * w
                        raw = (pd + pa[KI] * x[oa + A_Z]) / pa[KT]
                        imax = pa[I_MAX]
                        cmd = min(max(raw, -imax), imax)
                        still = abs(tr - tr_prev) <= pa[STILL]
                        band = pa[BAND]
                        held = x[oa + A_HELD]
                        if held != 0.0 and (abs(e) > 2.0 * band or not still):
                            held = 0.0
                            if pa[KI] > 0.0:
                                x[oa + A_Z] = (x[oa + A_IHOLD] * pa[KT] - pd) / pa[KI]
                        if held == 0.0 and abs(e) <= band and still:
                            held = 1.0
                            x[oa + A_IHOLD] = cmd
                            x[oa + A_IREST] = cmd
                            x[oa + A_TPEAK] = theta_a
                            x[oa + A_DIRN] = -1.0 if cmd < 0.0 else 1.0
                            x[oa + A_RED] = 1.0 if reduce != 0 else 0.0
                        x[oa + A_HELD] = held
                        if held != 0.0:
                            if x[oa + A_RED] != 0.0:
                                sg = x[oa + A_DIRN]
                                x[oa + A_TPEAK] = sg * max(sg * x[oa + A_TPEAK], sg * theta_a)
                                if w == 0.0:
                                    x[oa + A_IREST] = x[oa + A_IHOLD]
                                if sg * (x[oa + A_TPEAK] - theta_a) > pa[SLIP]:
                                    x[oa + A_IHOLD] = x[oa + A_IREST] * (1.0 + pa[MARGIN])
                                    x[oa + A_RED] = 0.0
                                else:
                                    x[oa + A_IHOLD] = sg * max(sg * x[oa + A_IHOLD] - pa[RATE_DT], 0.0)
                            cmd = min(max(x[oa + A_IHOLD], -imax), imax)
                        if a == 0:
                            cmd0, raw0, e0 = cmd, raw, e
                        else:
                            cmd1, raw1, e1 = cmd, raw, e
                # deadbeat drive voltages, the end state
                tu0, tu1 = Tm[ns], Tm[ns + 1]
                v0, v1 = Ps[0][V], Ps[1][V]
                u0 = min(max((cmd0 - y[0]) / tu0[0], -v0), v0)
                u1 = min(max((cmd1 - y[3]) / tu1[3], -v1), v1)
                if ns == 8:  # constant trip counts: unrolled by the compiler
                    for r in range(10):
                        y[r] += tu0[r] * u0 + tu1[r] * u1
                else:
                    for r in range(12):
                        y[r] += tu0[r] * u0 + tu1[r] * u1
                # 3. stops, integral action, accumulators
                acc_s = acc[s][seg]
                for a in range(2):
                    pa = Ps[a]
                    oa = NX + a * NA
                    base = 3 * a
                    ua = u0 if a == 0 else u1
                    sa = x[oa + A_DIR]
                    stick = 0.0
                    if sa != 0.0 and sa * y[base + 1] <= 0.0:
                        stick = 0.5 * pa[J] * y[base + 1] * y[base + 1]
                        y[base + 1] = 0.0
                        x[oa + A_DIR] = 0.0
                    if keep_full:
                        SD[k, a] = sa
                        U[k, a] = ua
                        MODE[k, a] = pair // 3 if a == 0 else pair % 3
                        STICK[k, a] = stick
                    held = x[oa + A_HELD]
                    if passive == 0 and held == 0.0:
                        e = e0 if a == 0 else e1
                        raw = raw0 if a == 0 else raw1
                        se = 1.0 if e > 0.0 else (-1.0 if e < 0.0 else 0.0)
                        if not (se * raw >= pa[I_MAX] or se * ua >= pa[V]):
                            x[oa + A_Z] += e * pa[DT]
                    energy = ua * y[ns + a]
                    dt = pa[DT]
                    ac = acc_s[a]
                    ac[ACC_E] += energy
                    if energy < 0.0:
                        ac[ACC_REGEN] -= energy
                    i_end = y[base]
                    ac[ACC_I2] += i_end * i_end * dt
                    ac[ACC_HELD] += held * dt
                    ac[ACC_TIME] += dt
                    if abs(i_end) > ac[ACC_IPEAK]:
                        ac[ACC_IPEAK] = abs(i_end)
                if k == si[SC_REC_NEXT]:
                    every = si[SC_REC_EVERY]
                    si[SC_REC_NEXT] = k + every
                    row = si[SC_REC_AT] + k // every
                    if rec_cols[REC_PHI] >= 0:
                        rec[row, rec_cols[REC_PHI]] = phi
                    for a in range(2):
                        pa = Ps[a]
                        phua = phu0 if a == 0 else phu1
                        q_a = x[3 * a + 2]
                        tq = pa[N] * q_a
                        ac = acc_s[a]
                        if abs(tq) > ac[ACC_TPEAK]:
                            ac[ACC_TPEAK] = abs(tq)
                        c = rec_cols[REC_TH0 + a]
                        if c >= 0:
                            rec[row, c] = (q_a / pa[KAPPA] - pa[N] * (phi - phua) / pa[GAMMA]) / pa[N]
                        c = rec_cols[REC_T0 + a]
                        if c >= 0:
                            rec[row, c] = tq
                        c = rec_cols[REC_I0 + a]
                        if c >= 0:
                            rec[row, c] = x[3 * a]
                        c = rec_cols[REC_P0 + a]
                        if c >= 0:
                            rec[row, c] = (u0 if a == 0 else u1) * y[ns + a] / pa[DT]
                        c = rec_cols[REC_H0 + a]
                        if c >= 0:
                            rec[row, c] = x[NX + a * NA + A_HELD]
                for j in range(ns):
                    x[j] = y[j]
                if keep_full:
                    for j in range(ns):
                        X[k + 1, j] = y[j]


def lowpass(x, alpha, out):
    """First-order low-pass ``out[k] = out[k-1] + alpha*(x[k] - out[k-1])``, ``out[-1] = x[0]``."""
    n = len(x)
    prev = x[0] if n else 0.0
    for k in range(n):
        prev = prev + alpha * (x[k] - prev)
        out[k] = prev


def _lowpass_python(x, alpha, out):
    """:func:`lowpass` in CPython on lists of Python floats (the same operations)."""
    buf = [0.0] * len(x)
    lowpass(x.tolist(), float(alpha), buf)
    out[:] = buf


_COMPILED: dict[str, object] = {}


def numba_available() -> bool:
    """Whether the compiled path can be used (numba importable; looked up without importing it)."""
    from asc_sizing import _fast

    return _fast.numba_available()


def loop(name: str = "drive_steps", compiled: bool | None = None):
    """The kernel ``name`` (``drive_steps`` or ``lowpass``): compiled by numba when ``compiled``
    is True (or None and numba is installed), else the Python function itself."""
    fn = {"drive_steps": drive_steps, "lowpass": lowpass}[name]
    if compiled is None:
        compiled = numba_available()
    if not compiled:
        return _lowpass_python if name == "lowpass" else fn
    if name not in _COMPILED:
        from asc_sizing import _fast

        numba = _fast.import_numba()
        _fast.register_gear()
        options = {"cache": True, "nogil": True, "error_model": "numpy"}
        # The loop reads the sequences one level at a time (T[s][pair][j]), and each such view of an
        # argument would be reference-counted (an atomic increment and decrement, shared by the
        # threads); the kernel allocates nothing, so it runs without numba's runtime, 1.5 to 2.5
        # times faster per scenario-step (measured on a batch of 16 variants; benchmarks/speed_rows.py
        # times the batch). A numba without that option compiles it with the runtime: the same
        # numbers, more slowly.
        from numba.core.cpu import CPUTargetOptions

        if hasattr(CPUTargetOptions, "_nrt"):
            options["_nrt"] = False
        _COMPILED[name] = numba.njit(**options)(fn)
    return _COMPILED[name]
