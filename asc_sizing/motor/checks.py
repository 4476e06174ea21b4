"""The motor's rows of the requirement sheet: does the smallest slot/pole candidate fit the
packaging diameter (Sec. 2.2.2 a, Table 2)?"""

from __future__ import annotations

from asc_sizing.motor import sizing
from asc_sizing.sheet import Check, Requirement
from asc_sizing.spec.models import Config


def motor_checks(cfg: Config, axle: str, requirements: dict[str, Requirement]) -> list[Check]:
    """Checks of the motor study for one actuator: ``motor_fit``.

    ``motor_fit`` passes when the selected candidate's stator core outer diameter plus twice the
    housing wall is at most the packaging maximum diameter; its detail names the selected
    slots/poles. Pure float and numpy math, a few milliseconds.

    Parameters
    ----------
    cfg : Config  validated spec
    axle : str  ``"front"`` or ``"rear"``
    requirements : dict  requirement rows by id; ``requirements["torque"].value`` is the effective
        actuator torque requirement [N*m]

    Returns
    -------
    list of Check  (values in mm)
    """
    act = cfg.actuator(axle)
    d = act.motor_design
    g = act.gear
    T_a = requirements["torque"].value
    tau_m = sizing.motor_torque_required(T_a, g.ratio, g.eta_p, g.loss_constant)
    D_max = act.packaging.max_diameter
    cands = sizing.size_candidates(d, tau_m, D_max)
    i = sizing.select_candidate(cands)
    limit = _mm(D_max)
    wall = _mm(d.housing_wall)
    if i is not None:
        c = cands[i]
        spec_P = 2 * act.motor.pole_pairs
        note = "" if spec_P == c.poles else f"; the spec's motor has {spec_P} poles (p = {act.motor.pole_pairs})"
        detail = (
            f"{c.slots} slots / {c.poles} poles selected, the smallest of {len(cands)} N_s = 1.5 P candidates "
            f"for tau_m = {tau_m:.4g} N*m: core OD {c.core_outer_diameter * 1e3:.4g} mm + 2 x {wall:.3g} mm "
            f"housing wall = {c.housing_diameter * 1e3:.4g} mm <= {limit:.4g} mm (asc motor){note}"
        )
        return [Check("motor_fit", True, _mm(c.housing_diameter), limit, "mm", detail, op="<=")]
    built = [c for c in cands if c.feasible]
    if not built:
        reasons = "; ".join(f"{c.label}: {c.reason}" for c in cands)
        detail = f"no N_s = 1.5 P candidate can be built for tau_m = {tau_m:.4g} N*m ({reasons})"
        return [Check("motor_fit", False, None, limit, "mm", detail, op="<=")]
    best = min(built, key=lambda c: c.housing_diameter)
    detail = (
        f"no candidate fits: the smallest, {best.label}, needs core OD {best.core_outer_diameter * 1e3:.4g} mm "
        f"+ 2 x {wall:.3g} mm housing wall = {best.housing_diameter * 1e3:.4g} mm > {limit:.4g} mm "
        f"for tau_m = {tau_m:.4g} N*m (asc motor)"
    )
    return [Check("motor_fit", False, _mm(best.housing_diameter), limit, "mm", detail, op="<=")]


def _mm(x: float) -> float:
    """Metres to millimetres without the binary noise of ``x * 1e3`` (0.103 m -> 103.0 mm)."""
    return float(f"{x * 1e3:.12g}")
