"""``asc motor --plot``: Figs. 12 and 13 of the motor study into one file (PNG, SVG or PDF)."""

from __future__ import annotations

from pathlib import Path

from asc_sizing.figures._backend import PlotError, Stamp, format_of, save_figure
from asc_sizing.motor.study import MotorStudy

__all__ = ["PlotError", "save_plot"]


def save_plot(s: MotorStudy, path: Path, stamp: Stamp) -> None:
    """Draw both figures side by side into ``path``, atomically."""
    format_of(path)
    from asc_sizing.figures.motor import fig12_13_motor

    save_figure(fig12_13_motor(s, stamp), Path(path))
