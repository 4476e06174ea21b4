"""Figures of Table 4 and Figs. 15-16 taken from recorded bench traces.

Each function takes numpy arrays (any sample spacing; time strictly increasing) and returns an
:class:`Extracted` figure with its standard uncertainty, or says why the trace cannot be judged
(``ok`` False, ``reason``). Noise is estimated from the trace itself (:func:`noise_sigma`); a
sensor offset is removed from the samples recorded before the step (:func:`baseline`).

Thresholds are module constants so that a reviewer sees what "too noisy" means.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

NOISE_SAMPLES = 100_000  # noise_sigma takes the median of at most about this many residuals
WINDOW_STARTS = 64  # torque-rate windows start this many times per window width
RATE_WINDOW = 0.05  # torque-rate window: a twentieth of the 10-90 % rise time of the step
REL_SE_MAX = 0.05  # a figure whose standard error exceeds 5 % of it is "too noisy to judge"
MIN_RISE_SAMPLES = 10  # samples needed between 10 % and 90 % of a step response
MIN_SIGNAL_TO_NOISE = 20.0  # the step must move the torque by 20 noise standard deviations
MIN_FIT_R2 = 0.9  # least-squares fits below this coefficient of determination are not judged
MIN_PERIODS = 2.0  # a sine segment must hold two periods
CURRENT_RTOL = 0.03  # measured plateau current within 3 % of the stated current limit


@dataclass(frozen=True)
class Extracted:
    """A figure taken from a trace: ``value`` and its standard uncertainty ``se`` in SI, or
    ``ok = False`` with the ``reason`` the trace cannot be judged. ``info`` carries the
    by-products (window, noise, fit quality) in SI."""

    value: float | None
    se: float | None
    ok: bool = True
    reason: str = ""
    info: dict = field(default_factory=dict)
    notes: tuple[str, ...] = ()


def _fail(reason: str, **info) -> Extracted:
    return Extracted(None, None, ok=False, reason=reason, info=info)


def noise_sigma(t, x) -> float:
    """Standard deviation of the white noise on a sampled signal.

    Each inner sample is compared with the straight line through its two neighbours; for white
    noise of standard deviation sigma that residual has standard deviation
    ``sigma*sqrt(1 + a^2 + b^2)`` with the interpolation weights ``a + b = 1``. The median
    absolute residual (scaled by 1.4826) makes the estimate insensitive to steps and spikes;
    on a smooth signal sampled densely the curvature adds little.

    Parameters
    ----------
    t : array  sample times, strictly increasing [s]
    x : array  samples [any unit]

    Returns
    -------
    sigma : float  noise standard deviation [unit of x]
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.size < 5:
        return 0.0
    # inner samples, every k-th of a long record: the median of an even subsample is the same
    # estimate at a cost that does not grow past NOISE_SAMPLES
    k = max(1, (x.size - 2) // NOISE_SAMPLES)
    m = np.arange(1, x.size - 1, k)
    h1 = t[m] - t[m - 1]
    h2 = t[m + 1] - t[m]
    a = h2 / (h1 + h2)  # weight of the left neighbour
    b = 1.0 - a
    r = np.abs(x[m] - (a * x[m - 1] + b * x[m + 1])) / np.sqrt(1.0 + a * a + b * b)
    return float(1.4826 * np.median(r))


def step_index(t, torque, voltage=None) -> int:
    """Index of the first sample of the step.

    With a recorded voltage it is the first sample past half the voltage change; otherwise the
    first sample where the torque leaves its initial level by more than five noise standard
    deviations and 2 % of its total change.

    Parameters
    ----------
    t : array  sample times [s]
    torque : array  output torque [N*m]
    voltage : array or None  applied voltage [V]

    Returns
    -------
    index : int
    """
    if voltage is not None:
        v = np.asarray(voltage, dtype=float)
        v0 = np.median(v[: max(1, min(5, v.size // 20))])
        change = v - v0
        peak = change[np.argmax(np.abs(change))]
        if peak == 0:
            return 0
        return int(np.argmax(change / peak > 0.5))
    y = np.asarray(torque, dtype=float)
    sigma = noise_sigma(t, y)
    head = max(1, min(5, y.size // 50))
    dev = np.abs(y - np.median(y[:head]))
    thr = max(5.0 * sigma, 0.02 * float(dev.max()))
    return int(np.argmax(dev > thr))


def step_level(voltage) -> float:
    """Voltage of a step: the median of the full-voltage plateau (samples within 3 % of the 95th
    percentile of ``|voltage|``), so that the lower drive voltage under the current limit does not
    pull it down.

    Parameters
    ----------
    voltage : array  recorded voltage [V]

    Returns
    -------
    level : float  [V] (0 for a record that stays at 0 V)
    """
    v = np.abs(np.asarray(voltage, dtype=float))
    top = float(np.percentile(v, 95))
    return float(np.median(v[v >= 0.97 * top])) if top > 0 else 0.0


def baseline(t, x, i_step: int) -> tuple[float, float, int]:
    """Sensor offset: mean of the samples recorded before the step.

    Only the first 80 % of the pre-step interval is used, so that the start of the response
    does not leak in. When those samples drift (by more than three noise standard deviations
    plus 0.5 % of the record's range) the record started during the response and no offset is
    taken.

    Parameters
    ----------
    t : array  sample times [s]
    x : array  samples [any unit]
    i_step : int  index of the first sample of the step (:func:`step_index`)

    Returns
    -------
    offset : float  [unit of x], 0 when fewer than five samples at rest precede the step
    se : float  standard error of the offset [unit of x]
    n : int  number of samples averaged
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if i_step < 5:
        return 0.0, 0.0, 0
    t_end = t[0] + 0.8 * (t[i_step] - t[0])
    n = max(5, int(np.searchsorted(t, t_end)))
    ts, sel = t[:n], x[:n]
    # a record that starts during the response shows a trend here, not a rest level
    drift = abs(np.polyfit(ts - ts[0], sel, 1)[0]) * float(ts[-1] - ts[0])
    if drift > 3.0 * noise_sigma(t, x) + 0.005 * float(np.ptp(x)):
        return 0.0, 0.0, 0
    return float(sel.mean()), float(sel.std(ddof=1) / math.sqrt(sel.size)), int(sel.size)


def _cumsum0(v):
    """``[0, v0, v0 + v1, ...]``: the cumulative sum after a zero, written in place (a long record
    needs no second copy)."""
    out = np.empty(v.size + 1)
    out[0] = 0.0
    np.cumsum(v, out=out[1:])
    return out


def _prefix_sums(t, x):
    """Prefix sums of t, t^2, x and t*x (each shifted to its first sample for accuracy), so the
    least-squares sums over any sample range [i, j) are differences of two entries."""
    return (*_time_sums(t), *_value_sums(t, x))


def _time_sums(t):
    """The prefix sums of t and t^2 of :func:`_prefix_sums` (shared by every signal of a record)."""
    tc = t - t[0]
    return _cumsum0(tc), _cumsum0(tc * tc)


def _value_sums(t, x):
    """The prefix sums of x and t*x of :func:`_prefix_sums`."""
    xc = x - x[0]
    Sx = _cumsum0(xc)
    xc *= t - t[0]  # now tc*xc (a long record holds one array of it at a time)
    return Sx, _cumsum0(xc)


def _window_sums(t, x, w, stride: int = 1, sums=None):
    """Least-squares line over the windows [t_i, t_i + w] that lie inside the record, for every
    ``stride``-th start sample.

    Returns (start index, end index (exclusive), slope, centre time, S_tt about the window mean).
    """
    n = t.size
    St, Stt, Sx, Stx = _prefix_sums(t, x) if sums is None else sums
    i = np.arange(0, n, stride)
    j = np.searchsorted(t, t[i] + w, side="right")
    inside = (t[i] + w <= t[-1]) & (j - i >= 3)
    i, j = i[inside], j[inside]
    m = (j - i).astype(float)
    st, stt = St[j] - St[i], Stt[j] - Stt[i]
    sx, stx = Sx[j] - Sx[i], Stx[j] - Stx[i]
    sxx_t = stt - st * st / m
    with np.errstate(invalid="ignore", divide="ignore"):
        slope = (stx - st * sx / m) / sxx_t
    return i, j, slope, t[0] + st / m, sxx_t


def local_slope(t, x, w: float):
    """Slope of the least-squares line through the samples within ``w/2`` of each sample.

    Parameters
    ----------
    t : array  sample times, strictly increasing [s]
    x : array  samples [any unit], shape (n,); or several signals sampled at ``t``, shape (k, n),
        which share the windows
    w : float  window width [s]

    Returns
    -------
    slope : array  [unit of x per s], the shape of ``x``; NaN where the window holds fewer than
        three samples
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    St, Stt = _time_sums(t)
    lo = np.searchsorted(t, t - w / 2, side="left")
    hi = np.searchsorted(t, t + w / 2, side="right")
    m = (hi - lo).astype(float)
    st, stt = St[hi] - St[lo], Stt[hi] - Stt[lo]
    del St, Stt
    out = np.empty(x.shape)
    for xi, slope in zip(x.reshape(-1, t.size), out.reshape(-1, t.size)):
        Sx, Stx = _value_sums(t, xi)
        sx, stx = Sx[hi] - Sx[lo], Stx[hi] - Stx[lo]
        with np.errstate(invalid="ignore", divide="ignore"):
            slope[...] = np.where(m >= 3, (stx - st * sx / m) / (stt - st * st / m), np.nan)
    return out


def _steepest(t, y, w, i0, fs, sums=None):
    """Largest windowed slope over windows of width ``w`` starting no earlier than a window
    before the step: (index, slope, centre, S_tt, slope array, centre array) or None."""
    # windows start every 1/WINDOW_STARTS of a window: the slope curve is smooth on that scale
    stride = max(1, int(w * fs / WINDOW_STARTS))
    i, _, slope, centre, sxx = _window_sums(t, y, w, stride, sums)
    keep = np.isfinite(slope) & (i >= i0 - int(w * fs))
    if not keep.any():
        return None
    k = int(np.flatnonzero(keep)[np.argmax(slope[keep])])
    return k, float(slope[k]), float(centre[k]), float(sxx[k]), slope[keep], centre[keep]


def torque_rate_max(t, torque, voltage=None) -> Extracted:
    """Maximum torque rate of a voltage-step test (Table 4, Fig. 15).

    The slope of a least-squares line is computed over every time window of width ``w`` and the
    largest is taken. The width is a fixed share of the step's own time scale,
    :data:`RATE_WINDOW` times the 10-90 % rise time (at least six samples), so that the reading
    of one step does not move with the sample rate: the averaging bias of a window is a property
    of the curve and ``w``, the same at 1 kHz and at 100 kHz, while more samples only shrink the
    noise. The uncertainty combines the slope's standard error with an estimate of that bias,
    the difference between the readings over ``w`` and ``2*w`` (the steep front of a step makes
    the bias of a box average grow about in proportion to ``w``; the estimate is on the safe
    side). Works with any sample spacing; an offset
    does not matter. A record that holds the peak of the rate but not the plateau is judged on
    the rate.

    Parameters
    ----------
    t : array  sample times [s]
    torque : array  output torque [N*m]
    voltage : array or None  applied voltage [V], locates the step when recorded

    Returns
    -------
    Extracted  ``value`` maximum torque rate [N*m/s] (magnitude, either direction), ``se`` one
    standard uncertainty [N*m/s]; ``info``: ``window`` [s], ``t_at`` centre of the steepest
    window [s], ``noise`` [N*m], ``rise_time`` 10-90 % [s], ``mean_rate`` 10-90 % [N*m/s],
    ``slope_se`` [N*m/s], ``bias`` estimated window bias [N*m/s].
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(torque, dtype=float)
    if y.size < MIN_RISE_SAMPLES:
        return _fail(f"only {y.size} samples")
    sigma = noise_sigma(t, y)
    i0 = step_index(t, y, voltage)
    off, _, _ = baseline(t, y, i0)
    y = y - off
    k_smooth = max(5, y.size // 200)
    ys = _moving_mean(y, k_smooth)
    ext = int(np.argmax(np.abs(ys[i0:]))) + i0
    sign = 1.0 if ys[ext] >= 0 else -1.0
    y *= sign  # both arrays are this function's own
    ys *= sign
    amp = float(ys[ext])
    if not amp > 0:
        return _fail("the torque does not change: no step in the record", noise=sigma)
    if amp < MIN_SIGNAL_TO_NOISE * sigma:
        return _fail(
            f"too noisy: the torque changes by {amp:.3g} N*m, only {amp / sigma:.1f} times its noise ({sigma:.3g} N*m)",
            noise=sigma,
        )
    i10 = i0 + int(np.argmax(ys[i0:] >= 0.1 * amp))
    i90 = i0 + int(np.argmax(ys[i0:] >= 0.9 * amp))
    del ys  # the smoothed copy is not needed below: freed before the prefix sums of a long record
    rise = float(t[i90] - t[i10])
    n_rise = i90 - i10
    if n_rise < MIN_RISE_SAMPLES or rise <= 0:
        return _fail(f"too coarse: only {n_rise} samples between 10 % and 90 % of the step", noise=sigma)
    mean_rate = 0.8 * amp / rise
    fs = n_rise / rise
    w = max(RATE_WINDOW * rise, 6.0 / fs)
    sums = _prefix_sums(t, y)  # shared by the windows of width w and 2w
    top = _steepest(t, y, w, i0, fs, sums)
    if top is None:
        return _fail("too short: no full window after the step", noise=sigma)
    k, rate, t_at, sxx, slopes, centres = top
    slope_se = float(sigma / math.sqrt(sxx)) if sigma > 0 else 0.0
    wide = _steepest(t, y, 2.0 * w, i0, fs, sums)
    bias = abs(rate - wide[1]) if wide is not None else 0.0
    se = math.hypot(slope_se, bias)
    info = {
        "window": w,
        "t_at": t_at,
        "noise": sigma,
        "rise_time": rise,
        "mean_rate": mean_rate,
        "slope_se": slope_se,
        "bias": bias,
    }
    # the peak must lie inside the record: after it the slope falls clearly below the maximum
    later = slopes[centres > t_at + w]
    if later.size == 0 or float(later.min()) > rate - 2.0 * max(slope_se, 1e-12 * rate) - 0.02 * rate:
        return _fail("too short: the record ends before the torque rate has passed its maximum", **info)
    if rate <= 0 or slope_se > REL_SE_MAX * rate:
        return _fail(f"too noisy: torque rate {rate:.4g} +/- {slope_se:.2g} N*m/s (more than {REL_SE_MAX:.0%})", **info)
    notes = () if i0 >= 5 else ("no samples before the step",)
    return Extracted(rate, se, info=info, notes=notes)


def _moving_mean(y, k: int):
    """Centred moving mean over ``k`` samples (cumulative sums: cost linear in the length); the
    first and last ``k//2`` samples are kept as they are."""
    c = _cumsum0(y)
    out = y.copy()
    h = k // 2
    m = out[h : h + c.size - k]
    np.subtract(c[k:], c[:-k], out=m)
    m /= k
    return out


def _centred_means(t, x, w):
    """Mean of x over [t_i - w/2, t_i + w/2] for every sample; returns (mean, count)."""
    z = np.zeros(1)
    S = np.concatenate([z, np.cumsum(x - x[0])])
    lo = np.searchsorted(t, t - w / 2, side="left")
    hi = np.searchsorted(t, t + w / 2, side="right")
    m = hi - lo
    return (S[hi] - S[lo]) / m + x[0], m


def torque_at_current_limit(t, torque, current=None, current_limit=None, voltage=None) -> Extracted:
    """Maximum output torque of a stall test at the current limit (Table 4, "max. torque at 40 A").

    The torque is averaged over a sliding window (2 % of the record, at least 11 samples) and the
    largest average is taken, less the offset recorded before the step. A record that ends while
    the torque still rises is too short to judge.

    Parameters
    ----------
    t : array  sample times [s]
    torque : array  output torque [N*m]
    current : array or None  motor current [A]; its median over the peak window is the condition
    current_limit : float or None  stated current limit [A]
    voltage : array or None  applied voltage [V], locates the step when recorded

    Returns
    -------
    Extracted  ``value`` maximum torque [N*m] (magnitude), ``se`` [N*m]; ``info``: ``current``
    the current at the peak [A] (measured or stated), ``t_at`` [s], ``offset`` [N*m],
    ``noise`` [N*m], ``window`` [s].
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(torque, dtype=float)
    if y.size < 2 * MIN_RISE_SAMPLES:
        return _fail(f"only {y.size} samples")
    sigma = noise_sigma(t, y)
    i0 = step_index(t, y, voltage)
    off, off_se, n_off = baseline(t, y, i0)
    y = y - off
    duration = float(t[-1] - t[0])
    fs = (y.size - 1) / duration
    w = max(0.02 * duration, 11.0 / fs)
    mean, count = _centred_means(t, y, w)
    ext = int(np.argmax(np.abs(mean)))
    sign = 1.0 if mean[ext] >= 0 else -1.0
    mean = sign * mean
    k = int(np.argmax(mean))
    value = float(mean[k])
    se = math.hypot(sigma / math.sqrt(count[k]), off_se)
    info = {"t_at": float(t[k]), "offset": off, "noise": sigma, "window": w}
    if not value > 0:
        return _fail("the torque does not rise: no stall torque in the record", **info)
    if value < MIN_SIGNAL_TO_NOISE * sigma:
        return _fail(f"too noisy: peak torque {value:.3g} N*m is only {value / sigma:.1f} times the noise", **info)
    tail = t >= t[-1] - w
    if t[k] >= t[-1] - w and tail.sum() >= 3:
        slope = np.polyfit(t[tail] - t[-1], sign * (np.asarray(torque)[tail] - off), 1)[0]
        if slope * w > max(3.0 * sigma, 0.005 * value):
            return _fail("too short: the torque still rises at the end of the record", **info)
    notes = []
    if n_off == 0:
        notes.append("no samples before the step: the sensor offset is not removed")
    if current is not None:
        win = np.abs(t - t[k]) <= w / 2
        i_at = float(np.median(np.abs(np.asarray(current, dtype=float)[win])))
        info["current"] = i_at
        if current_limit is not None and abs(i_at - current_limit) > CURRENT_RTOL * current_limit:
            notes.append(f"current at the peak is {i_at:.4g} A, not the stated limit {current_limit:.4g} A")
    elif current_limit is not None:
        info["current"] = float(current_limit)
    return Extracted(value, se, info=info, notes=tuple(notes))


def fit_stiffness(angle, torque) -> Extracted:
    """Total stiffness: slope of the least-squares line of torque against angle (Table 4).

    The intercept absorbs sensor offsets. Angle noise biases an ordinary least-squares slope low
    by ``var(angle noise)/var(angle)``; keep the twist range large against it.

    Parameters
    ----------
    angle : array  output twist angle [rad]
    torque : array  output torque [N*m]

    Returns
    -------
    Extracted  ``value`` stiffness [N*m/rad] (magnitude), ``se`` [N*m/rad]; ``info``:
    ``intercept`` [N*m], ``r2`` coefficient of determination [-], ``rms`` residual [N*m],
    ``samples`` [-], ``angle_span`` [rad].
    """
    x = np.asarray(angle, dtype=float)
    y = np.asarray(torque, dtype=float)
    n = x.size
    if n < MIN_RISE_SAMPLES:
        return _fail(f"too short: only {n} samples")
    xm, ym = x.mean(), y.mean()
    sxx = float(((x - xm) ** 2).sum())
    span = float(x.max() - x.min())
    if sxx <= 0 or span <= 0:
        return _fail("too short: the angle does not change")
    k = float(((x - xm) * (y - ym)).sum() / sxx)
    b = float(ym - k * xm)
    res = y - (k * x + b)
    ssr = float((res**2).sum())
    sst = float(((y - ym) ** 2).sum())
    r2 = 1.0 - ssr / sst if sst > 0 else 0.0
    se = math.sqrt(ssr / (n - 2) / sxx)
    info = {"intercept": b, "r2": r2, "rms": math.sqrt(ssr / n), "samples": n, "angle_span": span}
    notes = ("torque falls with angle: the sign convention of the channels differs",) if k < 0 else ()
    k = abs(k)
    if r2 < MIN_FIT_R2:
        return _fail(f"too noisy: the straight-line fit has R^2 = {r2:.3f} (below {MIN_FIT_R2})", **info)
    if se > REL_SE_MAX * k:
        return _fail(f"too noisy: slope {k:.4g} +/- {se:.2g} N*m/rad", **info)
    return Extracted(k, se, info=info, notes=notes)


def _sine_fit(t, x, omega):
    """Least squares x = c0 + c1*t + a*sin(omega t) + b*cos(omega t); returns (a, b, cov_ab, r2)."""
    tc = t - t.mean()
    X = np.column_stack([np.ones_like(tc), tc, np.sin(omega * t), np.cos(omega * t)])
    coef, *_ = np.linalg.lstsq(X, x, rcond=None)
    res = x - X @ coef
    dof = max(1, x.size - 4)
    s2 = float(res @ res) / dof
    cov = s2 * np.linalg.inv(X.T @ X)
    sst = float(((x - x.mean()) ** 2).sum())
    r2 = 1.0 - float(res @ res) / sst if sst > 0 else 0.0
    return float(coef[2]), float(coef[3]), cov[2:, 2:], r2


def _estimate_frequency(t, u) -> float | None:
    """Frequency of a sine from its mean crossings, refined to the best least-squares fit."""
    d = u - u.mean()
    s = np.signbit(d)
    idx = np.flatnonzero(s[1:] != s[:-1])
    if idx.size < 3:
        return None
    # crossing times by linear interpolation, then a robust half-period
    tc = t[idx] - d[idx] * (t[idx + 1] - t[idx]) / (d[idx + 1] - d[idx])
    half = float(np.median(np.diff(tc)))
    if half <= 0:
        return None
    f0 = 0.5 / half

    def r2(f):
        return _sine_fit(t, u, 2 * math.pi * f)[3]

    lo, hi = 0.9 * f0, 1.1 * f0  # golden-section search for the best-fitting frequency
    g = (math.sqrt(5) - 1) / 2
    for _ in range(40):
        m1, m2 = hi - g * (hi - lo), lo + g * (hi - lo)
        if r2(m1) > r2(m2):
            hi = m2
        else:
            lo = m1
    return 0.5 * (lo + hi)


def sine_response(t, u, y, frequency=None) -> Extracted:
    """Gain and phase lag of a sine test at one frequency (Fig. 16).

    Input and output are each fitted with an offset, a linear drift and a sine at the test
    frequency (least squares, so any sample spacing works). With no frequency given it is
    estimated from the input's mean crossings.

    Parameters
    ----------
    t : array  sample times [s]
    u : array  input (commanded torque [N*m] or voltage [V])
    y : array  output torque [N*m]
    frequency : float or None  test frequency [Hz]

    Returns
    -------
    Extracted  ``value`` phase lag [deg] (positive when the output lags), ``se`` [deg];
    ``info``: ``frequency`` [Hz], ``gain`` [N*m per input unit], ``gain_se``, ``input_amplitude``,
    ``output_amplitude``, ``r2`` of the output fit [-], ``periods`` [-].
    """
    t = np.asarray(t, dtype=float)
    u = np.asarray(u, dtype=float)
    y = np.asarray(y, dtype=float)
    notes = ()
    if frequency is None:
        frequency = _estimate_frequency(t, u)
        if frequency is None:
            return _fail("too short: fewer than two periods of the input")
        notes = (f"frequency {frequency:.4g} Hz estimated from the input",)
    periods = float((t[-1] - t[0]) * frequency)
    if periods < MIN_PERIODS or t.size < 8 * periods:
        return _fail(f"too short: {periods:.2g} periods, {t.size} samples", frequency=frequency)
    omega = 2 * math.pi * frequency
    au, bu, cu, r2u = _sine_fit(t, u, omega)
    ay, by, cy, r2y = _sine_fit(t, y, omega)
    Au, Ay = math.hypot(au, bu), math.hypot(ay, by)
    info = {"frequency": frequency, "input_amplitude": Au, "output_amplitude": Ay, "r2": r2y, "periods": periods}
    if Au == 0 or r2u < MIN_FIT_R2:
        return _fail(f"the input is not a sine at {frequency:.4g} Hz (R^2 = {r2u:.3f})", **info)
    if r2y < 0.5:
        return _fail(f"too noisy: the output fit has R^2 = {r2y:.3f}", **info)
    phi_u, phi_y = math.atan2(bu, au), math.atan2(by, ay)
    lag = math.degrees(phi_u - phi_y)
    lag = (lag + 180.0) % 360.0 - 180.0

    # first-order propagation of the coefficient covariances
    def polar_se(a, b, cov, A):
        ja = np.array([a / A, b / A])
        jp = np.array([-b / A**2, a / A**2])
        return math.sqrt(max(ja @ cov @ ja, 0.0)), math.sqrt(max(jp @ cov @ jp, 0.0))

    sAu, sPu = polar_se(au, bu, cu, Au)
    sAy, sPy = polar_se(ay, by, cy, Ay)
    gain = Ay / Au
    info.update(gain=gain, gain_se=gain * math.hypot(sAy / Ay, sAu / Au))
    return Extracted(lag, math.degrees(math.hypot(sPu, sPy)), info=info, notes=notes)


def frequency_at_phase_lag(frequency, lag, target: float = 45.0) -> tuple[float | None, str]:
    """Frequency where the phase lag first reaches ``target`` (Fig. 16: 2.1 Hz at 45 deg).

    Linear interpolation of the lag against log frequency between the two measured points that
    bracket the target.

    Parameters
    ----------
    frequency : array  test frequencies [Hz]
    lag : array  phase lag at each frequency [deg]
    target : float  phase lag [deg]

    Returns
    -------
    (f, note) : f the frequency [Hz] or None when the points do not bracket the target; note
    says which side the target lies on.
    """
    f = np.asarray(frequency, dtype=float)
    p = np.asarray(lag, dtype=float)
    order = np.argsort(f)
    f, p = f[order], p[order]
    if f.size == 0:
        return None, "no sine test"
    for i in range(f.size - 1):
        if p[i] < target <= p[i + 1]:
            s = (target - p[i]) / (p[i + 1] - p[i])
            return float(math.exp(math.log(f[i]) + s * (math.log(f[i + 1]) - math.log(f[i])))), ""
    if p[0] >= target:
        return None, f"the lag is already {p[0]:.3g} deg at the lowest frequency {f[0]:.3g} Hz"
    return None, f"the lag stays below {target:g} deg up to {f[-1]:.3g} Hz"
