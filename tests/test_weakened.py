"""Requirements that cannot be weakened silently: a targets fragment that lowers an effective
requirement by more than 20 % of the spec's own derivation is a warning naming both values and
the fields responsible; a fragment states its origin on the rows it changes."""

from __future__ import annotations

import json

import pytest

from asc_sizing.schema.overlay import load_config_with_targets
from asc_sizing.sheet.checks import AxleContext
from asc_sizing.sheet.overlays import WEAKEN_THRESHOLD, annotate_rows, weakened


def _fragment(tmp_path, rate: str, name: str = "fleet-targets.yaml"):
    path = tmp_path / name
    path.write_text(f"targets:\n  design_steering_rate: {rate}\n", encoding="utf-8")
    return path


def _checks(tmp_path, rate: str, axle: str = "rear"):
    cfg, _, _ = load_config_with_targets(None, _fragment(tmp_path, rate))
    return cfg, weakened(AxleContext.of(cfg, axle, {}))


def test_threshold_from_both_sides(tmp_path):
    """-14.7 % (128 deg/s for 150) passes without a word, -21.3 % (118 deg/s) is a warning."""
    assert WEAKEN_THRESHOLD == 0.20
    assert _checks(tmp_path, "128 deg/s")[1] == []
    (c,) = _checks(tmp_path, "118 deg/s")[1]
    assert c.id == "weakened_torque_rate" and c.passed is False and c.level == "warning"
    assert c.value / c.limit - 1.0 == pytest.approx(118 / 150 - 1.0, rel=1e-12)


def test_warning_names_both_values_and_the_input(tmp_path):
    """30 deg/s instead of 150: the torque rate is jerk(design rate) x m_a/a_y with the jerk on a
    line through the origin (Fig. 10), so the rear requirement scales with the design rate: 702.7
    x 30/150 N*m/s. The spec's own value is the sheet's (a regression golden, 702.735 N*m/s)."""
    cfg, (c,) = _checks(tmp_path, "30 deg/s")
    assert c.limit == pytest.approx(702.735, abs=1e-3)
    assert c.value == pytest.approx(c.limit * 30 / 150, rel=1e-12)
    assert (c.term("spec"), c.term("with_inputs")) == (c.limit, c.value)
    (note,) = c.notes
    for words in ("fleet-targets.yaml", "targets.design_steering_rate 150 deg/s -> 30 deg/s (x0.2)", "702.7", "140.5"):
        assert words in note
    assert "more than 20 %" in note and "--strict" in note


def test_an_override_holds_the_effective_value_and_the_row_says_what_moved(tmp_path):
    """The front torque rate is held at 1400 N*m/s by the spec's override: no warning (the bench is
    judged against what it was), and the row states the computed value with and without."""
    cfg, checks = _checks(tmp_path, "30 deg/s", axle="front")
    assert checks == []
    from asc_sizing.sheet.build import axle_requirements

    ctx = AxleContext.of(cfg, "front", {})
    (row,) = [r for r in annotate_rows(ctx, axle_requirements(cfg, "front")) if r.id == "torque_rate"]
    assert row.value == 1400.0
    assert "targets.design_steering_rate from fleet-targets.yaml (no provenance stated)" in row.provenance
    assert f"computed 1787 -> {1787.279 * 30 / 150:.4g} N*m/s" in row.provenance


def test_every_format_shows_it_and_strict_fails(tmp_path, run_cli):
    frag = _fragment(tmp_path, "30 deg/s")
    r = run_cli(["size", "--targets", frag, "-f", "json"])
    assert r.exit_code == 0, r.output  # warnings only
    doc = json.loads(r.stdout)
    assert doc["inputs"] == [
        {"kind": "targets", "file": str(frag), "fields": ["design_steering_rate"], "provenance": None}
    ]
    rear = doc["actuators"][1]
    (w,) = [c for c in rear["checks"] if c["id"] == "weakened_torque_rate"]
    assert w["level"] == "warning" and w["passed"] is False and "150 deg/s -> 30 deg/s" in w["detail"]
    front_ids = [c["id"] for c in doc["actuators"][0]["checks"]]
    assert "targets_provenance" in front_ids  # the fragment states no origin
    assert run_cli(["size", "--targets", frag, "--strict"]).exit_code == 1
    for fmt, needle in (("table", "WARN weakened_torque_rate"), ("markdown", "weakened_torque_rate | WARN")):
        out = run_cli(["size", "--targets", frag, "-f", fmt]).stdout
        assert needle in out and "from fleet-targets.yaml" in out
    junit = run_cli(["size", "--targets", frag, "-f", "junit", "--strict"]).stdout
    assert 'name="weakened_torque_rate"' in junit and "<failure" in junit
    # the CI gate sees it: asc diff with the fragment on the new side fails under --strict
    d = run_cli(["diff", "configs/reference.yaml", "configs/reference.yaml", "--new-targets", frag, "--strict"])
    assert d.exit_code == 1


def test_a_bad_provenance_is_an_input_error(tmp_path, run_cli):
    from conftest import assert_input_error

    frag = tmp_path / "f.yaml"
    frag.write_text("targets:\n  design_steering_rate: 30 deg/s\nprovenance:\n  trips: -3\n", encoding="utf-8")
    assert_input_error(run_cli(["size", "--targets", frag]), frag, line=4, field="provenance.trips")
