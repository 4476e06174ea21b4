"""Fleet statistics from merged trip summaries: distributions with bootstrap intervals over
trips, the jerk relation of Fig. 10 and the targets they imply (paper Secs. 2.1.2 b, 2.1.4 b)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from asc_sizing.constants import RAD_PER_DEG
from asc_sizing.schema.loader import InputError, Problem
from asc_sizing.usage.params import QUANTILES, UsageParams, quantile_key
from asc_sizing.usage.trip import Layout, TripSummary


def histogram_quantiles(H: np.ndarray, width: float, qs) -> np.ndarray:
    """Quantiles of fixed-bin weighted histograms, linear within a bin.

    Parameters
    ----------
    H : weights per bin, shape ``(nb,)`` or ``(B, nb)`` [m of distance]; bin ``k`` is
        ``[k*width, (k+1)*width)``
    width : bin width [unit of the variable]
    qs : quantiles [%]

    Returns
    -------
    quantiles, shape ``(len(qs),)`` or ``(B, len(qs))`` [unit of the variable]
    """
    H2 = np.atleast_2d(np.asarray(H, dtype=float))
    B, nb = H2.shape
    tot = H2.sum(axis=1)
    safe = np.where(tot > 0, tot, 1.0)
    cdf = np.cumsum(H2, axis=1) / safe[:, None]
    rows = np.arange(B)
    out = np.empty((B, len(qs)))
    for j, q in enumerate(qs):
        f = q / 100.0
        k = np.minimum((cdf < f).sum(axis=1), nb - 1)
        below = np.where(k > 0, cdf[rows, np.maximum(k - 1, 0)], 0.0)
        share = H2[rows, k] / safe
        frac = np.where(share > 0, (f - below) / np.where(share > 0, share, 1.0), 0.0)
        out[:, j] = np.where(tot > 0, (k + np.clip(frac, 0.0, 1.0)) * width, np.nan)
    return out[0] if np.ndim(H) == 1 else out


def weighted_moments(w: np.ndarray, w1: np.ndarray, w2: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Weighted mean and standard deviation of |x| and the RMS of x from the sums
    ``w = sum w_i``, ``w1 = sum w_i |x_i|``, ``w2 = sum w_i x_i^2``.

    Returns
    -------
    (mean, sd, rms) [unit of x]
    """
    safe = np.where(w > 0, w, 1.0)
    mean = w1 / safe
    ms = w2 / safe
    sd = np.sqrt(np.maximum(ms - mean * mean, 0.0))
    return mean, sd, np.sqrt(ms)


def line_fit(n, sx, sy, sxx, sxy, syy):
    """Least-squares line ``y = intercept + slope * x`` from its sums (arrays broadcast).

    Returns
    -------
    (slope, intercept, residual variance s^2, Sxx about the mean) in the units of x and y
    """
    n = np.asarray(n, dtype=float)
    safe_n = np.where(n > 0, n, 1.0)
    cxx = sxx - sx * sx / safe_n
    cxy = sxy - sx * sy / safe_n
    cyy = syy - sy * sy / safe_n
    ok = (n >= 3) & (cxx > 0)
    cxx_s = np.where(ok, cxx, 1.0)
    slope = np.where(ok, cxy / cxx_s, np.nan)
    intercept = np.where(ok, (sy - slope * sx) / safe_n, np.nan)
    s2 = np.where(ok, np.maximum(cyy - slope * cxy, 0.0) / np.where(n > 2, n - 2, 1.0), np.nan)
    return slope, intercept, s2, cxx


@dataclass(frozen=True)
class Distribution:
    """A distance-weighted distribution of a magnitude, in display units."""

    unit: str
    mean: float
    sd: float
    rms: float
    max: float
    quantiles: dict[str, float]
    ci95: dict[str, tuple[float, float]]
    mean_ci95: tuple[float, float]
    sd_ci95: tuple[float, float]
    edges: tuple[float, ...]
    distance_share: tuple[float, ...]
    overflow_share: float


@dataclass(frozen=True)
class JerkFit:
    """Fig. 10: peak lateral jerk of steering events against their peak steering rate."""

    events: int
    slope: float  # [m/s^3 per deg/s]
    intercept: float  # [m/s^3]
    slope_se: float
    intercept_se: float
    slope_ci95: tuple[float, float]
    intercept_ci95: tuple[float, float]
    residual_sd: float  # [m/s^3]
    design_steering_rate: float  # [deg/s]
    at_design_steering_rate: float  # [m/s^3]
    at_design_ci95: tuple[float, float]
    at_design_se: float  # OLS standard error of the line at the design rate [m/s^3]
    points: np.ndarray = field(repr=False, default_factory=lambda: np.empty((0, 3)))  # deg/s, m/s^3, km/h


@dataclass(frozen=True)
class UsageResult:
    """Everything ``asc usage`` reports."""

    dataset: tuple[str, ...]
    trips: int
    trips_skipped: int
    samples: int
    samples_used: int
    distance: float  # [m]
    duration: float  # [s]
    distance_used: float  # [m]
    duration_used: float  # [s]
    gaps: int
    lateral_acceleration: Distribution
    steering_rate: Distribution
    jerk_relation: JerkFit
    normal_use_lateral_acceleration: float  # [m/s^2]
    normal_use_ci95: tuple[float, float]
    design_steering_rate: float  # [deg/s]
    design_ci95: tuple[float, float]
    params: UsageParams
    notes: tuple[str, ...]
    tool: str
    date: str
    warnings: tuple[str, ...] = ()  # what a reader must know about the numbers (also among the notes)
    sample_rate: tuple[float, float, float] | None = None  # median, min, max of the trips' 1/dt_0 [Hz]
    vehicles: int | None = None  # distinct ``vehicle=`` partition keys of the trips (None: not partitioned)
    logs: int | None = None  # files read
    synthetic: bool | str | None = None  # True, False or "mixed" (a share of the trips), None: unknown
    synthetic_share: float | None = None  # share of the trips written by ``asc usage synth`` [-]
    generator: dict | None = None  # the synthetic generator's record (``_synth.json``), when there is one

    def steering_filter(self):
        """The steering-rate derivative at the median sample rate (:class:`~asc_sizing.usage.params.SGFilter`)."""
        return None if self.sample_rate is None else self.params.steering_filter(1.0 / self.sample_rate[0])

    def jerk_filter(self):
        """The lateral-jerk derivative at the median sample rate."""
        return None if self.sample_rate is None else self.params.jerk_filter(1.0 / self.sample_rate[0])


def _pair(a) -> tuple[float, float]:
    return (float(a[0]), float(a[1]))


def _distribution(total, boot, hist: slice, mom, width, scale, unit, qs, vmax) -> Distribution:
    H = total[hist]
    tot = H.sum()
    q = histogram_quantiles(H, width, qs) / scale
    qb = histogram_quantiles(boot[:, hist], width, qs) / scale
    ci = np.percentile(qb, [2.5, 97.5], axis=0)
    mean, sd, rms = weighted_moments(*(total[i] for i in mom))
    mb, sb, _ = weighted_moments(*(boot[:, i] for i in mom))
    edges = np.arange(H.size + 1) * width / scale
    share = H / tot if tot > 0 else H
    return Distribution(
        unit=unit,
        mean=float(mean) / scale,
        sd=float(sd) / scale,
        rms=float(rms) / scale,
        max=vmax / scale,
        quantiles={quantile_key(v): float(x) for v, x in zip(qs, q)},
        ci95={quantile_key(v): _pair(ci[:, j]) for j, v in enumerate(qs)},
        mean_ci95=_pair(np.percentile(mb / scale, [2.5, 97.5])),
        sd_ci95=_pair(np.percentile(sb / scale, [2.5, 97.5])),
        edges=tuple(float(e) for e in edges),
        distance_share=tuple(float(s) for s in share),
        overflow_share=float(share[-1]),
    )


def bootstrap_estimate(trips: int, params: UsageParams):
    """The work of the bootstrap of :func:`merge` over ``trips`` trips: resample-trips and the
    memory of the resample matrix, its products with the trip summaries and their quantiles."""
    from asc_sizing.io.work import Estimate

    B, L = params.bootstrap, Layout.of(params)
    memory = 8.0 * B * (2 * trips + 3 * L.size)  # counts, boot, and the quantiles' cumulative sums
    return Estimate(f"the bootstrap of {B:,} resamples over {trips:,} trips", B * trips, "resample-trips", memory)


def _no_trip(summaries, dataset) -> InputError:
    """Why no trip could be used: each skipped trip's reason (up to ten)."""
    reasons = [n for s in summaries for n in s.notes if "skipped:" in n]
    where = ", ".join(dataset) or "logs"
    if not reasons:
        return InputError([Problem(where, None, None, "", "no usable trip in the logs")])
    shown = [Problem(where, None, None, "", f"no usable trip: {r}") for r in sorted(reasons)[:10]]
    if len(reasons) > 10:
        shown.append(Problem(where, None, None, "", f"... and {len(reasons) - 10} more trips skipped"))
    return InputError(shown)


def lower_bound(dist: Distribution, bins, scale: float, q: float) -> bool:
    """Whether quantile ``q`` of ``dist`` lies in the last bin of its histogram ``bins`` (which
    also holds every value beyond the range), so that it is only a lower bound."""
    end = bins.width * (bins.count - 1) / scale
    return dist.quantiles[quantile_key(q)] >= end and dist.overflow_share > 0


def target_refusals(r: UsageResult) -> list[str]:
    """Why a target of ``r`` cannot be written into a targets fragment (empty: it can): a quantile
    that is only a lower bound, or not a finite number."""
    p = r.params
    out = []
    for name, value, dist, bins, scale, q in (
        ("normal_use_lateral_acceleration", r.normal_use_lateral_acceleration, r.lateral_acceleration,
         p.lateral_bins, 1.0, p.normal_use_quantile),
        ("design_steering_rate", r.design_steering_rate, r.steering_rate, p.steering_bins, RAD_PER_DEG,
         p.design_quantile),
    ):  # fmt: skip
        if not np.isfinite(value):
            out.append(f"{name} is not a finite number")
        elif lower_bound(dist, bins, scale, q):
            end = bins.width * (bins.count - 1) / scale
            out.append(
                f"{name}: p{q:g} lies beyond {end:g} {dist.unit}, the histogram's range, so it is only a lower bound"
            )
    return out


def _range_warnings(dist: Distribution, bins, scale: float, qs, name: str) -> list[str]:
    """A quantile in the last histogram bin is only a lower bound: say so for each."""
    end = bins.width * (bins.count - 1) / scale
    out = []
    for q in qs:
        if lower_bound(dist, bins, scale, q):
            out.append(
                f"p{q:g} of |{name}| lies in the histogram's last bin (from {end:g} {dist.unit}; "
                f"{dist.overflow_share:.3%} of the distance is there): it is only a lower bound"
            )
    return out


def merge(summaries: list[TripSummary], params: UsageParams, dataset=(), tool: str = "", date: str = "") -> UsageResult:
    """Merge trip summaries (in any order) into the fleet statistics.

    The summaries are sorted by trip key first, so every sum runs in the same order whatever the
    partitioning. Bootstrap: ``params.bootstrap`` resamples of the trips with replacement (seed
    ``params.seed``); each statistic's 95 % interval is the 2.5/97.5 percentile of its resamples.
    """
    kept = sorted((s for s in summaries if s.vector is not None), key=lambda s: s.key)
    notes = tuple(sorted(n for s in summaries for n in s.notes))
    if not kept:
        raise _no_trip(summaries, dataset)
    keys = [s.key for s in kept]
    if len(set(keys)) != len(keys):
        raise InputError([Problem(", ".join(dataset), None, None, "", "a trip appears twice in the inputs")])
    L = Layout.of(params)
    M = np.stack([s.vector for s in kept])
    total = M.sum(axis=0)
    n = len(kept)
    rng = np.random.default_rng(params.seed)
    counts = rng.multinomial(n, np.full(n, 1.0 / n), size=params.bootstrap).astype(float)
    boot = counts @ M
    if total[L["a_w"]] <= 0:
        raise InputError(
            [Problem(", ".join(dataset), None, None, "", "no samples at or above the minimum speed in the logs")]
        )
    if total[L["r_w"]] <= 0:
        longest = float(M[:, L["duration"]].max())
        n, missing, gaps = (int(total[L[k]]) for k in ("samples", "finite", "gaps"))
        missing = n - missing
        dts = [x.dt for x in kept if x.dt]
        window = (
            params.sg_window
            if params.sg_window is not None
            else (params.steering_filter(min(dts)).window if dts else 0.0)
        )  # the auto window at the fastest sample rate: the shortest of the trips'
        why = (
            f"every Savitzky-Golay window of {window:g} s holds a missing sample or a gap "
            f"({missing:,} of {n:,} samples have a missing channel, {gaps:,} gaps)"
            if longest > window
            else f"the --window of {window:g} s is longer than every trip (the longest has {longest:.3g} s)"
        )
        raise InputError([Problem(", ".join(dataset), None, None, "", f"no steering-rate sample: {why}")])

    qs = tuple(sorted(set(QUANTILES) | {params.normal_use_quantile, params.design_quantile}))
    lat = _distribution(
        total,
        boot,
        L.a_hist,
        (L["a_w"], L["a_w1"], L["a_w2"]),
        params.lateral_bins.width,
        1.0,
        "m/s^2",
        qs,
        float(M[:, L["a_max"]].max()),
    )
    steer = _distribution(
        total,
        boot,
        L.r_hist,
        (L["r_w"], L["r_w1"], L["r_w2"]),
        params.steering_bins.width,
        RAD_PER_DEG,
        "deg/s",
        qs,
        float(M[:, L["r_max"]].max()),
    )
    dk = quantile_key(params.design_quantile)
    nk = quantile_key(params.normal_use_quantile)
    design = steer.quantiles[dk]
    design_boot = histogram_quantiles(boot[:, L.r_hist], params.steering_bins.width, [params.design_quantile])[:, 0]

    ev = [L[k] for k in ("ev_n", "ev_x", "ev_y", "ev_xx", "ev_xy", "ev_yy")]
    slope, icpt, s2, cxx = line_fit(*(total[i] for i in ev))
    slope_b, icpt_b, _, _ = line_fit(*(boot[:, i] for i in ev))
    n_ev = int(total[L["ev_n"]])
    x0 = design * RAD_PER_DEG  # rad/s
    at = float(icpt + slope * x0)
    at_b = icpt_b + slope_b * design_boot
    xbar = total[L["ev_x"]] / max(n_ev, 1)
    se_slope = float(np.sqrt(s2 / cxx)) if n_ev >= 3 and cxx > 0 else float("nan")
    se_icpt = float(np.sqrt(s2 * (1.0 / n_ev + xbar * xbar / cxx))) if n_ev >= 3 and cxx > 0 else float("nan")
    se_at = float(np.sqrt(s2 * (1.0 / n_ev + (x0 - xbar) ** 2 / cxx))) if n_ev >= 3 and cxx > 0 else float("nan")
    events = [s.events for s in kept if s.events.size]
    pts = np.concatenate(events) if events else np.empty((0, 3))
    pts = pts * np.array([1 / RAD_PER_DEG, 1.0, 3.6])

    def ci(a):
        a = a[np.isfinite(a)]
        return _pair(np.percentile(a, [2.5, 97.5])) if a.size else (float("nan"), float("nan"))

    jerk = JerkFit(
        events=n_ev,
        slope=float(slope) * RAD_PER_DEG,
        intercept=float(icpt),
        slope_se=se_slope * RAD_PER_DEG,
        intercept_se=se_icpt,
        slope_ci95=tuple(v * RAD_PER_DEG for v in ci(slope_b)),
        intercept_ci95=ci(icpt_b),
        residual_sd=float(np.sqrt(s2)) if np.isfinite(s2) else float("nan"),
        design_steering_rate=design,
        at_design_steering_rate=at,
        at_design_ci95=ci(at_b),
        at_design_se=se_at,
        points=pts,
    )
    warnings = _range_warnings(lat, params.lateral_bins, 1.0, qs, "a_y") + _range_warnings(
        steer, params.steering_bins, RAD_PER_DEG, qs, "steering rate"
    )
    rates = np.array([1.0 / s.dt for s in kept if s.dt])
    sample_rate = (float(np.median(rates)), float(rates.min()), float(rates.max())) if rates.size else None
    vehicles = {part for s in kept for part in s.key.split("/") if part.startswith("vehicle=")}
    if sample_rate is not None:
        filt = params.steering_filter(1.0 / sample_rate[1])  # the lowest rate is the worst case
        if not filt.meets_bias:
            notes += (
                f"at {sample_rate[1]:.4g} Hz no Savitzky-Golay window of order {params.sg_order} reads "
                f"{params.bandwidth:g} Hz within {params.max_bias:.0%}; the design steering rate may be low by "
                f"{1.0 - filt.gain_at_bandwidth:.1%} for content at {params.bandwidth:g} Hz",
            )
    return UsageResult(
        sample_rate=sample_rate,
        vehicles=len(vehicles) if vehicles else None,
        dataset=tuple(dataset),
        trips=n,
        trips_skipped=len(summaries) - n,
        samples=int(total[L["samples"]]),
        samples_used=int(total[L["used"]]),
        distance=float(total[L["distance"]]),
        duration=float(total[L["duration"]]),
        distance_used=float(total[L["distance_used"]]),
        duration_used=float(total[L["duration_used"]]),
        gaps=int(total[L["gaps"]]),
        lateral_acceleration=lat,
        steering_rate=steer,
        jerk_relation=jerk,
        normal_use_lateral_acceleration=lat.quantiles[nk],
        normal_use_ci95=lat.ci95[nk],
        design_steering_rate=design,
        design_ci95=steer.ci95[dk],
        params=params,
        notes=notes + tuple(warnings),
        tool=tool,
        date=date,
        warnings=tuple(warnings),
    )
