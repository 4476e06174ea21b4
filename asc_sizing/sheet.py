"""Result types of a sizing run: requirement rows, checks, per-actuator sheets.

Pure data; computing lives in :mod:`asc_sizing.engine`, rendering in :mod:`asc_sizing.render`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

Kind = Literal["min", "max", "nominal"]
Level = Literal["required", "warning", "info"]


@dataclass(frozen=True)
class Requirement:
    """One row of the requirement sheet (Table 2 style).

    ``computed`` is what the engine derives (``None`` for rows the spec states, such as the
    packaging limits); ``value`` is the effective requirement (the override's value when there
    is one). For ``kind == "nominal"`` ``tolerance`` is the allowed deviation either side.
    """

    id: str
    label: str
    kind: Kind
    computed: float | None
    value: float
    unit: str
    condition: str
    source: str
    basis: dict
    override_reason: str | None = None
    tolerance: float | None = None

    @property
    def override(self) -> dict | None:
        if self.override_reason is None:
            return None
        return {"value": self.value, "reason": self.override_reason}

    @property
    def override_is_weaker(self) -> bool:
        """True when an override asks for less than the engine computed."""
        if self.override_reason is None or self.computed is None:
            return False
        if self.kind == "min":
            return self.value < self.computed
        if self.kind == "max":
            return self.value > self.computed
        return False


@dataclass(frozen=True)
class Check:
    """A judged condition: ``value`` ``op`` ``limit`` (``passed`` is None for info checks).

    ``level``: ``required`` checks decide the verdict; ``warning`` checks decide it only under
    ``--strict``; ``info`` checks report a figure and never fail.
    """

    id: str
    passed: bool | None
    value: float | None
    limit: float | None
    unit: str
    detail: str
    level: Level = "required"
    op: Literal[">=", "<=", "within"] = ">="  # how value is judged against limit

    def fails(self, strict: bool = False) -> bool:
        if self.passed is not False:
            return False
        return self.level == "required" or (strict and self.level == "warning")


def ge_word(ok: bool) -> str:
    """``">="`` when a minimum check holds, ``"<"`` when it does not (for check details)."""
    return ">=" if ok else "<"


@dataclass(frozen=True)
class BetaTable:
    """Active actuator torque m_a [N*m] against lateral acceleration for several beta (Fig. 8)."""

    beta: tuple[float, ...]
    a_y: tuple[float, ...]  # [m/s^2]
    m_a: tuple[tuple[float, ...], ...]  # m_a[i_beta][i_ay] [N*m]
    T_a: tuple[tuple[float, ...], ...]  # passive + active actuator torque (Eq. 15) [N*m]


@dataclass(frozen=True)
class ActuatorSheet:
    axle: Literal["front", "rear"]
    requirements: tuple[Requirement, ...]
    checks: tuple[Check, ...]
    beta_table: BetaTable | None = None
    extra: dict = field(default_factory=dict)  # further JSON members, e.g. the selected motor

    def requirement(self, rid: str) -> Requirement:
        for r in self.requirements:
            if r.id == rid:
                return r
        raise KeyError(rid)


@dataclass(frozen=True)
class Sheet:
    config_path: str
    config_sha256: str
    actuators: tuple[ActuatorSheet, ...]
    strict: bool = False

    @property
    def passed(self) -> bool:
        return not any(c.fails(self.strict) for a in self.actuators for c in a.checks)

    @property
    def verdict(self) -> str:
        return "pass" if self.passed else "fail"

    def actuator(self, axle: str) -> ActuatorSheet:
        for a in self.actuators:
            if a.axle == axle:
                return a
        raise KeyError(axle)
