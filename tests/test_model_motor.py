"""Motor in phase coordinates (Eqs. 20-27) and its reduction to the DC-equivalent rotor frame."""

from __future__ import annotations

import numpy as np
import pytest

from asc_sizing.model import (
    back_emf,
    circuit_constants,
    commutated_currents,
    commutated_voltages,
    motor_torque,
    phase_voltage,
    quadrature_voltage,
    rotor_acceleration,
    rotor_frame_currents,
)

R, L, K_T, P = 0.299, 1e-4, 0.15, 4


def test_commutated_currents_give_K_t_times_i_by_eq27():
    theta = np.linspace(0.0, 2.0, 37)
    i = 40.0
    I = commutated_currents(i, theta, P)
    np.testing.assert_allclose(motor_torque(K_T, I[0], I[1], I[2], theta, P), K_T * i, rtol=1e-12)
    # a balanced set: the three circuit currents sum to zero
    np.testing.assert_allclose(I.sum(axis=0), 0.0, atol=1e-12)


def test_back_emf_power_equals_mechanical_power():
    theta, omega, i = 0.37, 80.0, 12.0
    E = back_emf(K_T, omega, theta, P)  # K_e = K_t
    I = commutated_currents(i, theta, P)
    assert float((E * I).sum()) == pytest.approx(K_T * i * omega, rel=1e-12)


def test_rotor_frame_currents_invert_the_commutation():
    theta = np.array([0.0, 0.3, 1.7])
    i, i_d = rotor_frame_currents(*commutated_currents(7.5, theta, P), theta, P)
    np.testing.assert_allclose(i, 7.5, rtol=1e-12)
    np.testing.assert_allclose(i_d, 0.0, atol=1e-12)


def test_phase_circuits_reduce_to_the_dc_equivalent_circuit():
    """With V_k = u*c_k - u_d*s_k and u = R*i + L*di/dt + K_e*omega, Eqs. (20)-(22) hold in every
    circuit for the commutated currents (R_c = 3/2 R, L_c = 3/2 L)."""
    t = np.linspace(0.0, 0.02, 2001)
    i = 20.0 + 15.0 * np.sin(300.0 * t)
    di = 15.0 * 300.0 * np.cos(300.0 * t)
    omega = 60.0 + 40.0 * t / 0.02
    theta = 60.0 * t + 1000.0 * t**2
    u = R * i + L * di + K_T * omega
    V = commutated_voltages(u, quadrature_voltage(P, omega, L, i), theta, P)
    I = commutated_currents(i, theta, P)
    dI = np.gradient(I, t, axis=1, edge_order=2)
    R_c, L_c = circuit_constants(R, L)
    E = back_emf(K_T, omega, theta, P)
    lhs = phase_voltage(R_c, L_c, I, dI, E)
    np.testing.assert_allclose(lhs[:, 5:-5], V[:, 5:-5], atol=2e-3 * np.abs(V).max())
    # copper loss of the three circuits equals R*i**2
    np.testing.assert_allclose((R_c * I**2).sum(axis=0), R * i**2, rtol=1e-12)


def test_eq26_rotor_acceleration():
    assert rotor_acceleration(6.0, -1.0, 10.0, 0.000196, 0.001) == pytest.approx((6.0 - 1.0 - 0.01) / 0.000196)
