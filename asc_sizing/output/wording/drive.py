"""Rows and words of the ``asc drive`` summary that the table and Markdown forms share."""

from __future__ import annotations

from asc_sizing.output.numbers import fixed

ROWS = (
    ("roll_at_target_deg", "roll at target a_y", "deg"),
    ("target_roll_deg", "target roll", "deg"),
    ("roll_gradient_deg_per_mps2", "roll gradient (below blend start)", "deg/(m/s^2)"),
    ("hysteresis_width_deg", "hysteresis width", "deg"),
    ("peak_lateral_acceleration", "peak lateral acceleration", "m/s^2"),
    ("peak_roll_deg", "peak roll", "deg"),
    ("mean_power", "mean electrical power", "W"),
    ("energy", "net electrical energy", "J"),
    ("regenerated_energy", "regenerated energy", "J"),
    ("peak_current", "peak current", "A"),
    ("rms_current", "rms current (both axles)", "A"),
    ("holding_share", "holding share (both axles)", "-"),
    ("distance", "distance", "m"),
    ("energy_per_distance", "energy per distance", "Wh/km"),
    ("hydraulic_baseline_power", "hydraulic baseline", "W"),
    ("hydraulic_ratio", "hydraulic / electric power", "-"),
)
AXLE_ROWS = (
    ("mean_power", "mean electrical power", "W"),
    ("energy", "net electrical energy", "J"),
    ("regenerated_energy", "regenerated energy", "J"),
    ("peak_current", "peak current", "A"),
    ("rms_current", "rms current", "A"),
    ("holding_share", "holding share", "-"),
    ("peak_torque", "peak bar torque", "N*m"),
)
ROAD_COLUMNS = (  # the per-road-class table (Fig. 24): key, header with its unit
    ("name", "road"),
    ("distance", "distance [m]"),
    ("duration", "duration [s]"),
    ("mean_power", "mean power [W]"),
    ("energy", "energy [J]"),
    ("peak_lateral_acceleration", "peak a_y [m/s^2]"),
)


def cell(v) -> str:
    """A summary value as a cell: 4 significant digits without an exponent below a million
    (``20000``, ``15850``, ``0.2201``), ``-`` for none."""
    if v is None:
        return "-"
    if isinstance(v, float):
        return fixed(v)
    return str(v)


def title(s: dict) -> str:
    """``asc drive: iso3888-1 (active, 12.5 s)``."""
    return f"asc drive: {s['manoeuvre']} ({s['mode']}, {s['duration']:.4g} s)"


def model_rows(s: dict) -> list[tuple[str, str, str, str]]:
    """(item, value, unit, source) of the run's model values the paper does not give."""
    m = s.get("model")
    if not m:
        return []
    rows = [
        ("roll inertia, sprung mass about its CG", cell(m["roll_inertia_cg"]), "kg*m^2", m["roll_inertia_cg_source"]),
        (f"roll inertia used (about the {m['roll_inertia_axis']})", cell(m["roll_inertia"]), "kg*m^2", ""),
        ("feed-forward gain", cell(m["feedforward_gain"]), "-", m["feedforward_gain_source"]),
    ]
    if m.get("tyre_roll_stiffness"):
        kt = ", ".join(cell(k) for k in m["tyre_roll_stiffness"])
        rows.append(("tyre roll stiffness (front, rear)", kt, "N*m/rad", "vehicle.<axle>.tyre_vertical_stiffness"))
    return rows
