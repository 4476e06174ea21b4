"""The check ids and what they stand for: one typed registry (:data:`CHECKS`).

Every layer that names a check reads its level, operator, equation and source from here: the
vectorised checks (:mod:`asc_sizing.checks.relations`), the sheet's rows and the renderers. The
registry depends on nothing else in the package. Requirement ids are in
:mod:`asc_sizing.requirements`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Level = Literal["required", "warning", "info"]
Op = Literal[">=", "<=", "within"]


@dataclass(frozen=True)
class CheckDef:
    """What a check id stands for.

    Attributes
    ----------
    id : str
        The check id of sheets and reports.
    title : str
        Short human name.
    level : {"required", "warning", "info"}
        Whether it decides the verdict.
    op : {">=", "<=", "within"}
        How its value is judged against its limit.
    eq : str
        Equation/figure reference of the relation.
    source : str
        What computes it: ``"engine"`` (Eqs. 1-19), ``"model"`` (the transient model, Eqs. 20-31),
        ``"motor"`` (Sec. 2.2.2), ``"drive"`` (the vehicle in the loop, Figs. 20-24; only for specs with ``drive:``) or
        ``"spec"``.
    """

    id: str
    title: str
    level: Level
    op: Op
    eq: str
    source: str


CHECKS: dict[str, CheckDef] = {
    d.id: d
    for d in (
        CheckDef("holding_torque", "Holding torque at the vehicle limit", "required", ">=", "Eq. (19)", "engine"),
        CheckDef(
            "torque_at_current_limit",
            "Torque at the current limit",
            "required",
            ">=",
            "Eq. (16) with Table 5",
            "engine",
        ),
        CheckDef("holding_magnification", "Holding torque magnification", "info", ">=", "Eq. (17)", "engine"),
        CheckDef("current_reduction_ratio", "Holding current reduction", "info", ">=", "Eq. (18)", "engine"),
        CheckDef(
            "total_stiffness_consistency",
            "Total stiffness against the bar rates",
            "required",
            "within",
            "Eq. (15) with Eq. (12)",
            "engine",
        ),
        CheckDef("roll_stiffness_split", "Roll stiffness split", "info", ">=", "Eq. (2)", "engine"),
        CheckDef("torque_rate_model", "Torque rate (transient model)", "required", ">=", "Fig. 15", "model"),
        CheckDef("torque_model", "Torque at the current limit (transient model)", "required", ">=", "Fig. 15", "model"),
        CheckDef("response_45deg", "45 deg response frequency (transient model)", "info", ">=", "Fig. 16", "model"),
        CheckDef("holding_current_ratio", "Holding current ratio (transient model)", "info", ">=", "Sec. 3.5", "model"),
        CheckDef("motor_fit", "Motor fits the packaging diameter", "required", "<=", "Sec. 2.2.2 a", "motor"),
        CheckDef(
            "roll_target",
            "Roll at the target lateral acceleration, ISO 4138 ramp (vehicle)",
            "required",
            "within",
            "Fig. 4, Eqs. (1)-(13), Sec. 4.1",
            "drive",
        ),
        CheckDef("mean_power", "Mean electrical power on the road mix (vehicle)", "required", "<=", "Fig. 24", "drive"),
        CheckDef("override", "Override weaker than computed", "warning", ">=", "", "spec"),
        CheckDef("plausible", "Spec value outside the usual range", "warning", "within", "", "spec"),
        CheckDef("weakened", "Requirement lowered by an input other than the spec", "warning", ">=", "", "spec"),
        CheckDef("targets_synthetic", "Targets from synthetic drive logs", "warning", ">=", "", "spec"),
        CheckDef("targets_provenance", "Origin of a targets fragment", "info", ">=", "", "spec"),
    )
}
"""Check id -> :class:`CheckDef`. ``override_<requirement id>`` checks share the ``override`` entry,
``plausible_<name>`` checks (:mod:`asc_sizing.sheet.plausibility`) the ``plausible`` entry,
``weakened_<requirement id>`` checks (:mod:`asc_sizing.sheet.overlays`) the ``weakened`` entry."""


FAMILIES = ("override", "plausible", "weakened")
"""Check ids ``<family>_<name>`` that share the registry entry of their family."""


def check_family(cid: str) -> str:
    """The registry key of check ``cid``: its family for ``override_*``, ``plausible_*`` and
    ``weakened_*`` ids."""
    for family in FAMILIES:
        if cid.startswith(family + "_"):
            return family
    return cid


CHECKS.update(
    {
        f"{d.id}_temperature": CheckDef(
            f"{d.id}_temperature", f"{d.title} at the worst temperature corner", "required", d.op, d.eq, d.source
        )
        for d in list(CHECKS.values())
        if d.level == "required"
    }
)
# ``<check>_temperature``: a required check at the worst operating-temperature corner
# (:mod:`asc_sizing.checks.temperature`, the rows in :mod:`asc_sizing.sheet.temperature`)


def check_def(cid: str) -> CheckDef:
    """The definition of check ``cid`` (``override_*``, ``plausible_*`` and ``weakened_*`` ids map to
    their family)."""
    return CHECKS[check_family(cid)]
