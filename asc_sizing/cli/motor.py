"""``asc motor``: slot/pole candidates, selection, rotor inertia and magnet-arc study of an actuator's motor."""

from __future__ import annotations

import hashlib
from pathlib import Path

import typer

from asc_sizing.cli.app import app
from asc_sizing.cli.common import (
    EXIT_FAIL,
    EXIT_PASS,
    FORMAT_HELP,
    Axle,
    emit,
    load_spec,
    output_format,
    spec_axle,
    usage_error,
)
from asc_sizing.cli.params import input_argument, output_option
from asc_sizing.cli.plot import DPI_OPTION, PLOT_SUFFIXES, check_plot_path, plot_errors
from asc_sizing.output import format_enum

MotorFormat = format_enum("motor", "MotorFormat")


@app.command("motor")
def motor(
    config: Path = input_argument(
        "spec",
        "Spec YAML ('-': standard input). Omitted: the paper's reference vehicle shipped with the tool.",
        stdin=True,
    ),
    axle: Axle = typer.Option(
        None, "--axle", help="Which actuator's motor. Default: front, or the spec's only actuator.", show_default=False
    ),
    poles: int = typer.Option(
        None, "--poles", help="Magnet poles of the magnet-arc study. Default: the spec motor's 2 x pole_pairs."
    ),
    fmt: MotorFormat = typer.Option(None, "--format", "-f", help=FORMAT_HELP, show_default=False),
    output: Path = output_option("-o", "--output", help="Write to FILE instead of stdout (only on success)."),
    plot: Path = output_option(
        "--plot",
        help="Also draw Figs. 12 and 13 into FILE (.png, .svg or .pdf; needs matplotlib).",
        kind="plot",
        suffixes=PLOT_SUFFIXES,
    ),
    dpi: float = DPI_OPTION,
) -> None:
    """Size the N_s = 1.5 P motor candidates, select the smallest core that fits, and study magnet
    arc against cogging torque (exit 0 a candidate fits, 1 none fits, 2 bad input, 3 internal error)."""
    from asc_sizing.schema.motor_design import MAX_POLES

    if poles is not None and (poles < 4 or poles % 2 or poles > MAX_POLES):
        usage_error(f"--poles must be an even number from 4 to {MAX_POLES}, got {poles}")
    check_plot_path(plot)
    fmt = output_format("motor", fmt, output, [config])
    from asc_sizing.motor.study import motor_study
    from asc_sizing.sheet.build import torque_requirement

    cfg, path, raw = load_spec(config)
    axle = Axle(spec_axle(cfg, axle, path, raw))
    T_a = torque_requirement(cfg, axle.value).value  # the engine's torque row: no transient model
    study = motor_study(
        cfg, axle.value, T_a, config_path=path, config_sha256=hashlib.sha256(raw).hexdigest(), study_poles=poles
    )
    if plot is not None:
        from asc_sizing.output.figures import Stamp, motor_figure, save_figure

        with plot_errors():
            save_figure(motor_figure(study, Stamp.of(path, raw, axle.value)).draw(), plot, dpi=dpi)
    emit("motor", study, fmt, output)
    raise typer.Exit(EXIT_PASS if study.passed else EXIT_FAIL)
