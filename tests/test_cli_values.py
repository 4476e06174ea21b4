"""Command-line values are checked: enum choices, quantities with the spec's syntax, and a
disagreement between the command line and a file is an error."""

from __future__ import annotations

import json

import pytest

TABLE4 = "configs/bench/reference-table4.csv"  # states `# actuator: front` on line 3


def test_actuator_disagreeing_with_the_file_is_an_error(run_cli):
    res = run_cli(["check", TABLE4, "--actuator", "rear"])
    assert res.exit_code == 2, res.output
    assert res.error_lines()[0].startswith(f"error: {TABLE4}:3:")
    assert "the file says 'front', the command line --actuator 'rear'" in res.stderr


def test_actuator_agreeing_with_the_file_is_fine(run_cli):
    assert run_cli(["check", TABLE4, "--actuator", "front"]).exit_code == 0


@pytest.mark.parametrize(
    "args, message",
    [
        (["--actuator", "middle"], "middle"),
        (["--test", "banana"], "'banana' is not one of"),  # a choice: the help lists the test kinds
        (["--step-voltage", "banana"], "--step-voltage: expected a number"),
        (["--step-voltage", "17 A"], "--step-voltage: '17 A' has dimension A, expected"),
        (["--current-limit", "-40 A"], "command line: --current-limit: must be positive"),
        (["--frequency", "1e999 Hz"], "--frequency: 1e999 is too large"),
        (["--amplitude", ".inf"], "--amplitude"),
    ],
)
def test_bad_check_option_is_a_usage_error(run_cli, args, message):
    res = run_cli(["check", TABLE4, *args])
    assert res.exit_code == 2, res.output
    assert message in res.stderr
    assert "Traceback" not in res.output


@pytest.mark.parametrize("text", ["17", "17V", "17 V", "17000 mV"])
def test_simulate_takes_the_spec_quantity_syntax(run_cli, text):
    res = run_cli(["simulate", "step", "-V", text, "-f", "json"])
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["cases"][0]["voltage"] == pytest.approx(17.0, rel=1e-12)


def test_simulate_quantities_agree_across_spellings(run_cli):
    a = run_cli(["simulate", "hold", "--torque", "500", "--dt", "0.002", "-f", "json"])
    b = run_cli(["simulate", "hold", "--torque", "500 N*m", "--dt", "2 ms", "-f", "json"])
    assert a.exit_code == b.exit_code == 0
    strip = lambda doc: {k: v for k, v in json.loads(doc).items() if k != "config"}  # noqa: E731
    assert strip(a.stdout) == strip(b.stdout)


@pytest.mark.parametrize(
    "args, message",
    [
        (["step", "-V", "banana"], "--voltage: expected a number"),
        (["step", "-V", "17 A"], "--voltage: '17 A' has dimension A"),
        (["step", "--dt", "0"], "command line: --dt: must be positive"),
        (["sine", "--frequency", "-2 Hz"], "command line: --frequency: must be positive"),
        (["hold", "--torque", ".nan"], "--torque"),
    ],
)
def test_bad_simulate_option_is_a_usage_error(run_cli, args, message):
    res = run_cli(["simulate", *args])
    assert res.exit_code == 2, res.output
    assert message in res.stderr


def test_unknown_axle_is_an_error_not_the_rear():
    from asc_sizing.schema.loader import load_config

    cfg, _, _ = load_config(None)
    assert cfg.vehicle.axle("rear") is cfg.vehicle.rear
    with pytest.raises(ValueError, match="unknown axle 'middle'"):
        cfg.vehicle.axle("middle")
    with pytest.raises(ValueError, match="unknown axle 'Front'"):
        cfg.actuator("Front")


@pytest.mark.parametrize(
    "args",
    [["size"], ["check", TABLE4], ["motor"], ["simulate", "hold"], ["simulate", "step"], ["simulate", "sine"]],
)
def test_every_json_output_names_the_tool_and_the_config(run_cli, args):
    import hashlib
    from pathlib import Path

    res = run_cli([*args, "-f", "json"])
    assert res.exit_code == 0, res.output  # the embedded reference passes every command
    doc = json.loads(res.stdout)
    assert doc["tool"]["name"] == "asc-sizing" and doc["tool"]["version"]
    embedded = Path(__file__).resolve().parents[1] / "asc_sizing" / "data" / "reference.yaml"
    assert doc["config"] == {
        "path": "embedded:reference.yaml",
        "sha256": hashlib.sha256(embedded.read_bytes()).hexdigest(),
    }


def test_quiet_prints_nothing_and_keeps_the_exit_code(run_cli, write_config, tmp_path):
    assert run_cli(["-q", "size"]).stdout == ""
    failing = write_config({"current_limit: 40 A": "current_limit: 20 A"})
    res = run_cli(["--quiet", "size", failing.path, "-o", tmp_path / "sheet.json"])
    assert res.exit_code == 1 and res.stdout == "" and res.stderr == ""
    assert json.loads((tmp_path / "sheet.json").read_text())["verdict"] == "fail"
    assert run_cli(["-q", "simulate", "step", "-f", "json"]).stdout == ""


def test_verbose_names_the_files_written(run_cli, tmp_path):
    out = tmp_path / "sheet.json"
    res = run_cli(["-v", "size", "-o", out])
    assert res.exit_code == 0 and f"wrote {out}" in res.stderr


def test_quiet_and_verbose_exclude_each_other(run_cli):
    assert run_cli(["-q", "-v", "size"]).exit_code == 2


@pytest.mark.parametrize("command", ["size", "check", "diff", "motor", "simulate", "schema"])
def test_help_metavars_are_readable(run_cli, command):
    res = run_cli([command, "--help"])
    assert res.exit_code == 0
    for unreadable in ("<bool>", "<path>", "<list[", "{bench}", "<str>"):
        assert unreadable not in res.stdout, unreadable


def test_the_test_choices_are_the_readers_test_kinds():
    from asc_sizing.bench.channels import TESTS
    from asc_sizing.cli.check import TestKind

    assert tuple(t.value for t in TestKind) == tuple(TESTS)
