"""Pieces every command shares: output formats, writing results safely, turning bad input into
exit code 2 with a readable message."""

from __future__ import annotations

import os
import sys
import tempfile
from enum import Enum
from pathlib import Path
from typing import NoReturn

import typer

from asc_sizing.render.registry import render
from asc_sizing.spec.loader import InputError

EXIT_PASS, EXIT_FAIL, EXIT_INPUT = 0, 1, 2


class Axle(str, Enum):
    """The ``--axle`` choices of the commands."""

    front = "front"
    rear = "rear"


def input_error(err: InputError) -> NoReturn:
    """Print every problem on stderr, one per line, and exit 2."""
    n = len(err.problems)
    for p in err.problems:
        typer.echo(f"error: {p}", err=True)
    if n > 1:
        typer.echo(f"{n} problems; nothing was written.", err=True)
    raise typer.Exit(EXIT_INPUT)


def usage_error(message: str) -> NoReturn:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(EXIT_INPUT)


def quantity_option(name: str, text: str | None, unit: str) -> float | None:
    """A positive, finite quantity given on the command line, in SI ``unit``: ``17``, ``17V`` and
    ``'17 V'`` alike (the spec's quantity syntax; a bare number is read in ``unit``). ``None``
    stays ``None``; anything else is exit 2 with ``command line: <option>: <why>``."""
    if text is None:
        return None
    from asc_sizing.spec.loader import Problem
    from asc_sizing.units import UnitError, to_si

    try:
        value = to_si(text, unit)
    except UnitError as exc:
        input_error(InputError([Problem("command line", None, None, name, str(exc))]))
    if not value > 0:
        input_error(InputError([Problem("command line", None, None, name, f"must be positive, got {text!r}")]))
    return value


def write_output(text: str, output: Path | None) -> None:
    """Write ``text`` to ``output`` atomically (temp file + rename), or to stdout."""
    if output is None or str(output) == "-":
        sys.stdout.write(text)
        sys.stdout.flush()
        return
    target = Path(output)
    directory = target.parent if str(target.parent) else Path(".")
    try:
        fd, tmp = tempfile.mkstemp(dir=directory, prefix=f".{target.name}.", suffix=".tmp")
    except OSError as exc:
        usage_error(f"cannot write {output}: {exc.strerror or exc}")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
        os.replace(tmp, target)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        usage_error(f"cannot write {output}: {exc.strerror or exc}")


def render_rich(renderable, width: int = 110) -> str:
    """Render a rich object to plain text (for ``--format table -o FILE``)."""
    import io

    from rich.console import Console

    buf = io.StringIO()
    Console(file=buf, width=width, color_system=None, force_terminal=False, legacy_windows=False).print(renderable)
    return "\n".join(line.rstrip() for line in buf.getvalue().splitlines()) + "\n"


def print_rich(renderable) -> None:
    from rich.console import Console

    Console().print(renderable)


def emit(kind: str, result, fmt: Enum, output: Path | None) -> None:
    """Render ``result`` (a result of ``kind``, see :mod:`asc_sizing.render.registry`) in ``fmt``
    and write it. A ``table`` renderer returns a rich renderable; the others return text."""
    produced = render(kind, fmt.value, result)
    if isinstance(produced, str):
        write_output(produced, output)
    elif output is None or str(output) == "-":
        print_rich(produced)
    else:
        write_output(render_rich(produced), output)
