"""Judge measured items against the effective requirements of the sheet (Table 2 vs Table 4).

For every requirement of every actuator: the required value, what the bench measured, the
margin (absolute and in % of the requirement; positive means inside the limit) and the status:
``pass``, ``fail`` or ``not_verified`` (no usable measurement). A requirement passes when every
usable measurement of it passes; the decisive measurement is the one with the smallest margin.

Test conditions count: a torque measured at another current, or a torque rate at another
voltage, than the sheet states does not verify the requirement, with one exception: a value
that meets a minimum requirement at a *lower* current (voltage) than the sheet's meets it at
the sheet's condition too, since torque grows with current and torque rate with voltage.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from asc_sizing.bench.types import CONDITION_UNITS, Measurement
from asc_sizing.sheet.types import Requirement, Sheet
from asc_sizing.units import parse_unit

CONDITION_RTOL = 0.02  # a stated condition within 2 % of the sheet's counts as the same

Status = Literal["pass", "fail", "not_verified"]


@dataclass(frozen=True)
class Evidence:
    """One measurement judged against one requirement; numbers in the requirement's unit."""

    measurement: Measurement
    status: Literal["pass", "fail", "unusable"]
    measured: float | None
    uncertainty: float | None
    margin: float | None
    margin_pct: float | None
    detail: str


@dataclass(frozen=True)
class RequirementCheck:
    """A requirement of the sheet with the bench evidence about it."""

    actuator: str
    requirement: Requirement
    condition: float | None  # the sheet's numeric condition, SI ([A] for torque, [V] for torque rate)
    status: Status
    evidence: tuple[Evidence, ...]
    decisive: Evidence | None

    def fails(self, strict: bool = False) -> bool:
        return self.status == "fail" or (strict and self.status == "not_verified")

    @property
    def measured(self) -> float | None:
        return self.decisive.measured if self.decisive else None

    @property
    def margin(self) -> float | None:
        return self.decisive.margin if self.decisive else None

    @property
    def margin_pct(self) -> float | None:
        return self.decisive.margin_pct if self.decisive else None


@dataclass(frozen=True)
class CheckReport:
    """The outcome of ``asc check``: one row per requirement, plus what the traces gave."""

    config_path: str
    config_sha256: str
    bench_files: tuple[str, ...]
    rows: tuple[RequirementCheck, ...]
    strict: bool = False
    traces: tuple = ()  # TraceReport
    response: tuple = ()  # ResponseSummary per actuator
    identification: tuple | None = None  # IdentificationReport per actuator, when the data allows
    extra: dict = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return not any(r.fails(self.strict) for r in self.rows)

    @property
    def verdict(self) -> str:
        return "pass" if self.passed else "fail"

    def row(self, actuator: str, rid: str) -> RequirementCheck:
        for r in self.rows:
            if r.actuator == actuator and r.requirement.id == rid:
                return r
        raise KeyError((actuator, rid))


def sheet_condition(req: Requirement) -> float | None:
    """The numeric condition a requirement is stated at (SI: [A] for ``torque``, [V] for
    ``torque_rate``), None when it has none."""
    return req.condition.value if req.condition is not None else None


def margin(req: Requirement, measured: float) -> float:
    """Distance of ``measured`` inside the limit of ``req``, in the requirement's unit; negative
    outside. For a nominal requirement it is the tolerance left: ``tol - |measured - value|``."""
    if req.kind == "min":
        return measured - req.value
    if req.kind == "max":
        return req.value - measured
    return (req.tolerance or 0.0) - abs(measured - req.value)


def judge(req: Requirement, m: Measurement, condition: float | None) -> Evidence:
    """Judge one measurement against one requirement (see the module docstring)."""
    if not m.usable or m.value is None:
        return Evidence(m, "unusable", None, None, None, None, m.detail or "no value")
    factor = parse_unit(req.unit).factor
    measured = m.value / factor
    unc = m.uncertainty / factor if m.uncertainty is not None else None
    mg = margin(req, measured)
    pct = 100.0 * mg / req.value if req.value else None
    status = "pass" if mg >= 0 else "fail"
    notes = [m.detail] if m.detail else []
    if condition is not None and m.id in CONDITION_UNITS:
        unit, what = CONDITION_UNITS[m.id]
        if m.condition is None:
            notes.append(f"{what} not stated: taken as the sheet's {condition:.4g} {unit}")
        elif abs(m.condition - condition) > CONDITION_RTOL * condition:
            at = f"measured at {m.condition:.4g} {unit}, the sheet states {condition:.4g} {unit}"
            if m.condition < condition and req.kind == "min" and status == "pass":
                notes.append(f"{at}: met at the lower {what}, so met at the sheet's")
            else:
                return Evidence(m, "unusable", measured, unc, mg, pct, f"{at}: does not verify it")
    if unc is not None and abs(mg) < 2.0 * unc:
        notes.append(f"margin within twice the measurement uncertainty ({unc:.3g} {req.unit})")
    return Evidence(m, status, measured, unc, mg, pct, "; ".join(notes))


def check_requirement(req: Requirement, actuator: str, condition: float | None, items) -> RequirementCheck:
    """All measurements of one requirement judged together."""
    evidence = tuple(judge(req, m, condition) for m in items)
    judged = [e for e in evidence if e.status != "unusable"]
    if not judged:
        status: Status = "not_verified"
        decisive = None
    else:
        decisive = min(judged, key=lambda e: e.margin)
        status = "fail" if any(e.status == "fail" for e in judged) else "pass"
    return RequirementCheck(actuator, req, condition, status, evidence, decisive)


def evaluate(sheet: Sheet, measurements: list[Measurement]) -> list[RequirementCheck]:
    """Judge every requirement of every actuator of ``sheet`` with the matching measurements."""
    rows = []
    for a in sheet.actuators:
        for req in a.requirements:
            items = [m for m in measurements if m.actuator == a.axle and m.id == req.id]
            rows.append(check_requirement(req, a.axle, sheet_condition(req), items))
    return rows
