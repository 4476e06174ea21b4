"""One fused pass over a block of a trip: the per-sample work of
:meth:`asc_sizing.usage.trip.TripAccumulator._block` in a loop numba compiles.

The numpy block makes about sixty passes over its 16,384 samples (the Savitzky-Golay derivative
alone eighteen). :func:`block_pass` makes one: finiteness, time order and gaps, the speed mask,
the distance weights, both histograms (added in sample order, as ``np.bincount`` adds them), the
steering rate, the derivative's validity, the maxima and the samples of steering events. Every
value it produces is computed with the same operations in the same order as the numpy block, so
it is the same to the bit; the block's sums (``sum``, ``einsum``) are still taken by numpy on its
output arrays, in numpy's own order. The tests hold the two paths equal on every summary.
"""

from __future__ import annotations

import math

import numpy as np

# entries of the integer results ``iout``
I_BAD, I_GAPS, I_FIN, I_USED, I_EVENTS, I_CLEAN, I_DERIV_ALL_OK = range(7)
N_IOUT = 7
# entries of the float results ``fout``
F_AMAX, F_RMAX = range(2)
N_FOUT = 2


def block_pass(
    t, v_all, d, a, h, coef, dt, min_speed, gap, final, a_scale, na, r_scale, nr, ev_thr, ev_lo, ev_hi, out, hist_a,
    hist_r, iout, fout,
):  # fmt: skip
    """The per-sample statistics of one block of ``n + 2h`` samples: its centre samples ``h .. h + n``.

    Parameters
    ----------
    t : ndarray, shape (n + 2h,)
        Time [s], with ``h`` samples of context on both sides.
    v_all : ndarray, shape (n + 2h,)
        Speed [m/s].
    d : ndarray, shape (n + 2h,)
        Steering angle [rad].
    a : ndarray, shape (n + 2h,)
        Lateral acceleration [m/s^2]. A sample with a channel missing counts as missing in every
        channel and reads as 0 (as in the numpy block).
    h : int
        Half-window of the derivative [samples].
    coef : ndarray, shape (2h + 1,)
        Savitzky-Golay derivative weights.
    dt : float
        Nominal sample interval [s].
    min_speed : float
        Speed below which samples are left out [m/s].
    gap : float
        A time step above this is a gap [s].
    final : bool
        The trip's last block (its last pair runs into the end padding).
    a_scale : float
        ``1/width`` of the lateral-acceleration bins [s^2/m].
    na : int
        Their count.
    r_scale : float
        ``1/width`` of the steering-rate bins [s/rad].
    nr : int
        Their count.
    ev_thr : float
        |steering rate| of an event [rad/s].
    ev_lo : float
        Lowest speed of an event [m/s].
    ev_hi : float
        Highest speed of an event [m/s].
    out : ndarray, shape (7, n)
        Written: ``|a_y|``, ``|omega|``, distance weight ``w``, ``w`` of the used samples,
        ``w`` of the samples with a valid derivative, the event mask's sample indices (as floats,
        the first ``iout[I_EVENTS]``), the speed.
    hist_a : ndarray, shape (na,)
        Weights added per bin of ``|a_y|`` (sample order).
    hist_r : ndarray, shape (nr,)
        Weights added per bin of ``|omega|``.
    iout : ndarray of int64, shape (N_IOUT,)
        First sample whose time does not increase (-1: none), gaps started in the block, finite
        and used samples, event samples, whether the block is clean, whether every derivative is
        valid.
    fout : ndarray, shape (N_FOUT,)
        Largest used ``|a_y|`` and ``|omega|``.
    """
    m_all = t.shape[0]
    n = m_all - 2 * h
    clean = True
    for j in range(m_all):
        if not math.isfinite(((t[j] + v_all[j]) + d[j]) + a[j]):
            clean = False
            break
    iout[I_CLEAN] = 1 if clean else 0
    fin = np.ones(m_all, dtype=np.bool_)
    if not clean:
        # a sample counts when all four channels are finite; the others read as 0 (np.where(fin, X, 0))
        t2, v2, d2, a2 = np.empty(m_all), np.empty(m_all), np.empty(m_all), np.empty(m_all)
        for j in range(m_all):
            ok = math.isfinite(((t[j] + v_all[j]) + d[j]) + a[j])
            fin[j] = ok
            t2[j] = t[j] if ok else 0.0
            v2[j] = v_all[j] if ok else 0.0
            d2[j] = d[j] if ok else 0.0
            a2[j] = a[j] if ok else 0.0
        t, v_all, d, a = t2, v2, d2, a2
    # time order and gaps over the steps between neighbours
    iout[I_BAD] = -1
    broken = np.zeros(max(m_all - 1, 0), dtype=np.bool_)
    any_broken = False
    for j in range(m_all - 1):
        step = t[j + 1] - t[j]
        if clean:
            bad = step <= 0.0
            brk = step > gap
        else:
            both = fin[j] and fin[j + 1]
            bad = both and not step > 0.0
            brk = step > gap or not both
        if bad and iout[I_BAD] < 0:
            iout[I_BAD] = j
        if brk:
            broken[j] = True
            any_broken = True
    if iout[I_BAD] >= 0:
        return
    m = n - 1 if final else n
    gaps = 0
    if any_broken:
        for j in range(h - 1, h - 1 + m):
            if broken[j] and fin[j]:
                gaps += 1
    iout[I_GAPS] = gaps
    iout[I_DERIV_ALL_OK] = 0 if any_broken else 1
    # the derivative at centre sample i spans the steps i .. i + 2h - 1: valid when none is broken
    run = 0
    if any_broken:
        for j in range(2 * h - 1):
            if broken[j]:
                run += 1
    # the Savitzky-Golay derivative, term by term over the block (the numpy order; a loop the
    # compiler vectorises across samples)
    sg = out[1]
    for i in range(n):
        sg[i] = 0.0
    for k in range(1, h + 1):
        ck = coef[h + k]
        for i in range(n):
            sg[i] = sg[i] + ck * (d[h + k + i] - d[h - k + i])
    inv_dt = 1.0 / dt
    n_fin = 0
    n_used = 0
    n_ev = 0
    a_max = 0.0
    r_max = 0.0
    for i in range(n):
        c = h + i
        v = v_all[c]
        if fin[c]:
            n_fin += 1
        used = v >= min_speed
        if not clean:
            used = used and fin[c]
        w = v * dt
        wu = w if used else 0.0
        aa = abs(a[c])
        ka = int(aa * a_scale)
        if ka < 0 or ka > na - 1:  # beyond the range (or not a number): the last bin
            ka = na - 1
        hist_a[ka] += wu
        ar = abs(sg[i] * inv_dt)
        deriv_ok = True
        if any_broken:
            if i > 0 and broken[i - 1]:
                run -= 1
            if broken[i + 2 * h - 1]:
                run += 1
            deriv_ok = run == 0
        r_ok = used and deriv_ok
        wr = w if r_ok else 0.0
        kr = int(ar * r_scale)
        if kr < 0 or kr > nr - 1:
            kr = nr - 1
        hist_r[kr] += wr
        if used:
            n_used += 1
            if aa > a_max:
                a_max = aa
            if r_ok and ar > r_max:
                r_max = ar
        if r_ok and ar >= ev_thr and v >= ev_lo and v <= ev_hi:
            out[5, n_ev] = i
            n_ev += 1
        out[0, i] = aa
        sg[i] = ar
        out[2, i] = w
        out[3, i] = wu
        out[4, i] = wr
        out[6, i] = v
    iout[I_FIN] = n_fin
    iout[I_USED] = n_used
    iout[I_EVENTS] = n_ev
    fout[F_AMAX] = a_max
    fout[F_RMAX] = r_max


_COMPILED: dict[str, object] = {}


def compiled():
    """:func:`block_pass` compiled by numba (cached on disk); raises ImportError without numba."""
    if "block_pass" not in _COMPILED:
        from asc_sizing._fast import import_numba

        numba = import_numba()
        _COMPILED["block_pass"] = numba.njit(cache=True, nogil=True, error_model="numpy")(block_pass)
    return _COMPILED["block_pass"]
