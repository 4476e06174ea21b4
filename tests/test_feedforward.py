"""The steering feed-forward gain of the vehicle in the loop: the derived default against a hand
calculation of the angle loops' lag, what the derivation claims (the active moment in phase with
the lateral acceleration), and the sweep of ``asc drive --vary``."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from asc_sizing.drive import manoeuvres, simulate
from asc_sizing.drive.control import feedforward_gain
from asc_sizing.drive.sweep import active_moment_lag, below_zero
from asc_sizing.schema.loader import load_config


@pytest.fixture(scope="module")
def cfg():
    return load_config(None)[0]


def test_derived_gain_is_the_hand_calculation(cfg):
    """k_ff = (alpha T_f + (1 - alpha) T_r)/tau_L with T = c/K_i + dt for the PID loop with poles at
    -2 pi 5 Hz and setpoint weight 1 (Table 3's rotor inertia; the bars seen at the motor on the
    forward branch, c = k_out/(n^2 eta_p)): 0.113317."""
    J, dt, lag = 1.96e-4, 1e-3, 0.12
    K_i = J * (2 * math.pi * 5.0) ** 3
    c_f = 49.0 * 180 / math.pi / (200**2 * 0.73)
    c_r = 18.0 * 180 / math.pi / (160**2 * 0.73)
    T_f, T_r = c_f / K_i + dt, c_r / K_i + dt
    alpha = 48380.0 / (48380.0 + 44330.0)
    k = (alpha * T_f + (1 - alpha) * T_r) / lag
    assert (T_f * 1e3, T_r * 1e3) == (pytest.approx(16.82, abs=0.01), pytest.approx(10.08, abs=0.01))
    assert k == pytest.approx(0.113317, abs=1e-6)
    got, why = feedforward_gain(cfg, simulate.drive_spec(cfg))
    assert got == pytest.approx(k, rel=1e-9)
    assert why.startswith("derived") and "16.8/10.1 ms" in why


def _lane_change(cfg, gain):
    d = simulate.drive_spec(cfg).model_copy(update={"feedforward_gain": gain})
    c = cfg.model_copy(update={"drive": d})
    return simulate.run_drive(c, manoeuvres.iso3888(c, d))


def test_derived_gain_puts_the_active_moment_in_phase_with_the_lateral_acceleration(cfg):
    """What the derivation claims, in the ISO 3888-1 lane change: with the derived gain the active
    roll moment lags the measured lateral acceleration by at most 3 ms (one control step plus the
    dead band's hold); without feed-forward it lags by about 16 ms (0.25 would lead by 15 ms)."""
    lag = {g: active_moment_lag(_lane_change(cfg, g)) for g in ("auto", 0.0)}
    assert abs(lag["auto"]) <= 3e-3
    assert lag[0.0] > 12e-3


def test_below_zero_intervals_are_interpolated():
    x = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    assert below_zero(x, np.array([-1.0, -1.0, 1.0, -1.0, 3.0])) == [(0.0, 1.5), (2.5, 3.25)]
    assert below_zero(x, np.array([1.0, np.nan, -2.0, -2.0, -2.0])) == [(2.0, 4.0)]
    assert below_zero(x, np.ones(5)) == []


def test_sweep_rows_are_single_runs(cfg, run_cli, tmp_path):
    """`asc drive --vary` rows equal single `asc drive` runs at the same value (exact JSON), and the
    range below the passive hysteresis is recomputed from the rows."""
    args = ["drive", "-m", "iso7401", "--speed", "60", "-f", "json"]
    r = run_cli([*args, "--vary", "drive.feedforward_gain=0:0.6", "--points", "3", "-o", tmp_path / "s.csv"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert [row["value"] for row in doc["rows"]] == [0.0, 0.3, 0.6]
    spec = tmp_path / "spec.yaml"
    ref = load_config(None)[2].decode()
    for row in doc["rows"]:
        spec.write_text(ref + f"\ndrive:\n  feedforward_gain: {row['value']!r}\n", encoding="utf-8")
        single = json.loads(run_cli([*args, "-c", spec]).stdout)
        for key in ("roll_gradient_deg_per_mps2", "hysteresis_width_deg", "peak_roll_deg", "mean_power"):
            assert row[key] == single[key], key
        assert row["feedforward_gain"] == single["model"]["feedforward_gain"]
    x = np.array([row["value"] for row in doc["rows"]])
    d = np.array([row["hysteresis_width_deg"] for row in doc["rows"]]) - doc["passive"]["hysteresis_width_deg"]
    assert doc["hysteresis_below_passive"] == [list(v) for v in below_zero(x, d)]
    csv = (tmp_path / "s.csv").read_text().splitlines()
    assert csv[0].startswith("drive.feedforward_gain [-],feedforward_gain [-],roll_at_target_deg [deg]")
    assert len(csv) == 1 + 3 + 1 and csv[-1].startswith("passive,")


def test_sweep_usage_errors(run_cli, tmp_path):
    base = ["drive", "-m", "iso7401"]
    r = run_cli([*base, "--vary", "drive.feedforward_gain=0:3"])
    assert r.exit_code == 2 and "outside the field's limits" in r.stderr
    r = run_cli([*base, "--vary", "drive.feedforward_gain=1:0"])
    assert r.exit_code == 2 and "from low to high" in r.stderr
    r = run_cli([*base, "--vary", "drive.feedforward_gain=0:1", "--points", "1"])
    assert r.exit_code == 2 and "--points" in r.stderr
    r = run_cli([*base, "--vary", "drive.feedforward_gain=0:1", "--points", "3", "--plot", tmp_path / "p.txt"])
    assert r.exit_code == 2 and ".txt" in r.stderr
    r = run_cli(["drive", "-m", "roads", "--vary", "drive.feedforward_gain=0:1", "--points", "101"])
    assert r.exit_code == 2 and "control steps" in r.stderr and "more than the cap" in r.stderr
