"""Checks of the data columns of a record (drive logs, fleet logs): what a column's type may be,
how a timestamp is converted, which values are plausible at all, and how missing samples are
counted.

* **Types.** A channel is a column of numbers (integers, floats, decimals). The time channel may
  also be a timestamp or a duration column: it is converted to seconds with the column's own unit
  (``timestamp[us]`` ticks are microseconds), never read as raw ticks. A column of text, lists,
  booleans or anything else is refused with its name and type.
* **Missing samples.** NaN, infinite and null samples are counted per channel and reported; the
  statistics leave those samples out (they never turn into ``nan`` in a result).
* **Plausible ranges** (:data:`LIMITS`, SI). A finite value beyond its channel's limit is no
  measurement but a unit or scaling error (``time [s]`` holding milliseconds since 1970,
  ``lateral_acceleration`` in mm/s^2): the record is refused with the first such value.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.io.problems import InputError, Problem

LIMITS = {
    "time": 1e12,  # [s] about 31,700 years: seconds since 1970 pass, milliseconds since 1970 do not
    "speed": 150.0,  # [m/s] 540 km/h
    "steering_angle": 50.0,  # [rad] about 8 turns of the steering wheel
    "lateral_acceleration": 100.0,  # [m/s^2] about 10 g0
}
"""Largest magnitude of each channel that a log can hold [SI]."""

_TICKS = {"s": 1.0, "ms": 1e-3, "us": 1e-6, "ns": 1e-9}


def _type_name(t) -> str:
    """A column type in words: ``text``, ``lists (list<element: double>)``, ``true/false values``."""
    import pyarrow as pa

    if pa.types.is_string(t) or pa.types.is_large_string(t):
        return "text"
    if pa.types.is_boolean(t):
        return "true/false values"
    if pa.types.is_null(t):
        return "no values (null)"
    for test, word in (
        (pa.types.is_list, "lists"),
        (pa.types.is_large_list, "lists"),
        (pa.types.is_fixed_size_list, "lists"),
        (pa.types.is_struct, "records"),
        (pa.types.is_map, "maps"),
        (pa.types.is_binary, "bytes"),
    ):
        if test(t):
            return f"{word} ({str(t)[:60]})"
    return str(t)[:60]


@dataclass
class ColumnKind:
    """How the values of one channel column are read: ``factor`` to SI (the header's unit, or 1
    for a timestamp converted here) and the tally of its missing samples."""

    channel: str
    name: str  # column name in the file
    factor: float
    ticks: float | None = None  # [s] per tick of a timestamp or duration column
    missing: int = 0  # NaN, infinite or null samples so far
    file_name: str = ""  # the file, for messages

    def values(self, array, row: int = 0) -> np.ndarray:
        """The column's values (a pyarrow array, or numpy) as float64 in the unit ``factor``
        turns to SI; refuses a value beyond the channel's plausible range (``row``: the index of
        the first value, for the message)."""
        if self.ticks is not None:
            import pyarrow as pa

            ints = array.cast(pa.int64()).to_numpy(zero_copy_only=False)
            x = np.asarray(ints, dtype=float) * self.ticks
        elif hasattr(array, "to_numpy"):
            x = np.asarray(array.to_numpy(zero_copy_only=False), dtype=float)
        else:
            x = np.asarray(array, dtype=float)
        return self.checked(x, row)

    def checked(self, x: np.ndarray, row: int = 0, where=None) -> np.ndarray:
        """Count ``x``'s missing samples and refuse an implausible one; ``where(i)`` names the
        place of sample ``i`` in messages (default: the row)."""
        finite = np.isfinite(x)
        n_bad = x.size - int(np.count_nonzero(finite))
        self.missing += n_bad
        limit = LIMITS.get(self.channel)
        if limit is not None:
            big = finite & (np.abs(x) * abs(self.factor) > limit)
            if big.any():
                i = int(np.argmax(big))
                raise InputError([self.implausible(float(x[i]), row + i, where)])
        return x

    def implausible(self, value: float, index: int, where=None) -> Problem:
        """The problem of ``value`` (in the column's unit) beyond the channel's limit."""
        si = value * self.factor
        limit = LIMITS[self.channel]
        unit = {"time": "s", "speed": "m/s", "steering_angle": "rad", "lateral_acceleration": "m/s^2"}[self.channel]
        why = (
            f"{value:.6g} ({si:.6g} {unit}) lies beyond the plausible range of {self.channel}, "
            f"+/-{limit:g} {unit}: is the unit right?"
        )
        if where is not None:
            return where(index, why)
        return Problem(self.file_name, None, None, self.name, f"row {index + 1}: {why}")

    def missing_note(self) -> str | None:
        """``'lateral_acceleration [m/s^2]': 12 missing samples (NaN, infinite or null)`` or None."""
        if not self.missing:
            return None
        return f"column {self.name!r}: {self.missing:,} missing samples (NaN, infinite or null) left out"


def column_kinds(schema, columns, file: str) -> list[ColumnKind]:
    """The :class:`ColumnKind` of each resolved channel column (``columns``: objects with ``name``
    and ``factor``, in channel order time, speed, steering angle, lateral acceleration) from a
    pyarrow ``schema``; a column of the wrong type is an :class:`InputError` naming it."""
    import pyarrow as pa

    channels = ("time", "speed", "steering_angle", "lateral_acceleration")
    out, problems = [], []
    for channel, col in zip(channels, columns):
        t = schema.field(col.name).type
        if pa.types.is_dictionary(t):
            t = t.value_type
        kind = ColumnKind(channel, col.name, col.factor, file_name=file)
        if pa.types.is_timestamp(t) or pa.types.is_duration(t):
            if channel != "time":
                problems.append(Problem(file, None, None, col.name, f"holds {_type_name(t)}, expected numbers"))
                continue
            kind.factor, kind.ticks = 1.0, _TICKS[t.unit]
        elif pa.types.is_date(t) or pa.types.is_time(t):
            problems.append(
                Problem(file, None, None, col.name, f"holds {_type_name(t)}; a time column is a timestamp or numbers")
            )
            continue
        elif not (pa.types.is_integer(t) or pa.types.is_floating(t) or pa.types.is_decimal(t)):
            problems.append(Problem(file, None, None, col.name, f"holds {_type_name(t)}, expected numbers"))
            continue
        out.append(kind)
    if problems:
        raise InputError(problems)
    return out


def plain_kinds(columns, file: str) -> list[ColumnKind]:
    """The :class:`ColumnKind` of channel columns read as text numbers (a CSV)."""
    channels = ("time", "speed", "steering_angle", "lateral_acceleration")
    return [ColumnKind(ch, c.name, c.factor, file_name=file) for ch, c in zip(channels, columns)]
