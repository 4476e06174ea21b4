"""The requirement sheet as data: one serialiser per result type, and its inverse.

``*_data`` turns a result into the JSON-ready dict of the documented contract (README, "JSON
output"), with floats as computed (the JSON format rounds them; the sheet cache keeps them bit
for bit). ``*_from_data`` reads such a dict back. The contract states a requirement's condition
as words (``"at 40 A"``); :func:`requirement_exact` holds the fields that a bit-for-bit copy
needs besides, which the cache stores beside the contract form.
"""

from __future__ import annotations

from asc_sizing.sheet.types import ActuatorSheet, BetaTable, Check, Condition, Requirement, Sheet, Term

# members of an actuator's dict that are not from ``ActuatorSheet.extra``
ACTUATOR_KEYS = ("axle", "requirements", "checks", "beta_table")


def term_data(t: Term) -> dict:
    """A check's term: name, symbol as written for the actuator, value, unit."""
    return {"name": t.name, "symbol": t.sym, "value": t.value, "unit": t.unit}


def term_from_data(d: dict) -> Term:
    """The :class:`Term` of :func:`term_data` (a symbol equal to the name is the default one)."""
    symbol = d["symbol"]
    return Term(d["name"], d["value"], d["unit"], "" if symbol == d["name"] else symbol)


def check_data(c: Check) -> dict:
    """A judged check: its relation, outcome, equation, terms, notes and the sentence (``detail``)."""
    return {
        "id": c.id,
        "passed": c.passed,
        "value": c.value,
        "limit": c.limit,
        "unit": c.unit,
        "level": c.level,
        "op": c.op,
        "eq": c.eq,
        "expression": c.expression,
        "terms": [term_data(t) for t in c.terms],
        "notes": list(c.notes),
        "detail": c.detail,
    }


def check_from_data(d: dict) -> Check:
    """The :class:`Check` of :func:`check_data` (``detail`` is derived, not read)."""
    return Check(
        id=d["id"],
        passed=d["passed"],
        value=d["value"],
        limit=d["limit"],
        unit=d["unit"],
        level=d["level"],
        op=d["op"],
        eq=d["eq"],
        expression=d["expression"],
        terms=tuple(term_from_data(t) for t in d["terms"]),
        notes=tuple(d["notes"]),
    )


def requirement_data(r: Requirement) -> dict:
    """A requirement row: computed and effective value, unit, condition in words, its source (and
    the provenance of inputs laid over the spec, when the row has any)."""
    out = {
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
    if r.provenance is not None:
        out["provenance"] = r.provenance
    return out


def requirement_exact(r: Requirement) -> dict:
    """What :func:`requirement_data` states only in words: the numeric condition and the set-up."""
    c = r.condition
    return {"condition": None if c is None else [c.quantity, c.value, c.unit], "setup": r.setup}


def requirement_from_data(d: dict, exact: dict) -> Requirement:
    """The :class:`Requirement` of :func:`requirement_data` and :func:`requirement_exact`."""
    cond = exact["condition"]
    override = d["override"]
    return Requirement(
        id=d["id"],
        label=d["label"],
        kind=d["kind"],
        computed=d["computed"],
        value=d["value"],
        unit=d["unit"],
        condition=None if cond is None else Condition(*cond),
        source=d["source"],
        basis=d["basis"],
        override_reason=None if override is None else override["reason"],
        tolerance=d["tolerance"],
        setup=exact["setup"],
        provenance=d.get("provenance"),
    )


def beta_table_data(t: BetaTable) -> dict:
    """Fig. 8's table: active torque ``m_a`` and ``T_a`` [N*m] for each beta against a_y [m/s^2]."""
    return {"beta": t.beta, "a_y": t.a_y, "unit_a_y": "m/s^2", "unit": "N*m", "m_a": t.m_a, "T_a": t.T_a}


def _tuples(x):
    return tuple(_tuples(v) for v in x) if isinstance(x, (list, tuple)) else x


def beta_table_from_data(d: dict) -> BetaTable:
    return BetaTable(*(_tuples(d[k]) for k in ("beta", "a_y", "m_a", "T_a")))


def actuator_data(a: ActuatorSheet) -> dict:
    """One actuator: requirement rows, checks, the beta table and the further members of ``extra``."""
    out = {
        "axle": a.axle,
        "requirements": [requirement_data(r) for r in a.requirements],
        "checks": [check_data(c) for c in a.checks],
    }
    if a.beta_table is not None:
        out["beta_table"] = beta_table_data(a.beta_table)
    out.update(a.extra)
    return out


def actuator_from_data(d: dict, exact: list[dict]) -> ActuatorSheet:
    """The :class:`ActuatorSheet` of :func:`actuator_data`; ``exact`` per requirement row."""
    bt = d.get("beta_table")
    return ActuatorSheet(
        axle=d["axle"],
        requirements=tuple(requirement_from_data(r, x) for r, x in zip(d["requirements"], exact, strict=True)),
        checks=tuple(check_from_data(c) for c in d["checks"]),
        beta_table=None if bt is None else beta_table_from_data(bt),
        extra={k: v for k, v in d.items() if k not in ACTUATOR_KEYS},
    )


def sheet_data(sheet: Sheet) -> dict:
    """The sheet: spec path and sha256, strictness, the inputs laid over the spec (only when there
    are any), both actuators and the verdict."""
    out = {"config": {"path": sheet.config_path, "sha256": sheet.config_sha256}, "strict": sheet.strict}
    if sheet.inputs:
        out["inputs"] = list(sheet.inputs)
    out["actuators"] = [actuator_data(a) for a in sheet.actuators]
    out["verdict"] = sheet.verdict
    return out


def sheet_exact(sheet: Sheet) -> list[list[dict]]:
    """:func:`requirement_exact` of every row, per actuator."""
    return [[requirement_exact(r) for r in a.requirements] for a in sheet.actuators]


def sheet_from_data(d: dict, exact: list[list[dict]], config_path: str, strict: bool) -> Sheet:
    """The :class:`Sheet` of :func:`sheet_data` and :func:`sheet_exact`, for the spec shown as
    ``config_path`` and judged with ``strict`` (neither is read from ``d``)."""
    actuators = tuple(actuator_from_data(a, x) for a, x in zip(d["actuators"], exact, strict=True))
    return Sheet(
        config_path=config_path,
        config_sha256=d["config"]["sha256"],
        actuators=actuators,
        strict=strict,
        inputs=tuple(d.get("inputs", ())),
    )
