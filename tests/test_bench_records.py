"""Bench figures and identification on records the package's model did not make.

The records come from the reduced model in ``tests/independent_actuator.py`` (its own states,
gear-loss form and integration), with features the package's model lacks: Coulomb friction,
cogging ripple, PWM ripple on the current sensor, a 1 kHz anti-alias lag, a sensor offset and a
drifting offset. Truths are the parameters of that model; the true maximum torque rate is the
largest finite-difference slope of its finely integrated torque.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from independent_actuator import Truth, csv_text, lowpass, sample, step

from asc_sizing.bench import extract
from asc_sizing.bench.check import load_bench
from asc_sizing.bench.model_check import identify_actuator
from asc_sizing.schema.loader import load_config

CFG = load_config(None)[0]
NOISE = 2.0  # N*m, white torque-sensor noise of the records
OFFSET = 6.0  # N*m, torque-sensor offset


def _record(
    truth: Truth,
    duration: float,
    fs: float = 1000.0,
    seed: int = 0,
    drift: float = 0.0,
    aa: bool = False,
    pwm: float = 0.0,
):
    """(t, torque, current, voltage) of a 17 V step at 0.1 s, as a bench at ``fs`` would record it."""
    rng = np.random.default_rng(seed)
    t, T, i = step(truth, duration=duration, dt=2e-5 if fs <= 1e4 else 5e-6)
    if aa:
        T = lowpass(t, T, 1000.0)
    ts, Ts = sample(t, T, fs)
    _, Is = sample(t, i, fs)
    Ts = Ts + OFFSET + drift * ts + rng.normal(0.0, NOISE, ts.size)
    Is = Is + pwm * np.sin(2 * np.pi * 20e3 * ts + 0.3) + rng.normal(0.0, 0.2, ts.size)
    V = np.where(ts >= 0.1, 17.0, 0.0) + rng.normal(0.0, 0.02, ts.size)
    return ts, Ts, Is, V


def _write(tmp_path, name, rec, test, **meta):
    ts, T, i, V = rec
    body = csv_text(ts, {"voltage [V]": V, "current [A]": i, "torque [N*m]": T}, {"test": test, **meta})
    p = tmp_path / name
    p.write_text(body, encoding="utf-8")
    return p


def _identified(tmp_path, files):
    bench = load_bench(files)
    rep = identify_actuator(CFG, "front", bench)
    vals = {v.name: v for v in rep.values if "fitted" in v.method}
    return vals, rep.notes


@pytest.fixture(scope="module")
def no_limit_pair(tmp_path_factory):
    """The record of the report: a 17 V step without the current limit (the current reaches
    47 A), 1 kHz, 2 N*m noise, 6 N*m offset; and a 40 A stall record beside it."""
    d = tmp_path_factory.mktemp("records")
    truth = Truth(R=0.299)  # the spec's electrical constants; tau_b = 1.05 N*m, eta_p = 0.73
    # 1.3 s after the step: the rotor has all but stopped (the 40 A record stops at 0.99 s)
    step_file = _write(d, "step.csv", _record(truth, 1.4, seed=1), "voltage_step")
    stall = Truth(R=0.299, I_max=40.0)
    stall_file = _write(d, "stall.csv", _record(stall, 1.2, seed=2), "current_limit", current_limit="40 A")
    return truth, step_file, stall_file


def test_record_without_current_limit_reaches_47_A(no_limit_pair):
    _, step_file, _ = no_limit_pair
    tr = load_bench([step_file]).traces[0]
    assert tr.channels["current"].max() > 47.0


def test_step_without_limit_identifies_tau_b_and_eta_p(tmp_path, no_limit_pair, run_cli):
    truth, step_file, stall_file = no_limit_pair
    res = run_cli(["check", step_file, stall_file, "--format", "json"])
    # exit 1: with the Table 4 gear loss the recorded torque rate (about 1285 N*m/s) misses the
    # 1400 N*m/s requirement; the torque at 40 A passes
    assert res.exit_code == 1, res.output
    doc = json.loads(res.stdout)
    status = {r["id"]: r["status"] for r in doc["requirements"] if r["actuator"] == "front"}
    assert (status["torque"], status["torque_rate"]) == ("pass", "fail")
    (ident,) = doc["identification"]
    got = {v["name"]: v for v in ident["parameters"] if "fitted" in v["method"]}
    # Tolerances: the sensor noise, through the fit's stated standard error se (3 se), plus what
    # the two models' different integration and stick logic shift the torque at rest by. That
    # shift is measured here: both models with the truth's parameters and the 40 A limit, the
    # package's at the fit's step (about 687 N*m against the independent model's 691 N*m).
    # Eq. (28) at rest, T = n (eta_p K_t I - tau_b), turns dT into dT/n of tau_b or dT/(n K_t I)
    # of eta_p; the fit trades the two against each other (the step without a limit pins one
    # combination, the stall the other), so each may take up to twice its share.
    from asc_sizing.bench.identify import MODEL_DT
    from asc_sizing.model import ActuatorParams, simulate_step

    spec = ActuatorParams.from_config(CFG, "front").replace(tau_b=truth.tau_b, eta_p=truth.eta_p, I_max=40.0)
    T_pkg = float(simulate_step(spec, voltage=17.0, duration=1.1, dt=MODEL_DT).series.output_torque[-1])
    T_ind = float(step(Truth(R=0.299, I_max=40.0), duration=1.2)[1][-1])
    dT = abs(T_ind - T_pkg)
    assert dT < 10.0  # the models agree to 1.5 % of the torque at rest
    tau_b, eta_p = got["tau_b"], got["eta_p"]
    assert abs(tau_b["value"] - truth.tau_b) <= 3 * tau_b["se"] + 2 * dT / 200.0
    assert abs(eta_p["value"] - truth.eta_p) <= 3 * eta_p["se"] + 2 * dT / (200.0 * 0.15 * 40.0)
    assert any("without a current limit, as recorded" in n for n in ident["notes"])


@pytest.mark.parametrize(
    ("label", "truth", "extra"),
    [
        # Coulomb friction of the motor bearings, cogging ripple, PWM ripple on the current
        # sensor, a 1 kHz anti-alias lag of the torque sensor and a torque offset that drifts by
        # 3-4 N*m over the record, all at once (one fit keeps the suite fast)
        ("features", Truth(R=0.299, tau_c=0.3, cogging=0.05), {"aa": True, "pwm": 1.5, "drift": 2.0}),
    ],
)
@pytest.mark.slow  # a two-record Gauss-Newton fit (seconds of model runs): the slow tier
def test_identification_on_records_with_features_the_model_lacks(tmp_path, label, truth, extra):
    stall = Truth(**{**truth.__dict__, "I_max": 40.0})
    a = _write(tmp_path, "a.csv", _record(truth, 2.0, seed=3, **extra), "voltage_step")
    b = _write(tmp_path, "b.csv", _record(stall, 1.5, seed=4, **extra), "current_limit", current_limit="40 A")
    vals, notes = _identified(tmp_path, [a, b])
    # identified (declining with a reason would also be honest; these records are within reach).
    # Eq. (28) sees the bearings' Coulomb friction as part of the loss constant: truth
    # 1.269 N*m; measured 1.241 N*m (-2.2 %) and eta_p 0.725 (-0.7 %)
    assert "tau_b" in vals, notes
    # Tolerance on tau_b: 3 stated standard errors (the noise); 1 N*m of torque at rest for the
    # two models' integrators (Eq. 28: 1/n of tau_b); the drift the fit's constant offset cannot
    # follow, 2 N*m/s over the 1.5 s record (3/n); and the cogging torque of 0.05 N*m at the
    # rotor, which the stopped rotor may hold at any phase (eta_p * 0.05 of tau_b)
    n = 200.0
    tau_b = vals["tau_b"]
    allowed = 3 * tau_b.se + 1.0 / n + 2.0 * 1.5 / n + truth.eta_p * truth.cogging
    assert abs(tau_b.value - truth.tau_b_effective) <= allowed, (label, tau_b.value, allowed)
    # the same torques through d T / d eta_p = n K_t I at 40 A
    eta_p = vals["eta_p"]
    allowed = 3 * eta_p.se + (1.0 + 3.0 + n * truth.eta_p * truth.cogging) / (n * 0.15 * 40.0)
    assert abs(eta_p.value - truth.eta_p) <= allowed, (label, eta_p.value, allowed)


@pytest.mark.slow  # a Gauss-Newton fit (about 1 s of CPU)
def test_identification_declines_when_the_recorded_current_disagrees(tmp_path):
    """A step whose winding resistance differs from the spec's (R = 0.36 ohm, not 0.299 ohm):
    its torque alone is fitted within the noise by another eta_p, but the model's current then
    misses the recorded one (measured: 6.4 A RMS against a limit of 2.5 A), so the gear
    constants are not reported."""
    a = _write(tmp_path, "a.csv", _record(Truth(R=0.36), 1.4, seed=5), "voltage_step")
    vals, notes = _identified(tmp_path, [a])
    assert "tau_b" not in vals
    assert any("not identified" in n and "differs from the recorded current" in n for n in notes), notes


# ---------------------------------------------------------------- torque rate vs sample rate
@pytest.fixture(scope="module")
def fine_step():
    """The 17 V current-limited step of the independent model at a 5 us step, and its true
    maximum torque rate (largest slope between two integration steps)."""
    t, T, _ = step(Truth(R=0.299, tau_b=0.0, I_max=40.0), duration=1.2, t_step=0.1, dt=5e-6)
    return t, T, float(np.max(np.diff(T) / np.diff(t)))


@pytest.mark.parametrize("fs", [1e3, 1e4, 1e5])
def test_torque_rate_does_not_move_with_the_sample_rate(fine_step, fs):
    t, T, true = fine_step
    rng = np.random.default_rng(int(fs))
    draws = 20 if fs < 1e5 else 2
    values, ses = [], []
    for _ in range(draws):
        ts, y = sample(t, T, fs)
        res = extract.torque_rate_max(ts, y + OFFSET + rng.normal(0.0, NOISE, ts.size))
        assert res.ok, res.reason
        values.append(res.value)
        ses.append(res.se)
    # measured means: +0.8 % (1 kHz, single draws scatter by 1.35 %), -0.7 % (10 kHz), -0.9 %
    # (100 kHz): the window bias, less the maximum of noisy slopes at the lowest rate
    assert np.mean(values) == pytest.approx(true, rel=0.015)
    assert all(abs(v - true) <= 2 * s for v, s in zip(values, ses))


def test_torque_rate_uncertainty_covers_the_truth(fine_step):
    """One standard uncertainty covers the true maximum in at least 90 % of 100 seeded draws
    at 1 kHz with 2 N*m of noise (measured: 100 %)."""
    t, T, true = fine_step
    ts, y0 = sample(t, T, 1e3)
    rng = np.random.default_rng(2024)
    covered = 0
    for _ in range(100):
        res = extract.torque_rate_max(ts, y0 + OFFSET + rng.normal(0.0, NOISE, ts.size))
        covered += bool(res.ok and abs(res.value - true) <= res.se)
    assert covered >= 90
