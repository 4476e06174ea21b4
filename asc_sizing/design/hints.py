"""Hints: for a failing or marginal check, the range of one design parameter (the others held)
over which every required check of that actuator passes.

The range comes from the batched checks themselves (:func:`asc_sizing.checks.batch.evaluate`),
not from a linearisation: a scan of :data:`SCAN_POINTS` values spaced geometrically over
``[current / SCAN_FACTOR, current * SCAN_FACTOR]`` (clipped to the field's limits) finds the
feasible run, then :data:`REFINE_ROUNDS` rounds of multisection (:data:`REFINE_POINTS` interior
points per bracket, all parameters and both ends in one batch) close each end in on the
boundary. The reported bound is the last passing value found, so a design at the bound passes.

When the current value passes, the run containing it is reported; otherwise the passing run
nearest to it (in ``log`` distance). An end that reaches the scan edge is open (``None``): the
design still passes there. No passing value in the scan gives an empty range.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from asc_sizing.checks.batch import evaluate
from asc_sizing.checks.temperature import corner_values
from asc_sizing.checks.terms import BatchResult
from asc_sizing.design.margins import MARGINAL, needs_hint, relative_margin, within_tolerance
from asc_sizing.schema.paths import apply, field_ref, get_value

SCAN_FACTOR = 4.0
SCAN_POINTS = 48
REFINE_POINTS = 7
REFINE_ROUNDS = 4

# the design parameters hinted at by default, with their sheet names ({axle}: the actuator's axle)
PARAMETERS = (
    ("actuators.{axle}.gear.ratio", "gear ratio n"),
    ("actuators.{axle}.motor.torque_constant", "torque constant K_t (with K_e)"),
    ("actuators.{axle}.motor.resistance", "winding resistance R"),
    ("actuators.{axle}.circuit.supply_voltage", "supply voltage"),
)
# the inputs of a check's relation, where they are others than the motor's and the gear's
CHECK_PARAMETERS = {
    # 2 k_t_phi gamma^2 within the specified total stiffness (Eq. 15 with Eq. 12)
    "total_stiffness_consistency": (
        ("vehicle.{axle}.torsion_roll_rate", "torsion roll rate k_t_phi"),
        ("vehicle.{axle}.transmission_ratio", "transmission ratio gamma"),
        ("actuators.{axle}.stiffness.total", "specified total stiffness"),
    ),
}


def parameters_of(check_id: str) -> tuple[tuple[str, str], ...]:
    """The spec paths (``{axle}`` to fill in) and names a hint for check ``check_id`` searches: the
    inputs of its relation (``<check>_temperature`` as its check)."""
    return CHECK_PARAMETERS.get(check_id.removesuffix("_temperature"), PARAMETERS)


@dataclass(frozen=True)
class Hint:
    """The passing range of one parameter for one failing or marginal check.

    ``feasible`` is ``(lo, hi)`` in SI (``None`` for an end open up to the scan edge) or
    ``None`` when no scanned value passes; ``limited_by`` names the checks that fail just
    beyond each end; ``searched`` is the scanned range.
    """

    axle: str
    check: str
    parameter: str  # dotted spec path
    label: str
    unit: str
    current: float
    feasible: tuple[float | None, float | None] | None
    limited_by: tuple[tuple[str, ...], tuple[str, ...]]
    searched: tuple[float, float]
    temperature: float | None = None  # [degC] the corner the range holds at (None: the spec's data)

    def as_dict(self) -> dict:
        return {
            "temperature": self.temperature,
            "check": self.check,
            "parameter": self.parameter,
            "label": self.label,
            "unit": self.unit,
            "feasible": None if self.feasible is None else list(self.feasible),
            "current": self.current,
            "limited_by": [list(self.limited_by[0]), list(self.limited_by[1])],
            "searched": list(self.searched),
        }


@dataclass(frozen=True)
class _Axis:
    path: str
    label: str
    unit: str
    current: float
    lo: float
    hi: float
    linked: tuple[str, float] | None  # (path, current) of a field scaled with this one


def _axes(cfg, axle: str, parameters=PARAMETERS) -> list[_Axis]:
    out = []
    for pattern, label in parameters:
        path = pattern.format(axle=axle)
        ref = field_ref(cfg, path)
        x0 = get_value(cfg, path)
        lo, hi = x0 / SCAN_FACTOR, x0 * SCAN_FACTOR
        if ref.lower is not None:
            lo = max(lo, ref.lower * (1 + 1e-9) if ref.lower_open else ref.lower) if ref.lower > 0 else lo
        if ref.upper is not None:
            hi = min(hi, ref.upper)
        linked = None
        if path.endswith(".motor.torque_constant") and cfg.actuator(axle).motor.emf_constant is not None:
            p = f"actuators.{axle}.motor.emf_constant"
            linked = (p, get_value(cfg, p))
        out.append(_Axis(path, label, ref.unit, x0, lo, hi, linked))
    return out


def _batch(cfg, axle: str, axes: list[_Axis], blocks: list[np.ndarray]) -> tuple[BatchResult, list[slice]]:
    """Evaluate ``blocks[i]`` (values of ``axes[i]``, the other parameters at their current
    values) in one batch; returns the result and each block's slice."""
    sizes = [b.size for b in blocks]
    total = sum(sizes)
    var: dict[str, np.ndarray] = {}
    slices, start = [], 0
    for a in axes:
        var[a.path] = np.full(total, a.current)
        if a.linked:
            var[a.linked[0]] = np.full(total, a.linked[1])
    for a, b in zip(axes, blocks):
        sl = slice(start, start + b.size)
        var[a.path][sl] = b
        if a.linked:
            var[a.linked[0]][sl] = b * (a.linked[1] / a.current)
        slices.append(sl)
        start += b.size
    return evaluate(cfg, var, n=total), slices


def _failing(res: BatchResult, axle: str, j: int) -> tuple[str, ...]:
    return tuple(c.id for c in res.checks if c.axle == axle and not bool(c.passed[j]))


def axle_ranges(cfg, axle: str, parameters=PARAMETERS) -> list[tuple[_Axis, tuple | None, tuple]]:
    """For each hinted parameter of ``axle`` (``parameters``: spec paths with ``{axle}`` and
    names): ``(axis, (lo, hi) or None, limited_by)``."""
    axes = _axes(cfg, axle, parameters)
    scans = [np.geomspace(a.lo, a.hi, SCAN_POINTS) for a in axes]
    res, slices = _batch(cfg, axle, axes, scans)
    ok_all = res.axle_passed(axle)
    # per axis and end: bracket (inside = passing value, outside = failing value) or open end
    runs = []
    brackets = []  # (axis index, end 0/1, inside, outside)
    for i, (a, x, sl) in enumerate(zip(axes, scans, slices)):
        ok = np.asarray(ok_all[sl])
        if not ok.any():
            # what still fails where the fewest checks do (the checks in the way of this parameter)
            fails = [_failing(res, axle, sl.start + k) for k in range(x.size)]
            runs.append(("none", min(fails, key=len)))
            continue
        idx = np.flatnonzero(ok)
        # contiguous runs of passing scan points
        cuts = np.flatnonzero(np.diff(idx) > 1)
        starts = np.concatenate(([idx[0]], idx[cuts + 1]))
        ends = np.concatenate((idx[cuts], [idx[-1]]))
        dist = [
            0.0 if x[s] <= a.current <= x[e] else min(abs(math.log(x[s] / a.current)), abs(math.log(x[e] / a.current)))
            for s, e in zip(starts, ends)
        ]
        k = int(np.argmin(dist))
        s, e = int(starts[k]), int(ends[k])
        lo_lim = () if s == 0 else _failing(res, axle, sl.start + s - 1)
        hi_lim = () if e == x.size - 1 else _failing(res, axle, sl.start + e + 1)
        runs.append([x[s] if s > 0 else None, x[e] if e < x.size - 1 else None, lo_lim, hi_lim])
        if s > 0:
            brackets.append([i, 0, x[s], x[s - 1]])
        if e < x.size - 1:
            brackets.append([i, 1, x[e], x[e + 1]])
    for _ in range(REFINE_ROUNDS):
        if not brackets:
            break
        pts = [np.geomspace(b[2], b[3], REFINE_POINTS + 2)[1:-1] for b in brackets]
        # one block per axis: the interior points of all its brackets
        blocks = [
            np.concatenate([p for b, p in zip(brackets, pts) if b[0] == i] or [np.empty(0)]) for i in range(len(axes))
        ]
        res, slices = _batch(cfg, axle, axes, blocks)
        ok_all = res.axle_passed(axle)
        offset = {i: slices[i].start for i in range(len(axes))}
        for b, p in zip(brackets, pts):
            i = b[0]
            ok = np.asarray(ok_all[offset[i] : offset[i] + p.size])
            offset[i] += p.size
            # walk from the passing end outwards: last passing point and first failing one
            inside, outside, lim = b[2], b[3], None
            for j, (xj, okj) in enumerate(zip(p, ok)):
                if okj:
                    inside = xj
                else:
                    outside = xj
                    lim = _failing(res, axle, offset[i] - p.size + j)
                    break
            b[2], b[3] = inside, outside
            runs[i][b[1]] = inside
            if lim:
                runs[i][2 + b[1]] = lim
    out = []
    for a, r in zip(axes, runs):
        if isinstance(r, tuple) and r[0] == "none":  # no passing value: the checks that fail at best
            out.append((a, None, (tuple(r[1]), ())))
        else:
            out.append((a, (_clean(r[0]), _clean(r[1])), (tuple(r[2]), tuple(r[3]))))
    return out


def _clean(x):
    return None if x is None else float(x)


def sheet_hints(cfg, sheet, corner_specs: dict | None = None) -> dict[str, list[Hint]]:
    """Hints of every failing or marginal required check of ``sheet``, by axle (empty when
    every required check passes with a margin; then nothing is computed).

    ``corner_specs`` maps ``(axle, check id)`` of a temperature check to ``(T [degC], spec at
    T, factors)``: its hints are the ranges at that corner, divided by ``factors[path]`` (the
    corner's value over the spec's, e.g. ``R(T)/R``), so they read as the spec's values at its
    reference temperature that make the design pass at ``T``.
    """
    corner_specs = corner_specs or {}
    out: dict[str, list[Hint]] = {}
    for a in sheet.actuators:
        targets = [
            c
            for c in a.checks
            if c.level == "required" and needs_hint(c.passed, relative_margin(c, within_tolerance(a, c)))
        ]
        ranges = {}
        hints = []
        for c in targets:
            T, spec, factors = corner_specs.get((a.axle, c.id), (None, cfg, {}))
            params = parameters_of(c.id)
            if (T, params) not in ranges:
                ranges[T, params] = axle_ranges(spec, a.axle, params)
            for ax, feas, lim in ranges[T, params]:
                f = factors.get(ax.path, 1.0)
                feas = None if feas is None else tuple(None if x is None else x / f for x in feas)
                hints.append(
                    Hint(a.axle, c.id, ax.path, ax.label, ax.unit, ax.current / f, feas, lim, (ax.lo / f, ax.hi / f), T)
                )
        if hints:
            out[a.axle] = hints
    return out


def _corner_spec(cfg, c):
    """``(T, spec at T, factors)`` of a ``<check>_temperature`` row ``c`` (its worst corner, the
    term ``T`` [degC]): the corner's values applied to ``cfg`` and each value over the spec's."""
    T = c.term("T")
    values = corner_values(cfg, T)
    factors = {path: x / get_value(cfg, path) for path, x in values.items()}
    return T, apply(cfg, values), factors


def add_hints(cfg, sheet):
    """``sheet`` (of ``cfg``) with the hints of every failing or marginal required check in its
    actuator's ``extra["hints"]`` (:func:`sheet_hints`); ``sheet`` itself when there are none.

    A failing or marginal ``<check>_temperature`` row gets the ranges at its worst corner, as the
    spec's values at its reference temperature. :func:`asc_sizing.design.gate.with_hints`
    calls this only when some required check needs hints.
    """
    corner_specs = {
        (a.axle, c.id): _corner_spec(cfg, c)
        for a in sheet.actuators
        for c in a.checks
        if c.id.endswith("_temperature") and needs_hint(c.passed, relative_margin(c))
    }
    hints = sheet_hints(cfg, sheet, corner_specs)
    if not hints:
        return sheet
    extra = {"hint_marginal_fraction": MARGINAL}
    return replace(
        sheet,
        actuators=tuple(
            replace(a, extra={**a.extra, "hints": [h.as_dict() for h in hints[a.axle]], **extra})
            if a.axle in hints
            else a
            for a in sheet.actuators
        ),
    )
