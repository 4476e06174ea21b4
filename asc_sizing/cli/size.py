"""``asc size``: the requirement sheet of a spec, with a pass/fail verdict."""

from __future__ import annotations

from pathlib import Path

import typer

from asc_sizing.cli.app import app
from asc_sizing.cli.common import EXIT_FAIL, EXIT_PASS, FORMAT_HELP, emit, input_error, output_format
from asc_sizing.cli.params import input_argument, input_option, output_option
from asc_sizing.cli.plot import DPI_OPTION, PLOT_SUFFIXES, check_plot_path, save_items
from asc_sizing.output import format_enum
from asc_sizing.schema.loader import InputError, load_config

SheetFormat = format_enum("sheet", "SheetFormat")


@app.command("size")
def size(
    config: Path = input_argument(
        "spec",
        "Spec YAML ('-': standard input). Omitted: the paper's reference vehicle shipped with the tool.",
        stdin=True,
    ),
    fmt: SheetFormat = typer.Option(
        None,
        "--format",
        "-f",
        help=FORMAT_HELP + " junit: one test case per requirement and check.",
        show_default=False,
    ),
    output: Path = output_option(
        "-o", "--output", help="Write to FILE instead of stdout (atomically; untouched when the input is bad)."
    ),
    strict: bool = typer.Option(False, "--strict", help="Treat warnings (weaker overrides) as failures."),
    targets: Path = input_option(
        "fragment", "--targets", help="Targets fragment (from `asc usage --targets-out`) laid over the spec's targets."
    ),
    no_cache: bool = typer.Option(
        False, "--no-cache", help="Compute the sheet even when the cache holds it for this spec and tool version."
    ),
    plot: Path = output_option(
        "--plot",
        help="Also draw Figs. 4, 7, 8 and 10 into FILE (.png, .svg or .pdf; needs matplotlib).",
        kind="plot",
        suffixes=PLOT_SUFFIXES,
    ),
    dpi: float = DPI_OPTION,
) -> None:
    """Size the actuators of a spec and print the requirement sheet.

    Exit 0 pass, 1 fail, 2 bad input, 3 internal error.
    """
    fmt = output_format("sheet", fmt, output, [config])
    check_plot_path(plot)
    from asc_sizing.design.gate import with_hints  # hints on failing or marginal checks
    from asc_sizing.sheet.cache import cached_build, size_sheet

    try:
        if targets is not None:
            from asc_sizing.schema.overlay import load_config_with_targets

            cfg, path, raw = load_config_with_targets(config, targets)
            sheet = cached_build(cfg, path, raw, strict, use_cache=not no_cache, annotate=with_hints)
        elif plot is not None:  # the figures need the spec itself: read and validate it once
            cfg, path, raw = load_config(config)
            sheet = cached_build(cfg, path, raw, strict, use_cache=not no_cache, annotate=with_hints)
        else:
            sheet = size_sheet(config, strict=strict, use_cache=not no_cache, annotate=with_hints)
    except InputError as err:
        input_error(err)
    if plot is not None:
        from asc_sizing.cli._figures import sizing_items
        from asc_sizing.output.figures import Stamp

        if targets is not None:  # the figures are drawn from the spec without the fragment
            cfg, path, raw = load_config(config)
        save_items(sizing_items(cfg, sheet, Stamp.of(path, raw, " + ".join(cfg.axles))), plot, dpi=dpi)
    emit("sheet", sheet, fmt, output)
    raise typer.Exit(EXIT_PASS if sheet.passed else EXIT_FAIL)
