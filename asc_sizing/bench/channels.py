"""The channels of a bench record and the trace they make, whatever the file format (CSV, MDF4,
Parquet): the known channels, test kinds and conditions, header names with units mapped to SI
channels (or through a channel map), the test kind and the conditions of a record, and the
checked :class:`~asc_sizing.bench.types.Trace`. Every problem is an
:class:`~asc_sizing.schema.loader.InputError` naming file, line and column.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from asc_sizing.bench._csv import Cell, Table
from asc_sizing.bench.types import ACTUATORS, Trace
from asc_sizing.schema.loader import InputError, Problem
from asc_sizing.units import UnitError, describe, parse_unit

# channel -> SI unit of its values
CHANNELS: dict[str, str] = {
    "time": "s",
    "voltage": "V",
    "current": "A",
    "torque": "N*m",
    "angle": "rad",
    "torque_ref": "N*m",
    "frequency": "Hz",
}


_ALIASES = {
    "t": "time",
    "torque_command": "torque_ref",
    "torque_cmd": "torque_ref",
    "reference_torque": "torque_ref",
    # the columns of the CSV that ``asc simulate -o`` writes
    "output_torque": "torque",
    "motor_current": "current",
    "output_angle": "angle",
}


# test kind -> channels it needs besides time (a tuple inside means "one of")
TESTS: dict[str, tuple] = {
    "voltage_step": ("torque",),
    "current_limit": ("torque",),
    "stiffness": ("torque", "angle"),
    "sine": ("torque", ("torque_ref", "voltage")),
}


# condition -> SI unit
CONDITIONS: dict[str, str] = {
    "step_voltage": "V",
    "current_limit": "A",
    "amplitude": "N*m",
    "frequency": "Hz",
}


TRACE_META = frozenset({"test", "actuator", *CONDITIONS})


_HEADER = re.compile(r"^\s*([^\[\]()]*?)\s*(?:\[([^\]]*)\]|\(([^)]*)\))\s*$")


# key of ``defaults``: the actuator of a record that states none (``--actuator`` and the
# ``# actuator:`` line first); the spec's only actuator for a single-axle system, else front
UNSTATED_ACTUATOR = "unstated_actuator"


def channel_key(name: str) -> str:
    """The channel key of a header name without its unit: lower case, ``_`` for blanks and
    dashes, the documented aliases resolved (``output_torque`` -> ``torque``)."""
    key = re.sub(r"[\s\-]+", "_", name.strip().lower())
    return _ALIASES.get(key, key)


def channel_name(header_text: str) -> str:
    """The channel key of a header cell (``Torque [N*m]`` -> ``torque``)."""
    m = _HEADER.match(header_text)
    return channel_key(m.group(1) if m else header_text)


def unit_problem(unit_text: str, expected: str) -> str | None:
    """Why ``unit_text`` is not a unit of the dimension of ``expected``, or None."""
    try:
        got = parse_unit(unit_text)
    except UnitError as exc:
        return str(exc)
    want = parse_unit(expected)
    if got.dim != want.dim:
        return f"unit {unit_text!r} has dimension {describe(got.dim)}, expected {describe(want.dim)} (e.g. {expected})"
    return None


def actuator_name(value: str, file: str, line: int | None, column: int | None, field: str) -> str:
    """``front`` or ``rear`` as written in ``value``; an InputError at ``file:line`` otherwise."""
    v = value.strip().lower()
    if v not in ACTUATORS:
        raise InputError(
            [Problem(file, line, column, field, f"unknown actuator {value.strip()!r}; expected front or rear")]
        )
    return v


def _cli_problem(key: str, message: str) -> InputError:
    return InputError([Problem("command line", None, None, f"--{key.replace('_', '-')}", message)])


def _condition(key: str, meta: dict[str, Cell], file: str, defaults: dict[str, str]) -> float | None:
    """A condition from the file's metadata or the command line, SI; both given and different
    is an error."""
    from asc_sizing.units import to_si

    unit = CONDITIONS[key]
    value = None
    if key in meta:
        m = meta[key]
        try:
            value = finite_condition(key, to_si(m.text, unit), m.text)
        except UnitError as exc:
            raise InputError([Problem(file, m.line, m.column, key, str(exc))]) from None
    if key in defaults:
        try:
            cli = finite_condition(key, to_si(defaults[key], unit), defaults[key])
        except UnitError as exc:
            raise _cli_problem(key, str(exc)) from None
        if value is not None and abs(cli - value) > 1e-9 * max(abs(value), 1.0):
            m = meta[key]
            raise InputError(
                [
                    Problem(
                        file,
                        m.line,
                        m.column,
                        key,
                        f"the file states {m.text.strip()} but the command line gives {defaults[key]}; drop one",
                    )
                ]
            )
        value = cli
    return value


def finite_condition(key: str, value: float, text: str) -> float:
    """A test condition must be a finite, positive quantity (a step of -40 A or 1e999 A is no test)."""
    import math

    if not math.isfinite(value):
        raise UnitError(f"{text.strip()[:40]!r} is not a finite {key.replace('_', ' ')}")
    if value <= 0:
        raise UnitError(f"{text.strip()[:40]!r}: the {key.replace('_', ' ')} must be positive (give its magnitude)")
    return value


def profile_channel(header_text: str, profile):
    """``(channel, spec)`` of the channel map entry whose name matches a header cell, or None."""
    m = _HEADER.match(header_text)
    recorded = (m.group(1) if m else header_text).strip().lower()
    whole = header_text.strip().lower()
    for channel, spec in profile.channels.items():
        name = spec.name.strip().lower()
        if name in (recorded, whole):
            return channel, spec
    return None


@dataclass(frozen=True)
class ColumnMap:
    """Where a channel's values come from and how they become SI: ``(raw*scale + offset)*factor``."""

    index: int  # field index in the file (or channel number of the source)
    factor: float
    scale: float = 1.0
    offset: float = 0.0
    label: str = ""


def map_columns(file: str, header: list[Cell], profile, channels: dict[str, str] | None = None, norm=None):
    """Channel -> :class:`ColumnMap` for the header cells of a record.

    With a channel map, its names are looked up first; any other cell is read by its documented
    name (``torque [N*m]``). Returns ``(columns, ignored header texts)``; unit problems raise.
    ``channels`` (channel key -> SI unit, default the bench channels) and ``norm`` (header name
    -> channel key) let other records with units in their header, such as drive logs, share it.
    """
    channels = CHANNELS if channels is None else channels
    norm = channel_key if norm is None else norm
    problems: list[Problem] = []
    columns: dict[str, ColumnMap] = {}
    ignored: list[str] = []
    for j, c in enumerate(header):
        m = _HEADER.match(c.text)
        unit_in_header = (m.group(2) if m.group(2) is not None else m.group(3)).strip() if m else None
        mapped = profile_channel(c.text, profile) if profile is not None else None
        scale, offset = 1.0, 0.0
        if mapped is not None:
            name, spec = mapped
            scale, offset = spec.scale, spec.offset
            unit_text = spec.unit if spec.unit is not None else unit_in_header
            if spec.unit is not None and unit_in_header and _factor(unit_in_header) != _factor(spec.unit):
                msg = f"the header says [{unit_in_header}] but the channel map gives unit {spec.unit!r}; drop one"
                problems.append(Problem(file, c.line, c.column, c.text, msg))
                continue
        else:
            name = norm(m.group(1) if m else c.text)
            unit_text = unit_in_header
            if name not in channels:
                ignored.append(c.text)
                continue
        if unit_text is None:
            example = f"{c.text.strip()} [{channels[name]}]"
            msg = f"column {name!r} needs its unit, e.g. '{example}' (or 'unit:' in the channel map)"
            problems.append(Problem(file, c.line, c.column, c.text, msg))
            continue
        why = unit_problem(unit_text, channels[name]) if unit_text else f"empty unit, expected e.g. {channels[name]}"
        if why:
            problems.append(Problem(file, c.line, c.column, c.text, why))
            continue
        if name in columns:
            problems.append(Problem(file, c.line, c.column, c.text, f"channel {name!r} appears twice"))
            continue
        columns[name] = ColumnMap(j, parse_unit(unit_text).factor, scale, offset, c.text)
    if profile is not None:
        for channel, spec in profile.channels.items():
            if channel not in columns:
                if not any(profile_channel(c.text, profile) == (channel, spec) for c in header):
                    h = header[0] if header else Cell("", 1, 1)
                    names = ", ".join(repr(c.text) for c in header[:8])
                    problems.append(
                        Problem(
                            file,
                            h.line,
                            None,
                            channel,
                            f"the channel map names {spec.name!r} for {channel}, but the record has no such "
                            f"channel (it has {names})",
                        )
                    )
    if problems:
        raise InputError(problems)
    return columns, ignored


def channel_columns(table: Table, channels: dict[str, str], norm) -> tuple[dict[str, tuple[int, float]], list[str]]:
    """The known channels of a header without a channel map: ``{channel: (field index, SI
    factor)}`` and the header texts left out (see :func:`map_columns`)."""
    columns, ignored = map_columns(table.file, table.header, None, channels, norm)
    return {name: (c.index, c.factor) for name, c in columns.items()}, ignored


def _factor(unit_text: str) -> float | None:
    try:
        return parse_unit(unit_text).factor
    except UnitError:
        return None


def test_kind(meta: dict[str, Cell], defaults: dict[str, str], file: str, h: Cell, inferred: str | None = None):
    """The test kind of a record: its ``test`` metadata, else the command line, else ``inferred``."""
    if "test" in meta:
        m = meta["test"]
        test, where = m.text.strip().lower(), (m.line, m.column)
        if "test" in defaults and defaults["test"].strip().lower() != test:
            raise InputError(
                [
                    Problem(
                        file, m.line, m.column, "test", f"the file says {test!r}, the command line {defaults['test']!r}"
                    )
                ]
            )
    elif "test" in defaults:
        test, where, file = defaults["test"].strip().lower(), (None, None), "command line"
    elif inferred is not None:
        test, where = inferred, (h.line, None)
    else:
        raise InputError(
            [
                Problem(
                    file,
                    h.line,
                    None,
                    "test",
                    f"the test kind is not stated; add a line '# test: KIND' above the header or pass --test "
                    f"({', '.join(TESTS)})",
                )
            ]
        )
    if test not in TESTS:
        field = "test" if file != "command line" else "--test"
        raise InputError([Problem(file, *where, field, f"unknown test {test!r}; expected one of {', '.join(TESTS)}")])
    return test


def unmapped_hint(header: list[Cell], profile) -> str:
    """How to name or map the columns of a record none of whose channels is known."""
    names = ", ".join(repr(c.text) for c in header[:6]) + (", ..." if len(header) > 6 else "")
    if profile is not None:
        return f"the record's columns are {names}; add the channel to the channel map"
    return (
        f"the record's columns are {names}; name the columns as documented ('time [s]', 'torque [N*m]'), or map "
        "them with a channel map: --profile rig.yaml (see docs/bench-data.md, e.g. configs/bench/profiles/)"
    )


def build_trace(file, test, meta, defaults, data, h, notes, ignored=(), time_where=None) -> Trace:
    """Check the SI channels of a record and its conditions, and make the :class:`Trace`.

    ``data`` holds numpy arrays by channel (``time`` among them, or none for a stiffness
    record); ``time_where(i)`` names the cell of row ``i`` when time does not increase there.
    """
    import numpy as np

    problems: list[Problem] = []
    for name, v in data.items():
        bad = np.flatnonzero(~np.isfinite(v))
        if bad.size:
            msg = f"channel {name!r}: {bad.size:,} values are not finite after scaling (first at sample {bad[0]})"
            problems.append(Problem(file, h.line, None, name, msg))
    if problems:
        raise InputError(problems)
    if "time" in data:
        t = data.pop("time")
        d = np.diff(t)
        bad = np.flatnonzero(~(d > 0))
        if bad.size:
            i = int(bad[0]) + 1
            if time_where is not None:
                p = time_where(i)
                p = Problem(
                    p.file,
                    p.line,
                    p.column,
                    p.field,
                    p.message + (f" ({bad.size:,} such rows)" if bad.size > 1 else ""),
                )
            else:
                p = Problem(file, None, None, "time", f"time must increase: sample {i} does not ({bad.size:,} such)")
            raise InputError([p])
    else:  # a quasi-static stiffness record may come without time: use the sample index
        t = np.arange(next(iter(data.values())).size, dtype=float)
    notes = list(notes) + [f"column {c!r} is not a known channel and was ignored" for c in ignored]
    conditions = {}
    for key in CONDITIONS:
        v = _condition(key, meta, file, defaults)
        if v is not None:
            conditions[key] = v
    if t.size < 2:
        raise InputError([Problem(file, h.line, None, "", f"only {t.size} sample; a trace needs many")])
    actuator = _meta_actuator(meta, defaults, file)
    if test == "voltage_step" and "step_voltage" not in conditions:
        from asc_sizing.bench.extract import step_level

        level = step_level(data["voltage"]) if "voltage" in data else 0.0
        if not level > 0:
            why = (
                "the voltage column stays at 0 V: state '# step_voltage: 17 V' or pass --step-voltage"
                if "voltage" in data
                else "a voltage_step test without a voltage column needs '# step_voltage: 17 V' or --step-voltage"
            )
            raise InputError([Problem(file, h.line, None, "step_voltage", why)])
        conditions["step_voltage"] = level
        notes.append(f"step voltage {level:.4g} V read from the voltage column")
    if test == "current_limit" and "current_limit" not in conditions and "current" not in data:
        raise InputError(
            [
                Problem(
                    file,
                    h.line,
                    None,
                    "current_limit",
                    "a current_limit test without a current column needs '# current_limit: 40 A' or --current-limit",
                )
            ]
        )
    return Trace(file, test, actuator, t, data, conditions, tuple(notes))


def _meta_actuator(meta: dict[str, Cell], defaults: dict[str, str], file: str) -> str:
    if "actuator" in meta:
        m = meta["actuator"]
        return actuator_name(m.text, file, m.line, m.column, "actuator")
    if "actuator" in defaults:
        return actuator_name(defaults["actuator"], "command line", None, None, "--actuator")
    return defaults.get(UNSTATED_ACTUATOR, "front")
