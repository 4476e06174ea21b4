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
import os
import sys
import traceback

import typer
from typer.core import TyperGroup

from asc_sizing.schema.loader import InputError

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
_HELP_TYPES = {"<bool>": None, "<path>": "FILE", "<list[Path]>": "FILE...", "<str>": "TEXT", "<int>": "N"}


def _readable_type(original):
    def display_type_rich(self, ctx):
        if getattr(self, "is_flag", False):
            return None
        shown = original(self, ctx)
        if self.metavar is not None:
            return self.metavar
        return _HELP_TYPES.get(shown, shown)

    return display_type_rich


try:  # the help layout of typer >= 0.16; older releases print click's metavars, already readable
    from typer.core import TyperArgument, TyperOption

    for _cls in (TyperOption, TyperArgument):
        if hasattr(_cls, "display_type_rich"):
            _cls.display_type_rich = _readable_type(_cls.display_type_rich)
except ImportError:
    pass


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
    """The ``asc`` command group: every command runs under the exit-code contract."""

    def invoke(self, ctx):
        ascii_safe_streams()
        try:
            return super().invoke(ctx)
        except _PASS_THROUGH:
            raise
        except InputError as err:  # bad input found after loading (e.g. a meaningless sheet)
            from asc_sizing.cli.common import input_error

            input_error(err)
        except BrokenPipeError:
            raise  # the reader went away (``asc size | head``): typer handles it
        except Exception as exc:  # noqa: BLE001 - the point: no bug reads as a verdict
            raise internal_error(exc, debug_requested(ctx)) from None
