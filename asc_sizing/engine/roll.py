"""Roll moments, load transfers and actuator torques: Eqs. (1)-(15) and Fig. 4 of the paper.

Every function takes floats or numpy arrays (broadcasting), so a sweep over lateral
acceleration or beta costs no extra code. Symbols follow the paper: ``mu`` is the lateral
acceleration [m/s^2], ``phi`` the roll angle [rad], ``W_s`` the sprung mass [kg].

The paper writes the gravity term of Eqs. (1) and (4) as ``W_s*h_s*phi`` with W_s given as a
mass (Table 1); it is a moment only with standard gravity, so these functions take ``g``
explicitly (default 9.80665 m/s^2). With it, Eq. (12) gives the 390 N*m of Fig. 7.

References
----------
Design and Development of Electric Active Stabilizer Suspension System, Sec. 2.1.
"""

from __future__ import annotations

import numpy as np

from asc_sizing.constants import G0


def passive_roll_gradient(W_s, h_s, K_phi_f, K_phi_r, g=G0):
    """Roll gradient with no active moment: Eq. (1) with M_af = M_ar = 0 solved for phi/mu.

    ``phi / mu = W_s*h_s / (K_phi_f + K_phi_r - W_s*g*h_s)``: the gradient of a vehicle whose
    actuators hold their angle (they then act as plain stabilizer bars), which Sec. 2.1.2 b uses
    beyond the control range. Eq. (1) is linear in ``mu`` and ``phi``; the gradient is the ratio
    of its two coefficients (:func:`total_active_roll_moment` per unit ``mu`` and per unit ``phi``).

    Parameters
    ----------
    W_s : float or ndarray
        Sprung mass [kg]
    h_s : float or ndarray
        Roll arm, roll axis to centre of gravity [m]
    K_phi_f : float or ndarray
        Front roll stiffness [N*m/rad]
    K_phi_r : float or ndarray
        Rear roll stiffness [N*m/rad]
    g : float or ndarray
        Gravitational acceleration [m/s^2]

    Returns
    -------
    float or ndarray
        Roll gradient [rad/(m/s^2)]
    """
    K_phi = K_phi_f + K_phi_r
    per_mu = total_active_roll_moment(1.0, 0.0, W_s, h_s, K_phi, g)
    per_phi = total_active_roll_moment(0.0, 1.0, W_s, h_s, K_phi, g)
    return -per_mu / per_phi


def target_roll_angle(mu, phi_t, mu_t, mu_b, mu_c, s_p, blend="hold"):
    """Target roll angle against lateral acceleration (Fig. 4, Sec. 2.1.2).

    Three pieces:

    * ``mu <= mu_b``: the straight line through the origin and the target point
      (``phi_t`` at ``mu_t``), slope ``s_t = phi_t/mu_t``;
    * ``mu_b < mu <= mu_c`` (the blend up to the end of the control range):
      ``blend="hold"`` -- the roll gradient is the passive one ``s_p`` from ``mu_b`` on, which
      holds the active roll moment of Eq. (4) at its ``mu_b`` value: the active torque peaks at
      ``mu_b`` and rises no further (the paper's "peaks at 5 m/s^2");
      ``blend="smooth"`` -- the gradient turns from ``s_t`` into ``s_p`` along a smoothstep,
      ``s(x) = s_t + (s_p - s_t)*(3x^2 - 2x^3)`` with ``x = (mu - mu_b)/(mu_c - mu_b)``, giving a
      roll curve with continuous slope and curvature; the active moment then still rises inside
      the blend and peaks at ``mu_c``;
    * ``mu > mu_c``: the passive gradient ``s_p`` (the normal-stabilizer roll change).

    A blend in which the roll gradient is continuous at ``mu_b`` *and* the active torque does
    not rise beyond ``mu_b`` does not exist while ``s_t < s_p``: by Eq. (4) the active moment
    grows with ``mu`` exactly when the roll gradient is below ``s_p``.

    Parameters
    ----------
    mu : float or ndarray
        Lateral acceleration [m/s^2]
    phi_t : float or ndarray
        Target roll angle [rad] at ``mu_t``
    mu_t : float or ndarray
        Lateral acceleration of the target point [m/s^2]
    mu_b : float or ndarray
        Blend start [m/s^2]
    mu_c : float or ndarray
        End of the control range [m/s^2]
    s_p : float or ndarray
        Passive roll gradient [rad/(m/s^2)], from :func:`passive_roll_gradient`
    blend : ``"hold"`` or ``"smooth"``

    Returns
    -------
    phi : float or ndarray
        Roll angle [rad], same shape as ``mu`` (odd in ``mu``: left turns mirror right turns)
    """
    mu = np.asarray(mu, dtype=float)
    a = np.abs(mu)
    s_t = phi_t / mu_t
    phi_b = s_t * mu_b
    span = mu_c - mu_b
    if blend == "hold" or span <= 0.0:
        phi = np.where(a <= mu_b, s_t * a, phi_b + s_p * (a - mu_b))
    elif blend == "smooth":
        x = np.clip((a - mu_b) / span, 0.0, 1.0)
        in_blend = phi_b + s_t * span * x + (s_p - s_t) * span * (x**3 - 0.5 * x**4)
        phi_c = phi_b + s_t * span + 0.5 * (s_p - s_t) * span
        phi = np.where(a <= mu_b, s_t * a, np.where(a <= mu_c, in_blend, phi_c + s_p * (a - mu_c)))
    else:
        raise ValueError(f"unknown blend {blend!r}")
    return np.sign(mu) * phi


def total_active_roll_moment(mu, phi, W_s, h_s, K_phi, g=G0):
    """Active roll moment the actuators must supply: Eq. (1) solved for M_af + M_ar.

    ``M_af + M_ar = mu*W_s*h_s - phi*(K_phi - W_s*g*h_s)`` with ``K_phi = K_phi_f + K_phi_r`` the
    roll stiffness about the roll axis. This is the one function of Eq. (1): Eq. (4) splits it
    (:func:`front_active_roll_moment`), :func:`passive_roll_gradient` solves it with no active
    moment, and the vehicle in the loop (:mod:`asc_sizing.drive.vehicle`) takes its coefficients,
    with the coil springs as ``K_phi`` and the bars as the active moment, for the roll dynamics.

    Parameters
    ----------
    mu : float or ndarray
        Lateral acceleration [m/s^2]
    phi : float or ndarray
        Roll angle [rad]
    W_s : float or ndarray
        Sprung mass [kg]
    h_s : float or ndarray
        Roll arm [m]
    K_phi : float or ndarray
        Roll stiffness about the roll axis, ``K_phi_f + K_phi_r`` [N*m/rad]
    g : float or ndarray
        Gravitational acceleration [m/s^2]

    Returns
    -------
    float or ndarray
        Total active roll moment [N*m]
    """
    return mu * W_s * h_s - phi * (K_phi - W_s * g * h_s)


def axle_roll_stiffness(k_c_phi, k_t_phi):
    """Axle roll stiffness as the sum of its parts: Eq. (2), ``K_phi = 2*k_c_phi + 2*k_t_phi``.

    Parameters
    ----------
    k_c_phi : float or ndarray
        Single-wheel coil-spring roll rate [N*m/rad]
    k_t_phi : float or ndarray
        Single-wheel actuator torsion-spring roll rate [N*m/rad]

    Returns
    -------
    float or ndarray
        Axle roll stiffness [N*m/rad]
    """
    return 2.0 * k_c_phi + 2.0 * k_t_phi


def rear_active_roll_moment(M_af, alpha):
    """Rear active roll moment from the front one: Eq. (3), ``M_ar = (1 - alpha)/alpha * M_af``.

    Parameters
    ----------
    M_af : float or ndarray
        Front active roll moment [N*m]
    alpha : float or ndarray
        Roll-stiffness ratio [-]

    Returns
    -------
    M_ar : float or ndarray
        Rear active roll moment [N*m]
    """
    return (1.0 - alpha) / alpha * M_af


def front_active_roll_moment(mu, phi, W_s, h_s, K_phi_f, K_phi_r, alpha, g=G0):
    """Front active roll moment: Eq. (4), from Eqs. (1)-(3): the share ``alpha`` of Eq. (1)'s total.

    ``M_af = alpha*[mu*W_s*h_s - phi*(K_phi_f + K_phi_r - W_s*g*h_s)]``

    Parameters
    ----------
    mu : float or ndarray
        Lateral acceleration [m/s^2]
    phi : float or ndarray
        Roll angle [rad]
    W_s : float or ndarray
        Sprung mass [kg]
    h_s : float or ndarray
        Roll arm [m]
    K_phi_f : float or ndarray
        Front roll stiffness [N*m/rad]
    K_phi_r : float or ndarray
        Rear roll stiffness [N*m/rad]
    alpha : float or ndarray
        Roll-stiffness ratio [-]
    g : float or ndarray
        Gravitational acceleration [m/s^2]

    Returns
    -------
    M_af : float or ndarray
        Front active roll moment [N*m]
    """
    return alpha * total_active_roll_moment(mu, phi, W_s, h_s, K_phi_f + K_phi_r, g)


def load_transfer(mu, phi, K_phi, M_a, d, h, l_other, l, W_s):
    """Vertical load transfer of one axle: Eqs. (5)-(7).

    Moment balance about the unsprung roll centre (Eq. 5) solved for the load change (Eq. 6
    front, Eq. 7 rear): ``dW = (K_phi*phi + M_a)/d + mu*W_s*l_other*h/(d*l)``, where
    ``l_other`` is the distance to the *other* axle (``l_r`` for the front, ``l_f`` for the
    rear), so that ``W_s*l_other/l`` is this axle's share of the sprung mass.

    Parameters
    ----------
    mu : float or ndarray
        Lateral acceleration [m/s^2]
    phi : float or ndarray
        Roll angle [rad]
    K_phi : float or ndarray
        This axle's roll stiffness [N*m/rad]
    M_a : float or ndarray
        Its active roll moment [N*m]
    d : float or ndarray
        Track [m]
    h : float or ndarray
        Roll-centre height [m]
    l_other : float or ndarray
        Distance from the centre of gravity to the other axle [m]
    l : float or ndarray
        Wheelbase [m]
    W_s : float or ndarray
        Sprung mass [kg]

    Returns
    -------
    dW : float or ndarray
        Vertical load change at each wheel [N]
    """
    return (K_phi * phi + M_a) / d + mu * W_s * l_other * h / (d * l)


def redistribute_load_transfer(dW_f, dW_r, beta):
    """Desired load transfer split: Eqs. (8) and (9).

    ``dW'_f = beta*(dW_f + dW_r)``, ``dW'_r = (1 - beta)*(dW_f + dW_r)``

    Parameters
    ----------
    dW_f : float or ndarray
        Front load transfer [N]
    dW_r : float or ndarray
        Rear load transfer [N]
    beta : float or ndarray
        Front share [-]

    Returns
    -------
    float or ndarray
        (dW'_f, dW'_r) : redistributed load transfer [N]
    """
    total = dW_f + dW_r
    return beta * total, (1.0 - beta) * total


def redistributed_active_roll_moment(mu, phi, dW_prime, K_phi, d, h, l_other, l, W_s):
    """Active roll moment that produces a desired load transfer: Eqs. (10) and (11).

    ``M' = dW'*d - mu*W_s*l_other/l*h - K_phi*phi`` (Eq. 5 solved for the active moment).

    Parameters
    ----------
    mu : float or ndarray
        Lateral acceleration [m/s^2]
    phi : float or ndarray
        Roll angle [rad]
    dW_prime : float or ndarray
        Desired load transfer of this axle [N]
    K_phi : float or ndarray
        Roll stiffness [N*m/rad]
    d : float or ndarray
        Track [m]
    h : float or ndarray
        Roll-centre height [m]
    l_other : float or ndarray
        Distance from the centre of gravity to the other axle [m]
    l : float or ndarray
        Wheelbase [m]
    W_s : float or ndarray
        Sprung mass [kg]

    Returns
    -------
    M' : float or ndarray
        Active roll moment of this axle [N*m]
    """
    return dW_prime * d - mu * W_s * l_other / l * h - K_phi * phi


def actuator_active_torque(gamma, M_prime):
    """Active torque at the actuator: Eqs. (12) and (13), ``m_a = gamma*M'``.

    Parameters
    ----------
    gamma : float or ndarray
        Roll moment to actuator torque ratio [-]
    M_prime : float or ndarray
        Active roll moment [N*m]

    Returns
    -------
    m_a : float or ndarray
        Active actuator torque [N*m]
    """
    return gamma * M_prime


def actuator_total_roll_moment(gamma, k_c_phi, k_t_phi, phi, M_prime):
    """Total roll moment at the actuator position, coils included: Eq. (14).

    ``m_phi = gamma*(2*k_c_phi*phi + 2*k_t_phi*phi + M')``

    Parameters
    ----------
    gamma : float or ndarray
        Roll moment to actuator torque ratio [-]
    k_c_phi : float or ndarray
        Single-wheel coil-spring roll rate [N*m/rad]
    k_t_phi : float or ndarray
        Single-wheel torsion-spring roll rate [N*m/rad]
    phi : float or ndarray
        Roll angle [rad]
    M_prime : float or ndarray
        Active roll moment [N*m]

    Returns
    -------
    m_phi : float or ndarray
        Total roll moment at the actuator [N*m]
    """
    return gamma * (2.0 * k_c_phi * phi + 2.0 * k_t_phi * phi + M_prime)


def actuator_torque(gamma, k_t_phi, phi, M_prime):
    """Actuator torque, passive torsion spring plus active part: Eq. (15).

    ``T_a = gamma*(2*k_t_phi*phi + M')``

    Parameters
    ----------
    gamma : float or ndarray
        Roll moment to actuator torque ratio [-]
    k_t_phi : float or ndarray
        Single-wheel torsion-spring roll rate [N*m/rad]
    phi : float or ndarray
        Roll angle [rad]
    M_prime : float or ndarray
        Active roll moment [N*m]

    Returns
    -------
    T_a : float or ndarray
        Actuator torque [N*m]
    """
    return gamma * (2.0 * k_t_phi * phi + M_prime)


# ---------------------------------------------------------------- compliant tyres (an extension)
# The paper's Eqs. (1)-(15) take the axles as rigid: the roll angle phi is the body's roll
# against the road *and* the deflection of the suspension. With compliant tyres each axle rolls
# by phi_u on its tyres, and the suspension deflects by phi - phi_u only. The functions below
# are the paper's equations with that one change; docs/paper-reproduction.md ("Tyre
# compliance") derives them. Each massless axle balances about its contact line:
#
#     K_t*phi_u = S + F*h,    S = K_phi*(phi - phi_u) + M_a  (the suspension moment on the body)
#
# so that phi_u = (K_phi*phi + M_a + F*h)/(K_t + K_phi), S = K_e*phi + rho*M_a - (1 - rho)*F*h
# and dW*d = K_t*phi_u = rho*(K_phi*phi + M_a + F*h), with rho = K_t/(K_t + K_phi) and
# K_e = rho*K_phi. With rho = 1 they are Eqs. (1), (4), (6), (7), (10), (11), (14), (15). Left
# out (second order): the moment of the sprung weight about the contact line through the
# laterally displaced roll centre, W_si*g*h_i*phi_u, about 0.3 % of K_t for the reference vehicle.


def tyre_roll_stiffness(k_z, d):
    """Roll stiffness of an axle's two tyres: ``K_t = k_z*d**2/2`` (extension beyond the paper).

    Two vertical springs ``k_z`` a track ``d`` apart resist a roll ``phi_u`` of the axle with the
    moment ``2*k_z*(d/2)**2*phi_u``.

    Parameters
    ----------
    k_z : float or ndarray
        Vertical stiffness of one tyre [N/m]
    d : float or ndarray
        Track [m]

    Returns
    -------
    float or ndarray
        Tyre roll stiffness K_t of the axle [N*m/rad]
    """
    return 0.5 * k_z * d * d


def series_share(K_t, K_phi):
    """Share of an axle's roll moment that deflects the suspension: ``rho = K_t/(K_t + K_phi)``
    (extension beyond the paper; 1 for rigid tyres).

    Parameters
    ----------
    K_t : float or ndarray
        Tyre roll stiffness of the axle [N*m/rad]
    K_phi : float or ndarray
        Suspension roll stiffness of the axle (Table 1) [N*m/rad]

    Returns
    -------
    float or ndarray
        rho [-]
    """
    return K_t / (K_t + K_phi)


def series_roll_stiffness(K_phi, K_t):
    """Roll stiffness of suspension and tyres in series: ``K_e = K_phi*K_t/(K_phi + K_t)``
    ``= rho*K_phi`` (extension beyond the paper).

    Parameters
    ----------
    K_phi : float or ndarray
        Suspension roll stiffness of the axle [N*m/rad]
    K_t : float or ndarray
        Tyre roll stiffness of the axle [N*m/rad]

    Returns
    -------
    float or ndarray
        Series roll stiffness K_e [N*m/rad]
    """
    return K_phi * K_t / (K_phi + K_t)


def roll_centre_moment(mu, W_s, l_other, l, h):
    """Moment of an axle's share of the lateral force at its roll centre about the ground:
    ``F*h = mu*W_s*l_other/l*h``, the last term of Eq. (5).

    Parameters
    ----------
    mu : float or ndarray
        Lateral acceleration [m/s^2]
    W_s : float or ndarray
        Sprung mass [kg]
    l_other : float or ndarray
        Distance from the centre of gravity to the other axle [m]
    l : float or ndarray
        Wheelbase [m]
    h : float or ndarray
        Roll-centre height [m]

    Returns
    -------
    float or ndarray
        F*h [N*m]
    """
    return mu * W_s * l_other / l * h


def passive_roll_gradient_tyres(W_s, h_s, K_phi_f, K_phi_r, rho_f, rho_r, Fh_f, Fh_r, g=G0):
    """Roll gradient of the body against the road with no active moment, compliant tyres:
    Eq. (1') with ``M_af = M_ar = 0`` (extension beyond the paper).

    ``phi/mu = [W_s*h_s + (1 - rho_f)*Fh_f + (1 - rho_r)*Fh_r] / (rho_f*K_phi_f + rho_r*K_phi_r
    - W_s*g*h_s)``: the series stiffnesses replace ``K_phi``, and the roll-centre forces, which
    load the tyres, roll the axles and with them the body. ``rho = 1`` gives
    :func:`passive_roll_gradient`.

    Parameters
    ----------
    W_s : float or ndarray
        Sprung mass [kg]
    h_s : float or ndarray
        Roll arm [m]
    K_phi_f : float or ndarray
        Front suspension roll stiffness [N*m/rad]
    K_phi_r : float or ndarray
        Rear suspension roll stiffness [N*m/rad]
    rho_f : float or ndarray
        Front series share, :func:`series_share` [-]
    rho_r : float or ndarray
        Rear series share [-]
    Fh_f : float or ndarray
        Front roll-centre moment per unit lateral acceleration, ``W_s*l_r/l*h_f`` [kg*m]
    Fh_r : float or ndarray
        Rear roll-centre moment per unit lateral acceleration, ``W_s*l_f/l*h_r`` [kg*m]
    g : float or ndarray
        Gravitational acceleration [m/s^2]

    Returns
    -------
    float or ndarray
        Roll gradient [rad/(m/s^2)]
    """
    per_mu = W_s * h_s + (1.0 - rho_f) * Fh_f + (1.0 - rho_r) * Fh_r
    return per_mu / (rho_f * K_phi_f + rho_r * K_phi_r - W_s * g * h_s)


def front_active_roll_moment_tyres(mu, phi, W_s, h_s, K_phi_f, K_phi_r, rho_f, rho_r, Fh_f, Fh_r, alpha, g=G0):
    """Front active roll moment with compliant tyres: Eq. (4') (extension beyond the paper).

    From Eq. (1'), ``sum_i [rho_i*K_phi_i*phi + rho_i*M_ai - (1 - rho_i)*F_i*h_i] = mu*W_s*h_s +
    W_s*g*h_s*phi``, and Eq. (3), ``M_ar = (1 - alpha)/alpha*M_af``:

    ``M_af = alpha*[mu*W_s*h_s + mu*sum_i (1 - rho_i)*Fh_i - phi*(rho_f*K_phi_f + rho_r*K_phi_r -
    W_s*g*h_s)] / (alpha*rho_f + (1 - alpha)*rho_r)``. ``rho = 1`` gives Eq. (4).

    Parameters
    ----------
    mu : float or ndarray
        Lateral acceleration [m/s^2]
    phi : float or ndarray
        Roll angle of the body against the road [rad]
    W_s : float or ndarray
        Sprung mass [kg]
    h_s : float or ndarray
        Roll arm [m]
    K_phi_f : float or ndarray
        Front suspension roll stiffness [N*m/rad]
    K_phi_r : float or ndarray
        Rear suspension roll stiffness [N*m/rad]
    rho_f : float or ndarray
        Front series share [-]
    rho_r : float or ndarray
        Rear series share [-]
    Fh_f : float or ndarray
        Front roll-centre moment per unit lateral acceleration [kg*m]
    Fh_r : float or ndarray
        Rear roll-centre moment per unit lateral acceleration [kg*m]
    alpha : float or ndarray
        Roll-stiffness ratio of Eq. (3) [-]
    g : float or ndarray
        Gravitational acceleration [m/s^2]

    Returns
    -------
    M_af : float or ndarray
        Front active roll moment [N*m]
    """
    load = mu * (W_s * h_s + (1.0 - rho_f) * Fh_f + (1.0 - rho_r) * Fh_r)
    stiff = phi * (rho_f * K_phi_f + rho_r * K_phi_r - W_s * g * h_s)
    return alpha * (load - stiff) / (alpha * rho_f + (1.0 - alpha) * rho_r)


def load_transfer_tyres(mu, phi, K_phi, M_a, d, h, l_other, l, W_s, rho):
    """Vertical load transfer of one axle with compliant tyres: Eqs. (6') and (7') (extension
    beyond the paper).

    The axle balances about its contact line, ``dW*d = K_t*phi_u = rho*(K_phi*phi + M_a + F*h)``:
    ``dW = rho*[(K_phi*phi + M_a)/d + mu*W_s*l_other*h/(d*l)]``. ``rho = 1`` gives Eqs. (6)-(7).

    Parameters
    ----------
    mu : float or ndarray
        Lateral acceleration [m/s^2]
    phi : float or ndarray
        Roll angle of the body against the road [rad]
    K_phi : float or ndarray
        This axle's suspension roll stiffness [N*m/rad]
    M_a : float or ndarray
        Its active roll moment [N*m]
    d : float or ndarray
        Track [m]
    h : float or ndarray
        Roll-centre height [m]
    l_other : float or ndarray
        Distance from the centre of gravity to the other axle [m]
    l : float or ndarray
        Wheelbase [m]
    W_s : float or ndarray
        Sprung mass [kg]
    rho : float or ndarray
        Series share of the axle [-]

    Returns
    -------
    dW : float or ndarray
        Vertical load change at each wheel [N]
    """
    return rho * ((K_phi * phi + M_a) / d + mu * W_s * l_other * h / (d * l))


def redistributed_active_roll_moment_tyres(mu, phi, dW_prime, K_phi, d, h, l_other, l, W_s, rho):
    """Active roll moment that produces a desired load transfer with compliant tyres: Eqs. (10')
    and (11') (extension beyond the paper).

    Eq. (6'/7') solved for the active moment: ``M' = dW'*d/rho - mu*W_s*l_other/l*h - K_phi*phi``.
    ``rho = 1`` gives Eqs. (10)-(11).

    Parameters
    ----------
    mu : float or ndarray
        Lateral acceleration [m/s^2]
    phi : float or ndarray
        Roll angle of the body against the road [rad]
    dW_prime : float or ndarray
        Desired load transfer of this axle [N]
    K_phi : float or ndarray
        Suspension roll stiffness [N*m/rad]
    d : float or ndarray
        Track [m]
    h : float or ndarray
        Roll-centre height [m]
    l_other : float or ndarray
        Distance from the centre of gravity to the other axle [m]
    l : float or ndarray
        Wheelbase [m]
    W_s : float or ndarray
        Sprung mass [kg]
    rho : float or ndarray
        Series share of the axle [-]

    Returns
    -------
    M' : float or ndarray
        Active roll moment of this axle [N*m]
    """
    return dW_prime * d / rho - mu * W_s * l_other / l * h - K_phi * phi


def axle_roll_angle(K_phi, phi, M_a, Fh, K_t):
    """Roll angle of an axle on its tyres: ``phi_u = (K_phi*phi + M_a + F*h)/(K_t + K_phi)``
    (extension beyond the paper; the suspension deflects by ``phi - phi_u``).

    The massless axle balances about its contact line, ``K_t*phi_u = K_phi*(phi - phi_u) + M_a +
    F*h``; with the redistributed moment M' it equals ``dW'*d/K_t`` (Eqs. 10'-11').

    Parameters
    ----------
    K_phi : float or ndarray
        Suspension roll stiffness of the axle [N*m/rad]
    phi : float or ndarray
        Roll angle of the body against the road [rad]
    M_a : float or ndarray
        Active roll moment of the axle [N*m]
    Fh : float or ndarray
        Roll-centre moment ``F*h`` [N*m], :func:`roll_centre_moment`
    K_t : float or ndarray
        Tyre roll stiffness of the axle [N*m/rad]

    Returns
    -------
    phi_u : float or ndarray
        Axle roll angle [rad]
    """
    return (K_phi * phi + M_a + Fh) / (K_t + K_phi)
