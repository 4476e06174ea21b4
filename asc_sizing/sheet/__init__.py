"""The requirement sheet: one layer over the physics (engine, model, motor) and the bench data.

The physics packages know nothing of this package; it composes their results into requirement
rows and checks, judges bench data against them and compares sheets.

Public names (stable)
---------------------
Types (:mod:`asc_sizing.sheet.types`, pure data)

* ``Sheet(config_path, config_sha256, actuators, strict)`` with ``passed``, ``verdict``,
  ``actuator(axle)``; ``ActuatorSheet(axle, requirements, checks, beta_table, extra)`` with
  ``requirement(id)``, ``check(id)``.
* ``Requirement(id, label, kind, computed, value, unit, condition, source, basis,
  override_reason, tolerance, setup)``; ``condition`` is a ``Condition(quantity, value, unit)``
  or None, ``condition_text`` the column text ("at 40 A", "both bar ends fixed").
* ``Check(id, passed, value, limit, unit, level, op, eq, expression, terms, notes)``: the
  content of a judged relation; ``terms`` are ``Term(name, value, unit, symbol)``;
  ``check.term(name)`` reads one; ``check.detail`` is its sentence (:mod:`~asc_sizing.sheet.wording`).

Registries (:mod:`asc_sizing.sheet.registry`)

* ``REQUIREMENTS``: id -> ``RequirementDef(id, label, kind, unit, si_unit, condition,
  condition_unit)``; ``CHECKS``: id -> ``CheckDef(id, title, level, op, eq, source)``.

Building and judging (loaded on first use)

* ``build_sheet(cfg, config_path, raw, strict=False, model_results=None)`` -> ``Sheet``;
  ``torque_requirement(cfg, axle)`` -> the torque row alone (engine only).
* ``run_check(cfg, path, raw, bench, strict=False, model=True)`` -> ``CheckReport``;
  ``evaluate(sheet, measurements)``, ``judge(requirement, measurement, condition)``.
* ``run_diff(base, new, bench=None, strict=False)`` -> ``DiffReport``; ``compare(base_sheet,
  new_sheet, measurements=None, bench_files=(), strict=False)``.

Adding a check
--------------
1. Register its id: a ``CheckDef`` in :data:`asc_sizing.sheet.registry.CHECKS` (level, op, eq).
2. Write ``@axle_check def my_check(ctx: AxleContext) -> list[Check]`` in
   :mod:`asc_sizing.sheet.checks` (or any module imported by it), building rows with
   ``make_check(id, passed, value, limit, unit, expression, terms)``.
3. Optionally give it its own sentence with ``@describes("my_check")`` in
   :mod:`asc_sizing.sheet.wording`; otherwise the generic sentence lists its terms.
4. A costly computation shared by both actuators (a vehicle-in-the-loop run, say): register
   ``@sheet_batch("drive") def drive_batch(cfg) -> results`` and read ``ctx.batch("drive")`` in
   the check; it runs once per sheet.

Every renderer (table, Markdown, JSON, JUnit) then shows it. Output formats are registered in
:mod:`asc_sizing.render.registry`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from asc_sizing._lazy import lazy_exports
from asc_sizing.sheet.registry import CHECKS, REQUIREMENTS, CheckDef, RequirementDef, check_def, requirement_def
from asc_sizing.sheet.types import (
    ActuatorSheet,
    BetaTable,
    Check,
    Condition,
    Kind,
    Level,
    Op,
    Requirement,
    Sheet,
    Term,
)

if TYPE_CHECKING:
    from asc_sizing.sheet.build import build_sheet as build_sheet
    from asc_sizing.sheet.build import torque_requirement as torque_requirement
    from asc_sizing.sheet.check import run_check as run_check
    from asc_sizing.sheet.checks import AxleContext as AxleContext
    from asc_sizing.sheet.checks import axle_check as axle_check
    from asc_sizing.sheet.checks import make_check as make_check
    from asc_sizing.sheet.checks import sheet_batch as sheet_batch
    from asc_sizing.sheet.diff import DiffReport as DiffReport
    from asc_sizing.sheet.diff import compare as compare
    from asc_sizing.sheet.diff import run_diff as run_diff
    from asc_sizing.sheet.verdict import CheckReport as CheckReport
    from asc_sizing.sheet.verdict import RequirementCheck as RequirementCheck
    from asc_sizing.sheet.verdict import evaluate as evaluate
    from asc_sizing.sheet.verdict import judge as judge
    from asc_sizing.sheet.wording import check_detail as check_detail
    from asc_sizing.sheet.wording import describes as describes

__all__ = [
    "CHECKS",
    "REQUIREMENTS",
    "ActuatorSheet",
    "AxleContext",
    "BetaTable",
    "Check",
    "CheckDef",
    "CheckReport",
    "Condition",
    "DiffReport",
    "Kind",
    "Level",
    "Op",
    "Requirement",
    "RequirementCheck",
    "RequirementDef",
    "Sheet",
    "Term",
    "axle_check",
    "build_sheet",
    "check_def",
    "check_detail",
    "compare",
    "describes",
    "evaluate",
    "judge",
    "make_check",
    "requirement_def",
    "run_check",
    "run_diff",
    "sheet_batch",
    "torque_requirement",
]
__getattr__, __dir__ = lazy_exports(__name__, __file__, globals())
