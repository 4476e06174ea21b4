"""The columns and sentences of an ``asc drive --vary`` sweep that its formats share."""

from __future__ import annotations

from asc_sizing.drive.sweep import ROW_KEYS
from asc_sizing.output.wording.drive import cell

LABELS = {
    "roll_at_target_deg": "roll at target [deg]",
    "hysteresis_width_deg": "hysteresis [deg]",
    "roll_gradient_deg_per_mps2": "gradient [deg/(m/s^2)]",
    "peak_roll_deg": "peak roll [deg]",
    "mean_power": "mean power [W]",
    "feedforward_gain": "k_ff [-]",
    "moment_lag_ms": "moment lag [ms]",
}
COLUMNS = ("feedforward_gain", *(k for k, _ in ROW_KEYS), "moment_lag_ms")


def header(s) -> list[str]:
    """The column heads: the swept path with its unit, then :data:`COLUMNS`."""
    cols = [c for c in COLUMNS if not (c == "feedforward_gain" and s.path == "drive.feedforward_gain")]
    return [f"{s.path} [{s.unit}]", *(LABELS[c] for c in cols)]


def rows(s) -> list[list[str]]:
    """One row of cells per value, then the passive reference."""
    cols = [c for c in COLUMNS if not (c == "feedforward_gain" and s.path == "drive.feedforward_gain")]
    out = [[cell(x), *(cell(r[c]) for c in cols)] for x, r in zip(s.values, s.rows)]
    if s.passive is not None:
        out.append(
            ["passive", *("-" if c in ("feedforward_gain", "moment_lag_ms") else cell(s.passive[c]) for c in cols)]
        )
    return out


def title(s) -> str:
    return f"asc drive: {s.manoeuvre} ({s.mode}) over {s.path}"


def findings(s) -> list[str]:
    """The spec's value and, for an active sweep, where its hysteresis stays below the passive one."""
    out = []
    if s.spec_value is not None:
        out.append(f"the spec's {s.path}: {cell(s.spec_value)} {s.unit}")
    if s.passive is not None and s.passive.get("hysteresis_width_deg") is not None:
        ranges = s.hysteresis_below_passive()
        p = cell(s.passive["hysteresis_width_deg"])
        if ranges:
            text = ", ".join(f"{cell(a)} to {cell(b)}" for a, b in ranges)
            out.append(
                f"active hysteresis below the passive {p} deg for {s.path} from {text} {s.unit} "
                "(ends interpolated linearly between grid points)"
            )
        else:
            out.append(f"the active hysteresis is nowhere on the grid below the passive {p} deg")
    return out
