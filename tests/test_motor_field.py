"""Magnet field solution, Carter coefficient and slot permeance of the motor study."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from asc_sizing.motor import field
from asc_sizing.motor.cogging import permeance_harmonics


def _direct_solution(k, R_r, R_m, R_s, mu_r, r):
    """The same boundary-value problem as a plain 4x4 linear system (no elimination)."""
    pr, ps = R_r / R_m, R_s / R_m
    g = 1.0 / (mu_r * (1.0 - k * k))
    A = np.array([[pr**k, pr**-k, 0, 0], [0, 0, ps**k, ps**-k], [1, 1, -1, -1], [-mu_r * k, mu_r * k, k, -k]])
    b = np.array([-g * pr, 0.0, -g, mu_r * g - 1.0])
    a1, b1, a2, b2 = np.linalg.solve(A, b)
    rho = r / R_m
    if rho >= 1.0:
        return -(k * a2 * rho ** (k - 1) - k * b2 * rho ** (-k - 1))
    return 1.0 - mu_r * (k * a1 * rho ** (k - 1) - k * b1 * rho ** (-k - 1) + g)


@settings(max_examples=60, deadline=None)
@given(
    k=st.integers(2, 60),
    h=st.floats(0.2e-3, 6e-3),
    g=st.floats(0.1e-3, 1.5e-3),
    mu_r=st.floats(1.0, 1.3),
    where=st.floats(0.0, 1.0),
)
def test_closed_form_equals_the_linear_system(k, h, g, mu_r, where):
    R_m = 0.027
    R_r, R_s = R_m - h, R_m + g
    r = R_r + where * (R_s - R_r)
    expected = _direct_solution(float(k), R_r, R_m, R_s, mu_r, r)
    assert field.radial_field_factor(k, R_r, R_m, R_s, mu_r, r) == pytest.approx(expected, rel=1e-8, abs=1e-10)


def test_wide_poles_approach_the_one_dimensional_magnetic_circuit():
    # pole pitch >> gap: B = mu_0 M h / (h + mu_r g) (magnet and gap in series)
    R_m, h, g, mu_r = 20.0, 3e-3, 0.5e-3, 1.05
    got = field.radial_field_factor(2, R_m - h, R_m, R_m + g, mu_r, R_m + g)
    assert got == pytest.approx(h / (h + mu_r * g), rel=1e-4)


def test_short_wavelengths_see_a_half_space_magnet():
    # k -> infinity: at the magnet surface B_r -> mu_0 M / (1 + mu_r)
    got = field.radial_field_factor(5000, 0.024, 0.027, 0.0275, 1.05, 0.027)
    assert got == pytest.approx(1.0 / 2.05, rel=1e-3)


def test_radial_flux_density_is_continuous_at_the_magnet_surface():
    k = np.array([4.0, 12.0, 36.0])
    eps = 1e-12
    inside = field.radial_field_factor(k, 0.024, 0.027, 0.0275, 1.05, 0.027 * (1 - eps))
    outside = field.radial_field_factor(k, 0.024, 0.027, 0.0275, 1.05, 0.027)
    np.testing.assert_allclose(inside, outside, rtol=1e-8)


def test_magnetization_harmonics_of_full_pitch_magnets():
    M1 = field.magnetization_harmonics(1.2, 1.0, 1)
    assert M1 == pytest.approx(4 * 1.2 / (field.MU_0 * math.pi), rel=1e-12)
    # 2/3 pole arc: the third harmonic vanishes
    assert abs(field.magnetization_harmonics(1.2, 2.0 / 3.0, 3)) < 1e-9 * M1


def test_carter_coefficient_hand_value():
    # b_0 = 2 mm, g = 1 mm: u = 1, kappa = 4/pi (atan 1 - ln sqrt 2) = 0.5587; tau_s = 10 mm
    kappa = 4 / math.pi * (math.pi / 4 - 0.5 * math.log(2))
    assert field.carter_coefficient(10e-3, 2e-3, 1e-3) == pytest.approx(10 / (10 - kappa), rel=1e-12)
    assert field.carter_coefficient(10e-3, 1e-9, 1e-3) == pytest.approx(1.0, abs=1e-9)


def test_permeance_dip_and_its_mean_against_carter():
    N_s, b_0, R_s, g_m = 12, 2e-3, 0.027, 1.57e-3
    theta = np.linspace(0, 2 * math.pi, 1 << 16, endpoint=False)
    lam = field.relative_permeance(theta, N_s, b_0, R_s, g_m)
    tau = 2 * math.pi / N_s
    assert lam[0] == 1.0  # tooth centre
    i_mid = int(round(0.5 * tau / (2 * math.pi) * theta.size))
    assert lam[i_mid] == pytest.approx(g_m / (g_m + math.pi * b_0 / 4), rel=1e-3)  # opening centre
    # mean over a slot pitch, integrated by hand: 1 - b_0/tau + (4 g_m / (pi tau)) ln(1 + pi b_0 / (4 g_m))
    tau_len = tau * R_s
    mean = 1 - b_0 / tau_len + 4 * g_m / (math.pi * tau_len) * math.log(1 + math.pi * b_0 / (4 * g_m))
    assert lam.mean() == pytest.approx(mean, rel=1e-6)


def test_permeance_harmonics_equal_a_fine_fft():
    N_s, b_0, R_s, g_m = 12, 2e-3, 0.027, 1.57e-3
    n = 1 << 16
    theta = np.arange(n) * 2 * math.pi / n
    spectrum = np.fft.rfft(field.relative_permeance(theta, N_s, b_0, R_s, g_m) ** 2) * 2 / n
    m = np.array([12, 24, 48, 72])
    np.testing.assert_allclose(permeance_harmonics(m, N_s, b_0, R_s, g_m), spectrum.real[m], rtol=2e-4)
