"""``asc size`` and ``asc schema`` end to end: exit codes, the JSON contract, determinism, formats."""

from __future__ import annotations

import hashlib
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from asc_sizing import __version__

ROOT = Path(__file__).resolve().parents[1]
REFERENCE_YAML = ROOT / "configs" / "reference.yaml"
EMBEDDED_YAML = ROOT / "asc_sizing" / "data" / "reference.yaml"


def size_json(run_cli, *args) -> tuple[int, dict, str]:
    res = run_cli(["size", *args, "--format", "json"])
    assert "Traceback" not in res.output
    return res.exit_code, json.loads(res.stdout), res.stdout


def check(doc: dict, axle: str, check_id: str) -> dict | None:
    (act,) = [a for a in doc["actuators"] if a["axle"] == axle]
    hits = [c for c in act["checks"] if c["id"] == check_id]
    return hits[0] if hits else None


def requirement(doc: dict, axle: str, rid: str) -> dict:
    (act,) = [a for a in doc["actuators"] if a["axle"] == axle]
    (req,) = [r for r in act["requirements"] if r["id"] == rid]
    return req


# ------------------------------------------------------------------ reference run
def test_reference_passes_with_table_output(run_cli):
    res = run_cli(["size"])
    assert res.exit_code == 0, res.output
    assert res.stderr == ""
    for text in ("Front actuator", "Rear actuator", "Torque rate", "Total stiffness", "Verdict: PASS"):
        assert text in res.stdout


def test_json_follows_the_contract(run_cli):
    code, doc, _ = size_json(run_cli)
    assert code == 0
    assert doc["tool"] == {"name": "asc-sizing", "version": __version__}
    assert doc["config"]["path"] == "embedded:reference.yaml"
    assert doc["config"]["sha256"] == hashlib.sha256(EMBEDDED_YAML.read_bytes()).hexdigest()
    assert doc["verdict"] == "pass"
    assert [a["axle"] for a in doc["actuators"]] == ["front", "rear"]
    req_keys = {"id", "label", "kind", "computed", "value", "unit", "condition", "source", "override"}
    check_keys = {
        "id",
        "passed",
        "value",
        "limit",
        "unit",
        "level",
        "op",
        "eq",
        "expression",
        "terms",
        "notes",
        "detail",
    }
    for act in doc["actuators"]:
        assert {"axle", "requirements", "checks"} <= act.keys()
        ids = [r["id"] for r in act["requirements"]]
        assert ids == ["torque", "torque_rate", "total_stiffness", "diameter", "length"]
        units = {r["id"]: r["unit"] for r in act["requirements"]}
        assert units == {
            "torque": "N*m",
            "torque_rate": "N*m/s",
            "total_stiffness": "N*m/deg",
            "diameter": "mm",
            "length": "mm",
        }
        for r in act["requirements"]:
            assert req_keys <= r.keys(), r["id"]
            assert r["kind"] in ("min", "max", "nominal")
            assert isinstance(r["value"], float)
            assert r["computed"] is None or isinstance(r["computed"], float)
            assert isinstance(r["label"], str) and isinstance(r["condition"], str) and r["source"]
            assert r["override"] is None or (set(r["override"]) == {"value", "reason"} and r["override"]["reason"])
        for c in act["checks"]:
            assert check_keys <= c.keys(), c["id"]
            assert c["passed"] in (True, False, None)
            assert c["value"] is None or isinstance(c["value"], float)
            assert c["limit"] is None or isinstance(c["limit"], float)
            assert isinstance(c["unit"], str) and c["detail"]
            for t in c["terms"]:
                assert set(t) == {"name", "symbol", "value", "unit"} and isinstance(t["unit"], str)
        assert len({c["id"] for c in act["checks"]}) == len(act["checks"])


def test_json_values_of_the_reference(run_cli):
    _, doc, _ = size_json(run_cli)
    front_torque = requirement(doc, "front", "torque")
    assert front_torque["value"] == 585.0  # the override of Table 2
    assert front_torque["override"]["value"] == 585.0
    assert front_torque["computed"] > front_torque["value"]
    assert requirement(doc, "front", "diameter")["value"] == pytest.approx(103.0)
    assert requirement(doc, "front", "length")["value"] == pytest.approx(290.0)
    assert requirement(doc, "front", "total_stiffness")["value"] == pytest.approx(49.0)
    assert requirement(doc, "rear", "torque")["override"] is None
    warn = check(doc, "front", "override_torque")
    assert warn["passed"] is False and warn.get("level") == "warning"
    assert check(doc, "rear", "override_torque") is None


def test_json_floats_are_rounded_to_ten_significant_digits(run_cli):
    _, doc, _ = size_json(run_cli)

    def floats(node):
        if isinstance(node, float):
            yield node
        elif isinstance(node, dict):
            for value in node.values():
                yield from floats(value)
        elif isinstance(node, list):
            for value in node:
                yield from floats(value)

    values = list(floats(doc))
    assert len(values) > 100  # the beta tables are in there too
    assert all(float(f"{x:.10g}") == x for x in values)
    assert any(float(f"{x:.9g}") != x for x in values)  # ... and not rounded harder than that


def test_two_runs_give_byte_identical_json(run_cli, tmp_path):
    first = run_cli(["size", "--format", "json"]).stdout
    second = run_cli(["size", "--format", "json"]).stdout
    assert first == second
    out = tmp_path / "sheet.json"
    assert run_cli(["size", "--format", "json", "-o", out]).exit_code == 0
    assert out.read_text(encoding="utf-8") == first


def test_json_does_not_depend_on_hash_seed():
    outputs = set()
    for seed in ("0", "12345"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        proc = subprocess.run(
            [sys.executable, "-m", "asc_sizing", "size", str(REFERENCE_YAML), "--format", "json"],
            capture_output=True,
            cwd=ROOT,
            env=env,
        )
        assert proc.returncode == 0, proc.stderr
        outputs.add(proc.stdout)
    assert len(outputs) == 1


def test_reference_file_equals_embedded_default(run_cli):
    assert REFERENCE_YAML.read_bytes() == EMBEDDED_YAML.read_bytes()
    _, embedded, _ = size_json(run_cli)
    code, from_file, _ = size_json(run_cli, REFERENCE_YAML)
    assert code == 0
    assert from_file["config"].pop("path") == str(REFERENCE_YAML)
    assert embedded["config"].pop("path") == "embedded:reference.yaml"
    assert from_file == embedded


# ------------------------------------------------------------------ overrides and --strict
def test_strict_turns_weaker_override_warnings_into_failure(run_cli):
    code, doc, _ = size_json(run_cli, "--strict")
    assert code == 1
    assert doc["verdict"] == "fail"
    assert doc.get("strict") is True
    res = run_cli(["size", "--strict"])
    assert res.exit_code == 1
    assert "FAIL override_torque" in res.stdout


def test_weaker_override_with_reason_passes_with_a_warning(run_cli, write_config):
    # a weaker torque override only; the torque-rate requirement is lowered at its source (a
    # slower design steering rate) so that the computed value needs no override and the
    # transient model meets it
    cfg = write_config(
        {
            r"^      torque:\n        value: 585 N\*m\n        reason: .*$": (
                "      torque:\n        value: 500 N*m\n        reason: customer target"
            ),
            r"^      torque_rate:\n        value: 1400 N\*m/s\n        reason: .*\n": "",
            r"design_steering_rate: 150 deg/s": "design_steering_rate: 100 deg/s",
        },
        regex=True,
    )
    code, doc, _ = size_json(run_cli, cfg.path)
    assert code == 0
    assert doc["verdict"] == "pass"
    warn = check(doc, "front", "override_torque")
    assert warn is not None and warn["passed"] is False and warn.get("level") == "warning"
    assert warn["value"] == 500.0 and warn["limit"] > 500.0
    assert check(doc, "front", "override_torque_rate") is None
    assert requirement(doc, "front", "torque")["override"] == {"value": 500.0, "reason": "customer target"}
    assert requirement(doc, "front", "torque_rate")["override"] is None
    assert run_cli(["size", cfg.path, "--strict"]).exit_code == 1


def test_stronger_overrides_raise_no_warning_and_pass_strict(run_cli, write_config):
    # 1500 N*m/s is above the computed 1191 N*m/s at 100 deg/s and within the model's 1569 N*m/s
    cfg = write_config(
        {
            "        value: 585 N*m": "        value: 700 N*m",
            "value: 1400 N*m/s": "value: 1500 N*m/s",
            "design_steering_rate: 150 deg/s": "design_steering_rate: 100 deg/s",
        }
    )
    code, doc, _ = size_json(run_cli, cfg.path, "--strict")
    assert code == 0, doc
    assert check(doc, "front", "override_torque") is None
    assert check(doc, "front", "override_torque_rate") is None
    assert requirement(doc, "front", "torque")["value"] == 700.0


# ------------------------------------------------------------------ failing specs exit 1
def test_low_current_limit_fails_torque_at_current_limit(run_cli, write_config):
    cfg = write_config({"current_limit: 40 A": "current_limit: 20 A"})  # front only
    code, doc, _ = size_json(run_cli, cfg.path)
    assert code == 1
    assert doc["verdict"] == "fail"
    failed = check(doc, "front", "torque_at_current_limit")
    assert failed["passed"] is False and failed["value"] < failed["limit"]
    assert check(doc, "rear", "torque_at_current_limit")["passed"] is True
    res = run_cli(["size", cfg.path])
    assert res.exit_code == 1
    assert "Verdict: FAIL" in res.stdout


@pytest.mark.slow  # a failing sheet's hint search; test_design holds the Eq. 19 verdict at 1 % short
def test_high_limit_lateral_acceleration_fails_the_holding_check(run_cli, write_config):
    cfg = write_config({"limit_lateral_acceleration: 10 m/s^2": "limit_lateral_acceleration: 13 m/s^2"})
    code, doc, _ = size_json(run_cli, cfg.path)
    assert code == 1
    # 13 m/s^2 is below the 14 m/s^2 at which the reference vehicle would tip over (a higher limit
    # is refused); the rear actuator's 256 N*m no longer holds the bar there
    failed = check(doc, "rear", "holding_torque")
    assert failed["passed"] is False and failed["value"] < failed["limit"]


def test_failing_verdict_still_writes_the_sheet(run_cli, write_config, tmp_path):
    cfg = write_config({"current_limit: 40 A": "current_limit: 20 A"})
    out = tmp_path / "fail.json"
    assert run_cli(["size", cfg.path, "--format", "json", "-o", out]).exit_code == 1
    assert json.loads(out.read_text(encoding="utf-8"))["verdict"] == "fail"


# ------------------------------------------------------------------ other formats and entry points
def test_markdown_contains_every_row(run_cli):
    res = run_cli(["size", "--format", "markdown"])
    assert res.exit_code == 0
    md = res.stdout
    assert "## Front actuator" in md and "## Rear actuator" in md
    assert "| Item | Requirement | Computed | Unit | Condition | Source |" in md
    for label in ("Torque", "Torque rate", "Total stiffness", "Diameter", "Length (main body)"):
        assert md.count(f"\n| {label} |") == 2, label
    assert re.search(r"\n\| Torque \| Min\. 585 \(override\) \| [\d.]+ \| N\*m \| at 40 A \|", md)
    assert "| holding_torque | PASS |" in md
    assert "| override_torque | WARN |" in md
    assert "**Verdict: PASS" in md


def test_output_option_writes_the_file_and_nothing_to_stdout(run_cli, tmp_path):
    for fmt in ("json", "markdown", "table"):
        out = tmp_path / f"sheet.{fmt}"
        res = run_cli(["size", "--format", fmt, "-o", out])
        assert res.exit_code == 0
        assert res.stdout == ""
        assert "Total stiffness" in out.read_text(encoding="utf-8")
    assert run_cli(["size", "--format", "markdown"]).stdout == (tmp_path / "sheet.markdown").read_text("utf-8")


def test_version(run_cli):
    res = run_cli(["--version"])
    assert res.exit_code == 0
    assert res.stdout.strip() == f"asc-sizing {__version__}"


def test_usage_errors_exit_2(run_cli):
    for args in (["size", "--format", "bogus"], ["size", "--bogus"], ["nosuchcommand"]):
        res = run_cli(args)
        assert res.exit_code == 2, args
        assert "Traceback" not in res.output


@pytest.mark.slow  # two fresh processes (the ASCII-output tests of test_exit_codes run python -m asc_sizing too)
def test_python_dash_m_entry_point():
    proc = subprocess.run(
        [sys.executable, "-m", "asc_sizing", "size", "--format", "json"], capture_output=True, text=True, cwd=ROOT
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["verdict"] == "pass"
    bad = subprocess.run(
        [sys.executable, "-m", "asc_sizing", "size", "no-such-spec.yaml"], capture_output=True, text=True, cwd=ROOT
    )
    assert bad.returncode == 2
    assert "Traceback" not in bad.stdout + bad.stderr
    assert "no-such-spec.yaml: no such file" in bad.stderr


# ------------------------------------------------------------------ asc schema
_ANNOTATIONS = {"title", "description", "default", "x-unit", "$schema", "$defs"}


def _validate(instance, schema: dict, root: dict, where: str = "") -> list[str]:
    """A small JSON Schema (2020-12) checker for the keywords ``asc schema`` emits.

    An unknown keyword is an error, so a schema change cannot slip past this check unnoticed.
    """
    errors: list[str] = []
    unknown = (
        set(schema)
        - _ANNOTATIONS
        - {
            "$ref",
            "anyOf",
            "type",
            "enum",
            "properties",
            "required",
            "additionalProperties",
            "items",
            "prefixItems",
            "minItems",
            "maxItems",
            "pattern",
            "minimum",
            "maximum",
            "exclusiveMinimum",
            "exclusiveMaximum",
            "minLength",
        }
    )
    if unknown:
        return [f"{where}: unsupported schema keywords {sorted(unknown)}"]
    if "$ref" in schema:
        ref = schema["$ref"]
        assert ref.startswith("#/$defs/"), ref
        errors += _validate(instance, root["$defs"][ref.split("/")[-1]], root, where)
    if "anyOf" in schema:
        if all(_validate(instance, sub, root, where) for sub in schema["anyOf"]):
            errors.append(f"{where}: {instance!r} matches no branch of anyOf")
    types = {
        "object": dict,
        "array": list,
        "string": str,
        "integer": int,
        "number": (int, float),
        "boolean": bool,
        "null": type(None),
    }
    if "type" in schema:
        ok = isinstance(instance, types[schema["type"]]) and not (
            isinstance(instance, bool) and schema["type"] in ("integer", "number")
        )
        if not ok:
            return errors + [f"{where}: {instance!r} is not of type {schema['type']}"]
    if "enum" in schema and instance not in schema["enum"]:
        errors.append(f"{where}: {instance!r} not in {schema['enum']}")
    if isinstance(instance, dict):
        props = schema.get("properties", {})
        for key in schema.get("required", []):
            if key not in instance:
                errors.append(f"{where}: missing required {key!r}")
        for key, value in instance.items():
            if key in props:
                errors += _validate(value, props[key], root, f"{where}.{key}")
            elif schema.get("additionalProperties") is False:
                errors.append(f"{where}: unexpected property {key!r}")
    if isinstance(instance, list):
        if len(instance) < schema.get("minItems", 0) or len(instance) > schema.get("maxItems", len(instance)):
            errors.append(f"{where}: {len(instance)} items")
        prefix = schema.get("prefixItems", [])
        for i, item in enumerate(instance):
            sub = prefix[i] if i < len(prefix) else schema.get("items")
            if sub is not None:
                errors += _validate(item, sub, root, f"{where}[{i}]")
    if isinstance(instance, str):
        if "pattern" in schema and not re.search(schema["pattern"], instance):
            errors.append(f"{where}: {instance!r} does not match {schema['pattern']!r}")
        if len(instance) < schema.get("minLength", 0):
            errors.append(f"{where}: {instance!r} is too short")
    if isinstance(instance, (int, float)) and not isinstance(instance, bool):
        for key, bad in (
            ("minimum", lambda x, m: x < m),
            ("maximum", lambda x, m: x > m),
            ("exclusiveMinimum", lambda x, m: x <= m),
            ("exclusiveMaximum", lambda x, m: x >= m),
        ):
            if key in schema and bad(instance, schema[key]):
                errors.append(f"{where}: {instance!r} violates {key} {schema[key]}")
    return errors


def _schema(run_cli) -> dict:
    res = run_cli(["schema"])
    assert res.exit_code == 0
    return json.loads(res.stdout)


def test_schema_is_json_schema_2020_12(run_cli):
    doc = _schema(run_cli)
    assert doc["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert doc["type"] == "object"
    assert set(doc["required"]) == {"vehicle", "targets", "actuators"}
    assert doc["additionalProperties"] is False

    def refs(node):
        if isinstance(node, dict):
            if "$ref" in node:
                yield node["$ref"]
            for value in node.values():
                yield from refs(value)
        elif isinstance(node, list):
            for value in node:
                yield from refs(value)

    for ref in refs(doc):
        assert ref.split("/")[-1] in doc["$defs"], ref


def test_schema_validates_the_reference(run_cli):
    doc = _schema(run_cli)
    data = yaml.safe_load(REFERENCE_YAML.read_text(encoding="utf-8"))
    assert _validate(data, doc, doc) == []


@pytest.mark.parametrize(
    "edit, fragment",
    [
        (lambda d: d["vehicle"].pop("wheelbase"), "missing required 'wheelbase'"),
        (lambda d: d["vehicle"].__setitem__("wheelbse", "2.85 m"), "unexpected property 'wheelbse'"),
        (lambda d: d["targets"].__setitem__("blend", "wobble"), "not in"),
        (lambda d: d["actuators"]["front"]["gear"].__setitem__("eta_p", 1.2), "violates maximum"),
        (lambda d: d["vehicle"].__setitem__("sprung_mass", "heavy"), "matches no branch"),
    ],
)
def test_schema_rejects_broken_specs(run_cli, edit, fragment):
    doc = _schema(run_cli)
    data = yaml.safe_load(REFERENCE_YAML.read_text(encoding="utf-8"))
    edit(data)
    errors = _validate(data, doc, doc)
    assert any(fragment in e for e in errors), errors


def test_schema_validates_the_reference_with_jsonschema(run_cli):
    jsonschema = pytest.importorskip("jsonschema")
    doc = _schema(run_cli)
    data = yaml.safe_load(REFERENCE_YAML.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(doc)
    jsonschema.Draft202012Validator(doc).validate(data)


def test_schema_output_file(run_cli, tmp_path):
    out = tmp_path / "schema.json"
    assert run_cli(["schema", "-o", out]).exit_code == 0
    assert json.loads(out.read_text(encoding="utf-8")) == _schema(run_cli)
