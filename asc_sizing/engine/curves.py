"""Curves of the sizing method against lateral acceleration, for the figures (Figs. 4, 7, 8, 10).

Pure computing on a validated spec and its sheet: the same engine functions the sheet uses,
evaluated on a dense lateral-acceleration grid, so every figure shows the numbers the sheet
was built from.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.constants import DEG_PER_RAD, G0
from asc_sizing.engine import holding, rate
from asc_sizing.engine.torques import actuator_torques, hold_acceleration, passive_gradient, roll_curve

CURVE_POINTS = 201  # lateral-acceleration samples of the torque and roll curves


@dataclass(frozen=True)
class RollCurves:
    """Target and passive roll angle against lateral acceleration (Fig. 4).

    Attributes
    ----------
    mu : lateral acceleration [m/s^2]
    phi_target : target roll angle (:func:`asc_sizing.engine.roll.target_roll_angle`) [deg]
    phi_passive : roll angle of the passive vehicle, ``s_p*mu`` (Eq. 1 with no active moment) [deg]
    target_point : (a_y [m/s^2], roll angle [deg]) of the stated target
    blend_start, control_range_end : [m/s^2]
    blend : ``"hold"`` or ``"smooth"``
    """

    mu: np.ndarray
    phi_target: np.ndarray
    phi_passive: np.ndarray
    target_point: tuple[float, float]
    blend_start: float
    control_range_end: float
    blend: str


@dataclass(frozen=True)
class AxleTorqueCurves:
    """One actuator's torques against lateral acceleration, one row per beta (Figs. 7, 8).

    Attributes
    ----------
    axle : ``"front"`` or ``"rear"``
    mu : lateral acceleration [m/s^2], shape (M,)
    beta : load-transfer shares [-], shape (B,): the spec's beta table and the beta of the torque
        requirement
    m_a : active actuator torque, Eqs. (12)/(13) [N*m], shape (B, M)
    T_a : passive + active actuator torque, Eq. (15) [N*m], shape (B, M)
    m_phi : total roll moment at the actuator, Eq. (14) [N*m], shape (B, M)
    holding_limit : right-hand side of Eq. (19), ``eta_p*eta_n*T_a`` [N*m], shape (B, M)
    requirement : (beta [-], a_y [m/s^2], m_a [N*m]) of the sheet's torque requirement (computed)
    effective : effective torque requirement (override applied) [N*m]
    limit_acceleration : lateral acceleration of the holding check [m/s^2]
    hold_acceleration : lateral acceleration from which the active moment is held [m/s^2]
    """

    axle: str
    mu: np.ndarray
    beta: np.ndarray
    m_a: np.ndarray
    T_a: np.ndarray
    m_phi: np.ndarray
    holding_limit: np.ndarray
    requirement: tuple[float, float, float]
    effective: float
    limit_acceleration: float
    hold_acceleration: float


@dataclass(frozen=True)
class JerkCurve:
    """The jerk relation of Fig. 10 and the design point (Sec. 2.1.4 b).

    Attributes
    ----------
    steering_rate : steering rates [deg/s];  jerk : lateral jerk at them [g0/s]
    reference : (steering rate [deg/s], jerk [g0/s]) the relation is drawn through
    design : (design steering rate [deg/s], design jerk [g0/s])
    """

    steering_rate: np.ndarray
    jerk: np.ndarray
    reference: tuple[float, float]
    design: tuple[float, float]


def roll_curves(cfg, points: int = CURVE_POINTS) -> RollCurves:
    """Target and passive roll curves of ``cfg`` from 0 to the vehicle limit (Fig. 4).

    Parameters
    ----------
    cfg : Config
        Validated spec (SI).
    points : int
        Lateral-acceleration samples [-].

    Returns
    -------
    RollCurves
        Roll angles in degrees against lateral acceleration in m/s^2.
    """
    v, t = cfg.vehicle, cfg.targets
    mu = np.linspace(0.0, t.limit_lateral_acceleration, points)
    s_p = passive_gradient(v)
    rad = DEG_PER_RAD
    return RollCurves(
        mu=mu,
        phi_target=np.asarray(roll_curve(v, t, mu)) * rad,
        phi_passive=s_p * mu * rad,
        target_point=(t.roll_angle_at, t.roll_angle * rad),
        blend_start=t.blend_start,
        control_range_end=t.control_range_end,
        blend=t.blend,
    )


def torque_curves(cfg, sheet, axle: str, points: int = CURVE_POINTS, betas=None) -> AxleTorqueCurves:
    """Torques of one actuator for each beta of the spec's table and the requirement's beta
    (Fig. 8), or for the given ``betas`` (Fig. 7: the paper draws beta = 0.52, the roll-stiffness
    distribution), the sheet's torque requirement point and the holding-check limit of Eq. (19).

    Parameters
    ----------
    cfg : Config
        Validated spec (SI).
    sheet : Sheet
        The spec's requirement sheet (its torque row gives the requirement point) [N*m].
    axle : str
        ``"front"`` or ``"rear"``.
    points : int
        Lateral-acceleration samples [-].
    betas : sequence of float, optional
        Load-transfer shares to draw [-]; default the spec's beta table and the requirement's beta.

    Returns
    -------
    AxleTorqueCurves
        Torques in N*m against lateral acceleration in m/s^2.
    """
    t = cfg.targets
    req = sheet.actuator(axle).requirement("torque")
    if betas is None:
        table = tuple(t.beta_table) if t.beta_table else tuple(t.beta_range)
        betas = set(table) | {float(req.basis["beta"])}  # the requirement's beta gets its curve
    betas = np.asarray(sorted(set(float(b) for b in betas)), dtype=float)
    mu = np.linspace(0.0, t.limit_lateral_acceleration, points)
    tq = actuator_torques(cfg.vehicle, t, mu[None, :], betas[:, None]).axle(axle)
    shape = (betas.size, mu.size)
    T_a = np.broadcast_to(tq.T_a, shape)
    g = cfg.actuator(axle).gear
    return AxleTorqueCurves(
        axle=axle,
        mu=mu,
        beta=betas,
        m_a=np.broadcast_to(tq.m_a, shape),
        T_a=T_a,
        m_phi=np.broadcast_to(tq.m_phi, shape),
        holding_limit=holding.min_active_torque_for_holding(g.eta_p, g.eta_n, T_a),
        requirement=(float(req.basis["beta"]), float(req.basis["a_y"]), float(req.computed)),
        effective=float(req.value),
        limit_acceleration=t.limit_lateral_acceleration,
        hold_acceleration=hold_acceleration(t),
    )


def jerk_curve(cfg, points: int = 31) -> JerkCurve:
    """The line through the origin of Fig. 10 up to 1.5x the larger steering rate, and the
    design point the torque-rate requirement uses.

    Parameters
    ----------
    cfg : Config
        Validated spec (SI).
    points : int
        Steering-rate samples [-].

    Returns
    -------
    JerkCurve
        Jerk in g0/s against steering rate in deg/s.
    """
    t = cfg.targets
    rel = t.jerk_relation
    rad = DEG_PER_RAD
    top = 1.5 * max(rel.steering_rate, t.design_steering_rate)
    w = np.linspace(0.0, top, points)
    j = rate.lateral_jerk(w, rel.steering_rate, rel.jerk)
    design = rate.lateral_jerk(t.design_steering_rate, rel.steering_rate, rel.jerk)
    return JerkCurve(
        steering_rate=w * rad,
        jerk=j / G0,
        reference=(rel.steering_rate * rad, rel.jerk / G0),
        design=(t.design_steering_rate * rad, design / G0),
    )
