"""Figures of the transient model on the bench: voltage steps (Fig. 15), frequency response
(Fig. 16) and the holding-current reduction (Fig. 21). Each takes a model result object."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from asc_sizing.constants import DEG_PER_RAD
from asc_sizing.model.scenarios import HoldResult, StepResult, SweepResult
from asc_sizing.output.figures._backend import Stamp, legend_below_axes, new_figure

NM = "N·m"
FIG15_SIZE = (10.0, 4.6)  # [in]
FIG16_SIZE = (6.8, 5.6)
FIG21_SIZE = (7.0, 5.6)


@dataclass(frozen=True)
class RateRequirement:
    """The sheet's torque-rate requirement [N·m/s] and its test voltage [V] (Fig. 15's line)."""

    value: float
    voltage: float


@dataclass(frozen=True)
class ResponsePoint:
    """A measured sine point for Fig. 16: frequency [Hz], gain [-] (or None), phase lag [deg]."""

    frequency: float
    gain: float | None
    lag: float
    source: str


def _rows(x) -> np.ndarray:
    return np.atleast_2d(np.asarray(x, dtype=float))


def fig15_step(res: StepResult, requirement: RateRequirement | None, stamp: Stamp, parent=None):
    """Fig. 15: output torque against time for each step voltage (left) and the largest torque
    rate against voltage with the requirement at the test voltage (right)."""
    fig, axs = new_figure(stamp, parent=parent, ncols=2, figsize=FIG15_SIZE, legend_rows=2)
    ax1, ax2 = axs[0]
    V = np.ravel(res.voltage)
    t = _rows(res.series.t)
    T = _rows(res.series.output_torque)
    for j, v in enumerate(V):
        ax1.plot(t[j % t.shape[0]], T[j], "-", label=f"{v:g} V", gid=f"torque-{j}")
    ax1.set_xlabel("time $t$ [s]")
    ax1.set_ylabel(f"output torque $T$ [{NM}]")
    ax1.set_title("Output torque after a voltage step (Fig. 15)")
    legend_below_axes(fig, ax1, ncol=min(V.size, 6), title="step voltage")
    rate = np.ravel(res.torque_rate_max)
    order = np.argsort(V)
    ax2.plot(V[order], rate[order], "o-", color="tab:blue", label="model: largest torque rate", gid="rate")
    if requirement is not None:
        ax2.axhline(requirement.value, color="tab:red", ls="--", label=f"requirement {requirement.value:.4g} {NM}/s")
        ax2.axvline(requirement.voltage, color="0.5", ls=":", label=f"test voltage {requirement.voltage:g} V")
    ax2.set_xlabel("step voltage $V$ [V]")
    ax2.set_ylabel(f"largest torque rate $dT/dt$ [{NM}/s]")
    ax2.set_title("Torque rate at each voltage (Fig. 15)")
    legend_below_axes(fig, ax2, ncol=2)
    return fig


def fig16_response(sweep: SweepResult, bench: tuple[ResponsePoint, ...], stamp: Stamp, parent=None):
    """Fig. 16: gain and phase lag against frequency (log axis), the 45 degree line and its
    frequency, and the bench points where bench data is given."""
    fig, axs = new_figure(stamp, parent=parent, nrows=2, figsize=FIG16_SIZE, sharex=True)
    ax1, ax2 = axs[:, 0]
    f = np.ravel(sweep.frequency)
    # the model as a line (its swept points unmarked), so that the bench's markers stay visible on it
    ax1.semilogx(f, np.ravel(sweep.gain), "-", color="tab:blue", label="model", gid="gain")
    ax2.semilogx(f, np.ravel(sweep.phase_lag), "-", color="tab:blue", label="model", gid="lag")
    ax2.axhline(45.0, color="tab:red", ls="--", lw=1, label="45° lag")
    f45 = float(np.ravel(sweep.phase_45deg_frequency)[0])
    if math.isfinite(f45):
        ax2.axvline(f45, color="tab:red", ls=":", lw=1)
        ax2.annotate(f"{f45:.3g} Hz", (f45, 45.0), textcoords="offset points", xytext=(6, -14), color="tab:red")
    pts = [p for p in bench if p.lag is not None]
    if pts:
        fb = [p.frequency for p in pts]
        ax2.plot(fb, [p.lag for p in pts], "s", color="tab:orange", mfc="none", ms=8, label="bench", gid="bench-lag")
        g = [(p.frequency, p.gain) for p in pts if p.gain is not None]
        if g:
            ax1.plot(*zip(*g), "s", color="tab:orange", mfc="none", ms=8, label="bench", gid="bench-gain")
    from matplotlib.ticker import FuncFormatter

    plain = FuncFormatter(lambda v, _: f"{v:g}")
    ax2.xaxis.set_major_formatter(plain)
    ax2.xaxis.set_minor_formatter(FuncFormatter(lambda v, _: f"{v:g}" if f"{v:g}"[0] in "25" else ""))
    ax1.set_ylabel("gain output/command [-]")
    ax1.set_title(f"Torque frequency response, ±{sweep.amplitude:g} {NM} command (Fig. 16)")
    ax1.legend(loc="lower left")
    ax2.set_xlabel("frequency $f$ [Hz]")
    ax2.set_ylabel("phase lag [deg]")
    ax2.legend(loc="upper left")
    return fig


def fig21_hold(res: HoldResult, target_angle: float, dead_band: float, stamp: Stamp, parent=None):
    """Fig. 21: motor current (top) and output angle (bottom) against time without and with the
    holding-current reduction; the target angle and its dead band drawn.

    ``target_angle`` and ``dead_band`` in rad (drawn in degrees).
    """
    fig, axs = new_figure(stamp, parent=parent, nrows=2, figsize=FIG21_SIZE, sharex=True)
    ax1, ax2 = axs[:, 0]
    t = _rows(res.series.t)
    I = _rows(res.series.motor_current)
    q = _rows(res.series.output_angle) * DEG_PER_RAD
    for k, (label, style) in enumerate((("without reduction", "--"), ("with reduction", "-"))):
        ax1.plot(t[k % t.shape[0]], I[k], style, label=label, gid=f"current-{k}")
        ax2.plot(t[k % t.shape[0]], q[k], style, label=label, gid=f"angle-{k}")
    a, b = target_angle * DEG_PER_RAD, dead_band * DEG_PER_RAD
    ax2.axhline(a, color="tab:red", lw=0.8, label=f"target {a:.3g}°")
    ax2.axhspan(a - b, a + b, color="tab:red", alpha=0.15, label=f"dead band ±{b:g}°")
    t_move, t_hold = res.times[0], res.times[1]
    for ax in (ax1, ax2):
        ax.axvspan(t_move, t_move + t_hold, color="0.85", alpha=0.4, lw=0)
    ax1.set_ylabel("motor current $i$ [A]")
    ax1.set_title(f"Holding {res.torque:.4g} {NM}: current reduction (Fig. 21)")
    ax1.legend(loc="upper right")
    ax2.set_xlabel("time $t$ [s]")
    ax2.set_ylabel(r"output angle $\theta$ [deg]")
    ax2.legend(loc="lower center", fontsize=7)
    return fig
