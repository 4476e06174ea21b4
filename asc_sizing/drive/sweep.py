"""One drive swept over one numeric spec value: ``asc drive -m iso3888-1 --vary
drive.feedforward_gain=0:1 --points 21`` (the syntax of ``asc explore --vary``).

Each point is a full run of the changed spec (:func:`asc_sizing.schema.paths.apply`): its
targets, gains and inputs are made again, so any value may be swept, not only actuator data
(compare :func:`asc_sizing.drive.simulate.run_variants`). An active sweep also runs the
passive vehicle once on the same inputs, and states where the active hysteresis stays below the
passive one.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from asc_sizing.drive import kernel

ROW_KEYS = (
    ("roll_at_target_deg", "deg"),
    ("hysteresis_width_deg", "deg"),
    ("roll_gradient_deg_per_mps2", "deg/(m/s^2)"),
    ("peak_roll_deg", "deg"),
    ("mean_power", "W"),
)
"""The summary figures of each point, with their units."""


@dataclass(frozen=True)
class DriveSweep:
    """A drive at each value of one spec path.

    Attributes
    ----------
    path, unit : the swept spec path and its SI unit
    manoeuvre, mode : the inputs' name; ``active``, ``active, no reduction`` or ``passive``
    values : the swept values [SI]
    rows : per value the figures of :data:`ROW_KEYS`, ``feedforward_gain`` [-] and
        ``moment_lag_ms``, the active roll moment's lag behind the lateral acceleration [ms]
    passive : the same figures of the passive vehicle on the same inputs (None for a passive sweep)
    spec_value : the spec's own value of the path (the derived one where the spec says ``auto``)
    config_path : the spec as shown
    """

    path: str
    unit: str
    manoeuvre: str
    mode: str
    values: tuple[float, ...]
    rows: tuple[dict, ...]
    passive: dict | None
    spec_value: float | None
    config_path: str = ""

    def hysteresis_below_passive(self) -> list[tuple[float, float]]:
        """The ranges of the swept value where the active hysteresis width is below the passive
        one, ends found by linear interpolation between grid points [SI]; empty for a passive
        sweep."""
        if self.passive is None or self.passive.get("hysteresis_width_deg") is None:
            return []
        x = np.asarray(self.values, dtype=float)
        d = np.array([_nan(r["hysteresis_width_deg"]) for r in self.rows]) - self.passive["hysteresis_width_deg"]
        return below_zero(x, d)


def _nan(v) -> float:
    return math.nan if v is None else float(v)


def below_zero(x: np.ndarray, d: np.ndarray) -> list[tuple[float, float]]:
    """The intervals of ``x`` where ``d < 0``, each end linearly interpolated where ``d`` crosses
    zero between two grid points (a grid end where the interval reaches it); NaN counts as not
    below.

    Parameters
    ----------
    x : ndarray
        Ascending grid
    d : ndarray
        Values on the grid

    Returns
    -------
    list of (float, float)
        The intervals, in the unit of ``x``
    """
    below = np.where(np.isnan(d), False, d < 0)
    out = []
    k, n = 0, x.size
    while k < n:
        if not below[k]:
            k += 1
            continue
        j = k
        while j + 1 < n and below[j + 1]:
            j += 1
        lo = x[k] if k == 0 or np.isnan(d[k - 1]) else _crossing(x[k - 1], x[k], d[k - 1], d[k])
        hi = x[j] if j == n - 1 or np.isnan(d[j + 1]) else _crossing(x[j], x[j + 1], d[j], d[j + 1])
        out.append((float(lo), float(hi)))
        k = j + 1
    return out


def _crossing(x0, x1, d0, d1) -> float:
    return x0 + (x1 - x0) * d0 / (d0 - d1)


def active_moment_lag(run, max_lag: float = 0.3) -> float | None:
    """Lag of the actuators' active roll moment behind the lateral acceleration [s] (positive: the
    moment lags), from the peak of their cross-correlation refined by a parabola through its three
    highest points; None for a passive run.

    The active roll moment is ``sum(k_out*theta_out/gamma)``: the bar torque beyond the held
    actuator's passive part (:func:`asc_sizing.drive.control.target_output_angle`).

    Parameters
    ----------
    run : DriveRun
        A run recorded at every step
    max_lag : float
        Largest lag searched either way [s]

    Returns
    -------
    float or None
        Lag [s]
    """
    if run.passive:
        return None
    dt = run.dt * run.rec_every
    idx = np.arange(0, run.inputs.n_steps, run.rec_every)
    a = run.inputs.a_y[idx] - np.mean(run.inputs.a_y[idx])
    M = sum(p.k_out * run.channel(kernel.REC_TH0 + j) / p.gamma for j, p in enumerate(run.acts))
    M = M - np.mean(M)
    m = min(int(max_lag / dt), a.size - 1)
    lags = np.arange(-m, m + 1)
    c = np.array([np.dot(a[max(0, -L) : a.size - max(0, L)], M[max(0, L) : M.size - max(0, -L)]) for L in lags])
    i = int(np.argmax(c))
    off = 0.0
    if 0 < i < c.size - 1:
        c0, c1, c2 = c[i - 1], c[i], c[i + 1]
        den = c0 - 2.0 * c1 + c2
        off = 0.5 * (c0 - c2) / den if den != 0 else 0.0
    return float((lags[i] + off) * dt)


def _row(run) -> dict:
    from asc_sizing.drive.control import feedforward_gain
    from asc_sizing.drive.summary import summarize

    s = summarize(run)
    row = {key: s[key] for key, _ in ROW_KEYS}
    row["feedforward_gain"] = float(f"{feedforward_gain(run.cfg, run.drive)[0]:.6g}")
    lag = active_moment_lag(run)
    row["moment_lag_ms"] = None if lag is None else float(f"{lag * 1e3:.4g}")
    return row


def with_drive(cfg):
    """``cfg`` with its ``drive`` section written out (the documented defaults where it has none),
    so that a ``drive.*`` path can be set."""
    from asc_sizing.drive.simulate import drive_spec

    return cfg if cfg.drive is not None else cfg.model_copy(update={"drive": drive_spec(cfg)})


def spec_value(cfg, path: str) -> float | None:
    """The value in effect at ``path`` (the derived feed-forward gain where the spec says auto)."""
    from asc_sizing.drive.control import feedforward_gain
    from asc_sizing.drive.simulate import drive_spec
    from asc_sizing.drive.vehicle import roll_inertia_cg
    from asc_sizing.schema.paths import PathError, get_value

    if path == "drive.feedforward_gain":
        return feedforward_gain(cfg, drive_spec(cfg))[0]
    if path == "drive.roll_inertia_cg":
        return roll_inertia_cg(cfg, drive_spec(cfg))[0]
    try:
        return get_value(with_drive(cfg), path)
    except PathError:
        return None


def variant(cfg, path: str, value: float):
    """The validated spec with ``path`` set to ``value`` [SI] (PathError when it does not validate)."""
    from asc_sizing.schema.paths import apply

    return apply(with_drive(cfg), {path: value})


def sweep_steps(cfg, path: str, lo: float, hi: float, points: int, inputs: Callable, passive: bool) -> int:
    """Control steps of the whole sweep, estimated before it starts: the longer of the inputs at
    the two ends of the range, times the runs (the points, and the passive reference)."""
    from asc_sizing.drive.simulate import drive_spec

    n = 0
    for x in (lo, hi):
        c = variant(cfg, path, x)
        n = max(n, inputs(c, drive_spec(c)).n_steps)
    return n * (points + (0 if passive else 1))


SWEEP_BATCH_STEPS = 1 << 22  # control steps of the points driven together (their inputs and records held at once)


def run_sweep(
    cfg,
    path: str,
    unit: str,
    lo: float,
    hi: float,
    points: int,
    inputs: Callable,
    passive: bool = False,
    reduction: bool = True,
    compiled: bool | None = None,
    config_path: str = "",
    progress=None,
) -> DriveSweep:
    """Drive ``inputs(cfg, drive)`` once per value of ``path`` on ``points`` values from ``lo`` to
    ``hi`` [SI] (ends included), and once passive on the base spec's inputs.

    The points (and the passive reference) run as scenarios of one batch of the kernel
    (:func:`asc_sizing.drive.batch.run`), in groups of up to :data:`SWEEP_BATCH_STEPS` control
    steps; consecutive points whose inputs are equal share them.

    Parameters
    ----------
    cfg : Config
        Validated spec with both actuators.
    path, unit : str
        Dotted spec path and its SI unit.
    lo, hi : float
        Range [SI].
    points : int
        Grid points, at least 2.
    inputs : callable
        ``inputs(cfg, drive) -> DriveInputs``: the manoeuvre, road mix or log of a spec.
    passive, reduction, compiled : bool
        As in :func:`asc_sizing.drive.simulate.run_drive`.
    config_path : str
        The spec as shown.
    progress : callable, optional
        ``progress(runs_done, runs)`` after each group of runs.

    Returns
    -------
    DriveSweep
    """
    from asc_sizing import progress as _progress
    from asc_sizing.drive import batch
    from asc_sizing.drive.simulate import choose_compiled, collect, drive_spec, prepare, record_step, scenario

    values = tuple(float(x) for x in np.linspace(lo, hi, points))
    runs = [(variant(cfg, path, x), passive) for x in values]
    if not passive:
        runs.append((with_drive(cfg), True))
    channels = (kernel.REC_PHI, kernel.REC_TH0, kernel.REC_TH1)  # the rows' figures and the moment lag
    rows: list[dict] = []
    group: list = []
    last = [None]  # the inputs of the previous run, shared when the next one's are equal
    use = None
    bar = [None, 0]  # the progress task (begun with the first point's length), scenario-steps done

    def make(c):
        inp = inputs(c, drive_spec(c))
        if last[0] is not None and _same_inputs(inp, last[0]):
            return last[0]
        last[0] = inp
        return inp

    def flush():
        preps = [prepare(c, inp, use) for c, _, inp in group]
        scens = [scenario(inp, pr, p, reduction or p, record_step(inp)) for (_, p, inp), pr in zip(group, preps)]
        by_ns: dict[int, list[int]] = {}
        for j, sc in enumerate(scens):
            by_ns.setdefault(sc.n_state, []).append(j)
        outs: list = [None] * len(scens)
        for idx in by_ns.values():
            part = [scens[j] for j in idx]

            def advanced(k, part=part):
                bar[0].to(bar[1] + sum(min(k, sc.n_steps) for sc in part))

            for j, o in zip(idx, batch.run(part, use, channels, progress=advanced)):
                outs[j] = o
            bar[1] += batch.steps_of(part)
        for (c, p, inp), pr, o in zip(group, preps, outs):
            rows.append(_row(collect(c, inp, pr, p, reduction or p, record_step(inp), o, channels)))
        group.clear()
        if progress is not None:
            progress(len(rows), len(runs))

    steps = 0
    name = ""
    try:
        for c, p in runs:
            inp = make(c)
            if use is None:  # the path of the whole sweep, from its first point's length
                use = choose_compiled(compiled, inp.n_steps * len(runs), "asc drive --vary")
                where = "" if use else ", Python reference kernel"
                label = f"sweep of {path}: {len(runs)} drives of {inp.name}{where}"
                bar[0] = _progress.task(label, inp.n_steps * len(runs))
            if group and steps + inp.n_steps > SWEEP_BATCH_STEPS:
                flush()
                steps = 0
            group.append((c, p, inp))
            steps += inp.n_steps
            name = name or inp.name
        flush()
    finally:
        if bar[0] is not None:
            bar[0].close()
    mode = "passive" if passive else ("active" if reduction else "active, no reduction")
    return DriveSweep(
        path=path,
        unit=unit,
        manoeuvre=name,
        mode=mode,
        values=values,
        rows=tuple(rows[:points]),
        passive=None if passive else rows[points],
        spec_value=spec_value(cfg, path),
        config_path=config_path,
    )


def _same_inputs(a, b) -> bool:
    """Whether two drives' inputs are equal (their arrays and settings)."""
    if a is b:
        return True
    if (a.name, a.dt, a.segments, a.lateral_acceleration_at, a.n_steps) != (
        b.name,
        b.dt,
        b.segments,
        b.lateral_acceleration_at,
        b.n_steps,
    ):
        return False
    pairs = ((a.a_y, b.a_y), (a.segment, b.segment), (a.speed, b.speed), (a.steering, b.steering))
    for x, y in pairs:
        if (x is None) != (y is None) or (x is not None and not np.array_equal(x, y)):
            return False
    return a.meta == b.meta


def sweep_csv(s: DriveSweep) -> str:
    """The sweep's rows as CSV: the value, the figures with their units, and the passive row."""
    cols = [(s.path, s.unit), ("feedforward_gain", "-"), *ROW_KEYS, ("moment_lag_ms", "ms")]
    lines = [",".join(f"{k} [{u}]" for k, u in cols)]

    def cell(v):
        return "" if v is None else f"{v:.7g}"

    for x, r in zip(s.values, s.rows):
        lines.append(",".join([cell(x)] + [cell(r[k]) for k, _ in cols[1:]]))
    if s.passive is not None:
        lines.append(",".join(["passive"] + [cell(s.passive[k]) for k, _ in cols[1:]]))
    return "\n".join(lines) + "\n"
