"""Trace extraction on signals whose true figures are known in closed form.

The step response below is a spring-loaded motor in its simplest form: the torque approaches
A along two exponentials (electrical/mechanical start-up tm, spring wind-up tau), so the true
maximum rate is known exactly. Noise, a sensor offset and random (non-uniform) sample times are
added as a bench would record them.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from asc_sizing.bench import extract

A, TAU, TM, T0 = 1246.0, 0.78, 0.004, 0.1  # [N*m], [s], [s], [s]


def step_torque(t, cap=None):
    s = np.clip(np.asarray(t) - T0, 0.0, None)
    T = A * (1.0 - (TAU * np.exp(-s / TAU) - TM * np.exp(-s / TM)) / (TAU - TM))
    return T if cap is None else cap * (1.0 - np.exp(-T / cap))


def true_max_rate() -> float:
    s = math.log(TAU / TM) * TAU * TM / (TAU - TM)
    return A * (math.exp(-s / TAU) - math.exp(-s / TM)) / (TAU - TM)


def sample_times(rng, duration, n, uniform=False):
    if uniform:
        return np.linspace(0.0, duration, n)
    return np.sort(rng.uniform(0.0, duration, n))


def test_noise_sigma_on_smooth_signal_with_random_spacing():
    rng = np.random.default_rng(0)
    t = sample_times(rng, 1.5, 3000)
    y = step_torque(t) + 2.0 * rng.standard_normal(t.size)
    assert extract.noise_sigma(t, y) == pytest.approx(2.0, rel=0.1)


@pytest.mark.parametrize(("sigma", "fs", "uniform"), [(0.0, 1000, True), (1.0, 1000, False), (3.0, 4000, False)])
def test_torque_rate_max_recovers_the_true_rate(sigma, fs, uniform):
    rng = np.random.default_rng(int(sigma * 10) + fs)
    t = sample_times(rng, 1.5, int(1.5 * fs), uniform)
    y = step_torque(t) + 8.0 + sigma * rng.standard_normal(t.size)
    res = extract.torque_rate_max(t, y)
    assert res.ok, res.reason
    # stated accuracy: 4 % at up to 3 N*m noise (window bias and the max of noisy slopes)
    assert res.value == pytest.approx(true_max_rate(), rel=0.04)
    # the uncertainty holds the slope's standard error and the window-bias estimate
    assert res.se <= 0.05 * res.value
    assert abs(res.value - true_max_rate()) <= 2 * res.se
    assert res.info["t_at"] == pytest.approx(T0, abs=0.1)


def test_torque_rate_either_direction_and_with_voltage():
    t = np.linspace(0.0, 1.5, 1500)
    v = np.where(t >= T0, -17.0, 0.0)
    res = extract.torque_rate_max(t, -step_torque(t), voltage=v)
    # noise-free: only the window bias (-1.5 % on this curve), which the uncertainty covers
    assert res.ok and res.value == pytest.approx(true_max_rate(), rel=0.02)
    assert abs(res.value - true_max_rate()) <= res.se


def test_torque_rate_too_noisy():
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 1.5, 1500)
    res = extract.torque_rate_max(t, 0.02 * step_torque(t) + 5.0 * rng.standard_normal(t.size))
    assert not res.ok and res.reason.startswith("too noisy")


def test_torque_rate_too_short_and_too_coarse():
    t = np.linspace(0.0, 0.115, 300)  # ends 15 ms after the step, before the peak of the rate
    res = extract.torque_rate_max(t, step_torque(t))
    assert not res.ok and res.reason.startswith("too short")
    t = np.linspace(0.0, 0.3, 600)  # holds the peak of the rate but not the plateau: judged on the rate
    res = extract.torque_rate_max(t, step_torque(t))
    assert res.ok and abs(res.value - true_max_rate()) <= 2 * res.se
    t = np.linspace(0.0, 1.5, 12)
    res = extract.torque_rate_max(t, step_torque(t))
    assert not res.ok and res.reason.startswith("too coarse")


def test_torque_at_current_limit_removes_offset():
    rng = np.random.default_rng(4)
    t = sample_times(rng, 4.0, 4000)
    truth = step_torque(t, cap=665.0)
    current = 40.0 * truth / 665.0 + 0.1 * rng.standard_normal(t.size)
    res = extract.torque_at_current_limit(t, truth + 7.0 + 1.5 * rng.standard_normal(t.size), current, 40.0)
    assert res.ok, res.reason
    assert res.value == pytest.approx(truth.max(), abs=3 * res.se + 0.5)
    assert res.info["offset"] == pytest.approx(7.0, abs=0.5)
    assert res.info["current"] == pytest.approx(40.0 * truth.max() / 665.0, rel=0.01)


def test_torque_at_current_limit_notes_and_refusals():
    t = np.linspace(T0, 4.0, 4000)  # starts at the step: no offset samples
    res = extract.torque_at_current_limit(t, step_torque(t, cap=665.0), None, 40.0)
    assert res.ok and any("offset is not removed" in n for n in res.notes)
    assert res.info["current"] == 40.0
    t = np.linspace(0.0, 0.4, 800)  # still rising when the record stops
    res = extract.torque_at_current_limit(t, step_torque(t, cap=665.0))
    assert not res.ok and res.reason.startswith("too short")
    t = np.linspace(0.0, 4.0, 4000)
    res = extract.torque_at_current_limit(t, step_torque(t, cap=665.0), np.full(t.size, 30.0), 40.0)
    assert res.ok and any("not the stated limit 40 A" in n for n in res.notes)


def test_fit_stiffness_slope_and_quality():
    rng = np.random.default_rng(5)
    K = 49.0 * 180.0 / math.pi
    angle = np.concatenate([np.linspace(0, 0.2, 300), np.linspace(0.2, -0.2, 600), np.linspace(-0.2, 0, 300)])
    torque = K * angle + 12.0 + 5.0 * rng.standard_normal(angle.size)
    res = extract.fit_stiffness(angle, torque)
    assert res.ok
    assert res.value == pytest.approx(K, rel=0.01)
    assert abs(res.value - K) < 4 * res.se
    assert res.info["intercept"] == pytest.approx(12.0, abs=1.0)
    assert res.info["r2"] > 0.99


def test_fit_stiffness_refusals():
    rng = np.random.default_rng(6)
    angle = np.linspace(-0.01, 0.01, 200)
    res = extract.fit_stiffness(angle, 50.0 * rng.standard_normal(200))
    assert not res.ok and "R^2" in res.reason
    res = extract.fit_stiffness(np.zeros(50), np.arange(50.0))
    assert not res.ok and "does not change" in res.reason


def first_order(f, fc=2.1):
    return 1.0 / (1.0 + 1j * f / fc)


@pytest.mark.parametrize("given", [True, False])
def test_sine_response_gain_and_lag(given):
    rng = np.random.default_rng(7)
    f = 1.6
    t = sample_times(rng, 5 / f, 3000)
    H = first_order(f)
    u = 130.0 * np.sin(2 * np.pi * f * t)
    y = 130.0 * abs(H) * np.sin(2 * np.pi * f * t + np.angle(H)) + 5.0 + 2.0 * rng.standard_normal(t.size)
    res = extract.sine_response(t, u, y, f if given else None)
    assert res.ok
    assert res.value == pytest.approx(-math.degrees(np.angle(H)), abs=0.5)
    assert res.info["gain"] == pytest.approx(abs(H), rel=0.01)
    assert res.info["frequency"] == pytest.approx(f, rel=1e-3)


def test_sine_response_too_short():
    t = np.linspace(0.0, 0.5, 500)
    res = extract.sine_response(t, np.sin(2 * np.pi * t), np.sin(2 * np.pi * t), 2.0)
    assert not res.ok and res.reason.startswith("too short")


def test_frequency_at_phase_lag():
    f = np.array([0.5, 1.0, 2.0, 3.0, 4.0])
    lag = -np.degrees(np.angle(first_order(f)))
    f45, note = extract.frequency_at_phase_lag(f, lag)
    assert f45 == pytest.approx(2.1, rel=0.02) and note == ""
    f45, note = extract.frequency_at_phase_lag(f[:2], lag[:2])
    assert f45 is None and "stays below 45" in note
