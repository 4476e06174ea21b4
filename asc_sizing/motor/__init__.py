"""Motor slot/pole selection, rotor inertia and magnet-arc (cogging) study (Sec. 2.2.2, Figs. 11-13).

Modules: :mod:`~asc_sizing.motor.spec` (design assumptions of the config),
:mod:`~asc_sizing.motor.winding` (slot/pole rules, winding factor), :mod:`~asc_sizing.motor.field`
(magnet field, Carter coefficient, slot permeance), :mod:`~asc_sizing.motor.sizing` (candidate
sizing and selection, Fig. 12), :mod:`~asc_sizing.motor.inertia`, :mod:`~asc_sizing.motor.cogging`
(Fig. 13), :mod:`~asc_sizing.motor.study` (everything for one actuator) and
:mod:`~asc_sizing.motor.checks` (the ``motor_fit`` check of the requirement sheet).

The package import stays light (the spec schema imports :mod:`~asc_sizing.motor.spec`); the
public functions below load their module, and numpy, on first use.
"""

from __future__ import annotations

from asc_sizing._lazy import lazy_exports

_EXPORTS = {
    "MotorDesignSpec": "spec",
    "motor_checks": "checks",
    "motor_study": "study",
    "MotorStudy": "study",
    "size_candidates": "sizing",
    "select_candidate": "sizing",
    "motor_torque_required": "sizing",
    "torque_constant_required": "sizing",
    "MotorCandidate": "sizing",
}

__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
