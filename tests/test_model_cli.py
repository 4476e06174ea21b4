"""``asc simulate``: summaries, CSV time series, bad input."""

from __future__ import annotations

import json

import pytest


def test_step_json_summary(run_cli):
    res = run_cli(["simulate", "step", "--format", "json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["scenario"] == "step" and doc["axle"] == "front"
    assert 1500 < doc["torque_rate_max"] < 1650
    assert 850 < doc["torque_final"] < 950
    assert doc["cases"][0]["at_current_limit"] is True
    assert doc["units"]["torque_rate_max"] == "N*m/s"


def test_step_voltage_sweep_lists_one_value_per_voltage(run_cli):
    res = run_cli(["simulate", "step", "-V", "8", "-V", "17", "--duration", "0.4", "--format", "json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert [c["voltage"] for c in doc["cases"]] == [8.0, 17.0]
    assert len(doc["torque_rate_max"]) == 2 and doc["torque_rate_max"][0] < doc["torque_rate_max"][1]


def test_csv_has_units_and_is_byte_identical_between_runs(run_cli, tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    for out in (a, b):
        res = run_cli(["simulate", "step", "--axle", "rear", "--duration", "0.5", "-o", out])
        assert res.exit_code == 0, res.output
    assert a.read_bytes() == b.read_bytes()
    lines = a.read_text().splitlines()
    header = lines[0].split(",")
    assert header[:3] == ["voltage [V]", "t [s]", "supply_voltage [V]"]
    for col in (
        "I_uv [A]",
        "I_vw [A]",
        "I_wu [A]",
        "supply_current [A]",
        "motor_speed [rad/s]",
        "output_angle [rad]",
        "output_torque [N*m]",
        "electrical_power [W]",
    ):
        assert col in header
    assert len(lines) == 1 + 251
    assert all(len(line.split(",")) == len(header) for line in lines[1:])


def test_sine_json_has_the_45deg_frequency(run_cli):
    res = run_cli(["simulate", "sine", "--format", "json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    f45 = doc["phase_45deg_frequency"]
    f = [row["frequency"] for row in doc["sweep"]]
    lags = [row["phase_lag"] for row in doc["sweep"]]
    assert lags[-1] > 45.0 > lags[0]
    # the 45 deg frequency lies between the two sweep points whose lags bracket 45 deg (it is
    # interpolated in log frequency through them and a neighbour)
    k = next(i for i, lag in enumerate(lags) if lag > 45.0)
    assert lags[k - 1] < 45.0 < lags[k] and f[k - 1] < f45 < f[k]
    # regression golden: the model's value printed in docs/paper-reproduction.md (2.83 Hz; the
    # paper's bench gives 2.1 Hz, the gap is explained there), held to half a unit of its last digit
    assert f45 == pytest.approx(2.83, abs=0.005)
    assert doc["cases"][0]["phase_lag"] == pytest.approx(45.0, abs=1.0)


def test_hold_json_has_ratio_and_energies(run_cli):
    res = run_cli(["simulate", "hold", "--format", "json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert 0.3 < doc["holding_current_ratio"] < 0.5
    assert doc["energy"]["with_reduction"] < doc["energy"]["without_reduction"]
    assert doc["eq18_ratio"] == pytest.approx(0.73 * 0.51)


def test_table_summary_prints(run_cli):
    res = run_cli(["simulate", "hold", "--duration", "1.5"])
    assert res.exit_code == 0, res.output
    assert "holding current [A]" in res.stdout and "Eq. (18)" in res.stdout


def test_bad_config_exits_2_and_keeps_the_output(run_cli, write_config, tmp_path):
    out = tmp_path / "run.csv"
    out.write_text("keep me\n")
    spec = write_config({"hold_dt: 1 ms": "hold_dt: 1 kg"})
    res = run_cli(["simulate", "hold", spec.path, "-o", out])
    assert res.exit_code == 2
    line = spec.line_of("hold_dt: 1 kg")
    assert any(f":{line}:" in err and "simulation.hold_dt" in err for err in res.error_lines()), res.stderr
    assert "Traceback" not in res.output
    assert out.read_text() == "keep me\n"


@pytest.mark.parametrize(
    "args",
    [
        ["simulate", "step", "--dt", "-1"],
        ["simulate", "step", "--voltage", "0"],
        ["simulate", "hold", "--frequency", "2"],
        ["simulate", "sine", "--torque", "100"],
        ["simulate", "sine", "-V", "12", "-V", "14"],
        ["simulate", "wobble"],
    ],
)
def test_bad_usage_exits_2(run_cli, args):
    res = run_cli(args)
    assert res.exit_code == 2
    assert "Traceback" not in res.output
