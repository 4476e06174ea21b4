"""``asc check``: bench data (Table 4 summaries, recorded traces) against the requirement sheet."""

from __future__ import annotations

from enum import Enum
from pathlib import Path

import typer

from asc_sizing.cli.app import app
from asc_sizing.cli.common import (
    EXIT_FAIL,
    EXIT_PASS,
    FORMAT_HELP,
    Axle,
    emit,
    input_error,
    output_format,
    usage_error,
)
from asc_sizing.cli.params import input_argument, input_option, output_option, quantity
from asc_sizing.cli.plot import DPI_OPTION, PLOT_SUFFIXES, check_plot_path, save_items
from asc_sizing.output import format_enum
from asc_sizing.schema.loader import InputError


class DecimalMark(str, Enum):
    point = "."
    comma = ","


CheckFormat = format_enum("check", "CheckFormat")


def trace_defaults(test, actuator, step_voltage, current_limit, frequency, amplitude) -> dict[str, str]:
    """Trace conditions given on the command line, as text for the readers."""
    given = {
        "test": test,
        "actuator": actuator,
        "step_voltage": step_voltage,
        "current_limit": current_limit,
        "frequency": frequency,
        "amplitude": amplitude,
    }
    return {k: v for k, v in given.items() if v is not None}


TEST_HELP = "Test kind of traces that do not state it."


class TestKind(str, Enum):
    """The ``--test`` choices: the test kinds of bench traces (:data:`asc_sizing.bench.channels.TESTS`)."""

    voltage_step = "voltage_step"
    current_limit = "current_limit"
    stiffness = "stiffness"
    sine = "sine"


@app.command("check")
def check(
    bench: list[Path] = input_argument(
        "bench",
        "Bench files or directories: Table 4 style summaries and/or recorded traces (CSV, MDF4, Parquet).",
        required=True,
        directories=True,
    ),
    config: Path = input_option(
        "spec",
        "--config",
        "-c",
        help="Spec YAML ('-': standard input). Omitted: the embedded reference vehicle.",
        stdin=True,
    ),
    fmt: CheckFormat = typer.Option(None, "--format", "-f", help=FORMAT_HELP, show_default=False),
    output: Path = output_option("-o", "--output", help="Write to FILE instead of stdout."),
    strict: bool = typer.Option(False, "--strict", help="A requirement without bench evidence fails."),
    test: TestKind = typer.Option(None, "--test", help=TEST_HELP),
    actuator: Axle = typer.Option(
        None, "--actuator", help="Actuator of files that do not state it (a file that states another is an error)."
    ),
    step_voltage: str = quantity(
        None,
        "--step-voltage",
        unit="V",
        help="Step voltage of voltage_step traces, e.g. '17 V'",
        metavar="VOLTAGE",
        text=True,
    ),
    current_limit: str = quantity(
        None,
        "--current-limit",
        unit="A",
        help="Current limit of current_limit traces, e.g. '40 A'",
        metavar="CURRENT",
        text=True,
    ),
    frequency: str = quantity(
        None,
        "--frequency",
        unit="Hz",
        help="Frequency of single-frequency sine traces, e.g. '2 Hz'",
        metavar="FREQUENCY",
        text=True,
    ),
    amplitude: str = quantity(
        None,
        "--amplitude",
        unit="N*m",
        help="Commanded amplitude of sine traces, e.g. '130 N*m'",
        metavar="TORQUE",
        text=True,
    ),
    profile: Path = input_option(
        "profile",
        "--profile",
        "-p",
        help="Channel map (YAML) of a rig export whose names are not the documented ones.",
    ),
    decimal: DecimalMark = typer.Option(None, "--decimal", help="Decimal mark of CSV numbers (default: detected)."),
    model: bool = typer.Option(
        True, "--model/--no-model", help="Identify tau_b, eta_p (and R, K_e) and compare the transient model."
    ),
    no_cache: bool = typer.Option(
        False, "--no-cache", help="Compute the sheet even when the cache holds it for this spec and tool version."
    ),
    plot: Path = output_option(
        "--plot",
        help="Also draw each recorded trace beside the model into FILE (.png, .svg or .pdf).",
        kind="plot",
        suffixes=PLOT_SUFFIXES,
    ),
    dpi: float = DPI_OPTION,
) -> None:
    """Compare bench data with the effective requirements of the sheet.

    Exit 0 pass, 1 fail, 2 bad input, 3 internal error.
    """
    fmt = output_format("check", fmt, output, [config, *bench])
    from asc_sizing.bench.channels import TESTS
    from asc_sizing.bench.check import load_bench
    from asc_sizing.schema.loader import load_config
    from asc_sizing.sheet.check import run_check

    check_plot_path(plot)
    test = None if test is None else test.value
    if test is not None and test not in TESTS:  # the choices follow the readers' test kinds
        usage_error(f"--test must be one of {', '.join(TESTS)}, got {test!r}")
    axle = actuator.value if actuator is not None else None
    defaults = trace_defaults(test, axle, step_voltage, current_limit, frequency, amplitude)
    try:
        cfg, path, raw = load_config(config)
        if profile is not None:
            from asc_sizing.schema.loader import load_profile

            channel_map = load_profile(profile)
        else:
            channel_map = cfg.bench_profile
        data = load_bench(bench, defaults, channel_map, decimal.value if decimal else None, cfg.axles)
    except InputError as err:
        input_error(err)
    from asc_sizing import progress

    with progress.task("asc check: the sheet, the bench records" + (" and the identification" if model else "")):
        report = run_check(cfg, path, raw, data, strict=strict, model=model, use_cache=not no_cache)
    if plot is not None:
        from asc_sizing.output.figures import Stamp, bench_figures

        items = bench_figures(report, data, cfg, Stamp.of(path, raw, " + ".join(cfg.axles)))
        if not items:
            usage_error("--plot: the bench files hold no recorded trace to draw (summaries only)")
        save_items(items, plot, dpi=dpi)
    emit("check", report, fmt, output)
    raise typer.Exit(EXIT_PASS if report.passed else EXIT_FAIL)
