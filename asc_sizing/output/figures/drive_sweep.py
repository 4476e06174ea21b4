"""The figure of an ``asc drive --vary`` sweep: roll at the target lateral acceleration and the
hysteresis width against the swept value (docs/drive.md draws the feed-forward gain this way).
matplotlib is an optional extra (``plot``), imported on the first figure."""

from __future__ import annotations

import numpy as np

from asc_sizing.output.figures._backend import DPI, Stamp, new_figure, save_figure


def sweep_figure(sweeps, stamp: Stamp, target: tuple[float, float] | None = None, marks=()):
    """Two panels over the swept value: roll at the target lateral acceleration (with the target
    and its tolerance band, ``target = (roll, tolerance)`` [deg]) and the hysteresis width with
    each sweep's passive width as a dashed line.

    Parameters
    ----------
    sweeps : sequence of (str, DriveSweep)
        Label and sweep of each curve (one path for all)
    stamp : Stamp
    target : (float, float), optional
        Target roll and its tolerance [deg]
    marks : sequence of (str, float)
        Labelled vertical lines at values of the swept path [SI]

    Returns
    -------
    matplotlib Figure
    """
    fig, axes = new_figure(stamp, nrows=2, figsize=(7.0, 6.0), sharex=True)
    top, bottom = axes[0, 0], axes[1, 0]
    path, unit = sweeps[0][1].path, sweeps[0][1].unit
    if target is not None:
        roll, tol = target
        top.axhspan(roll - tol, roll + tol, color="0.85", label=f"target {roll:g} ± {tol:g} deg")
    for k, (label, s) in enumerate(sweeps):
        x = np.asarray(s.values)
        col = f"C{k}"
        roll = [np.nan if r["roll_at_target_deg"] is None else r["roll_at_target_deg"] for r in s.rows]
        hyst = [np.nan if r["hysteresis_width_deg"] is None else r["hysteresis_width_deg"] for r in s.rows]
        top.plot(x, roll, color=col, marker="o", ms=3, label=label)
        bottom.plot(x, hyst, color=col, marker="o", ms=3, label=f"{label}, active")
        if s.passive is not None and s.passive.get("hysteresis_width_deg") is not None:
            bottom.axhline(s.passive["hysteresis_width_deg"], color=col, ls="--", lw=1, label=f"{label}, passive")
    for label, x in marks:
        for ax in (top, bottom):
            ax.axvline(x, color="0.3", lw=0.8, ls=":")
        top.annotate(label, (x, 1.0), xycoords=("data", "axes fraction"), rotation=90, va="top", ha="right", fontsize=7)
    top.set_ylabel("roll at target a_y [deg]")
    bottom.set_ylabel("hysteresis width [deg]")
    bottom.set_xlabel(f"{path} [{unit}]")
    top.set_title(f"{sweeps[0][1].manoeuvre}: roll and hysteresis against {path}")
    top.legend(loc="best")
    bottom.legend(loc="best")
    return fig


def save_sweep_plot(s, path, stamp: Stamp, target=None, dpi: float = DPI) -> None:
    """Draw one sweep (:func:`sweep_figure`, the spec's value marked) into ``path`` (.png, .svg, .pdf)
    at ``dpi`` (raster formats)."""
    marks = () if s.spec_value is None else (("spec", s.spec_value),)
    save_figure(sweep_figure([("drive", s)], stamp, target, marks), path, dpi=dpi)
