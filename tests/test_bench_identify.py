"""Model against bench: the tau_b behind Table 4, and identification on synthetic records made
with the transient model plus noise, an offset and an irregular sample clock."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import synthetic_bench as synthetic

from asc_sizing.bench import extract
from asc_sizing.bench.identify import (
    StepRecord,
    fit_gear_loss,
    fit_gear_loss_model,
    fit_motor_electrical,
    gear_loss_for_torque,
)
from asc_sizing.bench.model_check import electrical_fit
from asc_sizing.bench.readers import read_trace
from asc_sizing.model import ActuatorParams, simulate_step
from asc_sizing.schema.loader import load_config

ROOT = Path(__file__).resolve().parents[1]
TABLE4 = ROOT / "configs" / "bench" / "reference-table4.csv"
TAU_B, ETA_P = 0.5, 0.70  # the synthetic actuator's gear [N*m], [-]


@pytest.fixture(scope="module")
def spec_params() -> ActuatorParams:
    cfg, _, _ = load_config(None)
    return ActuatorParams.from_config(cfg, "front")


@pytest.fixture(scope="module")
def truth(spec_params) -> ActuatorParams:
    return spec_params.replace(tau_b=TAU_B, eta_p=ETA_P)


@pytest.fixture(scope="module")
def step17(truth):
    return synthetic.step_record(truth, 17.0, noise={**synthetic.DEFAULT_NOISE, "torque": 1.5}, seed=11)


def _record(rec, voltage, current_limit=40.0) -> StepRecord:
    t, T, v = rec.channels["time"], rec.channels["torque"], rec.channels["voltage"]
    i0 = extract.step_index(t, T, v)
    off, _, _ = extract.baseline(t, T, i0)
    return StepRecord(t, T, voltage, current_limit, float(t[i0]), off)


def test_tau_b_behind_table4_quasi_static():
    # Eq. (28) with Table 5, forward: 665 = 200*(0.73*0.15*40 - tau_b)  ->  tau_b = 1.055 N*m
    fit = fit_gear_loss(40.0, 665.0, 200.0, 0.15, eta_p=0.73)
    assert fit.values["tau_b"] == pytest.approx(0.73 * 0.15 * 40 - 665 / 200, abs=1e-12)
    assert fit.values["tau_b"] == pytest.approx(1.055, abs=1e-9)
    assert fit.fixed == ("eta_p",)


def test_tau_b_behind_table4_transient(spec_params):
    # the transient model: a 17 V step limited to 40 A must come to rest at 665 N*m
    tau_b, T0 = gear_loss_for_torque(spec_params, 665.0, 40.0, 17.0)
    end = simulate_step(spec_params.replace(tau_b=tau_b, I_max=40.0), voltage=17.0, record=False)
    assert float(end.torque_final) == pytest.approx(665.0, abs=0.5)
    # the stalling rotor's kinetic energy winds the bars beyond the quasi-static torque, so the
    # model needs more loss than Eq. (28) to stop at 665 N*m
    assert tau_b > 1.055
    assert T0 > 876.0  # tau_b = 0: above n*eta_p*K_t*I = 876 N*m


def test_fit_gear_loss_line_through_several_currents():
    i = np.array([20.0, 30.0, 40.0])
    T = 200.0 * (0.71 * 0.15 * i - 0.8)
    fit = fit_gear_loss(i, T + np.array([0.4, -0.6, 0.3]), 200.0, 0.15)
    assert fit.values["eta_p"] == pytest.approx(0.71, abs=0.002)
    assert fit.values["tau_b"] == pytest.approx(0.8, abs=0.02)
    assert fit.se["eta_p"] > 0 and fit.se["tau_b"] > 0
    with pytest.raises(ValueError, match="one motor current"):
        fit_gear_loss(40.0, 665.0, 200.0, 0.15)


def test_synthetic_step_recovers_the_torque_rate(truth, step17):
    true_rate = float(simulate_step(truth, voltage=17.0, dt=synthetic.SIM_DT, record=False).torque_rate_max)
    ch = step17.channels
    res = extract.torque_rate_max(ch["time"], ch["torque"], ch["voltage"])
    assert res.ok
    assert res.value == pytest.approx(true_rate, rel=0.03)


def test_synthetic_stiffness_is_recovered(truth):
    rec = synthetic.stiffness_record(truth, noise={**synthetic.DEFAULT_NOISE, "torque": 3.0}, seed=5)
    res = extract.fit_stiffness(np.radians(rec.channels["angle"]), rec.channels["torque"])
    assert res.ok
    assert res.value == pytest.approx(float(truth.k_out), rel=0.005)


@pytest.mark.slow  # a two-record Gauss-Newton fit (test_check_reports_... fits one record in the default tier)
def test_gear_loss_and_efficiency_recovered_from_noisy_steps(spec_params, truth, step17):
    stall = synthetic.step_record(truth, 17.5, noise={**synthetic.DEFAULT_NOISE, "torque": 1.5}, seed=12)
    fit = fit_gear_loss_model(spec_params, [_record(step17, 17.0), _record(stall, 17.5)])
    # stated tolerances: tau_b within 0.02 N*m (4 %), eta_p within 0.005, from a start at 0 / 0.73
    assert fit.values["tau_b"] == pytest.approx(TAU_B, abs=0.02)
    assert fit.values["eta_p"] == pytest.approx(ETA_P, abs=0.005)
    assert fit.values["offset"] == pytest.approx([4.0, 4.0], abs=0.5)  # the synthetic sensor offset
    assert fit.values["t_step"] == pytest.approx([0.05, 0.05], abs=2e-3)
    assert fit.rms == pytest.approx(1.5, rel=0.15)  # residuals are the sensor noise


def test_motor_constants_from_a_step(spec_params, truth, step17, tmp_path):
    path = step17.write(tmp_path / "step.csv")
    fit = electrical_fit(read_trace(path), truth)
    R_ext = 0.095
    assert fit.values["R_total"] - R_ext == pytest.approx(0.204, rel=0.03)
    assert fit.values["K_e"] == pytest.approx(0.15, rel=0.01)
    # the closed-form fit itself on exact data
    i = np.linspace(5, 35, 50)
    w = np.linspace(100, 20, 50)
    exact = fit_motor_electrical(0.299 * i + 0.15 * w, i, w)
    assert exact.values["R_total"] == pytest.approx(0.299, rel=1e-9)
    assert exact.values["K_e"] == pytest.approx(0.15, rel=1e-9)


def test_check_reports_identification_and_model_error(run_cli, truth, tmp_path):
    step = synthetic.step_record(truth, 17.0, seed=21)
    step.meta = {"actuator": "front", **step.meta}
    a = step.write(tmp_path / "step.csv")
    res = run_cli(["check", TABLE4, a, "--format", "json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    (ident,) = doc["identification"]
    params = {(p["name"], p["method"].split(":")[0].split(" fitted")[0]): p for p in ident["parameters"]}
    assert params[("tau_b", "Eq. (28), quasi-static")]["value"] == pytest.approx(1.055, abs=1e-9)
    fitted = next(p for p in ident["parameters"] if p["name"] == "tau_b" and "recorded step" in p["method"])
    assert fitted["value"] == pytest.approx(TAU_B, abs=0.03) and fitted["se"] > 0
    (cmp,) = [c for c in ident["comparisons"] if c["figure"] == "torque_rate"]
    assert cmp["rms_torque_fit"] < 0.1 * cmp["rms_torque_spec"]
    assert abs(cmp["model_fit"] - cmp["measured"]) < 0.03 * cmp["measured"]
    # --no-model leaves the identification out and the verdict unchanged
    res2 = run_cli(["check", TABLE4, a, "--format", "json", "--no-model"])
    doc2 = json.loads(res2.stdout)
    assert "identification" not in doc2 and doc2["requirements"] == doc["requirements"]


def test_example_traces_pass_and_give_the_response_frequency(run_cli):
    files = sorted((ROOT / "configs" / "bench" / "examples").glob("*.csv"))
    assert [f.name for f in files] == [
        "front-sine.csv",
        "front-stall-40A.csv",
        "front-step-17V.csv",
        "front-stiffness.csv",
    ]
    res = run_cli(["check", *files, "--format", "json", "--no-model"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    rows = {(r["actuator"], r["id"]): r for r in doc["requirements"]}
    assert {rows[("front", k)]["status"] for k in ("torque", "torque_rate", "total_stiffness")} == {"pass"}
    assert rows[("front", "total_stiffness")]["measured"] == pytest.approx(49.0, rel=0.005)
    (resp,) = doc["response"]
    # truth: the generator (the transient model with tau_b = 0.5 N*m, eta_p = 0.70 at the record's
    # seven frequencies, 4 periods each) with its lags interpolated the same way, in log frequency.
    # The record adds 1 N*m of noise on a 130 N*m amplitude over 800 samples a frequency: about
    # 0.02 deg of phase (1/130 * sqrt(2/800) rad), taken as 0.05 deg, which the lag's slope of
    # about 50 deg per unit of ln f turns into 0.1 % of the frequency
    from asc_sizing.model import simulate_sine

    spec = ActuatorParams.from_config(load_config(None)[0], "front").replace(tau_b=TAU_B, eta_p=ETA_P)
    f = np.array([0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0])
    lag = np.ravel(simulate_sine(spec, f, amplitude=130.0, cycles=4, dt=1e-3).phase_lag)
    k = int(np.argmax(lag > 45.0))
    slope = (lag[k] - lag[k - 1]) / math.log(f[k] / f[k - 1])  # [deg per unit of ln f]
    f45 = f[k - 1] * math.exp((45.0 - lag[k - 1]) / slope)
    assert resp["f_45_hz"] == pytest.approx(f45, rel=0.05 / slope)


def test_current_plateau_level_is_not_raised_by_noise():
    # a 40 A plateau with 0.1 A of white noise after a 0.2 s rise, 1 kHz: the highest moving mean
    # of 15 samples is the largest of ~1000 averages with a 0.026 A standard error and reads about
    # 3 of them high; the median of the plateau's 1300 samples has a standard error of
    # 1.25 * 0.1 / sqrt(1300) = 0.0035 A, so 0.012 A is about 3.5 of them.
    from asc_sizing.bench.model_check import plateau_level

    rng = np.random.default_rng(7)
    i = np.concatenate([np.linspace(0.0, 40.0, 200), np.full(1300, 40.0)]) + rng.normal(0.0, 0.1, 1500)
    k = 15
    c = np.concatenate([[0.0], np.cumsum(i)])
    means = (c[k:] - c[:-k]) / k
    assert float(np.max(means)) > 40.05  # the old estimate: biased high
    assert plateau_level(i, means, k) == pytest.approx(40.0, abs=0.012)
