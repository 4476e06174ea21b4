"""What ``asc explore`` and ``asc tolerance`` share: loading the spec and drawing ``--plot``."""

from __future__ import annotations

import hashlib
from pathlib import Path

from asc_sizing.cli import common
from asc_sizing.cli.common import usage_error
from asc_sizing.cli.plot import check_plot_path


def check_plot_name(plot: Path | None) -> None:
    """``--plot`` must name a .png or .svg file (exit 2 otherwise)."""
    check_plot_path(plot, (".png", ".svg"))


def load_spec(config: Path | None):
    """``(cfg, display path, sha256 of the bytes)``; bad input exits 2."""
    cfg, path, raw = common.load_spec(config)
    return cfg, path, hashlib.sha256(raw).hexdigest()


def draw(save_name: str, result, plot: Path | None, dpi: float | None = None) -> None:
    """Draw ``result`` with :mod:`asc_sizing.output.figures.design` ``save_name`` into ``plot``
    (nothing without ``--plot``); a plot that cannot be made exits 2."""
    if plot is None:
        return
    from asc_sizing.output.figures import PlotError, design

    try:
        getattr(design, save_name)(result, plot, dpi=dpi)
    except PlotError as exc:
        usage_error(str(exc))
