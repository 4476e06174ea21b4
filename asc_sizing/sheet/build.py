"""Build the requirement sheet (Table 2 style) of each actuator from a validated spec.

Composes the sizing engine (requirement rows, Eqs. 1-15), the checks of
:mod:`asc_sizing.sheet.checks` (engine, transient model, motor study) and the beta table (Fig. 8).
"""

from __future__ import annotations

import hashlib
import math

import numpy as np

from asc_sizing.constants import DEG_PER_RAD, G0, RAD_PER_DEG
from asc_sizing.engine import rate, stiffness
from asc_sizing.engine.torques import actuator_torques, roll_curve
from asc_sizing.requirements import REQUIREMENTS
from asc_sizing.sheet import plausibility  # noqa: F401 - registers its checks after the others
from asc_sizing.sheet.checks import AxleContext, axle_checks, override_checks
from asc_sizing.sheet.types import ActuatorSheet, BetaTable, Condition, Requirement, Sheet
from asc_sizing.spec.models import Config

MU_STEP = 0.01  # lateral-acceleration grid of the peak search [m/s^2]
BETA_STEPS = 21  # beta grid points across beta_range (the torques are linear in beta)
TABLE_MU_STEP = 0.5  # lateral-acceleration step of the beta table (Fig. 8) [m/s^2]


def _sorted_unique(x: np.ndarray) -> np.ndarray:
    """The distinct values of a 1-D float array, ascending (``np.unique``, which in numpy 2 imports
    ``numpy.ma`` on its first call, about 6 ms of start-up)."""
    x = np.sort(x)
    return x[np.concatenate(([True], x[1:] != x[:-1]))]


def search_grids(cfg: Config) -> tuple[np.ndarray, np.ndarray]:
    """Lateral-acceleration [m/s^2] and beta [-] grids of the peak-torque search."""
    t = cfg.targets
    n = int(round(t.control_range_end / MU_STEP))
    mu = _sorted_unique(
        np.concatenate([np.linspace(0.0, t.control_range_end, n + 1), [t.roll_angle_at, t.blend_start]])
    )
    lo, hi = t.beta_range
    beta = _sorted_unique(np.concatenate([np.linspace(lo, hi, BETA_STEPS), [b for b in t.beta_table if lo <= b <= hi]]))
    return mu, beta


def peak_active_torque(cfg: Config, axle: str) -> tuple[float, float, float]:
    """Peak active actuator torque m_a over the control range and beta range.

    Parameters
    ----------
    cfg : Config
        Validated spec.
    axle : str
        ``"front"`` or ``"rear"``.

    Returns
    -------
    m_a_peak : float
        Peak active torque [N*m].
    beta_at_peak : float
        Beta of the peak [-].
    mu_at_peak : float
        Lateral acceleration of the peak [m/s^2].
    """
    mu, beta = search_grids(cfg)
    tq = actuator_torques(cfg.vehicle, cfg.targets, mu[None, :], beta[:, None]).axle(axle)
    m_a = np.broadcast_to(tq.m_a, (beta.size, mu.size))
    i, j = np.unravel_index(int(np.argmax(m_a)), m_a.shape)
    return float(m_a[i, j]), float(beta[i]), float(mu[j])


def _condition(rid: str, value: float) -> Condition:
    d = REQUIREMENTS[rid]
    return Condition(d.condition, value, d.condition_unit)


PAPER_TORQUE_REQUIREMENT = 585.0  # [N*m] Table 2: the front actuator the scenario defaults belong to


def scenario_torques(cfg: Config, axle: str) -> tuple[float, float]:
    """Hold target and sine amplitude [N*m] of one actuator's model scenarios.

    The spec's ``simulation.hold_torque`` / ``sine_amplitude`` when it sets them; otherwise their
    defaults (500 N*m, Sec. 2.1.4 b; +/-130 N*m, Fig. 16: the paper's front actuator) scaled by
    the actuator's torque requirement over that actuator's 585 N*m (Table 2), so that a smaller
    actuator is not asked to hold more than it can give.

    Parameters
    ----------
    cfg : Config
        Validated spec.
    axle : str
        ``"front"`` or ``"rear"``.

    Returns
    -------
    hold_torque : float
        Output torque at the hold target [N*m].
    sine_amplitude : float
        Amplitude of the sine torque command [N*m].
    """
    s = cfg.simulation
    given = s.model_fields_set
    if {"hold_torque", "sine_amplitude"} <= given:
        return s.hold_torque, s.sine_amplitude
    k = torque_requirement(cfg, axle).value / PAPER_TORQUE_REQUIREMENT
    hold = s.hold_torque if "hold_torque" in given else s.hold_torque * k
    sine = s.sine_amplitude if "sine_amplitude" in given else s.sine_amplitude * k
    return hold, sine


def model_batch(cfg: Config):
    """The transient model's batch of the spec's actuators with each actuator's scenario torques."""
    from asc_sizing.model.batch import config_model_results

    loads = [scenario_torques(cfg, axle) for axle in cfg.axles]
    return config_model_results(cfg, [h for h, _ in loads], [a for _, a in loads])


def torque_requirement(cfg: Config, axle: str) -> Requirement:
    """The torque row: peak active torque over the control range and beta range (Eqs. 1-13, Fig. 8).

    The engine alone (no transient model); ``asc motor`` sizes the motor on its ``value`` [N*m].
    """
    t = cfg.targets
    act = cfg.actuator(axle)
    x = "f" if axle == "front" else "r"
    lo, hi = t.beta_range
    m_peak, beta_pk, mu_pk = peak_active_torque(cfg, axle)
    ov = act.overrides.torque
    d = REQUIREMENTS["torque"]
    return Requirement(
        id=d.id,
        label=d.label,
        kind=d.kind,
        computed=m_peak,
        value=ov.value if ov else m_peak,
        unit=d.unit,
        condition=_condition("torque", act.circuit.current_limit),
        source=f"Eqs. (1)-(13) on the target roll curve (Fig. 4): peak of m_a{x} over a_y in "
        f"[0, {t.control_range_end:g}] m/s^2 and beta in [{lo:g}, {hi:g}] (Fig. 8)",
        basis={
            "beta": beta_pk,
            "a_y": mu_pk,
            "roll_angle_deg": float(roll_curve(cfg.vehicle, t, mu_pk)) * DEG_PER_RAD,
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


def axle_requirements(cfg: Config, axle: str) -> list[Requirement]:
    """The requirement rows of one actuator, in the order of :data:`~asc_sizing.requirements.REQUIREMENTS`."""
    v, t = cfg.vehicle, cfg.targets
    act = cfg.actuator(axle)
    axle_v = v.axle(axle)
    p = f"actuators.{axle}"
    x = "f" if axle == "front" else "r"
    torque = torque_requirement(cfg, axle)
    beta_pk = torque.basis["beta"]
    reqs = [torque]

    # torque rate: design jerk x active torque at normal use / normal-use acceleration (Sec. 2.1.4 b)
    mu_n = t.normal_use_lateral_acceleration
    m_n = float(actuator_torques(v, t, mu_n, beta_pk).axle(axle).m_a)
    jerk = rate.lateral_jerk(t.design_steering_rate, t.jerk_relation.steering_rate, t.jerk_relation.jerk)
    rate_req = rate.required_torque_rate(jerk, m_n, mu_n)
    ov = act.overrides.torque_rate
    d = REQUIREMENTS["torque_rate"]
    reqs.append(
        Requirement(
            id=d.id,
            label=d.label,
            kind=d.kind,
            computed=rate_req,
            value=ov.value if ov else rate_req,
            unit=d.unit,
            condition=_condition("torque_rate", act.circuit.test_voltage),
            source="Sec. 2.1.4 b, Fig. 10: jerk(design steering rate) x m_a(normal use) / normal-use a_y "
            f"= {jerk / G0:.4g} g0/s x {m_n:.4g} N*m / {mu_n:.4g} m/s^2",
            basis={
                "beta": beta_pk,
                "a_y": mu_n,
                "jerk": jerk,
                "m_a_normal_use": m_n,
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
    k_derived = stiffness.actuator_total_stiffness(axle_v.torsion_roll_rate, axle_v.transmission_ratio)
    d = REQUIREMENTS["total_stiffness"]
    reqs.append(
        Requirement(
            id=d.id,
            label=d.label,
            kind=d.kind,
            computed=k_derived * RAD_PER_DEG,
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


def beta_table(cfg: Config, axle: str) -> BetaTable:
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


def actuator_sheet(cfg: Config, axle: str, model_results=None, batches: dict | None = None) -> ActuatorSheet:
    """Requirement rows, checks and beta table of one actuator.

    ``model_results`` is the transient model's batch of both axles
    (:func:`asc_sizing.model.batch.config_model_results`); without it the batch is run here.
    ``batches`` holds the shared computations of the sheet's checks (filled on first use).
    """
    reqs = axle_requirements(cfg, axle)
    ctx = AxleContext.of(cfg, axle, {r.id: r for r in reqs}, model_results, batches)
    checks = axle_checks(ctx) + override_checks(reqs)
    return ActuatorSheet(axle=axle, requirements=tuple(reqs), checks=tuple(checks), beta_table=beta_table(cfg, axle))


def build_sheet(cfg: Config, config_path: str, raw: bytes, strict: bool = False, model_results=None) -> Sheet:
    """Requirement sheets of both actuators, with every check the engine, model and motor study judge.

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
    model_results : ModelResults, optional
        The transient model's batch of both axles; computed here when not given.

    Returns
    -------
    Sheet
    """
    if model_results is None:
        model_results = model_batch(cfg)  # one transient-model batch for both axles
    from asc_sizing.design.sheet_hook import annotate

    batches: dict = {}  # further shared computations of the checks, run at most once per sheet
    sheets = tuple(actuator_sheet(cfg, axle, model_results, batches) for axle in cfg.axles)
    findings = meaningless_requirements(sheets)
    if findings:
        from asc_sizing.spec.loader import spec_error

        raise spec_error(findings, raw, config_path)
    sheet = Sheet(
        config_path=config_path,
        config_sha256=hashlib.sha256(raw).hexdigest(),
        actuators=sheets,
        strict=strict,
    )
    return annotate(cfg, sheet)  # operating-temperature corners, hints on failing or marginal checks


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
