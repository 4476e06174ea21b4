"""What every command runs inside: the exit-code contract and a usable output stream.

* Any exception that is not bad input, a usage error or an ordinary exit is a bug. It exits 3
  with ``internal error, please report`` (the traceback only under ``--debug`` or with
  ``ASC_DEBUG=1``), so a bug can never read as a failing verdict (exit 1) in CI.
* On a stdout or stderr whose encoding cannot hold the sheet's symbols (``PYTHONIOENCODING=ascii``,
  ``LC_ALL=C`` without locale coercion) the symbols are written in ASCII (``±`` as ``+/-``,
  ``≥`` as ``>=``...) instead of raising ``UnicodeEncodeError``.
"""

from __future__ import annotations

import codecs
import inspect
import os
import sys
import traceback
import warnings
from pathlib import Path

import typer
from typer.core import TyperCommand, TyperGroup

from asc_sizing.io.problems import InputError

EXIT_INTERNAL = 3
DEBUG_ENV = "ASC_DEBUG"

# exceptions that carry their own exit code (typer/click's parse errors, Exit, Abort)
_PASS_THROUGH: tuple[type[BaseException], ...] = (typer.Exit, typer.Abort, KeyboardInterrupt)
if hasattr(typer, "TyperException"):
    _PASS_THROUGH += (typer.TyperException,)
if typer.Exit.__module__.partition(".")[0] == "click":  # older typer releases use click itself
    import click

    _PASS_THROUGH += (click.exceptions.ClickException, click.exceptions.Exit, click.exceptions.Abort)

# ASCII spellings of the non-ASCII symbols the tool prints
ASCII_FALLBACK = {
    "±": "+/-",
    "×": "x",
    "≥": ">=",
    "≤": "<=",
    "→": "->",
    "↳": "->",
    "—": "--",
    "–": "-",
    "−": "-",
    "·": "*",
    "°": "deg",
    "²": "^2",
    "³": "^3",
    "¹": "^1",
    "⁻": "^-",
    "µ": "u",
    "μ": "u",
    "Ω": "ohm",
    "φ": "phi",
    "β": "beta",
    "η": "eta",
    "τ": "tau",
    "γ": "gamma",
    "α": "alpha",
    "ω": "omega",
    "✅": "[ok]",
    "✗": "x",
    "❌": "[x]",
    "⚠": "[!]",
    "⚑": "[!]",
    "⛔": "[!]",
    "💥": "[!!]",
    "\ufe0f": "",
    "…": "...",
    "─": "-",
    "━": "-",
    "│": "|",
    "┃": "|",
}
ERRORS_HANDLER = "asc-ascii"


SUPERSCRIPTS = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-"))  # an exponent (10⁻³) is written 10^-3
ASCII_FALLBACK.update({c: "^" + d for c, d in SUPERSCRIPTS.items() if c not in ASCII_FALLBACK})


def _ascii_replace(exc: UnicodeError) -> tuple[str, int]:
    if not isinstance(exc, UnicodeEncodeError):
        raise exc
    bad = exc.object[exc.start : exc.end]
    if len(bad) > 1 and all(c in SUPERSCRIPTS for c in bad):
        return "^" + "".join(SUPERSCRIPTS[c] for c in bad), exc.end
    return "".join(ASCII_FALLBACK.get(c, "?") for c in bad), exc.end


codecs.register_error(ERRORS_HANDLER, _ascii_replace)


def _is_unicode(encoding: str | None) -> bool:
    return bool(encoding) and codecs.lookup(encoding).name.startswith("utf")


def ascii_safe_streams() -> None:
    """Make ``sys.stdout``/``sys.stderr`` write unencodable symbols in ASCII instead of failing."""
    for stream in (sys.stdout, sys.stderr):
        encoding = getattr(stream, "encoding", None)
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is None or encoding is None:
            continue
        try:
            if not _is_unicode(encoding):
                reconfigure(errors=ERRORS_HANDLER)
        except (LookupError, ValueError, OSError):
            pass


# readable help: FILE rather than <path>, nothing rather than <bool> after a flag
_HELP_TYPES = {
    "<bool>": None,
    "<path>": "FILE",
    "<list[Path]>": "FILE...",
    "<str>": "TEXT",
    "<list[str]>": "TEXT",
    "<int>": "N",
    "<float>": "NUMBER",
}


def _readable_type(original):
    def display_type_rich(self, ctx):
        if getattr(self, "is_flag", False):
            return None
        if self.metavar is not None:
            return self.metavar
        from asc_sizing.cli.params import InputPath, OutputDirectory, OutputPath, Quantity, param_kind

        kind = param_kind(self)
        many = "..." if getattr(self, "nargs", 1) != 1 or getattr(self, "multiple", False) else ""
        if isinstance(kind, InputPath):
            return ("PATH" if kind.directories else "FILE") + many
        if isinstance(kind, OutputPath):
            return "FILE"
        if isinstance(kind, OutputDirectory):
            return "DIR"
        if isinstance(kind, Quantity):
            return kind.name
        shown = original(self, ctx)
        return _HELP_TYPES.get(shown, shown)

    return display_type_rich


def _usage_name(self) -> str:
    """An argument on the usage line: ``CONFIG``, ``[CONFIG]``, ``LOGS...``."""
    name = (self.metavar or self.name).upper()
    name = name if self.required else f"[{name}]"
    return name + ("..." if self.nargs != 1 else "")


try:  # the help layout of typer >= 0.16; older releases print click's metavars, already readable
    from typer.core import TyperArgument, TyperOption

    for _cls in (TyperOption, TyperArgument):
        if hasattr(_cls, "display_type_rich"):
            _cls.display_type_rich = _readable_type(_cls.display_type_rich)
    if hasattr(TyperArgument, "_usage_display_name"):
        TyperArgument._usage_display_name = _usage_name
except ImportError:
    pass


def plain_help(text: str | None) -> str | None:
    """Help text as typer's rich layout should show it: brackets escaped, so that units such as
    ``[km/h]`` are not read as markup and dropped, and the lines of each paragraph joined, so that
    a docstring's line breaks do not cut a sentence in the command list."""
    if not text:
        return text
    from rich.markup import escape

    paragraphs = [" ".join(line.strip() for line in p.splitlines()) for p in inspect.cleandoc(text).split("\n\n")]
    return escape("\n\n".join(paragraphs))


class AscCommand(TyperCommand):
    """Every ``asc`` command: readable help, and the checks of its files before it runs.

    Before the command's body runs, each :class:`~asc_sizing.cli.params.InputPath` value is
    checked (a FIFO or device is refused unopened) and recorded as an input of the run, and the
    :class:`~asc_sizing.cli.params.OutputPath` and
    :class:`~asc_sizing.cli.params.OutputDirectory` values are checked against the inputs and
    against each other (:func:`asc_sizing.io.outputs.plan`).
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.help = plain_help(self.help)
        self.short_help = plain_help(self.short_help)
        for p in self.params:
            if getattr(p, "help", None):
                p.help = plain_help(p.help)

    def invoke(self, ctx):
        preflight(self.params, ctx.params)
        return super().invoke(ctx)


def _values(value) -> list:
    if value is None:
        return []
    return [v for v in value if v is not None] if isinstance(value, (list, tuple)) else [value]


def option_name(param) -> str:
    """How a parameter is named in messages: its first option as declared (``-o``), else its name."""
    opts = [o for o in getattr(param, "opts", None) or [] if o.startswith("-")]
    return opts[0] if opts else param.name


def preflight(params, values: dict) -> None:
    """Check a command's files before any work (see :class:`AscCommand`)."""
    from asc_sizing.cli.params import InputPath, OutputDirectory, OutputPath, param_kind
    from asc_sizing.io import inputs, outputs

    files, dirs = [], []
    for p in params:
        t = param_kind(p)
        for v in _values(values.get(p.name)):
            if isinstance(t, InputPath):
                inputs.check_named(v, directories=t.directories)
            elif isinstance(t, OutputPath):
                files.append((option_name(p), v))
            elif isinstance(t, OutputDirectory):
                dirs.append((option_name(p), v))
    outputs.plan(files)
    for what, d in dirs:
        outputs.OutputDir(d, what).check()
        for other, f in files:
            if str(f) not in ("", outputs.STDOUT) and Path(f).resolve() == Path(d).resolve():
                raise outputs.OutputError(f"{what} {d} and {other} {f} are the same path")


def internal_error(exc: BaseException, debug: bool) -> typer.Exit:
    """Report a bug on stderr; the caller raises the returned ``Exit(3)``."""
    if debug:
        traceback.print_exception(type(exc), exc, exc.__traceback__, file=sys.stderr)
    text = str(exc).strip().splitlines()
    detail = f"{type(exc).__name__}: {text[0][:300]}" if text else type(exc).__name__
    hint = "" if debug else " (run `asc --debug ...` for the traceback)"
    typer.echo(f"error: internal error, please report: {detail}{hint}", err=True)
    return typer.Exit(EXIT_INTERNAL)


def debug_requested(ctx) -> bool:
    return bool(ctx.params.get("debug")) or os.environ.get(DEBUG_ENV, "") not in ("", "0")


class AscGroup(TyperGroup):
    """The ``asc`` command group: every command runs under the exit-code contract, as a run of
    its own (its inputs and outputs recorded afresh), with readable help."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.help = plain_help(self.help)

    def parse_args(self, ctx, args):
        """The group's own options (``asc --max-memory``) are parsed here, outside :meth:`invoke`:
        bad values exit 2 the same way."""
        try:
            return super().parse_args(ctx, args)
        except InputError as err:
            from asc_sizing.cli.common import input_error

            input_error(err)

    def invoke(self, ctx):
        from asc_sizing.io import outputs
        from asc_sizing.io.work import WorkError, set_memory_cap

        ascii_safe_streams()
        if ctx.parent is None:  # a new run: no inputs, outputs or memory cap of a previous one
            outputs.reset()
            set_memory_cap(None)
        try:
            with warnings.catch_warnings():
                # numpy's floating-point notes (a division by zero in a masked-out lane) are no
                # message for the user: results are checked where they arise, and no output
                # carries a NaN (the JSON writer turns one into null)
                warnings.simplefilter("ignore", RuntimeWarning)
                return super().invoke(ctx)
        except _PASS_THROUGH:
            raise
        except InputError as err:  # bad input found after loading (e.g. a meaningless sheet)
            from asc_sizing.cli.common import input_error

            input_error(err)
        except (outputs.OutputError, WorkError) as err:  # an output that may not be written, a run too large
            from asc_sizing.cli.common import usage_error

            usage_error(str(err))
        except BrokenPipeError:
            raise  # the reader went away (``asc size | head``): typer handles it
        except Exception as exc:  # noqa: BLE001 - the point: no bug reads as a verdict
            raise internal_error(exc, debug_requested(ctx)) from None
