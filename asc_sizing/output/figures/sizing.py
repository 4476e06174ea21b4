"""Figures of the sizing method: target roll curve (Fig. 4), actuator torques (Figs. 7, 8) and
the jerk relation (Fig. 10). Each function takes the engine's curves and returns a Figure."""

from __future__ import annotations

import numpy as np

from asc_sizing.engine.curves import AxleTorqueCurves, JerkCurve, RollCurves
from asc_sizing.output.figures._backend import Stamp, annotate_clear, legend_below, new_figure

NM = "N·m"
FIG04_SIZE = (7.0, 4.2)  # [in]
FIG10_SIZE = (6.0, 4.0)
A_Y = "lateral acceleration $a_y$ [m/s²]"


def fig07_legend_rows(n_beta: int) -> int:
    """Rows of Fig. 7's legend (two columns): three curves per beta and the hold line."""
    return -(-(3 * n_beta + 1) // 2)


def torque_size(n_axles: int, legend_rows: int = 2) -> tuple[float, float]:
    """Size [in] of Figs. 7 and 8 with one panel per actuator and ``legend_rows`` rows of legend."""
    return (5.2 * n_axles, 4.4 + 0.19 * legend_rows)


def fig04_target_roll(c: RollCurves, stamp: Stamp, parent=None):
    """Fig. 4: target roll angle against lateral acceleration, the passive vehicle's roll, the
    blend zone and the end of the control range."""
    fig, ax = new_figure(stamp, parent=parent, figsize=FIG04_SIZE)
    ax = ax[0, 0]
    ax.plot(c.mu, c.phi_target, "-", color="tab:blue", lw=2, label="target roll angle", gid="target")
    ax.plot(
        c.mu, c.phi_passive, "--", color="tab:gray", label="passive vehicle (Eq. 1, no active moment)", gid="passive"
    )
    if c.control_range_end > c.blend_start:
        ax.axvspan(c.blend_start, c.control_range_end, color="tab:orange", alpha=0.18, label=f"blend ({c.blend})")
    ax.axvline(c.control_range_end, color="tab:red", ls=":", label=f"control range end {c.control_range_end:g} m/s²")
    ax.plot(*c.target_point, "o", color="tab:blue", mfc="white")
    _finish_curve(
        ax,
        (f"{c.target_point[1]:g}° at {c.target_point[0]:g} m/s²", c.target_point, (-10, 12)),
        (A_Y, r"roll angle $\varphi$ [deg]", "Target roll angle (Fig. 4)"),
        c.mu[-1],
    )
    return fig


def _finish_curve(ax, note, labels, x_max) -> None:
    """Figs. 4 and 10: ``note`` (text, point, offset in points) to the left of its point, axis
    labels and title from ``labels``, both axes from 0 (x up to ``x_max``), legend top left."""
    text, point, offset = note
    xlabel, ylabel, title = labels
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.set_xlim(0, x_max)
    ax.set_ylim(bottom=0)
    ax.legend(loc="upper left")
    annotate_clear(ax, text, point, offsets=(offset, (10, -20), (10, 8), (-10, -26), (14, -40)), ha="right")


def _beta_colors(n: int):
    palette = ("tab:blue", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:olive")
    return [palette[i % len(palette)] for i in range(n)]


def fig07_actuator_torques(axles: tuple[AxleTorqueCurves, ...], stamp: Stamp, parent=None):
    """Fig. 7: active torque m_a (Eqs. 12/13), passive + active T_a (Eq. 15) and the total roll
    moment at the actuator m_phi (Eq. 14) against lateral acceleration for the curves' beta (the
    paper draws beta = 0.52; one colour per beta when several are asked for), one panel per
    actuator; the holding-check limit eta_p*eta_n*T_a (Eq. 19) at the vehicle limit marked."""
    rows = fig07_legend_rows(axles[0].beta.size)
    fig, axs = new_figure(
        stamp, parent=parent, ncols=len(axles), figsize=torque_size(len(axles), rows), legend_rows=rows
    )
    for ax, c in zip(axs[0], axles):
        several = c.beta.size > 1
        for k, (b, col) in enumerate(zip(c.beta, _beta_colors(c.beta.size))):
            tag = f", $\\beta$ = {b:.3g}" if several else ""
            ax.plot(
                c.mu, c.m_a[k], "-", color=col, label=f"$m_a$ active torque (Eqs. 12-13){tag}", gid=f"{c.axle}-m_a-{k}"
            )
            ax.plot(
                c.mu, c.T_a[k], "--", color=col, label=f"$T_a$ passive + active (Eq. 15){tag}", gid=f"{c.axle}-T_a-{k}"
            )
            ax.plot(
                c.mu,
                c.m_phi[k],
                ":",
                color=col,
                label=f"$m_\\varphi$ roll moment at the actuator (Eq. 14){tag}",
                gid=f"{c.axle}-m_phi-{k}",
            )
        # Eq. (19) at the vehicle limit, worst beta of those drawn
        j = int(abs(c.mu - c.limit_acceleration).argmin())
        k = int(c.holding_limit[:, j].argmax())
        need = float(c.holding_limit[k, j])
        ax.plot([c.limit_acceleration], [need], "v", color="black", ms=8, zorder=5, clip_on=False, label="_eq19")
        ax.axvline(
            c.hold_acceleration,
            color="0.5",
            lw=0.8,
            ls="-.",
            label=f"active moment held from {c.hold_acceleration:g} m/s²",
        )
        ax.set_xlabel(A_Y)
        ax.set_ylabel(f"torque at the actuator [{NM}]")
        title = f"{c.axle} actuator" + ("" if several else f", $\\beta$ = {c.beta[0]:.3g}")
        ax.set_title(f"Calculated torques, {title} (Fig. 7)")
        ax.set_xlim(0, c.mu[-1])
        ax.set_ylim(bottom=min(0.0, float(np.min(c.m_a))))
        annotate_clear(
            ax,
            f"Eq. (19): $m_a \\geq \\eta_p\\eta_n T_a$ = {need:.0f} {NM}\n($\\beta$ = {c.beta[k]:.3g}, $a_y$ = "
            f"{c.limit_acceleration:g} m/s²)",
            (c.limit_acceleration, need),
            offsets=((-8, -30), (-8, 10), (-8, -52), (-60, -30), (-60, 14), (-8, -80)),
            ha="right",
            fontsize=7.5,
        )
    handles, labels = axs[0, 0].get_legend_handles_labels()
    legend_below(fig, handles, labels, ncol=2)
    return fig


def fig08_active_torque(axles: tuple[AxleTorqueCurves, ...], stamp: Stamp, parent=None):
    """Fig. 8: active torque m_a against lateral acceleration for each beta of the table, one
    panel per actuator, with the requirement point (beta, a_y) and the effective requirement."""
    fig, axs = new_figure(stamp, parent=parent, ncols=len(axles), figsize=torque_size(len(axles), 1), legend_rows=1)
    every = sorted({float(b) for c in axles for b in c.beta})  # one colour per beta in every panel
    color = dict(zip(every, _beta_colors(len(every))))
    for ax, c in zip(axs[0], axles):
        for k, b in enumerate(c.beta):
            ax.plot(c.mu, c.m_a[k], "-", color=color[float(b)], label=f"$\\beta$ = {b:.3g}", gid=f"{c.axle}-m_a-{k}")
        b_req, mu_req, m_req = c.requirement
        ax.plot([mu_req], [m_req], "o", color="black", ms=7, zorder=5, gid=f"{c.axle}-requirement", label="_peak")
        overridden = abs(c.effective - m_req) > 1e-9 * max(1.0, abs(m_req))
        if overridden:
            ax.axhline(c.effective, color="tab:red", ls="--", lw=1, label="_requirement")
        ax.set_xlabel(A_Y)
        ax.set_ylabel(f"active torque $m_a$ [{NM}]")
        ax.set_title(f"Active torque for each $\\beta$, {c.axle} actuator (Fig. 8)")
        ax.set_xlim(0, c.mu[-1])
        top = max(float(np.max(c.m_a)), c.effective)
        ax.set_ylim(0, 1.35 * top)
        annotate_clear(
            ax,
            f"peak {m_req:.0f} {NM}\n($\\beta$ = {b_req:g}, $a_y$ = {mu_req:g} m/s²)",
            (mu_req, m_req),
            fontsize=7.5,
        )
        if overridden:
            annotate_clear(
                ax,
                f"requirement (override) {c.effective:.0f} {NM}",
                (0.97 * c.mu[-1], c.effective),
                offsets=((0, 5), (0, -14), (0, 18), (0, -28)),
                ha="right",
                fontsize=7.5,
                color="tab:red",
            )
    entries = {}
    for ax in axs[0]:
        for h, label in zip(*ax.get_legend_handles_labels()):
            entries.setdefault(label, h)
    order = sorted(entries, key=lambda label: float(label.rpartition("= ")[2]))
    legend_below(fig, [entries[k] for k in order], order, ncol=len(order))
    return fig


def fig10_jerk(c: JerkCurve, stamp: Stamp, parent=None):
    """Fig. 10: lateral jerk against steering rate (the line through the reference point) and the
    design point the torque-rate requirement uses."""
    fig, ax = new_figure(stamp, parent=parent, figsize=FIG10_SIZE)
    ax = ax[0, 0]
    ax.plot(c.steering_rate, c.jerk, "-", color="tab:blue", label="jerk relation (line through the origin)", gid="jerk")
    # an open square around the design point where the two coincide (the paper's 150 deg/s)
    ax.plot(*c.reference, "s", color="tab:gray", mfc="none", ms=14, mew=1.5, label="reference point")
    ax.plot(*c.design, "o", color="tab:red", ms=7, label="design point", gid="design")
    _finish_curve(
        ax,
        (f"{c.design[0]:g} deg/s → {c.design[1]:.3g} g0/s", c.design, (-12, 12)),
        (
            r"steering angular velocity $\dot\delta_H$ [deg/s]",
            "lateral jerk [g0/s]",
            "Jerk of lateral acceleration (Fig. 10)",
        ),
        c.steering_rate[-1],
    )
    return fig
