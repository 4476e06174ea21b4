"""Figures of results as named items with their captions (what ``asc figures`` writes and
``asc report`` embeds), and the drawing and encoding of groups of them, in parallel.

Each builder takes finished results (the sizing curves, a motor study, the model runs, a bench
check) and returns :class:`FigureItem` objects; nothing here computes a result. The drawing
lives in the figure modules."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import numpy as np

from asc_sizing.constants import DEG_PER_RAD, RAD_PER_DEG
from asc_sizing.output.figures._backend import Stamp


@dataclass(frozen=True)
class FigureItem:
    """A figure ready to draw: file stem (``fig04-target-roll``), the paper's figure, a caption,
    its size [in] and ``draw(parent=None)``, which returns the matplotlib Figure (or draws into
    the subfigure ``parent``)."""

    name: str
    paper: str
    caption: str
    size: tuple[float, float]
    draw: Callable


def sizing_figures(roll, axles: tuple, jerk, stamp: Stamp, fig7_axles: tuple | None = None) -> list[FigureItem]:
    """Figs. 4, 7, 8 and 10 of the sizing curves: the target roll curve ``roll``
    (:class:`~asc_sizing.engine.curves.RollCurves`), the torque curves of each actuator ``axles``
    for the spec's beta table (:class:`~asc_sizing.engine.curves.AxleTorqueCurves`, Fig. 8) and
    ``fig7_axles`` for the betas of Fig. 7 (default ``axles``), and the jerk relation ``jerk``
    (:class:`~asc_sizing.engine.curves.JerkCurve`)."""
    from asc_sizing.output.figures import sizing

    fig7_axles = axles if fig7_axles is None else fig7_axles
    betas = ", ".join(f"{b:.3g}" for b in fig7_axles[0].beta)
    both = stamp.for_axle(" + ".join(t.axle for t in axles))
    return [
        FigureItem(
            "fig04-target-roll",
            "Fig. 4",
            "Target roll angle against lateral acceleration (Fig. 4), the passive vehicle's roll, the blend "
            "zone and the end of the control range.",
            sizing.FIG04_SIZE,
            partial(sizing.fig04_target_roll, roll, both),
        ),
        FigureItem(
            "fig07-actuator-torques",
            "Fig. 7",
            f"Active torque m_a (Eqs. 12-13), passive + active torque T_a (Eq. 15) and total roll moment m_φ "
            f"(Eq. 14) at the actuator for β = {betas} (Fig. 7: the paper draws β = 0.52, the roll-stiffness "
            "distribution), with the holding limit of Eq. (19) at the vehicle limit.",
            sizing.torque_size(len(fig7_axles), sizing.fig07_legend_rows(fig7_axles[0].beta.size)),
            partial(sizing.fig07_actuator_torques, fig7_axles, both),
        ),
        FigureItem(
            "fig08-active-torque",
            "Fig. 8",
            "Active torque for each load-transfer share β (Fig. 8) and the torque requirement point.",
            sizing.torque_size(len(axles), 1),
            partial(sizing.fig08_active_torque, axles, both),
        ),
        FigureItem(
            "fig10-jerk",
            "Fig. 10",
            "Lateral jerk against steering rate (Fig. 10) and the design point of the torque-rate requirement.",
            sizing.FIG10_SIZE,
            partial(sizing.fig10_jerk, jerk, both),
        ),
    ]


def model_figures(runs, requirement, stamp: Stamp, bench_points=()) -> list[FigureItem]:
    """Figs. 15, 16 and 21 of one actuator's model runs (:class:`~asc_sizing.report.runs.ModelRuns`)
    with the sheet's torque-rate ``requirement`` (:class:`~asc_sizing.output.figures.model.RateRequirement`)
    and the measured sine points of the bench, if any."""
    from asc_sizing.output.figures import model

    a = runs.axle
    st = stamp.for_axle(a)
    V_test = requirement.voltage
    return [
        FigureItem(
            f"fig15-torque-rate-{a}",
            "Fig. 15",
            f"Output torque after voltage steps and the largest torque rate against voltage, {a} actuator, "
            f"transient model (Fig. 15); requirement line at the test voltage {V_test:g} V.",
            model.FIG15_SIZE,
            partial(model.fig15_step, runs.step, requirement, st),
        ),
        FigureItem(
            f"fig16-frequency-response-{a}",
            "Fig. 16",
            f"Gain and phase lag against frequency, {a} actuator, transient model (Fig. 16); the 45° lag line "
            "and its frequency" + (", bench points." if bench_points else "."),
            model.FIG16_SIZE,
            partial(model.fig16_response, runs.sweep, tuple(bench_points), st),
        ),
        FigureItem(
            f"fig21-current-reduction-{a}",
            "Fig. 21",
            f"Motor current and output angle without and with the holding-current reduction, {a} actuator, "
            "transient model (Fig. 21); target angle and dead band drawn, the hold window shaded.",
            model.FIG21_SIZE,
            partial(model.fig21_hold, runs.hold, runs.target_angle, runs.dead_band, st),
        ),
    ]


def motor_figure(study, stamp: Stamp) -> FigureItem:
    """Figs. 12 and 13 of one actuator's motor study (:class:`~asc_sizing.motor.study.MotorStudy`)."""
    from asc_sizing.output.figures.motor import FIG12_13_SIZE, fig12_13_motor

    axle = study.axle
    return FigureItem(
        f"fig12-13-motor-{axle}",
        "Figs. 12-13",
        f"Stator core diameter against slot number (Fig. 12) and peak cogging torque against magnet arc "
        f"(Fig. 13), {axle} actuator; the selected and the spec motor's slot/pole combination marked.",
        FIG12_13_SIZE,
        partial(fig12_13_motor, study, stamp.for_axle(axle)),
    )


def drive_figures(roll_runs, current_runs, road_mix, target, stamp: Stamp) -> list[FigureItem]:
    """Figs. 22, 23 and 24 of the vehicle in the loop.

    Parameters
    ----------
    roll_runs : tuple of DriveResult
        The runs of Fig. 22 (active, passive) on one manoeuvre.
    current_runs : tuple of DriveResult
        The run of Fig. 23 and, optionally, the same drive without the holding-current reduction.
    road_mix : DriveResult or None
        The road mix of Fig. 24 (left out when None).
    target : RollCurves
        The target roll curve (:func:`asc_sizing.engine.curves.roll_curves`).
    stamp : Stamp
    """
    from asc_sizing.output.figures import drive
    from asc_sizing.output.figures.drive import manoeuvre_name

    st = stamp.for_axle("vehicle, front + rear")
    items = []
    if roll_runs:
        name = manoeuvre_name(roll_runs[0].series.name)
        modes = " and ".join(r.summary["mode"] for r in roll_runs)
        items.append(
            FigureItem(
                "fig22-roll-lateral-acceleration",
                "Fig. 22",
                f"Roll angle against lateral acceleration on {name} ({modes}), vehicle in the loop (Fig. 22); "
                "the target roll curve of Fig. 4 dotted, its target point marked; hysteresis and roll at the target "
                "in the legend.",
                drive.FIG22_SIZE,
                partial(drive.fig22_roll, tuple(roll_runs), target, st),
            )
        )
    if current_runs:
        run, *rest = current_runs
        other = rest[0] if rest else None
        items.append(
            FigureItem(
                "fig23-current-reduction-vehicle",
                "Fig. 23",
                f"Motor current and electrical power of each actuator on {manoeuvre_name(run.series.name)}, "
                "vehicle in the loop "
                "(Fig. 23); shaded where the hold logic held the current"
                + ("; the same drive without the current reduction for comparison." if other else "."),
                drive.FIG23_SIZE,
                partial(drive.fig23_current_power, run, st, other),
            )
        )
    if road_mix is not None and road_mix.summary.get("roads"):
        items.append(
            FigureItem(
                "fig24-power-road-classes",
                "Fig. 24",
                "Mean electrical power of both actuators on each road class of the road mix and over all of it, "
                "vehicle in the loop (Fig. 24), against the power of an equivalent hydraulic system "
                f"({road_mix.summary['hydraulic_baseline_source']}).",
                drive.FIG24_SIZE,
                partial(drive.fig24_energy, road_mix.summary, st),
            )
        )
    return items


def fleet_figures(result, stamp: Stamp) -> list[FigureItem]:
    """Figs. 5, 9 and 10 from fleet drive logs (:class:`~asc_sizing.usage.stats.UsageResult`)."""
    from asc_sizing.output.figures import usage

    n = f"{result.trips} trips, {result.distance_used / 1000:.4g} km"
    return [
        FigureItem(
            "fig05-fleet-lateral-acceleration",
            "Fig. 5",
            f"Distance-weighted frequency of |lateral acceleration| in the fleet logs ({n}) and the quantile "
            "taken as normal use (Fig. 5).",
            usage.FLEET_SIZE,
            partial(usage.figure_5, result, stamp),
        ),
        FigureItem(
            "fig09-fleet-steering-rate",
            "Fig. 9",
            f"Distance-weighted frequency of |steering angular velocity| in the fleet logs ({n}) and the quantile "
            "taken as the design steering rate (Fig. 9).",
            usage.FLEET_SIZE,
            partial(usage.figure_9, result, stamp),
        ),
        FigureItem(
            "fig10-fleet-jerk",
            "Fig. 10",
            "Peak lateral jerk of the steering events in the fleet logs against their peak steering rate, the "
            "least-squares line and its value at the design steering rate (Fig. 10).",
            usage.FLEET_SIZE,
            partial(usage.figure_10, result, stamp),
        ),
    ]


def response_points(check_report, axle: str):
    """Measured sine points of ``axle`` from a bench check report, for Fig. 16."""
    from asc_sizing.output.figures.model import ResponsePoint

    if check_report is None:
        return ()
    out = []
    for rep in check_report.traces:
        if rep.actuator != axle:
            continue
        for pt in rep.sine:
            if pt.usable and pt.lag is not None:
                gain = pt.gain if pt.input_unit == "N*m" else None
                out.append(ResponsePoint(pt.frequency, gain, pt.lag, pt.source))
    return tuple(out)


def trace_overlays(check_report, bench, cfg) -> list:
    """A :class:`~asc_sizing.output.figures.bench.TraceOverlay` for every recorded trace."""
    from asc_sizing.output.figures.bench import TraceOverlay

    comparisons = {}
    for ident in check_report.identification or ():
        for c in ident.comparisons:
            if c.overlay is not None:
                comparisons[c.source] = c
    reports = {r.file: r for r in check_report.traces}
    out = []
    for tr in bench.traces:
        rep = reports.get(tr.file)
        meas = rep.measurements[0] if rep is not None and rep.measurements else None
        fig = _figure_of(meas, rep)
        info = rep.figures if rep is not None else {}
        T = np.asarray(tr.channels["torque"], dtype=float)
        spec = fit = None
        window = line = None
        x = None
        labels = ("model, spec parameters", "model, identified parameters")
        c = comparisons.get(tr.file)
        if c is not None:
            spec, fit = c.overlay.model_spec, c.overlay.model_fit
        if tr.test == "voltage_step" and meas is not None and meas.usable and "t_at" in info:
            w, tc = info["window"], info["t_at"]
            window = (tc - w / 2, tc + w / 2)
            Tc = float(np.interp(tc, tr.t, T))
            line = (meas.value, tc, Tc, 1.5 * w)
        elif tr.test == "current_limit" and "t_at" in info and "window" in info:
            window = (info["t_at"] - info["window"] / 2, info["t_at"] + info["window"] / 2)
        elif tr.test == "stiffness" and tr.has("angle"):
            x = np.asarray(tr.channels["angle"], dtype=float) * DEG_PER_RAD
            k = cfg.actuator(tr.actuator).stiffness.total  # spec [N*m/rad]
            spec = k * (x * RAD_PER_DEG)
            if meas is not None and meas.usable:
                fit = meas.value * (x * RAD_PER_DEG)  # fitted stiffness through the origin
                fit = fit + float(np.mean(T - fit))
                spec = spec + float(np.mean(T - spec))
            labels = ("spec total stiffness", "fitted stiffness")
        out.append(
            TraceOverlay(
                file=Path(tr.file).name,
                test=tr.test,
                actuator=tr.actuator,
                t=np.asarray(tr.t, dtype=float),
                measured=T,
                model_spec=spec,
                model_fit=fit,
                figure=fig,
                window=window,
                line=line,
                x=x,
                command=np.asarray(tr.channels["torque_ref"], dtype=float) if tr.has("torque_ref") else None,
                labels=labels,
            )
        )
    return out


def _figure_of(meas, rep) -> tuple[str, float | None, str]:
    """What a trace gave, for the overlay's title: (id, value, unit), stiffness in N·m/deg."""
    from asc_sizing.bench.types import MEASURED_UNITS

    if meas is None:
        n = sum(1 for pt in rep.sine if pt.usable) if rep is not None else 0
        return ("usable sine segments", float(n), "")
    value, unit = (meas.value if meas.usable else None), MEASURED_UNITS.get(meas.id, "")
    if unit == "N*m/rad" and value is not None:
        value, unit = value * RAD_PER_DEG, "N*m/deg"
    return (meas.id, value, unit.replace("*", "·"))


def bench_figures(check_report, bench, cfg, stamp: Stamp) -> list[FigureItem]:
    """One overlay figure per recorded trace, named ``bench-<slug>`` with one slug per record
    (:func:`asc_sizing.output.escape.unique_slugs`: ``a/run.csv`` and ``b/run.csv`` give
    ``bench-a-run`` and ``bench-b-run``), so that no record's figure replaces another's."""
    from asc_sizing.output.escape import unique_slugs
    from asc_sizing.output.figures.bench import BENCH_SIZE, fig_bench_trace

    items = []
    names = unique_slugs([tr.file for tr in bench.traces])
    for o, stem in zip(trace_overlays(check_report, bench, cfg), names, strict=True):
        what = {
            "voltage_step": "the transient model's step with the spec's and the identified parameters; the "
            "maximum-rate window and its slope marked",
            "current_limit": "the transient model's step with the spec's and the identified parameters; the "
            "plateau window marked",
            "stiffness": "torque against angle with the spec's and the fitted stiffness",
            "sine": "its torque command (the sine fits give the bench points of Fig. 16; the model is "
            "compared there, point by point)",
        }.get(o.test, "")
        items.append(
            FigureItem(
                f"bench-{stem}",
                "Table 4 / Fig. 15-16",
                f"Bench record {o.file} ({o.test}, {o.actuator} actuator) against {what}.",
                BENCH_SIZE,
                partial(fig_bench_trace, o, stamp.for_axle(o.actuator)),
            )
        )
    return items


@dataclass(frozen=True)
class EncodedFigure:
    """A drawn figure as file bytes, with its name, paper figure and caption."""

    name: str
    paper: str
    caption: str
    data: bytes


def _encode_group(fn, args, fmt: str, dpi: float) -> list[EncodedFigure]:
    from asc_sizing.output.figures._backend import close_figure, figure_bytes

    out = []
    for item in fn(*args):
        fig = item.draw()
        out.append(EncodedFigure(item.name, item.paper, item.caption, figure_bytes(fig, fmt, salt=item.name, dpi=dpi)))
        close_figure(fig)
    return out


def _quiet_worker() -> None:
    """A figure worker dies with the command that forked it and says nothing itself: on Linux it
    gets SIGKILL when its parent goes (``prctl(PR_SET_PDEATHSIG)``), and its own stderr goes to
    the null device, so that a killed ``asc report`` leaves no BrokenPipe tracebacks behind.
    A figure that fails still reaches the parent as the exception of its task."""
    import os
    import signal
    import sys

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    if sys.platform.startswith("linux"):
        try:
            import ctypes

            ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # 1: PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass
    try:
        sys.stderr = open(os.devnull, "w")  # noqa: SIM115 - the worker's whole life
    except OSError:
        pass


def _encode_in_worker(fn, args, fmt: str, dpi: float) -> list[EncodedFigure]:
    """:func:`_encode_group` in a forked worker, which reports no progress of its own (the parent
    counts the groups)."""
    from asc_sizing import progress

    with progress.reporting(None):
        return _encode_group(fn, args, fmt, dpi)


def encode_figures(groups, fmt: str, jobs: int | None = None, dpi: float | None = None) -> list[EncodedFigure]:
    """Compute, draw and encode every group's figures as ``fmt`` (at ``dpi``, default
    :data:`~asc_sizing.output.figures._backend.DPI`), in paper order.

    With ``jobs > 1`` (default: up to 2 where the platform forks) the groups run in forked worker
    processes: the motor studies, the model runs and the drawing of independent figures
    overlap. The output does not depend on ``jobs``.
    """
    import multiprocessing
    import os

    from asc_sizing import progress
    from asc_sizing.output.figures._backend import DPI

    dpi = DPI if dpi is None else dpi
    if jobs is None:
        jobs = min(2, os.cpu_count() or 1, len(groups))
    parts = []
    with progress.task(f"figures: {len(groups)} group(s) computed and drawn", len(groups)) as bar:
        if jobs > 1 and "fork" in multiprocessing.get_all_start_methods():
            import gc

            from asc_sizing.output.figures._backend import pyplot

            pyplot()  # import matplotlib once, before forking
            # the workers' garbage collector leaves the inherited objects alone: otherwise each
            # collection writes to every page it visits and the kernel copies them (about 10 % of the CPU)
            gc.collect()
            gc.freeze()
            try:
                with multiprocessing.get_context("fork").Pool(jobs, initializer=_quiet_worker) as pool:
                    work = [(fn, args, fmt, dpi) for fn, args in groups]
                    for part in pool.imap_unordered(_star_encode, work, chunksize=1):
                        parts.append(part)
                        bar.advance()
            finally:
                gc.unfreeze()
        else:
            for fn, args in groups:
                parts.append(_encode_group(fn, args, fmt, dpi))
                bar.advance()
    return paper_order([e for part in parts for e in part])


def _star_encode(job) -> list[EncodedFigure]:
    return _encode_in_worker(*job)


def paper_order(items: list) -> list:
    """Figures in the paper's order, the bench overlays last."""
    return sorted(items, key=lambda it: (it.name.startswith("bench-"), it.name))
