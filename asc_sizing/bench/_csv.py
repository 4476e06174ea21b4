"""Read a bench CSV file into metadata, header and columns, keeping enough to name a bad cell by
line and column.

What rigs export, and what this reader copes with (docs/bench-data.md):

* UTF-8 text, with or without a byte-order mark; LF, CRLF or CR-only line ends;
* a metadata block above the header, marked with ``#`` (``# key: value``) or not (``key: value``,
  ``key;value``); the header is the first line followed by a line of numbers with as many fields;
* fields separated by ``,``, ``;`` or a tab (detected from the header and the first data line),
  double-quoted fields;
* a decimal comma, detected where it is unambiguous (``;`` or tab separating the fields and no
  decimal point in the numbers), or stated (``decimal=","``).

Numbers are read in one pass by :func:`numpy.loadtxt` (C speed, no per-line Python objects), or
where pyarrow is installed and the record is long and holds plain numbers only, by its CSV reader
(:func:`arrow_numbers`, the same values). Only when that fails is the file read again, in blocks:
each block by :func:`numpy.loadtxt`, and only the failing blocks line by line, to point at every
bad cell with its line and column and to count the problems.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from asc_sizing.io.inputs import RECORD_BYTES
from asc_sizing.schema import loader
from asc_sizing.schema.loader import InputError, Problem

MAX_BYTES = RECORD_BYTES  # ten million rows of a fast-sampled trace fit well below this
MAX_PROBLEMS = 10  # report at most this many bad cells of one file (and say how many there were)
CHUNK_BYTES = 1 << 20  # a file that fails the one-pass read is read again in blocks of this size
HEAD_LINES = 400  # the header is looked for among the first lines of the file
ECHO_MAX = 40  # a cell's text is quoted in a message up to this many characters

_META = re.compile(r"^\s*#?\s*([A-Za-z\u00c0-\u024f][\w \-./()\[\]\u00c0-\u024f]*?)\s*[:=]\s*(.*?)\s*$")
_DELIMITERS = (",", ";", "\t")
_NUMBER = re.compile(r"^[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?$")
_COMMA_NUMBER = re.compile(r"^[-+]?[0-9]+,[0-9]+(?:[eE][-+]?[0-9]+)?$")


def short(text: str) -> str:
    """``text`` quoted for a message, cut to :data:`ECHO_MAX` characters."""
    s = text.strip()
    if len(s) > ECHO_MAX:
        return repr(s[: ECHO_MAX - 10] + "..." + s[-6:]) + f" ({len(s)} characters)"
    return repr(s)


@dataclass(frozen=True)
class Cell:
    """One field of the file: its text and its 1-based position."""

    text: str
    line: int
    column: int


@dataclass
class Table:
    """A parsed CSV file: metadata, header cells and the undecoded data section.

    ``meta`` holds the known ``key: value`` lines (lower case, spaces as ``_``), ``extra`` every
    other ``key: value`` line of the metadata block. Rows are read on demand: :meth:`numbers` for
    numeric columns of a trace (fast), :attr:`rows` as text for a summary (small files).
    """

    file: str
    delimiter: str
    decimal: str
    meta: dict[str, Cell]
    header: list[Cell]
    raw: bytes = b""  # the file's bytes, line ends as LF, no BOM
    offset: int = 0  # where the rows below the header start in ``raw``
    first_line: int = 0  # line number of the first line below the header
    extra: dict[str, Cell] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    _rows: tuple[list[int], list[str], list[list[str]]] | None = None
    _data: str | None = None

    @property
    def data(self) -> str:
        """The text below the header (decoded on first use: only summaries and the second pass
        need it)."""
        if self._data is None:
            if not self.raw:  # released after a successful read: read the file again to point at a cell
                self.raw = _normalised(read_bytes(self.file))
            self._data = decode(memoryview(self.raw)[self.offset :].tobytes(), self.file, self.first_line)
        return self._data

    def release(self) -> None:
        """Drop the file's bytes once the numbers are read (a later :attr:`data` reads the file
        again); a long record then does not hold its text beside its arrays."""
        if self._data is None and self._rows is None:
            self.raw = b""

    # -------------------------------------------------------------- row access (slow path)
    def _scan(self) -> tuple[list[int], list[str], list[list[str]]]:
        """Every data row: its line number, text and fields (field-count problems raised)."""
        if self._rows is not None:
            return self._rows
        lines, texts, rows = [], [], []
        problems: list[Problem] = []
        count = 0
        n = len(self.header)
        for number, line in enumerate(self.data.split("\n"), start=self.first_line):
            line = line.rstrip("\r")
            stripped = line.strip()
            if not stripped or stripped.startswith("#"):
                continue
            fields = [t for t, _ in split_line(line, self.delimiter)] if '"' in line else line.split(self.delimiter)
            if len(fields) != n:
                count += 1
                if len(problems) < MAX_PROBLEMS:
                    problems.append(Problem(self.file, number, None, "", self._count_message(len(fields), line)))
                continue
            lines.append(number)
            texts.append(line)
            rows.append(fields)
        if problems:
            raise InputError(counted(problems, count))
        if not rows:
            h = self.header[0]
            raise InputError([Problem(self.file, h.line, 1, "", f"no data rows below the header (line {h.line})")])
        self._rows = (lines, texts, rows)
        return self._rows

    def _count_message(self, got: int, line: str) -> str:
        n = len(self.header)
        msg = f"expected {n} fields like the header (line {self.header[0].line}), got {got}"
        if self.delimiter == "," and got > n and re.search(r"\d,\d", line):
            msg += (
                "; if the numbers have decimal commas, the fields need another separator (';' or a tab): "
                "export with one, or give the channel map a 'delimiter'"
            )
        return msg

    @property
    def lines(self) -> list[int]:
        return self._scan()[0]

    @property
    def texts(self) -> list[str]:
        return self._scan()[1]

    @property
    def rows(self) -> list[list[str]]:
        return self._scan()[2]

    def cell(self, row: int, col: int) -> Cell:
        """The cell at data row ``row`` and field ``col`` (0-based), with its exact column."""
        text, line = self._row(row)
        fields = split_line(text, self.delimiter)
        t, column = fields[col] if col < len(fields) else ("", len(text) + 1)
        return Cell(t.strip(), line, column)

    def _row(self, row: int) -> tuple[str, int]:
        """Text and line number of data row ``row``: found from the line ends where every line
        below the header is a row (no comment or blank line), else from the full scan."""
        import numpy as np

        if self._rows is None:
            if not self.raw:
                self.raw = _normalised(read_bytes(self.file))
            raw, off = self.raw, self.offset
            if raw.find(b"#", off) < 0 and not re.compile(rb"\n[ \t]*\n").search(raw, max(0, off - 1)):
                ends = np.flatnonzero(np.frombuffer(raw, dtype=np.uint8, offset=off) == 10)
                if row < ends.size or (row == ends.size and not raw.endswith(b"\n")):
                    a = off if row == 0 else off + int(ends[row - 1]) + 1
                    b = off + int(ends[row]) if row < ends.size else len(raw)
                    return decode(raw[a:b], self.file, self.first_line + row), self.first_line + row
        return self.texts[row], self.lines[row]

    def problem(self, row: int, col: int, message: str) -> Problem:
        c = self.cell(row, col)
        return Problem(self.file, c.line, c.column, self.header[col].text, message)

    # -------------------------------------------------------------- numbers (fast path)
    def numbers(self, cols: list[int]):
        """The numeric columns ``cols`` (field indices) as a float array of shape (rows, len(cols)).

        Read by :func:`numpy.loadtxt` in one pass; when that fails, or a value is not finite, the
        second pass (:meth:`_numbers_slow`) finds every bad cell and raises an :class:`InputError`.
        """
        values = self._block_numbers(self.raw, self.offset, cols)
        if values is not None and values.shape[0]:
            return values
        return self._numbers_slow(cols)

    def _numbers_slow(self, cols: list[int]):
        """:meth:`numbers` in blocks of about :data:`CHUNK_BYTES`: each block is read by
        :func:`numpy.loadtxt` again, and only a block that fails is read line by line to name
        its bad cells. All problems are counted; the first :data:`MAX_PROBLEMS` are raised."""
        import numpy as np

        raw, pos = self.raw, self.offset
        problems: list[Problem] = []
        count = 0
        blocks = []
        line = self.first_line
        while pos < len(raw):
            end = raw.find(b"\n", min(pos + CHUNK_BYTES, len(raw) - 1))
            end = len(raw) if end < 0 else end + 1
            chunk = raw[pos:end]
            values = self._block_numbers(chunk, 0, cols)
            if values is None:
                c, found, values = self._scan_chunk(chunk, line, cols)
                count += c
                problems += found[: MAX_PROBLEMS - len(problems)]
            if values is not None and values.size:
                blocks.append(values)
            line += chunk.count(b"\n")
            pos = end
        if count:
            raise InputError(counted(problems, count))
        if not blocks:
            h = self.header[0]
            raise InputError([Problem(self.file, h.line, 1, "", f"no data rows below the header (line {h.line})")])
        return np.concatenate(blocks)

    def _block_numbers(self, raw: bytes, offset: int, cols: list[int]):
        """The numbers of ``raw[offset:]`` by :func:`numpy.loadtxt` (a long block of plain numbers
        by :func:`arrow_numbers`, the same values), or None when anything is off (a value that is
        not a finite number, a row with another number of fields, non-ASCII)."""
        import io

        import numpy as np

        if self.decimal == ",":
            raw, offset = raw[offset:].replace(b",", b"."), 0
        if not raw[offset:].isascii():
            return None
        values = arrow_numbers(raw, offset, self.delimiter, len(self.header), cols)
        if values is None:
            fh = io.BytesIO(raw)  # shares the bytes, no copy
            fh.seek(offset)
            try:
                values = np.loadtxt(
                    fh,
                    delimiter=self.delimiter,
                    usecols=cols,
                    comments="#",
                    quotechar='"',
                    ndmin=2,
                    dtype=float,
                    encoding="latin-1",
                )
            except ValueError:
                return None
        # every row has the header's number of fields (a cheap count; the exact check on failure)
        if _count_fields(raw, offset, self.delimiter) != values.shape[0] * (len(self.header) - 1):
            return None
        return values if np.isfinite(values).all() else None

    def _scan_chunk(self, chunk: bytes, first_line: int, cols: list[int]):
        """Line-by-line reading of one block: (problem count, problems, values or None)."""
        import numpy as np

        text = decode(chunk, self.file, first_line)
        problems: list[Problem] = []
        count = 0
        out = []
        n = len(self.header)
        for number, line in enumerate(text.split("\n"), start=first_line):
            stripped = line.strip()
            if not stripped or stripped.startswith("#"):
                continue
            fields = split_line(line, self.delimiter)
            if len(fields) != n:
                count += 1
                if len(problems) < MAX_PROBLEMS:
                    problems.append(Problem(self.file, number, None, "", self._count_message(len(fields), line)))
                continue
            row = []
            for j in cols:
                cell, column = fields[j]
                why = number_problem(cell, self.decimal)
                if why:
                    count += 1
                    if len(problems) < MAX_PROBLEMS:
                        problems.append(Problem(self.file, number, column, self.header[j].text, why))
                    continue
                v = cell.strip().strip('"')
                row.append(float(v.replace(",", ".") if self.decimal == "," else v))
            if len(row) == len(cols):
                out.append(row)
        return count, problems, (None if count else np.array(out, dtype=float).reshape(-1, len(cols)))


ARROW_MIN_BYTES = 1 << 22  # a block of at least this size is read by pyarrow when installed (its import pays off)
_PLAIN = b"0123456789+-.eE\n"  # the bytes of rows of plain numbers, besides the delimiter
_arrow_installed: bool | None = None


def arrow_numbers(raw: bytes, offset: int, delimiter: str, n_fields: int, cols: list[int]):
    """The numbers of ``raw[offset:]`` (rows of ``n_fields`` fields) in the columns ``cols`` by
    pyarrow's CSV reader (the ``parquet`` and ``fleet`` extras), two to four times as fast as
    :func:`numpy.loadtxt` on a long record; None when it does not apply and loadtxt reads the block.

    It applies to blocks of at least :data:`ARROW_MIN_BYTES` whose rows hold nothing but decimal
    numbers and the delimiter (no blanks, quotes, comments or blank lines). Each number is then
    read correctly rounded, as loadtxt reads it, so the values are the same bits; whatever the
    reader refuses (a field that is not a number, a row with another number of fields) is left to
    loadtxt and the line-by-line pass that names the bad cells.
    """
    global _arrow_installed
    if len(raw) - offset < ARROW_MIN_BYTES or len(set(cols)) < len(cols):
        return None
    if _arrow_installed is None:
        import importlib.util

        _arrow_installed = importlib.util.find_spec("pyarrow") is not None
    if not _arrow_installed or raw[offset:].translate(None, _PLAIN + delimiter.encode()):
        return None
    import numpy as np
    import pyarrow as pa
    import pyarrow.csv as pv

    rows = raw.count(b"\n", offset) + (not raw.endswith(b"\n"))
    values = np.empty((rows, len(cols)))
    names = [f"f{j}" for j in range(n_fields)]
    done = 0
    try:  # block by block into the values (one thread: the least CPU; the system allocator: no pool kept)
        for batch in pv.open_csv(
            pa.BufferReader(pa.py_buffer(memoryview(raw)[offset:])),
            read_options=pv.ReadOptions(column_names=names, use_threads=False),
            parse_options=pv.ParseOptions(
                delimiter=delimiter, quote_char=False, double_quote=False, escape_char=False, ignore_empty_lines=False
            ),
            convert_options=pv.ConvertOptions(
                column_types={names[j]: pa.float64() for j in cols},
                include_columns=[names[j] for j in cols],
                null_values=[],
                strings_can_be_null=False,
                check_utf8=False,
            ),
            memory_pool=pa.system_memory_pool(),
        ):
            n = batch.num_rows
            if done + n > rows:
                return None
            for k in range(len(cols)):
                column = batch.column(k)
                if column.null_count or column.type != pa.float64():
                    return None
                # the column's data buffer as it is (``to_numpy`` would import pandas where installed)
                data = np.frombuffer(column.buffers()[1], dtype=np.float64, count=n, offset=8 * column.offset)
                values[done : done + n, k] = data
            done += n
    except (pa.ArrowException, ValueError):
        return None
    return values if done == rows else None


def _count_fields(raw: bytes, offset: int, delimiter: str) -> int:
    """Number of delimiters in the data rows (comment and blank lines excluded, quotes ignored)."""
    d = delimiter.encode()
    if raw.find(b"#", offset) >= 0 or raw.find(b'"', offset) >= 0 or raw.find(b"\n\n", offset) >= 0:
        n = 0
        for line in raw[offset:].decode("latin-1").split("\n"):
            s = line.strip()
            if s and not s.startswith("#"):
                n += len(split_line(line, delimiter)) - 1 if '"' in line else line.count(delimiter)
        return n
    return raw.count(d, offset)


def counted(problems: list[Problem], count: int) -> list[Problem]:
    """Mark the last problem shown with the real count when some were left out."""
    if count > len(problems):
        last = problems[-1]
        problems = problems[:-1] + [
            Problem(
                last.file, last.line, last.column, last.field, f"{last.message} ({len(problems)} of {count:,} shown)"
            )
        ]
    return problems


def read_bytes(path: str | Path) -> bytes:
    """Read a CSV input file; any failure becomes an :class:`InputError`."""
    return loader.read_bytes(path, "CSV file", MAX_BYTES)


def decode(raw: bytes, file: str, first_line: int = 1) -> str:
    """UTF-8 text of a CSV file (BOM dropped); bad bytes are reported with line and column
    (``first_line``: the line number of the first byte of ``raw``)."""
    try:
        return raw.decode("utf-8-sig" if first_line == 1 else "utf-8")
    except UnicodeDecodeError:
        pass
    try:
        return loader.decode_utf8(raw, file)
    except InputError as exc:
        if first_line == 1:
            raise
        p = exc.problems[0]
        raise InputError([Problem(p.file, (p.line or 1) + first_line - 1, p.column, p.field, p.message)]) from None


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


def _fields(line: str, delimiter: str) -> list[str]:
    return [t.strip() for t, _ in split_line(line, delimiter)]


def _is_number(text: str, decimal: str | None) -> bool:
    s = text.strip().strip('"')
    if _NUMBER.match(s) or s.lower().lstrip("+-") in ("nan", "inf", "infinity"):
        return True
    return decimal != "." and bool(_COMMA_NUMBER.match(s))


def _data_like(line: str, delimiter: str, n: int, decimal: str | None) -> bool:
    fields = _fields(line, delimiter)
    return len(fields) == n and all(_is_number(f, decimal) for f in fields)


def find_header(lines: list[str], decimal: str | None) -> tuple[int, str] | None:
    """Index of the header among ``lines`` and the field delimiter: the first line of names (no
    field a number) followed by a line of numbers with as many fields (two or more)."""
    content = [i for i, s in enumerate(lines) if s.strip() and not s.lstrip().startswith("#")]
    for a, b in zip(content, content[1:]):
        head, nxt = lines[a], lines[b]
        for d in _DELIMITERS:
            n = len(_fields(head, d))
            if n < 2 or d not in head:
                continue
            if _data_like(nxt, d, n, decimal) and not any(_is_number(f, decimal) for f in _fields(head, d)):
                return a, d
    return None


def _detect_delimiter(header: str) -> str:
    unquoted = re.sub(r'"[^"]*"', "", header)
    counts = {d: unquoted.count(d) for d in _DELIMITERS}
    best = max(_DELIMITERS, key=lambda d: counts[d])
    return best if counts[best] else ","


def _detect_decimal(lines: list[str], delimiter: str) -> str:
    """``","`` where the sample rows show decimal commas and no decimal point, else ``"."``."""
    if delimiter == ",":
        return "."
    comma = point = False
    for line in lines:
        for f in _fields(line, delimiter):
            f = f.strip('"')
            if _COMMA_NUMBER.match(f):
                comma = True
            elif "." in f and _NUMBER.match(f):
                point = True
    return "," if comma and not point else "."


def _meta_line(line: str, delimiter: str | None) -> tuple[str, str, int] | None:
    """``(key, value, value column)`` of a metadata line (``key: value``, ``key=value`` or, with
    a delimiter, ``key;value``), or None."""
    m = _META.match(line)
    if m:
        return m.group(1), m.group(2), m.start(2) + 1
    for d in (delimiter,) if delimiter else _DELIMITERS:
        parts = split_line(line, d)
        if len(parts) >= 2 and parts[0][0].strip() and parts[1][0].strip():
            key = parts[0][0].strip().lstrip("#").strip()
            value = d.join(p for p, _ in parts[1:]).strip().strip(d).strip()
            if key:
                return key, value, parts[1][1]
    return None


def meta_key(key: str) -> str:
    """Normalised metadata key: lower case, spaces and dashes as ``_``."""
    return re.sub(r"[\s\-]+", "_", key.strip().lower())


def read_table(
    path: str | Path,
    meta_keys: frozenset[str] | set[str],
    raw: bytes | None = None,
    decimal: str | None = None,
    delimiter: str | None = None,
    text_rows: bool = False,
) -> Table:
    """Parse a bench CSV file (see the module docstring). ``meta_keys`` are the metadata names to
    collect in ``Table.meta`` (normalised by :func:`meta_key`); ``decimal`` and ``delimiter``
    override the detection. ``text_rows``: the caller reads :attr:`Table.rows` (every cell as
    text), whose memory is estimated against the run's cap before the file is read
    (:func:`asc_sizing.io.inputs.record_memory`). Raises :class:`InputError` on an empty file or
    a repeated metadata key; row problems are raised when the rows are read."""
    file = str(path)
    if text_rows and raw is None:
        from asc_sizing.io.inputs import TEXT_ROWS_MEMORY, record_memory

        record_memory(path, TEXT_ROWS_MEMORY)
    raw = _normalised(read_bytes(path) if raw is None else raw)
    # the head: the first lines, where the metadata block and the header are
    head_end = 0
    for _ in range(HEAD_LINES):
        k = raw.find(b"\n", head_end)
        if k < 0:
            head_end = len(raw)
            break
        head_end = k + 1
    head = _decode_head(raw[:head_end], file).split("\n")
    if head and head[-1] == "" and head_end == len(raw):
        head.pop()
    if not any(s.strip() and not s.lstrip().startswith("#") for s in head):
        what = "only comment lines" if any(s.strip() for s in head) else "no text"
        raise InputError([Problem(file, 1, 1, "", f"the file is empty ({what}); expected a header line and data rows")])
    found = find_header(head, decimal)
    if found is not None:
        h, found_delim = found
        notes = []
    else:  # a summary file (text rows), or a trace with no numeric row: the first non-comment line
        h = next(i for i, s in enumerate(head) if s.strip() and not s.lstrip().startswith("#"))
        found_delim = _detect_delimiter(head[h])
        notes = []
    delim = delimiter or found_delim
    sample = [s for s in head[h + 1 : h + 50] if s.strip() and not s.lstrip().startswith("#")]
    dec = decimal or _detect_decimal(sample, delim)
    if dec == "," and decimal is None:
        sep = {";": "';'", "\t": "a tab"}.get(delim, repr(delim))
        notes.append(f"decimal comma detected (fields separated by {sep}); give --decimal . to read it otherwise")

    meta: dict[str, Cell] = {}
    extra: dict[str, Cell] = {}
    for number, line in enumerate(head[:h], start=1):
        if not line.strip():
            continue
        marked = line.lstrip().startswith("#")
        got = _meta_line(line, None if marked else delim)
        if got is None:
            continue
        key, value, col = got
        norm = meta_key(key)
        target = meta if norm in meta_keys else extra
        if norm in target:
            if target is meta:
                first = meta[norm]
                raise InputError(
                    [Problem(file, number, 1, norm, f"repeated metadata key (first given on line {first.line})")]
                )
            continue
        target[norm] = Cell(value, number, col)
    header = [Cell(t.strip(), h + 1, c) for t, c in split_line(head[h], delim)]
    if found is not None and h > 0 and any(s.strip() and not s.lstrip().startswith("#") for s in head[:h]):
        notes.append(f"header found on line {h + 1}, below a metadata block of {h} lines")
    start = sum(len(s.encode("utf-8")) + 1 for s in head[: h + 1])
    return Table(file, delim, dec, meta, header, raw, min(start, len(raw)), h + 2, extra, notes)


def _normalised(raw: bytes) -> bytes:
    """The bytes without a UTF-8 byte-order mark and with LF line ends (CRLF and CR-only read)."""
    if raw.startswith(b"\xef\xbb\xbf"):
        raw = raw[3:]
    if b"\r" in raw:
        raw = raw.replace(b"\r\n", b"\n") if b"\n" in raw else raw.replace(b"\r", b"\n")
    return raw


def _decode_head(head: bytes, file: str) -> str:
    """The first lines as text; a multi-byte character cut at the end of the head is dropped."""
    try:
        return head.decode("utf-8")
    except UnicodeDecodeError as exc:
        if exc.start >= len(head) - 3 and exc.reason == "unexpected end of data":
            return head[: exc.start].decode("utf-8")
        return loader.decode_utf8(head, file)


def number_problem(text: str, decimal: str = ".") -> str | None:
    """Why ``text`` is not a finite number, or None when it is one."""
    s = text.strip()
    if s.startswith('"') and s.endswith('"') and len(s) >= 2:
        s = s[1:-1].strip()
    if not s:
        return "empty; expected a number"
    if decimal == "," and _COMMA_NUMBER.match(s):
        s = s.replace(",", ".")
    if not _NUMBER.match(s):
        if s.lower().lstrip("+-") in ("nan", "inf", "infinity"):
            return f"{s!r} is not a measured value; expected a finite number"
        if decimal == "." and _COMMA_NUMBER.match(s):
            return (
                f"expected a number, got {short(s)}: a decimal comma? give --decimal , "
                "(or 'decimal: \",\"' in the channel map)"
            )
        return f"expected a number, got {short(s)}"
    if not math.isfinite(float(s)):
        return f"{short(s)} overflows; expected a finite number"
    return None
