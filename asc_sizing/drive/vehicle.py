"""Roll-plane vehicle and single-track lateral model around the two actuators (Sec. 3, Fig. 17).

Roll plane
----------
The sprung mass rolls about the roll axis (Eq. 1 with inertia and damping added):

    I_x*phi'' = W_s*h_s*a_y + W_s*g*h_s*phi - K_c*phi - c_phi*phi' - sum_axles(T_bar/gamma)

``K_c`` is the roll stiffness of the coil springs of both axles and ``T_bar`` the torque in each
stabilizer. The bar of one axle twists by the actuator's output angle plus the roll-induced twist
``phi/gamma`` (the same ``gamma`` as Eqs. 12-15), ``T_bar = k_out*(theta_out + phi/gamma)``
with ``k_out`` the actuator's total stiffness (Table 2): a held actuator adds the roll stiffness
``k_out/gamma**2`` (:func:`bar_roll_stiffness`), and the coil part of each axle is what is left
of the axle roll stiffness ``K_phi`` (:func:`coil_roll_stiffness`), so that a vehicle with held
actuators has exactly the roll stiffness ``K_phi_f + K_phi_r`` of Eq. (1). (Table 1's
``2*k_c_phi + 2*k_t_phi`` = 50400 N*m/rad differs from its ``K_phi_f`` = 48380 N*m/rad, and its
``2*k_t_phi*gamma**2`` from Table 2's 49 N*m/deg; the model keeps ``K_phi`` and ``k_out``.)

Single track
------------
Lateral acceleration and steering angle of the built-in manoeuvres come from the linear
single-track model at constant speed (:func:`single_track_matrices`), with the steady-state
relations :func:`understeer_gradient` and :func:`steer_for_curvature`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.constants import G0
from asc_sizing.engine.roll import total_active_roll_moment


def bar_roll_stiffness(k_out, gamma):
    """Roll stiffness of a held actuator's stabilizer: ``k_out/gamma**2`` [N*m/rad].

    The bar twists by ``phi/gamma`` for a roll angle ``phi`` and its torque acts on the body
    with the lever ``1/gamma`` (virtual work with Eq. 12), as in
    :func:`asc_sizing.engine.stiffness.actuator_total_stiffness`.

    Parameters
    ----------
    k_out : float or ndarray
        Actuator total stiffness, both bar ends fixed (Table 2) [N*m/rad]
    gamma : float or ndarray
        Roll moment to actuator torque ratio (Eqs. 12-13) [-]

    Returns
    -------
    float or ndarray
        Roll stiffness of the bar [N*m/rad]
    """
    return np.asarray(k_out, dtype=float) / np.asarray(gamma, dtype=float) ** 2


def coil_roll_stiffness(K_phi, k_out, gamma):
    """Roll stiffness of one axle's coil springs: ``K_phi - k_out/gamma**2`` (Eq. 2) [N*m/rad].

    Parameters
    ----------
    K_phi : float or ndarray
        Axle roll stiffness (Table 1) [N*m/rad]
    k_out : float or ndarray
        Actuator total stiffness [N*m/rad]
    gamma : float or ndarray
        Roll moment to actuator torque ratio [-]

    Returns
    -------
    float or ndarray
        Coil-spring roll stiffness of the axle [N*m/rad]
    """
    return np.asarray(K_phi, dtype=float) - bar_roll_stiffness(k_out, gamma)


@dataclass(frozen=True)
class RollPlane:
    """Roll-plane data of the vehicle, SI.

    The roll equation is Eq. (1) with the coil springs as the roll stiffness and the bars as the
    active moment, plus inertia and damping: ``I_x*phi'' = M(a_y, phi) - c_phi*phi' -
    sum(T_bar/gamma)`` with ``M`` :func:`asc_sizing.engine.roll.total_active_roll_moment`; it is
    linear, and ``M_per_a_y``, ``M_per_phi`` are its coefficients.

    With compliant tyres (``K_t`` given; an extension beyond the paper) each axle rolls on its
    tyres by ``phi_u`` and its coil springs, bar and damper act across the suspension
    (:mod:`asc_sizing.drive.discrete`); ``M_per_phi`` and ``c_phi`` then hold only the parts of
    an axle without tyre data (rigid tyres), and the damping is split between the axles.

    Attributes
    ----------
    I_x : roll inertia about the roll axis [kg*m^2];  c_phi : roll damping acting on the body directly [N*m*s/rad]
    K_c : coil roll stiffness of both axles [N*m/rad]
    M_per_a_y : Eq. (1)'s moment per unit lateral acceleration, ``W_s*h_s`` [kg*m]
    M_per_phi : Eq. (1)'s moment per unit roll angle, ``W_s*g*h_s - K_c`` (rigid axles' coils only) [N*m/rad]
    gamma : (front, rear) [-]
    K_c_axle : coil roll stiffness per axle [N*m/rad]
    K_t : tyre roll stiffness per axle (None: rigid tyres on both; an entry None: on that axle) [N*m/rad]
    c_axle : roll damping per axle [N*m*s/rad]
    Fh : roll-centre moment per unit lateral acceleration per axle, ``W_s*l_other*h/l`` [kg*m]
    """

    I_x: float
    c_phi: float
    K_c: float
    M_per_a_y: float
    M_per_phi: float
    gamma: tuple[float, float]
    K_c_axle: tuple[float, float] = (0.0, 0.0)
    K_t: tuple[float | None, float | None] | None = None
    c_axle: tuple[float, float] = (0.0, 0.0)
    Fh: tuple[float, float] = (0.0, 0.0)

    @property
    def n_state(self) -> int:
        """States of the coupled model: 8, or 10 with compliant tyres (the axle rolls)."""
        return 8 if self.K_t is None else 10

    @classmethod
    def from_config(cls, cfg, drive, lateral_acceleration_at: str = "roll_axis") -> RollPlane:
        """The roll plane of ``cfg`` with the ``drive`` section; ``lateral_acceleration_at`` is where
        the driving lateral acceleration acts (``"roll_axis"`` or ``"centre_of_gravity"``)."""
        from asc_sizing.engine.torques import AxleRoll

        v = cfg.vehicle
        K_c_axle = []
        for axle in ("front", "rear"):
            a = v.axle(axle)
            k = float(coil_roll_stiffness(a.roll_stiffness, cfg.actuator(axle).stiffness.total, a.transmission_ratio))
            if k < 0:
                raise ValueError(
                    f"{axle}: the actuator's roll stiffness k_out/gamma^2 exceeds the axle roll stiffness K_phi; "
                    "the coil springs would need a negative rate"
                )
            K_c_axle.append(k)
        K_c = K_c_axle[0] + K_c_axle[1]
        W_s, h_s = v.sprung_mass, v.roll_arm
        I_x = roll_axis_inertia(cfg, drive, lateral_acceleration_at)
        gamma = (v.front.transmission_ratio, v.rear.transmission_ratio)
        rolls = (AxleRoll.of(v, "front"), AxleRoll.of(v, "rear"))
        if all(r.K_t is None for r in rolls):
            return cls(
                I_x=I_x,
                c_phi=drive.roll_damping,
                K_c=K_c,
                M_per_a_y=total_active_roll_moment(1.0, 0.0, W_s, h_s, K_c, G0),
                M_per_phi=total_active_roll_moment(0.0, 1.0, W_s, h_s, K_c, G0),
                gamma=gamma,
                K_c_axle=tuple(K_c_axle),
            )
        share = damping_front_share(cfg, drive)
        c_axle = (share * drive.roll_damping, (1.0 - share) * drive.roll_damping)
        for axle, r, c in zip(("front", "rear"), rolls, c_axle):
            if r.K_t is not None and not c > 0:
                raise ValueError(
                    f"drive.roll_damping: the {axle} axle has compliant tyres but no roll damping; "
                    "a compliant tyre needs roll damping on its axle (the axle roll would have no dynamics)"
                )
        K_rigid = sum(k for k, r in zip(K_c_axle, rolls) if r.K_t is None)
        return cls(
            I_x=I_x,
            c_phi=sum(c for c, r in zip(c_axle, rolls) if r.K_t is None),
            K_c=K_c,
            M_per_a_y=total_active_roll_moment(1.0, 0.0, W_s, h_s, K_rigid, G0),
            M_per_phi=total_active_roll_moment(0.0, 1.0, W_s, h_s, K_rigid, G0),
            gamma=gamma,
            K_c_axle=tuple(K_c_axle),
            K_t=tuple(r.K_t for r in rolls),
            c_axle=c_axle,
            Fh=tuple(r.Fh for r in rolls),
        )


def damping_front_share(cfg, drive) -> float:
    """Front share of the roll damping with compliant tyres [-]: ``drive.roll_damping_front_share``,
    else the front share of the roll stiffness ``K_phi_f/(K_phi_f + K_phi_r)`` (ASSUMED)."""
    if drive.roll_damping_front_share is not None:
        return drive.roll_damping_front_share
    v = cfg.vehicle
    return v.front.roll_stiffness / (v.front.roll_stiffness + v.rear.roll_stiffness)


ROLL_GYRATION_PER_TRACK = 0.36
"""ASSUMED roll radius of gyration of the sprung mass about its own centre of gravity, as a share of
the mean track: CommonRoad's DOT-derived parameter sets give 0.336 (Ford Escort), 0.337 (BMW 320i)
and 0.387 (VW Vanagon); NHTSA's measured whole-vehicle roll inertias (wheels included, so larger)
give 0.41 on average for passenger cars (docs/drive.md)."""


def default_roll_inertia_cg(W_s, d_f, d_r, k=ROLL_GYRATION_PER_TRACK):
    """Roll inertia of the sprung mass about its own centre of gravity from a radius of gyration
    proportional to the track: ``I_cg = W_s*(k*(d_f + d_r)/2)**2`` [kg*m^2] (an assumption, not
    from the paper).

    Parameters
    ----------
    W_s : float
        Sprung mass [kg]
    d_f : float
        Front track [m]
    d_r : float
        Rear track [m]
    k : float
        Radius of gyration per mean track [-]

    Returns
    -------
    float
        I_cg [kg*m^2]
    """
    return W_s * (k * 0.5 * (d_f + d_r)) ** 2


def parallel_axis_inertia(I_cg, W_s, h_s):
    """Roll inertia about the roll axis from the one about the centre of gravity a height ``h_s``
    above it (parallel-axis theorem): ``I_x = I_cg + W_s*h_s**2`` [kg*m^2].

    Parameters
    ----------
    I_cg : float
        Roll inertia of the sprung mass about its centre of gravity [kg*m^2]
    W_s : float
        Sprung mass [kg]
    h_s : float
        Roll arm, roll axis to centre of gravity [m]

    Returns
    -------
    float
        I_x [kg*m^2]
    """
    return I_cg + W_s * h_s * h_s


def roll_inertia_cg(cfg, drive) -> tuple[float, bool]:
    """The sprung mass's roll inertia about its centre of gravity [kg*m^2] and whether it is the
    ASSUMED default (:func:`default_roll_inertia_cg`) rather than the spec's value."""
    if drive.roll_inertia_cg is not None:
        return drive.roll_inertia_cg, False
    v = cfg.vehicle
    return default_roll_inertia_cg(v.sprung_mass, v.front.track, v.rear.track), True


def roll_axis_inertia(cfg, drive, lateral_acceleration_at: str = "roll_axis") -> float:
    """The roll plane's inertia [kg*m^2]: about the roll axis (:func:`parallel_axis_inertia`) when the
    lateral acceleration that drives the model is the roll axis's (the built-in manoeuvres, the road
    mix, logs measured there); about the centre of gravity when it is the centre of gravity's own,
    which already contains ``h_s*phi''`` (docs/drive.md, "Roll inertia and its axis")."""
    I_cg, _ = roll_inertia_cg(cfg, drive)
    if lateral_acceleration_at == "centre_of_gravity":
        return I_cg
    return parallel_axis_inertia(I_cg, cfg.vehicle.sprung_mass, cfg.vehicle.roll_arm)


# ---------------------------------------------------------------------------- single track
def understeer_gradient(m, l_f, l_r, C_f, C_r):
    """Understeer gradient of the linear single-track model [rad/(m/s^2)].

    ``K_us = m/l*(l_r/C_f - l_f/C_r)`` with ``l = l_f + l_r``.

    Parameters
    ----------
    m : float
        Vehicle mass [kg]
    l_f : float
        Centre of gravity to front axle [m]
    l_r : float
        Centre of gravity to rear axle [m]
    C_f : float
        Front axle cornering stiffness [N/rad]
    C_r : float
        Rear axle cornering stiffness [N/rad]

    Returns
    -------
    float
        Understeer gradient K_us [rad/(m/s^2)]
    """
    return m / (l_f + l_r) * (l_r / C_f - l_f / C_r)


def spec_understeer_gradient(cfg, drive) -> float:
    """:func:`understeer_gradient` of a spec: mass and cornering stiffnesses from its ``drive``
    section, axle distances from its vehicle.

    Parameters
    ----------
    cfg : validated spec
        Source of ``vehicle.l_f`` and ``vehicle.l_r`` [m]
    drive : DriveSpec
        Source of ``vehicle_mass`` [kg] and the cornering stiffnesses [N/rad]

    Returns
    -------
    float
        Understeer gradient K_us [rad/(m/s^2)]
    """
    v = cfg.vehicle
    return understeer_gradient(
        drive.vehicle_mass, v.l_f, v.l_r, drive.cornering_stiffness_front, drive.cornering_stiffness_rear
    )


def steer_for_curvature(v, kappa, l, K_us):
    """Steady-state road-wheel angle of the single-track model: ``delta = (l + K_us*v**2)*kappa`` [rad].

    Parameters
    ----------
    v : float or ndarray
        Speed [m/s]
    kappa : float or ndarray
        Path curvature [1/m]
    l : float
        Wheelbase [m]
    K_us : float
        Understeer gradient [rad/(m/s^2)]

    Returns
    -------
    float or ndarray
        Road-wheel angle delta [rad]
    """
    return (l + K_us * np.asarray(v, dtype=float) ** 2) * kappa


def steady_lateral_acceleration(v, delta, l, K_us):
    """Steady-state lateral acceleration from the road-wheel angle: ``v**2*delta/(l + K_us*v**2)`` [m/s^2].

    Parameters
    ----------
    v : float or ndarray
        Speed [m/s]
    delta : float or ndarray
        Road-wheel angle [rad]
    l : float
        Wheelbase [m]
    K_us : float
        Understeer gradient [rad/(m/s^2)]

    Returns
    -------
    float or ndarray
        Lateral acceleration a_y [m/s^2]
    """
    v2 = np.asarray(v, dtype=float) ** 2
    return v2 * delta / (l + K_us * v2)


def single_track_matrices(v, m, I_z, l_f, l_r, C_f, C_r):
    """Linear single-track model at speed ``v``: ``x' = A x + B delta``, ``x = (v_y, r)``.

    ``m*(v_y' + v*r) = F_f + F_r``, ``I_z*r' = l_f*F_f - l_r*F_r``, ``F_f = C_f*(delta - (v_y +
    l_f*r)/v)``, ``F_r = -C_r*(v_y - l_r*r)/v``; lateral acceleration ``a_y = (F_f + F_r)/m =
    C x + D delta``.

    Parameters
    ----------
    v : float
        Speed [m/s]
    m : float
        Vehicle mass [kg]
    I_z : float
        Yaw inertia [kg*m^2]
    l_f : float
        Centre of gravity to front axle [m]
    l_r : float
        Centre of gravity to rear axle [m]
    C_f : float
        Front axle cornering stiffness [N/rad]
    C_r : float
        Rear axle cornering stiffness [N/rad]

    Returns
    -------
    A : ndarray (2, 2)
        State matrix of ``(v_y [m/s], r [rad/s])`` [1/s, m/s, ...]
    B : ndarray (2,)
        Input vector of the road-wheel angle [m/s^2/rad, 1/s^2]
    C : ndarray (2,)
        Lateral acceleration from the state [1/s, m/s]
    D : float
        Lateral acceleration per road-wheel angle [m/s^2/rad]
    """
    A = np.array(
        [
            [-(C_f + C_r) / (m * v), (C_r * l_r - C_f * l_f) / (m * v) - v],
            [(C_r * l_r - C_f * l_f) / (I_z * v), -(C_f * l_f**2 + C_r * l_r**2) / (I_z * v)],
        ]
    )
    B = np.array([C_f / m, C_f * l_f / I_z])
    C = np.array([-(C_f + C_r) / (m * v), (C_r * l_r - C_f * l_f) / (m * v)])
    D = C_f / m
    return A, B, C, D
