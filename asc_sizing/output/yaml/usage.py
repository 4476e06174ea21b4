"""The ``targets:`` fragment of a fleet-statistics result as commented YAML, for
``asc size SPEC --targets FILE`` (``asc usage --targets-out``)."""

from __future__ import annotations

import json

from asc_sizing.constants import G0
from asc_sizing.output.json.usage import targets_data
from asc_sizing.usage.stats import UsageResult


def targets_yaml(r: UsageResult) -> str:
    """The fragment as commented YAML text; ValueError when a target is only a lower bound or no
    finite number (a fragment never carries one)."""
    from asc_sizing.usage.stats import target_refusals

    refused = target_refusals(r)
    if refused:
        raise ValueError("; ".join(refused))
    d = targets_data(r)
    t, pv = d["targets"], d["provenance"]
    lo, hi = r.normal_use_ci95
    dlo, dhi = r.design_ci95
    j = r.jerk_relation
    lines = [
        "# Targets derived from fleet drive logs by `asc usage` (docs/usage.md).",
        "# Take them into a spec with: asc size SPEC.yaml --targets THIS_FILE",
        "targets:",
        f"  normal_use_lateral_acceleration: {t['normal_use_lateral_acceleration']}"
        f"   # p{r.params.normal_use_quantile:g} of |a_y| (Fig. 5); 95 % CI {lo:.4g}-{hi:.4g} m/s^2",
        f"  design_steering_rate: {t['design_steering_rate']}"
        f"   # p{r.params.design_quantile:g} of |steering rate| (Fig. 9); 95 % CI {dlo:.4g}-{dhi:.4g} deg/s",
    ]
    if "jerk_relation" in t:
        jl, jh = j.at_design_ci95
        lines += [
            "  jerk_relation:   # Fig. 10: fitted line at the design steering rate",
            f"    steering_rate: {t['jerk_relation']['steering_rate']}",
            f"    jerk: {t['jerk_relation']['jerk']}"
            f"   # = {j.at_design_steering_rate / G0:.4g} g0/s; 95 % CI {jl:.4g}-{jh:.4g} m/s^3",
        ]
    else:
        lines.append("  # jerk_relation: not derived (too few steering events in the logs)")
    lines.append("provenance:   # asc size prints it on the rows these targets change (docs/usage.md)")
    for k, v in pv.items():
        lines.append(f"  {k}: {json.dumps(v)}" + COMMENTS.get(k, ""))
    return "\n".join(lines) + "\n"


COMMENTS = {
    "data_set": "   # the logs as given",
    "logs": "   # files read",
    "vehicles": "   # distinct vehicle= partitions (null: not partitioned by vehicle)",
    "distance_km": "   # at or above the minimum speed",
    "synthetic": "   # true: written by asc usage synth (asc size warns: targets_synthetic)",
}


def render(r: UsageResult) -> str:
    return targets_yaml(r)
