"""Data that bench files turn into: measured items (Table 4 rows) and recorded traces (Fig. 14).

Every value is SI (N*m, N*m/s, N*m/rad, m, A, V, s, rad); renderers convert for display.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from asc_sizing.requirements import REQUIREMENTS

# requirement id -> SI unit of the measured value (the sheet's ids, Table 2)
MEASURED_UNITS: dict[str, str] = {d.id: d.si_unit for d in REQUIREMENTS.values()}
# requirement id -> (SI unit, name) of its numeric test condition
CONDITION_UNITS: dict[str, tuple[str, str]] = {
    d.id: (d.condition_unit, d.condition) for d in REQUIREMENTS.values() if d.condition is not None
}
ACTUATORS = ("front", "rear")


@dataclass(frozen=True)
class Measurement:
    """One measured item: a Table 4 row, or a figure extracted from a trace.

    ``value`` and ``uncertainty`` (one standard uncertainty, ``None`` when not known) are SI in
    :data:`MEASURED_UNITS` of ``id``; ``condition`` is the SI value of the test condition
    (current [A] for ``torque``, voltage [V] for ``torque_rate``) or ``None`` when not stated.
    ``usable`` is False when the trace could not be judged; ``detail`` then says why.
    """

    actuator: str
    id: str
    value: float | None
    source: str  # "file:line" of the row, or the trace file
    condition: float | None = None
    condition_text: str = ""
    uncertainty: float | None = None
    usable: bool = True
    detail: str = ""
    written: str = ""  # the value as written in the file ("665 N*m"), for summary rows


@dataclass(frozen=True)
class Trace:
    """A recorded bench test: a time column and the channels it recorded, SI.

    ``test`` is ``voltage_step``, ``current_limit``, ``stiffness`` or ``sine``; ``conditions``
    holds the SI values stated in the file or on the command line (``step_voltage`` [V],
    ``current_limit`` [A], ``amplitude`` [N*m], ``frequency`` [Hz]).
    """

    file: str
    test: str
    actuator: str
    t: Any  # numpy array [s], strictly increasing
    channels: dict[str, Any]  # name -> numpy array, SI
    conditions: dict[str, float] = field(default_factory=dict)
    notes: tuple[str, ...] = ()

    def has(self, name: str) -> bool:
        return name in self.channels
