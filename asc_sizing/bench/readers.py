"""Readers for the two kinds of bench file (documented in docs/bench-data.md).

* a **summary** CSV in the style of Table 4: one measured item per row, columns ``id``,
  ``value``, ``unit`` and optionally ``condition``, ``actuator``, ``note``;
* a **trace** CSV as recorded on the bench of Fig. 14: a ``time [s]`` column and whichever of
  ``voltage``, ``current``, ``torque``, ``angle``, ``torque_ref``, ``frequency`` the test
  recorded, each with its unit in the header; the test kind and its conditions as
  ``# key: value`` lines above the header or given on the command line.

:func:`read_bench` tells the two apart by the header. Every problem is an
:class:`~asc_sizing.spec.loader.InputError` naming file, line and column.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from asc_sizing.bench._csv import MAX_PROBLEMS, Cell, Table, counted, number_problem, read_table
from asc_sizing.bench.types import ACTUATORS, CONDITION_UNITS, MEASURED_UNITS, Measurement, Trace
from asc_sizing.spec.loader import InputError, Problem
from asc_sizing.units import UnitError, describe, parse_quantity, parse_unit

SUMMARY_REQUIRED = ("id", "value", "unit")
SUMMARY_OPTIONAL = ("condition", "actuator", "note")
SUMMARY_META = frozenset({"actuator"})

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
# the column layout of an ``asc simulate`` step export: its test kind needs no metadata line
_SIMULATE_STEP = ("voltage", "t", "supply_voltage", "drive_voltage", "motor_current", "output_torque")
# metadata keys that give the sample rate [Hz] or the sample interval [s] of a record without time
_RATE_KEYS = ("sample_rate", "sampling_rate", "samplerate", "sample_frequency", "abtastrate", "abtastfrequenz", "fs")
_INTERVAL_KEYS = ("sample_interval", "sampling_interval", "sample_time", "abtastintervall", "abtastzeit", "dt")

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


def _norm(name: str) -> str:
    key = re.sub(r"[\s\-]+", "_", name.strip().lower())
    return _ALIASES.get(key, key)


def _channel_name(header_text: str) -> str:
    m = _HEADER.match(header_text)
    return _norm(m.group(1) if m else header_text)


def is_trace_header(table: Table, profile=None) -> bool:
    """A trace has a time or an angle column (or a column of the channel map, or numeric rows);
    a summary has id and value."""
    names = {_channel_name(c.text) for c in table.header}
    if "id" in names and "value" in names:
        return False
    if "time" in names or "angle" in names:
        return True
    if profile is not None and any(_profile_channel(c.text, profile) for c in table.header):
        return True
    return "id" not in names


MDF_SUFFIXES = (".mf4", ".mdf", ".dat")
PARQUET_SUFFIXES = (".parquet", ".pq")


def read_bench(
    path: str | Path, defaults: dict[str, str] | None = None, profile=None, decimal: str | None = None
) -> list[Measurement] | Trace:
    """Read a summary (returns its measurements) or a trace (returns the :class:`Trace`).

    ``defaults`` are conditions from the command line (``test``, ``actuator``,
    ``step_voltage``...), as text such as ``"17 V"``; they apply where the file states none.
    ``profile`` is a channel map (:class:`~asc_sizing.spec.bench_profile.BenchProfileSpec`),
    ``decimal`` the decimal mark of a CSV file (default: detected). MDF4 (``.mf4``, ``.mdf``) and
    Parquet (``.parquet``) files are read by :mod:`asc_sizing.bench.mdf` and
    :mod:`asc_sizing.bench.parquet` (optional extras).
    """
    defaults = _with_profile_conditions(defaults or {}, profile)
    suffix = Path(path).suffix.lower()
    if suffix in MDF_SUFFIXES[:2]:
        from asc_sizing.bench.mdf import read_mdf

        return read_mdf(path, defaults, profile)
    if suffix in PARQUET_SUFFIXES:
        from asc_sizing.bench.parquet import read_parquet

        return read_parquet(path, defaults, profile)
    table = _read_csv(path, SUMMARY_META | TRACE_META, profile, decimal)
    if is_trace_header(table, profile):
        return _trace(table, defaults, profile)
    return _summary(table, defaults)


def _read_csv(path, keys, profile, decimal) -> Table:
    delim = None
    if profile is not None:
        decimal = decimal or profile.decimal
        delim = {"tab": "\t"}.get(profile.delimiter, profile.delimiter) if profile.delimiter else None
    return read_table(path, keys, decimal=decimal, delimiter=delim)


def _with_profile_conditions(defaults: dict[str, str], profile) -> dict[str, str]:
    """Command-line conditions, completed by the channel map's ``conditions`` (the command line
    wins)."""
    if profile is None or not profile.conditions:
        return defaults
    return {**profile.conditions, **defaults}


def read_summary(path: str | Path, defaults: dict[str, str] | None = None) -> list[Measurement]:
    """Read a Table 4 style summary CSV into measurements (SI values)."""
    return _summary(read_table(path, SUMMARY_META), defaults or {})


def read_trace(
    path: str | Path, defaults: dict[str, str] | None = None, profile=None, decimal: str | None = None
) -> Trace:
    """Read a recorded trace CSV (SI channels, conditions from the file or ``defaults``)."""
    got = read_bench(path, defaults, profile, decimal)
    if not isinstance(got, Trace):
        raise InputError([Problem(str(path), None, None, "", "expected a trace (a time column), got a summary")])
    return got


# ---------------------------------------------------------------- shared pieces
def _unit_problem(unit_text: str, expected: str) -> str | None:
    """Why ``unit_text`` is not a unit of the dimension of ``expected``, or None."""
    try:
        got = parse_unit(unit_text)
    except UnitError as exc:
        return str(exc)
    want = parse_unit(expected)
    if got.dim != want.dim:
        return f"unit {unit_text!r} has dimension {describe(got.dim)}, expected {describe(want.dim)} (e.g. {expected})"
    return None


def _actuator(value: str, file: str, line: int | None, column: int | None, field: str) -> str:
    v = value.strip().lower()
    if v not in ACTUATORS:
        raise InputError(
            [Problem(file, line, column, field, f"unknown actuator {value.strip()!r}; expected front or rear")]
        )
    return v


def _file_actuator(table: Table, defaults: dict[str, str]) -> str:
    """The actuator a file is about: its ``# actuator:`` line, else ``--actuator``, else front."""
    if "actuator" in table.meta:
        m = table.meta["actuator"]
        stated = _actuator(m.text, table.file, m.line, m.column, "actuator")
        if "actuator" in defaults and defaults["actuator"].strip().lower() != stated:
            raise InputError(
                [
                    Problem(
                        table.file,
                        m.line,
                        m.column,
                        "actuator",
                        f"the file says {stated!r}, the command line --actuator {defaults['actuator'].strip()!r}; "
                        "drop one",
                    )
                ]
            )
        return stated
    if "actuator" in defaults:
        return _actuator(defaults["actuator"], "command line", None, None, "--actuator")
    return defaults.get(UNSTATED_ACTUATOR, "front")


def _cli_problem(key: str, message: str) -> InputError:
    return InputError([Problem("command line", None, None, f"--{key.replace('_', '-')}", message)])


# ---------------------------------------------------------------- summary (Table 4)
def _summary(table: Table, defaults: dict[str, str]) -> list[Measurement]:
    file = table.file
    cols: dict[str, int] = {}
    problems: list[Problem] = []
    known = SUMMARY_REQUIRED + SUMMARY_OPTIONAL
    for j, c in enumerate(table.header):
        name = _norm(c.text)
        if name not in known:
            problems.append(
                Problem(file, c.line, c.column, c.text, f"unknown column {c.text!r}; a summary has {', '.join(known)}")
            )
        elif name in cols:
            problems.append(Problem(file, c.line, c.column, c.text, f"column {name!r} appears twice"))
        else:
            cols[name] = j
    for name in SUMMARY_REQUIRED:
        if name not in cols and not problems:
            h = table.header[0]
            problems.append(
                Problem(file, h.line, None, name, f"missing column {name!r}; a summary needs id, value, unit")
            )
    if problems:
        raise InputError(problems)

    default_actuator = _file_actuator(table, defaults)

    out: list[Measurement] = []
    for i, fields in enumerate(table.rows):
        line = table.lines[i]
        rid = fields[cols["id"]].strip()
        if rid not in MEASURED_UNITS:
            problems.append(
                table.problem(i, cols["id"], f"unknown id {rid!r}; expected one of {', '.join(MEASURED_UNITS)}")
            )
            continue
        why = number_problem(fields[cols["value"]])
        if why:
            problems.append(table.problem(i, cols["value"], why))
            continue
        unit_text = fields[cols["unit"]].strip()
        if not unit_text:
            problems.append(table.problem(i, cols["unit"], f"empty; expected a unit such as {MEASURED_UNITS[rid]}"))
            continue
        why = _unit_problem(unit_text, MEASURED_UNITS[rid])
        if why:
            problems.append(table.problem(i, cols["unit"], f"{rid}: {why}"))
            continue
        value = float(fields[cols["value"]]) * parse_unit(unit_text).factor

        actuator = default_actuator
        if "actuator" in cols and fields[cols["actuator"]].strip():
            c = table.cell(i, cols["actuator"])
            try:
                actuator = _actuator(c.text, file, c.line, c.column, "actuator")
            except InputError as exc:
                problems.extend(exc.problems)
                continue

        cond_text = fields[cols["condition"]].strip() if "condition" in cols else ""
        condition = None
        if cond_text and rid in CONDITION_UNITS:
            unit, what = CONDITION_UNITS[rid]
            try:
                number, got = parse_quantity(cond_text)
                if got is None:
                    raise UnitError(f"the condition needs its unit, e.g. '{cond_text} {unit}'")
                if got.dim != parse_unit(unit).dim:
                    raise UnitError(f"expected a {what} in {unit} (the sheet states {rid} at a {what})")
                condition = number * got.factor
            except UnitError as exc:
                problems.append(table.problem(i, cols["condition"], f"{rid} condition {cond_text!r}: {exc}"))
                continue
        note = fields[cols["note"]].strip() if "note" in cols else ""
        out.append(
            Measurement(
                actuator=actuator,
                id=rid,
                value=value,
                source=f"{file}:{line}",
                condition=condition,
                condition_text=cond_text,
                detail=note,
                written=f"{fields[cols['value']].strip()} {unit_text}",
            )
        )
    if problems:
        raise InputError(counted(problems[:MAX_PROBLEMS], len(problems)))
    return out


# ---------------------------------------------------------------- traces (Fig. 14)
def _condition(key: str, meta: dict[str, Cell], file: str, defaults: dict[str, str]) -> float | None:
    """A condition from the file's metadata or the command line, SI; both given and different
    is an error."""
    from asc_sizing.units import to_si

    unit = CONDITIONS[key]
    value = None
    if key in meta:
        m = meta[key]
        try:
            value = _finite_condition(key, to_si(m.text, unit), m.text)
        except UnitError as exc:
            raise InputError([Problem(file, m.line, m.column, key, str(exc))]) from None
    if key in defaults:
        try:
            cli = _finite_condition(key, to_si(defaults[key], unit), defaults[key])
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


def _finite_condition(key: str, value: float, text: str) -> float:
    """A test condition must be a finite, positive quantity (a step of -40 A or 1e999 A is no test)."""
    import math

    if not math.isfinite(value):
        raise UnitError(f"{text.strip()[:40]!r} is not a finite {key.replace('_', ' ')}")
    if value <= 0:
        raise UnitError(f"{text.strip()[:40]!r}: the {key.replace('_', ' ')} must be positive (give its magnitude)")
    return value


def _profile_channel(header_text: str, profile):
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
    norm = _norm if norm is None else norm
    problems: list[Problem] = []
    columns: dict[str, ColumnMap] = {}
    ignored: list[str] = []
    for j, c in enumerate(header):
        m = _HEADER.match(c.text)
        unit_in_header = (m.group(2) if m.group(2) is not None else m.group(3)).strip() if m else None
        mapped = _profile_channel(c.text, profile) if profile is not None else None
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
        why = _unit_problem(unit_text, channels[name]) if unit_text else f"empty unit, expected e.g. {channels[name]}"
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
                if not any(_profile_channel(c.text, profile) == (channel, spec) for c in header):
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


def _unmapped_hint(header: list[Cell], profile) -> str:
    names = ", ".join(repr(c.text) for c in header[:6]) + (", ..." if len(header) > 6 else "")
    if profile is not None:
        return f"the record's columns are {names}; add the channel to the channel map"
    return (
        f"the record's columns are {names}; name the columns as documented ('time [s]', 'torque [N*m]'), or map "
        "them with a channel map: --profile rig.yaml (see docs/bench-data.md, e.g. configs/bench/profiles/)"
    )


def _sample_interval(table_meta: dict[str, Cell], extra: dict[str, Cell], profile, file: str, decimal: str):
    """Sample interval [s] stated by the channel map or the metadata block, or None."""
    from asc_sizing.units import to_si

    def read(text: str, unit: str, line, column, field):
        t = text.strip()
        if decimal == ",":
            t = t.replace(",", ".")
        try:
            v = to_si(t, unit)
        except UnitError as exc:
            raise InputError([Problem(file, line, column, field, str(exc))]) from None
        import math

        if not (math.isfinite(v) and v > 0):
            raise InputError([Problem(file, line, column, field, f"{text.strip()[:40]!r} is not a usable rate")])
        return v

    if profile is not None and profile.sample_rate:
        return 1.0 / read(profile.sample_rate, "Hz", None, None, "sample_rate")
    for key in _RATE_KEYS:
        if key in extra:
            c = extra[key]
            return 1.0 / read(c.text, "Hz", c.line, c.column, key)
    for key in _INTERVAL_KEYS:
        if key in extra:
            c = extra[key]
            return read(c.text, "s", c.line, c.column, key)
    return None


def _trace(table: Table, defaults: dict[str, str], profile=None) -> Trace:
    """A trace from a CSV table: map the columns, read the numbers, build the :class:`Trace`."""
    file = table.file
    columns, ignored = map_columns(file, table.header, profile)
    h = table.header[0]
    names = [c.text.split("[")[0].strip().lower() for c in table.header]
    simulated = names[:1] == ["voltage"] and set(_SIMULATE_STEP) <= set(names)
    inferred = "voltage_step" if simulated else None
    if not columns:
        hint = _unmapped_hint(table.header, profile)
        raise InputError([Problem(file, h.line, None, "", f"no known channel; {hint}")])
    test = test_kind(table.meta, defaults, file, h, inferred)
    needed = ("time", *TESTS[test]) if test != "stiffness" else TESTS[test]
    dt = None
    if "time" not in columns and test != "stiffness":
        dt = _sample_interval(table.meta, table.extra, profile, file, table.decimal)
        if dt is not None:
            needed = TESTS[test]
    _require(file, h, test, needed, columns, table.header, profile)

    order = sorted(columns, key=lambda k: columns[k].index)
    values = table.numbers([columns[k].index for k in order])
    table.release()
    data = {k: _to_si(values[:, n], columns[k]) for n, k in enumerate(order)}
    del values
    notes = list(table.notes)
    if inferred and "test" not in table.meta and "test" not in defaults:
        notes.append("test kind voltage_step read from the column layout of an asc simulate export")
    if dt is not None:
        import numpy as np

        n = next(iter(data.values())).size
        data["time"] = np.arange(n) * dt
        notes.append(f"no time channel: time axis built from the sample rate ({1 / dt:.6g} Hz)")
    return build_trace(
        file, test, table.meta, defaults, data, h, notes, ignored, time_where=_time_where(table, columns)
    )


def _to_si(raw, col: ColumnMap):
    if col.scale != 1.0 or col.offset != 0.0:
        raw = raw * col.scale + col.offset
    return raw * col.factor if col.factor != 1.0 else raw


def _time_where(table: Table, columns):
    """A function giving the Problem for a non-increasing time at row ``i`` (re-reads that row)."""
    if "time" not in columns:
        return None
    j = columns["time"].index

    def where(i: int) -> Problem:
        a, b = table.cell(i, j), table.cell(i - 1, j)
        return Problem(
            table.file,
            a.line,
            a.column,
            table.header[j].text,
            f"time must increase from row to row: {a.text[:40]} does not come after {b.text[:40]} (line {b.line})",
        )

    return where


def _require(file, h, test, needed, columns, header, profile):
    problems = []
    for need in needed:
        options = need if isinstance(need, tuple) else (need,)
        if not any(o in columns for o in options):
            label = " or ".join(f"'{o} [{CHANNELS[o]}]'" for o in options)
            problems.append(
                Problem(
                    file,
                    h.line,
                    None,
                    options[0],
                    f"a {test} test needs a column {label}" + ("" if profile else f"; {_unmapped_hint(header, None)}"),
                )
            )
    if problems:
        raise InputError(problems)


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
        return _actuator(m.text, file, m.line, m.column, "actuator")
    if "actuator" in defaults:
        return _actuator(defaults["actuator"], "command line", None, None, "--actuator")
    return defaults.get(UNSTATED_ACTUATOR, "front")
