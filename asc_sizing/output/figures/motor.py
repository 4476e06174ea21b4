"""Figures of the motor study: stator core diameter against slot number (Fig. 12) and peak
cogging torque against magnet arc (Fig. 13), with the spec's own slot/pole choice marked."""

from __future__ import annotations

from asc_sizing.constants import DEG_PER_RAD
from asc_sizing.motor.study import MotorStudy
from asc_sizing.output.figures._backend import Stamp, legend_below_axes, new_figure

FIG12_13_SIZE = (11.0, 5.0)  # [in]


def fig12_13_motor(s: MotorStudy, stamp: Stamp, parent=None):
    """Figs. 12 and 13 side by side for one actuator's motor study."""
    fig, axs = new_figure(stamp, parent=parent, ncols=2, figsize=FIG12_13_SIZE, legend_rows=2)
    ax1, ax2 = axs[0]
    built = [c for c in s.candidates if c.feasible]
    ax1.plot(
        [c.slots for c in built], [c.core_outer_diameter * 1e3 for c in built], "o-", label="core OD", gid="core-od"
    )
    limit = (s.max_diameter - 2.0 * s.housing_wall) * 1e3
    ax1.axhline(limit, color="tab:red", ls="--", label=f"packaging − housing = {limit:.4g} mm")
    sel = s.selection
    if sel is not None:
        _ring(ax1, sel, "s", 11, "tab:green", f"selected {sel.label}")
    spec = s.candidate(2 * s.spec_pole_pairs)
    if spec is not None and spec.feasible:
        _ring(ax1, spec, "D", 10, "tab:purple", f"spec motor {spec.label}", gid="spec-choice")
    ax1.set_xticks([c.slots for c in s.candidates])
    ax1.set_xlabel("number of slots $N_s$ (poles $2p = N_s / 1.5$)")
    ax1.set_ylabel("stator core outer diameter [mm]")
    ax1.set_title("Core diameter and number of slots (Fig. 12)")
    legend_below_axes(fig, ax1, ncol=2)

    a = s.arc_study
    if a is not None:
        pitch = a.pole_pitch * DEG_PER_RAD
        ax2.plot([r * pitch for r in a.ratios], a.peak_cogging, "-", label="peak cogging torque", gid="cogging")
        ax2.plot(
            [a.optimum_ratio * pitch],
            [a.optimum_cogging],
            "v",
            color="tab:green",
            label=f"least: {a.optimum_ratio * pitch:.2f} deg",
        )
        if a.stated_ratio is not None and a.stated_cogging is not None:
            ax2.axvline(
                a.stated_ratio * pitch, color="tab:gray", ls=":", label=f"stated {a.stated_ratio * pitch:.2f} deg"
            )
        ax2.set_xlabel("magnet arc [deg]")
        ax2.set_ylabel(r"peak cogging torque $\tau_{cog}$ [N·m]")
        ax2.set_title(f"Magnet arc and cogging torque, {a.slots}/{a.poles} (Fig. 13)")
        legend_below_axes(fig, ax2, ncol=2)
    else:
        ax2.text(0.5, 0.5, s.arc_study_note, ha="center", va="center", wrap=True, transform=ax2.transAxes)
        ax2.set_axis_off()
    return fig


def _ring(ax, c, marker: str, size: float, color: str, label: str, **kw) -> None:
    """Fig. 12: an open marker around candidate ``c``'s point (slots, core outer diameter in mm)."""
    ax.plot([c.slots], [c.core_outer_diameter * 1e3], marker, ms=size, mfc="none", color=color, label=label, **kw)
