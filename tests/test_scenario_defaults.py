"""Scenario torques the spec does not set scale with the actuator's own torque requirement: the
defaults (hold 500 N*m, sine +/-130 N*m) belong to the paper's front actuator of 585 N*m."""

from __future__ import annotations

import json

import pytest

from asc_sizing.checks.chain import PAPER_TORQUE_REQUIREMENT, scenario_torques
from asc_sizing.schema.loader import load_config
from asc_sizing.sheet.build import torque_requirement

DROP = {r"^  hold_torque: .*\n": "", r"^  sine_amplitude: .*\n": ""}


def _rear_requirement(cfg) -> float:
    return torque_requirement(cfg, "rear").value


def test_unset_defaults_scale_with_the_requirement(write_config):
    cfg, _, _ = load_config(write_config(DROP, regex=True).path)
    T_r = _rear_requirement(cfg)
    assert T_r == pytest.approx(255.9, abs=0.05)  # the reference rear, no override (sheet row)
    hold, sine = scenario_torques(cfg, "rear")
    assert hold == pytest.approx(500.0 * T_r / 585.0, rel=1e-12)  # 218.7 N*m
    assert sine == pytest.approx(130.0 * T_r / 585.0, rel=1e-12)  # 56.87 N*m
    # the front carries the override of 585 N*m: exactly the paper's values
    assert scenario_torques(cfg, "front") == pytest.approx((500.0, 130.0), rel=1e-12)
    assert PAPER_TORQUE_REQUIREMENT == 585.0


def test_values_the_spec_sets_are_kept(write_config):
    cfg, _, _ = load_config(write_config({"hold_torque: 500 N*m": "hold_torque: 300 N*m"}).path)
    assert scenario_torques(cfg, "rear") == (300.0, 130.0)


def test_a_value_the_spec_sets_is_kept_when_the_other_is_scaled(write_config):
    """hold_torque set to 300 N*m, sine_amplitude left out: the hold stays 300 N*m and the sine
    is the default scaled by the rear's requirement, 130*T_r/585 (56.87 N*m)."""
    edits = {r"^  hold_torque: .*\n": "  hold_torque: 300 N*m\n", r"^  sine_amplitude: .*\n": ""}
    cfg, _, _ = load_config(write_config(edits, regex=True).path)
    hold, sine = scenario_torques(cfg, "rear")
    assert hold == 300.0
    assert sine == pytest.approx(130.0 * _rear_requirement(cfg) / 585.0, rel=1e-12)


def test_sheet_and_simulate_use_the_scaled_defaults(run_cli, write_config):
    spec = write_config(DROP, regex=True)
    res = run_cli(["size", spec.path, "--no-cache", "-f", "json"])
    assert res.exit_code == 0, res.output
    rear = next(a for a in json.loads(res.stdout)["actuators"] if a["axle"] == "rear")
    detail = {c["id"]: c["detail"] for c in rear["checks"]}
    assert "holding 218.7 N*m" in detail["holding_current_ratio"]
    assert "+/-56.87 N*m sine" in detail["response_45deg"]
    res = run_cli(["simulate", "hold", spec.path, "--axle", "rear", "-f", "json"])
    assert json.loads(res.stdout)["torque"] == pytest.approx(218.74, abs=0.01)
    res = run_cli(["simulate", "hold", spec.path, "--axle", "rear", "--torque", "100", "-f", "json"])
    assert json.loads(res.stdout)["torque"] == 100.0
