"""Road mix of Fig. 24: seeded stochastic speed and curvature per road class.

Generator of one class (every statistic from :class:`~asc_sizing.schema.drive.RoadClass`), on a
1 m distance grid:

1. curvature ``kappa(s)``: a first-order Gauss-Markov (Ornstein-Uhlenbeck) process in distance,
   standard deviation ``curvature_sd``, correlation length ``curvature_correlation_length``
   (:func:`gauss_markov`);
2. wished speed: the same kind of process around ``speed_mean`` with ``speed_sd`` and
   ``speed_correlation_length``, at least 10 % of the mean;
3. speed: the wished speed limited by the curvature, ``v <= sqrt(a_max/|kappa|)``, then by the
   driver's acceleration and braking limits (forward and backward passes of ``v**2``);
4. lateral acceleration ``a_y = v**2*kappa``; the steering-wheel angle is the single-track
   steady-state angle of the curvature ``lateral_lag`` ahead (the driver steers before the
   vehicle's lateral acceleration builds up).

The classes are driven one after the other, each over ``share*distance``; one generator
(``numpy.random.default_rng(seed)``) serves all, in the order of the spec.
"""

from __future__ import annotations

import numpy as np

from asc_sizing.drive.inputs import DriveInputs, check_steps
from asc_sizing.drive.vehicle import spec_understeer_gradient, steer_for_curvature

DS = 1.0  # distance grid [m]
GRID_BYTES = 100.0  # memory of one point of the distance grid (curvature, speeds, class, time) [bytes]


def gauss_markov(rng, n: int, sd: float, corr_length: float, ds: float = DS) -> np.ndarray:
    """Stationary first-order Gauss-Markov sequence: ``x[k+1] = a*x[k] + sd*sqrt(1 - a**2)*w[k]``,
    ``a = exp(-ds/corr_length)``, ``x[0] ~ N(0, sd**2)``; autocorrelation ``exp(-|s|/corr_length)``.

    The recursion runs on Python floats (the same operations as on numpy scalars, a fraction of
    their cost)."""
    a = float(np.exp(-ds / corr_length))
    w = rng.standard_normal(n).tolist()
    b = float(sd * np.sqrt(1.0 - a * a))
    prev = sd * w[0]
    x = [prev] * n
    for k in range(1, n):
        prev = a * prev + b * w[k]
        x[k] = prev
    return np.array(x)


def speed_profile(v_wish: np.ndarray, kappa: np.ndarray, a_lat: np.ndarray, a_acc: float, a_brake: float, ds=DS):
    """Speed along the grid [m/s]: wished speed limited by the curvature and the driver's
    acceleration / braking limits (forward and backward passes of ``v**2``, on Python floats)."""
    v2f = np.minimum(v_wish**2, a_lat / np.maximum(np.abs(kappa), 1e-12)).tolist()
    up = 2.0 * a_acc * ds
    down = 2.0 * a_brake * ds
    prev = v2f[0] if v2f else 0.0
    for k in range(1, len(v2f)):
        prev = min(v2f[k], prev + up)
        v2f[k] = prev
    prev = v2f[-1] if v2f else 0.0
    for k in range(len(v2f) - 2, -1, -1):
        prev = min(v2f[k], prev + down)
        v2f[k] = prev
    return np.sqrt(np.array(v2f))


def road_mix(cfg, drive, limit=None) -> DriveInputs:
    """Inputs of the road mix of ``drive.roads`` at the control step. ``limit(steps, bytes, unit)``
    judges the distance grid and then the control steps before they are allocated
    (:func:`~asc_sizing.drive.inputs.check_steps`)."""
    mix = drive.roads
    check_steps(sum(c.share for c in mix.classes) * mix.distance / DS, limit, GRID_BYTES, "metres of road (1 m grid)")
    rng = np.random.default_rng(mix.seed)
    kap, vw, alat, cls = [], [], [], []
    for j, c in enumerate(mix.classes):
        n = max(2, int(round(c.share * mix.distance / DS)))
        kap.append(gauss_markov(rng, n, c.curvature_sd, c.curvature_correlation_length))
        vw.append(
            np.maximum(c.speed_mean + gauss_markov(rng, n, c.speed_sd, c.speed_correlation_length), 0.1 * c.speed_mean)
        )
        alat.append(np.full(n, c.max_lateral_acceleration))
        cls.append(np.full(n, j, dtype=np.int64))
    kappa = np.concatenate(kap)
    v = speed_profile(np.concatenate(vw), kappa, np.concatenate(alat), mix.longitudinal_acceleration, mix.braking)
    cls = np.concatenate(cls)
    s = np.arange(kappa.size) * DS
    # time at each grid point (trapezoidal 1/v)
    t_grid = np.concatenate([[0.0], np.cumsum(2.0 * DS / (v[1:] + v[:-1]))])
    dt = drive.control_dt
    n_steps = check_steps(t_grid[-1] / dt, limit, rounding=np.floor)
    t = np.arange(n_steps) * dt
    s_t = np.interp(t, t_grid, s)
    v_t = np.interp(s_t, s, v)
    k_t = np.interp(s_t, s, kappa)
    veh = cfg.vehicle
    K_us = spec_understeer_gradient(cfg, drive)
    k_ahead = np.interp(s_t + v_t * drive.lateral_lag, s, kappa)
    steer = drive.steering_ratio * steer_for_curvature(v_t, k_ahead, veh.wheelbase, K_us)
    seg = cls[np.minimum((s_t / DS).astype(np.int64), cls.size - 1)]
    return DriveInputs(
        "roads",
        dt,
        v_t**2 * k_t,
        v_t,
        steer,
        segment=np.ascontiguousarray(seg, dtype=np.int64),
        segments=tuple(c.name for c in mix.classes),
        meta={"seed": mix.seed, "distance": float(s[-1])},
    )
