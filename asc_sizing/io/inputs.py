"""The one way a run reads a file: every spec, channel map, targets fragment, tolerance spec,
bench record, drive log and fleet log goes through here.

What every input gets, whichever command reads it:

* only a **regular file**, a **directory** where the command takes one, or ``-`` (standard
  input, where the command takes it) is read. A FIFO, a device or a socket is refused before it
  is opened, and files are opened without blocking and checked again once open, so that no input
  can make a run hang; the same holds for every file found inside a directory;
* a **size cap** per kind of input (:data:`TEXT_BYTES` for YAML, :data:`RECORD_BYTES` for a
  record read whole, :data:`STREAMED_BYTES` for a fleet log read in batches);
* every file is **recorded as an input of the run** (:func:`asc_sizing.io.outputs.protect`), so
  that no output of the run can replace it.

The checks of the data inside a record (dtypes, units, non-finite samples, plausible ranges) are
in :mod:`asc_sizing.io.columns`.
"""

from __future__ import annotations

import os
import stat
import sys
from collections.abc import Callable, Iterable
from pathlib import Path

from asc_sizing.io import outputs
from asc_sizing.io.problems import InputError, problem

STDIN = "-"  # the file name that reads standard input
STDIN_DISPLAY = "<stdin>"

TEXT_BYTES = 5_000_000
"""Largest YAML input: a spec, channel map, targets fragment or tolerance spec [bytes]."""
RECORD_BYTES = 2_000_000_000
"""Largest record read whole: a CSV (bench record, drive log, fleet log), an MDF4 or a bench
Parquet file [bytes]; ten million rows of a fast-sampled trace fit well below it."""
STREAMED_BYTES = 64 * 2**30
"""Largest fleet Parquet file, read in record batches (memory stays bounded) [bytes]."""
TEXT_ROWS_MEMORY = 24.0
"""Memory of a CSV record parsed into rows of text (a drive log, a fleet log in CSV) for each
byte of the file [bytes/byte]: the normalised bytes, the decoded text, a
Python string and list slot per cell (measured: 21-22 in peak resident memory on drive and
fleet logs of 10^4 and 2*10^5 rows)."""


def display_name(path) -> str:
    """How an input is named in messages and reports (``<stdin>`` for ``-``)."""
    return STDIN_DISPLAY if str(path) == STDIN else str(path)


def record(path, name: str | None = None) -> None:
    """Record ``path`` as an input of this run (no output of the run may replace it)."""
    outputs.protect(path, name)


def _refusal(st: os.stat_result, what: str) -> str | None:
    if stat.S_ISDIR(st.st_mode):
        return f"is a directory, expected a {what}"
    if not stat.S_ISREG(st.st_mode):
        return f"is not a regular file (a FIFO or device?), expected a {what}"
    return None


def _too_large(size: int, limit: int) -> str:
    return f"file is larger than {limit} bytes ({size:,} bytes)"


def check_named(path, directories: bool = False) -> None:
    """Refuse a named input that is neither a regular file nor (with ``directories``) a
    directory, without opening it: a FIFO, a device or a socket. A missing file passes (the
    command that reads it says so in its own words), and so does ``-``."""
    if str(path) in ("", STDIN):
        return
    try:
        st = os.stat(path)
    except (OSError, ValueError):
        return
    if stat.S_ISDIR(st.st_mode) and directories:
        return
    if not stat.S_ISREG(st.st_mode) and not stat.S_ISDIR(st.st_mode):
        raise problem(str(path), "is not a regular file (a FIFO or device?), expected a file")
    record(path)


def regular_file(path, what: str = "file", limit: int = RECORD_BYTES) -> str:
    """Check that ``path`` is a regular file of at most ``limit`` bytes and record it as an input;
    returns its name for messages. For readers that open the file themselves."""
    file = str(path)
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise problem(file, "no such file") from None
    except (OSError, ValueError) as exc:
        raise problem(file, f"cannot read: {getattr(exc, 'strerror', None) or exc}") from None
    why = _refusal(st, what)
    if why:
        raise problem(file, why)
    if st.st_size > limit:
        raise problem(file, _too_large(st.st_size, limit))
    record(path)
    return file


def open_binary(path, what: str = "file", limit: int = RECORD_BYTES):
    """Open a regular file for reading without blocking (a FIFO put in its place after a check
    is refused once open, not waited on); returns the binary file object."""
    file = regular_file(path, what, limit)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        raise problem(file, f"cannot read: {exc.strerror or exc}") from None
    try:
        st = os.fstat(fd)
        why = _refusal(st, what)
        if why:
            raise problem(file, why)
        if st.st_size > limit:
            raise problem(file, _too_large(st.st_size, limit))
    except BaseException:
        os.close(fd)
        raise
    return os.fdopen(fd, "rb")


def read_bytes(path, what: str = "file", limit: int = TEXT_BYTES) -> bytes:
    """The bytes of an input of at most ``limit`` bytes; ``-`` reads standard input. Any failure
    is an :class:`~asc_sizing.io.problems.InputError`."""
    if str(path) == STDIN:
        raw = _read_upto(sys.stdin.buffer, limit)
        if len(raw) > limit:
            raise problem(STDIN_DISPLAY, f"input is larger than {limit} bytes")
        return raw
    with open_binary(path, what, limit) as fh:
        try:
            size = os.fstat(fh.fileno()).st_size  # read at once, in a buffer of the file's size
            raw = fh.read(size + 1) if 0 < size <= limit else b""
            raw += _read_upto(fh, limit - len(raw))  # what a file of no stated size (or grown) holds
        except (OSError, ValueError) as exc:
            raise problem(str(path), f"cannot read: {getattr(exc, 'strerror', None) or exc}") from None
    if len(raw) > limit:
        raise problem(str(path), f"file is larger than {limit} bytes")
    return raw


def _read_upto(fh, limit: int, chunk: int = 1 << 20) -> bytes:
    """At most ``limit + 1`` bytes of ``fh``, read in chunks: ``read(limit + 1)`` would reserve
    ``limit`` bytes up front (2 GB for a record) however small the file."""
    parts, n = [], 0
    while n <= limit:
        part = fh.read(min(chunk, limit + 1 - n))
        if not part:
            break
        parts.append(part)
        n += len(part)
    return b"".join(parts)


def files_in(
    directory,
    wanted: Callable[[str], bool],
    recursive: bool = False,
    skip: Callable[[str], bool] = lambda name: False,
) -> list[Path]:
    """The files of ``directory`` (and its subdirectories, with ``recursive``) whose names
    ``wanted`` accepts, in name order (a directory's files before its subdirectories'); names that
    ``skip`` accepts are passed over, directories
    too. A wanted entry that is not a regular file (a FIFO, a device) is an
    :class:`~asc_sizing.io.problems.InputError` naming it, so that nothing blocks on it. Every
    file found is recorded as an input."""
    found: list[Path] = []
    refused: list[str] = []
    root = Path(directory)
    walker: Iterable = os.walk(root) if recursive else [(str(root), [], sorted(os.listdir(root)))]
    for here, dirs, names in walker:
        dirs[:] = sorted(d for d in dirs if not skip(d))
        for name in sorted(names):
            if skip(name) or not wanted(name):
                continue
            p = Path(here) / name
            try:
                st = os.stat(p)
            except OSError:
                continue  # a dangling link or a file removed meanwhile
            if stat.S_ISDIR(st.st_mode):
                continue
            if not stat.S_ISREG(st.st_mode):
                refused.append(str(p))
                continue
            found.append(p)
    if refused:
        from asc_sizing.io.problems import Problem

        raise InputError([Problem(f, None, None, "", "is not a regular file (a FIFO or device?)") for f in refused])
    for p in found:
        record(p)
    return found


LAST_EPOCH = 253_402_300_799  # 9999-12-31 23:59:59 UTC, the last second a date can show


def source_date_epoch() -> int | None:
    """``SOURCE_DATE_EPOCH`` (reproducible builds): the seconds since 1970-01-01 UTC it holds, or
    None when it is unset or empty. Anything but a whole number of seconds up to the year 9999 is
    an :class:`~asc_sizing.io.problems.InputError` (exit 2), as the reproducible-builds convention
    asks: the environment is an input of the run like its files."""
    text = os.environ.get("SOURCE_DATE_EPOCH")
    if text is None or not text.strip():
        return None
    digits = text.strip()
    if not (digits.isascii() and digits.isdigit()):
        raise problem(
            "environment",
            f"must be a whole number of seconds since 1970-01-01 UTC, got {text[:40]!r}",
            "SOURCE_DATE_EPOCH",
        )
    value = int(digits[:20])
    if len(digits) > 20 or value > LAST_EPOCH:
        raise problem("environment", f"{digits[:20]} is after the year 9999", "SOURCE_DATE_EPOCH")
    return value


def record_memory(path, per_byte: float) -> None:
    """Refuse, before it is read, a record whose parse would hold more than the run's memory cap
    (:func:`asc_sizing.io.work.memory_cap`): ``per_byte`` bytes of memory for each byte of the
    file. A file that cannot be stat'ed passes (its reader says why)."""
    from asc_sizing.io.work import Estimate, bound

    try:
        size = os.stat(path).st_size
    except (OSError, ValueError):
        return
    what = f"reading {display_name(path)} ({size:,} bytes) as rows of text"
    bound(Estimate(what, size, "bytes", size * per_byte), fix="give the log as Parquet (read in batches)")
