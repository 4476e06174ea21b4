"""``asc motor``: formats, exit codes, bad input, plots."""

from __future__ import annotations

import json
import sys

import pytest


def test_default_run_prints_table_selection_and_arc(run_cli):
    r = run_cli(["motor"])
    assert r.exit_code == 0, r.output
    for text in ("12/8", "6/4", "24/16", "Selected:", "Magnet arc (12/8", "Verdict: PASS"):
        assert text in r.stdout


def test_json_is_deterministic_and_complete(run_cli, tmp_path):
    out = tmp_path / "motor.json"
    a = run_cli(["motor", "--format", "json"])
    b = run_cli(["motor", "-f", "json", "-o", out])  # the same study again, written to a file
    assert a.exit_code == b.exit_code == 0 and b.stdout == ""
    assert out.read_text(encoding="utf-8") == a.stdout  # deterministic
    doc = json.loads(a.stdout)
    assert [c["slots"] for c in doc["candidates"]] == [6, 9, 12, 15, 18, 21, 24]
    assert sum(c["selected"] for c in doc["candidates"]) == 1
    sel = next(c for c in doc["candidates"] if c["selected"])
    assert doc["selection"]["slots"] == sel["slots"]
    assert doc["requirement"]["motor_torque_nm"] == pytest.approx(585 / 146, rel=1e-9)
    arc = doc["magnet_arc"]
    assert arc["poles"] == 8 and arc["stated_arc"]["arc_deg"] == pytest.approx(32.25)
    assert len(arc["sweep"]["arc_deg"]) == len(arc["sweep"]["peak_cogging_nm"])
    assert doc["inertia_change_6_to_8_poles"] < 0


def test_markdown_and_other_axle_and_study_poles(run_cli):
    r = run_cli(["motor", "--format", "markdown", "--axle", "rear", "--poles", "6"])
    assert r.exit_code == 0, r.output
    assert r.stdout.startswith("# Motor study — rear actuator")
    assert "Magnet arc (9/6" in r.stdout


def test_no_fitting_candidate_exits_1(run_cli, write_config):
    cfg = write_config({"      max_diameter: 103 mm": "      max_diameter: 70 mm"})
    r = run_cli(["motor", cfg.path, "-f", "json"])
    assert r.exit_code == 1
    doc = json.loads(r.stdout)
    assert doc["verdict"] == "fail" and doc["selection"] is None


def test_bad_motor_design_value_names_file_line_and_field(run_cli, write_config, tmp_path):
    cfg = write_config({"      fill_factor: 0.55 ": "      fill_factor: 1.5  "})
    out = tmp_path / "keep.txt"
    out.write_text("old", encoding="utf-8")
    r = run_cli(["motor", cfg.path, "-o", out])
    assert r.exit_code == 2
    (line,) = r.error_lines()
    assert f"{cfg.path}:{cfg.line_of('fill_factor: 1.5')}:" in line
    assert "actuators.front.motor_design.fill_factor" in line
    assert out.read_text(encoding="utf-8") == "old"  # a failed run never clobbers -o
    assert "Traceback" not in r.output


def test_wrong_unit_in_motor_design(run_cli, write_config):
    cfg = write_config({"      stack_length: 40 mm": "      stack_length: 40 N*m"})
    r = run_cli(["motor", cfg.path])
    assert r.exit_code == 2
    (line,) = r.error_lines()
    assert "actuators.front.motor_design.stack_length" in line and f":{cfg.line_of('stack_length: 40 N*m')}:" in line


def test_odd_candidate_pole_count_is_rejected(run_cli, write_config):
    cfg = write_config({"candidate_poles: [4, 6, 8,": "candidate_poles: [5, 6, 8,"})
    r = run_cli(["motor", cfg.path])
    assert r.exit_code == 2
    assert "even number" in r.stderr


@pytest.mark.parametrize("args", [["--poles", "7"], ["--plot", "figure.jpg"]])
def test_usage_errors_exit_2(run_cli, args):
    r = run_cli(["motor", *args])
    assert r.exit_code == 2
    assert r.error_lines()


def test_plot_without_matplotlib_is_a_clear_error(run_cli, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # makes ``import matplotlib`` fail
    r = run_cli(["motor", "--plot", tmp_path / "f.png"])
    assert r.exit_code == 2
    assert "matplotlib" in r.stderr
    assert not (tmp_path / "f.png").exists()


def test_plot_writes_a_figure(run_cli, tmp_path):
    pytest.importorskip("matplotlib")
    from conftest import svg_texts

    svg = tmp_path / "motor.svg"
    r = run_cli(["motor", "--plot", svg, "-f", "json"])
    assert r.exit_code == 0, r.output
    text = svg.read_text(encoding="utf-8")
    assert text.lstrip().startswith("<?xml")
    drawn = svg_texts(text)
    # Fig. 12 (core diameter against slots) and Fig. 13 (cogging against magnet arc), with units,
    # the stated arc of the JSON marked
    for label in (
        "Core diameter and number of slots (Fig. 12)",
        "stator core outer diameter [mm]",
        "Magnet arc and cogging torque, 12/8 (Fig. 13)",
        "magnet arc [deg]",
        r"peak cogging torque $\tau_{cog}$ [N·m]",
    ):
        assert label in drawn, label
    arc = json.loads(r.stdout)["magnet_arc"]["stated_arc"]["arc_deg"]
    assert f"stated {arc:g} deg" in drawn


def test_two_pole_spec_motor_gets_no_arc_study(run_cli, write_config):
    cfg = write_config({"      pole_pairs: 4                   # p (12 slots / 8 poles)": "      pole_pairs: 1"})
    r = run_cli(["motor", cfg.path, "-f", "json"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["magnet_arc"] is None and "at least 4 poles" in doc["notes"][0]


@pytest.mark.slow  # a fresh process running the whole motor study (about 1 s of CPU)
def test_motor_runs_no_transient_simulation():
    """``asc motor`` reads the torque row from the engine alone: the transient model is never imported."""
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from asc_sizing.cli import app\n"
        "try:\n"
        "    app(['motor', '-f', 'json'])\n"
        "except SystemExit as e:\n"
        "    assert e.code == 0, e.code\n"
        "loaded = [m for m in sys.modules if m.startswith('asc_sizing.model.')]\n"
        "loaded = sorted(m for m in loaded if m != 'asc_sizing.schema.simulation')\n"
        "print(loaded, file=sys.stderr)\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.strip() == "[]"
