"""The requirement sheet as JSON (the stable contract documented in README.md)."""

from __future__ import annotations

import json

from asc_sizing import __version__
from asc_sizing.render.numbers import jsonable
from asc_sizing.sheet import ActuatorSheet, Sheet


def actuator_dict(a: ActuatorSheet) -> dict:
    out = {
        "axle": a.axle,
        "requirements": [
            {
                "id": r.id,
                "label": r.label,
                "kind": r.kind,
                "computed": r.computed,
                "value": r.value,
                "unit": r.unit,
                "tolerance": r.tolerance,
                "condition": r.condition_text,
                "source": r.source,
                "basis": r.basis,
                "override": r.override,
            }
            for r in a.requirements
        ],
        "checks": [
            {
                "id": c.id,
                "passed": c.passed,
                "value": c.value,
                "limit": c.limit,
                "unit": c.unit,
                "level": c.level,
                "op": c.op,
                "eq": c.eq,
                "expression": c.expression,
                "terms": [{"name": t.name, "symbol": t.sym, "value": t.value, "unit": t.unit} for t in c.terms],
                "notes": list(c.notes),
                "detail": c.detail,
            }
            for c in a.checks
        ],
    }
    if a.beta_table is not None:
        t = a.beta_table
        out["beta_table"] = {
            "beta": t.beta,
            "a_y": t.a_y,
            "unit_a_y": "m/s^2",
            "unit": "N*m",
            "m_a": t.m_a,
            "T_a": t.T_a,
        }
    out.update(a.extra)
    return out


def sheet_dict(sheet: Sheet) -> dict:
    doc = {
        "tool": {"name": "asc-sizing", "version": __version__},
        "config": {"path": sheet.config_path, "sha256": sheet.config_sha256},
        "strict": sheet.strict,
        "actuators": [actuator_dict(a) for a in sheet.actuators],
        "verdict": sheet.verdict,
    }
    return jsonable(doc)


def render(sheet: Sheet) -> str:
    return json.dumps(sheet_dict(sheet), indent=2, ensure_ascii=False) + "\n"
