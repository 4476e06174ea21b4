"""Result types of a sizing run: requirement rows, checks with their content, per-actuator sheets.

Pure data. Computing lives in :mod:`asc_sizing.checks` (the vectorised checks) and
:mod:`asc_sizing.sheet.build` (the sheet as their batch of one), the words of a check in
:mod:`asc_sizing.sheet.wording`, output formats in :mod:`asc_sizing.output`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from asc_sizing.checks.registry import Level, Op
from asc_sizing.sheet.wording import check_detail

Kind = Literal["min", "max", "nominal"]


@dataclass(frozen=True)
class Condition:
    """The numeric test condition a requirement is stated at (Table 2: "at 40 A").

    Attributes
    ----------
    quantity : str
        What is held at ``value``: ``"current"`` or ``"voltage"``.
    value : float
        The condition in ``unit``.
    unit : str
        Unit of ``value`` (``"A"``, ``"V"``); the value is SI in these units.
    """

    quantity: str
    value: float
    unit: str

    @property
    def text(self) -> str:
        """``"at 40 A"``."""
        return f"at {self.value:g} {self.unit}"


@dataclass(frozen=True)
class Requirement:
    """One row of the requirement sheet (Table 2 style).

    Attributes
    ----------
    id : str
        Requirement id, a key of :data:`asc_sizing.requirements.REQUIREMENTS`.
    label : str
        Row label.
    kind : {"min", "max", "nominal"}
        How a measured value is judged against ``value``.
    computed : float or None
        What the engine derives, in ``unit`` (``None`` for rows the spec states, such as the
        packaging limits).
    value : float
        The effective requirement in ``unit`` (the override's value when there is one).
    unit : str
        Display unit of ``computed``, ``value`` and ``tolerance``.
    condition : Condition or None
        Numeric test condition (``None`` when the row has none).
    setup : str
        The test set-up in words when there is no numeric condition ("both bar ends fixed").
    source : str
        Which equations and spec fields produced the row.
    basis : dict
        Numbers behind the row (``beta``, ``a_y`` [m/s^2], ...) and the spec ``inputs``.
    override_reason : str or None
        Reason of a spec override of ``value``.
    tolerance : float or None
        For ``kind == "nominal"`` the allowed deviation either side, in ``unit``.
    provenance : str or None
        Where inputs laid over the spec come from (a ``--targets`` fragment's origin), for the rows
        they change; None otherwise.
    """

    id: str
    label: str
    kind: Kind
    computed: float | None
    value: float
    unit: str
    condition: Condition | None
    source: str
    basis: dict
    override_reason: str | None = None
    tolerance: float | None = None
    setup: str = ""
    provenance: str | None = None

    @property
    def condition_text(self) -> str:
        """The condition column: ``"at 40 A"`` or the set-up words."""
        return self.condition.text if self.condition is not None else self.setup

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
class Term:
    """One named quantity of a check's relation, with its value and unit.

    Attributes
    ----------
    name : str
        Key of the term within its check (the paper's symbol without the axle subscript).
    value : float or None
        Its value in ``unit`` (``None`` when not available).
    unit : str
        Unit of ``value`` (``"-"`` when dimensionless).
    symbol : str
        The symbol as written for this actuator (``"K_phi_f"``); defaults to ``name``.
    """

    name: str
    value: float | None
    unit: str = "-"
    symbol: str = ""

    @property
    def sym(self) -> str:
        return self.symbol or self.name


@dataclass(frozen=True)
class Check:
    """A judged relation: ``value op limit`` with the equation and the terms that produced it.

    ``level``: ``required`` checks decide the verdict; ``warning`` checks decide it only under
    ``--strict``; ``info`` checks report a figure and never fail (``passed`` is None).

    Attributes
    ----------
    id : str
        Check id, a key of :data:`asc_sizing.checks.registry.CHECKS` (``override_<requirement id>``
        for the override warnings).
    passed : bool or None
        Outcome; ``None`` for info checks.
    value : float or None
        The checked side of the relation, in ``unit``.
    limit : float or None
        The limit it is judged against, in ``unit``.
    unit : str
        Unit of ``value`` and ``limit``.
    level : {"required", "warning", "info"}
    op : {">=", "<=", "within"}
        How ``value`` is judged against ``limit``.
    eq : str
        Equation/figure reference ("Eq. (19)", "Fig. 16").
    expression : str
        The relation in the paper's symbols, with the actuator's subscripts.
    terms : tuple of Term
        The named inputs of the relation with values and units.
    notes : tuple of str
        Qualitative findings that are not numbers (e.g. why a run did not stall).
    """

    id: str
    passed: bool | None
    value: float | None
    limit: float | None
    unit: str
    level: Level = "required"
    op: Op = ">="
    eq: str = ""
    expression: str = ""
    terms: tuple[Term, ...] = ()
    notes: tuple[str, ...] = ()

    def term(self, name: str) -> float | None:
        """Value of the term ``name``; KeyError when the check has none."""
        return self.term_of(name).value

    def term_of(self, name: str) -> Term:
        for t in self.terms:
            if t.name == name:
                return t
        raise KeyError(name)

    @property
    def detail(self) -> str:
        """The check in one sentence (:func:`asc_sizing.sheet.wording.check_detail`)."""
        return check_detail(self)

    def fails(self, strict: bool = False) -> bool:
        if self.passed is not False:
            return False
        return self.level == "required" or (strict and self.level == "warning")


@dataclass(frozen=True)
class BetaTable:
    """Active actuator torque against lateral acceleration for several beta (Fig. 8).

    Attributes
    ----------
    beta : tuple of float
        Front share of the active roll moment [-].
    a_y : tuple of float
        Lateral acceleration [m/s^2].
    m_a : tuple of tuple of float
        Active actuator torque ``m_a[i_beta][i_ay]`` [N*m].
    T_a : tuple of tuple of float
        Passive + active actuator torque (Eq. 15) [N*m].
    """

    beta: tuple[float, ...]
    a_y: tuple[float, ...]
    m_a: tuple[tuple[float, ...], ...]
    T_a: tuple[tuple[float, ...], ...]


@dataclass(frozen=True)
class ActuatorSheet:
    """The requirement rows and checks of one actuator."""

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

    def check(self, cid: str) -> Check:
        for c in self.checks:
            if c.id == cid:
                return c
        raise KeyError(cid)


@dataclass(frozen=True)
class Sheet:
    """The requirement sheet of a spec: both actuators and the verdict."""

    config_path: str
    config_sha256: str
    actuators: tuple[ActuatorSheet, ...]
    strict: bool = False
    inputs: tuple[dict, ...] = ()  # inputs laid over the spec (targets fragments) with their provenance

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
