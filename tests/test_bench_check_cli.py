"""``asc check``: verdict against the sheet, output formats, exit codes and bad input."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TABLE4 = ROOT / "configs" / "bench" / "reference-table4.csv"


def _csv(tmp_path, body: str, name: str = "bench.csv") -> Path:
    p = tmp_path / name
    p.write_text(body, encoding="utf-8")
    return p


def _rows(stdout: str) -> dict:
    doc = json.loads(stdout)
    return {(r["actuator"], r["id"]): r for r in doc["requirements"]}


def test_table4_passes_the_reference_config(run_cli):
    # with the model (the default): the verdict below is the same with --no-model, which the other
    # verdict tests use to skip the transient model's gear-loss runs behind Table 4
    res = run_cli(["check", TABLE4, "--format", "json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["verdict"] == "pass"
    rows = _rows(res.stdout)
    torque = rows[("front", "torque")]
    # Table 4 against Table 2: 665 N*m against min. 585 N*m at 40 A
    assert (torque["status"], torque["required"], torque["measured"]) == ("pass", 585.0, 665.0)
    assert torque["margin"] == pytest.approx(80.0)
    assert torque["margin_pct"] == pytest.approx(100 * 80 / 585, rel=1e-9)
    rate = rows[("front", "torque_rate")]
    assert (rate["status"], rate["required"], rate["measured"]) == ("pass", 1400.0, 1595.0)
    assert rate["margin_pct"] == pytest.approx(100 * 195 / 1400, rel=1e-9)
    k = rows[("front", "total_stiffness")]
    assert k["status"] == "pass" and k["measured"] == pytest.approx(49.0) and k["unit"] == "N*m/deg"
    assert k["margin"] == pytest.approx(4.9)  # tolerance left: 4.9 - |49 - 49|
    for rid in ("diameter", "length"):
        assert rows[("front", rid)]["status"] == "not_verified"
    assert all(r["status"] == "not_verified" for (a, _), r in rows.items() if a == "rear")
    assert doc["summary"] == {"pass": 3, "fail": 0, "not_verified": 7}


def test_explicit_config_gives_the_same_verdict(run_cli):
    a = run_cli(["check", TABLE4, "--no-model", "--format", "json"])
    b = run_cli(["check", TABLE4, "--no-model", "--config", ROOT / "configs" / "reference.yaml", "--format", "json"])
    assert _rows(a.stdout) == _rows(b.stdout)


def test_strict_fails_on_unverified_requirements(run_cli):
    res = run_cli(["check", TABLE4, "--no-model", "--strict", "--format", "json"])
    assert res.exit_code == 1
    rows = _rows(res.stdout)
    assert rows[("front", "diameter")]["status"] == "fail"
    assert rows[("front", "torque")]["status"] == "pass"


def test_complete_bench_data_passes_strict(run_cli, tmp_path):
    rows = "".join(
        f"{a},{rid},{v},{u},{c}\n"
        for a in ("front", "rear")
        for rid, v, u, c in (
            ("torque", 665, "N*m", "40 A"),
            ("torque_rate", 1595, "N*m/s", "17 V"),
            ("total_stiffness", 49 if a == "front" else 18.5, "N*m/deg", ""),
            ("diameter", 101, "mm", ""),
            ("length", 288, "mm", ""),
        )
    )
    p = _csv(tmp_path, "actuator,id,value,unit,condition\n" + rows)
    res = run_cli(["check", p, "--no-model", "--strict"])
    assert res.exit_code == 0, res.output
    assert "Verdict: PASS (10 passed, 0 failed" in res.stdout


def test_a_shortfall_fails_and_names_the_requirement(run_cli, tmp_path):
    p = _csv(tmp_path, "id,value,unit,condition\ntorque,560,N*m,40 A\ntotal_stiffness,55,N*m/deg,\n")
    res = run_cli(["check", p, "--no-model", "--format", "json"])
    assert res.exit_code == 1
    rows = _rows(res.stdout)
    assert rows[("front", "torque")]["status"] == "fail"
    assert rows[("front", "torque")]["margin"] == pytest.approx(-25.0)
    k = rows[("front", "total_stiffness")]
    assert k["status"] == "fail" and k["margin"] == pytest.approx(4.9 - 6.0)
    md = run_cli(["check", p, "--no-model", "--format", "markdown"]).stdout
    assert "| front | Torque | Min. 585 N*m | at 40 A | 560 N*m | -25 N*m (-4.3 %) | ❌ fail |" in md


def test_worst_measurement_decides(run_cli, tmp_path):
    p = _csv(tmp_path, "id,value,unit,condition\ntorque,700,N*m,40 A\ntorque,580,N*m,40 A\n")
    res = run_cli(["check", p, "--no-model", "--format", "json"])
    row = _rows(res.stdout)[("front", "torque")]
    assert res.exit_code == 1 and row["measured"] == 580.0 and len(row["evidence"]) == 2


def test_conditions_must_match_the_sheet(run_cli, tmp_path):
    # at 45 A: not the sheet's 40 A, does not verify; at 35 A a pass still counts (torque grows with current)
    p = _csv(tmp_path, "id,value,unit,condition\ntorque,665,N*m,45 A\ntorque_rate,1500,N*m/s,16 V\n")
    res = run_cli(["check", p, "--no-model", "--format", "json"])
    rows = _rows(res.stdout)
    assert rows[("front", "torque")]["status"] == "not_verified"
    assert "measured at 45 A, the sheet states 40 A" in rows[("front", "torque")]["evidence"][0]["detail"]
    assert rows[("front", "torque_rate")]["status"] == "pass"
    assert "met at the lower voltage" in rows[("front", "torque_rate")]["evidence"][0]["detail"]
    p = _csv(tmp_path, "id,value,unit,condition\ntorque,500,N*m,35 A\n", name="low.csv")
    rows = _rows(run_cli(["check", p, "--no-model", "--format", "json"]).stdout)
    assert rows[("front", "torque")]["status"] == "not_verified"


def test_an_override_in_the_config_moves_the_requirement(run_cli, write_config):
    cfg = write_config({"value: 585 N*m": "value: 700 N*m"})
    res = run_cli(["check", TABLE4, "--no-model", "--config", cfg.path, "--format", "json"])
    assert res.exit_code == 1
    row = _rows(res.stdout)[("front", "torque")]
    assert (row["required"], row["status"]) == (700.0, "fail")


def test_junit_validates_with_one_case_per_requirement(run_cli):
    res = run_cli(["check", TABLE4, "--no-model", "--format", "junit"])
    assert res.exit_code == 0
    root = ET.fromstring(res.stdout.encode("utf-8"))
    cases = root.findall("./testsuite/testcase")
    assert len(cases) == 10
    assert {(c.get("classname"), c.get("name")) for c in cases} >= {
        ("asc.check.front", "torque"),
        ("asc.check.front", "torque_rate"),
        ("asc.check.rear", "length"),
    }
    assert root.get("tests") == "10" and root.get("failures") == "0" and root.get("skipped") == "7"
    strict = ET.fromstring(run_cli(["check", TABLE4, "--no-model", "--format", "junit", "--strict"]).stdout.encode())
    assert strict.get("failures") == "7" and strict.get("skipped") == "0"
    failure = strict.find("./testsuite/testcase[@name='diameter']/failure")
    assert failure is not None and "Diameter (front) not verified" in failure.get("message")


def test_junit_failure_message_names_requirement_and_numbers(run_cli, tmp_path):
    p = _csv(tmp_path, "id,value,unit,condition\ntorque,560,N*m,40 A\n")
    root = ET.fromstring(run_cli(["check", p, "--no-model", "--format", "junit"]).stdout.encode())
    failure = root.find("./testsuite/testcase[@name='torque']/failure")
    assert "Torque (front): measured 560 N*m, required Min. 585 N*m (at 40 A)" in failure.get("message")


@pytest.mark.parametrize("fmt", ["json", "markdown", "junit", "table"])
def test_output_is_deterministic_and_written_to_file(run_cli, tmp_path, fmt):
    a, b = tmp_path / "a.out", tmp_path / "b.out"
    assert run_cli(["check", TABLE4, "--no-model", "--format", fmt, "-o", a]).exit_code == 0
    assert run_cli(["check", TABLE4, "--no-model", "--format", fmt, "-o", b]).exit_code == 0
    assert a.read_bytes() == b.read_bytes() and a.stat().st_size > 100


def test_markdown_fits_a_job_summary(run_cli):
    md = run_cli(["check", TABLE4, "--no-model", "--format", "markdown"]).stdout
    assert md.startswith("## asc check: PASS")
    assert "| front | Torque rate | Min. 1400 N*m/s | at 17 V | 1595 N*m/s | +195 N*m/s (+13.9 %) | ✅ pass |" in md
    assert "**Verdict: PASS (3 passed, 0 failed, 7 not verified)**" in md


def test_bad_input_exits_2_without_traceback_and_keeps_output(run_cli, tmp_path):
    out = tmp_path / "report.json"
    out.write_text("previous", encoding="utf-8")
    p = _csv(tmp_path, "id,value,unit\ntorque,abc,N*m\ntorqe,1,N*m\n")
    res = run_cli(["check", p, "-o", out])
    assert res.exit_code == 2
    assert res.error_lines() == [
        f"error: {p}:2:8: value: expected a number, got 'abc'",
        f"error: {p}:3:1: id: unknown id 'torqe'; expected one of torque, torque_rate, total_stiffness, "
        "diameter, length",
    ]
    assert "Traceback" not in res.output
    assert out.read_text(encoding="utf-8") == "previous"


def test_problems_of_several_files_come_together(run_cli, tmp_path):
    a = _csv(tmp_path, "", name="empty.csv")
    b = _csv(tmp_path, "# test: voltage_step\n# step_voltage: 17 V\ntime [s],torque [N*m]\n0,1\n0,2\n", name="t.csv")
    res = run_cli(["check", a, b])
    assert res.exit_code == 2
    lines = res.error_lines()
    assert lines[0].startswith(f"error: {a}:1:1:") and "empty" in lines[0]
    assert lines[1].startswith(f"error: {b}:5:1: time [s]: time must increase")


def test_bad_config_and_missing_bench_file(run_cli, tmp_path, write_config):
    cfg = write_config({"sprung_mass: 1762 kg": "sprung_mass: 1762 m"})
    res = run_cli(["check", TABLE4, "--config", cfg.path])
    assert res.exit_code == 2 and f"{cfg.path}:{cfg.line_of('sprung_mass')}:" in res.stderr
    res = run_cli(["check", tmp_path / "none.csv"])
    assert res.exit_code == 2 and "no such file" in res.stderr


def test_bad_command_line_condition(run_cli, tmp_path):
    p = _csv(tmp_path, "time [s],torque [N*m]\n0,0\n1,1\n")
    res = run_cli(["check", p, "--test", "voltage_step", "--step-voltage", "17 A"])
    assert res.exit_code == 2
    assert res.error_lines()[0].startswith("error: command line: --step-voltage:")


def test_a_trace_too_noisy_to_judge_leaves_the_requirement_unverified(run_cli, tmp_path):
    import numpy as np

    rng = np.random.default_rng(0)
    t = np.linspace(0.0, 1.0, 1000)
    torque = 20.0 * (1.0 - np.exp(-np.clip(t - 0.1, 0.0, None) / 0.3)) + 8.0 * rng.standard_normal(t.size)
    rows = "\n".join(f"{a:.6f},{b:.3f}" for a, b in zip(t, torque))
    p = _csv(tmp_path, "# test: voltage_step\n# step_voltage: 17 V\ntime [s],torque [N*m]\n" + rows + "\n")
    res = run_cli(["check", p, "--format", "json", "--no-model"])
    assert res.exit_code == 0  # not verified is not a failure without --strict
    row = _rows(res.stdout)[("front", "torque_rate")]
    assert row["status"] == "not_verified"
    (ev,) = row["evidence"]
    assert ev["status"] == "unusable" and ev["detail"].startswith("too noisy")
    assert run_cli(["check", p, "--strict", "--no-model"]).exit_code == 1
