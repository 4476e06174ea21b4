"""Settings of the fleet statistics: bins, thresholds, windows (all SI; docs/usage.md)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from asc_sizing.constants import RAD_PER_DEG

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
class UsageParams:
    """How the logs are turned into statistics. Defaults are the documented ones."""

    min_speed: float = 10 * KMH  # [m/s] samples slower than this are left out
    sg_window: float = 0.25  # [s] Savitzky-Golay window (rounded to an odd sample count)
    sg_order: int = 3  # [-] polynomial degree of the Savitzky-Golay fit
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

    def describe(self) -> dict:
        """The settings in engineering units, for the JSON result."""
        return {
            "min_speed_kmh": self.min_speed / KMH,
            "savitzky_golay": {"window_s": self.sg_window, "order": self.sg_order},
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
