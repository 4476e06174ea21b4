"""``asc diff``: requirement changes between two specs, and the CI gate on bench coverage."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "configs" / "reference.yaml"
TABLE4 = ROOT / "configs" / "bench" / "reference-table4.csv"
TORQUE_OVERRIDE = "value: 585 N*m"


def _changes(stdout: str) -> dict:
    doc = json.loads(stdout)
    return {(c["actuator"], c["id"]): c for c in doc["requirements"]}


def test_identical_specs_pass(run_cli):
    res = run_cli(["diff", REFERENCE, REFERENCE, "--bench", TABLE4, "--format", "json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["verdict"] == "pass" and doc["reasons"] == [] and doc["check_changes"] == []
    assert not any(c["changed"] for c in doc["requirements"])


def test_tightened_beyond_the_evidence_fails_and_names_the_requirement(run_cli, write_config):
    new = write_config({TORQUE_OVERRIDE: "value: 700 N*m"})
    res = run_cli(["diff", REFERENCE, new.path, "--bench", TABLE4])
    assert res.exit_code == 1
    assert "Torque (front) tightened min. 585 N*m at 40 A -> min. 700 N*m at 40 A" in res.stdout
    assert "the bench evidence no longer covers it" in res.stdout
    doc = json.loads(run_cli(["diff", REFERENCE, new.path, "--bench", TABLE4, "-f", "json"]).stdout)
    ch = _changes(json.dumps(doc))[("front", "torque")]
    assert ch["direction"] == "tightened" and ch["what"] == ["value"]
    assert (ch["old"]["value"], ch["new"]["value"], ch["delta"]) == (585.0, 700.0, 115.0)
    assert ch["delta_pct"] == pytest.approx(100 * 115 / 585, rel=1e-9)
    assert ch["bench_old"]["status"] == "pass" and ch["bench_new"]["status"] == "fail"
    assert ch["bench_new"]["margin"] == pytest.approx(-35.0)
    assert len(doc["reasons"]) == 1 and doc["reasons"][0].startswith("Torque (front) tightened")
    # the override leaves the sheet: its warning check goes away
    assert {"actuator": "front", "id": "override_torque", "old": "warn", "new": "absent"}.items() <= {
        k: v for k, v in doc["check_changes"][0].items() if k != "detail"
    }.items()


def test_tightened_within_the_evidence_passes(run_cli, write_config):
    new = write_config({TORQUE_OVERRIDE: "value: 600 N*m"})
    res = run_cli(["diff", REFERENCE, new.path, "--bench", TABLE4, "-f", "json"])
    assert res.exit_code == 0, res.output
    ch = _changes(res.stdout)[("front", "torque")]
    assert ch["direction"] == "tightened" and ch["bench_new"]["status"] == "pass"
    assert ch["bench_new"]["margin"] == pytest.approx(65.0)


def test_tightening_without_bench_data_is_listed_and_fails_only_strict(run_cli, write_config):
    new = write_config({TORQUE_OVERRIDE: "value: 700 N*m"})
    res = run_cli(["diff", REFERENCE, new.path, "-f", "markdown"])
    assert res.exit_code == 0
    assert "| tightened | not assessed (no --bench) |" in res.stdout
    # strict also fails the reference's weaker-than-computed torque-rate override, so compare that
    # the tightened torque is among the reasons
    doc = json.loads(run_cli(["diff", REFERENCE, new.path, "--strict", "-f", "json"]).stdout)
    assert any(r.startswith("Torque (front) tightened") and "--bench" in r for r in doc["reasons"])


def test_loosened_requirement_passes(run_cli, write_config):
    new = write_config({"max_length: 290 mm": "max_length: 300 mm"})
    res = run_cli(["diff", REFERENCE, new.path, "--bench", TABLE4, "-f", "json"])
    assert res.exit_code == 0
    ch = _changes(res.stdout)[("front", "length")]
    assert (ch["direction"], ch["old"]["value"], ch["new"]["value"]) == ("loosened", 290.0, 300.0)
    assert _changes(res.stdout)[("rear", "length")]["changed"] is False


@pytest.mark.slow  # two failing sheets with their hint searches (about 1.5 s of CPU)
def test_stiffness_band_narrowing_is_a_tightening(run_cli, write_config):
    new = write_config({"tolerance: 4.9 N*m/deg": "tolerance: 3 N*m/deg"})
    res = run_cli(["diff", REFERENCE, new.path, "--bench", TABLE4, "-f", "json"])
    ch = _changes(res.stdout)[("front", "total_stiffness")]
    assert (ch["direction"], ch["what"]) == ("tightened", ["tolerance"])
    assert ch["bench_new"]["margin"] == pytest.approx(3.0)
    assert res.exit_code == 0  # 49 N*m/deg measured is still inside 49 +/- 3
    # +/- 2 N*m/deg: the bench still covers it, but the derived 46.68 N*m/deg falls outside the band
    new = write_config({"tolerance: 4.9 N*m/deg": "tolerance: 2 N*m/deg"}, name="narrow.yaml")
    doc = json.loads(run_cli(["diff", REFERENCE, new.path, "--bench", TABLE4, "-f", "json"]).stdout)
    assert doc["verdict"] == "fail"
    assert [r.split(":")[0] for r in doc["reasons"]] == ["the new spec fails check total_stiffness_consistency (front)"]


def test_changed_test_condition_uncovers_the_evidence(run_cli, write_config):
    # the torque requirement moves to 35 A: Table 4 measured it at 40 A, which no longer verifies it
    new = write_config({"current_limit: 40 A": "current_limit: 35 A"})
    res = run_cli(["diff", REFERENCE, new.path, "--bench", TABLE4, "-f", "json"])
    doc = json.loads(res.stdout)
    ch = _changes(res.stdout)[("front", "torque")]
    assert ch["what"] == ["condition"] and ch["direction"] == "tightened"
    assert ch["bench_old"]["status"] == "pass" and ch["bench_new"]["status"] == "not_verified"
    assert "measured at 40 A, the sheet states 35 A" in ch["bench_new"]["detail"]
    assert res.exit_code == 1
    assert any("covered the old requirement but not the new one" in r for r in doc["reasons"])


def test_new_spec_failing_its_checks_fails_the_gate(run_cli, write_config):
    # at 20 A the motor and gear deliver n*eta_p*K_t*I = 438 N*m < 585 N*m: the sheet itself fails
    new = write_config({"current_limit: 40 A": "current_limit: 20 A"})
    res = run_cli(["diff", REFERENCE, new.path, "-f", "json"])
    assert res.exit_code == 1
    doc = json.loads(res.stdout)
    assert any(r.startswith("the new spec fails check torque_at_current_limit (front)") for r in doc["reasons"])
    assert {"actuator": "front", "id": "torque_at_current_limit", "old": "pass", "new": "fail"}.items() <= next(
        k for k in doc["check_changes"] if k["id"] == "torque_at_current_limit"
    ).items()


def test_diff_junit_and_markdown(run_cli, write_config):
    new = write_config({TORQUE_OVERRIDE: "value: 700 N*m"})
    res = run_cli(["diff", REFERENCE, new.path, "--bench", TABLE4, "-f", "junit"])
    assert res.exit_code == 1
    root = ET.fromstring(res.stdout.encode())
    cases = root.findall("./testsuite/testcase")
    assert len(cases) == 12  # 5 requirements + the sheet's checks, per actuator
    failure = root.find("./testsuite/testcase[@name='torque']/failure")
    assert failure.get("message").startswith("Torque (front) tightened")
    md = run_cli(["diff", REFERENCE, new.path, "--bench", TABLE4, "-f", "markdown"]).stdout
    assert md.startswith("## asc diff: FAIL")
    assert "| front | Torque | min. 585 N*m at 40 A | min. 700 N*m at 40 A | +115 N*m (+19.7 %) | tightened |" in md


def _git(repo: Path, *args: str) -> None:
    env = {
        **os.environ,
        "GIT_AUTHOR_NAME": "t",
        "GIT_AUTHOR_EMAIL": "t@example.org",
        "GIT_COMMITTER_NAME": "t",
        "GIT_COMMITTER_EMAIL": "t@example.org",
    }
    subprocess.run(["git", *args], cwd=repo, check=True, capture_output=True, env=env)


@pytest.mark.skipif(shutil.which("git") is None, reason="git is not installed")
def test_rev_path_is_read_through_git(run_cli, tmp_path, monkeypatch):
    repo = tmp_path / "repo"
    (repo / "configs").mkdir(parents=True)
    spec = repo / "configs" / "spec.yaml"
    text = REFERENCE.read_text(encoding="utf-8")
    spec.write_text(text, encoding="utf-8")
    _git(repo, "init", "-q")
    _git(repo, "add", "configs/spec.yaml")
    _git(repo, "commit", "-q", "-m", "spec")
    spec.write_text(text.replace(TORQUE_OVERRIDE, "value: 700 N*m"), encoding="utf-8")
    monkeypatch.chdir(repo)
    res = run_cli(["diff", "HEAD:configs/spec.yaml", "configs/spec.yaml", "--bench", TABLE4, "-f", "json"])
    assert res.exit_code == 1, res.output
    doc = json.loads(res.stdout)
    assert doc["base"]["path"] == "HEAD:configs/spec.yaml"
    assert _changes(res.stdout)[("front", "torque")]["direction"] == "tightened"

    res = run_cli(["diff", "nosuchrev:configs/spec.yaml", "configs/spec.yaml"])
    assert res.exit_code == 2
    assert res.error_lines()[0].startswith("error: nosuchrev:configs/spec.yaml: git cannot read it:")

    # an invalid spec in the revision is reported against REV:path, with its line
    spec.write_text(text.replace("sprung_mass: 1762 kg", "sprung_mass: 1762 m"), encoding="utf-8")
    _git(repo, "commit", "-q", "-am", "bad")
    res = run_cli(["diff", "HEAD:configs/spec.yaml", REFERENCE])
    assert res.exit_code == 2
    line = text.splitlines().index(next(ln for ln in text.splitlines() if "sprung_mass:" in ln)) + 1
    assert res.error_lines()[0].startswith(f"error: HEAD:configs/spec.yaml:{line}:")
    assert "Traceback" not in res.output
