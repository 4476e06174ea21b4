"""Torque-rate requirement from lateral jerk: Sec. 2.1.4 b, Figs. 9-10."""

from __future__ import annotations


def lateral_jerk(steering_rate, ref_steering_rate, ref_jerk):
    """Lateral jerk at a steering rate, on the line through the origin of Fig. 10.

    Parameters
    ----------
    steering_rate : float or ndarray
        Steering angular velocity [rad/s]
    ref_steering_rate : float or ndarray
        Steering rate of the measured reference point [rad/s]
    ref_jerk : float or ndarray
        Lateral jerk at the reference point [m/s^3] (1.4 g0/s at 150 deg/s)

    Returns
    -------
    float or ndarray
        Lateral jerk [m/s^3]
    """
    return ref_jerk * steering_rate / ref_steering_rate


def required_torque_rate(jerk, m_a_normal, mu_normal):
    """Torque rate that follows the design jerk: Sec. 2.1.4 b.

    The active torque is taken as proportional to lateral acceleration around normal use, so
    ``dm_a/dt = jerk * m_a(mu_normal) / mu_normal``.

    Parameters
    ----------
    jerk : float or ndarray
        Lateral jerk [m/s^3]
    m_a_normal : float or ndarray
        Active actuator torque at the normal-use lateral acceleration [N*m]
    mu_normal : float or ndarray
        Normal-use lateral acceleration [m/s^2]

    Returns
    -------
    float or ndarray
        Required torque rate [N*m/s]
    """
    return jerk * m_a_normal / mu_normal
