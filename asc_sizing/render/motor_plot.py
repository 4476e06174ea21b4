"""Figures of the motor study: core diameter against slot number (Fig. 12) and peak cogging
torque against magnet arc (Fig. 13). matplotlib is an optional extra, imported here only."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from asc_sizing.constants import DEG_PER_RAD
from asc_sizing.motor.study import MotorStudy

FORMATS = (".png", ".svg")


class PlotError(Exception):
    """The plot cannot be made (matplotlib missing, unknown format, unwritable file)."""


def save_plot(s: MotorStudy, path: Path) -> None:
    """Draw both figures side by side into ``path`` (``.png`` or ``.svg``), atomically."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise PlotError(f"--plot takes a .png or .svg file name, got {str(path)!r}")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise PlotError("--plot needs matplotlib: pip install 'asc-sizing[plot]'") from None
    matplotlib.rcParams["svg.hashsalt"] = "asc-motor"  # stable element ids in SVG output

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2), layout="constrained")
    built = [c for c in s.candidates if c.feasible]
    ax1.plot([c.slots for c in built], [c.core_outer_diameter * 1e3 for c in built], "o-", label="core OD")
    limit = (s.max_diameter - 2.0 * s.housing_wall) * 1e3
    ax1.axhline(limit, color="tab:red", ls="--", label=f"packaging - housing = {limit:.4g} mm")
    sel = s.selection
    if sel is not None:
        ax1.plot([sel.slots], [sel.core_outer_diameter * 1e3], "s", ms=10, mfc="none", color="tab:green")
        ax1.annotate(
            f"{sel.label}",
            (sel.slots, sel.core_outer_diameter * 1e3),
            textcoords="offset points",
            xytext=(0, 10),
            ha="center",
        )
    ax1.set_xticks([c.slots for c in s.candidates])
    ax1.set_xlabel("number of slots N_s (poles = N_s / 1.5)")
    ax1.set_ylabel("stator core outer diameter [mm]")
    ax1.set_title("Core diameter and number of slots (Fig. 12)")
    ax1.grid(True, alpha=0.3)
    ax1.legend(loc="best", fontsize=8)

    a = s.arc_study
    if a is not None:
        pitch = a.pole_pitch * DEG_PER_RAD
        ax2.plot([r * pitch for r in a.ratios], a.peak_cogging, "-", label="peak cogging torque")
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
        ax2.set_ylabel("peak cogging torque [N*m]")
        ax2.set_title(f"Magnet arc and cogging torque, {a.slots}/{a.poles} (Fig. 13)")
        ax2.grid(True, alpha=0.3)
        ax2.legend(loc="best", fontsize=8)
    else:
        ax2.text(0.5, 0.5, s.arc_study_note, ha="center", va="center", wrap=True, transform=ax2.transAxes)
        ax2.set_axis_off()

    directory = path.parent if str(path.parent) else Path(".")
    try:
        fd, tmp = tempfile.mkstemp(dir=directory, prefix=f".{path.name}.", suffix=suffix)
    except OSError as exc:
        plt.close(fig)
        raise PlotError(f"cannot write {path}: {exc.strerror or exc}") from None
    os.close(fd)
    try:
        meta = {"Date": None} if suffix == ".svg" else {"Software": None}
        fig.savefig(tmp, format=suffix[1:], dpi=120, metadata=meta)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise PlotError(f"cannot write {path}: {exc.strerror or exc}") from None
    finally:
        plt.close(fig)
