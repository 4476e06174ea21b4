"""Settings of the fleet statistics: bins, thresholds, windows (all SI; docs/usage.md)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from asc_sizing.constants import RAD_PER_DEG
from asc_sizing.usage.sg import derivative_coefficients, gain, noise_gain, window_for_bandwidth, window_samples

KMH = 1 / 3.6  # m/s per km/h

QUANTILES = (50.0, 90.0, 97.7, 99.0, 99.9)
"""Reported quantiles [%]; 97.7 is the one-sided "2 sigma" level of a normal distribution."""


def quantile_key(q: float) -> str:
    """JSON key of a quantile: 97.7 -> ``"p97_7"``."""
    text = f"{q:g}".replace(".", "_")
    return f"p{text}"


@dataclass(frozen=True)
class Bins:
    """Fixed histogram bins ``[0, width, 2 width, ..., count * width]``; larger values fall in
    the last bin (counted as overflow)."""

    width: float
    count: int

    @property
    def edges(self) -> np.ndarray:
        return np.arange(self.count + 1) * self.width

    def index(self, x: np.ndarray) -> np.ndarray:
        """Bin of each non-negative value (the last bin for anything beyond the range)."""
        return np.minimum((x * (1.0 / self.width)).astype(np.int64), self.count - 1)


@dataclass(frozen=True)
class SGFilter:
    """A Savitzky-Golay derivative as used at one sample rate.

    Attributes
    ----------
    samples : int
        Window length [samples], odd
    order : int
        Polynomial degree [-]
    dt : float
        Sample interval [s]
    bandwidth : float
        Frequency the gain is stated at [Hz]
    gain_at_bandwidth : float
        Amplitude ratio there, :func:`asc_sizing.usage.sg.gain` [-]
    noise_gain : float
        Derivative noise per unit sample noise, :func:`asc_sizing.usage.sg.noise_gain` [1/s]
    meets_bias : bool
        False when no window of the order meets the bias bound at this sample rate
    """

    samples: int
    order: int
    dt: float
    bandwidth: float
    gain_at_bandwidth: float
    noise_gain: float
    meets_bias: bool

    @classmethod
    def of(cls, n: int, order: int, dt: float, bandwidth: float, met: bool) -> SGFilter:
        return cls(n, order, dt, bandwidth, float(gain(n, order, bandwidth, dt)), noise_gain(n, order, dt), met)

    @property
    def coefficients(self) -> np.ndarray:
        """The derivative weights, :func:`asc_sizing.usage.sg.derivative_coefficients`."""
        return derivative_coefficients(self.samples, self.order)

    @property
    def window(self) -> float:
        """Time spanned by the window, ``(samples - 1) dt`` [s]."""
        return (self.samples - 1) * self.dt

    def describe(self) -> dict:
        return {
            "order": self.order,
            "samples": self.samples,
            "window_s": round(self.window, 9),
            "bandwidth_hz": self.bandwidth,
            "gain_at_bandwidth": round(self.gain_at_bandwidth, 6),
            "noise_gain_per_s": round(self.noise_gain, 6),
        }


@dataclass(frozen=True)
class UsageParams:
    """How the logs are turned into statistics. Defaults are the documented ones."""

    min_speed: float = 10 * KMH  # [m/s] samples slower than this are left out
    sg_window: float | None = None  # [s] steering-rate window; None: the widest that meets max_bias at bandwidth
    sg_order: int = 5  # [-] polynomial degree of the steering-rate Savitzky-Golay fit
    bandwidth: float = 3.0  # [Hz] steering content read without bias (ASSUMED: human steering up to 3 Hz)
    max_bias: float = 0.01  # [-] largest attenuation of the steering rate at the bandwidth
    jerk_window: float = 0.25  # [s] Savitzky-Golay window of the lateral jerk (rounded to an odd count)
    jerk_order: int = 3  # [-] polynomial degree of the jerk fit
    gap_factor: float = 1.5  # [-] a time step above gap_factor * nominal step is a gap
    event_threshold: float = 20 * RAD_PER_DEG  # [rad/s] |steering rate| that starts and ends an event
    event_speed: tuple[float, float] = (40 * KMH, 100 * KMH)  # [m/s] speed band of events (Fig. 10)
    lateral_bins: Bins = field(default_factory=lambda: Bins(0.05, 300))  # [m/s^2] 0..15
    steering_bins: Bins = field(default_factory=lambda: Bins(2 * RAD_PER_DEG, 750))  # [rad/s] 0..1500 deg/s
    chunk: int = 16384  # [samples] fixed block length from the start of each trip (fits in cache)
    bootstrap: int = 1000  # [-] bootstrap resamples over trips
    seed: int = 0  # [-] seed of the bootstrap
    normal_use_quantile: float = 99.9  # [%] quantile of |a_y| written as normal_use_lateral_acceleration
    design_quantile: float = 97.7  # [%] quantile of |steering rate| written as design_steering_rate

    def steering_filter(self, dt: float) -> SGFilter:
        """The steering-rate derivative at sample interval ``dt`` [s]: the given window, or the
        widest window of ``sg_order`` whose attenuation at ``bandwidth`` is at most ``max_bias``
        (:func:`asc_sizing.usage.sg.window_for_bandwidth`)."""
        if self.sg_window is not None:
            return SGFilter.of(window_samples(self.sg_window, dt), self.sg_order, dt, self.bandwidth, True)
        n, met = window_for_bandwidth(dt, self.bandwidth, self.max_bias, self.sg_order)
        return SGFilter.of(n, self.sg_order, dt, self.bandwidth, met)

    def jerk_filter(self, dt: float) -> SGFilter:
        """The lateral-jerk derivative at sample interval ``dt`` [s] (its own window: the jerk of a
        steering event is a peak of a noisy derivative, so it keeps the longer, quieter filter)."""
        return SGFilter.of(window_samples(self.jerk_window, dt), self.jerk_order, dt, self.bandwidth, True)

    def describe(self) -> dict:
        """The settings in engineering units, for the JSON result."""
        return {
            "min_speed_kmh": self.min_speed / KMH,
            "savitzky_golay": {
                "steering": {
                    "window_s": "auto" if self.sg_window is None else self.sg_window,
                    "order": self.sg_order,
                    "bandwidth_hz": self.bandwidth,
                    "max_bias": self.max_bias,
                },
                "jerk": {"window_s": self.jerk_window, "order": self.jerk_order},
            },
            "gap_factor": self.gap_factor,
            "event": {
                "threshold_deg_s": round(self.event_threshold / RAD_PER_DEG, 9),
                "speed_kmh": [round(v / KMH, 9) for v in self.event_speed],
            },
            "bins": {
                "lateral_acceleration_m_s2": {"width": self.lateral_bins.width, "count": self.lateral_bins.count},
                "steering_rate_deg_s": {
                    "width": round(self.steering_bins.width / RAD_PER_DEG, 9),
                    "count": self.steering_bins.count,
                },
            },
            "bootstrap": {"resamples": self.bootstrap, "seed": self.seed, "unit": "trip"},
            "normal_use_quantile": self.normal_use_quantile,
            "design_quantile": self.design_quantile,
        }
