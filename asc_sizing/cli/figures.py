"""``asc figures``: every figure of a spec (and of its bench data and fleet logs), one file per figure."""

from __future__ import annotations

from enum import Enum
from pathlib import Path

import typer

from asc_sizing.cli.app import app
from asc_sizing.cli.common import EXIT_PASS, input_error, usage_error
from asc_sizing.cli.plot import DPI_OPTION, plot_errors
from asc_sizing.cli.report import BETA_HELP, check_betas
from asc_sizing.schema.loader import InputError


class FigureFormat(str, Enum):
    svg = "svg"
    png = "png"
    pdf = "pdf"


@app.command("figures")
def figures(
    config: Path = typer.Argument(
        None, help="Spec YAML. Omitted: the paper's reference vehicle shipped with the tool.", show_default=False
    ),
    bench: list[Path] = typer.Option(None, "--bench", "-b", help="Bench files or directories: adds the overlays."),
    output: Path = typer.Option(..., "-o", "--output", help="Directory to write the figures into (created)."),
    fmt: FigureFormat = typer.Option(FigureFormat.svg, "--format", "-f", help="File format of every figure."),
    targets: Path = typer.Option(
        None, "--targets", help="Targets fragment laid over the spec's targets; its fleet logs add Figs. 5, 9, 10."
    ),
    fleet: list[Path] = typer.Option(None, "--fleet", help="Fleet drive logs: adds Figs. 5, 9, 10 from data."),
    beta: list[float] = typer.Option(None, "--beta", help=BETA_HELP),
    dpi: float = DPI_OPTION,
    no_cache: bool = typer.Option(
        False, "--no-cache", help="Compute the sheet even when the cache holds it for this spec and tool version."
    ),
) -> None:
    """Write Figs. 4, 7, 8, 10, 12-13, 15, 16, 21, 22, 23, 24 (with fleet logs 5, 9, 10; with bench
    data the overlays) as files named by figure, e.g. fig04-target-roll.svg (exit 0 written, 2 bad input)."""
    from asc_sizing import progress
    from asc_sizing.output.figures import write_bytes
    from asc_sizing.report.inputs import load_inputs

    if output.exists() and not output.is_dir():
        usage_error(f"-o {output}: not a directory")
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
    with plot_errors():
        try:
            output.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            usage_error(f"cannot create {output}: {exc.strerror or exc}")
        for name, data in encoded:
            write_bytes(output / name, data)
    for name, _ in encoded:
        typer.echo(str(output / name))
    raise typer.Exit(EXIT_PASS)
