"""``asc figures``: every figure of a spec (and of its bench data and fleet logs), one file per figure."""

from __future__ import annotations

from enum import Enum
from pathlib import Path

import typer

from asc_sizing.cli.app import app
from asc_sizing.cli.common import EXIT_PASS, input_error, usage_error
from asc_sizing.cli.params import input_argument, input_option, output_dir_option
from asc_sizing.cli.plot import DPI_OPTION, plot_errors
from asc_sizing.cli.report import BETA_HELP, check_betas
from asc_sizing.schema.loader import InputError


class FigureFormat(str, Enum):
    svg = "svg"
    png = "png"
    pdf = "pdf"


@app.command("figures")
def figures(
    config: Path = input_argument(
        "spec",
        "Spec YAML ('-': standard input). Omitted: the paper's reference vehicle shipped with the tool.",
        stdin=True,
    ),
    bench: list[Path] = input_option(
        "bench", "--bench", "-b", help="Bench files or directories: adds the overlays.", directories=True
    ),
    output_dir: Path = output_dir_option(
        "--output-dir", "-d", help="Directory to write the figures into (created with its parents)."
    ),
    output: Path = output_dir_option("-o", "--output", help="Deprecated spelling of --output-dir.", hidden=True),
    fmt: FigureFormat = typer.Option(FigureFormat.svg, "--format", "-f", help="File format of every figure."),
    targets: Path = input_option(
        "fragment",
        "--targets",
        help="Targets fragment laid over the spec's targets; its fleet logs add Figs. 5, 9, 10.",
    ),
    fleet: list[Path] = input_option(
        "fleet", "--fleet", help="Fleet drive logs: adds Figs. 5, 9, 10 from data.", directories=True
    ),
    beta: list[float] = typer.Option(None, "--beta", metavar="BETA", help=BETA_HELP),
    dpi: float = DPI_OPTION,
    no_cache: bool = typer.Option(
        False, "--no-cache", help="Compute the sheet even when the cache holds it for this spec and tool version."
    ),
) -> None:
    """Write Figs. 4, 7, 8, 10, 12-13, 15, 16, 21, 22, 23, 24 (with fleet logs 5, 9, 10; with bench
    data the overlays) as files named by figure, e.g. fig04-target-roll.svg (exit 0 written, 2 bad input)."""
    from asc_sizing import progress
    from asc_sizing.io.outputs import OutputDir
    from asc_sizing.report.inputs import load_inputs

    if output is not None:
        if output_dir is not None:
            usage_error("give the directory once: --output-dir DIR (-o is its deprecated spelling)")
        typer.echo("note: `asc figures -o DIR` is deprecated; write `asc figures --output-dir DIR` (-d DIR)", err=True)
        output_dir = output
    if output_dir is None:
        usage_error("asc figures needs --output-dir DIR (-d DIR): the directory to write the figures into")
    target = OutputDir(output_dir, "--output-dir")
    betas = check_betas(beta)
    with progress.task("asc figures: model runs, drives and figures"):
        try:
            inputs = load_inputs(config, bench, model=True, use_cache=not no_cache, targets=targets, fleet_logs=fleet)
        except InputError as err:
            input_error(err)
        with plot_errors():
            from asc_sizing.cli._figures import figure_groups
            from asc_sizing.output.figures import encode_figures

            groups = figure_groups(inputs, fig7_betas=betas)
            encoded = [(f"{e.name}.{fmt.value}", e.data) for e in encode_figures(groups, fmt.value, dpi=dpi)]
    if inputs.fleet is not None and inputs.fleet.result is None:
        typer.echo(f"note: no fleet figures: {inputs.fleet.source}: {inputs.fleet.note}", err=True)
    for path in target.write_all(encoded):
        typer.echo(str(path))
    note = target.replaced_note()
    if note:
        typer.echo(f"note: {note}", err=True)
    raise typer.Exit(EXIT_PASS)
