"""Pieces every command shares: output formats, writing results safely, turning bad input into
exit code 2 with a readable message."""

from __future__ import annotations

import os
import sys
from enum import Enum
from pathlib import Path
from typing import NoReturn

import typer

from asc_sizing.output import render
from asc_sizing.schema.loader import InputError

EXIT_PASS, EXIT_FAIL, EXIT_INPUT = 0, 1, 2
OUTPUT = {"quiet": False, "verbose": False}  # set by ``asc --quiet`` / ``asc --verbose``


class Axle(str, Enum):
    """The ``--axle`` choices of the commands."""

    front = "front"
    rear = "rear"


def spec_axle(cfg, axle: Axle | None, path: str, raw: bytes) -> str:
    """The axle an ``--axle`` option names: as given, else the spec's first actuator (front
    before rear). An axle without an actuator in the spec is exit 2 at the ``actuators`` line."""
    name = axle.value if axle is not None else cfg.axles[0]
    if name not in cfg.axles:
        from asc_sizing.schema.loader import spec_error

        has = " and ".join(cfg.axles)
        input_error(
            spec_error([("actuators", f"--axle {name}: the spec has no {name} actuator (only {has})")], raw, path)
        )
    return name


def input_error(err: InputError) -> NoReturn:
    """Print every problem on stderr, one per line, and exit 2."""
    n = len(err.problems)
    for p in err.problems:
        typer.echo(f"error: {p}", err=True)
    if n > 1:
        typer.echo(f"{n} problems; nothing was written.", err=True)
    raise typer.Exit(EXIT_INPUT)


def load_spec(config: str | Path | None):
    """``(cfg, display path, raw bytes)`` of the spec at ``config`` (None: the embedded reference);
    bad input exits 2."""
    from asc_sizing.schema.loader import load_config

    try:
        return load_config(config)
    except InputError as err:
        input_error(err)


def usage_error(message: str) -> NoReturn:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(EXIT_INPUT)


def quantity_option(name: str, text: str | None, unit: str) -> float | None:
    """A positive, finite quantity given on the command line, in SI ``unit``: ``17``, ``17V`` and
    ``'17 V'`` alike (the spec's quantity syntax, :class:`asc_sizing.cli.params.Quantity`; a bare
    number is read in ``unit``). ``None`` stays ``None``; anything else is exit 2 with
    ``command line: <option>: <why>``."""
    if text is None:
        return None
    from asc_sizing.cli.params import Quantity

    parse = Quantity(unit)
    parse.option = name
    try:
        return parse(text)
    except InputError as err:
        input_error(err)


def source_date_epoch() -> int | None:
    """``SOURCE_DATE_EPOCH`` as seconds, or None (:func:`asc_sizing.io.inputs.source_date_epoch`);
    a malformed value exits 2."""
    from asc_sizing.io.inputs import source_date_epoch as read

    try:
        return read()
    except InputError as err:
        input_error(err)


FORMAT_HELP = "Output format. Default: from the extension of -o (.json, .md, .xml), else table."

# output file extensions and the format they imply (``-o out.json`` writes JSON)
EXTENSION_FORMATS = {".json": "json", ".md": "markdown", ".markdown": "markdown", ".xml": "junit", ".csv": "csv"}


def _to_stdout(output: Path | None) -> bool:
    return output is None or str(output) == "-"


def output_format(kind: str | tuple[str, ...], fmt, output: Path | None, inputs=()) -> str:
    """The format to write and a checked ``-o``: called before any work is done.

    * ``-o ''`` is a usage error; ``-o`` naming one of ``inputs`` is refused (a run never writes
      over its own input);
    * without ``--format`` (``fmt`` None) the format follows the extension of ``-o``
      (``.json``, ``.md``, ``.xml``, ``.csv``), else the command's first format (``table``);
      a ``--format`` that contradicts the extension is refused.
    """
    from asc_sizing.output import formats

    available = formats(kind) if isinstance(kind, str) else tuple(kind)  # a result kind, or its formats
    given = getattr(fmt, "value", fmt)
    check_output(output, inputs)
    if _to_stdout(output):
        return given or available[0]
    implied = EXTENSION_FORMATS.get(Path(output).suffix.lower())
    if given and implied and given != implied:
        usage_error(f"--format {given} contradicts the extension of {output} ({implied}); drop one")
    if implied is not None and implied not in available:
        usage_error(f"{output} asks for {implied}, but this command writes {', '.join(available)}")
    return given or implied or available[0]


def check_output(output: Path | None, inputs=()) -> None:
    """Refuse, before any work, an ``-o`` that cannot be written: ``-o ''``, one of ``inputs`` (a
    run never writes over its own input), a directory, a file in a missing directory
    (:func:`asc_sizing.io.outputs.check`)."""
    from asc_sizing.io.outputs import OutputError, check, protect

    for item in inputs:
        if item is not None:
            protect(item)
    if output is None:
        return
    try:
        check(output, "-o")
    except OutputError as exc:
        usage_error(str(exc))


def write_output(text: str | bytes, output: Path | None, what: str = "-o") -> None:
    """Write ``text`` to ``output`` through the output gate (:func:`asc_sizing.io.outputs.write`:
    atomic, mode kept, links written through, never over an input), or to stdout for ``None`` and
    ``-``. A refusal exits 2."""
    from asc_sizing.io.outputs import OutputError, write

    if _to_stdout(output):
        if not OUTPUT["quiet"]:
            if isinstance(text, bytes):
                sys.stdout.flush()
                sys.stdout.buffer.write(text)
            else:
                sys.stdout.write(text)
            sys.stdout.flush()
        return
    try:
        write(output, text, what)
    except OutputError as exc:
        usage_error(str(exc))
    if OUTPUT["verbose"]:
        typer.echo(f"wrote {output}", err=True)


FILE_WIDTH = 110  # columns of a table written with -o
MAX_WIDTH = 400  # widest a non-terminal table grows so that no cell is cut


def _fitting_width(renderable, base: int, unwrapped: bool = False) -> int:
    """``base`` columns, or more when a cell that may not wrap (a file name, an id) needs them, so
    nothing is cut; with ``unwrapped``, as wide as the longest line (up to ``MAX_WIDTH``)."""
    from rich.console import Console

    probe = Console(width=MAX_WIDTH, color_system=None, force_terminal=False, legacy_windows=False)
    m = probe.measure(renderable)
    need = m.maximum if unwrapped else m.minimum + 8  # rich's minimum leaves no room for padding
    return max(base, min(need, MAX_WIDTH))


def render_rich(renderable, width: int = FILE_WIDTH) -> str:
    """Render a rich object to plain text (for ``--format table -o FILE``), at least ``width``
    columns wide and wide enough that no cell is cut."""
    import io

    from rich.console import Console

    buf = io.StringIO()
    width = _fitting_width(renderable, width)
    Console(file=buf, width=width, color_system=None, force_terminal=False, legacy_windows=False).print(renderable)
    return "\n".join(line.rstrip() for line in buf.getvalue().splitlines()) + "\n"


def _plain_stdout() -> bool:
    """stdout is a pipe or a file that takes UTF-8, where rich prints no styles, and nothing in the
    environment asks rich to act as a terminal."""
    if sys.platform == "win32" or "TTY_COMPATIBLE" in os.environ or "FORCE_COLOR" in os.environ:
        return False
    try:
        if sys.stdout.isatty():
            return False
    except (AttributeError, ValueError):
        return False
    return (getattr(sys.stdout, "encoding", None) or "utf-8").lower().startswith("utf")


def print_rich(renderable) -> None:
    """Print a rich object on stdout: at the terminal's width; on a pipe or a redirected file at
    least 80 columns (``COLUMNS``) and as wide as its longest line, so that nothing is cut or
    broken for ``grep``."""
    if OUTPUT["quiet"]:
        return
    if _plain_stdout():  # what rich would print there, without importing it (asc_sizing.output.table.layout)
        from asc_sizing.output.table.layout import plain_text

        text = plain_text(renderable, MAX_WIDTH)
        if text is not None:
            sys.stdout.write(text)
            return
    from rich.console import Console

    console = Console()
    if console.is_terminal:
        console.print(renderable)
        return
    # a pipe or a file: wide enough for the longest line, without rich's padding to that width
    console = Console(width=_fitting_width(renderable, console.width, unwrapped=True))
    with console.capture() as captured:
        console.print(renderable)
    sys.stdout.write("".join(line.rstrip() + "\n" for line in captured.get().splitlines()))


def emit(kind: str, result, fmt: Enum | str, output: Path | None) -> None:
    """Render ``result`` (a result of ``kind``, see :mod:`asc_sizing.output.registry`) in ``fmt``
    and write it. A ``table`` renderer returns a rich renderable; the others return text."""
    produced = render(kind, getattr(fmt, "value", fmt), result)
    if isinstance(produced, str):
        write_output(produced, output)
    elif output is None or str(output) == "-":
        print_rich(produced)
    else:
        write_output(render_rich(produced), output)
