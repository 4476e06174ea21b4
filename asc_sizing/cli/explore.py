"""``asc explore``: every required check over a grid of one or two spec paths."""

from __future__ import annotations

from pathlib import Path

import typer

from asc_sizing.cli._design import check_plot_name, draw, load_spec
from asc_sizing.cli.app import app
from asc_sizing.cli.common import EXIT_FAIL, EXIT_PASS, emit, usage_error
from asc_sizing.cli.plot import DPI_OPTION
from asc_sizing.output import format_enum

ExploreFormat = format_enum("explore", "ExploreFormat")


@app.command("explore")
def explore(
    config: Path = typer.Argument(
        None, help="Spec YAML. Omitted: the paper's reference vehicle shipped with the tool.", show_default=False
    ),
    vary: list[str] = typer.Option(
        ...,
        "--vary",
        help="PATH=LO:HI, a dotted spec path and its range (quantities or SI numbers), e.g. "
        "actuators.front.gear.ratio=120:300. Once or twice.",
    ),
    points: int = typer.Option(41, "--points", help="Grid points per path (sobol: points^paths samples)."),
    sample: str = typer.Option("grid", "--sample", help="grid, or sobol (quasi-random; needs scipy)."),
    seed: int = typer.Option(0, "--seed", help="Seed of the sobol sample."),
    fmt: ExploreFormat = typer.Option(ExploreFormat.table, "--format", "-f", help="Output format."),
    output: Path = typer.Option(None, "-o", "--output", help="Write to FILE instead of stdout (only on success)."),
    plot: Path = typer.Option(
        None, "--plot", help="Also draw the feasible region into FILE.png or FILE.svg (needs matplotlib)."
    ),
    dpi: float = DPI_OPTION,
) -> None:
    """Evaluate every required check of both actuators over one or two spec paths and report the
    feasible region (exit 0 some point passes, 1 none does, 2 bad input)."""
    from asc_sizing.design.explore import parse_vary, run
    from asc_sizing.schema.paths import PathError

    check_plot_name(plot)
    if sample not in ("grid", "sobol"):
        usage_error(f"--sample takes grid or sobol, got {sample!r}")
    if not 2 <= points <= 401:
        usage_error(f"--points must lie in 2..401, got {points}")
    from asc_sizing import progress

    cfg, path, sha = load_spec(config)
    try:
        with progress.task("asc explore: every required check over the design space"):
            result = run(
                cfg,
                [parse_vary(cfg, v) for v in vary],
                points=points,
                sample=sample,
                seed=seed,
                config_path=path,
                config_sha256=sha,
            )
    except PathError as exc:
        usage_error(str(exc))
    except ImportError:
        usage_error("--sample sobol needs scipy, the design extra: pip install -e '.[design]' in a clone of asc-sizing")
    draw("save_explore_plot", result, plot, dpi)
    emit("explore", result, fmt, output)
    raise typer.Exit(EXIT_PASS if result.feasible.any() else EXIT_FAIL)
