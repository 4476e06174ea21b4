"""Typical ranges of the vehicle fields, for the config reference (``asc schema --format
markdown``, README): what a passenger car or SUV usually has, so that a new spec can be read
against them.

No published survey stands behind these numbers: they are engineering ranges (and are said to
be so in the reference), with the paper's reference vehicle (Table 1) as the one sourced data
point. The ``plausible_*`` warnings of the sheet (:mod:`asc_sizing.sheet.plausibility`) use far
wider bounds: they catch unit slips, not unusual designs.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Typical:
    """A field's typical range, in ``unit`` (the unit the spec usually writes), and its basis."""

    lo: float
    hi: float
    unit: str
    basis: str

    def text(self) -> str:
        unit = "" if self.unit == "-" else f" {self.unit}"
        return f"typical {self.lo:g}–{self.hi:g}{unit} ({self.basis})"


ENGINEERING = "engineering range for passenger cars and SUVs, not a published survey"

TYPICAL: dict[str, Typical] = {
    "vehicle.sprung_mass": Typical(1000, 2500, "kg", f"{ENGINEERING}; paper, Table 1: 1762 kg"),
    "vehicle.roll_arm": Typical(0.35, 0.65, "m", f"{ENGINEERING}; paper, Table 1: 0.452 m"),
    "vehicle.wheelbase": Typical(2.4, 3.2, "m", f"{ENGINEERING}; paper, Table 1: 2.85 m"),
    "vehicle.l_f": Typical(0.9, 1.8, "m", f"{ENGINEERING}, 40-60 % of the wheelbase; paper, Table 1: 1.304 m"),
    "vehicle.l_r": Typical(1.1, 1.9, "m", f"{ENGINEERING}, 40-60 % of the wheelbase; paper, Table 1: 1.546 m"),
    "vehicle.front.track": Typical(1.4, 1.75, "m", f"{ENGINEERING}; paper, Table 1: 1.536 m front"),
    "vehicle.front.roll_centre_height": Typical(
        0.0, 0.35, "m", f"{ENGINEERING}, the front usually the lower; paper, Table 1: 0.084 m front"
    ),
    "vehicle.front.roll_stiffness": Typical(
        20000, 120000, "N*m/rad", f"{ENGINEERING}, per axle; paper, Table 1: 48380 N*m/rad front"
    ),
    "vehicle.front.coil_roll_rate": Typical(
        4000, 30000, "N*m/rad", f"{ENGINEERING}, single wheel; paper, Table 1: 10440 N*m/rad front"
    ),
    "vehicle.front.torsion_roll_rate": Typical(
        5000, 40000, "N*m/rad", f"{ENGINEERING}, single wheel; paper, Table 1: 14760 N*m/rad front"
    ),
    "vehicle.front.transmission_ratio": Typical(
        0.15,
        0.6,
        "-",
        f"{ENGINEERING}; it must satisfy 2 k_t_phi gamma^2 = the actuator's total stiffness "
        "(gamma = sqrt(stiffness.total / (2 torsion_roll_rate))); paper, Table 1: 0.301 front",
    ),
    "vehicle.front.tyre_vertical_stiffness": Typical(
        150e3,
        290e3,
        "N/m",
        "per passenger-car tyre, from published vehicle parameter sets: CommonRoad's DOT-derived sets "
        "158-213 kN/m, Project Chrono's PAC2002 sedan tyre 281 kN/m; the paper gives none",
    ),
    "vehicle.roll_stiffness_ratio": Typical(0.45, 0.65, "-", f"{ENGINEERING}; paper: 0.52"),
}
"""Dotted field path (front standing for both axles) -> its typical range."""
