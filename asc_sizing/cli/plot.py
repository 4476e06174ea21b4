"""``--plot FILE`` of the commands: the format from the extension, errors as exit code 2."""

from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

import typer

from asc_sizing.cli.common import usage_error

PLOT_SUFFIXES = (".png", ".svg", ".pdf")
DEFAULT_DPI = 150.0  # the same as asc_sizing.output.figures._backend.DPI (kept here so --help imports no figure code)
DPI_OPTION = typer.Option(
    DEFAULT_DPI,
    "--dpi",
    min=20.0,
    max=1200.0,
    metavar="DPI",
    help="Resolution of PNG figures and of the rasterized parts of SVG and PDF [dots per inch]; 300 for print.",
)


def check_plot_path(plot: Path | None, suffixes: tuple[str, ...] = PLOT_SUFFIXES) -> None:
    """Refuse a figure format outside ``suffixes`` before any work is done."""
    if plot is not None and plot.suffix.lower() not in suffixes:
        names = f"{', '.join(suffixes[:-1])} or {suffixes[-1]}"
        usage_error(f"--plot takes a {names} file name, got {str(plot)!r}")


@contextmanager
def plot_errors():
    """Turn a :class:`~asc_sizing.output.figures.PlotError` (matplotlib missing, unwritable
    file) into ``error: ...`` and exit code 2."""
    from asc_sizing.output.figures import PlotError

    try:
        yield
    except PlotError as exc:
        usage_error(str(exc))


def save_items(items, plot: Path, dpi: float = DEFAULT_DPI) -> None:
    """Write figure items into the one file ``plot`` (PDF: a page each; PNG, SVG: stacked) at
    ``dpi`` [dots per inch]."""
    from asc_sizing.output.figures import save_items as _save

    with plot_errors():
        _save(items, plot, dpi=dpi)
