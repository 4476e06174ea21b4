"""``asc drive``: the vehicle in the loop on a manoeuvre, the road mix or a drive log (Figs. 20-24)."""

from __future__ import annotations

from enum import Enum
from pathlib import Path

import typer

from asc_sizing.cli.app import app
from asc_sizing.cli.common import EXIT_PASS, emit, input_error, usage_error, write_output
from asc_sizing.cli.params import input_argument, input_option, max_steps_option, output_option, quantity
from asc_sizing.output import format_enum
from asc_sizing.schema.loader import InputError

DriveFormat = format_enum("drive", "DriveFormat")
MAX_SPEED = 400 / 3.6  # [m/s] the fastest --speed taken (400 km/h)
MAX_STEPS = 10_000_000  # control steps of one drive (2.8 h at 1 kHz) unless --max-steps says otherwise
SECONDS_PER_STEP = {True: 1e-6, False: 150e-6}  # rough cost of a step, compiled and Python kernel [s]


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
    max_steps: int = max_steps_option(MAX_STEPS, "control steps"),
) -> None:
    """Drive the vehicle with both actuators in the loop; print the roll and energy summary.

    Exit 0 when the run completes, 2 on bad input or usage.
    """
    if (log is None) == (manoeuvre is None):
        usage_error("give either a drive LOG or --manoeuvre (iso3888-1, iso4138, iso7401, roads)")
    if speed is not None:
        if manoeuvre not in (Manoeuvre.iso3888_1, Manoeuvre.iso7401):
            usage_error("--speed applies to --manoeuvre iso3888-1 and iso7401 only")
    if output is not None and str(output) == "-":
        usage_error("-o needs a file name (the summary goes to stdout)")

    from asc_sizing.schema.loader import load_config

    try:
        cfg, _path, _raw = load_config(config)
    except InputError as err:
        input_error(err)
    if len(cfg.axles) < 2:
        from asc_sizing.schema.loader import spec_error

        why = f"asc drive needs both actuators (the vehicle-in-the-loop model); the spec has only {cfg.axles[0]}"
        input_error(spec_error([("actuators", why)], _raw, _path))

    from asc_sizing.drive import kernel, manoeuvres, roads, simulate, summary
    from asc_sizing.io.work import Estimate, bound

    spec = simulate.drive_spec(cfg)
    compiled = False if python else kernel.numba_available()
    what = f"the drive of {log}" if log is not None else f"the {manoeuvre.value} drive"

    def limit(steps: int, bytes_per_step: float, unit: str) -> None:
        per_step = SECONDS_PER_STEP[bool(compiled)] if unit == "control steps" else None
        est = Estimate(what, steps, unit, steps * bytes_per_step, None if per_step is None else steps * per_step)
        fix = "shorten the log" if log is not None else "shorten the manoeuvre in the spec's drive section"
        bound(est, max_steps, fix=fix)

    try:
        if log is not None:
            from asc_sizing.drive.inputs import read_log

            inputs = read_log(log, spec.control_dt, limit)
        elif manoeuvre is Manoeuvre.roads:
            inputs = roads.road_mix(cfg, spec, limit)
        elif manoeuvre is Manoeuvre.iso3888_1:
            inputs = manoeuvres.iso3888(cfg, spec, speed, limit)
        elif manoeuvre is Manoeuvre.iso7401:
            if speed is not None:
                spec = spec.model_copy(update={"manoeuvres": spec.manoeuvres.model_copy(update={"step_speed": speed})})
            inputs = manoeuvres.iso7401(cfg, spec, limit)
        else:
            inputs = manoeuvres.iso4138(cfg, spec, limit)
    except InputError as err:
        input_error(err)
    try:
        run = simulate.run_drive(
            cfg,
            inputs,
            passive=passive,
            reduction=not no_reduction,
            compiled=False if python else None,
            rec_every=simulate.record_step(inputs),
        )
    except ValueError as exc:
        usage_error(str(exc))
    result = summary.summarize(run)
    if output is not None:
        write_output(summary.series_csv(run), output)
    emit("drive", result, fmt, None)
    raise typer.Exit(EXIT_PASS)
