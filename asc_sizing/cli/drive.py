"""``asc drive``: the vehicle in the loop on a manoeuvre, the road mix or a drive log (Figs. 20-24)."""

from __future__ import annotations

from enum import Enum
from pathlib import Path

import typer

from asc_sizing import progress
from asc_sizing.cli.app import app
from asc_sizing.cli.common import EXIT_PASS, emit, input_error, usage_error, write_output
from asc_sizing.cli.params import input_argument, input_option, output_option, quantity
from asc_sizing.cli.plot import DPI_OPTION, PLOT_SUFFIXES, check_plot_path, plot_errors, save_items
from asc_sizing.output import format_enum
from asc_sizing.schema.loader import InputError

DriveFormat = format_enum("drive", "DriveFormat")
MAX_SPEED = 400 / 3.6  # [m/s] the fastest --speed taken (400 km/h)
MAX_STEPS = 10_000_000  # control steps of one drive (2.8 h at 1 kHz) unless --max-steps says otherwise
MAX_SWEEP_STEPS = 50_000_000  # control steps of an --vary sweep (all its drives) unless --max-steps says otherwise


class Manoeuvre(str, Enum):
    iso3888_1 = "iso3888-1"
    iso4138 = "iso4138"
    iso7401 = "iso7401"
    roads = "roads"


@app.command("drive")
def drive(
    log: Path = input_argument(
        "log",
        "Drive log CSV: 'time [s]', 'lateral_acceleration [m/s^2]', optional 'speed [km/h]', 'steering_angle [deg]'.",
    ),
    config: Path = input_option(
        "spec",
        "--config",
        "-c",
        help="Spec YAML ('-': standard input). Omitted: the embedded reference vehicle.",
        stdin=True,
    ),
    manoeuvre: Manoeuvre = typer.Option(None, "--manoeuvre", "-m", help="Built-in manoeuvre (instead of a log)."),
    speed: float = quantity(
        None,
        "--speed",
        unit="km/h",
        help="iso3888-1 / iso7401: speed, e.g. 60 or '60 km/h' (at most 400 km/h)",
        high=MAX_SPEED,
        metavar="SPEED",
    ),
    passive: bool = typer.Option(False, "--passive", help="Actuators held: normal stabilizers."),
    no_reduction: bool = typer.Option(False, "--no-reduction", help="Holding-current reduction off."),
    fmt: DriveFormat = typer.Option(DriveFormat.table, "--format", "-f", help="Summary format."),
    output: Path = output_option(
        "-o", "--output", help="Write the time series as CSV to FILE.", kind="csv", suffixes=(".csv",)
    ),
    python: bool = typer.Option(
        False, "--python", help="Run the Python reference kernel even where numba is installed."
    ),
    vary: str = typer.Option(
        None,
        "--vary",
        help="PATH=LO:HI: drive once per value of a numeric spec path (quantities or SI numbers), e.g. "
        "drive.feedforward_gain=0:1; -o then writes the table as CSV.",
    ),
    points: int = typer.Option(11, "--points", help="--vary: values from LO to HI, ends included."),
    max_steps: int = typer.Option(
        None,
        "--max-steps",
        min=1,
        metavar="N",
        show_default=False,
        help=f"Refuse a run of more control steps than N, estimated before it starts (default {MAX_STEPS:,} "
        f"for one drive; with --vary all the sweep's drives together, default {MAX_SWEEP_STEPS:,}).",
    ),
    plot: Path = output_option(
        "--plot",
        help="Also draw Fig. 22 (roll against a_y, this run and the same drive with the other stabilizers), "
        "Fig. 23 (current and power, holding phases) and, on the road mix, Fig. 24 into FILE (.png, .svg, .pdf); "
        "with --vary, roll at target and hysteresis against the value.",
        kind="plot",
        suffixes=PLOT_SUFFIXES,
    ),
    dpi: float = DPI_OPTION,
) -> None:
    """Drive the vehicle with both actuators in the loop; print the roll and energy summary.

    Exit 0 when the run completes, 2 on bad input or usage.
    """
    if vary is not None and not 2 <= points <= 101:
        usage_error(f"--points must lie in 2..101, got {points}")
    check_plot_path(plot)
    if (log is None) == (manoeuvre is None):
        usage_error("give either a drive LOG or --manoeuvre (iso3888-1, iso4138, iso7401, roads)")
    if speed is not None:
        if manoeuvre not in (Manoeuvre.iso3888_1, Manoeuvre.iso7401):
            usage_error("--speed applies to --manoeuvre iso3888-1 and iso7401 only")
    if output is not None and str(output) == "-":
        usage_error("-o needs a file name (the summary goes to stdout)")

    from asc_sizing.schema.loader import load_config

    umbrella = progress.task("asc drive: inputs, the vehicle in the loop and the summary")
    try:
        cfg, _path, _raw = load_config(config)
    except InputError as err:
        input_error(err)
    if len(cfg.axles) < 2:
        from asc_sizing.schema.loader import spec_error

        why = f"asc drive needs both actuators (the vehicle-in-the-loop model); the spec has only {cfg.axles[0]}"
        input_error(spec_error([("actuators", why)], _raw, _path))

    from asc_sizing.drive import batch, kernel, simulate, summary
    from asc_sizing.io.work import Estimate, bound

    cap = max_steps if max_steps is not None else (MAX_SWEEP_STEPS if vary is not None else MAX_STEPS)
    estimated_compiled = False if python else kernel.numba_available()
    what = f"the drive of {log}" if log is not None else f"the {manoeuvre.value} drive"
    runs = 2 if plot is not None and vary is None else 1  # --plot: the same drive with the other stabilizers too

    def limit(steps: int, bytes_per_step: float, unit: str) -> None:
        """Refuse a drive above the cap of steps or memory before its inputs are made."""
        steps *= runs if unit == "control steps" else 1
        per_step = batch.COMPILED_STEP_SECONDS if estimated_compiled else batch.PYTHON_STEP_SECONDS
        per_step = per_step if unit == "control steps" else None
        est = Estimate(what, steps, unit, steps * bytes_per_step, None if per_step is None else steps * per_step)
        fix = "shorten the log" if log is not None else "shorten the manoeuvre in the spec's drive section"
        bound(est, cap, fix=fix)

    def make_inputs(c, spec):
        """The drive's inputs for spec ``c`` with its drive section ``spec``, judged by ``limit``."""
        from asc_sizing.drive import manoeuvres, roads

        if log is not None:
            from asc_sizing.drive.inputs import read_log

            return read_log(log, spec.control_dt, spec.log_lateral_acceleration_at, limit)
        if manoeuvre is Manoeuvre.roads:
            return roads.road_mix(c, spec, limit)
        if manoeuvre is Manoeuvre.iso3888_1:
            return manoeuvres.iso3888(c, spec, speed, limit)
        if manoeuvre is Manoeuvre.iso7401:
            if speed is not None:
                spec = spec.model_copy(update={"manoeuvres": spec.manoeuvres.model_copy(update={"step_speed": speed})})
            return manoeuvres.iso7401(c, spec, limit)
        return manoeuvres.iso4138(c, spec, limit)

    if vary is not None:
        with umbrella:
            _sweep(
                cfg,
                _path,
                _raw,
                vary,
                points,
                cap,
                make_inputs,
                passive,
                no_reduction,
                python,
                fmt,
                output,
                plot,
                dpi,
            )
    spec = simulate.drive_spec(cfg)
    try:
        inputs = make_inputs(cfg, spec)
    except InputError as err:
        input_error(err)
    compiled = False if python else None  # None: a long drive without numba says so once (prepare)
    step = simulate.record_step(inputs)
    try:
        prepared = simulate.prepare(cfg, inputs, compiled)
        run = simulate.run_drive(
            cfg, inputs, passive=passive, reduction=not no_reduction, rec_every=step, prepared=prepared
        )
        other = None
        if plot is not None:  # Fig. 22 compares with the same drive on the other stabilizers
            other = simulate.run_drive(cfg, inputs, passive=not passive, rec_every=step, prepared=prepared)
    except ValueError as exc:
        usage_error(str(exc))
    result = summary.summarize(run)
    umbrella.close()
    if plot is not None:
        _plot(cfg, _path, _raw, run, other, plot, dpi)
    if output is not None:
        write_output(summary.series_csv(run), output)
    emit("drive", result, fmt, None)
    raise typer.Exit(EXIT_PASS)


def _sweep(cfg, path, raw, vary, points, max_steps, make_inputs, passive, no_reduction, python, fmt, output, plot, dpi):
    """``--vary``: the sweep of :func:`asc_sizing.drive.sweep.run_sweep`, estimated before it starts."""
    from asc_sizing.drive import sweep
    from asc_sizing.schema.paths import PathError, parse_range

    try:
        ref, lo, hi = parse_range(cfg, vary)
        steps = sweep.sweep_steps(cfg, ref.path, lo, hi, points, make_inputs, passive)
    except PathError as exc:
        usage_error(str(exc))
    except InputError as err:
        input_error(err)
    from asc_sizing.io.work import Estimate, bound

    runs = f"{points} points" + ("" if passive else " and the passive reference")
    bound(Estimate(f"the sweep of {vary} ({runs})", steps, "control steps"), max_steps, fix="use fewer --points")
    try:
        result = sweep.run_sweep(
            cfg,
            ref.path,
            ref.unit,
            lo,
            hi,
            points,
            make_inputs,
            passive=passive,
            reduction=not no_reduction,
            compiled=False if python else None,
            config_path=path,
        )
    except (PathError, ValueError) as exc:
        usage_error(str(exc))
    if plot is not None:
        from asc_sizing.constants import DEG_PER_RAD
        from asc_sizing.drive.simulate import drive_spec
        from asc_sizing.output.figures import Stamp
        from asc_sizing.output.figures.drive_sweep import save_sweep_plot

        tol = drive_spec(cfg).checks.roll_target_tolerance * DEG_PER_RAD
        with plot_errors():
            save_sweep_plot(
                result, plot, Stamp.of(path, raw, "both axles"), (cfg.targets.roll_angle * DEG_PER_RAD, tol), dpi=dpi
            )
    if output is not None:
        write_output(sweep.sweep_csv(result), output)
    emit("drive_sweep", result, fmt, None)
    raise typer.Exit(EXIT_PASS)


def _plot(cfg, path: str, raw: bytes, run, other, plot: Path, dpi: float) -> None:
    """Figs. 22, 23 (and 24 on a road mix) of ``run`` into ``plot``; ``other``: the same drive
    with the other stabilizers (active or passive), for Fig. 22."""
    from asc_sizing.drive.summary import DriveResult
    from asc_sizing.engine.curves import roll_curves
    from asc_sizing.output.figures import Stamp, drive_figures

    this, that = DriveResult.of(run), DriveResult.of(other)
    lissajous = (that, this) if run.passive else (this, that)
    road = this if this.summary.get("roads") else None
    items = drive_figures(lissajous, (this,), road, roll_curves(cfg), Stamp.of(path, raw, "vehicle"))
    save_items(items, plot, dpi=dpi)
