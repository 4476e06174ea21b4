"""Figures of the vehicle in the loop: roll against lateral acceleration (Fig. 22), current and
power over a drive with the holding phases (Fig. 23) and the power per road class against the
hydraulic baseline (Fig. 24). Each takes finished drive results: the recorded series and the summary of a run
(:class:`~asc_sizing.drive.summary.DriveResult`)."""

from __future__ import annotations

import numpy as np

from asc_sizing.constants import DEG_PER_RAD
from asc_sizing.drive.summary import DriveResult
from asc_sizing.engine.curves import RollCurves
from asc_sizing.output.figures._backend import Stamp, legend_below, new_figure

FIG22_SIZE = (7.0, 5.4)  # [in]
FIG23_SIZE = (10.0, 6.0)
FIG24_SIZE = (7.0, 4.6)
MAX_LINE_POINTS = 1500  # a longer series is drawn as its envelope (min and max per bin): 2 points per px
RASTER_POINTS = 20000  # a Lissajous curve of more points is rasterized inside a vector file
AXLE_STYLE = {"front": "-", "rear": "--"}


def envelope(t: np.ndarray, y: np.ndarray, points: int = MAX_LINE_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """``(t, y)`` thinned for drawing: up to ``points`` samples as they are, a longer series as
    the minimum and the maximum of each of ``points / 2`` bins, so that every peak stays."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    if t.size <= points:
        return t, y
    bins = points // 2
    edges = np.linspace(0, t.size, bins + 1).astype(int)
    lo = np.minimum.reduceat(y, edges[:-1])
    hi = np.maximum.reduceat(y, edges[:-1])
    tt = np.repeat(t[edges[:-1]], 2)
    yy = np.column_stack([lo, hi]).ravel()
    return tt, yy


MANOEUVRES = {
    "iso3888-1": "ISO 3888-1 double lane change",
    "iso4138": "ISO 4138 constant radius",
    "iso7401": "ISO 7401 step steer",
    "roads": "road mix",
}


def manoeuvre_name(name: str) -> str:
    """A drive's name in words (``iso7401`` -> ``ISO 7401 step steer``; a log keeps its file name)."""
    return MANOEUVRES.get(name, name)


def _held(t: np.ndarray, held: np.ndarray, points: int = MAX_LINE_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """``(t, held)`` for shading: up to ``points`` samples as they are, a longer series in bins
    that count as held when most of their samples are."""
    t, held = np.asarray(t, float), np.asarray(held, bool)
    if t.size <= points:
        return t, held
    edges = np.linspace(0, t.size, points + 1).astype(int)
    share = np.add.reduceat(held.astype(float), edges[:-1]) / np.diff(edges)
    return t[edges[:-1]], share >= 0.5


def _run_label(r: DriveResult) -> str:
    s = r.summary
    what = "normal stabilizers (actuators held)" if s["mode"] == "passive" else "electric active stabilizers"
    parts = []
    if s.get("hysteresis_width_deg") is not None:
        parts.append(f"hysteresis {s['hysteresis_width_deg']:.2f}°")
    if s.get("roll_at_target_deg") is not None:
        parts.append(f"{s['roll_at_target_deg']:.2f}° at {s['target_lateral_acceleration']:g} m/s²")
    return what + (f": {', '.join(parts)}" if parts else "")


def fig22_roll(runs: tuple[DriveResult, ...], target: RollCurves, stamp: Stamp, parent=None):
    """Fig. 22: roll angle against lateral acceleration (the Lissajous curve of a drive) for each
    run (active and passive), with the target roll curve of Fig. 4 and its target point."""
    fig, ax = new_figure(stamp, parent=parent, figsize=FIG22_SIZE, legend_rows=len(runs) + 1)
    ax = ax[0, 0]
    reach = max(float(np.max(np.abs(r.series.lateral_acceleration))) for r in runs)
    reach = max(reach, 1e-3) * 1.08
    for k, r in enumerate(runs):
        s = r.series
        passive = r.summary["mode"] == "passive"
        ax.plot(
            s.lateral_acceleration,
            s.roll * DEG_PER_RAD,
            "--" if passive else "-",
            color="tab:gray" if passive else "tab:blue",
            lw=1.0 if passive else 1.4,
            label=_run_label(r),
            gid=f"roll-{k}",
            rasterized=s.t.size > RASTER_POINTS,
        )
    mu = target.mu[target.mu <= reach]
    phi = target.phi_target[: mu.size]
    x = np.concatenate([-mu[::-1], mu])
    y = np.concatenate([-phi[::-1], phi])
    ax.plot(x, y, ":", color="tab:red", lw=1.6, label="target roll angle (Fig. 4)", gid="target")
    a_t, phi_t = target.target_point
    if a_t <= reach:
        ax.plot([a_t, -a_t], [phi_t, -phi_t], "o", color="tab:red", mfc="white", ms=6, gid="target-point")
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.axvline(0.0, color="0.6", lw=0.6)
    ax.set_xlim(-reach, reach)
    ax.set_xlabel("lateral acceleration $a_y$ [m/s²]")
    ax.set_ylabel(r"roll angle $\varphi$ [deg]")
    ax.set_title(f"Roll angle against lateral acceleration, {manoeuvre_name(runs[0].series.name)} (Fig. 22)")
    legend_below(fig, *ax.get_legend_handles_labels())
    return fig


def fig23_current_power(run: DriveResult, stamp: Stamp, without_reduction: DriveResult | None = None, parent=None):
    """Fig. 23: motor current (top) and electrical power (bottom) of each actuator over a drive,
    the phases in which the hold logic held the current shaded; the same drive without the
    holding-current reduction drawn thin where given."""
    fig, axs = new_figure(
        stamp, parent=parent, nrows=2, ncols=2, figsize=FIG23_SIZE, sharex=True, legend_rows=1, suptitle=True
    )
    s = run.series
    for col, axle in enumerate(("front", "rear")):
        a = s.axles[axle]
        ax_i, ax_p = axs[0, col], axs[1, col]
        th, held = _held(s.t, a.held)
        for ax in (ax_i, ax_p):
            ax.fill_between(
                th,
                0,
                1,
                where=held,
                step="post",
                color="tab:green",
                alpha=0.15,
                lw=0,
                transform=ax.get_xaxis_transform(),
            )
        if without_reduction is not None:
            b = without_reduction.series.axles[axle]
            tw = without_reduction.series.t
            ax_i.plot(*envelope(tw, b.current), color="tab:orange", lw=0.9, label="without current reduction")
            ax_p.plot(*envelope(tw, b.power), color="tab:orange", lw=0.9, label="without current reduction")
        ax_i.plot(*envelope(s.t, a.current), color="tab:blue", lw=1.2, label="with current reduction", gid=f"{axle}-i")
        ax_p.plot(*envelope(s.t, a.power), color="tab:blue", lw=1.2, label="with current reduction", gid=f"{axle}-p")
        ax_p.axhline(0.0, color="0.5", lw=0.6)
        ax_i.set_title(f"{axle.capitalize()} actuator")
        ax_i.set_ylabel("motor current $i$ [A]")
        ax_p.set_ylabel("electrical power $P$ [W]")
        ax_p.set_xlabel("time $t$ [s]")
        ax_i.set_xlim(float(s.t[0]), float(s.t[-1]))
    from matplotlib.patches import Patch

    handles, labels = axs[0, 0].get_legend_handles_labels()
    handles.append(Patch(color="tab:green", alpha=0.3, lw=0))
    labels.append("current held (target constant, angle in the dead band)")
    legend_below(fig, handles, labels, ncol=3)
    fig.suptitle(f"Holding-current reduction on the vehicle, {manoeuvre_name(s.name)} (Fig. 23)", fontsize=10, y=0.985)
    return fig


def fig24_energy(summary: dict, stamp: Stamp, parent=None):
    """Fig. 24: mean electrical power of both actuators on each road class and over the whole
    mix (log axis), against the power of an equivalent hydraulic system (Sec. 4.2)."""
    fig, ax = new_figure(stamp, parent=parent, figsize=FIG24_SIZE)
    ax = ax[0, 0]
    roads = summary.get("roads") or []
    names = [r["name"] for r in roads] + ["all roads"]
    power = [r["mean_power"] for r in roads] + [summary["mean_power"]]
    x = np.arange(len(names))
    colors = ["tab:blue"] * len(roads) + ["tab:purple"]
    for k, bar in enumerate(ax.bar(x, power, color=colors, width=0.6)):
        bar.set_gid(f"power-{k}")  # one id per bar (an id must be unique on the report's page)
    for xi, p in zip(x, power):
        ax.annotate(f"{p:.3g} W", (xi, p), textcoords="offset points", xytext=(0, 3), ha="center", fontsize=7.5)
    base = summary["hydraulic_baseline_power"]
    ax.axhline(base, color="tab:red", ls="--", lw=1.2, gid="hydraulic")
    ax.annotate(
        f"hydraulic stabilizers, {base:g} W (Sec. 4.2)",
        (x[-1] + 0.45, base),
        textcoords="offset points",
        xytext=(0, -11),
        ha="right",
        color="tab:red",
        fontsize=8,
    )
    ax.set_yscale("log")
    top = max(max(power), base)
    low = min(p for p in power if p > 0) if any(p > 0 for p in power) else 1.0
    ax.set_ylim(10.0 ** np.floor(np.log10(low / 1.5)), top * 3.0)
    from matplotlib.ticker import FuncFormatter

    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.set_xticks(x, names)
    ax.grid(axis="x", visible=False)
    ax.set_ylabel("mean electrical power $P$ [W]")
    dist = summary.get("distance")
    where = f" over {dist / 1000:.3g} km" if dist else ""
    ax.set_title(f"Electric stabilizers' power per road class{where} (Fig. 24)")
    return fig
