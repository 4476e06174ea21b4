"""The kinds of command-line values: the parsers that every command declares its parameters
with (typer's ``parser=``), so that what a value of each kind gets is the same in every command.

* :class:`InputPath` — a file (or directory) the command reads. Before the command runs, every
  one is checked (a FIFO, a device or a socket is refused without being opened) and recorded as
  an input of the run (:mod:`asc_sizing.io.inputs`).
* :class:`OutputPath` — a file the command writes; :class:`OutputDirectory` — a directory it
  writes files into. Before the command runs, every output is checked against the inputs and
  against each other (:func:`asc_sizing.io.outputs.plan`); the writing itself goes through
  :mod:`asc_sizing.io.outputs`.
* :class:`Quantity` — a physical quantity in the spec's syntax (``60``, ``60km/h``,
  ``'60 km/h'``; a bare number is read in the option's unit), converted to SI and checked
  against the option's range. Help shows the unit; an out-of-range value is exit 2.

The functions :func:`input_argument`, :func:`input_option`, :func:`output_option`,
:func:`output_dir_option` and :func:`quantity` make the typer parameters.
``tests/test_cli_contract.py`` holds every command to them.
"""

from __future__ import annotations

import math
from pathlib import Path

import typer

__all__ = [
    "InputPath",
    "OutputDirectory",
    "OutputPath",
    "Quantity",
    "Size",
    "input_argument",
    "input_option",
    "max_memory_option",
    "max_steps_option",
    "output_dir_option",
    "output_option",
    "param_kind",
    "quantity",
]


def param_kind(param):
    """The parser object (:class:`InputPath`, :class:`OutputPath`, :class:`OutputDirectory`,
    :class:`Quantity`) a command parameter was declared with, or None."""
    desc = getattr(param, "type_descriptor", None)  # typer >= 0.29
    if desc is not None:
        return getattr(desc.parameter_info, "parser", None)
    kind = getattr(param, "type", None)  # older typer: a click FuncParamType around the parser
    return getattr(kind, "func", kind)


class InputPath:
    """A file a command reads (with ``directories``: or a directory of such files).

    Parameters
    ----------
    kind : str
        What the file holds: ``spec``, ``bench``, ``profile``, ``fragment``, ``log``, ``fleet``.
    directories : bool
        A directory stands for the files in it.
    stdin : bool
        ``-`` reads standard input.
    revisions : bool
        ``REV:path`` names a file in a git revision (the value stays text).
    """

    name = "file"

    def __init__(self, kind: str, directories: bool = False, stdin: bool = False, revisions: bool = False):
        self.kind = kind
        self.directories = directories
        self.stdin = stdin
        self.revisions = revisions
        self.option = kind  # the parameter's name in messages, set by the functions below

    def __call__(self, value):
        if isinstance(value, Path) or (self.revisions and isinstance(value, str)):
            return value
        if str(value) == "":
            from asc_sizing.io.problems import problem

            raise problem("command line", "needs a file name", self.option)
        return str(value) if self.revisions else Path(str(value))


class OutputPath:
    """A file a command writes (``-``: standard output, where the command allows it).

    Parameters
    ----------
    kind : str
        What is written: ``result`` (the command's result in its ``--format``), ``csv``,
        ``fragment``, ``plot``, ``report``.
    suffixes : tuple of str
        The file name endings the command takes (empty: any).
    """

    name = "file"

    def __init__(self, kind: str = "result", suffixes: tuple[str, ...] = ()):
        self.kind = kind
        self.suffixes = suffixes
        self.option = "-o"  # the option's name in messages, set by :func:`output_option`

    def __call__(self, value):
        if str(value) == "":  # Path("") would read as the current directory
            from asc_sizing.io.outputs import OutputError

            raise OutputError(f"{self.option} needs a file name ('-' for standard output)")
        return value if isinstance(value, Path) else Path(str(value))


class OutputDirectory:
    """A directory a command writes files into (created with its parents when missing)."""

    name = "directory"

    def __init__(self, kind: str = "figures"):
        self.kind = kind
        self.option = "--output-dir"  # the option's name in messages, set by :func:`output_dir_option`

    def __call__(self, value):
        if str(value) == "":
            from asc_sizing.io.outputs import OutputError

            raise OutputError(f"{self.option} needs a directory name")
        return value if isinstance(value, Path) else Path(str(value))


def _bound_text(x: float, unit: str) -> str:
    from asc_sizing.units import from_si

    return f"{from_si(x, unit):g} {unit}"


class Quantity:
    """A physical quantity in the spec's syntax, converted to SI.

    Parameters
    ----------
    unit : str
        The unit shown in help and in which a bare number is read (``km/h``: ``60`` is 60 km/h).
    low, high : float or None
        Admitted range in SI; ``low`` excluded unless ``closed_low``.
    closed_low : bool
        Whether ``low`` itself is admitted (``--min-speed 0``).
    metavar : str
        Shown in help (``SPEED``).
    text : bool
        Return the text as given (checked) instead of the SI value, for readers that parse it.
    auto : bool
        ``auto`` is taken too, and given as None (the command chooses the value).
    """

    def __init__(
        self,
        unit: str,
        low: float | None = 0.0,
        high: float | None = None,
        closed_low: bool = False,
        metavar: str = "VALUE",
        text: bool = False,
        auto: bool = False,
    ):
        self.unit = unit
        self.auto = auto
        self.low = low
        self.high = high
        self.closed_low = closed_low
        self.name = metavar
        self.text = text
        self.option = "value"  # the option's name in messages, set by :func:`quantity`

    def __call__(self, value):
        if isinstance(value, float) and not self.text:
            return value
        if self.auto and (value is None or str(value).strip().lower() == "auto"):
            return None
        from asc_sizing.io.problems import InputError, Problem
        from asc_sizing.units import UnitError, to_si

        given = str(value)

        def refuse(why: str):
            raise InputError([Problem("command line", None, None, self.option, why)])

        try:
            si = to_si(given, self.unit)
        except UnitError as exc:
            refuse(str(exc))
        if not math.isfinite(si):
            refuse(f"{given!r} is not a finite quantity")
        if self.low is not None and (si < self.low or (si == self.low and not self.closed_low)):
            if self.low == 0:
                refuse(f"must be {'zero or more' if self.closed_low else 'positive'}, got {given!r}")
            word = "at least" if self.closed_low else "more than"
            refuse(f"must be {word} {_bound_text(self.low, self.unit)}, got {given!r}")
        if self.high is not None and si > self.high:
            refuse(f"must be at most {_bound_text(self.high, self.unit)}, got {given!r}")
        return given if self.text else si


def input_argument(kind: str, help: str, *, required: bool = False, **flags):
    """A positional input (``CONFIG``, ``BENCH...``, ``LOGS...``) of kind ``kind``."""
    return typer.Argument(... if required else None, parser=InputPath(kind, **flags), help=help, show_default=False)


def input_option(kind: str, *decls: str, help: str, **flags):
    """An input option (``--config SPEC``, ``--bench FILE``) of kind ``kind``."""
    parse = InputPath(kind, **flags)
    parse.option = decls[0]
    return typer.Option(None, *decls, parser=parse, help=help)


def output_option(*decls: str, help: str, kind: str = "result", suffixes: tuple[str, ...] = (), required: bool = False):
    """An output file option (``-o FILE``, ``--plot FILE``, ``--targets-out FILE``)."""
    parse = OutputPath(kind, suffixes)
    parse.option = decls[0]
    return typer.Option(
        ... if required else None,
        *decls,
        parser=parse,
        help=help,
        show_default=False,
    )


def output_dir_option(*decls: str, help: str, kind: str = "figures", required: bool = False, hidden: bool = False):
    """An output directory option (``--output-dir DIR``, ``--figures DIR``)."""
    parse = OutputDirectory(kind)
    parse.option = decls[0]
    return typer.Option(
        ... if required else None,
        *decls,
        parser=parse,
        help=help,
        show_default=False,
        hidden=hidden,
    )


def quantity(
    default,
    *decls: str,
    unit: str,
    help: str,
    low: float | None = 0.0,
    high: float | None = None,
    closed_low: bool = False,
    metavar: str = "VALUE",
    text: bool = False,
    auto: bool = False,
):
    """A quantity option: ``help`` gains the unit (``[km/h]``) and the admitted range; with
    ``auto`` the word ``auto`` is taken too (as None)."""
    parse = Quantity(unit, low, high, closed_low, metavar, text, auto)
    parse.option = next((d for d in decls if d.startswith("--")), decls[0])  # --speed, as the spec syntax
    return typer.Option(
        default,
        *decls,
        parser=parse,
        help=f"{help} [{unit}]",
        show_default=default is not None,
    )


class Size:
    """A memory size (``2GiB``, ``'500 MB'``, ``8e9``) in bytes, for ``--max-memory``."""

    name = "SIZE"

    def __call__(self, value):
        if isinstance(value, int):
            return value
        from asc_sizing.io.problems import problem
        from asc_sizing.io.work import parse_size

        try:
            return parse_size(str(value))
        except ValueError as exc:
            raise problem("command line", str(exc), "--max-memory") from None


def max_steps_option(default: int, unit: str):
    """``--max-steps N``: refuse a run of more ``unit`` than N (estimated before it starts)."""
    return typer.Option(
        default,
        "--max-steps",
        min=1,
        metavar="N",
        help=f"Refuse a run of more {unit} than N (estimated before it starts).",
    )


def max_memory_option():
    """``asc --max-memory SIZE``: refuse a run whose estimated memory is above SIZE."""
    from asc_sizing.io.work import MAX_MEMORY, size_text

    return typer.Option(
        size_text(MAX_MEMORY).replace(" ", ""),
        "--max-memory",
        parser=Size(),
        metavar="SIZE",
        help="Refuse a run whose estimated memory is above SIZE (e.g. 8GiB; estimated before it starts).",
    )
