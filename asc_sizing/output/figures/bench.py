"""Bench overlays: each recorded trace beside the transient model run with the spec's and with
the identified parameters, the extracted figure (e.g. the maximum-rate window) marked."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.output.figures._backend import Stamp, legend_below_axes, new_figure

NM = "N·m"
BENCH_SIZE = (7.0, 4.5)  # [in]


@dataclass(frozen=True)
class TraceOverlay:
    """One recorded trace for its overlay figure.

    ``t`` [s], ``measured`` torque [N·m]; ``model_spec`` / ``model_fit`` the model's torque at
    the record's samples (``None`` when there is no model run); ``figure`` what the trace gave
    (id, value, unit); ``window`` (start, end) [s] of the extracted figure; ``line`` the tangent of
    the maximum-rate window as (slope [N·m/s], centre time [s], torque there [N·m], half length
    [s]), or ``None``.
    """

    file: str
    test: str
    actuator: str
    t: np.ndarray
    measured: np.ndarray
    model_spec: np.ndarray | None
    model_fit: np.ndarray | None
    figure: tuple[str, float | None, str]
    window: tuple[float, float] | None
    line: tuple[float, float, float, float] | None
    x: np.ndarray | None = None  # angle [deg] of a stiffness trace (plotted against it)
    command: np.ndarray | None = None  # recorded torque command [N·m] (sine tests)
    labels: tuple[str, str] = ("model, spec parameters", "model, identified parameters")


def fig_bench_trace(o: TraceOverlay, stamp: Stamp, parent=None):
    """One recorded trace overlaid with the model (spec and identified parameters)."""
    fig, ax = new_figure(stamp, parent=parent, figsize=BENCH_SIZE, legend_rows=2)
    ax = ax[0, 0]
    x = o.t if o.x is None else o.x
    ax.plot(x, o.measured, "-", color="0.2", lw=0.7, alpha=0.8, zorder=3, label="bench record", gid="measured")
    if o.command is not None:
        ax.plot(x, o.command, "-", color="tab:purple", lw=0.8, label="recorded command", gid="command")
    if o.model_spec is not None:
        ax.plot(x, o.model_spec, "--", color="tab:blue", label=o.labels[0], gid="model-spec", lw=1.6)
    if o.model_fit is not None:
        ax.plot(
            x,
            o.model_fit,
            "-",
            color="tab:green",
            label=o.labels[1],
            gid="model-fit",
            lw=2.2,
            alpha=0.8,
        )
    if o.window is not None:
        ax.axvspan(*o.window, color="tab:orange", alpha=0.25, label="extraction window")
    if o.line is not None:
        slope, tc, Tc, half = o.line
        ts = np.array([tc - half, tc + half])
        ax.plot(ts, Tc + slope * (ts - tc), "-", color="tab:red", lw=1.5, label=f"max. rate {slope:.4g} {NM}/s")
    rid, value, unit = o.figure
    val = "not usable" if value is None else f"{value:.4g} {unit}".rstrip()
    ax.set_title(f"{o.file}: {o.test}, {o.actuator} actuator — {rid} {val}", fontsize=9)
    ax.set_xlabel("time [s]" if o.x is None else "output angle [deg]")
    ax.set_ylabel(f"output torque [{NM}]")
    legend_below_axes(fig, ax, ncol=3)  # below the axes: never over the record
    return fig
