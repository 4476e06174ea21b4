"""Control logic of Fig. 20 (Sec. 3.4): lateral acceleration -> target roll -> target actuator angles.

The controller takes the lateral acceleration from the sensor and, where the steering angle is
known, adds a steering feed-forward: the single-track estimate of the lateral acceleration from
speed and steering angle (:func:`asc_sizing.drive.vehicle.steady_lateral_acceleration`) leads the
measured one by the vehicle's lateral lag, so the controller adds its leading part
(:func:`controller_lateral_acceleration`). In steady state the feed-forward term vanishes and
the controller acts on the measured acceleration alone.

From the controller's lateral acceleration: the target roll angle of Fig. 4, the active roll
moments of Eqs. (1)-(11) with the load split ``beta`` (fixed, or scheduled on ``|a_y|``), the
active actuator torques ``m_a = gamma*M'`` (Eqs. 12-13), and the target output angle
``theta_a = m_a/k_out`` (:func:`target_output_angle`): with the bar twisted by ``theta_a +
phi/gamma`` the bar then carries ``T_a`` of Eq. (15) at the target roll.
"""

from __future__ import annotations

import numpy as np

from asc_sizing.drive.vehicle import spec_understeer_gradient, steady_lateral_acceleration
from asc_sizing.engine.torques import actuator_torques


def target_output_angle(m_a, k_out):
    """Target actuator output angle from the active torque: ``theta_a = m_a/k_out`` [rad].

    The bar torque is ``k_out*(theta_a + phi/gamma) = m_a + gamma*(k_out/gamma**2)*phi``, i.e.
    Eq. (15) with the held actuator's bar stiffness.

    Parameters
    ----------
    m_a : float or ndarray
        Active actuator torque (Eqs. 12-13) [N*m]
    k_out : float
        Actuator total stiffness [N*m/rad]

    Returns
    -------
    float or ndarray
        Target output angle theta_a [rad]
    """
    return np.asarray(m_a, dtype=float) / k_out


def beta_of(drive, alpha: float, a_abs):
    """Load split ``beta`` at ``|a_y|`` (Eqs. 8-9): the schedule (linear, held at its ends), the
    fixed value, or ``alpha``.

    Parameters
    ----------
    drive : DriveSpec
        The drive section (``beta``, ``beta_schedule``).
    alpha : float
        Roll-stiffness ratio, the default split [-]
    a_abs : ndarray
        Magnitude of the lateral acceleration [m/s^2]

    Returns
    -------
    ndarray
        beta [-], the shape of ``a_abs``
    """
    if drive.beta_schedule is not None:
        pts = np.asarray(drive.beta_schedule, dtype=float)
        return np.interp(a_abs, pts[:, 0], pts[:, 1])
    return np.full(np.shape(a_abs), drive.beta if drive.beta is not None else alpha)


def angle_loop_lag(J, D, c, f_c, b, dt):
    """Low-frequency lag of an actuator's closed angle loop, plus one control step [s].

    The PID loop of :func:`asc_sizing.model.pid_gains` (poles at ``-2*pi*f_c``, derivative on the
    measurement, setpoint weight ``b``) gives ``theta/theta* = (b*K_p*s + K_i)/(J*s**3 + (D +
    K_d)*s**2 + (c + K_p)*s + K_i)``; for slow references it is a delay of
    ``T = (c + (1 - b)*K_p)/K_i``. The deadbeat current command and the zero-order hold add one
    control step ``dt``.

    Parameters
    ----------
    J : float
        Rotor inertia [kg*m^2]
    D : float
        Viscous coefficient [N*m*s/rad]
    c : float
        Bar stiffness at the motor on the forward branch, ``k_out/(n**2*eta_p)`` [N*m/rad]
    f_c : float
        Closed-loop pole frequency [Hz]
    b : float
        Setpoint weight of the proportional path [-]
    dt : float
        Control step [s]

    Returns
    -------
    float
        Lag of the output angle behind its target [s]
    """
    from asc_sizing.model import pid_gains

    K_p, K_i, _ = pid_gains(J, D, c, f_c)
    return float((c + (1.0 - b) * K_p) / K_i) + dt


def feedforward_gain_for_lag(alpha, T_f, T_r, lag):
    """The feed-forward gain whose lead cancels the actuators' lag: ``k_ff = (alpha*T_f + (1 -
    alpha)*T_r)/tau_L`` [-].

    For slow signals the feed-forward term ``k*(a_s - lowpass(a_s))`` of
    :func:`controller_lateral_acceleration` leads the measured acceleration by ``k*tau_L``; the
    active moment lags by the angle loops' lag, weighted by each axle's share of the active roll
    moment (Eq. 3: ``alpha`` front). Equal lead and lag make the active moment follow the measured
    lateral acceleration through the static map of Eqs. (1)-(13) (Fig. 4), which is what the
    control law is designed as.

    Parameters
    ----------
    alpha : float
        Front share of the active roll moment (Eq. 3) [-]
    T_f : float
        Lag of the front actuator's angle loop [s], :func:`angle_loop_lag`
    T_r : float
        Lag of the rear one [s]
    lag : float
        Lateral lag of the feed-forward model, ``drive.lateral_lag`` [s]

    Returns
    -------
    float
        k_ff [-]
    """
    return (alpha * T_f + (1.0 - alpha) * T_r) / lag


def actuator_lags(cfg, drive) -> tuple[float, float]:
    """:func:`angle_loop_lag` of the front and rear actuator of ``cfg`` with the ``drive`` settings [s]."""
    out = []
    for axle in ("front", "rear"):
        act = cfg.actuator(axle)
        c = act.stiffness.total / (act.gear.ratio**2 * act.gear.eta_p)
        out.append(
            angle_loop_lag(
                act.motor.inertia,
                act.motor.viscous_damping,
                c,
                cfg.simulation.controller_bandwidth,
                drive.setpoint_weight,
                drive.control_dt,
            )
        )
    return out[0], out[1]


def feedforward_gain(cfg, drive) -> tuple[float, str]:
    """The feed-forward gain in effect [-] and where it comes from: the spec's number, or for
    ``auto`` :func:`feedforward_gain_for_lag` of the actuators' lags (:func:`actuator_lags`)."""
    if drive.feedforward_gain != "auto":
        return float(drive.feedforward_gain), "spec"
    T_f, T_r = actuator_lags(cfg, drive)
    k = feedforward_gain_for_lag(cfg.vehicle.alpha, T_f, T_r, drive.lateral_lag)
    why = (
        f"derived: lag of the angle loops {T_f * 1e3:.3g}/{T_r * 1e3:.3g} ms (front/rear) / lateral lag "
        f"{drive.lateral_lag:g} s"
    )
    return k, why


def controller_lateral_acceleration(a_meas, a_steer, gain, lag, dt, lowpass):
    """Lateral acceleration the controller acts on: ``a_meas + gain*(a_steer - lowpass(a_steer))``.

    ``lowpass`` is the first-order lag of time constant ``lag`` (exact for a held input); its
    difference to ``a_steer`` is the part of the steering estimate that leads the measured
    acceleration.

    Parameters
    ----------
    a_meas : ndarray
        Measured lateral acceleration [m/s^2]
    a_steer : ndarray or None
        Steering-based estimate [m/s^2]
    gain : float
        Feed-forward weight [-]
    lag : float
        Lateral lag [s]
    dt : float
        Sample time [s]
    lowpass : callable
        The kernel ``lowpass(x, alpha, out)``

    Returns
    -------
    ndarray
        Lateral acceleration the controller acts on [m/s^2]
    """
    a_meas = np.asarray(a_meas, dtype=float)
    if a_steer is None or gain == 0.0:
        return a_meas.copy()
    lp = np.empty_like(a_meas)
    lowpass(np.ascontiguousarray(a_steer, dtype=float), 1.0 - np.exp(-dt / lag), lp)
    return a_meas + gain * (a_steer - lp)


def steering_lateral_acceleration(cfg, drive, speed, steering_wheel_angle):
    """Single-track steady-state estimate of the lateral acceleration from speed and steering.

    Parameters
    ----------
    cfg : Config
        The spec (wheelbase, l_f, l_r).
    drive : DriveSpec
        Mass, cornering stiffnesses, steering ratio.
    speed : ndarray
        Speed [m/s]
    steering_wheel_angle : ndarray
        Steering-wheel angle [rad]

    Returns
    -------
    ndarray
        Lateral acceleration [m/s^2]
    """
    K_us = spec_understeer_gradient(cfg, drive)
    return steady_lateral_acceleration(
        speed, np.asarray(steering_wheel_angle) / drive.steering_ratio, cfg.vehicle.wheelbase, K_us
    )


TABLE_STEP = 0.002  # lateral-acceleration step of the target table [m/s^2]


def target_table(cfg, drive, a_max: float):
    """The chain of Eqs. (1)-(13) tabulated over ``[-a_max, a_max]``: grid [m/s^2], target roll
    [rad], target rotor angles (M, 2) [rad].

    The grid has a step of :data:`TABLE_STEP` and contains the kinks of the target curve (0, the
    blend start and the end of the control range, both signs), so that linear interpolation is
    exact where the curve is piecewise linear (``blend: hold`` with a fixed beta) and within
    ``TABLE_STEP**2/8`` times the curvature elsewhere (below 1e-7 rad of roll with the reference
    data).

    Parameters
    ----------
    cfg : Config
        The spec (vehicle, targets, actuators).
    drive : DriveSpec
        The drive section (beta).
    a_max : float
        Largest ``|a_y|`` to cover [m/s^2]

    Returns
    -------
    grid : ndarray (M,)
        Lateral acceleration [m/s^2]
    phi_t : ndarray (M,)
        Target roll angle [rad]
    theta : ndarray (M, 2)
        Target rotor angles, front and rear [rad]
    """
    from asc_sizing.engine.torques import roll_curve

    t = cfg.targets
    a_max = max(float(a_max), t.control_range_end) + TABLE_STEP
    n = int(np.ceil(a_max / TABLE_STEP))
    half = np.arange(n + 1) * TABLE_STEP
    kinks = np.array([t.blend_start, t.control_range_end])
    half = np.union1d(half, kinks[kinks < half[-1]])
    grid = np.concatenate([-half[:0:-1], half])
    beta = beta_of(drive, cfg.vehicle.alpha, np.abs(grid))
    tq = actuator_torques(cfg.vehicle, t, grid, beta)
    phi_t = np.asarray(roll_curve(cfg.vehicle, t, grid), dtype=float)
    theta = np.empty((grid.shape[0], 2))
    for j, axle in enumerate(("front", "rear")):
        act = cfg.actuator(axle)
        theta[:, j] = act.gear.ratio * target_output_angle(tq.axle(axle).m_a, act.stiffness.total)
    return grid, phi_t, theta


def targets(cfg, drive, a_ctrl):
    """Target roll angle and target rotor angles of both actuators (interpolated in :func:`target_table`).

    Parameters
    ----------
    cfg : Config
        The spec.
    drive : DriveSpec
        The drive section.
    a_ctrl : ndarray (N,)
        Lateral acceleration the controller acts on [m/s^2]

    Returns
    -------
    phi_t : ndarray (N,)
        Target roll angle [rad]
    theta : ndarray (N, 2)
        Target rotor angles, front and rear [rad]
    """
    a_ctrl = np.asarray(a_ctrl, dtype=float)
    grid, phi_g, theta_g = target_table(cfg, drive, float(np.max(np.abs(a_ctrl), initial=0.0)))
    phi_t = np.interp(a_ctrl, grid, phi_g)
    theta = np.empty((a_ctrl.shape[0], 2))
    for j in range(2):
        theta[:, j] = np.interp(a_ctrl, grid, theta_g[:, j])
    return phi_t, theta
