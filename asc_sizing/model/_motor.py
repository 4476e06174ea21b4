"""Three-phase brushless DC motor and its averaged drive (Sec. 2.2.3, Eqs. 20-27).

The paper writes the motor as three circuits, one per line pair (uv, vw, wu), with voltages and
currents synchronous with the rotor angle ``theta``:

    V_k = R_c*I_k + L_c*dI_k/dt + E_k,   E_k = K_e*omega*c_k           (Eqs. 20-25)
    tau_m = K_t*(I_uv*c_0 + I_vw*c_1 + I_wu*c_2)                          (Eq. 27)
    J*domega/dt + D*omega = tau_m + tau_o                                 (Eq. 26)

with ``c_k = cos(p*theta - k*2*pi/3)`` and ``s_k = sin(p*theta - k*2*pi/3)``.

Averaged drive
--------------
The inverter is averaged (no PWM ripple). It commutates from the rotor angle: it applies
``V_k = u*c_k - u_d*s_k`` and keeps the currents in phase with the back-EMF,
``I_k = (2/3)*i*c_k`` (field orientation; ``u_d = p*omega*L*i`` cancels the voltage of the
inductance rotating with the field, so no current flows in quadrature). Substituting this into
Eqs. (20)-(27) with ``sum_k c_k**2 = 3/2`` gives, exactly, one DC-equivalent circuit

    u = R*i + L*di/dt + K_e*omega,   tau_m = K_t*i,

with ``R = R_c*2/3`` and ``L = L_c*2/3``. ``R``, ``L`` (the spec's terminal values), ``K_t``
and ``K_e`` therefore keep the meaning they have on a data sheet and in the sizing equations:
the motor current ``i`` is the current the drive limits (40 A in Table 2), the torque is
``K_t*i`` and the stall current is ``V/R``. The three phase circuits carry currents of amplitude
``2/3*i`` and draw the same copper loss ``R*i**2``; the supply delivers ``u*i`` through a
lossless inverter (supply current ``u*i/V``). The d-axis voltage is at most
``p*omega*L*i``; with the reference data that is below 0.6 V against 17 V, and the voltage
limit leaves it out (``u <= V``).

The functions below are the paper's equations in phase coordinates, the commutation, and the
reduced rotor-frame model the integrator uses. Cogging torque (Table 3: 0.1 N*m) averages to
zero over a slot pitch and is not modelled.
"""

from __future__ import annotations

import numpy as np

TWO_PI_3 = 2.0 * np.pi / 3.0


def _phase_angles(theta, p):
    """``p*theta - k*2*pi/3`` for k = 0, 1, 2 (line pairs uv, vw, wu), stacked on a new first axis."""
    e = np.asarray(p * np.asarray(theta, dtype=float))
    return np.stack([e, e - TWO_PI_3, e + TWO_PI_3])


def back_emf(K_e, omega, theta, p):
    """Back-EMF of the three line-pair circuits: Eqs. (23)-(25).

    Parameters
    ----------
    K_e : array_like
        Back-EMF constant [V*s/rad].
    omega : array_like
        Rotor speed [rad/s].
    theta : array_like
        Rotor (mechanical) angle [rad].
    p : array_like
        Number of pole pairs [-].

    Returns
    -------
    E : ndarray, shape (3, ...)
        ``E_1, E_2, E_3`` = ``K_e*omega*cos(p*theta)``, ``K_e*omega*cos(p*theta - 2*pi/3)``,
        ``K_e*omega*cos(p*theta + 2*pi/3)`` [V].
    """
    return K_e * np.asarray(omega, dtype=float) * np.cos(_phase_angles(theta, p))


def phase_voltage(R_c, L_c, I, dI_dt, E):
    """Voltage across one line-pair circuit: Eqs. (20)-(22), ``V = R*I + L*dI/dt + E``.

    Parameters
    ----------
    R_c : array_like
        Circuit resistance [ohm].
    L_c : array_like
        Circuit self-inductance [H].
    I : array_like
        Circuit current [A].
    dI_dt : array_like
        Rate of change of the current [A/s].
    E : array_like
        Back-EMF of the circuit [V].

    Returns
    -------
    V : ndarray
        Circuit voltage [V].
    """
    return R_c * np.asarray(I, dtype=float) + L_c * np.asarray(dI_dt, dtype=float) + E


def motor_torque(K_t, I_uv, I_vw, I_wu, theta, p):
    """Motor torque from the three circuit currents: Eq. (27).

    Parameters
    ----------
    K_t : array_like
        Torque constant [N*m/A].
    I_uv : array_like
    I_vw : array_like
    I_wu : array_like
        Currents of the three line-pair circuits [A].
    theta : array_like
        Rotor angle [rad].
    p : array_like
        Number of pole pairs [-].

    Returns
    -------
    tau_m : ndarray
        Motor torque [N*m].
    """
    c = np.cos(_phase_angles(theta, p))
    return K_t * (I_uv * c[0] + I_vw * c[1] + I_wu * c[2])


def rotor_acceleration(tau_m, tau_o, omega, J, D):
    """Rotor dynamics: Eq. (26), ``tau_m + tau_o = J*domega/dt + D*omega``.

    Parameters
    ----------
    tau_m : array_like
        Motor torque [N*m].
    tau_o : array_like
        Load torque on the rotor [N*m] (minus the wave-generator torque of the gear).
    omega : array_like
        Rotor speed [rad/s].
    J : array_like
        Rotor moment of inertia [kg*m^2].
    D : array_like
        Viscous friction coefficient [N*m*s/rad].

    Returns
    -------
    domega_dt : ndarray
        Angular acceleration [rad/s^2].
    """
    return (tau_m + tau_o - D * np.asarray(omega, dtype=float)) / J


def circuit_constants(R, L):
    """Resistance and inductance of each line-pair circuit for DC-equivalent ``R``, ``L``.

    Under the commutation of :func:`commutated_currents`, three circuits of ``R_c = 3/2*R`` and
    ``L_c = 3/2*L`` behave as one DC circuit of ``R`` and ``L`` (module docstring).

    Parameters
    ----------
    R : array_like
        DC-equivalent (terminal) resistance [ohm].
    L : array_like
        DC-equivalent inductance [H].

    Returns
    -------
    R_c : ndarray
        Circuit resistance [ohm].
    L_c : ndarray
        Circuit inductance [H].
    """
    return 1.5 * np.asarray(R, dtype=float), 1.5 * np.asarray(L, dtype=float)


def commutated_currents(i, theta, p):
    """Circuit currents of the field-oriented drive, in phase with the back-EMF.

    Parameters
    ----------
    i : array_like
        Motor current (DC-equivalent, the current the drive limits) [A].
    theta : array_like
        Rotor angle [rad].
    p : array_like
        Number of pole pairs [-].

    Returns
    -------
    I : ndarray, shape (3, ...)
        ``I_uv, I_vw, I_wu = 2/3 * i * c_k`` [A]; Eq. (27) gives ``K_t*i`` from them.
    """
    return (2.0 / 3.0) * np.asarray(i, dtype=float) * np.cos(_phase_angles(theta, p))


def commutated_voltages(u, u_d, theta, p):
    """Circuit voltages the averaged inverter applies: ``V_k = u*c_k - u_d*s_k``.

    Parameters
    ----------
    u : array_like
        Voltage in phase with the back-EMF (DC-equivalent drive voltage) [V].
    u_d : array_like
        Quadrature voltage that keeps the current in phase, ``p*omega*L*i`` [V].
    theta : array_like
        Rotor angle [rad].
    p : array_like
        Number of pole pairs [-].

    Returns
    -------
    V : ndarray, shape (3, ...)
        ``V_uv, V_vw, V_wu`` [V].
    """
    ang = _phase_angles(theta, p)
    return np.asarray(u, dtype=float) * np.cos(ang) - np.asarray(u_d, dtype=float) * np.sin(ang)


def rotor_frame_currents(I_uv, I_vw, I_wu, theta, p):
    """Motor current and quadrature current from the three circuit currents.

    The inverse of :func:`commutated_currents` extended to a quadrature part:
    ``i = sum_k I_k*c_k`` and ``i_d = -sum_k I_k*s_k``.

    Parameters
    ----------
    I_uv : array_like
    I_vw : array_like
    I_wu : array_like
        Circuit currents [A].
    theta : array_like
        Rotor angle [rad].
    p : array_like
        Number of pole pairs [-].

    Returns
    -------
    i : ndarray
        Current in phase with the back-EMF [A] (``tau_m = K_t*i``).
    i_d : ndarray
        Quadrature current [A].
    """
    ang = _phase_angles(theta, p)
    c, s = np.cos(ang), np.sin(ang)
    return I_uv * c[0] + I_vw * c[1] + I_wu * c[2], -(I_uv * s[0] + I_vw * s[1] + I_wu * s[2])


def quadrature_voltage(p, omega, L, i):
    """Quadrature voltage the drive adds to keep the current in phase: ``u_d = p*omega*L*i``.

    Parameters
    ----------
    p : array_like
        Number of pole pairs [-].
    omega : array_like
        Rotor speed [rad/s].
    L : array_like
        DC-equivalent inductance [H].
    i : array_like
        Motor current [A].

    Returns
    -------
    u_d : ndarray
        [V]
    """
    return p * np.asarray(omega, dtype=float) * L * np.asarray(i, dtype=float)


def three_phase_derivatives(I, omega, theta, V, tau_o, R, L, K_t, K_e, p, J, D):
    """Time derivatives of the motor in phase coordinates, Eqs. (20)-(27) as printed.

    The reference the rotor-frame model is checked against (``tests/test_model_solver.py``).

    Parameters
    ----------
    I : array_like, shape (3, ...)
        Circuit currents ``I_uv, I_vw, I_wu`` [A].
    omega : array_like
        Rotor speed [rad/s].
    theta : array_like
        Rotor angle [rad].
    V : array_like, shape (3, ...)
        Circuit voltages [V].
    tau_o : array_like
        Load torque on the rotor [N*m].
    R : array_like
    L : array_like
        DC-equivalent resistance [ohm] and inductance [H] (:func:`circuit_constants`).
    K_t : array_like
    K_e : array_like
        Torque constant [N*m/A], back-EMF constant [V*s/rad].
    p : array_like
        Pole pairs [-].
    J : array_like
    D : array_like
        Rotor inertia [kg*m^2], viscous coefficient [N*m*s/rad].

    Returns
    -------
    dI_dt : ndarray, shape (3, ...)
        [A/s]
    domega_dt : ndarray
        [rad/s^2]
    dtheta_dt : ndarray
        [rad/s]
    """
    R_c, L_c = circuit_constants(R, L)
    E = back_emf(K_e, omega, theta, p)
    I = np.asarray(I, dtype=float)
    dI_dt = (np.asarray(V, dtype=float) - R_c * I - E) / L_c
    tau_m = motor_torque(K_t, I[0], I[1], I[2], theta, p)
    return dI_dt, rotor_acceleration(tau_m, tau_o, omega, J, D), np.asarray(omega, dtype=float)


def rotor_frame_system(R, L, K_t, K_e, J, D):
    """Matrices of the reduced model ``x' = A x + B w``, ``x = (i, omega)``, ``w = (u, tau_w)``.

    Eqs. (20)-(27) under the commutation of :func:`commutated_currents`:
    ``L*di/dt = u - R*i - K_e*omega`` and ``J*domega/dt = K_t*i - D*omega - tau_w``.

    Parameters
    ----------
    R : array_like, shape (B,)
    L : array_like, shape (B,)
    K_t : array_like, shape (B,)
    K_e : array_like, shape (B,)
    J : array_like, shape (B,)
    D : array_like, shape (B,)
        As in :class:`~asc_sizing.model.params.ActuatorParams` [ohm, H, N*m/A, V*s/rad, kg*m^2, N*m*s/rad].

    Returns
    -------
    A : ndarray, shape (B, 2, 2)
        [1/s, A/(V*s)...]: the state matrix.
    B : ndarray, shape (B, 2, 2)
        Input matrix for ``u`` [V] and ``tau_w`` [N*m].
    """
    R, L, K_t, K_e, J, D = (np.atleast_1d(np.asarray(x, dtype=float)) for x in (R, L, K_t, K_e, J, D))
    A = np.zeros(R.shape + (2, 2))
    B = np.zeros(R.shape + (2, 2))
    A[..., 0, 0] = -R / L
    A[..., 0, 1] = -K_e / L
    A[..., 1, 0] = K_t / J
    A[..., 1, 1] = -D / J
    B[..., 0, 0] = 1.0 / L
    B[..., 1, 1] = -1.0 / J
    return A, B
