"""What drives the vehicle: time, lateral acceleration, speed, steering angle, road segments.

A drive log is a CSV in the bench-trace conventions (docs/bench-data.md): a ``time [s]``
column, ``lateral_acceleration [m/s^2]``, optionally ``speed [km/h]`` and
``steering_angle [deg]`` (the steering-wheel angle), each with its unit in the header, which any
unit of the same dimension may replace. Problems name file, line and column.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

LOG_CHANNELS = {
    "time": "s",
    "lateral_acceleration": "m/s^2",
    "speed": "m/s",
    "steering_angle": "rad",
}
_ALIASES = {"t": "time", "a_y": "lateral_acceleration", "ay": "lateral_acceleration", "steering": "steering_angle"}
STEP_BYTES = 200.0
"""Memory of one control step of a drive: the inputs, the controller's and the kernel's arrays,
the record [bytes] (measured: about 75 bytes a step on long drives, 150 on drives recorded at
every step)."""


def check_steps(
    n: float, limit=None, bytes_per_step: float = STEP_BYTES, unit: str = "control steps", rounding=round
) -> int:
    """``rounding(n)`` steps as an int, after ``limit(steps, bytes_per_step, unit)`` has judged them
    (it raises when the run is too long); an ``n`` that is no finite number is judged as the
    largest."""
    steps = int(rounding(n)) if np.isfinite(n) and 0 <= n < 2**62 else 2**62
    if limit is not None:
        limit(steps, bytes_per_step, unit)
    return steps


@dataclass
class DriveInputs:
    """Inputs of a drive sampled at the control step.

    Attributes
    ----------
    name : manoeuvre or file name
    dt : sample step [s]
    a_y : lateral acceleration of each step [m/s^2], shape (N,)
    speed : [m/s] or None
    steering : steering-wheel angle [rad] or None
    segment : index into ``segments`` of each step (int64)
    segments : names of the segments (road classes), one for a single manoeuvre
    lateral_acceleration_at : where ``a_y`` acts: ``"roll_axis"`` (the built-in manoeuvres and the
        road mix: the single-track model's path acceleration) or ``"centre_of_gravity"`` (a log
        measured at the sprung mass's centre of gravity)
    """

    name: str
    dt: float
    a_y: np.ndarray
    speed: np.ndarray | None = None
    steering: np.ndarray | None = None
    segment: np.ndarray | None = None
    segments: tuple[str, ...] = ("all",)
    meta: dict = field(default_factory=dict)
    lateral_acceleration_at: str = "roll_axis"

    def __post_init__(self):
        self.a_y = np.ascontiguousarray(self.a_y, dtype=float)
        if self.segment is None:
            self.segment = np.zeros(self.a_y.shape[0], dtype=np.int64)

    @property
    def n_steps(self) -> int:
        return int(self.a_y.shape[0])

    @property
    def t(self) -> np.ndarray:
        return np.arange(self.n_steps) * self.dt

    @property
    def distance(self) -> float | None:
        """Distance driven [m] (None without speed)."""
        return None if self.speed is None else float(np.sum(self.speed) * self.dt)


def resample(t: np.ndarray, values: np.ndarray, dt: float) -> np.ndarray:
    """Linear interpolation of a logged channel onto the control steps ``t[0] + k*dt``."""
    n = int(np.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    return np.interp(t[0] + np.arange(n) * dt, t, values)


def _plain_column(rows, j: int) -> np.ndarray | None:
    """Column ``j`` of ``rows`` as floats when every cell is a plain finite number, else None (the
    caller then checks cell by cell, for the messages).

    ``float`` of an ASCII text without underscores is finite exactly when the text is a number of
    the readers' grammar (sign, digits, point, exponent; surrounding blanks): one pass of ``float``
    over the column, the same values the check of each cell would give, at a fraction of its cost.
    """
    texts = [row[j] for row in rows]
    joined = "".join(texts)
    if not joined.isascii() or "_" in joined:
        return None
    try:
        vals = np.fromiter(map(float, texts), float, len(texts))
    except ValueError:
        return None
    return vals if np.isfinite(vals).all() else None


def read_log(path: str | Path, dt: float, lateral_acceleration_at: str = "roll_axis", limit=None) -> DriveInputs:
    """Read a drive log (CSV) and resample it to the control step ``dt`` [s]; its lateral
    acceleration was measured at ``lateral_acceleration_at`` (``drive.log_lateral_acceleration_at``);
    ``limit`` judges the number of control steps before they are made (:func:`check_steps`).

    Raises :class:`~asc_sizing.schema.loader.InputError` on a missing file, a missing or
    unit-less column, a bad number, a value beyond its channel's plausible range
    (:data:`asc_sizing.io.columns.LIMITS`), or a time column that does not increase.
    """
    import re

    from asc_sizing.bench import MAX_PROBLEMS, channel_columns, number_problem, read_table
    from asc_sizing.io.columns import ColumnKind
    from asc_sizing.schema.loader import InputError, Problem

    def norm(name: str) -> str:
        key = re.sub(r"[\s\-]+", "_", name.strip().lower())
        return _ALIASES.get(key, key)

    table = read_table(path, frozenset(), text_rows=True)
    file = table.file
    columns, _ignored = channel_columns(table, LOG_CHANNELS, norm)
    problems: list[Problem] = []
    for need in ("time", "lateral_acceleration"):
        if need not in columns:
            h = table.header[0]
            problems.append(
                Problem(file, h.line, None, need, f"a drive log needs a '{need} [{LOG_CHANNELS[need]}]' column")
            )
    if problems:
        raise InputError(problems)
    data = {}
    for name, (j, factor) in columns.items():
        vals = _plain_column(table.rows, j)
        if vals is None:  # a cell that is no plain number: checked cell by cell, for the messages
            vals = np.empty(len(table.rows))
            for r, row in enumerate(table.rows):
                text = row[j].strip()
                why = number_problem(text)
                if why:
                    if len(problems) < MAX_PROBLEMS:
                        problems.append(table.problem(r, j, why))
                    continue
                vals[r] = float(text)
        if not problems:  # the plausible range holds on both paths
            where = lambda i, why, j=j: table.problem(i, j, why)  # noqa: E731
            ColumnKind(name, table.header[j].text, factor, file_name=file).checked(vals, where=where)
        data[name] = vals * factor
    if problems:
        raise InputError(problems)
    t = data["time"]
    if t.shape[0] < 2:
        raise InputError([Problem(file, table.lines[0], None, "time", "a drive log needs at least two rows")])
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        r = int(bad[0]) + 1
        raise InputError([table.problem(r, columns["time"][0], "time must increase from row to row")])
    check_steps((t[-1] - t[0]) / dt + 1, limit, rounding=math.floor)
    out = {k: resample(t, v, dt) for k, v in data.items() if k != "time"}
    return DriveInputs(
        name=Path(path).name,
        dt=dt,
        a_y=out["lateral_acceleration"],
        speed=out.get("speed"),
        steering=out.get("steering_angle"),
        lateral_acceleration_at=lateral_acceleration_at,
    )
