"""Built-in manoeuvres: ISO 3888-1 double lane change, ISO 4138 steady-state circle, ISO 7401 step steer.

Each returns :class:`~asc_sizing.drive.inputs.DriveInputs` at the control step: the lateral
acceleration the roll model is driven with, the speed and the steering-wheel angle the
controller's feed-forward sees. Lateral dynamics are the linear single-track model at constant
speed (:func:`asc_sizing.drive.vehicle.single_track_matrices`), stepped exactly (zero-order hold).
"""

from __future__ import annotations

import math

import numpy as np

from asc_sizing.constants import DEG_PER_RAD
from asc_sizing.drive.inputs import DriveInputs, check_steps
from asc_sizing.drive.vehicle import single_track_matrices, spec_understeer_gradient, steer_for_curvature
from asc_sizing.model import expm

# ISO 3888-1 course: section lengths [m] (entry lane, lane change, side lane, lane change, exit)
ISO3888_SECTIONS = (15.0, 30.0, 25.0, 25.0, 15.0)
LEAD_IN = 20.0  # straight driving before the entry lane [m]
RUN_OUT = 40.0  # straight driving after the exit lane [m]


def _vehicle(cfg, drive):
    return cfg.vehicle, spec_understeer_gradient(cfg, drive)


def _zoh(v, cfg, drive, dt):
    veh = cfg.vehicle
    A, B, C, D = single_track_matrices(
        v,
        drive.vehicle_mass,
        drive.yaw_inertia,
        veh.l_f,
        veh.l_r,
        drive.cornering_stiffness_front,
        drive.cornering_stiffness_rear,
    )
    M = np.zeros((3, 3))
    M[:2, :2] = A
    M[:2, 2] = B
    E = expm(M * dt)
    return E[:2, :2], E[:2, 2], C, D


def iso4138(cfg, drive, limit=None) -> DriveInputs:
    """ISO 4138 constant-radius method as a quasi-static ramp: on a circle of radius ``R`` the
    speed rises so that ``a_y = v**2/R`` grows at ``ramp_rate`` to ``ramp_end``; the steering
    angle is the single-track steady-state one. ``limit(steps)`` judges the run's length before
    anything is allocated (:func:`~asc_sizing.drive.inputs.check_steps`)."""
    m = drive.manoeuvres
    dt = drive.control_dt
    n = check_steps(m.ramp_end / m.ramp_rate / dt, limit) + 1
    a_y = np.arange(n) * dt * m.ramp_rate
    speed = np.sqrt(a_y * m.circle_radius)
    veh, K_us = _vehicle(cfg, drive)
    steer = drive.steering_ratio * steer_for_curvature(speed, 1.0 / m.circle_radius, veh.wheelbase, K_us)
    return DriveInputs("iso4138", dt, a_y, speed, steer, meta={"radius": m.circle_radius, "ramp_rate": m.ramp_rate})


def iso7401(cfg, drive, limit=None) -> DriveInputs:
    """ISO 7401 step steer: the steering wheel turns within ``step_rise_time`` to the angle whose
    steady state is ``step_lateral_acceleration`` at ``step_speed``, from 0.5 s on (``limit`` as
    in :func:`iso4138`)."""
    m = drive.manoeuvres
    dt = drive.control_dt
    v = m.step_speed
    n = check_steps(m.step_duration / dt, limit)
    veh, K_us = _vehicle(cfg, drive)
    delta_ss = float(steer_for_curvature(v, m.step_lateral_acceleration / v**2, veh.wheelbase, K_us))
    t = np.arange(n) * dt
    delta = delta_ss * np.clip((t - 0.5) / m.step_rise_time, 0.0, 1.0)
    Phi, Gam, C, D = _zoh(v, cfg, drive, dt)
    x = np.zeros(2)
    a_y = np.empty(n)
    for k in range(n):
        a_y[k] = C @ x + D * delta[k]
        x = Phi @ x + Gam * delta[k]
    return DriveInputs(
        "iso7401",
        dt,
        a_y,
        np.full(n, v),
        drive.steering_ratio * delta,
        meta={"speed": v, "steering_wheel_angle_deg": drive.steering_ratio * delta_ss * DEG_PER_RAD},
    )


def lane_change_path(X, offset):
    """Centre line of the ISO 3888-1 course: lateral position [m] at distance ``X`` [m] from the
    start (lead-in, entry lane, cosine lane change over 30 m, side lane 25 m, cosine change back
    over 25 m, exit lane, run-out)."""
    s1, s2, s3, s4, _ = ISO3888_SECTIONS
    x1 = LEAD_IN + s1
    x2 = x1 + s2
    x3 = x2 + s3
    X = np.asarray(X, dtype=float)
    up = 0.5 * offset * (1.0 - np.cos(np.pi * np.clip((X - x1) / s2, 0.0, 1.0)))
    down = 0.5 * offset * (1.0 - np.cos(np.pi * np.clip((X - x3) / s4, 0.0, 1.0)))
    return np.where(X < x2, up, np.where(X < x3, offset, offset - down))


def iso3888(cfg, drive, speed: float | None = None, limit=None) -> DriveInputs:
    """ISO 3888-1 double lane change at ``speed`` [m/s] (default the spec's, 60 km/h; ``limit``
    as in :func:`iso4138`).

    A single-point preview driver steers the single-track vehicle along the course centre
    line: the road-wheel angle is the steady-state angle of the curvature that reaches the
    centre line at the preview point, ``kappa = 2*e/(v*T_p)**2``, ``e`` the lateral error
    there of the straight-ahead prediction.
    """
    m = drive.manoeuvres
    dt = drive.control_dt
    v = float(m.lane_change_speed if speed is None else speed)
    veh, K_us = _vehicle(cfg, drive)
    length = LEAD_IN + sum(ISO3888_SECTIONS) + RUN_OUT
    n = check_steps(length / v / dt, limit)
    Phi, Gam, C, D = _zoh(v, cfg, drive, dt)
    Lp = v * m.lane_change_preview
    steer_gain = veh.wheelbase + K_us * v * v
    vy = r = psi = X = Y = 0.0
    a_y = np.empty(n)
    delta = np.empty(n)
    p00, p01, p10, p11 = Phi[0, 0], Phi[0, 1], Phi[1, 0], Phi[1, 1]
    g0, g1 = Gam
    c0, c1 = C
    for k in range(n):
        heading = psi + vy / v
        target = float(lane_change_path(X + Lp, m.lane_offset))
        e = target - (Y + Lp * math.sin(heading))
        d = steer_gain * 2.0 * e / (Lp * Lp)
        delta[k] = d
        a_y[k] = c0 * vy + c1 * r + D * d
        vx_g = v * math.cos(psi) - vy * math.sin(psi)
        vy_g = v * math.sin(psi) + vy * math.cos(psi)
        vy, r = p00 * vy + p01 * r + g0 * d, p10 * vy + p11 * r + g1 * d
        psi += r * dt
        X += vx_g * dt
        Y += vy_g * dt
    return DriveInputs(
        "iso3888-1",
        dt,
        a_y,
        np.full(n, v),
        drive.steering_ratio * delta,
        meta={"speed": v, "lane_offset": m.lane_offset, "preview": m.lane_change_preview},
    )


MANOEUVRES = {"iso3888-1": iso3888, "iso4138": iso4138, "iso7401": iso7401}
