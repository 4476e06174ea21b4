"""Build the requirement sheet (Table 2 style) of each actuator from a validated spec."""

from __future__ import annotations

import hashlib
import math

import numpy as np

from asc_sizing.engine import holding, rate, stiffness
from asc_sizing.engine.roll import G0, axle_roll_stiffness
from asc_sizing.engine.torques import actuator_torques, roll_curve
from asc_sizing.sheet import ActuatorSheet, BetaTable, Check, Requirement, Sheet, ge_word
from asc_sizing.spec.models import AXLES, Config

DEG = math.pi / 180.0
MU_STEP = 0.01  # lateral-acceleration grid of the peak search [m/s^2]
BETA_STEPS = 21  # beta grid points across beta_range (the torques are linear in beta)
TABLE_MU_STEP = 0.5  # lateral-acceleration step of the beta table (Fig. 8) [m/s^2]


def _sorted_unique(x: np.ndarray) -> np.ndarray:
    """The distinct values of a 1-D float array, ascending (``np.unique``, which in numpy 2 imports
    ``numpy.ma`` on its first call, about 6 ms of start-up)."""
    x = np.sort(x)
    return x[np.concatenate(([True], x[1:] != x[:-1]))]


def _grids(cfg: Config) -> tuple[np.ndarray, np.ndarray]:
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

    Returns ``(m_a_peak [N*m], beta_at_peak [-], mu_at_peak [m/s^2])``.
    """
    mu, beta = _grids(cfg)
    tq = actuator_torques(cfg.vehicle, cfg.targets, mu[None, :], beta[:, None]).axle(axle)
    m_a = np.broadcast_to(tq.m_a, (beta.size, mu.size))
    i, j = np.unravel_index(int(np.argmax(m_a)), m_a.shape)
    return float(m_a[i, j]), float(beta[i]), float(mu[j])


def _axle_sheet(cfg: Config, axle: str, model_results) -> ActuatorSheet:
    v, t = cfg.vehicle, cfg.targets
    act = cfg.actuator(axle)
    axle_v = v.axle(axle)
    p = f"actuators.{axle}"
    x = "f" if axle == "front" else "r"
    lo, hi = t.beta_range

    # -- torque: peak active torque over the control range and the beta range (Eqs. 1-13, Fig. 8)
    m_peak, beta_pk, mu_pk = peak_active_torque(cfg, axle)
    reqs: list[Requirement] = []
    ov = act.overrides
    reqs.append(
        Requirement(
            id="torque",
            label="Torque",
            kind="min",
            computed=m_peak,
            value=ov.torque.value if ov.torque else m_peak,
            unit="N*m",
            condition=f"at {act.circuit.current_limit:g} A",
            source=f"Eqs. (1)-(13) on the target roll curve (Fig. 4): peak of m_a{x} over a_y in "
            f"[0, {t.control_range_end:g}] m/s^2 and beta in [{lo:g}, {hi:g}] (Fig. 8)",
            basis={
                "beta": beta_pk,
                "a_y": mu_pk,
                "roll_angle_deg": float(_roll_deg(cfg, mu_pk)),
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
            override_reason=ov.torque.reason if ov.torque else None,
        )
    )

    # -- torque rate: design jerk x active torque at normal use / normal-use acceleration (Sec. 2.1.4 b)
    mu_n = t.normal_use_lateral_acceleration
    m_n = float(actuator_torques(v, t, mu_n, beta_pk).axle(axle).m_a)
    jerk = rate.lateral_jerk(t.design_steering_rate, t.jerk_relation.steering_rate, t.jerk_relation.jerk)
    rate_req = rate.required_torque_rate(jerk, m_n, mu_n)
    reqs.append(
        Requirement(
            id="torque_rate",
            label="Torque rate",
            kind="min",
            computed=rate_req,
            value=ov.torque_rate.value if ov.torque_rate else rate_req,
            unit="N*m/s",
            condition=f"at {act.circuit.test_voltage:g} V",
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
            override_reason=ov.torque_rate.reason if ov.torque_rate else None,
        )
    )

    # -- total stiffness: specified value, derived value beside it
    k_derived = stiffness.actuator_total_stiffness(axle_v.torsion_roll_rate, axle_v.transmission_ratio)
    reqs.append(
        Requirement(
            id="total_stiffness",
            label="Total stiffness",
            kind="nominal",
            computed=k_derived * DEG,
            value=act.stiffness.total * DEG,
            unit="N*m/deg",
            condition="both bar ends fixed",
            source=f"spec {p}.stiffness; computed = 2 k_t_phi_{x} gamma_{x}^2 (Eq. 15 with Eq. 12)",
            basis={
                "inputs": [
                    f"{p}.stiffness.total",
                    f"{p}.stiffness.tolerance",
                    f"vehicle.{axle}.torsion_roll_rate",
                    f"vehicle.{axle}.transmission_ratio",
                ]
            },
            tolerance=act.stiffness.tolerance * DEG,
        )
    )
    for rid, label, val, field in (
        ("diameter", "Diameter", act.packaging.max_diameter, "max_diameter"),
        ("length", "Length (main body)", act.packaging.max_length, "max_length"),
    ):
        reqs.append(
            Requirement(
                id=rid,
                label=label,
                kind="max",
                computed=None,
                value=val * 1e3,
                unit="mm",
                condition="main body",
                source=f"spec {p}.packaging.{field}",
                basis={"inputs": [f"{p}.packaging.{field}"]},
            )
        )
    by_id = {r.id: r for r in reqs}

    # -- checks
    checks: list[Check] = []
    g = act.gear
    eff = by_id["torque"].value
    # holding torque at the vehicle limit (Eqs. 17, 19)
    mu_lim = t.limit_lateral_acceleration
    beta_grid = _grids(cfg)[1]
    T_lim = np.atleast_1d(actuator_torques(v, t, mu_lim, beta_grid).axle(axle).T_a)
    k = int(np.argmax(T_lim))
    need = holding.min_active_torque_for_holding(g.eta_p, g.eta_n, float(T_lim[k]))
    mag = holding.holding_torque_magnification(g.eta_p, g.eta_n)
    checks.append(
        Check(
            id="holding_torque",
            passed=eff >= need,
            value=eff,
            limit=need,
            unit="N*m",
            detail=f"Eq. (19): m_a >= eta_p*eta_n*T_a{x}(a_y = {mu_lim:g} m/s^2): {eff:.4g} {ge_word(eff >= need)} "
            f"{T_lim[k]:.4g} / {mag:.3g} = {need:.4g} N*m (worst beta = {beta_grid[k]:.3g})",
        )
    )
    # torque the motor and gear deliver at the current limit (Eq. 16 with the loss constant of Table 5)
    tau_m = act.motor.torque_constant * act.circuit.current_limit
    m_drive = holding.active_torque_from_motor(g.eta_p, g.ratio, tau_m) - g.ratio * g.loss_constant
    checks.append(
        Check(
            id="torque_at_current_limit",
            passed=m_drive >= eff,
            value=m_drive,
            limit=eff,
            unit="N*m",
            detail=f"Eq. (16) with Table 5: n*(eta_p*K_t*I_max - tau_b) = {g.ratio:g}*({g.eta_p:g}*"
            f"{act.motor.torque_constant:g}*{act.circuit.current_limit:g} - {g.loss_constant:g}) = "
            f"{m_drive:.4g} N*m {ge_word(m_drive >= eff)} torque requirement {eff:.4g} N*m",
        )
    )
    checks.append(
        Check(
            id="holding_magnification",
            passed=None,
            value=mag,
            limit=None,
            unit="-",
            detail=f"Eq. (17): m_a2/m_a1 = 1/(eta_p*eta_n) = 1/({g.eta_p:g}*{g.eta_n:g}) = {mag:.3g}",
            level="info",
        )
    )
    checks.append(
        Check(
            id="current_reduction_ratio",
            passed=None,
            value=g.eta_p * g.eta_n,
            limit=None,
            unit="-",
            detail=f"Eq. (18): tau_m2/tau_m1 = eta_p*eta_n = {g.eta_p * g.eta_n:.4g} (holding current "
            f"{holding.reduced_holding_motor_torque(g.eta_p, g.eta_n, tau_m) / act.motor.torque_constant:.3g} A "
            f"instead of {act.circuit.current_limit:g} A)",
            level="info",
        )
    )
    st = by_id["total_stiffness"]
    checks.append(
        Check(
            id="total_stiffness_consistency",
            passed=abs(st.computed - st.value) <= st.tolerance,
            value=st.computed,
            limit=st.value,
            unit="N*m/deg",
            detail=f"2 k_t_phi_{x} gamma_{x}^2 = {st.computed:.4g} N*m/deg within {st.value:.4g} +/- "
            f"{st.tolerance:.3g} N*m/deg of the specified total stiffness",
            op="within",
        )
    )
    K_sum = axle_roll_stiffness(axle_v.coil_roll_rate, axle_v.torsion_roll_rate)
    checks.append(
        Check(
            id="roll_stiffness_split",
            passed=None,
            value=K_sum,
            limit=axle_v.roll_stiffness,
            unit="N*m/rad",
            detail=f"Eq. (2): 2 k_c_phi_{x} + 2 k_t_phi_{x} = {K_sum:.6g} N*m/rad against K_phi_{x} = "
            f"{axle_v.roll_stiffness:.6g} N*m/rad ({(K_sum / axle_v.roll_stiffness - 1) * 100:+.1f} %)",
            level="info",
        )
    )
    from asc_sizing.model.checks import model_checks
    from asc_sizing.motor.checks import motor_checks

    checks += model_checks(cfg, axle, by_id, model_results)
    checks += motor_checks(cfg, axle, by_id)
    for r in reqs:
        if r.override_is_weaker:
            checks.append(
                Check(
                    id=f"override_{r.id}",
                    passed=False,
                    value=r.value,
                    limit=r.computed,
                    unit=r.unit,
                    detail=f"the override asks for {r.value:.4g} {r.unit}, less than the computed "
                    f"{r.computed:.4g} {r.unit}: an accepted deviation with a reason (fails under --strict)",
                    level="warning",
                )
            )

    # -- beta table (Fig. 8)
    betas = tuple(t.beta_table) if t.beta_table else (lo, hi)
    n = int(round(t.limit_lateral_acceleration / TABLE_MU_STEP))
    mu_tab = np.linspace(0.0, n * TABLE_MU_STEP, n + 1)
    tq = actuator_torques(v, t, mu_tab[None, :], np.asarray(betas)[:, None]).axle(axle)
    table = BetaTable(
        beta=betas,
        a_y=tuple(float(m) for m in mu_tab),
        m_a=tuple(tuple(float(c) for c in row) for row in np.broadcast_to(tq.m_a, (len(betas), mu_tab.size))),
        T_a=tuple(tuple(float(c) for c in row) for row in np.broadcast_to(tq.T_a, (len(betas), mu_tab.size))),
    )
    return ActuatorSheet(axle=axle, requirements=tuple(reqs), checks=tuple(checks), beta_table=table)


def _roll_deg(cfg: Config, mu: float) -> float:
    return float(roll_curve(cfg.vehicle, cfg.targets, mu)) / DEG


def build_sheet(cfg: Config, config_path: str, raw: bytes, strict: bool = False) -> Sheet:
    """Requirement sheets of both actuators, with every check the engine can judge."""
    from asc_sizing.design.sheet_hook import annotate
    from asc_sizing.model.checks import config_model_results

    model_results = config_model_results(cfg)  # one transient-model batch for both axles
    sheet = Sheet(
        config_path=config_path,
        config_sha256=hashlib.sha256(raw).hexdigest(),
        actuators=tuple(_axle_sheet(cfg, axle, model_results) for axle in AXLES),
        strict=strict,
    )
    return annotate(cfg, sheet)  # temperature corners and hints
