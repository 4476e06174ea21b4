"""Every check of the actuators of a spec for N spec variants, in one batch.

A variant is the base spec with some numeric fields changed (``variations``: dotted path ->
array of N SI values, :mod:`asc_sizing.schema.paths`). The requirement sheet is the batch of one
with every check (``info=True``); the design space, the tolerance analysis and the temperature
corners ask for the checks that decide the verdict (:data:`REQUIRED`). Each check is one
function of :mod:`asc_sizing.checks.relations`, called here on arrays:

* actuator fields that enter the checks and the transient model (gear, motor, circuit,
  stiffness, packaging) are carried as arrays, and the transient model runs one batch for every
  variant of both axles (the voltage steps; with ``info=True`` also the sine sweep and the hold
  of the sheet's scenarios);
* every other field (vehicle, targets, overrides, motor design) changes the requirements: each
  distinct combination of those values is applied to the spec, validated, and the requirement
  chain (:func:`asc_sizing.checks.chain.requirement_values`) runs once for it;
* ``motor_fit`` sizes the motor candidates at each distinct motor torque
  (:mod:`asc_sizing.checks.motor`).

An axle whose fields do not vary is evaluated once and broadcast.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from asc_sizing.checks import relations
from asc_sizing.checks.chain import requirement_values, scenario_torques
from asc_sizing.checks.motor import motor_housing
from asc_sizing.checks.registry import check_def
from asc_sizing.checks.terms import BatchResult, CheckTerms
from asc_sizing.schema.models import AXLES
from asc_sizing.schema.paths import PathError, apply, field_ref

ORDER = (
    "holding_torque",
    "torque_at_current_limit",
    "holding_magnification",
    "current_reduction_ratio",
    "total_stiffness_consistency",
    "roll_stiffness_split",
    "torque_rate_model",
    "torque_model",
    "response_45deg",
    "holding_current_ratio",
    "motor_fit",
)
"""The checks of one actuator, in sheet order."""

REQUIRED = tuple(cid for cid in ORDER if check_def(cid).level == "required")

POINT_BYTES = 2500.0
"""Memory of one design point of a batch of :func:`evaluate`, both actuators with their model
runs [bytes] (measured on the reference spec: 1.7 kB in a tolerance batch, 2.3 kB in a grid)."""
POINT_SECONDS = 2.5e-4
"""Rough computing time of one design point of a batch [s]."""
"""The checks of each actuator that decide the verdict (level ``required``)."""

# actuator fields carried as arrays (the part of the path after ``actuators.<axle>.``)
ARRAY_FIELDS = (
    "gear.ratio",
    "gear.eta_p",
    "gear.eta_n",
    "gear.loss_constant",
    "motor.resistance",
    "motor.inductance",
    "motor.torque_constant",
    "motor.emf_constant",
    "motor.inertia",
    "motor.viscous_damping",
    "motor.pole_pairs",
    "motor.cogging_torque",
    "circuit.external_resistance",
    "circuit.supply_voltage",
    "circuit.current_limit",
    "circuit.test_voltage",
    "packaging.max_diameter",
    "packaging.max_length",
    "stiffness.total",
    "stiffness.tolerance",
)


def split_path(path: str) -> tuple[str | None, str]:
    """``("front", "gear.ratio")`` for an actuator path, ``(None, path)`` otherwise."""
    parts = path.split(".", 2)
    if len(parts) == 3 and parts[0] == "actuators" and parts[1] in AXLES:
        return parts[1], parts[2]
    return None, path


def _as_batch(cfg, variations: dict[str, object], n: int | None) -> tuple[dict[str, np.ndarray], int]:
    arrays = {p: np.atleast_1d(np.asarray(v, dtype=float)) for p, v in variations.items()}
    sizes = {a.size for a in arrays.values() if a.size != 1}
    if len(sizes) > 1:
        raise PathError(f"variations of different lengths: {sorted(sizes)}")
    size = n if n is not None else (sizes.pop() if sizes else 1)
    out = {}
    for path, a in arrays.items():
        if path.startswith("simulation."):
            raise PathError(f"{path}: simulation settings are not design parameters")
        ref = field_ref(cfg, path)
        bad = ~ref.admits(a)
        if bad.any():
            x = float(a[np.argmax(bad)])
            raise PathError(f"{path}: {x:.6g} {ref.unit} is outside the field's limits ({ref.limits_text()})")
        out[path] = np.broadcast_to(np.round(a) if ref.integer else a, (size,)).copy()
    return out, size


def _field(act, name: str) -> float:
    section, attr = name.split(".")
    x = getattr(getattr(act, section), attr)
    if x is None and name == "motor.emf_constant":
        return math.nan  # unset: K_e follows K_t
    return float(x)


def _groups(cfg, arrays: dict[str, np.ndarray], structural: list[str], size: int, invalid: str):
    """Each variant's group of structural values, the validated spec of each group, and per
    variant the reason the schema rejects it (None: valid; None overall: no structural path)."""
    if not structural:
        return np.zeros(size, int), [cfg], None
    keys = np.stack([arrays[p] for p in structural], axis=1)
    uniq, group = np.unique(keys, axis=0, return_inverse=True)
    cfgs, reasons = [], []
    for row in uniq:
        try:
            cfgs.append(apply(cfg, dict(zip(structural, map(float, row)))))
            reasons.append(None)
        except PathError as exc:
            if invalid != "mark":
                raise
            cfgs.append(cfg)  # a stand-in; its rows are marked below
            reasons.append(str(exc))
    group = group.ravel()
    return group, cfgs, np.array(reasons, dtype=object)[group]


def evaluate(
    cfg,
    variations: dict[str, object] | None = None,
    n: int | None = None,
    settings=None,
    invalid: str = "raise",
    info: bool = False,
    requirements: dict | None = None,
) -> BatchResult:
    """The checks of the actuators of ``cfg`` (front, rear or both) for each variant.

    Parameters
    ----------
    cfg : Config
        Validated base spec.
    variations : dict, optional
        Dotted path -> N SI values (or one value, broadcast).
    n : int, optional
        Batch size (default: the length of the variations).
    settings : SimulationSpec, optional
        Model settings (default: the spec's ``simulation``).
    invalid : {"raise", "mark"}
        A variant the schema rejects (e.g. ``roll_angle_at`` beyond ``blend_start``) raises, or
        fails every check with NaN values and its reason in ``BatchResult.invalid``.
    info : bool
        Every check of :data:`ORDER` (the sheet's), with the sine sweep and the hold of the
        transient model; otherwise the :data:`REQUIRED` checks and the voltage steps only.
    requirements : dict, optional
        Axle -> :class:`~asc_sizing.checks.chain.AxleRequirements` of ``cfg`` when already
        computed (used only when no vehicle, target, override or motor-design path varies).

    Returns
    -------
    BatchResult

    Raises
    ------
    PathError
        A bad path, a value outside its field's limits, or a variant the schema rejects.
    """
    from asc_sizing.model.params import ActuatorParams

    arrays, size = _as_batch(cfg, variations or {}, n)
    for path in arrays:
        axle = split_path(path)[0]
        if axle is not None and axle not in cfg.axles:
            raise PathError(f"{path}: actuators.{axle} is not set in the spec")
    settings = settings if settings is not None else cfg.simulation
    structural = sorted(p for p in arrays if split_path(p)[0] is None or split_path(p)[1] not in ARRAY_FIELDS)
    group, cfgs, bad = _groups(cfg, arrays, structural, size, invalid)

    per_axle = {}
    for axle in cfg.axles:
        local = {split_path(p)[1]: a for p, a in arrays.items() if split_path(p)[0] == axle and p not in structural}
        varies = bool(local) or bool(structural)
        m = size if varies else 1
        g = group if varies else np.zeros(1, int)
        known = requirements is not None and not structural
        reqs = [requirements[axle] if known else requirement_values(c, axle) for c in cfgs]
        acts = [c.actuator(axle) for c in cfgs]

        def per_group(values, g=g):
            return np.array(values)[g]

        def r(name, reqs=reqs, per_group=per_group):
            return per_group([getattr(q, name) for q in reqs])

        f = {
            name: (np.broadcast_to(local[name], (m,)) if name in local else per_group([_field(a, name) for a in acts]))
            for name in ARRAY_FIELDS
        }
        if "motor.emf_constant" not in local:
            K_e = np.where(np.isnan(f["motor.emf_constant"]), f["motor.torque_constant"], f["motor.emf_constant"])
        else:
            K_e = f["motor.emf_constant"]
        params = ActuatorParams(
            R_total=f["motor.resistance"] + f["circuit.external_resistance"],
            L=f["motor.inductance"],
            K_t=f["motor.torque_constant"],
            K_e=K_e,
            p=f["motor.pole_pairs"],
            J=f["motor.inertia"],
            D=f["motor.viscous_damping"],
            n=f["gear.ratio"],
            eta_p=f["gear.eta_p"],
            eta_n=f["gear.eta_n"],
            tau_b=f["gear.loss_constant"],
            k_out=f["stiffness.total"],
            V=f["circuit.supply_voltage"],
            V_test=f["circuit.test_voltage"],
            I_max=f["circuit.current_limit"],
        ).flat()
        p = params
        torque = r("torque")
        checks = {
            "holding_torque": relations.holding_torque(
                torque, p.eta_p, p.eta_n, r("T_limit"), r("a_y_limit"), r("beta_at_T_limit")
            ),
            "torque_at_current_limit": relations.torque_at_current_limit(torque, p.n, p.eta_p, p.K_t, p.I_max, p.tau_b),
            "total_stiffness_consistency": relations.total_stiffness_consistency(
                r("k_derived"), f["stiffness.total"], f["stiffness.tolerance"]
            ),
        }
        tau_m, housing = motor_housing([a.motor_design for a in acts], g, torque, p.n, p.eta_p, p.tau_b)
        wall = per_group([a.motor_design.housing_wall for a in acts])
        checks["motor_fit"] = relations.motor_fit(housing, f["packaging.max_diameter"], tau_m, wall)
        if info:
            vehicle_axles = [c.vehicle.axle(axle) for c in cfgs]
            checks["holding_magnification"] = relations.holding_magnification(p.eta_p, p.eta_n)
            checks["current_reduction_ratio"] = relations.current_reduction_ratio(p.eta_p, p.eta_n, p.K_t, p.I_max)
            checks["roll_stiffness_split"] = relations.roll_stiffness_split(
                per_group([v.coil_roll_rate for v in vehicle_axles]),
                per_group([v.torsion_roll_rate for v in vehicle_axles]),
                per_group([v.roll_stiffness for v in vehicle_axles]),
            )
            loads = [scenario_torques(c, axle, q.torque) for c, q in zip(cfgs, reqs)]
            loads = (per_group([h for h, _ in loads]), per_group([a for _, a in loads]))
        else:
            loads = None
        per_axle[axle] = (m, params, checks, torque, r("torque_rate"), loads)

    _model_checks(per_axle, cfg.axles, settings, info)
    ids = ORDER if info else REQUIRED
    out = []
    for axle in cfg.axles:
        m, _, checks, *_ = per_axle[axle]
        for cid in ids:
            c = checks[cid]
            if m != size:
                c = c.map(lambda x: np.broadcast_to(np.asarray(x), (size,)))
            out.append(replace(c, axle=axle))
    if bad is not None and any(x is not None for x in bad):
        mask = np.array([x is not None for x in bad])
        return BatchResult(n=size, checks=tuple(_mark(c, mask) for c in out), invalid=bad)
    return BatchResult(n=size, checks=tuple(out))


def _model_checks(per_axle: dict, axles, settings, info: bool) -> None:
    """Add the transient model's checks to each axle's ``checks``: one batch run for every
    variant of every axle (:func:`asc_sizing.model.batch.step_figures`, or with ``info`` the
    sheet's scenarios, :func:`asc_sizing.model.batch.model_results`)."""
    from asc_sizing.model.batch import model_results, step_figures
    from asc_sizing.model.params import ActuatorParams

    params = ActuatorParams.stack([per_axle[a][1] for a in axles])
    if info:
        hold = np.concatenate([per_axle[a][5][0] for a in axles])
        sine = np.concatenate([per_axle[a][5][1] for a in axles])
        labels = tuple(a for a in axles for _ in range(per_axle[a][0]))
        res = model_results(params, labels, settings, hold, sine)
        figures = res
    else:
        figures = step_figures(params, settings)
    start = 0
    for axle in axles:
        m, p, checks, torque, rate, _ = per_axle[axle]
        sl = slice(start, start + m)
        start += m
        torque_static = checks["torque_at_current_limit"].value
        checks["torque_rate_model"] = relations.torque_rate_model(figures.torque_rate[sl], rate, p.V_test)
        checks["torque_model"] = relations.torque_model(
            figures.torque[sl], torque, p.V, figures.at_current_limit[sl], torque_static
        )
        if info:
            i_hold = res.holding_current[sl]
            checks["response_45deg"] = relations.response_45deg(
                res.phase_45deg_frequency[sl], res.sine_amplitude[sl], res.bandwidth
            )
            checks["holding_current_ratio"] = relations.holding_current_ratio(
                res.holding_current_ratio[sl],
                res.hold_torque[sl],
                i_hold[:, 0],
                i_hold[:, 1],
                res.slip_current_ratio[sl],
                res.eq18_ratio[sl],
            )


def _mark(c: CheckTerms, mask: np.ndarray) -> CheckTerms:
    """``c`` with the variants of ``mask`` failing and without values."""
    out = c.map(lambda x: np.where(mask, np.nan, np.asarray(x, float)))
    return replace(out, passed=None if c.passed is None else np.asarray(c.passed) & ~mask)
