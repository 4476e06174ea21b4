"""Read a bench CSV file into header, rows and ``# key: value`` metadata, keeping every cell's
line and column so that a bad value can be named exactly.

The format is deliberately plain: ``#`` starts a comment line, blank lines are skipped, the
first other line is the header, every following line is one row with as many fields as the
header. Fields are separated by ``,`` (or ``;`` or a tab, detected from the header) and may be
double-quoted. Comment lines of the form ``# key: value`` above the header carry metadata when
``key`` is one the reader knows; any other comment is ignored.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from asc_sizing.spec import loader
from asc_sizing.spec.loader import InputError, Problem

MAX_BYTES = 200_000_000  # a long, fast-sampled bench trace is large; refuse anything bigger
MAX_PROBLEMS = 10  # report at most this many bad cells of one file

_META = re.compile(r"^\s*#\s*([A-Za-z][A-Za-z0-9_ ]*?)\s*:\s*(.*?)\s*$")
_DELIMITERS = (",", ";", "\t")


@dataclass(frozen=True)
class Cell:
    """One field of the file: its text and its 1-based position."""

    text: str
    line: int
    column: int


@dataclass
class Table:
    """A parsed CSV file: metadata, header cells and the data rows (raw text)."""

    file: str
    delimiter: str
    meta: dict[str, Cell]
    header: list[Cell]
    lines: list[int] = field(default_factory=list)  # line number of each row
    texts: list[str] = field(default_factory=list)  # raw text of each row
    rows: list[list[str]] = field(default_factory=list)  # fields of each row

    def cell(self, row: int, col: int) -> Cell:
        """The cell at data row ``row`` and field ``col`` (0-based), with its exact column."""
        fields = split_line(self.texts[row], self.delimiter)
        text, column = fields[col] if col < len(fields) else ("", len(self.texts[row]) + 1)
        return Cell(text.strip(), self.lines[row], column)

    def problem(self, row: int, col: int, message: str) -> Problem:
        c = self.cell(row, col)
        return Problem(self.file, c.line, c.column, self.header[col].text, message)


def read_bytes(path: str | Path) -> bytes:
    """Read a CSV input file; any failure becomes an :class:`InputError`."""
    return loader.read_bytes(path, "CSV file", MAX_BYTES)


def decode(raw: bytes, file: str) -> str:
    """UTF-8 text of a CSV file (BOM dropped); bad bytes are reported with line and column."""
    return loader.decode_utf8(raw, file)


def split_line(text: str, delimiter: str) -> list[tuple[str, int]]:
    """Split one CSV line into ``(field, column)`` pairs; column is 1-based and points at the
    field's first non-blank character. Double quotes enclose a field, ``""`` is a quote."""
    out: list[tuple[str, int]] = []
    i, n = 0, len(text)
    while True:
        start = i
        while i < n and text[i] in " \t" and text[i] != delimiter:
            i += 1
        col = i + 1
        if i < n and text[i] == '"':
            i += 1
            buf = []
            while i < n:
                if text[i] == '"':
                    if i + 1 < n and text[i + 1] == '"':
                        buf.append('"')
                        i += 2
                        continue
                    i += 1
                    break
                buf.append(text[i])
                i += 1
            value = "".join(buf)
            while i < n and text[i] != delimiter:
                i += 1
        else:
            j = text.find(delimiter, i)
            j = n if j < 0 else j
            value = text[i:j]
            if not value.strip():
                col = start + 1
            i = j
        out.append((value, col))
        if i >= n:
            return out
        i += 1  # skip the delimiter


def _detect_delimiter(header: str) -> str:
    unquoted = re.sub(r'"[^"]*"', "", header)
    counts = {d: unquoted.count(d) for d in _DELIMITERS}
    best = max(_DELIMITERS, key=lambda d: counts[d])
    return best if counts[best] else ","


def read_table(path: str | Path, meta_keys: frozenset[str] | set[str], raw: bytes | None = None) -> Table:
    """Parse a bench CSV file. ``meta_keys`` are the ``# key: value`` names to collect (lower case,
    spaces read as ``_``). Raises :class:`InputError` on an empty file, a row with the wrong
    number of fields or a repeated metadata key."""
    file = str(path)
    text = decode(read_bytes(path) if raw is None else raw, file)
    meta: dict[str, Cell] = {}
    header: list[Cell] | None = None
    table: Table | None = None
    problems: list[Problem] = []
    for number, line in enumerate(text.split("\n"), start=1):
        line = line.rstrip("\r")
        stripped = line.strip()
        if not stripped:
            continue
        if stripped.startswith("#"):
            m = _META.match(line) if header is None else None
            if m:
                key = m.group(1).strip().lower().replace(" ", "_")
                if key in meta_keys:
                    if key in meta:
                        first = meta[key]
                        raise InputError(
                            [Problem(file, number, 1, key, f"repeated metadata key (first given on line {first.line})")]
                        )
                    meta[key] = Cell(m.group(2), number, m.start(2) + 1)
            continue
        if header is None:
            delimiter = _detect_delimiter(line)
            header = [Cell(t.strip(), number, c) for t, c in split_line(line, delimiter)]
            table = Table(file, delimiter, meta, header)
            continue
        assert table is not None
        if '"' in line:
            fields = [t for t, _ in split_line(line, table.delimiter)]
        else:
            fields = line.split(table.delimiter)
        if len(fields) != len(header):
            if len(problems) < MAX_PROBLEMS:
                problems.append(
                    Problem(file, number, None, "", f"expected {len(header)} fields like the header, got {len(fields)}")
                )
            continue
        table.lines.append(number)
        table.texts.append(line)
        table.rows.append(fields)
    if problems:
        raise InputError(problems)
    if table is None:
        raise InputError([Problem(file, 1, 1, "", "the file is empty; expected a header line and data rows")])
    if not table.rows:
        raise InputError([Problem(file, header[0].line, 1, "", "no data rows below the header")])
    return table


_NUMBER = re.compile(r"^[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?$")


def number_problem(text: str) -> str | None:
    """Why ``text`` is not a finite number, or None when it is one."""
    s = text.strip()
    if not s:
        return "empty; expected a number"
    if not _NUMBER.match(s):
        if s.lower().lstrip("+-") in ("nan", "inf", "infinity"):
            return f"{s!r} is not a measured value; expected a finite number"
        return f"expected a number, got {s!r}"
    if not math.isfinite(float(s)):
        return f"{s!r} overflows; expected a finite number"
    return None
