"""``asc tolerance``: worst-case corners, Monte Carlo pass probabilities and Sobol indices of
every required check under the spec's ``tolerances``."""

from __future__ import annotations

from pathlib import Path

import typer

from asc_sizing.cli._design import check_plot_name, draw, load_spec
from asc_sizing.cli.app import app
from asc_sizing.cli.common import EXIT_FAIL, EXIT_PASS, emit, usage_error
from asc_sizing.cli.params import input_argument, max_steps_option, output_option
from asc_sizing.cli.plot import DPI_OPTION
from asc_sizing.output import format_enum

ToleranceFormat = format_enum("tolerance", "ToleranceFormat")
MAX_POINTS = 500_000  # design points of one analysis (about 2 minutes, 1.2 GB) unless --max-steps says otherwise


@app.command("tolerance")
def tolerance(
    config: Path = input_argument(
        "spec",
        "Spec YAML with a tolerances section ('-': standard input). Omitted: the embedded reference (which has none).",
        stdin=True,
    ),
    samples: int = typer.Option(10_000, "--samples", help="Monte Carlo samples (scrambled Sobol points)."),
    seed: int = typer.Option(0, "--seed", help="Seed of the Sobol scrambling (recorded in the output)."),
    sobol_base: int = typer.Option(
        None,
        "--sobol-base",
        help="Base sample n of the Sobol indices, a power of two (runs n*(d+2)). "
        "Default: the largest with n*(d+2) <= samples.",
    ),
    min_probability: float = typer.Option(
        None,
        "--min-probability",
        help="Pass (exit 0) when the lower 95 % bound of P(every check passes) reaches this; "
        "default: pass when every worst-case corner passes.",
    ),
    fmt: ToleranceFormat = typer.Option(ToleranceFormat.table, "--format", "-f", help="Output format."),
    output: Path = output_option("-o", "--output", help="Write to FILE instead of stdout (only on success)."),
    plot: Path = output_option(
        "--plot",
        help="Also draw the tornado and the histograms into FILE.png or FILE.svg (needs matplotlib).",
        kind="plot",
        suffixes=(".png", ".svg"),
    ),
    max_steps: int = max_steps_option(MAX_POINTS, "design points (model evaluations)"),
    dpi: float = DPI_OPTION,
) -> None:
    """Tolerance analysis of every required check of both actuators (exit 0 pass, 1 fail, 2 bad input)."""
    check_plot_name(plot)
    if samples < 1:
        usage_error(f"--samples must be at least 1, got {samples}")
    if sobol_base is not None and not (2 <= sobol_base <= 2**40 and sobol_base & (sobol_base - 1) == 0):
        usage_error(f"--sobol-base must be a power of two from 2 on, got {sobol_base}")
    if min_probability is not None and not 0 <= min_probability <= 1:
        usage_error(f"--min-probability must lie in [0, 1], got {min_probability}")
    try:
        import scipy.stats  # noqa: F401  (the design extra)
    except ImportError:
        usage_error("asc tolerance needs scipy, the design extra: pip install -e '.[design]' in a clone of asc-sizing")
    from asc_sizing import progress
    from asc_sizing.design import tolerance as tol
    from asc_sizing.schema.paths import PathError

    cfg, path, sha = load_spec(config)
    from asc_sizing.checks.batch import POINT_BYTES, POINT_SECONDS
    from asc_sizing.io.work import Estimate, bound

    n = tol.batch_points(len(cfg.tolerances), samples, sobol_base)
    est = Estimate(f"the tolerance analysis of {path}", n, "design points", n * POINT_BYTES, n * POINT_SECONDS)
    bound(est, max_steps, fix="give fewer --samples or a smaller --sobol-base")
    try:
        with progress.task("asc tolerance: corners, Monte Carlo sample and Sobol design"):
            result = tol.run(
                cfg,
                samples=samples,
                seed=seed,
                sobol_base=sobol_base,
                config_path=path,
                config_sha256=sha,
            )
    except PathError as exc:
        usage_error(str(exc))
    draw("save_tolerance_plot", result, plot, dpi)
    emit("tolerance", result, fmt, output)
    if min_probability is not None:
        ok = result.sheet_ci95[0] >= min_probability
    else:
        ok = result.worst_case_pass if result.worst_case_pass is not None else result.sheet_pass_probability == 1.0
    raise typer.Exit(EXIT_PASS if ok else EXIT_FAIL)
