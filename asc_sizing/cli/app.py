"""The ``asc`` Typer application. Each command lives in its own module under ``cli/`` and
registers itself on :data:`app`; heavy imports stay inside the command bodies."""

from __future__ import annotations

import importlib
import os
import sys

import typer

from asc_sizing import __version__
from asc_sizing.cli._runtime import AscCommand, AscGroup
from asc_sizing.cli.params import max_memory_option

# The CLI uses no pydantic plugins; looking them up scans every installed distribution's entry
# points (about 10 ms of start-up). A user who sets the variable keeps their choice.
os.environ.setdefault("PYDANTIC_DISABLE_PLUGINS", "__all__")


def _skip_plugin_loader() -> None:
    """With every pydantic plugin disabled, stand in for pydantic's plugin loader module.

    The loader answers "no plugins" when ``PYDANTIC_DISABLE_PLUGINS`` disables them all, but
    importing it imports ``importlib.metadata`` (and with it ``email``, ``zipfile``, ``csv``):
    10-20 ms of the first model class built. The stand-in gives the loader's answer for that case
    and nothing else: when the user's own setting of the variable leaves plugins on (or names
    single plugins), pydantic's loader runs.
    """
    name = "pydantic.plugin._loader"
    if os.environ.get("PYDANTIC_DISABLE_PLUGINS") not in ("__all__", "1", "true") or name in sys.modules:
        return
    import types

    loader = types.ModuleType(name, "pydantic's plugin loader with every plugin disabled: no plugins")
    loader.get_plugins = lambda: ()
    sys.modules[name] = loader


_skip_plugin_loader()


EXIT_CODES_HELP = (
    "Exit codes: 0 pass, 1 fail (a failing verdict), 2 bad input or usage, 3 internal error (a bug; please report)."
)


class AscTyper(typer.Typer):
    """A Typer application whose commands are :class:`~asc_sizing.cli._runtime.AscCommand`: a
    command added with ``@app.command`` gets the checks of its files and the readable help
    without asking for them."""

    def command(self, *args, cls=None, **kwargs):
        return super().command(*args, cls=cls or AscCommand, **kwargs)


app = AscTyper(
    name="asc",
    cls=AscGroup,
    help="Size electric active stabilizer actuators, check bench data against the sheet, gate spec changes.\n\n"
    + EXIT_CODES_HELP,
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"asc-sizing {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(
    ctx: typer.Context,
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
    debug: bool = typer.Option(
        False, "--debug", help="Show the traceback of an internal error (exit 3); also ASC_DEBUG=1."
    ),
    quiet: bool = typer.Option(
        False,
        "--quiet",
        "-q",
        help="No report on stdout and no progress bar (only the exit code; -o files are still written).",
    ),
    verbose: bool = typer.Option(False, "--verbose", "-v", help="Also say on stderr which files were written."),
    max_memory: int = max_memory_option(),
) -> None:
    """Electric active stabilizer actuator sizing (exit 0 pass, 1 fail, 2 bad input or usage, 3 internal error)."""
    from asc_sizing.cli.common import OUTPUT
    from asc_sizing.io.work import set_memory_cap

    if quiet and verbose:
        raise typer.BadParameter("--quiet and --verbose exclude each other")
    OUTPUT.update(quiet=quiet, verbose=verbose)
    set_memory_cap(max_memory)
    from asc_sizing.cli._progress import command_progress

    ctx.with_resource(command_progress(quiet))  # a progress bar on a terminal, for the whole command


# command modules, in help order; each defines its command with ``@app.command``
COMMAND_MODULES = (
    "size",
    "explore",
    "tolerance",
    "check",
    "diff",
    "motor",
    "simulate",
    "drive",
    "usage",
    "figures",
    "report",
    "schema",
)
for _name in COMMAND_MODULES:
    importlib.import_module(f"asc_sizing.cli.{_name}")


def _notes_on_stderr() -> None:
    """Show the package's notices (:class:`asc_sizing._fast.Notice`: how a run is done, e.g. on
    the slow path) as one ``note:`` line on stderr instead of a Python warning."""
    import warnings

    from asc_sizing._fast import Notice

    shown = warnings.showwarning

    def show(message, category, filename, lineno, file=None, line=None):
        if issubclass(category, Notice):
            sys.stderr.write(f"note: {message}\n")
        else:
            shown(message, category, filename, lineno, file, line)

    warnings.showwarning = show


def main() -> None:
    _notes_on_stderr()
    app()
