"""Figures of the design-space and tolerance studies: the feasible region of ``asc explore``
with each check's boundary, and the tornado and histograms of ``asc tolerance``. matplotlib is
an optional extra (``plot``), imported on the first figure."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from asc_sizing.output.figures._backend import DPI, PlotError, agg_pyplot, close_figure, figure_bytes, write_bytes

__all__ = ["PlotError", "save_explore_plot", "save_tolerance_plot"]

FORMATS = (".png", ".svg")


def _pyplot(path: Path):
    if path.suffix.lower() not in FORMATS:
        raise PlotError(f"--plot takes a .png or .svg file name, got {str(path)!r}")
    return agg_pyplot("--plot needs matplotlib, the plot extra: pip install -e '.[plot]' in a clone")


def _save(fig, path: Path, salt: str, dpi: float | None = None) -> None:
    """Encode ``fig`` (element ids seeded by ``salt``) at ``dpi``, close it and write it atomically."""
    try:
        data = figure_bytes(fig, path.suffix.lower().lstrip("."), salt=salt, dpi=DPI if dpi is None else dpi)
    finally:
        close_figure(fig)
    write_bytes(path, data)


def save_explore_plot(r, path: Path, dpi: float | None = None) -> None:
    """Feasible region (shaded) of a two-path grid with the zero-margin line of every check that
    fails somewhere, labelled, and the spec's point; one path: each check's margin along it."""
    path = Path(path)
    plt = _pyplot(path)
    fig, ax = plt.subplots(figsize=(7.5, 5.5), layout="constrained")
    if r.grid is None:
        raise PlotError("--plot needs the grid sample (--sample grid)")
    varying = [c for c in r.batch.checks if not np.all(c.passed) and np.ptp(np.asarray(c.relative_margin)) > 0]
    if len(r.axes) == 2:
        g0, g1 = r.grid
        X, Y = np.meshgrid(g0, g1, indexing="ij")
        ok = r.feasible.reshape(X.shape)
        ax.contourf(X, Y, ok.astype(float), levels=[0.5, 1.5], colors=["#cfe8cf"])
        for k, c in enumerate(varying):
            m = np.asarray(c.relative_margin, float).reshape(X.shape)
            cs = ax.contour(X, Y, m, levels=[0.0], colors=[f"C{k % 10}"], linewidths=1.5)
            ax.clabel(cs, fmt={0.0: f"{c.axle}.{c.id}"}, fontsize=8)
        a0, a1 = r.axes
        ax.plot([a0.current], [a1.current], marker="*", ms=14, color="k", ls="none", label="spec")
        ax.set_xlabel(f"{a0.path} [{a0.ref.unit}]")
        ax.set_ylabel(f"{a1.path} [{a1.ref.unit}]")
        ax.set_title("Feasible region (shaded): every required check passes")
    else:
        (a0,) = r.axes
        x = r.grid[0]
        for k, c in enumerate(varying):
            ax.plot(x, np.asarray(c.relative_margin, float) * 100, color=f"C{k % 10}", label=f"{c.axle}.{c.id}")
        ax.axhline(0.0, color="k", lw=0.8)
        ax.axvline(a0.current, color="k", ls=":", label="spec")
        ax.set_xlabel(f"{a0.path} [{a0.ref.unit}]")
        ax.set_ylabel("margin to the limit [%]")
        ax.set_title("Margin of each check that fails somewhere in the range")
    ax.legend(loc="best", fontsize=8)
    _save(fig, path, "asc-explore", dpi)


def save_tolerance_plot(r, path: Path, dpi: float | None = None) -> None:
    """Per check that varies with the tolerances: its tornado (left: the margin at the lower and at
    the upper bound of each toleranced value, the others nominal, in the check's unit, against the
    nominal margin and the limit) and the histogram of its computed value (right: P5 and P95
    dotted) against its requirement."""
    path = Path(path)
    plt = _pyplot(path)
    checks = [c for c in r.checks if any(t["margin_low"] != t["margin_high"] for t in c["tornado"])]
    if not checks:
        raise PlotError("no check varies with the tolerances: nothing to draw")
    n = len(checks)
    fig = plt.figure(figsize=(13, 0.6 + 2.5 * n), layout="constrained")
    axes = np.atleast_2d(fig.subplots(n, 2, gridspec_kw={"width_ratios": [1.25, 1]}))
    for (tax, hax), c in zip(axes, checks):
        unit = "" if c["unit"] in ("", "-") else c["unit"].replace("*", "·")
        name = f"{c['axle']}.{c['id']}"
        rows = sorted(
            (t for t in c["tornado"] if t["margin_low"] != t["margin_high"]),
            key=lambda t: abs(t["margin_high"] - t["margin_low"]),
        )[-6:]
        m0 = c["margin_nominal"]
        y = np.arange(len(rows))
        lows = [t["margin_low"] - m0 for t in rows]
        highs = [t["margin_high"] - m0 for t in rows]
        tax.barh(y, lows, left=m0, color="tab:blue", label="at the lower bound")
        tax.barh(y, highs, left=m0, color="tab:orange", label="at the upper bound")
        tax.set_yticks(y, [t["path"].removeprefix("actuators.") for t in rows], fontsize=7)
        tax.axvline(m0, color="k", lw=0.8, label=f"nominal margin {m0:.4g} {unit}")
        tax.axvline(0.0, color="tab:red", ls="--", lw=1.0, label="limit (margin 0)")
        tax.set_xlabel(f"margin [{unit}]" if unit else "margin [-]", fontsize=8)
        tax.set_title(f"{name}: tornado of the margin", fontsize=8)
        tax.tick_params(labelsize=7)
        tax.legend(fontsize=6, loc="best")
        key = (c["axle"], c["id"])
        x, lim = r.values[key], r.limits[key]
        hax.set_title(f"{name}: P(pass) {c['pass_probability'] * 100:.1f} %", fontsize=8)
        if np.ptp(x[np.isfinite(x)]) == 0 and np.ptp(lim) > 0:
            # the capability is fixed and the requirement moves (holding_torque: eta_p*eta_n*T_a)
            hax.hist(lim, bins=40, color="tab:red", alpha=0.5, label="requirement samples")
            hax.axvline(x[0], color="tab:blue", label="capability")
        else:
            hax.hist(x[np.isfinite(x)], bins=40, color="tab:blue", alpha=0.7, label="capability samples")
            for q in ("p5", "p95"):
                hax.axvline(c["percentiles"][q], color="tab:blue", ls=":", lw=0.8)
            hax.axvline(float(np.median(lim)), color="tab:red", ls="--", label="requirement")
        hax.set_xlabel(f"value [{unit}]" if unit else "value [-]", fontsize=8)
        hax.set_ylabel("samples", fontsize=8)
        hax.tick_params(labelsize=7)
        hax.legend(fontsize=6)
    _save(fig, path, "asc-tolerance", dpi)
