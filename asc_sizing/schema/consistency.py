"""Specs that cannot describe a vehicle: refused with exit 2, naming the field.

The schema checks each value on its own (a unit, a sign, a range). The rules here relate values
to each other. A spec is *refused* when no vehicle or bench can satisfy it: it contradicts
itself, or the method would produce a requirement of the wrong sign or a check without meaning.
A spec that is possible but unusual gets a ``WARN`` check on the sheet instead
(:mod:`asc_sizing.sheet.plausibility`). docs/spec-checks.md states the rule and lists every case.
"""

from __future__ import annotations

from asc_sizing.constants import DEG_PER_RAD, G0, RAD_PER_DEG
from asc_sizing.engine.roll import axle_roll_stiffness, series_roll_stiffness, tyre_roll_stiffness
from asc_sizing.engine.torques import passive_gradient
from asc_sizing.schema.models import AXLES, Config

# two statements of one axle's roll stiffness (K_phi and Eq. 2's 2 k_c + 2 k_t) farther apart
# than this factor cannot both describe the axle
ROLL_STIFFNESS_FACTOR = 2.0
MAX_BATCH_STEPS = 200_000  # steps of the sheet's transient-model batch (default 1200)
MAX_BATCH_DT = 0.05  # [s] coarsest step of that batch, the limit of step_dt and hold_dt
NARROW_TRACK = 0.8  # [m] below this the track is blamed for a vehicle that tips over


def cg_height(cfg: Config) -> float:
    """Height of the centre of gravity above ground [m]: the roll axis (a straight line between
    the two roll centres) at the centre of gravity, plus the roll arm h_s."""
    v = cfg.vehicle
    h_axis = v.front.roll_centre_height + (v.rear.roll_centre_height - v.front.roll_centre_height) * v.l_f / (
        v.l_f + v.l_r
    )
    return h_axis + v.roll_arm


def tip_over_acceleration(track: float, h_cg: float) -> float:
    """Lateral acceleration at which the inner wheels of an axle lift off, rigid-body estimate
    ``a = g0 * d / (2 h_cg)`` [m/s^2] (track ``d`` [m], centre-of-gravity height ``h_cg`` [m])."""
    return G0 * track / (2.0 * h_cg)


def passive_roll_angle(cfg: Config, mu: float) -> float:
    """Roll angle [rad] of the vehicle at lateral acceleration ``mu`` [m/s^2] with the actuators
    holding their angle (Eq. 1 with no active moment; Eq. 1' with compliant tyres)."""
    return mu * passive_gradient(cfg.vehicle)


COLD_EFFICIENCY_FIELDS = ("eta_p_cold", "eta_n_cold")


def missing_cold_efficiencies(cfg: Config) -> list[tuple[str, str]]:
    """``(field path, message)`` for every cold gear efficiency a temperature study needs and the
    spec does not state: with ``operating_temperature`` starting below ``temperature.reference``
    each actuator's gear must give ``eta_p_cold`` and ``eta_n_cold``.

    No default is safe. A lower cold efficiency costs drive torque (``torque_at_current_limit``,
    Eq. 16); a higher one costs holding (Eq. 19 asks for ``m_a >= eta_p*eta_n*T_a``, stricter the
    better the gear), and no published source bounds the cold ``eta_p*eta_n`` from either side
    (strain-wave gear catalogues plot efficiency down to -10 degC only; docs/design-space.md).
    """
    if cfg.operating_temperature is None:
        return []
    T_min, T_ref = cfg.operating_temperature[0], cfg.temperature.reference
    if not T_min < T_ref:
        return []
    out = []
    for axle in cfg.axles:
        gear = cfg.actuator(axle).gear
        for name in COLD_EFFICIENCY_FIELDS:
            if getattr(gear, name) is None:
                out.append((f"actuators.{axle}.gear.{name}", cold_efficiency_message(T_min, T_ref)))
    return out


def cold_efficiency_message(T_min: float, T_ref: float) -> str:
    """Why a temperature study without stated cold gear efficiencies is refused (degC)."""
    return (
        f"operating_temperature starts at {T_min:g} degC, below the reference {T_ref:g} degC, but the gear's "
        "efficiencies there are not given. Grease drag rises in the cold: a strain-wave gear's forward and "
        "reverse efficiencies change, and no published figure gives them below -10 degC (manufacturers' curves "
        "end there). A lower efficiency costs drive torque (torque_at_current_limit), a higher one costs "
        "holding (Eq. 19), so no default is safe. State eta_p_cold and eta_n_cold at "
        f"{T_min:g} degC from the gear supplier or a cold bench test; writing the {T_ref:g} degC values states "
        "that the gear loses no efficiency."
    )


def refusals(cfg: Config) -> list[tuple[str | tuple, str]]:
    """``(field path, message)`` for every rule the spec breaks; empty when it is usable. A
    ``tolerances`` entry is named by the tuple ``("tolerances", key)`` (its key holds dots)."""
    out: list[tuple[str | tuple, str]] = []
    if cfg.tolerances:
        from asc_sizing.schema.paths import PathError, resolve_tolerances

        try:
            resolve_tolerances(cfg)
        except PathError as exc:  # at the entry's own line, not the document's first
            out.append((("tolerances", exc.key), exc.message) if exc.key else ("tolerances", str(exc)))
    v, t, s = cfg.vehicle, cfg.targets, cfg.simulation

    # with compliant tyres the series roll stiffness must still hold the body up (the schema checks
    # the suspension alone); name the tyre field
    tyres = [a for a in AXLES if v.axle(a).tyre_vertical_stiffness is not None]
    K_e = {
        a: series_roll_stiffness(
            v.axle(a).roll_stiffness, tyre_roll_stiffness(v.axle(a).tyre_vertical_stiffness, v.axle(a).track)
        )
        if a in tyres
        else v.axle(a).roll_stiffness
        for a in AXLES
    }
    overturn = v.sprung_mass * G0 * v.roll_arm
    unstable = bool(tyres) and K_e["front"] + K_e["rear"] <= overturn
    if unstable:
        out.append(
            (
                f"vehicle.{tyres[0]}.tyre_vertical_stiffness",
                f"with the tyres in series the roll stiffness is {K_e['front'] + K_e['rear']:.6g} N*m/rad, not above "
                f"W_s*g0*h_s = {overturn:.6g} N*m/rad: the body has no stable roll angle on these tyres",
            )
        )

    # in the vehicle in the loop a compliant axle's roll has its dampers for dynamics
    if tyres and cfg.drive is not None and not cfg.drive.roll_damping > 0:
        out.append(
            (
                "drive.roll_damping",
                f"{cfg.drive.roll_damping:g} N*m*s/rad: a compliant tyre needs roll damping on its axle "
                f"(vehicle.{tyres[0]}.tyre_vertical_stiffness is given); the axle roll would have no dynamics",
            )
        )

    # the target roll angle must lie below the passive one, or the actuators have nothing to do and
    # every torque requirement comes out zero or negative
    phi_p = passive_roll_angle(cfg, t.roll_angle_at) if not unstable else float("inf")
    if t.roll_angle >= phi_p:
        out.append(
            (
                "targets.roll_angle",
                f"the target roll angle {t.roll_angle * DEG_PER_RAD:.4g} deg at {t.roll_angle_at:.4g} m/s^2 is not "
                f"below the passive roll angle {phi_p * DEG_PER_RAD:.4g} deg there (sprung mass, roll arm and roll "
                "stiffness): "
                "the actuators would have no roll moment to supply and every torque requirement would be <= 0",
            )
        )

    # the vehicle must stay on its wheels up to its own limit lateral acceleration
    h_cg = cg_height(cfg)
    for axle in AXLES:
        spec = v.axle(axle)
        a_tip = tip_over_acceleration(spec.track, h_cg)
        if a_tip < t.limit_lateral_acceleration:
            # point at the value out of the ordinary: a narrow track, else the largest part of h_cg
            heights = {
                "vehicle.front.roll_centre_height": v.front.roll_centre_height,
                "vehicle.rear.roll_centre_height": v.rear.roll_centre_height,
                "vehicle.roll_arm": v.roll_arm,
            }
            culprit = f"vehicle.{axle}.track" if spec.track < NARROW_TRACK else max(heights, key=heights.get)
            if any(field == culprit for field, _ in out):
                continue
            out.append(
                (
                    culprit,
                    f"with a track of {spec.track:.4g} m and a centre of gravity {h_cg:.4g} m high (roll-centre "
                    f"heights + roll arm) the inner {axle} wheels lift off at about {a_tip:.3g} m/s^2 "
                    f"(g0*d/(2 h_cg)), below the limit lateral acceleration "
                    f"{t.limit_lateral_acceleration:.4g} m/s^2",
                )
            )
        K_parts = axle_roll_stiffness(spec.coil_roll_rate, spec.torsion_roll_rate)  # Eq. (2)
        ratio = K_parts / spec.roll_stiffness
        if not 1.0 / ROLL_STIFFNESS_FACTOR <= ratio <= ROLL_STIFFNESS_FACTOR:
            out.append(
                (
                    f"vehicle.{axle}.roll_stiffness",
                    f"{spec.roll_stiffness:.6g} N*m/rad contradicts Eq. (2): 2 coil_roll_rate + 2 torsion_roll_rate "
                    f"= {K_parts:.6g} N*m/rad, a factor {max(ratio, 1 / ratio):.3g} apart "
                    f"(at most {ROLL_STIFFNESS_FACTOR:g} is accepted, with a warning beyond 10 %)",
                )
            )

    if t.normal_use_lateral_acceleration > t.limit_lateral_acceleration:
        out.append(
            (
                "targets.normal_use_lateral_acceleration",
                f"{t.normal_use_lateral_acceleration:.4g} m/s^2 lies above the vehicle's limit lateral acceleration "
                f"{t.limit_lateral_acceleration:.4g} m/s^2: normal use cannot exceed the limit",
            )
        )

    for axle in cfg.axles:
        act = cfg.actuator(axle)
        p = f"actuators.{axle}"
        if act.circuit.test_voltage > act.circuit.supply_voltage:
            out.append(
                (
                    f"{p}.circuit.test_voltage",
                    f"{act.circuit.test_voltage:.4g} V is above the supply voltage {act.circuit.supply_voltage:.4g} V: "
                    "the torque-rate test cannot be run on this supply",
                )
            )
        st = act.stiffness
        if st.tolerance >= st.total:
            out.append(
                (
                    f"{p}.stiffness.tolerance",
                    f"{st.tolerance * RAD_PER_DEG:.4g} N*m/deg is not smaller than the total stiffness "
                    f"{st.total * RAD_PER_DEG:.4g} N*m/deg: the band would admit a zero or negative stiffness",
                )
            )

    out += missing_cold_efficiencies(cfg)

    # the sheet's model checks run one batch of sine_cycles x sine_steps_per_period steps
    # (docs/simulate.md): bounded work, and a step no coarser than the scenarios' own limit
    n = s.sine_cycles * s.sine_steps_per_period
    if n > MAX_BATCH_STEPS:
        out.append(
            (
                "simulation.sine_steps_per_period",
                f"sine_cycles x sine_steps_per_period = {n:,} steps for the model checks of the sheet, "
                f"more than {MAX_BATCH_STEPS:,}",
            )
        )
    else:
        for field, span in (
            ("simulation.hold_time", s.hold_move_time + s.hold_time),
            ("simulation.step_duration", s.step_duration),
        ):
            if span is not None and span / n > MAX_BATCH_DT:
                out.append(
                    (
                        field,
                        f"the sheet's model batch of {n:,} steps would integrate {span:.4g} s in steps of "
                        f"{span / n:.3g} s, coarser than {MAX_BATCH_DT:g} s: shorten it or raise "
                        "sine_steps_per_period",
                    )
                )

    # a controller sampled at the integration step cannot act above the step's Nyquist frequency
    steps = (
        ("simulation.hold_dt", s.hold_dt),
        ("simulation.sine_steps_per_period", 1.0 / (s.sine_frequency_max * s.sine_steps_per_period)),
    )
    for field, dt in steps:
        nyquist = 0.5 / dt
        if s.controller_bandwidth >= nyquist:
            out.append(
                (
                    "simulation.controller_bandwidth",
                    f"{s.controller_bandwidth:.4g} Hz is not below the Nyquist frequency {nyquist:.4g} Hz of the "
                    f"integration step {dt:.3g} s ({field}): the controller could not act at it",
                )
            )
            break
    return out
