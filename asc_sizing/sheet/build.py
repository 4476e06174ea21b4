"""Build the requirement sheet (Table 2 style) of each actuator from a validated spec.

The sheet is the batch of one: the requirement rows come from the requirement chain
(:mod:`asc_sizing.checks.chain`), the checks from the vectorised checks of
:mod:`asc_sizing.checks` evaluated for the spec alone (rows in :mod:`asc_sizing.sheet.checks`),
and the beta table (Fig. 8) from the engine. With an operating-temperature range the required
checks are also judged at its corners (:mod:`asc_sizing.sheet.temperature`).
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import replace

import numpy as np

from asc_sizing.checks.chain import AxleRequirements, requirement_values
from asc_sizing.constants import DEG_PER_RAD, G0, RAD_PER_DEG
from asc_sizing.engine.torques import actuator_torques, compliant_tyres, roll_curve
from asc_sizing.requirements import REQUIREMENTS
from asc_sizing.sheet import plausibility  # noqa: F401 - registers its checks after the others
from asc_sizing.sheet.checks import AxleContext, axle_checks, override_checks, sheet_checks
from asc_sizing.sheet.overlays import annotate_rows, input_records  # (registers the fragments' checks)
from asc_sizing.sheet.types import ActuatorSheet, BetaTable, Condition, Requirement, Sheet

TABLE_MU_STEP = 0.5  # lateral-acceleration step of the beta table (Fig. 8) [m/s^2]


def _condition(rid: str, value: float) -> Condition:
    d = REQUIREMENTS[rid]
    return Condition(d.condition, value, d.condition_unit)


def _chain(cfg) -> str:
    """The equations behind the torque rows: the paper's, or their extension with compliant tyres."""
    if compliant_tyres(cfg.vehicle):
        return "Eqs. (1')-(13') with tyre compliance (docs/paper-reproduction.md)"
    return "Eqs. (1)-(13)"


def torque_requirement(cfg, axle: str, values: AxleRequirements | None = None) -> Requirement:
    """The torque row: peak active torque over the control range and beta range (Eqs. 1-13, Fig. 8).

    The engine alone (no transient model); ``asc motor`` sizes the motor on its ``value`` [N*m].
    ``values`` is the actuator's requirement chain when already computed.
    """
    q = values if values is not None else requirement_values(cfg, axle)
    t = cfg.targets
    act = cfg.actuator(axle)
    x = "f" if axle == "front" else "r"
    lo, hi = t.beta_range
    ov = act.overrides.torque
    d = REQUIREMENTS["torque"]
    return Requirement(
        id=d.id,
        label=d.label,
        kind=d.kind,
        computed=q.torque_computed,
        value=q.torque,
        unit=d.unit,
        condition=_condition("torque", act.circuit.current_limit),
        source=f"{_chain(cfg)} on the target roll curve (Fig. 4): peak of m_a{x} over a_y in "
        f"[0, {t.control_range_end:g}] m/s^2 and beta in [{lo:g}, {hi:g}] (Fig. 8)",
        basis={
            "beta": q.beta,
            "a_y": q.a_y,
            "roll_angle_deg": float(roll_curve(cfg.vehicle, t, q.a_y)) * DEG_PER_RAD,
            "inputs": [
                "vehicle",
                "targets.roll_angle",
                "targets.roll_angle_at",
                "targets.blend_start",
                "targets.control_range_end",
                "targets.blend",
                "targets.beta_range",
            ],
        },
        override_reason=ov.reason if ov else None,
    )


def axle_requirements(cfg, axle: str, values: AxleRequirements | None = None) -> list[Requirement]:
    """The requirement rows of one actuator, in the order of :data:`~asc_sizing.requirements.REQUIREMENTS`,
    from its requirement chain ``values`` (computed when not given)."""
    q = values if values is not None else requirement_values(cfg, axle)
    act = cfg.actuator(axle)
    p = f"actuators.{axle}"
    x = "f" if axle == "front" else "r"
    reqs = [torque_requirement(cfg, axle, q)]

    # torque rate: design jerk x active torque at normal use / normal-use acceleration (Sec. 2.1.4 b)
    ov = act.overrides.torque_rate
    d = REQUIREMENTS["torque_rate"]
    reqs.append(
        Requirement(
            id=d.id,
            label=d.label,
            kind=d.kind,
            computed=q.torque_rate_computed,
            value=q.torque_rate,
            unit=d.unit,
            condition=_condition("torque_rate", act.circuit.test_voltage),
            source="Sec. 2.1.4 b, Fig. 10: jerk(design steering rate) x m_a(normal use) / normal-use a_y "
            f"= {q.jerk / G0:.4g} g0/s x {q.m_a_normal_use:.4g} N*m / {q.a_y_normal_use:.4g} m/s^2",
            basis={
                "beta": q.beta,
                "a_y": q.a_y_normal_use,
                "jerk": q.jerk,
                "m_a_normal_use": q.m_a_normal_use,
                "inputs": [
                    "targets.design_steering_rate",
                    "targets.jerk_relation",
                    "targets.normal_use_lateral_acceleration",
                ],
            },
            override_reason=ov.reason if ov else None,
        )
    )

    # total stiffness: specified value, derived value beside it (N*m/rad -> N*m/deg)
    d = REQUIREMENTS["total_stiffness"]
    reqs.append(
        Requirement(
            id=d.id,
            label=d.label,
            kind=d.kind,
            computed=q.k_derived * RAD_PER_DEG,
            value=act.stiffness.total * RAD_PER_DEG,
            unit=d.unit,
            condition=None,
            setup="both bar ends fixed",
            source=f"spec {p}.stiffness; computed = 2 k_t_phi_{x} gamma_{x}^2 (Eq. 15 with Eq. 12)",
            basis={
                "inputs": [
                    f"{p}.stiffness.total",
                    f"{p}.stiffness.tolerance",
                    f"vehicle.{axle}.torsion_roll_rate",
                    f"vehicle.{axle}.transmission_ratio",
                ]
            },
            tolerance=act.stiffness.tolerance * RAD_PER_DEG,
        )
    )
    for rid, val, field in (
        ("diameter", act.packaging.max_diameter, "max_diameter"),
        ("length", act.packaging.max_length, "max_length"),
    ):
        d = REQUIREMENTS[rid]
        reqs.append(
            Requirement(
                id=rid,
                label=d.label,
                kind=d.kind,
                computed=None,
                value=val * 1e3,
                unit=d.unit,
                condition=None,
                setup="main body",
                source=f"spec {p}.packaging.{field}",
                basis={"inputs": [f"{p}.packaging.{field}"]},
            )
        )
    return reqs


def beta_table(cfg, axle: str) -> BetaTable:
    """Active and total actuator torque against lateral acceleration for the spec's betas (Fig. 8)."""
    t = cfg.targets
    betas = tuple(t.beta_table) if t.beta_table else tuple(t.beta_range)
    n = int(round(t.limit_lateral_acceleration / TABLE_MU_STEP))
    mu_tab = np.linspace(0.0, n * TABLE_MU_STEP, n + 1)
    tq = actuator_torques(cfg.vehicle, t, mu_tab[None, :], np.asarray(betas)[:, None]).axle(axle)
    return BetaTable(
        beta=betas,
        a_y=tuple(float(m) for m in mu_tab),
        m_a=tuple(tuple(float(c) for c in row) for row in np.broadcast_to(tq.m_a, (len(betas), mu_tab.size))),
        T_a=tuple(tuple(float(c) for c in row) for row in np.broadcast_to(tq.T_a, (len(betas), mu_tab.size))),
    )


def actuator_sheet(cfg, axle: str, values: AxleRequirements, batches: dict) -> ActuatorSheet:
    """Requirement rows, checks and beta table of one actuator; ``batches`` holds the shared
    computations of the sheet (the checks' batch of one among them)."""
    reqs = axle_requirements(cfg, axle, values)
    reqs = annotate_rows(AxleContext.of(cfg, axle, {}, batches), reqs)
    ctx = AxleContext.of(cfg, axle, {r.id: r for r in reqs}, batches)
    checks = axle_checks(ctx) + override_checks(reqs)
    return ActuatorSheet(axle=axle, requirements=tuple(reqs), checks=tuple(checks), beta_table=beta_table(cfg, axle))


def build_sheet(cfg, config_path: str, raw: bytes, strict: bool = False) -> Sheet:
    """Requirement sheets of the spec's actuators, with every check the engine, model and motor
    study judge (and, with an operating-temperature range, the required checks at its corners).

    Parameters
    ----------
    cfg : Config
        Validated spec.
    config_path : str
        Path shown in the sheet.
    raw : bytes
        The spec file's bytes (hashed into ``config_sha256``).
    strict : bool
        Warnings fail the verdict.

    Returns
    -------
    Sheet
    """
    values = {axle: requirement_values(cfg, axle) for axle in cfg.axles}
    # the checks of both actuators as one batch of one (one transient-model run), shared by the rows
    batches: dict = {"requirements": values, "checks": sheet_checks(cfg, values)}
    sheets = tuple(actuator_sheet(cfg, axle, values[axle], batches) for axle in cfg.axles)
    findings = meaningless_requirements(sheets)
    if findings:
        from asc_sizing.schema.loader import spec_error

        raise spec_error(findings, raw, config_path)
    if cfg.operating_temperature is not None:
        from asc_sizing.checks.temperature import evaluate_corners
        from asc_sizing.sheet.temperature import temperature_checks

        corners = evaluate_corners(cfg)
        sheets = tuple(replace(a, checks=a.checks + tuple(temperature_checks(cfg, a.axle, corners))) for a in sheets)
    return Sheet(
        config_path=config_path,
        config_sha256=hashlib.sha256(raw).hexdigest(),
        actuators=sheets,
        strict=strict,
        inputs=input_records(cfg),
    )


def meaningless_requirements(sheets) -> list[tuple[str, str]]:
    """``(field path, message)`` for every requirement that comes out zero, negative or not
    finite: such a sheet would pass any bench, so the spec is refused (exit 2). The field is the
    first input the requirement row names."""
    out = []
    for a in sheets:
        for r in a.requirements:
            for what, x in (("computed", r.computed), ("effective", r.value)):
                if x is not None and not (math.isfinite(x) and x > 0.0):
                    inputs = r.basis.get("inputs") or [f"actuators.{a.axle}"]
                    field = next((f for f in inputs if "." in f), f"actuators.{a.axle}")
                    out.append(
                        (
                            field,
                            f"the {what} {r.label.lower()} requirement of the {a.axle} actuator comes out "
                            f"{x:.4g} {r.unit}; a requirement must be positive, or any bench would pass it",
                        )
                    )
                    break
    return out
