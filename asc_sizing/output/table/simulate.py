"""The summary of a bench scenario (``asc simulate``) for the terminal."""

from __future__ import annotations

import math


def _cell(x, digits: int = 4) -> str:
    if x is None:
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    x = float(x)
    if not math.isfinite(x):
        return "-"
    return f"{x:.{digits}g}"


def render(summary: dict):
    """A rich renderable for the :func:`~asc_sizing.output.json.simulate.document` of any scenario."""
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    sc = summary["scenario"]
    title = f"asc simulate {sc} - {summary['axle']} actuator ({summary['config']['path']})"
    parts = []
    if sc == "step":
        t = Table(title=title, title_justify="left")
        for col in ("V [V]", "max rate [N*m/s]", "torque [N*m]", "current [A]", "at limit", "stall time [s]"):
            t.add_column(Text(col), justify="right")  # Text: "[s]" is a unit, not rich markup
        for c in summary["cases"]:
            t.add_row(
                _cell(c["voltage"]),
                _cell(c["torque_rate_max"]),
                _cell(c["torque_final"]),
                _cell(c["current_final"]),
                _cell(c["at_current_limit"]),
                _cell(c["settle_time"]) if c["settled"] else "-",  # "-": no stall within the run
            )
        parts.append(t)
        parts.append(
            f"quasi-static torque at the current limit n*(eta_p*K_t*I_max - tau_b): "
            f"{_cell(summary['torque_static_limit'])} N*m; step {_cell(summary['dt'] * 1e3)} ms, "
            f"{_cell(summary['duration'])} s"
        )
    elif sc == "sine":
        t = Table(title=title, title_justify="left")
        for col in ("frequency [Hz]", "gain [-]", "phase lag [deg]"):
            t.add_column(Text(col), justify="right")  # Text: "[s]" is a unit, not rich markup
        for row in summary["sweep"]:
            t.add_row(_cell(row["frequency"]), _cell(row["gain"]), _cell(row["phase_lag"]))
        parts.append(t)
        f45 = summary["phase_45deg_frequency"]
        parts.append(
            f"+/-{_cell(summary['amplitude'])} N*m command, PID poles at {_cell(summary['controller_bandwidth'])} Hz, "
            f"{summary['steps_per_period']} steps per period, {summary['cycles']} periods: "
            + (f"45 deg of lag at {_cell(f45)} Hz" if f45 is not None else "the lag does not cross 45 deg in the sweep")
        )
    else:
        t = Table(title=title, title_justify="left")
        t.add_column("")
        t.add_column("without reduction", justify="right")
        t.add_column("with reduction", justify="right")
        hc = summary["holding_current"]
        t.add_row("holding current [A]", _cell(hc["without_reduction"]), _cell(hc["with_reduction"]))
        for key, label in (
            ("energy", "electrical energy [J]"),
            ("hold_energy", "  of it while holding [J]"),
            ("copper_loss", "copper loss [J]"),
            ("regenerated_energy", "regenerated [J]"),
        ):
            if key in summary:
                t.add_row(label, _cell(summary[key]["without_reduction"]), _cell(summary[key]["with_reduction"]))
        parts.append(t)
        parts.append(
            f"holding {_cell(summary['torque'])} N*m: current ratio {_cell(summary['holding_current_ratio'])}; the bar "
            f"began to slip at {_cell(summary['slip_current_ratio'])} of the holding current; gear band "
            f"backdrive/push {_cell(summary['threshold_ratio'])}; Eq. (18) eta_p*eta_n = {_cell(summary['eq18_ratio'])}"
        )
    return Group(*parts)
