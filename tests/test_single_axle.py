"""Front-only and rear-only systems: one actuator in the spec, the other axle passive.

The vehicle section keeps both axles (Eqs. 1-13 need both roll stiffnesses), so the present
actuator's requirement rows must equal those of the two-axle sheet exactly; only the absent
actuator's section, checks and records go.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from test_paper_numbers import DEG, hand_chain

ROOT = Path(__file__).resolve().parents[1]
REFERENCE_YAML = ROOT / "configs" / "reference.yaml"
TABLE4 = ROOT / "configs" / "bench" / "reference-table4.csv"  # records of the front actuator


def without_actuator(text: str, axle: str) -> str:
    """The reference spec's text with the ``actuators.<axle>`` block deleted (every other line kept)."""
    lines = text.splitlines(keepends=True)
    start = lines.index("actuators:\n")
    front = lines.index("  front:\n", start)
    rear = lines.index("  rear:\n", start)
    end = next(i for i in range(rear, len(lines)) if lines[i].strip() == "")  # the blank line after the block
    assert front < rear < end
    cut = (front, rear) if axle == "front" else (rear, end)
    return "".join(lines[: cut[0]] + lines[cut[1] :])


@pytest.fixture
def single(tmp_path):
    """``single("rear")`` writes the reference spec without its rear actuator and returns the path."""

    def write(absent: str) -> Path:
        path = tmp_path / f"single-{'ab'[absent == 'front']}.yaml"  # no axle name in the path
        path.write_text(without_actuator(REFERENCE_YAML.read_text(encoding="utf-8"), absent), encoding="utf-8")
        return path

    return write


def size_json(run_cli, *args) -> dict:
    res = run_cli(["size", *args, "--format", "json"])
    assert res.exit_code == 0, res.output
    return json.loads(res.stdout)


@pytest.fixture(scope="module")
def two_axle_doc():
    from conftest import invoke

    res = invoke(["size", REFERENCE_YAML, "--format", "json"])
    assert res.exit_code == 0, res.output
    return json.loads(res.stdout)


def section(doc: dict, axle: str) -> dict:
    (a,) = [a for a in doc["actuators"] if a["axle"] == axle]
    return a


@pytest.mark.parametrize("present,absent", [("front", "rear"), ("rear", "front")])
def test_single_axle_sheet_has_the_present_section_with_the_two_axle_values(
    run_cli, single, two_axle_doc, present, absent
):
    doc = size_json(run_cli, single(absent))
    assert [a["axle"] for a in doc["actuators"]] == [present]
    assert doc["verdict"] == "pass"
    got, want = section(doc, present), section(two_axle_doc, present)
    # the engine's requirement equations are untouched: every row equal to the last digit
    assert got["requirements"] == want["requirements"]
    assert got["beta_table"] == want["beta_table"]
    ids = [c["id"] for c in got["checks"]]
    assert ids == [c["id"] for c in want["checks"]]
    # the model batch of one actuator gives the same figures as the batch of both
    for c_got, c_want in zip(got["checks"], want["checks"]):
        assert c_got["value"] == pytest.approx(c_want["value"], rel=1e-9), c_got["id"]


def test_front_only_torque_requirement_by_hand(run_cli, single):
    doc = size_json(run_cli, single("rear"))
    (torque,) = [r for r in section(doc, "front")["requirements"] if r["id"] == "torque"]
    # Eqs. (1)-(13) by hand (tests/test_paper_numbers.py): m_af at 5 m/s^2, 1 deg, beta = 0.7;
    # the rear's passive roll stiffness K_phi_r is still in the chain
    assert torque["computed"] == pytest.approx(hand_chain(5.0, DEG, 0.7)["m_af"], rel=1e-9)
    assert torque["computed"] == pytest.approx(650.9, abs=0.05)  # docs/paper-reproduction.md
    assert torque["value"] == 585.0  # Table 2's override


def test_front_only_renderers_show_the_front_only(run_cli, single):
    spec = single("rear")
    table = run_cli(["size", spec])
    assert table.exit_code == 0, table.output
    assert "Front actuator" in table.stdout and "Rear actuator" not in table.stdout
    md = run_cli(["size", spec, "--format", "markdown"])
    assert md.exit_code == 0 and "ront" in md.stdout and "Rear" not in md.stdout and "rear" not in md.stdout
    junit = run_cli(["size", spec, "--format", "junit"])
    assert junit.exit_code == 0 and "front" in junit.stdout and "rear" not in junit.stdout


def test_no_actuator_is_exit_2_at_the_actuators_line(run_cli, tmp_path):
    lines = REFERENCE_YAML.read_text(encoding="utf-8").splitlines(keepends=True)
    start = lines.index("actuators:\n")
    end = next(i for i in range(start + 1, len(lines)) if lines[i].strip() == "")
    text = "".join(lines[:start] + ["actuators: {}\n"] + lines[end:])
    path = tmp_path / "none.yaml"
    path.write_text(text, encoding="utf-8")
    line = start + 1
    res = run_cli(["size", path])
    assert res.exit_code == 2
    assert res.error_lines() == [f"error: {path}:{line}:1: actuators: give at least one actuator: front, rear or both"]


def test_bench_record_of_an_absent_actuator_is_exit_2(run_cli, single):
    spec = single("front")  # Table 4 is the front actuator's
    res = run_cli(["check", TABLE4, "--config", spec])
    assert res.exit_code == 2, res.output
    lines = res.error_lines()
    assert lines and all(f"{TABLE4}:" in x and "actuator: front:" in x for x in lines)
    assert "the spec has no front actuator (only rear)" in lines[0]
    ok = run_cli(["check", TABLE4, "--config", single("rear")])
    assert ok.exit_code == 0, ok.output


def test_diff_reports_the_removed_rear_actuator(run_cli, single):
    res = run_cli(["diff", REFERENCE_YAML, single("rear"), "--format", "json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    rear = [r for r in doc["requirements"] if r["actuator"] == "rear"]
    assert {r["id"] for r in rear} == {"torque", "torque_rate", "total_stiffness", "diameter", "length"}
    assert all(r["direction"] == "removed" and r["what"] == ["actuator"] and r["new"] is None for r in rear)
    front = [r for r in doc["requirements"] if r["actuator"] == "front"]
    assert front and all(r["direction"] == "unchanged" for r in front)
    back = json.loads(run_cli(["diff", single("rear"), REFERENCE_YAML, "--format", "json"]).stdout)
    assert {r["direction"] for r in back["requirements"] if r["actuator"] == "rear"} == {"added"}


@pytest.mark.parametrize("command", [["simulate", "step"], ["motor"]])
def test_axle_option_naming_the_absent_actuator_is_exit_2(run_cli, single, command):
    spec = single("rear")
    res = run_cli([*command, spec, "--axle", "rear"])
    assert res.exit_code == 2
    assert res.error_lines() and "--axle rear: the spec has no rear actuator (only front)" in res.error_lines()[0]


def test_motor_defaults_to_the_only_actuator(run_cli, single):
    res = run_cli(["motor", single("front"), "--format", "json"])
    assert res.exit_code == 0, res.output  # the reference rear motor fits its housing
    assert json.loads(res.stdout)["axle"] == "rear"


def test_design_paths_under_an_absent_actuator_are_exit_2(run_cli, single):
    res = run_cli(["explore", single("rear"), "--vary", "actuators.rear.gear.ratio=120:300"])
    assert res.exit_code == 2
    assert "actuators.rear is not set in the spec" in res.stderr


def test_drive_refuses_a_single_axle_spec(run_cli, single):
    res = run_cli(["drive", "--manoeuvre", "iso4138", "--config", single("rear")])
    assert res.exit_code == 2
    assert "asc drive needs both actuators" in res.stderr


def test_passive_axle_vehicle_values_are_still_judged(run_cli, tmp_path):
    text = without_actuator(REFERENCE_YAML.read_text(encoding="utf-8"), "rear")
    assert text.count("track: 1.546 m") == 1  # the rear track of the vehicle section
    path = tmp_path / "single.yaml"
    path.write_text(text.replace("track: 1.546 m", "track: 2.8 m"), encoding="utf-8")
    doc = size_json(run_cli, path)
    (c,) = [c for c in section(doc, "front")["checks"] if c["id"] == "plausible_rear_track"]
    assert (c["passed"], c["value"], c["limit"], c["level"]) == (False, 2.8, 2.6, "warning")
    assert not [c for c in section(doc, "front")["checks"] if c["id"] == "plausible_track"]  # the front's 1.536 m


def test_tolerance_path_under_an_absent_actuator_is_exit_2(run_cli, tmp_path):
    text = without_actuator(REFERENCE_YAML.read_text(encoding="utf-8"), "rear")
    text += "tolerances:\n  actuators.rear.gear.eta_p: {distribution: normal, sd: 2 %}\n"
    path = tmp_path / "single.yaml"
    path.write_text(text, encoding="utf-8")
    line = text.splitlines().index("tolerances:") + 1
    res = run_cli(["tolerance", path])
    assert res.exit_code == 2
    assert res.error_lines() == [
        f"error: {path}:{line}:1: tolerances: actuators.rear.gear.eta_p: actuators.rear is not set in the spec"
    ]


@pytest.mark.slow  # every figure of an axle drawn (the default tier draws every kind once, in the report)
def test_figures_of_a_front_only_spec(run_cli, single, tmp_path):
    pytest.importorskip("matplotlib")
    from conftest import DRIVE_FIGURES, REPORT_FIGURES, one_cpu

    out = tmp_path / "figs"
    with one_cpu():
        res = run_cli(["figures", single("rear"), "-o", out])
    assert res.exit_code == 0, res.output
    # the vehicle in the loop needs both actuators: no Figs. 22-24 for a front-only system
    expected = [f for f in REPORT_FIGURES if not f.endswith("-rear") and f not in DRIVE_FIGURES]
    assert sorted(p.stem for p in out.iterdir()) == sorted(expected)


def test_record_without_actuator_is_the_only_actuators(run_cli, single, tmp_path):
    text = TABLE4.read_text(encoding="utf-8")
    assert "# actuator: front\n" in text
    unstated = tmp_path / "table4.csv"
    unstated.write_text(text.replace("# actuator: front\n", ""), encoding="utf-8")
    res = run_cli(["check", unstated, "--config", single("front"), "--format", "json", "--no-model"])
    # exit 1: the front actuator's 49 N*m/deg is not the rear's 18 N*m/deg (the rest of Table 4 passes)
    assert res.exit_code == 1, res.output
    rows = json.loads(res.stdout)["requirements"]
    assert rows and {r["actuator"] for r in rows} == {"rear"}
    (torque,) = [r for r in rows if r["id"] == "torque"]
    assert torque["measured"] == 665.0 and torque["status"] == "pass"  # Table 4's row, the rear's sheet
    (stiffness,) = [r for r in rows if r["id"] == "total_stiffness"]
    assert stiffness["measured"] == 49.0 and stiffness["status"] == "fail"
