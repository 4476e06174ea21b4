"""``asc size --format junit``: one test case per requirement row and per sheet check."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

CURRENT_LIMIT = "current_limit: 40 A"  # front actuator; the first occurrence in the reference


def _junit(run_cli, *args) -> tuple[int, ET.Element]:
    res = run_cli(["size", *args, "--format", "junit"])
    assert "Traceback" not in res.output
    return res.exit_code, ET.fromstring(res.stdout.encode("utf-8"))


def _case(root: ET.Element, classname: str, name: str) -> ET.Element:
    (case,) = [c for c in root.iter("testcase") if c.get("classname") == classname and c.get("name") == name]
    return case


def test_one_case_per_requirement_and_check_of_the_json_sheet(run_cli):
    doc = json.loads(run_cli(["size", "--format", "json"]).stdout)
    code, root = _junit(run_cli)
    assert code == 0
    expected = set()
    for a in doc["actuators"]:
        expected |= {(f"asc.size.{a['axle']}.requirement", r["id"]) for r in a["requirements"]}
        expected |= {(f"asc.size.{a['axle']}.check", c["id"]) for c in a["checks"]}
    cases = [(c.get("classname"), c.get("name")) for c in root.iter("testcase")]
    assert len(cases) == len(expected) and set(cases) == expected
    assert root.get("tests") == str(len(expected))
    # the reference's two weaker-than-computed overrides (torque, torque rate) are warnings: skipped, not failed
    assert (root.get("failures"), root.get("skipped")) == ("0", "2")
    skipped = _case(root, "asc.size.front.check", "override_torque").find("skipped")
    assert skipped is not None and skipped.get("message").startswith("warning, fails under --strict")
    torque = _case(root, "asc.size.front.requirement", "torque").findtext("system-out")
    assert torque.startswith("Torque: Min. 585 N*m (at 40 A)\ncomputed 650.9 N*m\noverride: ")


def test_strict_turns_the_warnings_into_failures(run_cli):
    code, root = _junit(run_cli, "--strict")
    assert code == 1
    assert (root.get("failures"), root.get("skipped")) == ("2", "0")
    failed = {c.get("name") for c in root.iter("testcase") if c.find("failure") is not None}
    assert failed == {"override_torque", "override_torque_rate"}


def test_a_failing_check_is_a_failure_with_its_numbers(run_cli, write_config):
    # Eq. (16) with Table 5: n*(eta_p*K_t*I_max - tau_b) = 200*(0.73*0.15 N*m/A*20 A - 0) = 438 N*m < 585 N*m
    cfg = write_config({CURRENT_LIMIT: "current_limit: 20 A"})
    code, root = _junit(run_cli, cfg.path)
    assert code == 1
    failure = _case(root, "asc.size.front.check", "torque_at_current_limit").find("failure")
    assert failure is not None
    assert failure.get("message").startswith("torque_at_current_limit (front) fails: 438 < 585 N*m")
    assert _case(root, "asc.size.rear.check", "torque_at_current_limit").find("failure") is None


def test_junit_file_is_deterministic_and_untouched_on_bad_input(run_cli, write_config, tmp_path):
    a, b = tmp_path / "a.xml", tmp_path / "b.xml"
    assert run_cli(["size", "--format", "junit", "-o", a]).exit_code == 0
    assert run_cli(["size", "--format", "junit", "-o", b]).exit_code == 0
    assert a.read_bytes() == b.read_bytes()
    bad = write_config({"sprung_mass: 1762 kg": "sprung_mass: 1762 m"})
    res = run_cli(["size", bad.path, "--format", "junit", "-o", a])
    assert res.exit_code == 2 and res.error_lines()
    assert a.read_bytes() == b.read_bytes()
