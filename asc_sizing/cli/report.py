"""``asc report``: one self-contained HTML design report of a spec (and its bench data)."""

from __future__ import annotations

import shlex
from pathlib import Path

import typer

from asc_sizing.cli.app import app
from asc_sizing.cli.common import EXIT_FAIL, EXIT_PASS, input_error, source_date_epoch, usage_error, write_output
from asc_sizing.cli.params import input_argument, input_option, output_option
from asc_sizing.cli.plot import DPI_OPTION, plot_errors
from asc_sizing.schema.loader import InputError

BETA_HELP = "Load-transfer share of Fig. 7 (repeatable) [-]. Default: alpha, the roll-stiffness distribution."


def report_date() -> str:
    """UTC now, or ``SOURCE_DATE_EPOCH`` when set (reproducible reports; a malformed one is exit 2)."""
    from datetime import datetime, timezone

    epoch = source_date_epoch()
    when = datetime.fromtimestamp(epoch, timezone.utc) if epoch is not None else datetime.now(timezone.utc)
    return when.strftime("%Y-%m-%d %H:%M UTC")


def check_betas(betas) -> tuple[float, ...] | None:
    """The ``--beta`` values, each in (0, 1); exit 2 otherwise."""
    import math

    for b in betas or ():
        if not (math.isfinite(b) and 0.0 < b < 1.0):
            usage_error(f"--beta takes a load-transfer share between 0 and 1, got {b:g}")
    return tuple(betas) if betas else None


@app.command("report")
def report(
    config: Path = input_argument(
        "spec",
        "Spec YAML ('-': standard input). Omitted: the paper's reference vehicle shipped with the tool.",
        stdin=True,
    ),
    bench: list[Path] = input_option(
        "bench", "--bench", "-b", help="Bench files or directories (verdict, overlays).", directories=True
    ),
    output: Path = output_option(
        "-o",
        "--output",
        help="report.html (or report.pdf: the figure pages).",
        kind="report",
        suffixes=(".html", ".htm", ".pdf"),
        required=True,
    ),
    model: bool = typer.Option(
        True, "--model/--no-model", help="With --bench: identify the gear and overlay the model."
    ),
    targets: Path = input_option(
        "fragment",
        "--targets",
        help="Targets fragment (from `asc usage --targets-out`) laid over the spec's targets; the fleet logs its "
        "provenance names add Figs. 5, 9, 10.",
    ),
    fleet: list[Path] = input_option(
        "fleet",
        "--fleet",
        help="Fleet drive logs (files or directories): their statistics and Figs. 5, 9, 10.",
        directories=True,
    ),
    beta: list[float] = typer.Option(None, "--beta", metavar="BETA", help=BETA_HELP),
    dpi: float = DPI_OPTION,
    no_cache: bool = typer.Option(
        False, "--no-cache", help="Compute the sheet even when the cache holds it for this spec and tool version."
    ),
) -> None:
    """Write a design report: a one-page summary, the sheet, the checks, the bench verdict, every figure,
    the inputs with their spec lines, assumptions and the paper reproduction (exit 0 pass, 1 the sheet or
    the bench fails, 2 bad input)."""
    suffix = output.suffix.lower()
    if suffix not in (".html", ".htm", ".pdf"):
        usage_error(f"-o takes a .html or .pdf file name, got {str(output)!r}")
    date = report_date()  # a malformed SOURCE_DATE_EPOCH is refused before any work
    betas = check_betas(beta)
    from asc_sizing import progress
    from asc_sizing.report.inputs import load_inputs

    command = shlex.join(
        ["asc", "report"]
        + ([str(config)] if config is not None else [])
        + [arg for b in bench or () for arg in ("--bench", str(b))]
        + ([] if model else ["--no-model"])
        + ([] if targets is None else ["--targets", str(targets)])
        + [arg for f in fleet or () for arg in ("--fleet", str(f))]
        + [arg for b in betas or () for arg in ("--beta", f"{b:g}")]
        + ["-o", str(output)]
    )  # the command as parsed (the same whether run as `asc`, `python -m asc_sizing` or in-process)
    with progress.task("asc report: sheet, checks, model runs, drives and figures"):
        try:
            inputs = load_inputs(config, bench, model=model, use_cache=not no_cache, targets=targets, fleet_logs=fleet)
        except InputError as err:
            input_error(err)
        with plot_errors():
            from asc_sizing.cli._figures import figure_groups
            from asc_sizing.output.figures import encode_figures

            if suffix == ".pdf":
                from asc_sizing.cli._figures import figure_items
                from asc_sizing.output.pdf.report import render as pdf_report

                document = pdf_report(inputs, figure_items(inputs, fig7_betas=betas), command, date, dpi=dpi)
            else:
                from asc_sizing.output.html.report import render as html_report

                figures = encode_figures(figure_groups(inputs, fig7_betas=betas), "svg", dpi=dpi)
                document = html_report(inputs, figures, command, date)
    write_output(document, output)
    passed = inputs.sheet.passed and (inputs.check is None or inputs.check.passed)
    raise typer.Exit(EXIT_PASS if passed else EXIT_FAIL)
