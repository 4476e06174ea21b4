"""Bad spec files: each gives exit 2, no traceback, and a message naming file, line and field."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import assert_input_error

from asc_sizing.schema.loader import MAX_NODES, InputError, Problem, load_config

ROOT = Path(__file__).resolve().parents[1]


# (id, substitutions, regex?, field path, text on the line the message must point at, message)
FIELD_CASES = [
    (
        "wrong_dimension",
        {"sprung_mass: 1762 kg": "sprung_mass: 1762 m"},
        False,
        "vehicle.sprung_mass",
        "sprung_mass: 1762 m",
        "has dimension m, expected kg",
    ),
    (
        "unknown_unit",
        {"sprung_mass: 1762 kg": "sprung_mass: 1762 stone"},
        False,
        "vehicle.sprung_mass",
        "sprung_mass: 1762 stone",
        "unknown unit 'stone'",
    ),
    (
        "gram_for_acceleration",
        {"normal_use_lateral_acceleration: 0.5 g0": "normal_use_lateral_acceleration: 0.5 g"},
        False,
        "targets.normal_use_lateral_acceleration",
        "normal_use_lateral_acceleration: 0.5 g ",
        "'g' is the gram",
    ),
    (
        "stiffness_without_angle",
        {"total: 49 N*m/deg": "total: 49 N*m"},
        False,
        "actuators.front.stiffness.total",
        "total: 49 N*m ",
        "expected kg*m^2/(s^2*rad)",
    ),
    (
        "eta_p_above_one",
        {"eta_p: 0.73": "eta_p: 1.2"},
        False,
        "actuators.front.gear.eta_p",
        "eta_p: 1.2",
        "less than or equal to 1",
    ),
    (
        "eta_p_zero",
        {"eta_p: 0.73": "eta_p: 0.0"},
        False,
        "actuators.front.gear.eta_p",
        "eta_p: 0.0",
        "greater than 0",
    ),
    (
        "eta_p_rear",  # the rear gear's line has no comment: the path must name the rear axle
        {"eta_p: 0.73\n": "eta_p: 1.5\n"},
        False,
        "actuators.rear.gear.eta_p",
        "eta_p: 1.5",
        "less than or equal to 1",
    ),
    (
        "negative_mass",
        {"sprung_mass: 1762 kg": "sprung_mass: -1762 kg"},
        False,
        "vehicle.sprung_mass",
        "sprung_mass: -1762 kg",
        "greater than 0",
    ),
    (
        "boolean_mass",
        {"sprung_mass: 1762 kg": "sprung_mass: true"},
        False,
        "vehicle.sprung_mass",
        "sprung_mass: true",
        "boolean",
    ),
    (
        "empty_mass",
        {"sprung_mass: 1762 kg": "sprung_mass:"},
        False,
        "vehicle.sprung_mass",
        "sprung_mass:",
        "expected a number",
    ),
    (
        "wheelbase_mismatch",
        {"l_f: 1.304 m": "l_f: 1.404 m"},
        False,
        "vehicle",
        "vehicle:",
        "must equal the wheelbase",
    ),
    (
        "roll_stiffness_below_overturning",
        {"roll_stiffness: 48380 N*m/rad": "roll_stiffness: 2000 N*m/rad", "44330 N*m/rad": "2000 N*m/rad"},
        False,
        "vehicle",
        "vehicle:",
        "must exceed W_s*g0*h_s",
    ),
    (
        "beta_range_reversed",
        {"beta_range: [0.5, 0.7]": "beta_range: [0.7, 0.5]"},
        False,
        "targets.beta_range",
        "beta_range: [0.7, 0.5]",
        "0 < min <= max < 1",
    ),
    (
        "beta_range_not_a_pair",
        {"beta_range: [0.5, 0.7]": "beta_range: [0.5, 0.6, 0.7]"},
        False,
        "targets.beta_range",
        "beta_range: [0.5, 0.6, 0.7]",
        None,
    ),
    (
        "beta_table_out_of_range",
        {"beta_table: [0.52, 0.6, 0.7]": "beta_table: [0.52, 1.6]"},
        False,
        "targets.beta_table",
        "beta_table: [0.52, 1.6]",
        "every beta must lie in (0, 1), got 1.6",
    ),
    (
        "control_range_before_blend",
        {"control_range_end: 5.5 m/s^2": "control_range_end: 4.5 m/s^2"},
        False,
        "targets",
        "targets:",
        "blend_start <= control_range_end",
    ),
    (
        "unknown_blend",
        {"blend: hold ": "blend: holdd "},
        False,
        "targets.blend",
        "blend: holdd",
        "'hold' or 'smooth'",
    ),
    (
        "override_without_reason",
        {r"^ +reason: .*585 N\*m at 40 A.*\n": ""},
        True,
        "actuators.front.overrides.torque.reason",
        "      torque:",
        "required field is missing",
    ),
    (
        "override_blank_reason",
        {r"^( +reason: ).*585 N\*m at 40 A.*$": r'\1"   "'},
        True,
        "actuators.front.overrides.torque.reason",
        'reason: "   "',
        "an override needs a non-empty reason",
    ),
    (
        "override_empty_reason",
        {r"^( +reason: ).*1400 N\*m/s at 17 V.*$": r'\1""'},
        True,
        "actuators.front.overrides.torque_rate.reason",
        'reason: ""',
        "at least 1 character",
    ),
    (
        "missing_required_field",
        {r"^  roll_arm: .*\n": ""},
        True,
        "vehicle.roll_arm",
        "vehicle:",
        "required field is missing",
    ),
    (
        "unknown_field_typo",
        {"cogging_torque: 0.1 N*m": "coging_torque: 0.1 N*m"},
        False,
        "actuators.front.motor.coging_torque",
        "coging_torque",
        "unknown field",
    ),
    (
        "section_not_a_mapping",
        {r"^  jerk_relation:.*\n    steering_rate: .*\n    jerk: .*$": "  jerk_relation: 5"},
        True,
        "targets.jerk_relation",
        "jerk_relation: 5",
        "expected a mapping",
    ),
    (
        "duplicate_key",
        {"  wheelbase: 2.85 m": "  wheelbase: 2.85 m\n  wheelbase: 2.9 m"},
        False,
        "vehicle.wheelbase",
        "wheelbase: 2.9 m",
        "duplicate key",
    ),
    (
        "python_tag_on_scalar",
        {"  blend: hold ": "  blend: !!python/name:os.system hold "},
        False,
        "targets.blend",
        "blend: !!python",
        "is not allowed",
    ),
    (
        "python_tag_on_list",
        {"beta_table: [0.52": "beta_table: !!python/object/apply:os.system [0.52"},
        False,
        "targets.beta_table",
        "beta_table: !!python",
        "is not allowed",
    ),
    (
        "python_tag_on_mapping",
        {"  jerk_relation:  ": "  jerk_relation: !!python/object/new:dict  "},
        False,
        "targets.jerk_relation",
        "jerk_relation: !!python",
        "is not allowed",
    ),
    (
        "custom_tag",
        {"  wheelbase: 2.85 m": "  wheelbase: !metres 2.85"},
        False,
        "vehicle.wheelbase",
        "wheelbase: !metres",
        "'!metres' is not allowed",
    ),
]


@pytest.mark.parametrize(
    "subs, regex, field, needle, message", [c[1:] for c in FIELD_CASES], ids=[c[0] for c in FIELD_CASES]
)
def test_field_error_names_file_line_and_field(run_cli, write_config, subs, regex, field, needle, message):
    cfg = write_config(subs, regex=regex)
    res = run_cli(["size", cfg.path])
    assert_input_error(res, cfg.path, line=cfg.line_of(needle), field=field, message=message)


def test_override_reason_error_points_at_the_reason_line(run_cli, write_config):
    # the blank reason is reported where it is written, with its column
    cfg = write_config({r"^( +reason: ).*585 N\*m at 40 A.*$": r'\1"   "'}, regex=True)
    line = cfg.line_of('reason: "   "')
    column = cfg.text.splitlines()[line - 1].index("reason") + 1
    first = assert_input_error(run_cli(["size", cfg.path]), cfg.path, line=line)
    assert f"{cfg.path}:{line}:{column}:" in first


def test_typo_of_a_required_field_reports_the_typo_and_the_missing_field(run_cli, write_config):
    cfg = write_config({"  wheelbase: 2.85 m": "  wheelbse: 2.85 m"})
    res = run_cli(["size", cfg.path])
    assert_input_error(res, cfg.path, count=2)
    missing, unknown = res.error_lines()
    assert f"{cfg.path}:{cfg.line_of('vehicle:')}:1: vehicle.wheelbase: required field is missing" in missing
    assert f"{cfg.path}:{cfg.line_of('wheelbse')}:3: vehicle.wheelbse: unknown field" in unknown
    assert "2 problems; nothing was written." in res.stderr


def test_several_problems_give_one_message_each_in_file_order(run_cli, write_config):
    cfg = write_config(
        {
            "sprung_mass: 1762 kg": "sprung_mass: 1762 m",
            "beta_range: [0.5, 0.7]": "beta_range: [0.7, 0.5]",
            "eta_p: 0.73": "eta_p: 1.2",
            "max_diameter: 103 mm": "max_diameter: 103 N",
            "cogging_torque: 0.1 N*m\n": "cogging_torque: 0.1 N*m\n      colour: blue\n",
        }
    )
    res = run_cli(["size", cfg.path])
    assert_input_error(res, cfg.path, count=5)
    expected = [
        (cfg.line_of("sprung_mass:"), "vehicle.sprung_mass"),
        (cfg.line_of("beta_range:"), "targets.beta_range"),
        (cfg.line_of("eta_p: 1.2"), "actuators.front.gear.eta_p"),
        (cfg.line_of("colour: blue"), "actuators.front.motor.colour"),
        (cfg.line_of("max_diameter: 103 N"), "actuators.front.packaging.max_diameter"),
    ]
    expected.sort()
    for err, (line, field) in zip(res.error_lines(), expected):
        assert f"{cfg.path}:{line}:" in err and f": {field}: " in err, err
    assert "5 problems; nothing was written." in res.stderr


# ------------------------------------------------------------------ unreadable or malformed files
def test_malformed_yaml(run_cli, write_config):
    cfg = write_config(text="vehicle: [unclosed\n")
    first = assert_input_error(run_cli(["size", cfg.path]), cfg.path, message="invalid YAML")
    assert f"{cfg.path}:2:1:" in first  # where the parser ran out of input


def test_malformed_yaml_inside_the_reference_points_near_the_culprit(run_cli, write_config):
    cfg = write_config({"  wheelbase: 2.85 m": "  wheelbase: [2.85 m"})
    res = run_cli(["size", cfg.path])
    first = assert_input_error(res, cfg.path, message="invalid YAML")
    reported = int(first.split(f"{cfg.path}:", 1)[1].split(":", 1)[0])
    assert cfg.line_of("wheelbase: [") <= reported <= cfg.line_of("wheelbase: [") + 1


def test_tab_indentation(run_cli, write_config):
    cfg = write_config(text="vehicle:\n\tsprung_mass: 1762 kg\n")
    assert_input_error(run_cli(["size", cfg.path]), cfg.path, line=2, message="invalid YAML")


@pytest.mark.parametrize("text", ["", "\n\n", "# only a comment\n"], ids=["empty", "blank", "comment"])
def test_empty_file(run_cli, write_config, text):
    cfg = write_config(text=text)
    assert_input_error(run_cli(["size", cfg.path]), cfg.path, line=1, message="the file is empty")


def test_missing_file(run_cli, tmp_path):
    path = tmp_path / "nope.yaml"
    assert_input_error(run_cli(["size", path]), path, message="no such file")


def test_directory(run_cli, tmp_path):
    assert_input_error(run_cli(["size", tmp_path]), tmp_path, message="is a directory")


def test_non_utf8_bytes_name_line_and_column(run_cli, write_config, reference_text):
    raw = reference_text.encode().replace(b"sprung_mass: 1762 kg", b"sprung_mass: 1762 \xb0kg", 1)
    cfg = write_config(text=raw)
    line = cfg.line_of("sprung_mass:")
    column = cfg.text.splitlines()[line - 1].index("\ufffd") + 1
    first = assert_input_error(run_cli(["size", cfg.path]), cfg.path, message="not UTF-8")
    assert f"{cfg.path}:{line}:{column}:" in first
    assert "0xb0" in first


def test_byte_order_mark_is_accepted(run_cli, write_config, reference_text):
    cfg = write_config(text=b"\xef\xbb\xbf" + reference_text.encode())
    assert run_cli(["size", cfg.path, "--format", "json"]).exit_code == 0


@pytest.mark.parametrize("text, kind", [("- a\n- b\n", "list"), ("just words\n", "str"), ("42\n", "int")])
def test_top_level_must_be_a_mapping(run_cli, write_config, text, kind):
    cfg = write_config(text=text)
    assert_input_error(
        run_cli(["size", cfg.path]), cfg.path, line=1, message=f"expected a mapping at the top level, got {kind}"
    )


def test_python_tag_is_not_executed(tmp_path, write_config):
    marker = tmp_path / "executed"
    cfg = write_config({"  wheelbase: 2.85 m": f'  wheelbase: !!python/object/apply:os.system ["touch {marker}"]'})
    proc = subprocess.run(
        [sys.executable, "-m", "asc_sizing", "size", str(cfg.path)], capture_output=True, text=True, cwd=ROOT
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stdout + proc.stderr
    assert f"{cfg.path}:{cfg.line_of('wheelbase:')}:" in proc.stderr
    assert "vehicle.wheelbase" in proc.stderr and "is not allowed" in proc.stderr
    assert not marker.exists()


def _alias_bomb(levels: int = 9, width: int = 9) -> str:
    lines = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(1, levels + 1):
        lines.append(f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * width)}]")
    return "\n".join(lines) + "\n"


def test_alias_bomb_fails_fast(run_cli, write_config):
    assert 9**9 > 1000 * MAX_NODES  # the fully expanded document would be far beyond the budget
    cfg = write_config(text=_alias_bomb())
    # refused by the node budget before the expansion (an expansion would hang the per-test timeout)
    res = run_cli(["size", cfg.path])
    assert_input_error(res, cfg.path, message="alias bomb")


def test_aliases_and_merge_keys_within_budget_are_expanded(write_config, reference_text):
    # the rear actuator reuses the front one through a merge key and overrides its stiffness
    head, _ = reference_text.split("  rear:\n    # ASSUMED", 1)
    head = head.replace("actuators:\n  front:\n", "actuators:\n  front: &front_actuator\n", 1)
    rear = (
        "  rear:\n    <<: *front_actuator\n    overrides: {}\n    stiffness:\n"
        "      total: 18 N*m/deg\n      tolerance: 1.8 N*m/deg\n"
    )
    cfg = write_config(text=head + rear)
    loaded, _, _ = load_config(cfg.path)
    front, rear_act = loaded.actuators.front, loaded.actuators.rear
    assert rear_act.motor == front.motor and rear_act.gear == front.gear
    assert rear_act.overrides.torque is None and front.overrides.torque is not None
    assert rear_act.stiffness.total == pytest.approx(18 * 180 / math.pi)


def test_a_key_given_twice_after_a_merge_is_still_a_duplicate(write_config):
    text = "base: &b {x: 1}\nuse:\n  <<: *b\n  x: 2\n  x: 3\n"
    cfg = write_config(text=text)
    with pytest.raises(InputError) as exc:
        load_config(cfg.path)
    (problem,) = exc.value.problems
    assert (problem.line, problem.field, problem.message) == (5, "use.x", "duplicate key")


# ------------------------------------------------------------------ -o is never clobbered
def test_failed_run_leaves_existing_output_untouched(run_cli, write_config, tmp_path):
    out = tmp_path / "out.json"
    out.write_text("sentinel\n", encoding="utf-8")
    bad = write_config({"sprung_mass: 1762 kg": "sprung_mass: 1762 m"}, name="bad.yaml")
    res = run_cli(["size", bad.path, "--format", "json", "-o", out])
    assert res.exit_code == 2
    assert out.read_text(encoding="utf-8") == "sentinel\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml", "out.json"]  # no temp file left

    res = run_cli(["size", "--format", "json", "-o", out])
    assert res.exit_code == 0
    assert res.stdout == ""
    assert out.read_text(encoding="utf-8").startswith("{\n")


def test_missing_config_does_not_create_output(run_cli, tmp_path):
    out = tmp_path / "out.json"
    assert run_cli(["size", tmp_path / "missing.yaml", "-o", out]).exit_code == 2
    assert not out.exists()


def test_unwritable_output_is_a_usage_error(run_cli, tmp_path):
    res = run_cli(["size", "-o", tmp_path / "no" / "such" / "dir" / "out.json"])
    assert res.exit_code == 2
    assert "Traceback" not in res.output
    assert "cannot write" in res.stderr


# ------------------------------------------------------------------ the loader's API
def test_load_config_reports_problems_with_positions(write_config):
    cfg = write_config({"sprung_mass: 1762 kg": "sprung_mass: 1762 m", "eta_p: 0.73": "eta_p: 1.2"})
    with pytest.raises(InputError) as exc:
        load_config(cfg.path)
    problems = exc.value.problems
    assert [(p.line, p.column, p.field) for p in problems] == [
        (cfg.line_of("sprung_mass:"), 3, "vehicle.sprung_mass"),
        (cfg.line_of("eta_p: 1.2"), 7, "actuators.front.gear.eta_p"),
    ]
    assert all(p.file == str(cfg.path) for p in problems)
    assert str(exc.value) == "\n".join(str(p) for p in problems)


def test_problem_text():
    assert str(Problem("a.yaml", 3, 7, "vehicle.l_f", "bad")) == "a.yaml:3:7: vehicle.l_f: bad"
    assert str(Problem("a.yaml", 3, None, "", "bad")) == "a.yaml:3: bad"
    assert str(Problem("a.yaml", None, None, "", "no such file")) == "a.yaml: no such file"


def test_embedded_reference_loads():
    cfg, path, raw = load_config(None)
    assert path == "embedded:reference.yaml"
    assert raw == (ROOT / "configs" / "reference.yaml").read_bytes()
    assert cfg.vehicle.sprung_mass == 1762.0
