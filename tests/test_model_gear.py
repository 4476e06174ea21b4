"""Strain-wave gear of the transient model: Table 5 signs, Eqs. (28)-(31), stuck band."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from asc_sizing.model import (
    backdrive_threshold,
    circular_spline_torque,
    flexspline_torque,
    holds,
    push_threshold,
    torque_loss,
    turning_threshold,
    wave_generator_torque,
)

ETA_P, ETA_N, N = 0.73, 0.51, 200.0

torques = st.floats(-20.0, 20.0, allow_nan=False)
speeds = st.floats(-200.0, 200.0, allow_nan=False).filter(lambda w: abs(w) > 1e-6)
losses = st.floats(0.0, 2.0, allow_nan=False)


@settings(max_examples=100, deadline=None)
@given(tau_w=torques, omega=speeds, tau_b=losses)
def test_corrected_loss_is_dissipative_in_every_quadrant(tau_w, omega, tau_b):
    lost_power = torque_loss(tau_w, omega, ETA_P, ETA_N, tau_b) * omega
    assert lost_power >= -1e-12


def test_printed_table5_generates_power_in_two_rows():
    # omega_wc > 0, tau_w < 0 and omega_wc < 0, tau_w < 0 with |tau_w| small against tau_b
    tau_b = 1.0
    for omega in (+10.0, -10.0):
        printed = torque_loss(-0.1, omega, ETA_P, ETA_N, tau_b, printed_signs=True) * omega
        corrected = torque_loss(-0.1, omega, ETA_P, ETA_N, tau_b) * omega
        assert printed < 0 < corrected
    # the other two rows are as printed
    for omega, tau_w in ((10.0, 0.5), (-10.0, 0.5)):
        assert torque_loss(tau_w, omega, ETA_P, ETA_N, tau_b, printed_signs=True) == pytest.approx(
            torque_loss(tau_w, omega, ETA_P, ETA_N, tau_b)
        )


def test_printed_table5_branch_at_zero_input_torque():
    """Table 5 takes the forward row when omega_wc*tau_w >= 0, so at tau_w = 0 (the product is 0)
    the printed loss is +tau_b for either direction and at rest; the efficiency part is 0."""
    for omega in (-10.0, 0.0, 10.0):
        assert torque_loss(0.0, omega, ETA_P, ETA_N, 0.3, printed_signs=True) == 0.3


def test_table5_efficiencies_forward_and_reverse():
    # forward (motor drives the load): output power / input power = eta_p without tau_b
    tau_w, omega = 2.0, 50.0
    tau_f = flexspline_torque(tau_w, torque_loss(tau_w, omega, ETA_P, ETA_N, 0.0), N)
    assert tau_f * omega / N / (tau_w * omega) == pytest.approx(ETA_P)
    # reverse (load drives the motor): power reaching the motor / power the load gives = eta_n
    tau_w, omega = 2.0, -50.0
    tau_f = flexspline_torque(tau_w, torque_loss(tau_w, omega, ETA_P, ETA_N, 0.0), N)
    assert (tau_w * omega) / (tau_f * omega / N) == pytest.approx(ETA_N)


@settings(max_examples=100, deadline=None)
@given(tau_w=torques, omega=speeds, tau_b=losses)
def test_eq28_eq29_torques_balance(tau_w, omega, tau_b):
    dtau = torque_loss(tau_w, omega, ETA_P, ETA_N, tau_b)
    total = tau_w + flexspline_torque(tau_w, dtau, N) + circular_spline_torque(tau_w, dtau, N)
    assert total == pytest.approx(0.0, abs=1e-9 * N * (1 + abs(tau_w)))


@settings(max_examples=100, deadline=None)
@given(tau_f=st.floats(-1500.0, 1500.0, allow_nan=False), tau_b=losses)
def test_thresholds_invert_eq28(tau_f, tau_b):
    for direction, threshold in ((1.0, push_threshold), (-1.0, backdrive_threshold)):
        tau_w = threshold(tau_f, N, ETA_P, ETA_N, tau_b)
        back = flexspline_torque(tau_w, torque_loss(tau_w, direction, ETA_P, ETA_N, tau_b), N)
        assert back == pytest.approx(tau_f, abs=1e-9 * (1 + abs(tau_f)))
        assert turning_threshold(tau_f / N, direction, ETA_P, ETA_N, tau_b) == pytest.approx(tau_w)
    # the lossless torque lies inside the band
    lo = backdrive_threshold(tau_f, N, ETA_P, ETA_N, tau_b)
    hi = push_threshold(tau_f, N, ETA_P, ETA_N, tau_b)
    assert lo <= tau_f / N + 1e-12 and tau_f / N <= hi + 1e-12


def test_turning_threshold_writes_into_out():
    """tau_w = direction*max(x/eta_p, eta_n*x) with x = direction*tau_f/n + tau_b, by hand for
    forward turning (x = 1.1, -0.9, 0.3), written into the caller's array when one is given."""
    buf = np.zeros(3)
    got = turning_threshold(np.array([1.0, -1.0, 0.2]), 1.0, ETA_P, ETA_N, 0.1, out=buf)
    assert got is buf
    np.testing.assert_allclose(buf, [1.1 / ETA_P, -0.9 * ETA_N, 0.3 / ETA_P], rtol=1e-15)


def test_band_ratio_is_eq18_without_loss_constant():
    tau_f = np.array([50.0, 500.0, 900.0])
    ratio = backdrive_threshold(tau_f, N, ETA_P, ETA_N, 0.0) / push_threshold(tau_f, N, ETA_P, ETA_N, 0.0)
    np.testing.assert_allclose(ratio, ETA_P * ETA_N, rtol=1e-12)
    # with a loss constant the band widens
    ratio_b = backdrive_threshold(500.0, N, ETA_P, ETA_N, 0.5) / push_threshold(500.0, N, ETA_P, ETA_N, 0.5)
    assert ratio_b < ETA_P * ETA_N


def test_holds_and_wave_generator_torque():
    tau_f = 500.0
    hp = push_threshold(tau_f, N, ETA_P, ETA_N, 0.2)
    hm = backdrive_threshold(tau_f, N, ETA_P, ETA_N, 0.2)
    assert holds(np.array([hm, 0.5 * (hm + hp), hp]), tau_f, N, ETA_P, ETA_N, 0.2).all()
    assert not holds(hp * 1.001, tau_f, N, ETA_P, ETA_N, 0.2)
    assert not holds(hm * 0.999, tau_f, N, ETA_P, ETA_N, 0.2)
    out = wave_generator_torque(tau_f, np.array([1.0, -1.0, 0.0]), N, ETA_P, ETA_N, 0.2)
    assert out[0] == pytest.approx(hp) and out[1] == pytest.approx(hm) and np.isnan(out[2])
