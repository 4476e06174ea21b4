"""``asc usage``: requirements from real-world driving (Figs. 5, 9, 10) out of fleet drive logs,
and ``asc usage synth``: a synthetic fleet for tests, demos and benchmarks."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import typer

from asc_sizing.cli._runtime import AscGroup
from asc_sizing.cli.app import AscTyper, app
from asc_sizing.cli.common import EXIT_PASS, emit, input_error, load_spec, usage_error, write_output
from asc_sizing.cli.params import (
    input_argument,
    input_option,
    max_steps_option,
    output_dir_option,
    output_option,
    quantity,
)
from asc_sizing.cli.plot import DPI_OPTION
from asc_sizing.io.work import Estimate, bound
from asc_sizing.output import format_enum
from asc_sizing.schema.loader import InputError

UsageFormat = format_enum("usage", "UsageFormat")


class _UsageGroup(AscGroup):
    """``asc usage LOGS...`` runs the statistics; ``asc usage synth ...`` the generator."""

    def parse_args(self, ctx, args):
        if args and args[0] not in self.commands and args[0] not in ("-h", "--help"):
            args = ["run", *args]
        return super().parse_args(ctx, args)


usage_app = AscTyper(
    cls=_UsageGroup,
    no_args_is_help=True,
    help="Requirements from real-world driving: statistics of fleet drive logs (Figs. 5, 9, 10). "
    "`asc usage LOGS...` (same as `asc usage run LOGS...`) or `asc usage synth -o DIR`.",
)
app.add_typer(usage_app, name="usage")


def _mapping(items: list[str] | None) -> dict[str, str]:
    from asc_sizing.usage.sources import SI_UNITS

    out = {}
    for item in items or []:
        name, sep, column = item.partition("=")
        name = name.strip()
        if not sep or name not in SI_UNITS or not column.strip():
            usage_error(f"--channel {item!r}: expected CHANNEL=COLUMN with CHANNEL one of {', '.join(SI_UNITS)}")
        out[name] = column.strip()
    return out


MAX_WINDOW = 60.0  # [s] the longest --window taken
MAX_SPEED = 400 / 3.6  # [m/s] the highest --min-speed taken
WORKERS_PER_CORE = 4  # --workers and --threads take at most this many per core
BOOTSTRAP_MIN = 10
MAX_SYNTH_SAMPLES = 200_000_000  # samples of a synthetic fleet unless --max-steps says otherwise


def _bounded_count(option: str, value: int | None) -> None:
    """``--workers``/``--threads``: from 1 to the machine's cores times :data:`WORKERS_PER_CORE`."""
    import os

    if value is None:
        return
    cores = os.cpu_count() or 1
    cap = cores * WORKERS_PER_CORE
    if not 1 <= value <= cap:
        usage_error(f"{option} must lie between 1 and {cap} ({WORKERS_PER_CORE} per core, {cores} cores), got {value}")


@usage_app.command("run")
def run(
    logs: list[Path] = input_argument(
        "fleet", "Drive logs: Parquet files or directories (hive partitions), CSV.", required=True, directories=True
    ),
    min_speed: float = quantity(
        "10 km/h",
        "--min-speed",
        unit="km/h",
        help="Leave out samples below this speed, e.g. 10 or '10 km/h'",
        closed_low=True,
        high=MAX_SPEED,
        metavar="SPEED",
    ),
    window: float = quantity(
        "auto",
        "--window",
        unit="s",
        help="Steering-rate Savitzky-Golay window, e.g. '250 ms' (at most 60 s), or auto: the widest "
        "losing at most 1 % at --bandwidth",
        high=MAX_WINDOW,
        metavar="TIME",
        auto=True,
    ),
    order: int = typer.Option(
        5, "--order", metavar="N", help="Polynomial degree of the steering-rate Savitzky-Golay fit (1..9)."
    ),
    bandwidth: float = quantity(
        "3 Hz",
        "--bandwidth",
        unit="Hz",
        help="Steering content the steering rate reads without bias (--window auto), e.g. 3 or '3 Hz' (at most 100 Hz)",
        high=100.0,
        metavar="FREQUENCY",
    ),
    jerk_window: float = quantity(
        "0.25 s",
        "--jerk-window",
        unit="s",
        help="Savitzky-Golay window of the lateral jerk (cubic fit), e.g. 0.25 or '250 ms' (at most 60 s)",
        high=MAX_WINDOW,
        metavar="TIME",
    ),
    workers: int = typer.Option(
        None, "--workers", metavar="N", help="Run on a local Dask cluster of N worker processes."
    ),
    scheduler: str = typer.Option(
        None, "--scheduler", metavar="ADDRESS", help="Run on an existing Dask cluster (tcp://HOST:PORT)."
    ),
    threads: int = typer.Option(
        None, "--threads", metavar="N", help="In-process: trips summarised at a time (default: 2 on two cores or more)."
    ),
    fmt: UsageFormat = typer.Option(UsageFormat.table, "--format", "-f", help="Output format."),
    output: Path = output_option("-o", "--output", help="Write to FILE instead of stdout."),
    targets_out: Path = output_option(
        "--targets-out", "-t", help="Write the targets fragment (YAML) for `asc size --targets`.", kind="fragment"
    ),
    channel: list[str] = typer.Option(
        None,
        "--channel",
        metavar="CHANNEL=COLUMN",
        help="Column of a channel, e.g. 'steering_angle=SWA [deg]' (repeatable).",
    ),
    normal_use_quantile: float = typer.Option(
        99.9,
        "--normal-use-quantile",
        metavar="PERCENT",
        help="Quantile of |a_y| written as normal_use_lateral_acceleration [%].",
    ),
    design_quantile: float = typer.Option(
        97.7,
        "--design-quantile",
        metavar="PERCENT",
        help="Quantile of |steering rate| written as design_steering_rate [%].",
    ),
    bootstrap: int = typer.Option(
        1000, "--bootstrap", metavar="N", help="Bootstrap resamples over trips (at least 10)."
    ),
    seed: int = typer.Option(0, "--seed", metavar="N", help="Seed of the bootstrap."),
    figures: Path = output_dir_option(
        "--figures",
        help="Draw Figs. 5, 9, 10 as PNG into DIR: fig05-fleet-lateral-acceleration.png, ... (needs matplotlib).",
    ),
    dpi: float = DPI_OPTION,
) -> None:
    """Distance-weighted statistics of lateral acceleration and steering rate, the jerk relation and
    the targets they imply (exit 0 done, 2 bad input)."""
    from asc_sizing import __version__
    from asc_sizing.usage.params import UsageParams
    from asc_sizing.usage.run import check_scheduler, data_date
    from asc_sizing.usage.run import run as run_summaries
    from asc_sizing.usage.sources import check_source, discover, origin
    from asc_sizing.usage.stats import bootstrap_estimate, merge

    if workers is not None and scheduler is not None:
        usage_error("give --workers or --scheduler, not both")
    _bounded_count("--workers", workers)
    _bounded_count("--threads", threads)
    if scheduler is not None:
        check_scheduler(scheduler)
    for name, q in (("--normal-use-quantile", normal_use_quantile), ("--design-quantile", design_quantile)):
        if not 0 < q < 100:
            usage_error(f"{name} must lie between 0 and 100, got {q}")
    if bootstrap < BOOTSTRAP_MIN:
        usage_error(f"--bootstrap must be at least {BOOTSTRAP_MIN}, got {bootstrap}")
    if not 1 <= order <= 9:
        usage_error(f"--order must lie in 1..9, got {order}")
    params = UsageParams(
        min_speed=min_speed,
        sg_window=window,
        sg_order=order,
        bandwidth=bandwidth,
        jerk_window=jerk_window,
        normal_use_quantile=normal_use_quantile,
        design_quantile=design_quantile,
        bootstrap=bootstrap,
        seed=seed,
    )
    from asc_sizing import progress

    mapping = _mapping(channel)
    umbrella = progress.task("asc usage: per-trip summaries and the bootstrap")
    try:
        sources = discover(logs)
        bound(bootstrap_estimate(len(sources), params), fix="give fewer --bootstrap resamples")
        check_source(sources[0], mapping)
        summaries = run_summaries(sources, params, mapping, workers=workers, scheduler=scheduler, threads=threads)
        result = merge(
            summaries,
            params,
            dataset=[str(p) for p in logs],
            tool=f"asc-sizing {__version__}",
            date=data_date(sources),
        )
        o = origin(logs, sources)
        result = replace(
            result, logs=o.logs, synthetic=o.synthetic, synthetic_share=o.synthetic_share, generator=o.generator
        )
        for note in result.warnings:
            typer.echo(f"warning: {note}", err=True)
        if figures is not None:
            _write_figures(result, figures, dpi)
    except InputError as err:
        input_error(err)
    finally:
        umbrella.close()
    if targets_out is not None:
        from asc_sizing.output.yaml.usage import targets_yaml

        try:
            text = targets_yaml(result)
        except ValueError as exc:
            usage_error(f"--targets-out {targets_out}: {exc}")
        write_output(text, targets_out, "--targets-out")
    emit("usage", result, fmt, output)
    raise typer.Exit(EXIT_PASS)


def _write_figures(result, directory: Path, dpi: float) -> None:
    """Figs. 5, 9 and 10 as PNG files into ``directory`` (created) through the output gate, named
    and stamped like every figure (``fig05-fleet-lateral-acceleration.png``, ...); InputError when
    matplotlib is missing."""
    from asc_sizing.cli._figures import fleet_items
    from asc_sizing.io.outputs import OutputDir
    from asc_sizing.output.figures import PlotError, encode_figures
    from asc_sizing.schema.loader import Problem

    try:
        drawn = encode_figures([(fleet_items, (result,))], "png", jobs=1, dpi=dpi)
    except PlotError as exc:
        raise InputError([Problem("--figures", None, None, "", str(exc))]) from None
    target = OutputDir(directory, "--figures")
    target.write_all((f"{item.name}.png", item.data) for item in drawn)
    note = target.replaced_note()
    if note:
        typer.echo(f"note: {note}", err=True)


@usage_app.command("synth")
def synth(
    output: Path = output_dir_option(
        "-o", "--output", help="Directory to write the fleet into (new or empty).", kind="fleet", required=True
    ),
    vehicles: int = typer.Option(20, "--vehicles", metavar="N", help="Number of vehicles."),
    hours: float = quantity(
        "100 h", "--hours", unit="h", help="Driving time of the whole fleet, e.g. 100 or '100 h'", metavar="TIME"
    ),
    seed: int = typer.Option(0, "--seed", metavar="N", help="Seed of the generator."),
    rate: float = quantity(
        "50 Hz",
        "--rate",
        unit="Hz",
        help="Sample rate, e.g. 50 or '50 Hz' (at most 10 kHz)",
        high=1e4,
        metavar="FREQUENCY",
    ),
    config: Path = input_option(
        "spec",
        "--config",
        help="Spec whose vehicle is driven ('-': standard input; default: the reference).",
        stdin=True,
    ),
    max_steps: int = max_steps_option(MAX_SYNTH_SAMPLES, "samples"),
) -> None:
    """Write a synthetic fleet as partitioned Parquet (vehicle=.../trip=...), with its generating
    parameters in DIR/_synth.json."""
    import sys

    from asc_sizing.usage.synth import Sensors, VehicleModel, plan_fleet, write_fleet

    if vehicles < 1:
        usage_error("need --vehicles >= 1")
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        usage_error("writing Parquet needs pyarrow, the fleet extra: pip install -e '.[fleet]' in a clone")
    if output.exists() and any(output.iterdir()):
        usage_error(f"{output} exists and is not empty; choose a new directory")
    cfg, _, _ = load_spec(config)
    hours_h = hours / 3600.0
    samples = int(min(hours * rate, 1e18))
    bound(
        Estimate(f"a synthetic fleet of {hours_h:g} h at {rate:g} Hz", samples, "samples"),
        max_steps=max_steps,
        fix="give fewer --hours or a lower --rate",
    )
    plan = plan_fleet(vehicles, hours_h, seed, VehicleModel.from_spec(cfg), Sensors(rate=rate))
    from asc_sizing import progress

    with progress.task("trips written", len(plan.trips)) as bar:
        write_fleet(output, plan, progress=bar.advance)
    n = sum(int(p.duration * rate) for p in plan.trips)
    sys.stderr.write(f"wrote {len(plan.trips)} trips of {vehicles} vehicles, about {n} samples, to {output}\n")
    raise typer.Exit(EXIT_PASS)
