"""Chain Eqs. (1)-(15) for a spec: actuator torques against lateral acceleration and beta.

A spec whose axles state a tyre vertical stiffness runs the extended Eqs. (1')-(15') of
:mod:`asc_sizing.engine.roll` (tyres in series with the suspension, an extension beyond the
paper); without it, the paper's equations as printed, on a separate code path.

The functions read the vehicle and target sections of a validated spec
(:class:`~asc_sizing.schema.models.VehicleSpec`, :class:`~asc_sizing.schema.models.TargetSpec`) by
attribute; the engine imports nothing of the spec layer, which sits above it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.constants import G0
from asc_sizing.engine import roll


@dataclass(frozen=True)
class AxleTorques:
    """One axle's torques at the actuator [N*m] (arrays broadcast over mu and beta)."""

    M_a: np.ndarray  # active roll moment before redistribution, Eq. (3)/(4) [N*m]
    dW: np.ndarray  # load transfer, Eq. (6)/(7) [N]
    dW_prime: np.ndarray  # redistributed load transfer, Eq. (8)/(9) [N]
    M_prime: np.ndarray  # redistributed active roll moment, Eq. (10)/(11) [N*m]
    m_a: np.ndarray  # active actuator torque, Eq. (12)/(13) [N*m]
    T_a: np.ndarray  # passive + active actuator torque, Eq. (15) [N*m]
    m_phi: np.ndarray  # total roll moment at the actuator, Eq. (14) [N*m]
    phi_u: np.ndarray | float = 0.0  # roll angle of the axle on its tyres (0: rigid tyres) [rad]


@dataclass(frozen=True)
class Torques:
    mu: np.ndarray  # [m/s^2]
    beta: np.ndarray  # [-]
    phi: np.ndarray  # [rad]
    front: AxleTorques
    rear: AxleTorques

    def axle(self, name: str) -> AxleTorques:
        if name not in ("front", "rear"):
            raise ValueError(f"unknown axle {name!r}; expected front or rear")
        return getattr(self, name)


def compliant_tyres(vehicle) -> bool:
    """Whether either axle states a tyre vertical stiffness (then the sheet runs Eqs. 1'-15',
    :mod:`asc_sizing.engine.roll`; otherwise the paper's Eqs. 1-15 as printed)."""
    return vehicle.front.tyre_vertical_stiffness is not None or vehicle.rear.tyre_vertical_stiffness is not None


@dataclass(frozen=True)
class AxleRoll:
    """One axle's roll data for Eqs. (1')-(15'): tyre roll stiffness ``K_t`` [N*m/rad] (None:
    rigid tyres), series share ``rho`` [-], roll-centre moment per unit lateral acceleration
    ``Fh`` [kg*m]."""

    K_t: float | None
    rho: float
    Fh: float

    @classmethod
    def of(cls, vehicle, name: str) -> AxleRoll:
        a = vehicle.axle(name)
        l_other = vehicle.l_r if name == "front" else vehicle.l_f
        Fh = float(roll.roll_centre_moment(1.0, vehicle.sprung_mass, l_other, vehicle.wheelbase, a.roll_centre_height))
        if a.tyre_vertical_stiffness is None:
            return cls(None, 1.0, Fh)
        K_t = float(roll.tyre_roll_stiffness(a.tyre_vertical_stiffness, a.track))
        return cls(K_t, float(roll.series_share(K_t, a.roll_stiffness)), Fh)

    def phi_u(self, K_phi, phi, M_a, mu):
        """Axle roll angle [rad] (:func:`asc_sizing.engine.roll.axle_roll_angle`; 0 for rigid tyres)."""
        if self.K_t is None:
            return np.zeros(np.broadcast(phi, M_a, mu).shape)
        return roll.axle_roll_angle(K_phi, phi, M_a, mu * self.Fh, self.K_t)


def passive_gradient(vehicle) -> float:
    """Roll gradient of the body with the actuators held [rad/(m/s^2)]: Eq. (1) with no active
    moment (:func:`asc_sizing.engine.roll.passive_roll_gradient`), or Eq. (1') with compliant
    tyres (:func:`asc_sizing.engine.roll.passive_roll_gradient_tyres`)."""
    v = vehicle
    if not compliant_tyres(v):
        return roll.passive_roll_gradient(v.sprung_mass, v.roll_arm, v.front.roll_stiffness, v.rear.roll_stiffness, G0)
    f, r = AxleRoll.of(v, "front"), AxleRoll.of(v, "rear")
    return roll.passive_roll_gradient_tyres(
        v.sprung_mass, v.roll_arm, v.front.roll_stiffness, v.rear.roll_stiffness, f.rho, r.rho, f.Fh, r.Fh, G0
    )


def roll_curve(vehicle, targets, mu):
    """Target roll angle [rad] at lateral acceleration ``mu`` [m/s^2] for this spec (Fig. 4): the
    body's roll against the road (with compliant tyres the axles take part of it)."""
    s_p = passive_gradient(vehicle)
    return roll.target_roll_angle(
        mu,
        targets.roll_angle,
        targets.roll_angle_at,
        targets.blend_start,
        targets.control_range_end,
        s_p,
        targets.blend,
    )


def torques_at(vehicle, mu, phi, beta) -> Torques:
    """Evaluate the chain of Eqs. (1)-(15) at lateral acceleration ``mu`` [m/s^2], roll angle
    ``phi`` [rad] and load split ``beta`` [-]. Arguments broadcast: pass ``mu[None, :]`` and
    ``beta[:, None]`` for a (beta x mu) table."""
    mu = np.asarray(mu, dtype=float)
    beta = np.asarray(beta, dtype=float)
    phi = np.asarray(phi, dtype=float)
    if compliant_tyres(vehicle):
        return _torques_at_tyres(vehicle, mu, phi, beta)
    v, f, r = vehicle, vehicle.front, vehicle.rear
    W_s, h_s, l = v.sprung_mass, v.roll_arm, v.wheelbase
    M_af = roll.front_active_roll_moment(mu, phi, W_s, h_s, f.roll_stiffness, r.roll_stiffness, v.alpha, G0)
    M_ar = roll.rear_active_roll_moment(M_af, v.alpha)
    dW_f = roll.load_transfer(mu, phi, f.roll_stiffness, M_af, f.track, f.roll_centre_height, v.l_r, l, W_s)
    dW_r = roll.load_transfer(mu, phi, r.roll_stiffness, M_ar, r.track, r.roll_centre_height, v.l_f, l, W_s)
    dWp_f, dWp_r = roll.redistribute_load_transfer(dW_f, dW_r, beta)
    Mp_f = roll.redistributed_active_roll_moment(
        mu, phi, dWp_f, f.roll_stiffness, f.track, f.roll_centre_height, v.l_r, l, W_s
    )
    Mp_r = roll.redistributed_active_roll_moment(
        mu, phi, dWp_r, r.roll_stiffness, r.track, r.roll_centre_height, v.l_f, l, W_s
    )
    return Torques(
        mu=mu,
        beta=beta,
        phi=phi,
        front=_axle(f, phi, M_af, dW_f, dWp_f, Mp_f),
        rear=_axle(r, phi, M_ar, dW_r, dWp_r, Mp_r),
    )


def _torques_at_tyres(vehicle, mu, phi, beta) -> Torques:
    """:func:`torques_at` with compliant tyres: Eqs. (4'), (3), (6')-(7'), (8)-(9), (10')-(11'),
    (12)-(13) and (14')-(15') with the suspension deflection ``phi - phi_u``."""
    v, f, r = vehicle, vehicle.front, vehicle.rear
    W_s, h_s, l = v.sprung_mass, v.roll_arm, v.wheelbase
    tf, tr = AxleRoll.of(v, "front"), AxleRoll.of(v, "rear")
    M_af = roll.front_active_roll_moment_tyres(
        mu, phi, W_s, h_s, f.roll_stiffness, r.roll_stiffness, tf.rho, tr.rho, tf.Fh, tr.Fh, v.alpha, G0
    )
    M_ar = roll.rear_active_roll_moment(M_af, v.alpha)
    dW_f = roll.load_transfer_tyres(
        mu, phi, f.roll_stiffness, M_af, f.track, f.roll_centre_height, v.l_r, l, W_s, tf.rho
    )
    dW_r = roll.load_transfer_tyres(
        mu, phi, r.roll_stiffness, M_ar, r.track, r.roll_centre_height, v.l_f, l, W_s, tr.rho
    )
    dWp_f, dWp_r = roll.redistribute_load_transfer(dW_f, dW_r, beta)
    Mp_f = roll.redistributed_active_roll_moment_tyres(
        mu, phi, dWp_f, f.roll_stiffness, f.track, f.roll_centre_height, v.l_r, l, W_s, tf.rho
    )
    Mp_r = roll.redistributed_active_roll_moment_tyres(
        mu, phi, dWp_r, r.roll_stiffness, r.track, r.roll_centre_height, v.l_f, l, W_s, tr.rho
    )
    return Torques(
        mu=mu,
        beta=beta,
        phi=phi,
        front=_axle(f, phi, M_af, dW_f, dWp_f, Mp_f, tf.phi_u(f.roll_stiffness, phi, Mp_f, mu)),
        rear=_axle(r, phi, M_ar, dW_r, dWp_r, Mp_r, tr.phi_u(r.roll_stiffness, phi, Mp_r, mu)),
    )


def _axle(spec, phi, M_a, dW, dWp, Mp, phi_u=None) -> AxleTorques:
    """One axle's torques; with compliant tyres (``phi_u`` given) Eqs. (14')-(15') take the
    suspension deflection ``phi - phi_u`` [rad] in place of ``phi``."""
    g = spec.transmission_ratio
    defl = phi if phi_u is None else phi - phi_u
    return AxleTorques(
        M_a=M_a,
        dW=dW,
        dW_prime=dWp,
        M_prime=Mp,
        m_a=roll.actuator_active_torque(g, Mp),
        T_a=roll.actuator_torque(g, spec.torsion_roll_rate, defl, Mp),
        m_phi=roll.actuator_total_roll_moment(g, spec.coil_roll_rate, spec.torsion_roll_rate, defl, Mp),
        phi_u=0.0 if phi_u is None else phi_u,
    )


def hold_acceleration(targets) -> float:
    """Lateral acceleration [m/s^2] from which the actuators hold their active moment: the blend
    start for ``blend="hold"``, the end of the control range for ``blend="smooth"``."""
    return targets.blend_start if targets.blend == "hold" else targets.control_range_end


def actuator_torques(vehicle, targets, mu, beta) -> Torques:
    """Actuator torques along the target roll curve (Fig. 4) at ``mu`` [m/s^2] and ``beta`` [-].

    Up to :func:`hold_acceleration` the chain of Eqs. (1)-(15) runs at ``mu`` on the target roll
    angle. Beyond it each actuator holds the redistributed active moment it had there (the motor
    holds its angle, the gear is stuck): ``M'``, ``m_a``, ``dW`` and ``dW'`` keep their held
    values, while the roll angle grows with the passive gradient and the torsion spring adds
    its passive torque, so ``T_a`` (Eq. 15) and ``m_phi`` (Eq. 14) use the actual roll angle.
    With compliant tyres the axle roll ``phi_u`` is the one at the actual lateral acceleration
    (the tyres carry the actual roll-centre force), and Eqs. (14')-(15') use ``phi - phi_u``.
    """
    mu = np.asarray(mu, dtype=float)
    mu_hold = hold_acceleration(targets)
    mu_act = np.sign(mu) * np.minimum(np.abs(mu), mu_hold)
    held = torques_at(vehicle, mu_act, roll_curve(vehicle, targets, mu_act), beta)
    phi = np.asarray(roll_curve(vehicle, targets, mu), dtype=float)
    tyres = compliant_tyres(vehicle)
    axles = {}
    for name, spec in (("front", vehicle.front), ("rear", vehicle.rear)):
        h = held.axle(name)
        phi_u = AxleRoll.of(vehicle, name).phi_u(spec.roll_stiffness, phi, h.M_prime, mu) if tyres else None
        axles[name] = _axle(spec, phi, h.M_a, h.dW, h.dW_prime, h.M_prime, phi_u)
    return Torques(mu=mu, beta=held.beta, phi=phi, front=axles["front"], rear=axles["rear"])
