"""The requirement ids of the sheet and what they mean: one typed registry (Table 2).

Every module that names a requirement (the sheet builder, the bench readers and verdict, the
spec diff, the renderers) reads its label, units and test condition from :data:`REQUIREMENTS`.
The registry depends on nothing else in the package, so the bench readers can use it without
importing the sheet.

To add a requirement: add a :class:`RequirementDef` to :data:`REQUIREMENTS` and build its row
in :func:`asc_sizing.sheet.build.axle_requirements`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal


@dataclass(frozen=True)
class RequirementDef:
    """What a requirement id stands for.

    Attributes
    ----------
    id : str
        The id used in sheets, bench files and reports.
    label : str
        Row label of the sheet.
    kind : {"min", "max", "nominal"}
        How a measurement is judged against the requirement.
    unit : str
        Display unit of the sheet row.
    si_unit : str
        SI unit of a measured value of it (bench files are converted to this unit).
    condition : str or None
        Quantity of the numeric test condition (``"current"``, ``"voltage"``), None when the
        requirement has none.
    condition_unit : str or None
        SI unit of that condition.
    """

    id: str
    label: str
    kind: Literal["min", "max", "nominal"]
    unit: str
    si_unit: str
    condition: str | None = None
    condition_unit: str | None = None


REQUIREMENTS: dict[str, RequirementDef] = {
    d.id: d
    for d in (
        RequirementDef("torque", "Torque", "min", "N*m", "N*m", "current", "A"),
        RequirementDef("torque_rate", "Torque rate", "min", "N*m/s", "N*m/s", "voltage", "V"),
        RequirementDef("total_stiffness", "Total stiffness", "nominal", "N*m/deg", "N*m/rad"),
        RequirementDef("diameter", "Diameter", "max", "mm", "m"),
        RequirementDef("length", "Length (main body)", "max", "mm", "m"),
    )
}
"""Requirement id -> :class:`RequirementDef`, in sheet order."""


def requirement_def(rid: str) -> RequirementDef:
    """The definition of requirement ``rid`` (KeyError for an unknown id)."""
    return REQUIREMENTS[rid]
