"""``asc explore``: every required check over a grid of one or two spec paths."""

from __future__ import annotations

from enum import Enum
from pathlib import Path

import typer

from asc_sizing.cli._design import check_plot_name, draw, load_spec
from asc_sizing.cli.app import app
from asc_sizing.cli.common import EXIT_FAIL, EXIT_PASS, emit, usage_error
from asc_sizing.cli.params import input_argument, max_steps_option, output_option
from asc_sizing.cli.plot import DPI_OPTION
from asc_sizing.output import format_enum

ExploreFormat = format_enum("explore", "ExploreFormat")
MAX_POINTS = 500_000  # design points of one exploration unless --max-steps says otherwise


class Sample(str, Enum):
    """The ``--sample`` choices: a full grid, or a scrambled Sobol sample."""

    grid = "grid"
    sobol = "sobol"


@app.command("explore")
def explore(
    config: Path = input_argument(
        "spec",
        "Spec YAML ('-': standard input). Omitted: the paper's reference vehicle shipped with the tool.",
        stdin=True,
    ),
    vary: list[str] = typer.Option(
        ...,
        "--vary",
        help="PATH=LO:HI, a dotted spec path and its range (quantities or SI numbers), e.g. "
        "actuators.front.gear.ratio=120:300. Once or twice.",
    ),
    points: int = typer.Option(41, "--points", help="Grid points per path (sobol: points^paths samples)."),
    sample: Sample = typer.Option(
        Sample.grid, "--sample", help="grid: every point; sobol: quasi-random points (needs scipy)."
    ),
    seed: int = typer.Option(0, "--seed", help="Seed of the sobol sample."),
    fmt: ExploreFormat = typer.Option(ExploreFormat.table, "--format", "-f", help="Output format."),
    output: Path = output_option("-o", "--output", help="Write to FILE instead of stdout (only on success)."),
    plot: Path = output_option(
        "--plot",
        help="Also draw the feasible region into FILE.png or FILE.svg (needs matplotlib).",
        kind="plot",
        suffixes=(".png", ".svg"),
    ),
    max_steps: int = max_steps_option(MAX_POINTS, "design points (model evaluations)"),
    dpi: float = DPI_OPTION,
) -> None:
    """Evaluate every required check of both actuators over one or two spec paths and report the
    feasible region (exit 0 some point passes, 1 none does, 2 bad input)."""
    from asc_sizing.design.explore import parse_vary, run
    from asc_sizing.schema.paths import PathError

    check_plot_name(plot)
    if not 2 <= points <= 401:
        usage_error(f"--points must lie in 2..401, got {points}")
    from asc_sizing import progress

    cfg, path, sha = load_spec(config)
    from asc_sizing.checks.batch import POINT_BYTES, POINT_SECONDS
    from asc_sizing.io.work import Estimate, bound

    if len(vary) > 2:
        usage_error(f"asc explore takes one or two --vary options, got {len(vary)}")
    n = points ** len(vary) + 1
    bound(Estimate(f"the exploration of {path}", n, "design points", n * POINT_BYTES, n * POINT_SECONDS), max_steps)
    try:
        with progress.task("asc explore: every required check over the design space"):
            result = run(
                cfg,
                [parse_vary(cfg, v) for v in vary],
                points=points,
                sample=sample.value,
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
