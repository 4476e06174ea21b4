"""Implausible but possible specs: a ``WARN`` check on the sheet (fails under ``--strict``).

A value far outside what road vehicles and stabilizer actuators use is usually a typing or unit
mistake (``1 kg`` for ``1 t``, ``1e-9 ohm`` for ``1e-3 ohm``), but it can describe a real, if
unusual, design, so it is reported, not refused. Specs that cannot describe a vehicle at all are
refused before the sheet is built (:mod:`asc_sizing.schema.consistency`); docs/spec-checks.md gives
the rule and every case.

Each finding is a check ``plausible_<name>`` (registry family ``plausible``) whose value is the
questioned number and whose limit is the bound it crosses.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from asc_sizing import gear
from asc_sizing.checks.chain import scenario_torques
from asc_sizing.constants import DEG_PER_RAD
from asc_sizing.engine.roll import axle_roll_stiffness
from asc_sizing.schema.models import AXLES
from asc_sizing.sheet.checks import AxleContext, axle_check, make_check
from asc_sizing.sheet.types import Check, Term

ROLL_STIFFNESS_SPLIT = 0.10  # Eq. (2) parts and K_phi further apart than this fraction: warn


@dataclass(frozen=True)
class Range:
    """The usual range of one spec value, in the unit shown (``scale`` converts from SI)."""

    name: str  # check id suffix
    field: str  # dotted spec path; ``{axle}`` is replaced by the actuator's axle
    lo: float | None
    hi: float | None
    unit: str
    scale: float = 1.0
    why: str = ""

    def value(self, cfg, axle: str) -> float | None:
        """The value in the shown unit; None for an optional field the spec leaves out."""
        obj = cfg
        for part in self.field.format(axle=axle).split("."):
            obj = getattr(obj, part)
        return None if obj is None else float(obj) * self.scale


RANGES = (
    Range("sprung_mass", "vehicle.sprung_mass", 300.0, 40_000.0, "kg", why="passenger cars to heavy trucks"),
    Range("roll_arm", "vehicle.roll_arm", 0.1, 1.5, "m"),
    Range("track", "vehicle.{axle}.track", 1.0, 2.6, "m", why="road vehicles"),
    Range("roll_centre_height", "vehicle.{axle}.roll_centre_height", None, 0.8, "m"),
    Range(
        "tyre_vertical_stiffness",
        "vehicle.{axle}.tyre_vertical_stiffness",
        80e3,
        1.5e6,
        "N/m",
        why="passenger-car to truck tyres",
    ),
    Range(
        "transmission_ratio",
        "vehicle.{axle}.transmission_ratio",
        0.05,
        1.5,
        "-",
        why="usually 0.15-0.6; 2 k_t_phi gamma^2 is the actuator's total stiffness",
    ),
    Range("roll_angle", "targets.roll_angle", None, 6.0, "deg", DEG_PER_RAD, "an active system's roll target"),
    Range("gear_ratio", "actuators.{axle}.gear.ratio", 20.0, 500.0, "-", why="strain-wave gears"),
    Range("resistance", "actuators.{axle}.motor.resistance", 1e-3, 10.0, "ohm", why="12-48 V actuator motors"),
    Range("pole_pairs", "actuators.{axle}.motor.pole_pairs", None, 24.0, "-"),
    Range("controller_bandwidth", "simulation.controller_bandwidth", 0.2, 50.0, "Hz"),
)


def _outside(ctx: AxleContext, r: Range, axle: str | None = None, name: str | None = None) -> Check | None:
    """The warning when ``r``'s value (of ``axle``, default the actuator's) leaves its range."""
    axle = ctx.axle if axle is None else axle
    x = r.value(ctx.cfg, axle)
    if x is None:
        return None
    if r.lo is not None and x < r.lo:
        bound, op = r.lo, ">="
    elif r.hi is not None and x > r.hi:
        bound, op = r.hi, "<="
    else:
        return None
    lo = "" if r.lo is None else f"{r.lo:g}"
    hi = "" if r.hi is None else f"{r.hi:g}"
    usual = f"{lo} to {hi}" if lo and hi else (f"at most {hi}" if hi else f"at least {lo}")
    unit = "" if r.unit == "-" else f" {r.unit}"
    note = (
        f"{r.field.format(axle=axle)} = {x:.4g}{unit} lies outside the usual {usual}{unit}"
        + (f" ({r.why})" if r.why else "")
        + "; check the value and its unit"
    )
    return _warn(name or r.name, x, bound, r.unit, op, note)


def _warn(name: str, value: float, limit: float, unit: str, op: str, note: str, terms=()) -> Check:
    """The failed warning ``plausible_<name>``: ``value op limit`` does not hold."""
    return replace(make_check(f"plausible_{name}", False, value, limit, unit, terms=terms, notes=(note,)), op=op)


def _roll_stiffness_split(cfg, axle: str, name: str) -> Check | None:
    """The warning when Eq. (2)'s parts and ``vehicle.<axle>.roll_stiffness`` differ by more than 10 %."""
    v = cfg.vehicle.axle(axle)
    K_parts = axle_roll_stiffness(v.coil_roll_rate, v.torsion_roll_rate)  # Eq. (2)
    dev = K_parts / v.roll_stiffness - 1.0
    if abs(dev) <= ROLL_STIFFNESS_SPLIT:
        return None
    note = (
        f"Eq. (2): 2 k_c_phi + 2 k_t_phi = {K_parts:.6g} N*m/rad differs from vehicle.{axle}.roll_stiffness "
        f"= {v.roll_stiffness:.6g} N*m/rad by {dev * 100:+.1f} % (more than {ROLL_STIFFNESS_SPLIT:.0%})"
    )
    return _warn(name, abs(dev) * 100.0, ROLL_STIFFNESS_SPLIT * 100.0, "%", "<=", note)


ROLL_GYRATION = (0.25, 0.50)  # usual roll radius of gyration of a sprung mass, in mean tracks


def _roll_gyration(ctx: AxleContext) -> Check | None:
    """The warning when a stated ``drive.roll_inertia_cg`` gives a roll radius of gyration
    ``sqrt(I_cg/W_s)`` outside 0.25-0.50 of the mean track (road vehicles: 0.34-0.41), once."""
    cfg = ctx.cfg
    if cfg.drive is None or cfg.drive.roll_inertia_cg is None or ctx.axle != cfg.axles[0]:
        return None
    v = cfg.vehicle
    k = (cfg.drive.roll_inertia_cg / v.sprung_mass) ** 0.5 / (0.5 * (v.front.track + v.rear.track))
    lo, hi = ROLL_GYRATION
    if lo <= k <= hi:
        return None
    note = (
        f"drive.roll_inertia_cg = {cfg.drive.roll_inertia_cg:.4g} kg*m^2 gives a roll radius of gyration of "
        f"{k:.3g} mean tracks, outside the usual {lo:g} to {hi:g} (road vehicles about 0.34-0.41, docs/drive.md); "
        "an inertia about the roll axis must have W_s*h_s^2 subtracted"
    )
    return _warn("roll_radius_of_gyration", k, lo if k < lo else hi, "-", ">=" if k < lo else "<=", note)


@axle_check
def plausibility(ctx: AxleContext) -> list[Check]:
    """Warnings for values far outside the usual ranges and for unusual combinations."""
    out = [c for c in (_outside(ctx, r) for r in RANGES) if c is not None]
    cfg, axle = ctx.cfg, ctx.axle
    t = cfg.targets
    act = cfg.actuator(axle)
    split = _roll_stiffness_split(cfg, axle, "roll_stiffness_split")
    out += [split] if split is not None else []
    # the vehicle values of an axle without actuator (a single-axle system) are judged on the
    # sheet of the one actuator, as plausible_<axle>_<name>
    for other in (a for a in AXLES if a not in cfg.axles):
        for r in RANGES:
            c = _outside(ctx, r, other, f"{other}_{r.name}") if r.field.startswith("vehicle.{axle}.") else None
            out += [c] if c is not None else []
        split = _roll_stiffness_split(cfg, other, f"{other}_roll_stiffness_split")
        out += [split] if split is not None else []

    gyration = _roll_gyration(ctx)
    out += [gyration] if gyration is not None else []

    if t.normal_use_lateral_acceleration > t.control_range_end:
        note = (
            f"targets.normal_use_lateral_acceleration = {t.normal_use_lateral_acceleration:.4g} m/s^2 lies beyond the "
            f"end of the control range {t.control_range_end:.4g} m/s^2, where the active moment no longer follows "
            "the target curve"
        )
        out.append(_warn("normal_use", t.normal_use_lateral_acceleration, t.control_range_end, "m/s^2", "<=", note))

    # what the actuator can give at its current limit (Eq. 16 with Table 5)
    g = act.gear
    m_max = gear.output_torque_from_motor(
        act.motor.torque_constant * act.circuit.current_limit, g.ratio, g.eta_p, g.loss_constant
    )
    hold, amplitude = scenario_torques(cfg, axle, ctx.req("torque"))
    for name, field, torque in (
        ("hold_torque", "simulation.hold_torque", hold),
        ("sine_amplitude", "simulation.sine_amplitude", amplitude),
    ):
        if torque > m_max:
            note = (
                f"{field} = {torque:.4g} N*m is more than the {axle} actuator gives at its current limit, "
                f"n*(eta_p*K_t*I_max - tau_b) = {m_max:.4g} N*m: the scenario cannot reach it"
            )
            terms = (Term("m_max", m_max, "N*m"),)
            out.append(_warn(name, torque, m_max, "N*m", "<=", note, terms))
    return out
