"""Figures of every result (the paper's Figs. 4-21, the bench overlays, the design-space and
tolerance plots, the fleet statistics of Figs. 5, 9, 10), drawn with matplotlib.

Each figure function takes result objects and a :class:`Stamp` and returns a matplotlib Figure
(or draws into a given subfigure); :mod:`~asc_sizing.output.figures.collect` names them with
their captions and encodes groups of them; the commands decide where the bytes go. Importing
this package costs nothing; matplotlib loads on the first figure.

Public API: ``Stamp``, ``PlotError``; ``FigureItem``, ``EncodedFigure``, ``sizing_figures``,
``model_figures``, ``motor_figure``, ``bench_figures``, ``drive_figures``, ``fleet_figures``,
``response_points``, ``encode_figures``, ``paper_order``; ``RateRequirement``; ``fleet_stamp``;
``save_items``, ``save_figure``, ``figure_bytes``, ``write_bytes``, ``format_of``, ``FORMATS``,
``DPI``; ``save_explore_plot``, ``save_tolerance_plot``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from asc_sizing._lazy import lazy_exports

if TYPE_CHECKING:
    from asc_sizing.output.figures._backend import DPI as DPI
    from asc_sizing.output.figures._backend import FORMATS as FORMATS
    from asc_sizing.output.figures._backend import PlotError as PlotError
    from asc_sizing.output.figures._backend import Stamp as Stamp
    from asc_sizing.output.figures._backend import figure_bytes as figure_bytes
    from asc_sizing.output.figures._backend import format_of as format_of
    from asc_sizing.output.figures._backend import save_figure as save_figure
    from asc_sizing.output.figures._backend import save_items as save_items
    from asc_sizing.output.figures._backend import write_bytes as write_bytes
    from asc_sizing.output.figures.collect import EncodedFigure as EncodedFigure
    from asc_sizing.output.figures.collect import FigureItem as FigureItem
    from asc_sizing.output.figures.collect import bench_figures as bench_figures
    from asc_sizing.output.figures.collect import drive_figures as drive_figures
    from asc_sizing.output.figures.collect import encode_figures as encode_figures
    from asc_sizing.output.figures.collect import fleet_figures as fleet_figures
    from asc_sizing.output.figures.collect import model_figures as model_figures
    from asc_sizing.output.figures.collect import motor_figure as motor_figure
    from asc_sizing.output.figures.collect import paper_order as paper_order
    from asc_sizing.output.figures.collect import response_points as response_points
    from asc_sizing.output.figures.collect import sizing_figures as sizing_figures
    from asc_sizing.output.figures.design import save_explore_plot as save_explore_plot
    from asc_sizing.output.figures.design import save_tolerance_plot as save_tolerance_plot
    from asc_sizing.output.figures.model import RateRequirement as RateRequirement
    from asc_sizing.output.figures.usage import fleet_stamp as fleet_stamp

__all__ = [
    "DPI",
    "FORMATS",
    "EncodedFigure",
    "FigureItem",
    "PlotError",
    "RateRequirement",
    "Stamp",
    "bench_figures",
    "drive_figures",
    "encode_figures",
    "figure_bytes",
    "fleet_figures",
    "fleet_stamp",
    "format_of",
    "model_figures",
    "motor_figure",
    "paper_order",
    "response_points",
    "save_explore_plot",
    "save_figure",
    "save_items",
    "save_tolerance_plot",
    "sizing_figures",
    "write_bytes",
]
__getattr__, __dir__ = lazy_exports(__name__, __file__, globals())
