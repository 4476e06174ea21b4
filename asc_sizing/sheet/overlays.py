"""What inputs laid over the spec (``--targets`` fragments) change on the sheet, judged against the
spec's own derivation.

* ``weakened_<requirement>`` (warning, fails under ``--strict``): a fragment lowers an effective
  requirement by more than :data:`WEAKEN_THRESHOLD` of what the spec alone gives. The check
  names both values and, per field the fragment set, old and new value and the factor it
  contributes (from the row's own formula).
* ``targets_synthetic`` (warning): the fragment's provenance says it was derived from synthetic
  drive logs (``asc usage synth``); ``targets_provenance`` (info): it states no origin at all.
* every requirement row whose inputs a fragment set carries a provenance line: where the values
  come from (logs, vehicles, trips, distance, hours, sample rate, quantile and interval,
  derivative filter), and what the spec alone computed when an override holds the effective value.

docs/spec-checks.md states the rule and the threshold.
"""

from __future__ import annotations

from dataclasses import replace

from asc_sizing.checks.chain import AxleRequirements, requirement_values
from asc_sizing.constants import DEG_PER_RAD
from asc_sizing.sheet.checks import AxleContext, axle_check, make_check, sheet_batch
from asc_sizing.sheet.types import Check, Requirement, Term

WEAKEN_THRESHOLD = 0.20
"""A requirement lowered by more than this share of the spec's own value is a warning. It is the
half-width of the bootstrap 95 % interval of a fleet's p97.7 steering rate (the synthetic
reference fleet: 24.3-36.1 around 30.7 deg/s, -21/+18 %): a smaller change is within what the
statistic cannot resolve, a larger one needs a person to accept it. Not configurable."""

TORQUE_INPUTS = ("roll_angle", "roll_angle_at", "blend_start", "control_range_end", "blend", "beta_range")
RATE_INPUTS = ("design_steering_rate", "jerk_relation", "normal_use_lateral_acceleration")
ROW_INPUTS = {"torque": TORQUE_INPUTS, "torque_rate": RATE_INPUTS}
"""The ``targets`` fields each requirement row depends on."""


@sheet_batch("baseline")
def _baseline(cfg) -> dict[str, AxleRequirements] | None:
    """The requirement chain of the spec without any fragment (None: nothing is laid over it)."""
    if not cfg.overlays:
        return None
    base = cfg.overlays[0].base
    return {axle: requirement_values(base, axle) for axle in cfg.axles}


# ---------------------------------------------------------------- values in words
def _show(field: str, value) -> str:
    """A targets value in the units an engineer reads (deg, deg/s, m/s^2)."""
    if field == "roll_angle":
        return f"{value * DEG_PER_RAD:.5g} deg"
    if field == "design_steering_rate":
        return f"{value * DEG_PER_RAD:.5g} deg/s"
    if field == "jerk_relation":
        return f"{value.jerk:.4g} m/s^3 at {value.steering_rate * DEG_PER_RAD:.5g} deg/s"
    if field == "beta_range":
        return f"[{value[0]:g}, {value[1]:g}]"
    if isinstance(value, str):
        return value
    return f"{value:.4g} m/s^2"


def _changed(cfg, fields) -> list[str]:
    """The fields among ``fields`` whose value differs from the spec's own."""
    base = cfg.overlays[0].base.targets
    return [f for f in fields if getattr(base, f) != getattr(cfg.targets, f)]


def _rate_terms(cfg, new: AxleRequirements, old: AxleRequirements) -> list[str]:
    """The torque-rate row, ``jerk(design rate) x m_a(normal use)/a_y(normal use)``, factor by factor."""
    t0, t1 = cfg.overlays[0].base.targets, cfg.targets
    changed = _changed(cfg, RATE_INPUTS)
    parts = []
    if "design_steering_rate" in changed:
        f = t1.design_steering_rate / t0.design_steering_rate
        parts.append(
            f"targets.design_steering_rate {_show('design_steering_rate', t0.design_steering_rate)} -> "
            f"{_show('design_steering_rate', t1.design_steering_rate)} (x{f:.4g})"
        )
    if "jerk_relation" in changed:
        j0, j1 = t0.jerk_relation, t1.jerk_relation
        f = (j1.jerk / j1.steering_rate) / (j0.jerk / j0.steering_rate)
        parts.append(
            f"targets.jerk_relation {_show('jerk_relation', j0)} -> {_show('jerk_relation', j1)} "
            f"(slope x{f:.4g}; jerk at the design rate x{new.jerk / old.jerk:.4g})"
        )
    f = (new.m_a_normal_use / new.a_y_normal_use) / (old.m_a_normal_use / old.a_y_normal_use)
    rest = [x for x in changed if x == "normal_use_lateral_acceleration"] + _changed(cfg, TORQUE_INPUTS)
    for x in rest:
        parts.append(f"targets.{x} {_show(x, getattr(t0, x))} -> {_show(x, getattr(t1, x))}")
    if rest:
        parts[-1] += f" (m_a/a_y x{f:.3f})"
    elif abs(f - 1.0) > 1e-12:
        parts.append(f"m_a/a_y x{f:.3f}")
    return parts


def _torque_terms(cfg, axle: str, old: AxleRequirements) -> list[str]:
    """The torque row: per changed field, the ratio of the peak active torque with that field alone
    changed to the spec's own (fields in the order of the row's inputs)."""
    from pydantic import ValidationError

    base = cfg.overlays[0].base
    parts = []
    for x in _changed(cfg, TORQUE_INPUTS):
        t0, t1 = getattr(base.targets, x), getattr(cfg.targets, x)
        data = base.model_dump()
        data["targets"][x] = cfg.targets.model_dump()[x]
        try:
            alone = requirement_values(type(base).model_validate(data), axle).torque_computed
            factor = f" (x{alone / old.torque_computed:.4g} alone)"
        except (ValidationError, ValueError):
            factor = " (valid only with the other changes)"
        parts.append(f"targets.{x} {_show(x, t0)} -> {_show(x, t1)}{factor}")
    return parts


def _fragments(cfg) -> str:
    names = [o.name for o in cfg.overlays]
    return names[0] if len(names) == 1 else " and ".join(names)


# ---------------------------------------------------------------- checks
@axle_check
def weakened(ctx: AxleContext) -> list[Check]:
    """``weakened_<requirement>`` for every effective requirement a fragment lowers by more than
    :data:`WEAKEN_THRESHOLD` of the spec's own value."""
    base = ctx.batch("baseline")
    if base is None:
        return []
    cfg, axle = ctx.cfg, ctx.axle
    old = base[axle]
    new = ctx.batch("requirements")[axle]
    out = []
    for rid, label, unit in (("torque", "torque", "N*m"), ("torque_rate", "torque-rate", "N*m/s")):
        v0, v1 = getattr(old, rid), getattr(new, rid)
        if not v1 < (1.0 - WEAKEN_THRESHOLD) * v0:
            continue
        terms = _rate_terms(cfg, new, old) if rid == "torque_rate" else _torque_terms(cfg, axle, old)
        change = (v1 / v0 - 1.0) * 100.0
        note = (
            f"the targets fragment {_fragments(cfg)} lowers the {axle} {label} requirement by more than "
            f"{WEAKEN_THRESHOLD * 100:g} % of the spec's own {v0:.4g} {unit}, to {v1:.4g} {unit} ({change:+.1f} %): "
            + ", ".join(terms)
            + "; fails under --strict"
        )
        out.append(
            make_check(
                f"weakened_{rid}",
                False,
                v1,
                v0,
                unit,
                terms=(
                    Term("spec", v0, unit),
                    Term("with_inputs", v1, unit),
                    Term("change", change, "%"),
                    Term("threshold", -WEAKEN_THRESHOLD * 100.0, "%"),
                ),
                notes=(note,),
            )
        )
    return out


@axle_check
def fragment_origin(ctx: AxleContext) -> list[Check]:
    """Per fragment, once (on the first actuator): ``targets_synthetic`` when it comes from
    synthetic drive logs, ``targets_provenance`` when it does not say where it comes from."""
    cfg = ctx.cfg
    if not cfg.overlays or ctx.axle != cfg.axles[0]:
        return []
    out = []
    for o in cfg.overlays:
        p = o.provenance
        if p is None:
            note = f"no provenance: the origin of the targets fragment {o.name} is not stated"
            out.append(make_check("targets_provenance", None, None, None, "-", notes=(note,)))
        elif p.synthetic:
            out.append(_synthetic(o))
    return out


def _synthetic(o) -> Check:
    p = o.provenance
    g = p.generator or {}
    what = ", ".join(
        x for x in (g.get("name") or "asc usage synth", _kv("seed", g.get("seed")), _kv("hours", g.get("hours"))) if x
    )
    if p.synthetic == "mixed":
        share = "" if p.synthetic_share is None else f" ({p.synthetic_share:.0%} of the trips)"
        head = f"the targets fragment {o.name} comes partly from synthetic drive logs{share} ({what})"
    else:
        head = f"the targets fragment {o.name} comes from synthetic drive logs ({what})"
    note = f"{head}: its requirements describe the generator, not a fleet; fails under --strict"
    return make_check("targets_synthetic", False, None, None, "-", notes=(note,))


def _kv(key: str, value) -> str:
    if value is None:
        return ""
    return f"{value:g} h" if key == "hours" else f"{key} {value}"


# ---------------------------------------------------------------- provenance lines of the rows
def provenance_line(o, fields: list[str]) -> str:
    """Where the fields ``fields`` of fragment ``o`` come from, in one line."""
    p = o.provenance
    head = f"targets.{', '.join(fields)} from {o.name}"
    if p is None:
        return f"{head} (no provenance stated)"
    origin = [f"asc usage {p.date}"] if p.date else []
    if p.synthetic:
        g = p.generator or {}
        seed = f" seed {g['seed']}" if g.get("seed") is not None else ""
        origin.append(("SYNTHETIC" if p.synthetic is True else "PARTLY SYNTHETIC") + f", asc usage synth{seed}")
    parts = []
    extent = []
    if p.trips is not None:
        extent.append(f"{p.trips} trips" + (f" of {p.vehicles} vehicles" if p.vehicles else ""))
    if p.distance_km is not None:
        extent.append(f"{p.distance_km:.0f} km")
    if p.hours is not None:
        rate = p.sample_rate_hz
        hz = rate.median if hasattr(rate, "median") else rate
        extent.append(f"{p.hours:.1f} h" + (f" at {hz:g} Hz" if hz else ""))
    if extent:
        parts.append(", ".join(extent))
    for f, what, unit in (
        ("design_steering_rate", "|steering rate|", "deg/s"),
        ("normal_use_lateral_acceleration", "|a_y|", "m/s^2"),
    ):
        q = getattr(p, f)
        if f in fields and q is not None and q.value is not None:
            ci = f" (95 % CI {q.ci95[0]:.4g}-{q.ci95[1]:.4g})" if q.ci95 else ""
            parts.append(f"p{q.quantile:g} {what} {q.value:.5g} {q.unit or unit}{ci}")
    d = (p.derivative or {}).get("steering") if isinstance(p.derivative, dict) else None
    if d and {"design_steering_rate", "jerk_relation"} & set(fields):
        gain = f" (gain {d['gain_at_bandwidth']:.4g} at {d['bandwidth_hz']:g} Hz)" if "gain_at_bandwidth" in d else ""
        parts.append(f"derivative SG order {d.get('order')}, {d.get('samples')} samples{gain}")
    text = head + (f" ({'; '.join(origin)})" if origin else "")
    return text + (": " + "; ".join(parts) if parts else "")


def annotate_rows(ctx: AxleContext, reqs: list[Requirement]) -> list[Requirement]:
    """The rows whose inputs a fragment set, with their provenance line (and, where an override
    holds the effective value, what the spec alone and the fragment compute)."""
    cfg = ctx.cfg
    base = ctx.batch("baseline")
    if base is None:
        return reqs
    out = []
    for r in reqs:
        lines = []
        for o in cfg.overlays:
            fields = [f for f in ROW_INPUTS.get(r.id, ()) if f in o.fields]
            if fields:
                lines.append(provenance_line(o, fields))
        if lines and r.override_reason is not None and r.computed is not None:
            old = getattr(base[ctx.axle], f"{r.id}_computed")
            if abs(r.computed / old - 1.0) > 1e-12:
                lines.append(
                    f"computed {old:.4g} -> {r.computed:.4g} {r.unit} with {_fragments(cfg)} "
                    "(the override holds the effective value)"
                )
        out.append(replace(r, provenance="; ".join(lines)) if lines else r)
    return out


def input_records(cfg) -> tuple[dict, ...]:
    """The sheet's ``inputs``: per fragment its file, the fields it sets and its provenance."""
    out = []
    for o in cfg.overlays:
        prov = None if o.provenance is None else o.provenance.model_dump(mode="json", exclude_none=True)
        out.append({"kind": "targets", "file": o.file, "fields": list(o.fields), "provenance": prov})
    return tuple(out)
