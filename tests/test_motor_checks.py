"""The motor_fit check for the requirement sheet."""

from __future__ import annotations

import pytest

from asc_sizing.schema.loader import load_config
from asc_sizing.sheet.build import axle_requirements, build_sheet
from asc_sizing.sheet.checks import AxleContext, motor_fit


@pytest.fixture(scope="module")
def reference(embedded_sheet):
    cfg, _, _, sheet = embedded_sheet
    return cfg, {axle: {r.id: r for r in sheet.actuator(axle).requirements} for axle in ("front", "rear")}


def test_motor_fit_passes_for_the_reference_and_names_the_selection(reference):
    cfg, reqs = reference
    (check,) = motor_fit(AxleContext.of(cfg, "front", reqs["front"]))
    assert check.id == "motor_fit" and check.passed is True and check.level == "required"
    assert check.op == "<=" and check.unit == "mm" and check.limit == 103.0
    assert check.value <= check.limit
    assert "slots /" in check.detail and "poles selected" in check.detail
    assert f"{check.value:.4g} mm" in check.detail


def test_motor_fit_fails_when_the_packaging_is_too_small(reference, write_config):
    written = write_config({"      max_diameter: 103 mm": "      max_diameter: 80 mm"})
    cfg, _, _ = load_config(written.path)
    reqs = {r.id: r for r in axle_requirements(cfg, "front")}  # the rows alone: no sheet, no hint search
    (check,) = motor_fit(AxleContext.of(cfg, "front", reqs))
    assert check.passed is False and check.limit == 80.0
    assert check.value > 80.0
    assert "no candidate fits" in check.detail


def test_motor_fit_follows_the_torque_requirement(reference):
    cfg, reqs = reference
    (front,) = motor_fit(AxleContext.of(cfg, "front", reqs["front"]))
    (rear,) = motor_fit(AxleContext.of(cfg, "rear", reqs["rear"]))
    assert reqs["rear"]["torque"].value < reqs["front"]["torque"].value
    assert rear.value < front.value  # a smaller torque needs a smaller motor


def test_motor_fit_reports_the_smallest_buildable_motor_when_none_fits(reference):
    """A packaging diameter below the air gap the torque needs (53.8 mm for the reference front)
    does not make the motor unbuildable, it makes it not fit: the row reports the same smallest
    candidate (21/14, 85.26 mm housing) as with a 60 mm package and as the design space does for
    that spec, and fails. (The sheet used to report no value, 'no candidate can be built'.)"""
    from asc_sizing.checks.batch import evaluate
    from asc_sizing.schema.paths import apply

    cfg, _ = reference
    rows = {}
    for D in (0.06, 0.05):
        spec = apply(cfg, {"actuators.front.packaging.max_diameter": D})
        rows[D] = build_sheet(spec, "x", b"").actuator("front").check("motor_fit")
        assert rows[D].passed is False and rows[D].limit == pytest.approx(D * 1e3, rel=1e-12)
        assert "no candidate fits: the smallest, 21/14" in rows[D].detail
        assert evaluate(spec).check("front", "motor_fit").value[0] == pytest.approx(rows[D].value, rel=1e-12)
    assert rows[0.05].value == rows[0.06].value == pytest.approx(85.26, abs=0.01)
