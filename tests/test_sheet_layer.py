"""The sheet layer's extension points: registries, a new check, a new output format."""

from __future__ import annotations

import json

import pytest

from asc_sizing.cli.common import render_rich
from asc_sizing.output import registry as renderers
from asc_sizing.sheet import CHECKS, REQUIREMENTS, CheckDef, Term, check_def
from asc_sizing.sheet import checks as sheet_checks
from asc_sizing.sheet.build import build_sheet
from asc_sizing.sheet.checks import AxleContext, make_check
from asc_sizing.sheet.wording import check_detail


@pytest.fixture(scope="module")
def reference(embedded_sheet):
    return embedded_sheet


def test_every_row_and_check_of_the_reference_is_registered(reference):
    *_, sheet = reference
    for a in sheet.actuators:
        assert [r.id for r in a.requirements] == list(REQUIREMENTS)
        for r in a.requirements:
            d = REQUIREMENTS[r.id]
            assert (r.label, r.kind, r.unit) == (d.label, d.kind, d.unit)
            assert (r.condition is None) == (d.condition is None)
            if r.condition is not None:
                assert (r.condition.quantity, r.condition.unit) == (d.condition, d.condition_unit)
        for c in a.checks:
            d = check_def(c.id)
            assert (c.level, c.op, c.eq) == (d.level, d.op, d.eq)
    front = sheet.actuator("front")
    assert front.requirement("torque").condition_text == "at 40 A"
    assert front.requirement("total_stiffness").condition_text == "both bar ends fixed"


def test_a_new_check_needs_a_registry_entry_and_one_function(reference, monkeypatch):
    cfg, path, raw, _ = reference
    monkeypatch.setitem(CHECKS, "demo_margin", CheckDef("demo_margin", "Demo", "info", ">=", "Eq. (16)", "engine"))

    def demo_margin(ctx: AxleContext):
        T = ctx.req("torque")
        return [make_check("demo_margin", None, 1.25 * T, T, "N*m", "1.25*m_a", (Term("m_a", T, "N*m"),))]

    monkeypatch.setattr(sheet_checks, "AXLE_CHECKS", [*sheet_checks.AXLE_CHECKS, demo_margin])
    sheet = build_sheet(cfg, path, raw)
    c = sheet.actuator("front").check("demo_margin")
    # the generic sentence, from the content alone
    assert check_detail(c) == "Eq. (16): 1.25*m_a: m_a = 585 N*m: 731.2 >= 585 N*m"
    for fmt in renderers.formats("sheet"):
        out = renderers.render("sheet", fmt, sheet)
        text = out if isinstance(out, str) else render_rich(out)
        assert "demo_margin" in text
    doc = json.loads(renderers.render("sheet", "json", sheet))
    (row,) = [k for k in doc["actuators"][0]["checks"] if k["id"] == "demo_margin"]
    assert row["terms"] == [{"name": "m_a", "symbol": "m_a", "value": 585.0, "unit": "N*m"}]


def test_the_renderer_registry_lists_every_command_format():
    assert renderers.formats("sheet") == ("table", "json", "markdown", "junit")
    assert renderers.formats("check") == ("table", "json", "markdown", "junit")
    assert renderers.formats("diff") == ("table", "json", "markdown", "junit")
    assert renderers.formats("motor") == ("table", "json", "markdown")
    with pytest.raises(KeyError):
        renderers.get_renderer("sheet", "html")


def test_a_shared_batch_runs_once_per_sheet(reference, monkeypatch):
    cfg, path, raw, _ = reference
    runs = []

    def drive_batch(c):
        runs.append(c)
        return {"front": 1.0, "rear": 2.0}

    monkeypatch.setitem(sheet_checks.SHEET_BATCHES, "demo", drive_batch)
    monkeypatch.setitem(CHECKS, "demo_batch", CheckDef("demo_batch", "Demo", "info", ">=", "", "engine"))

    def demo_batch(ctx: AxleContext):
        return [make_check("demo_batch", None, ctx.batch("demo")[ctx.axle], None, "-")]

    monkeypatch.setattr(sheet_checks, "AXLE_CHECKS", [*sheet_checks.AXLE_CHECKS, demo_batch])
    sheet = build_sheet(cfg, path, raw)
    assert len(runs) == 1
    assert [a.check("demo_batch").value for a in sheet.actuators] == [1.0, 2.0]
