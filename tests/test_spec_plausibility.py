"""Meaningless specs are refused (exit 2 at the field); implausible but possible ones get a WARN
check (docs/spec-checks.md). Expected numbers are worked out by hand in each case."""

from __future__ import annotations

import json
import math

import pytest
from conftest import assert_input_error

G0 = 9.80665

# (id, substitutions, field, text on the line of the message, message)
REFUSED = [
    (
        # passive roll at 5 m/s^2: W_s h_s mu / (K_f + K_r - W_s g h_s)
        # = 1762*0.452*5 / (48380 + 44330 - 1762*9.80665*0.452) = 3982 / 84900 rad = 2.687 deg
        "target_roll_above_passive",
        {"roll_angle: 1 deg": "roll_angle: 90 deg"},
        "targets.roll_angle",
        "roll_angle: 90 deg",
        "is not below the passive roll angle 2.687 deg",
    ),
    (
        # 1 kg: passive roll 1*0.452*5/(92710 - 4.43) rad = 0.0014 deg, far below the 1 deg target
        "sprung_mass_of_one_kg",
        {"sprung_mass: 1762 kg": "sprung_mass: 1 kg"},
        "targets.roll_angle",
        "roll_angle: 1 deg",
        "passive roll angle 0.001397 deg",
    ),
    (
        # h_cg = 0.084 + (0.09035 - 0.084)*1.304/2.85 + 0.452 = 0.5389 m; a_tip = g0*0.01/(2*0.5389)
        "track_of_one_centimetre",
        {"track: 1.536 m": "track: 0.01 m"},
        "vehicle.front.track",
        "track: 0.01 m",
        "lift off at about 0.091 m/s^2",
    ),
    (
        # h_cg = 5 + (0.09035 - 5)*1.304/2.85 + 0.452 = 3.206 m; a_tip = g0*1.536/(2*3.206) = 2.35
        "roll_centre_five_metres_high",
        {"roll_centre_height: 0.084 m": "roll_centre_height: 5 m"},
        "vehicle.front.roll_centre_height",
        "roll_centre_height: 5 m",
        "centre of gravity 3.206 m high",
    ),
    (
        # 2*10440 + 2*14760 = 50400 against 10: a factor 5040
        "roll_stiffness_contradicts_eq2",
        {"roll_stiffness: 48380 N*m/rad": "roll_stiffness: 10 N*m/rad"},
        "vehicle.front.roll_stiffness",
        "roll_stiffness: 10 N*m/rad",
        "= 50400 N*m/rad, a factor 5.04e+03 apart",
    ),
    (
        "test_voltage_above_supply",
        {"supply_voltage: 17.5 V": "supply_voltage: 10 V"},
        "actuators.front.circuit.test_voltage",
        "test_voltage: 17 V ",
        "17 V is above the supply voltage 10 V",
    ),
    (
        "tolerance_not_below_total",
        {"tolerance: 4.9 N*m/deg": "tolerance: 50 N*m/deg"},
        "actuators.front.stiffness.tolerance",
        "tolerance: 50 N*m/deg",
        "50 N*m/deg is not smaller than the total stiffness 49 N*m/deg",
    ),
    (
        "normal_use_above_the_limit",
        {"normal_use_lateral_acceleration: 0.5 g0": "normal_use_lateral_acceleration: 2 g0"},
        "targets.normal_use_lateral_acceleration",
        "normal_use_lateral_acceleration: 2 g0",
        "19.61 m/s^2 lies above the vehicle's limit lateral acceleration 10 m/s^2",
    ),
    (
        # hold_dt 1 ms: Nyquist 500 Hz
        "controller_above_nyquist",
        {"controller_bandwidth: 5 Hz": "controller_bandwidth: 1.8e19 Hz"},
        "simulation.controller_bandwidth",
        "controller_bandwidth: 1.8e19 Hz",
        "not below the Nyquist frequency 500 Hz",
    ),
    (
        "empty_beta_table",
        {"beta_table: [0.52, 0.6, 0.7]": "beta_table: []"},
        "targets.beta_table",
        "beta_table: []",
        "at least 1 item",
    ),
    (
        # tip-over of the reference at g0*1.536/(2*0.5389) = 13.98 m/s^2
        "limit_acceleration_beyond_tip_over",
        {"limit_lateral_acceleration: 10 m/s^2": "limit_lateral_acceleration: 2 g0"},
        "vehicle.roll_arm",
        "roll_arm: 0.452 m",
        "lift off at about 14 m/s^2",
    ),
]


@pytest.mark.parametrize("subs, field, needle, message", [c[1:] for c in REFUSED], ids=[c[0] for c in REFUSED])
def test_meaningless_spec_is_refused_at_the_field(run_cli, write_config, subs, field, needle, message):
    cfg = write_config(subs)
    res = run_cli(["size", cfg.path, "-f", "json"])
    assert_input_error(res, cfg.path, line=cfg.line_of(needle), field=field, message=message)


def test_hand_numbers_of_the_refusals():
    # the figures quoted in the cases above, from the reference values
    W, h_s, K = 1762.0, 0.452, 48380.0 + 44330.0
    assert math.degrees(W * h_s * 5.0 / (K - W * G0 * h_s)) == pytest.approx(2.687, abs=5e-4)
    h_cg = 0.084 + (0.09035 - 0.084) * 1.304 / 2.85 + 0.452
    assert h_cg == pytest.approx(0.5389, abs=5e-5)
    assert G0 * 0.01 / (2 * h_cg) == pytest.approx(0.091, abs=5e-4)
    assert G0 * 1.546 / (2 * h_cg) == pytest.approx(14.07, abs=0.01)  # the rear, wider track tips later


def test_requirement_that_comes_out_negative_is_refused(run_cli, monkeypatch):
    # a safety net behind the rules: any requirement <= 0 refuses the spec, naming an input
    monkeypatch.setattr("asc_sizing.engine.rate.required_torque_rate", lambda *a: -32909.0)
    res = run_cli(["size", "configs/reference.yaml", "--no-cache"])
    assert res.exit_code == 2, res.output
    first = res.error_lines()[0]
    assert "targets.design_steering_rate" in first
    assert "comes out -3.291e+04 N*m/s; a requirement must be positive" in first


def _warnings(run_cli, path, axle="front", code=0) -> dict:
    res = run_cli(["size", path, "-f", "json"])
    assert res.exit_code == code, res.output  # a warning alone never fails without --strict
    doc = json.loads(res.stdout)
    sheet = next(a for a in doc["actuators"] if a["axle"] == axle)
    return {c["id"]: c for c in sheet["checks"] if c["id"].startswith("plausible_")}


# (id, substitutions, check id, value, limit); a spec whose required checks fail is marked
# FAILS: its exit code is 1 with or without the warning
# the rear motor no longer fits (and holds); a lever ratio of 3 fails the total stiffness check
FAILS = {"light_vehicle", "large_roll_target", "lever_ratio_slip"}
WARNED = [
    ("tiny_resistance", {"resistance: 0.204 ohm": "resistance: 1e-9 ohm"}, "plausible_resistance", 1e-9, 1e-3),
    ("many_pole_pairs", {"pole_pairs: 4": "pole_pairs: 40"}, "plausible_pole_pairs", 40, 24),
    (
        "high_bandwidth",
        {"controller_bandwidth: 5 Hz": "controller_bandwidth: 120 Hz"},
        "plausible_controller_bandwidth",
        120,
        50,
    ),
    (
        "light_vehicle",
        {"sprung_mass: 1762 kg": "sprung_mass: 250 kg", "roll_angle: 1 deg": "roll_angle: 0.1 deg"},
        "plausible_sprung_mass",
        250,
        300,
    ),
    (
        "large_roll_target",
        {"roll_angle: 1 deg": "roll_angle: 2.5 deg", "roll_angle_at: 5 m/s^2": "roll_angle_at: 5 m/s^2"},
        None,
        None,
        None,
    ),
    # a lever ratio of 3 (the usual 0.15-0.6): 2*14760*3^2 = 265680 N*m/rad, not the 49 N*m/deg of the spec
    (
        "lever_ratio_slip",
        {"transmission_ratio: 0.301": "transmission_ratio: 3.0"},
        "plausible_transmission_ratio",
        3.0,
        1.5,
    ),
    # the front actuator gives n*(eta_p*K_t*I_max - tau_b) = 200*0.73*0.15*40 = 876 N*m
    ("hold_beyond_the_actuator", {"hold_torque: 500 N*m": "hold_torque: 900 N*m"}, "plausible_hold_torque", 900, 876),
    (
        "sine_beyond_the_actuator",
        {"sine_amplitude: 130 N*m": "sine_amplitude: 1000 N*m"},
        "plausible_sine_amplitude",
        1000,
        876,
    ),
    # 2*10440 + 2*14760 = 50400 against 40000: +26 %
    (
        "roll_stiffness_split",
        {"roll_stiffness: 48380 N*m/rad": "roll_stiffness: 40000 N*m/rad"},
        "plausible_roll_stiffness_split",
        26.0,
        10.0,
    ),
    (
        "normal_use_beyond_control_range",
        {"normal_use_lateral_acceleration: 0.5 g0": "normal_use_lateral_acceleration: 6 m/s^2"},
        "plausible_normal_use",
        6.0,
        5.5,
    ),
]


def _tier(case):
    # a spec that fails its checks costs a hint search (about a second): the slow tier
    return pytest.param(*case, id=case[0], marks=pytest.mark.slow if case[0] in FAILS else ())


@pytest.mark.parametrize("name, subs, cid, value, limit", [_tier(c) for c in WARNED])
def test_implausible_spec_gets_a_warning_and_fails_only_strict(run_cli, write_config, name, subs, cid, value, limit):
    cfg = write_config(subs)
    found = _warnings(run_cli, cfg.path, code=1 if name in FAILS else 0)
    if cid is None:  # within the usual range: no warning
        assert found == {}
        return
    assert set(found) == {cid}, found
    c = found[cid]
    assert c["level"] == "warning" and c["passed"] is False
    assert c["value"] == pytest.approx(value, rel=1e-3)
    assert c["limit"] == pytest.approx(limit, rel=1e-3)
    assert run_cli(["size", cfg.path, "--strict"]).exit_code == 1


def test_reference_has_no_plausibility_warning(run_cli):
    assert _warnings(run_cli, "configs/reference.yaml", "front") == {}
    assert _warnings(run_cli, "configs/reference.yaml", "rear") == {}


def test_sexagesimal_ratio_is_refused(run_cli, write_config):
    # YAML 1.1 reads 1:20 as 1*60 + 20 = 80
    cfg = write_config({"ratio: 200": "ratio: 1:20"})
    res = run_cli(["size", cfg.path])
    assert_input_error(res, cfg.path, line=cfg.line_of("ratio: 1:20"), message="it would read as 80")
