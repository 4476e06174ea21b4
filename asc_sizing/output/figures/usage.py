"""Figures 5, 9 and 10 from fleet drive logs (a :class:`~asc_sizing.usage.stats.UsageResult`),
named and stamped like every other figure (:func:`asc_sizing.output.figures.collect.fleet_figures`)."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from asc_sizing.constants import G0
from asc_sizing.output.figures._backend import Stamp, legend_below, new_figure
from asc_sizing.usage.stats import Distribution, UsageResult

FLEET_SIZE = (6.6, 4.4)  # [in]


def fleet_stamp(r: UsageResult, document: bytes) -> Stamp:
    """The stamp of a fleet figure: the logs' names, the first hex digits of the sha256 of the
    statistics ``document`` (the JSON of ``asc usage``), ``fleet logs`` and the tool version."""
    from asc_sizing import __version__

    names = ", ".join(Path(d).name or d for d in r.dataset) or "fleet logs"
    return Stamp(names, hashlib.sha256(document).hexdigest(), "fleet logs", __version__)


def _frequency(fig, ax, d: Distribution, label: str, mark: float, mark_label: str) -> None:
    edges = np.array(d.edges)
    share = np.array(d.distance_share) * 100.0
    last = int(np.max(np.flatnonzero(share > 0))) + 2 if share.any() else len(share)
    last = min(last, share.size)
    ax.bar(edges[:last], share[:last], width=np.diff(edges[: last + 1]), align="edge", color="tab:blue")
    ax.set_yscale("log")
    ax.set_xlabel(label)
    ax.set_ylabel("share of distance [%]")
    ax.axvline(mark, color="tab:red", ls="--", label=mark_label, gid="quantile")
    ax.set_xlim(0, float(edges[last]))
    legend_below(fig, *ax.get_legend_handles_labels())


def figure_5(r: UsageResult, stamp: Stamp, parent=None):
    """Fig. 5: distance-weighted frequency of |lateral acceleration| and the normal-use quantile."""
    fig, ax = new_figure(stamp, parent=parent, figsize=FLEET_SIZE, legend_rows=1)
    ax = ax[0, 0]
    q = r.params.normal_use_quantile
    _frequency(
        fig,
        ax,
        r.lateral_acceleration,
        "|lateral acceleration| $|a_y|$ [m/s²]",
        r.normal_use_lateral_acceleration,
        f"normal use: p{q:g} = {r.normal_use_lateral_acceleration:.3g} m/s²",
    )
    ax.set_title("Operation frequency of lateral acceleration (Fig. 5)")
    return fig


def figure_9(r: UsageResult, stamp: Stamp, parent=None):
    """Fig. 9: distance-weighted frequency of |steering angular velocity| and the design quantile."""
    fig, ax = new_figure(stamp, parent=parent, figsize=FLEET_SIZE, legend_rows=1)
    ax = ax[0, 0]
    q = r.params.design_quantile
    _frequency(
        fig,
        ax,
        r.steering_rate,
        r"|steering angular velocity| $|\dot\delta_H|$ [deg/s]",
        r.design_steering_rate,
        f"design steering rate: p{q:g} = {r.design_steering_rate:.4g} deg/s",
    )
    ax.set_title("Operation frequency of steering angular velocity (Fig. 9)")
    return fig


def figure_10(r: UsageResult, stamp: Stamp, parent=None):
    """Fig. 10: peak lateral jerk of the steering events against their peak steering rate, with
    the least-squares line and its value at the design steering rate (jerk in g0/s, as the sheet)."""
    fig, ax = new_figure(stamp, parent=parent, figsize=FLEET_SIZE, legend_rows=1)
    ax = ax[0, 0]
    j = r.jerk_relation
    pts = j.points
    if pts.size:
        ax.plot(pts[:, 0], pts[:, 1] / G0, ".", ms=2, alpha=0.4, color="tab:blue", label=f"{j.events} steering events")
    top = max(float(pts[:, 0].max()) if pts.size else 0.0, 1.2 * j.design_steering_rate)
    x = np.linspace(0, top, 50)
    ax.plot(x, (j.intercept + j.slope * x) / G0, color="tab:red", label="least-squares line", gid="line")
    ax.plot(
        [j.design_steering_rate],
        [j.at_design_steering_rate / G0],
        "ks",
        label=f"{j.design_steering_rate:.4g} deg/s → {j.at_design_steering_rate / G0:.3g} g0/s",
        gid="design",
    )
    ax.set_xlim(0, top)
    ax.set_ylim(bottom=0)
    ax.set_xlabel(r"peak |steering angular velocity| $|\dot\delta_H|$ [deg/s]")
    ax.set_ylabel("peak |lateral jerk| [g0/s]")
    ax.set_title("Jerk of lateral acceleration, fleet logs (Fig. 10)")
    legend_below(fig, *ax.get_legend_handles_labels(), ncol=3)
    return fig
