"""Readers for the two kinds of bench file (documented in docs/bench-data.md).

* a **summary** CSV in the style of Table 4: one measured item per row, columns ``id``,
  ``value``, ``unit`` and optionally ``condition``, ``actuator``, ``note``;
* a **trace** CSV as recorded on the bench of Fig. 14: a ``time [s]`` column and whichever of
  ``voltage``, ``current``, ``torque``, ``angle``, ``torque_ref``, ``frequency`` the test
  recorded, each with its unit in the header; the test kind and its conditions as
  ``# key: value`` lines above the header or given on the command line.

:func:`read_bench` tells the two apart by the header. Every problem is an
:class:`~asc_sizing.schema.loader.InputError` naming file, line and column.
"""

from __future__ import annotations

from pathlib import Path

from asc_sizing.bench._csv import MAX_PROBLEMS, Cell, Table, counted, number_problem, read_table
from asc_sizing.bench.channels import (
    CHANNELS,
    TESTS,
    TRACE_META,
    UNSTATED_ACTUATOR,
    ColumnMap,
    actuator_name,
    build_trace,
    channel_key,
    channel_name,
    finite_condition,
    map_columns,
    profile_channel,
    test_kind,
    unit_problem,
    unmapped_hint,
)
from asc_sizing.bench.types import CONDITION_UNITS, MEASURED_UNITS, Measurement, Trace
from asc_sizing.schema.loader import InputError, Problem
from asc_sizing.units import UnitError, parse_quantity, parse_unit

SUMMARY_REQUIRED = ("id", "value", "unit")
SUMMARY_OPTIONAL = ("condition", "actuator", "note")
SUMMARY_META = frozenset({"actuator"})

# the column layout of an ``asc simulate`` step export: its test kind needs no metadata line
_SIMULATE_STEP = ("voltage", "t", "supply_voltage", "drive_voltage", "motor_current", "output_torque")
# metadata keys that give the sample rate [Hz] or the sample interval [s] of a record without time
_RATE_KEYS = ("sample_rate", "sampling_rate", "samplerate", "sample_frequency", "abtastrate", "abtastfrequenz", "fs")
_INTERVAL_KEYS = ("sample_interval", "sampling_interval", "sample_time", "abtastintervall", "abtastzeit", "dt")


def is_trace_header(table: Table, profile=None) -> bool:
    """A trace has a time or an angle column (or a column of the channel map, or numeric rows);
    a summary has id and value."""
    names = {channel_name(c.text) for c in table.header}
    if "id" in names and "value" in names:
        return False
    if "time" in names or "angle" in names:
        return True
    if profile is not None and any(profile_channel(c.text, profile) for c in table.header):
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
    ``profile`` is a channel map (:class:`~asc_sizing.schema.bench_profile.BenchProfileSpec`),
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


def _file_actuator(table: Table, defaults: dict[str, str]) -> str:
    """The actuator a file is about: its ``# actuator:`` line, else ``--actuator``, else front."""
    if "actuator" in table.meta:
        m = table.meta["actuator"]
        stated = actuator_name(m.text, table.file, m.line, m.column, "actuator")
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
        return actuator_name(defaults["actuator"], "command line", None, None, "--actuator")
    return defaults.get(UNSTATED_ACTUATOR, "front")


# ---------------------------------------------------------------- summary (Table 4)
def _summary(table: Table, defaults: dict[str, str]) -> list[Measurement]:
    file = table.file
    cols: dict[str, int] = {}
    problems: list[Problem] = []
    known = SUMMARY_REQUIRED + SUMMARY_OPTIONAL
    for j, c in enumerate(table.header):
        name = channel_key(c.text)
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
        why = unit_problem(unit_text, MEASURED_UNITS[rid])
        if why:
            problems.append(table.problem(i, cols["unit"], f"{rid}: {why}"))
            continue
        value = float(fields[cols["value"]]) * parse_unit(unit_text).factor

        actuator = default_actuator
        if "actuator" in cols and fields[cols["actuator"]].strip():
            c = table.cell(i, cols["actuator"])
            try:
                actuator = actuator_name(c.text, file, c.line, c.column, "actuator")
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
                # a test at -40 A or 1e999 V is no test (the same rule as a trace's conditions)
                condition = finite_condition(what, number * got.factor, cond_text)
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
        hint = unmapped_hint(table.header, profile)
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
                    f"a {test} test needs a column {label}" + ("" if profile else f"; {unmapped_hint(header, None)}"),
                )
            )
    if problems:
        raise InputError(problems)
