"""The checks of one actuator: each a function of the actuator's context returning ``Check`` rows.

The physics comes from the engine (Eqs. 1-19), the gear relations (:mod:`asc_sizing.gear`), the
transient model's batch (:class:`asc_sizing.model.batch.ModelResults`) and the motor study
(:mod:`asc_sizing.motor.sizing`); this module only composes their numbers into checks. Their
sentences are in :mod:`asc_sizing.sheet.wording`, their ids in :data:`asc_sizing.sheet.registry.CHECKS`.

To add a check: write ``def my_check(ctx: AxleContext) -> list[Check]``, decorate it with
``@axle_check`` (checks appear in registration order), register its id in ``CHECKS`` and, when
the generic sentence is not enough, its words with ``@describes``. A check that needs an
expensive computation shared by both actuators (like the transient model's batch) registers it
with ``@sheet_batch("name")`` (a function of the spec) and reads it with ``ctx.batch("name")``:
it runs at most once per sheet.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from asc_sizing import gear
from asc_sizing.engine import holding
from asc_sizing.engine.roll import axle_roll_stiffness
from asc_sizing.engine.torques import actuator_torques
from asc_sizing.sheet.registry import check_def
from asc_sizing.sheet.types import Check, Requirement, Term
from asc_sizing.spec.models import Config


@dataclass(frozen=True)
class AxleContext:
    """What a check of one actuator may read.

    Attributes
    ----------
    cfg : Config
        The validated spec.
    axle : str
        ``"front"`` or ``"rear"``.
    requirements : dict of str to Requirement
        The actuator's requirement rows by id (effective ``value`` after overrides).
    model : ModelResults or None
        The transient model's batch of both axles (:func:`asc_sizing.model.batch.config_model_results`).
    beta_grid : numpy.ndarray
        The beta grid of the peak search [-].
    """

    cfg: Config
    axle: str
    requirements: dict[str, Requirement]
    model: object | None
    beta_grid: np.ndarray
    batches: dict = field(default_factory=dict)

    @classmethod
    def of(cls, cfg: Config, axle: str, requirements: dict[str, Requirement], model=None, batches=None) -> AxleContext:
        """The context of one actuator with the sheet's beta grid (``model`` None: run on demand)."""
        from asc_sizing.sheet.build import search_grids

        return cls(cfg, axle, requirements, model, search_grids(cfg)[1], {} if batches is None else batches)

    def batch(self, name: str):
        """The result of the ``@sheet_batch(name)`` function for this spec, computed once per sheet
        (the dict ``batches`` is shared by the actuators of one sheet)."""
        if name == "model" and self.model is not None:
            return self.model
        if name not in self.batches:
            self.batches[name] = SHEET_BATCHES[name](self.cfg)
        return self.batches[name]

    @property
    def x(self) -> str:
        """The paper's axle subscript: ``f`` or ``r``."""
        return "f" if self.axle == "front" else "r"

    def req(self, rid: str) -> float:
        """Effective value of requirement ``rid`` in its display unit."""
        return self.requirements[rid].value


SHEET_BATCHES: dict[str, Callable[[Config], object]] = {}
"""Computations shared by the checks of both actuators, by name (see :meth:`AxleContext.batch`)."""


def sheet_batch(name: str):
    """Register the decorated ``fn(cfg) -> results`` as the shared computation ``name``."""

    def register(fn):
        SHEET_BATCHES[name] = fn
        return fn

    return register


@sheet_batch("model")
def _model_batch(cfg: Config):
    """The transient model's figures of both axles in one batch run."""
    from asc_sizing.sheet.build import model_batch

    return model_batch(cfg)


AxleCheck = Callable[[AxleContext], list[Check]]
AXLE_CHECKS: list[AxleCheck] = []
"""Check functions of one actuator, in sheet order."""


def axle_check(fn: AxleCheck) -> AxleCheck:
    """Register ``fn`` as a check function of every actuator (appended to :data:`AXLE_CHECKS`)."""
    AXLE_CHECKS.append(fn)
    return fn


def make_check(cid: str, passed, value, limit, unit: str, expression: str = "", terms=(), notes=()) -> Check:
    """A :class:`Check` with the level, operator and equation of its registry entry."""
    d = check_def(cid)
    return Check(
        id=cid,
        passed=passed,
        value=value,
        limit=limit,
        unit=unit,
        level=d.level,
        op=d.op,
        eq=d.eq,
        expression=expression,
        terms=tuple(terms),
        notes=tuple(notes),
    )


def axle_checks(ctx: AxleContext) -> list[Check]:
    """Every registered check of one actuator, in order."""
    out: list[Check] = []
    for fn in AXLE_CHECKS:
        out += fn(ctx)
    return out


# ---------------------------------------------------------------- engine (Eqs. 16-19, 2, 12, 15)
@axle_check
def holding_torque(ctx: AxleContext) -> list[Check]:
    """Eq. (19): the torque requirement holds the worst passive + active torque at the vehicle limit."""
    cfg, g = ctx.cfg, ctx.cfg.actuator(ctx.axle).gear
    eff = ctx.req("torque")
    mu_lim = cfg.targets.limit_lateral_acceleration
    T_lim = np.atleast_1d(actuator_torques(cfg.vehicle, cfg.targets, mu_lim, ctx.beta_grid).axle(ctx.axle).T_a)
    k = int(np.argmax(T_lim))
    need = holding.min_active_torque_for_holding(g.eta_p, g.eta_n, float(T_lim[k]))
    mag = holding.holding_torque_magnification(g.eta_p, g.eta_n)
    terms = (
        Term("m_a", eff, "N*m"),
        Term("T_a", float(T_lim[k]), "N*m", f"T_a{ctx.x}"),
        Term("magnification", mag, "-", "1/(eta_p*eta_n)"),
        Term("a_y", mu_lim, "m/s^2"),
        Term("beta", float(ctx.beta_grid[k]), "-"),
    )
    expr = f"m_a >= eta_p*eta_n*T_a{ctx.x}"
    return [make_check("holding_torque", eff >= need, eff, need, "N*m", expr, terms)]


@axle_check
def torque_at_current_limit(ctx: AxleContext) -> list[Check]:
    """Eq. (16) with the loss constant of Table 5: the torque the motor and gear deliver at ``I_max``."""
    act = ctx.cfg.actuator(ctx.axle)
    g, K_t, I_max = act.gear, act.motor.torque_constant, act.circuit.current_limit
    eff = ctx.req("torque")
    m_drive = gear.output_torque_from_motor(K_t * I_max, g.ratio, g.eta_p, g.loss_constant)
    terms = (
        Term("n", g.ratio),
        Term("eta_p", g.eta_p),
        Term("K_t", K_t, "N*m/A"),
        Term("I_max", I_max, "A"),
        Term("tau_b", g.loss_constant, "N*m"),
    )
    expr = "n*(eta_p*K_t*I_max - tau_b)"
    return [make_check("torque_at_current_limit", m_drive >= eff, m_drive, eff, "N*m", expr, terms)]


@axle_check
def holding_figures(ctx: AxleContext) -> list[Check]:
    """Eqs. (17) and (18): holding torque magnification and holding-current reduction (info)."""
    act = ctx.cfg.actuator(ctx.axle)
    g, K_t, I_max = act.gear, act.motor.torque_constant, act.circuit.current_limit
    mag = holding.holding_torque_magnification(g.eta_p, g.eta_n)
    I_hold = holding.reduced_holding_motor_torque(g.eta_p, g.eta_n, K_t * I_max) / K_t
    pe = (Term("eta_p", g.eta_p), Term("eta_n", g.eta_n))
    return [
        make_check("holding_magnification", None, mag, None, "-", "m_a2/m_a1 = 1/(eta_p*eta_n)", pe),
        make_check(
            "current_reduction_ratio",
            None,
            g.eta_p * g.eta_n,
            None,
            "-",
            "tau_m2/tau_m1 = eta_p*eta_n",
            (*pe, Term("I_hold", I_hold, "A"), Term("I_max", I_max, "A")),
        ),
    ]


@axle_check
def total_stiffness_consistency(ctx: AxleContext) -> list[Check]:
    """The specified total stiffness against ``2 k_t_phi gamma^2`` (Eq. 15 with Eq. 12)."""
    st = ctx.requirements["total_stiffness"]
    x = ctx.x
    return [
        make_check(
            "total_stiffness_consistency",
            abs(st.computed - st.value) <= st.tolerance,
            st.computed,
            st.value,
            st.unit,
            f"2 k_t_phi_{x} gamma_{x}^2",
            (Term("tolerance", st.tolerance, st.unit),),
        )
    ]


@axle_check
def roll_stiffness_split(ctx: AxleContext) -> list[Check]:
    """Eq. (2): coil plus torsion-bar roll rates against the axle's roll stiffness (info)."""
    v = ctx.cfg.vehicle.axle(ctx.axle)
    x = ctx.x
    K_sum = axle_roll_stiffness(v.coil_roll_rate, v.torsion_roll_rate)
    terms = (
        Term("k_c_phi", v.coil_roll_rate, "N*m/rad", f"k_c_phi_{x}"),
        Term("k_t_phi", v.torsion_roll_rate, "N*m/rad", f"k_t_phi_{x}"),
        Term("K_phi", v.roll_stiffness, "N*m/rad", f"K_phi_{x}"),
    )
    expr = f"2 k_c_phi_{x} + 2 k_t_phi_{x}"
    return [make_check("roll_stiffness_split", None, K_sum, v.roll_stiffness, "N*m/rad", expr, terms)]


# ---------------------------------------------------------------- transient model (Eqs. 20-31)
def _finite_or_none(x: float) -> float | None:
    return x if math.isfinite(x) else None


@axle_check
def model_checks(ctx: AxleContext) -> list[Check]:
    """The transient model's torque rate and torque (required), 45 deg response and holding current (info)."""
    res = ctx.batch("model")
    j = res.axles.index(ctx.axle)
    rate, rate_req = float(res.torque_rate[j]), ctx.req("torque_rate")
    T, T_req = float(res.torque[j]), ctx.req("torque")
    f45 = float(res.phase_45deg_frequency[j])
    i0, i1 = (float(x) for x in res.holding_current[j])
    ratio = float(res.holding_current_ratio[j])
    return [
        make_check(
            "torque_rate_model",
            rate >= rate_req,
            rate,
            rate_req,
            "N*m/s",
            "k_out*omega/n",
            (Term("V_test", float(res.test_voltage[j]), "V"),),
        ),
        make_check(
            "torque_model",
            T >= T_req,
            T,
            T_req,
            "N*m",
            "n*q",
            (
                Term("V", float(res.supply_voltage[j]), "V"),
                Term("at_current_limit", float(bool(res.at_current_limit[j]))),
                Term("torque_static", float(res.torque_static[j]), "N*m", "n*(eta_p*K_t*I_max - tau_b)"),
            ),
        ),
        make_check(
            "response_45deg",
            None,
            _finite_or_none(f45),
            None,
            "Hz",
            "phase lag = 45 deg",
            (Term("amplitude", float(res.sine_amplitude[j]), "N*m"), Term("bandwidth", res.bandwidth, "Hz")),
        ),
        make_check(
            "holding_current_ratio",
            None,
            _finite_or_none(ratio),
            None,
            "-",
            "i_with/i_without",
            (
                Term("hold_torque", float(res.hold_torque[j]), "N*m"),
                Term("I_without", i0, "A"),
                Term("I_with", i1, "A"),
                Term("slip_ratio", float(res.slip_current_ratio[j])),
                Term("eq18_ratio", float(res.eq18_ratio[j]), "-", "eta_p*eta_n"),
            ),
        ),
    ]


# ---------------------------------------------------------------- motor (Sec. 2.2.2 a, Table 2)
def _mm(x: float) -> float:
    """Metres to millimetres without the binary noise of ``x * 1e3`` (0.103 m -> 103.0 mm)."""
    return float(f"{x * 1e3:.12g}")


@axle_check
def motor_fit(ctx: AxleContext) -> list[Check]:
    """Does the smallest N_s = 1.5 P motor candidate plus housing fit the packaging diameter?

    Passes when the selected candidate's stator core outer diameter plus twice the housing wall
    is at most the packaging maximum diameter. Values in mm.
    """
    from asc_sizing.motor import sizing

    act = ctx.cfg.actuator(ctx.axle)
    d, g = act.motor_design, act.gear
    tau_m = gear.motor_torque_for_output(ctx.req("torque"), g.ratio, g.eta_p, g.loss_constant)
    D_max = act.packaging.max_diameter
    cands = sizing.size_candidates(d, tau_m, D_max)
    i = sizing.select_candidate(cands)
    limit, wall = _mm(D_max), _mm(d.housing_wall)
    base = (Term("tau_m", tau_m, "N*m"), Term("t_wall", wall, "mm"))
    expr = "D_core + 2 t_wall <= D_max"
    if i is not None:
        c = cands[i]
        terms = (
            *base,
            Term("N_s", c.slots),
            Term("P", c.poles),
            Term("candidates", len(cands)),
            Term("P_spec", 2 * act.motor.pole_pairs),
            Term("D_core", c.core_outer_diameter * 1e3, "mm"),
            Term("D_housing", c.housing_diameter * 1e3, "mm"),
        )
        return [make_check("motor_fit", True, _mm(c.housing_diameter), limit, "mm", expr, terms)]
    built = [c for c in cands if c.feasible]
    if not built:
        notes = tuple(f"{c.label}: {c.reason}" for c in cands)
        return [make_check("motor_fit", False, None, limit, "mm", expr, base, notes)]
    best = min(built, key=lambda c: c.housing_diameter)
    terms = (
        *base,
        Term("D_core", best.core_outer_diameter * 1e3, "mm"),
        Term("D_housing", best.housing_diameter * 1e3, "mm"),
    )
    return [make_check("motor_fit", False, _mm(best.housing_diameter), limit, "mm", expr, terms, (best.label,))]


@axle_check
def drive_checks(ctx: AxleContext) -> list[Check]:
    """The vehicle in the loop (Figs. 20-24), only for specs with a ``drive`` section: roll at the
    target lateral acceleration on the ISO 4138 ramp and mean power on the road mix. Both judge
    the vehicle (both actuators) and are listed once, on the front actuator."""
    if ctx.cfg.drive is None or ctx.axle != "front":
        return []
    from asc_sizing.drive.checks import drive_figures

    f = drive_figures(ctx.cfg)
    roll = f.roll_at_target_deg
    a_t = ctx.cfg.targets.roll_angle_at
    roll_terms = (
        Term("tolerance", f.tolerance_deg, "deg"),
        Term("a_y", a_t, "m/s^2"),
        Term("ramp_rate", f.ramp_rate, "m/s^3"),
    )
    notes = () if roll is not None else ("the ISO 4138 ramp does not reach the target lateral acceleration",)
    passed = roll is not None and abs(roll - f.target_roll_deg) <= f.tolerance_deg
    power_terms = (
        Term("distance", f.distance, "m"),
        Term("hydraulic_baseline_power", f.hydraulic_baseline_power, "W"),
    )
    return [
        make_check(
            "roll_target", passed, roll, f.target_roll_deg, "deg", "phi(a_y target), ISO 4138", roll_terms, notes
        ),
        make_check(
            "mean_power",
            f.mean_power <= f.mean_power_limit,
            f.mean_power,
            f.mean_power_limit,
            "W",
            "mean P_el, road mix",
            power_terms,
        ),
    ]


def override_checks(requirements) -> list[Check]:
    """A warning for every override that asks for less than the engine computed (fails under --strict)."""
    return [
        make_check(f"override_{r.id}", False, r.value, r.computed, r.unit) for r in requirements if r.override_is_weaker
    ]
