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
from pathlib import Path

from asc_sizing.bench._csv import MAX_PROBLEMS, Table, number_problem, read_table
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
_ALIASES = {"t": "time", "torque_command": "torque_ref", "torque_cmd": "torque_ref", "reference_torque": "torque_ref"}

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


def _norm(name: str) -> str:
    key = re.sub(r"[\s\-]+", "_", name.strip().lower())
    return _ALIASES.get(key, key)


def _channel_name(header_text: str) -> str:
    m = _HEADER.match(header_text)
    return _norm(m.group(1) if m else header_text)


def is_trace_header(table: Table) -> bool:
    """A trace has a time or an angle column; a summary has id and value."""
    names = {_channel_name(c.text) for c in table.header}
    return "id" not in names and ("time" in names or "angle" in names)


def read_bench(path: str | Path, defaults: dict[str, str] | None = None) -> list[Measurement] | Trace:
    """Read a summary (returns its measurements) or a trace (returns the :class:`Trace`).

    ``defaults`` are conditions from the command line (``test``, ``actuator``,
    ``step_voltage``...), as text such as ``"17 V"``; they apply where the file states none.
    """
    table = read_table(path, SUMMARY_META | TRACE_META)
    if is_trace_header(table):
        return _trace(table, defaults or {})
    return _summary(table, defaults or {})


def read_summary(path: str | Path, defaults: dict[str, str] | None = None) -> list[Measurement]:
    """Read a Table 4 style summary CSV into measurements (SI values)."""
    return _summary(read_table(path, SUMMARY_META), defaults or {})


def read_trace(path: str | Path, defaults: dict[str, str] | None = None) -> Trace:
    """Read a recorded trace CSV (SI channels, conditions from the file or ``defaults``)."""
    return _trace(read_table(path, TRACE_META), defaults or {})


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
    return "front"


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
        if len(problems) >= MAX_PROBLEMS:
            break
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
        raise InputError(problems)
    return out


# ---------------------------------------------------------------- traces (Fig. 14)
def _condition(key: str, table: Table, defaults: dict[str, str]) -> float | None:
    """A condition from the file's metadata or the command line, SI; both given and different
    is an error."""
    from asc_sizing.units import to_si

    unit = CONDITIONS[key]
    value = None
    if key in table.meta:
        m = table.meta[key]
        try:
            value = to_si(m.text, unit)
        except UnitError as exc:
            raise InputError([Problem(table.file, m.line, m.column, key, str(exc))]) from None
    if key in defaults:
        try:
            cli = to_si(defaults[key], unit)
        except UnitError as exc:
            raise _cli_problem(key, str(exc)) from None
        if value is not None and abs(cli - value) > 1e-9 * max(abs(value), 1.0):
            m = table.meta[key]
            raise InputError(
                [
                    Problem(
                        table.file,
                        m.line,
                        m.column,
                        key,
                        f"the file states {m.text.strip()} but the command line gives {defaults[key]}; drop one",
                    )
                ]
            )
        value = cli
    return value


def _trace(table: Table, defaults: dict[str, str]) -> Trace:
    import numpy as np

    file = table.file
    problems: list[Problem] = []
    columns: dict[str, tuple[int, float]] = {}  # channel -> (field index, SI factor)
    ignored: list[str] = []
    for j, c in enumerate(table.header):
        m = _HEADER.match(c.text)
        name = _norm(m.group(1) if m else c.text)
        if name not in CHANNELS:
            ignored.append(c.text)
            continue
        if not m:
            problems.append(
                Problem(
                    file, c.line, c.column, c.text, f"column {name!r} needs its unit, e.g. '{name} [{CHANNELS[name]}]'"
                )
            )
            continue
        unit_text = (m.group(2) if m.group(2) is not None else m.group(3)).strip()
        why = _unit_problem(unit_text, CHANNELS[name]) if unit_text else f"empty unit, expected e.g. {CHANNELS[name]}"
        if why:
            problems.append(Problem(file, c.line, c.column, c.text, why))
            continue
        if name in columns:
            problems.append(Problem(file, c.line, c.column, c.text, f"channel {name!r} appears twice"))
            continue
        columns[name] = (j, parse_unit(unit_text).factor)
    if problems:
        raise InputError(problems)

    # test kind
    h = table.header[0]
    if "test" in table.meta:
        m = table.meta["test"]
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
        test, where = defaults["test"].strip().lower(), (None, None)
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
        raise InputError([Problem(file, *where, "test", f"unknown test {test!r}; expected one of {', '.join(TESTS)}")])
    actuator = _file_actuator(table, defaults)

    needed = ("time", *TESTS[test]) if test != "stiffness" else TESTS[test]
    for need in needed:
        options = need if isinstance(need, tuple) else (need,)
        if not any(o in columns for o in options):
            label = " or ".join(f"'{o} [{CHANNELS[o]}]'" for o in options)
            problems.append(Problem(file, h.line, None, options[0], f"a {test} test needs a column {label}"))
    if problems:
        raise InputError(problems)

    data: dict[str, np.ndarray] = {}
    for name, (j, factor) in columns.items():
        texts = [row[j] for row in table.rows]
        try:
            values = np.array(texts, dtype=float)
            bad = np.flatnonzero(~np.isfinite(values))
        except ValueError:
            bad = np.array([i for i, s in enumerate(texts) if number_problem(s)], dtype=int)
            values = None
        for i in bad[: MAX_PROBLEMS - len(problems)]:
            problems.append(table.problem(int(i), j, number_problem(texts[int(i)]) or "expected a finite number"))
        if values is not None and not bad.size:
            data[name] = values * factor
    if problems:
        raise InputError(problems)

    if "time" in data:
        t = data.pop("time")
    else:  # a quasi-static stiffness record may come without time: use the sample index
        t = np.arange(len(table.rows), dtype=float)
    if "time" in columns:
        dt = np.diff(t)
        bad = np.flatnonzero(dt <= 0)
        if bad.size:
            i = int(bad[0]) + 1
            j = columns["time"][0]
            raise InputError(
                [
                    table.problem(
                        i,
                        j,
                        f"time must increase from row to row: {table.rows[i][j].strip()} does not come after "
                        f"{table.rows[i - 1][j].strip()} (line {table.lines[i - 1]})",
                    )
                ]
            )

    notes = [f"column {c!r} is not a known channel and was ignored" for c in ignored]
    conditions = {}
    for key in CONDITIONS:
        v = _condition(key, table, defaults)
        if v is not None:
            conditions[key] = v
    if test == "voltage_step" and "step_voltage" not in conditions:
        if "voltage" in data:
            conditions["step_voltage"] = float(np.median(np.abs(data["voltage"][len(t) // 2 :])))
            notes.append(f"step voltage {conditions['step_voltage']:.4g} V read from the voltage column")
        else:
            raise InputError(
                [
                    Problem(
                        file,
                        h.line,
                        None,
                        "step_voltage",
                        "a voltage_step test without a voltage column needs '# step_voltage: 17 V' or --step-voltage",
                    )
                ]
            )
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
