"""The one way a run writes a file: every ``-o FILE``, ``--targets-out``, figure directory,
report and CI report goes through :func:`write` or an :class:`OutputDir`.

What every output gets, whichever command writes it:

* **atomic replacement**: the bytes go to a temporary file beside the target, which is renamed
  over it, so a reader never sees half a file and a failed run leaves the old file untouched;
* **an existing file keeps its mode**; a new one gets the umask's (``0666 & ~umask``);
* **a symbolic link is written through** to the file it names (the link stays a link);
* a **character device** (``/dev/null``) is written to directly; any other file that is not a
  regular file (a directory, a FIFO, a socket) is refused;
* **no output replaces an input of the run**: :func:`protect` records each input (by device and
  inode, so another name, a hard link or a symbolic link to it is the same file) and a write over
  one is refused;
* **no two outputs of one run share a file** (two ``-o`` naming one file, two figures of one
  directory with one name): the second is refused rather than silently winning.

:func:`plan` checks a command's outputs before any work is done (an output over an input, a
missing directory, a directory where a file is expected), so that a run which could not write its
result does not start. Problems raise :class:`OutputError` (the command line exits 2 on it).

This module uses the standard library only: the CI gate (``cli/ci_gate.py``), which runs without
the package installed, loads it by its path.
"""

from __future__ import annotations

import os
import stat
import tempfile
from collections.abc import Iterable
from pathlib import Path

STDOUT = "-"  # the file name that means standard output


class OutputError(Exception):
    """An output that cannot or may not be written; the message says which and why."""


class _Ledger:
    """The inputs and outputs of one run."""

    def __init__(self) -> None:
        self.inputs: dict[tuple[int, int], str] = {}  # (device, inode) -> the input as named
        self.outputs: dict[str, str] = {}  # real path -> the output as named


_run = _Ledger()


def reset() -> None:
    """Start a new run: forget the inputs and outputs recorded so far (each command starts one)."""
    global _run
    _run = _Ledger()


def _stat(path) -> os.stat_result | None:
    try:
        return os.stat(path)
    except (FileNotFoundError, NotADirectoryError):
        return None
    except (OSError, ValueError) as exc:
        raise OutputError(f"cannot write {path}: {getattr(exc, 'strerror', None) or exc}") from None


def protect(path, name: str | None = None) -> None:
    """Record ``path`` as an input of this run: no output of the run may replace that file, under
    this name or any other. A path that names no regular file is ignored."""
    try:
        st = os.stat(path)
    except (OSError, ValueError):
        return
    if stat.S_ISREG(st.st_mode):
        _run.inputs.setdefault((st.st_dev, st.st_ino), str(path if name is None else name))


def _input_at(target: str) -> str | None:
    st = _stat(target)
    return None if st is None else _run.inputs.get((st.st_dev, st.st_ino))


def check(path, what: str = "-o") -> None:
    """Refuse an output before any work: an empty name, an input of the run, a directory (or
    another file that is not a regular file or a character device), or a file in a directory
    that does not exist. ``-`` (standard output) always passes."""
    text = str(path)
    if text == "":
        raise OutputError(f"{what} needs a file name ('-' for standard output)")
    if text == STDOUT:
        return
    target = os.path.realpath(path)
    name = _input_at(target)
    if name is not None:
        raise OutputError(f"refusing to write {path}: it is the input file {name}")
    st = _stat(target)
    if st is None:
        parent = os.path.dirname(target)
        if not os.path.isdir(parent):
            shown = os.path.dirname(text) or "."
            raise OutputError(f"cannot write {path}: the directory {shown} does not exist")
        return
    if stat.S_ISDIR(st.st_mode):
        raise OutputError(f"{what} {path}: is a directory; {what} needs a file name ('-' for standard output)")
    if not (stat.S_ISREG(st.st_mode) or stat.S_ISCHR(st.st_mode)):
        raise OutputError(f"refusing to write {path}: it is not a regular file")


def plan(outputs: Iterable[tuple[str, object]]) -> None:
    """:func:`check` every ``(option, path)`` of a command (``None`` paths skipped) and refuse two
    that name the same file."""
    seen: dict[str, tuple[str, str]] = {}
    for what, path in outputs:
        if path is None:
            continue
        check(path, what)
        if str(path) == STDOUT:
            continue
        key = os.path.realpath(path)
        if key in seen:
            other, name = seen[key]
            raise OutputError(f"{what} {path} and {other} {name} are the same file; give each output its own")
        seen[key] = (what, str(path))


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def replace(target: Path, data: bytes, mode: int | None = None) -> None:
    """Write ``data`` to ``target`` through a temporary file in its directory and a rename, with
    ``mode`` (default: the umask's); ``OSError`` propagates and the target is left as it was."""
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, (0o666 & ~_umask()) if mode is None else mode)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write(path, data: bytes | str, what: str = "-o") -> bool:
    """Write ``data`` (text is written as UTF-8) to the file ``path``; True when it replaced an
    existing file. See the module docstring for what is refused."""
    text = str(path)
    if text in ("", STDOUT):
        raise OutputError(f"{what} needs a file name")
    target = Path(os.path.realpath(path))  # through symbolic links to the file they name
    name = _input_at(str(target))
    if name is not None:
        raise OutputError(f"refusing to write {path}: it is the input file {name}")
    if str(target) in _run.outputs:
        raise OutputError(
            f"refusing to write {path}: this run already wrote that file (as {_run.outputs[str(target)]})"
        )
    payload = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    st = _stat(target)
    if st is not None and stat.S_ISDIR(st.st_mode):
        raise OutputError(f"{what} {path}: is a directory; {what} needs a file name ('-' for standard output)")
    try:
        if st is not None and not stat.S_ISREG(st.st_mode):
            if not stat.S_ISCHR(st.st_mode):
                raise OutputError(f"refusing to write {path}: it is not a regular file")
            with open(target, "wb") as fh:  # /dev/null and the like: written to, never replaced
                fh.write(payload)
        else:
            replace(target, payload, stat.S_IMODE(st.st_mode) if st is not None else None)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror or exc}") from None
    _run.outputs[str(target)] = text
    return st is not None and stat.S_ISREG(st.st_mode)


def append(path, text: str) -> None:
    """Append ``text`` to the file ``path`` (a CI job summary, an outputs file the CI provides);
    an input of the run is refused like in :func:`write`."""
    name = _input_at(os.path.realpath(path))
    if name is not None:
        raise OutputError(f"refusing to append to {path}: it is the input file {name}")
    try:
        with open(path, "a", encoding="utf-8") as fh:
            fh.write(text)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror or exc}") from None


def _check_name(name: str) -> tuple[str, ...]:
    """The parts of a file name relative to an output directory: plain names, none empty, ``.``
    or ``..``, none hidden, no control characters."""
    parts = tuple(name.split("/"))
    for part in parts:
        if part in ("", ".", "..") or part.startswith(".") or any(ord(c) < 32 or c in "\\\x7f" for c in part):
            raise OutputError(f"{name!r} is not a plain file name for an output directory")
    return parts


class OutputDir:
    """A directory that a run writes several files into (``asc figures -d DIR``, ``asc usage
    --figures DIR``).

    The directory (and its parents) is created on the first write. Every file goes through
    :func:`write`. :meth:`write_all` refuses two files of one run with the same name (compared
    without case, as a case-insensitive file system would) before it writes any; :attr:`replaced`
    lists the files that existed before (:meth:`replaced_note` says so in words).
    """

    def __init__(self, path, what: str = "--output-dir"):
        self.path = Path(path)
        self.what = what
        self.names: dict[str, str] = {}  # casefolded name -> name as written
        self.replaced: list[str] = []
        self.written: list[Path] = []

    def check(self) -> None:
        """Refuse, before any work, a directory name that is empty or names an existing file."""
        if str(self.path) == "":
            raise OutputError(f"{self.what} needs a directory name")
        st = _stat(self.path)
        if st is not None and not stat.S_ISDIR(st.st_mode):
            raise OutputError(f"{self.what} {self.path}: not a directory")

    def create(self) -> Path:
        """Create the directory (and its parents) now, for files that others write into it."""
        self.check()
        try:
            self.path.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise OutputError(f"cannot create {self.path}: {exc.strerror or exc}") from None
        return self.path

    def _claim(self, name: str) -> None:
        _check_name(name)
        key = name.casefold()
        if key in self.names:
            raise OutputError(
                f"two outputs of this run are both named {name!r} in {self.path}"
                + ("" if self.names[key] == name else f" ({self.names[key]!r})")
                + "; nothing was written"
            )
        self.names[key] = name

    def write_all(self, items: Iterable[tuple[str, bytes | str]]) -> list[Path]:
        """Write every ``(name, data)``; the names are checked (unique, plain) before any write.
        Returns the paths written."""
        items = list(items)
        for name, _ in items:
            self._claim(name)
        return [self._write(name, data) for name, data in items]

    def write(self, name: str, data: bytes | str) -> Path:
        """Write one file ``name`` (a plain name, or ``a/b/c`` of plain names) into the directory."""
        self._claim(name)
        return self._write(name, data)

    def _write(self, name: str, data: bytes | str) -> Path:
        self.check()
        path = self.path.joinpath(*_check_name(name))
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise OutputError(f"cannot create {path.parent}: {exc.strerror or exc}") from None
        if write(path, data, f"{self.what} {self.path}"):
            self.replaced.append(name)
        self.written.append(path)
        return path

    def replaced_note(self) -> str | None:
        """``replaced N existing file(s) in DIR: a, b`` when this run replaced files, else None."""
        if not self.replaced:
            return None
        names = ", ".join(self.replaced[:8]) + (", ..." if len(self.replaced) > 8 else "")
        return f"replaced {len(self.replaced)} existing file(s) in {self.path}: {names}"
