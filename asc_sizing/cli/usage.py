"""``asc usage``: requirements from real-world driving (Figs. 5, 9, 10) out of fleet drive logs,
and ``asc usage synth``: a synthetic fleet for tests, demos and benchmarks."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import typer
from typer.core import TyperGroup

from asc_sizing.cli.app import app
from asc_sizing.cli.common import EXIT_PASS, emit, input_error, load_spec, usage_error, write_output
from asc_sizing.cli.plot import DPI_OPTION
from asc_sizing.output import format_enum
from asc_sizing.schema.loader import InputError

UsageFormat = format_enum("usage", "UsageFormat")


class _UsageGroup(TyperGroup):
    """``asc usage LOGS...`` runs the statistics; ``asc usage synth ...`` the generator."""

    def parse_args(self, ctx, args):
        if args and args[0] not in self.commands and args[0] not in ("-h", "--help"):
            args = ["run", *args]
        return super().parse_args(ctx, args)


usage_app = typer.Typer(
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


def _window(text: str) -> float | None:
    """``--window``: ``auto`` (None) or a positive number of seconds."""
    if text.strip().lower() == "auto":
        return None
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value > 0):
        usage_error(f"--window takes a positive number of seconds or auto, got {text!r}")
    return value


@usage_app.command("run")
def run(
    logs: list[Path] = typer.Argument(..., help="Drive logs: Parquet files or directories (hive partitions), CSV."),
    min_speed: float = typer.Option(10.0, "--min-speed", help="Leave out samples below this speed [km/h]."),
    window: str = typer.Option(
        "auto",
        "--window",
        help="Savitzky-Golay window of the steering rate [s], or auto: the widest window whose attenuation "
        "at --bandwidth is at most 1 %.",
    ),
    order: int = typer.Option(5, "--order", help="Polynomial degree of the steering-rate Savitzky-Golay fit."),
    bandwidth: float = typer.Option(
        3.0, "--bandwidth", help="Steering content the steering rate reads without bias (--window auto) [Hz]."
    ),
    jerk_window: float = typer.Option(
        0.25, "--jerk-window", help="Savitzky-Golay window of the lateral jerk (cubic fit) [s]."
    ),
    workers: int = typer.Option(None, "--workers", help="Run on a local Dask cluster of N worker processes."),
    scheduler: str = typer.Option(None, "--scheduler", help="Run on an existing Dask cluster (tcp://HOST:PORT)."),
    threads: int = typer.Option(
        None, "--threads", help="In-process: trips summarised at a time [default: 2 on two cores or more]."
    ),
    fmt: UsageFormat = typer.Option(UsageFormat.table, "--format", "-f", help="Output format."),
    output: Path = typer.Option(None, "-o", "--output", help="Write to FILE instead of stdout."),
    targets_out: Path = typer.Option(
        None, "--targets-out", "-t", help="Write the targets fragment (YAML) for `asc size --targets`."
    ),
    channel: list[str] = typer.Option(
        None, "--channel", help="Column of a channel: CHANNEL=COLUMN, e.g. 'steering_angle=SWA [deg]'."
    ),
    normal_use_quantile: float = typer.Option(
        99.9, "--normal-use-quantile", help="Quantile of |a_y| written as normal_use_lateral_acceleration [%]."
    ),
    design_quantile: float = typer.Option(
        97.7, "--design-quantile", help="Quantile of |steering rate| written as design_steering_rate [%]."
    ),
    bootstrap: int = typer.Option(1000, "--bootstrap", help="Bootstrap resamples over trips."),
    seed: int = typer.Option(0, "--seed", help="Seed of the bootstrap."),
    figures: Path = typer.Option(
        None,
        "--figures",
        help="Draw Figs. 5, 9, 10 as PNG into DIR: fig05-fleet-lateral-acceleration.png, ... (needs matplotlib).",
    ),
    dpi: float = DPI_OPTION,
) -> None:
    """Distance-weighted statistics of lateral acceleration and steering rate, the jerk relation and
    the targets they imply (exit 0 done, 2 bad input)."""
    from asc_sizing import __version__
    from asc_sizing.usage.params import KMH, UsageParams
    from asc_sizing.usage.run import data_date
    from asc_sizing.usage.run import run as run_summaries
    from asc_sizing.usage.sources import check_source, discover, origin
    from asc_sizing.usage.stats import merge

    if workers is not None and scheduler:
        usage_error("give --workers or --scheduler, not both")
    if workers is not None and workers < 1:
        usage_error("--workers must be at least 1")
    if threads is not None and threads < 1:
        usage_error("--threads must be at least 1")
    for name, q in (("--normal-use-quantile", normal_use_quantile), ("--design-quantile", design_quantile)):
        if not 0 < q < 100:
            usage_error(f"{name} must lie between 0 and 100, got {q}")
    if min_speed < 0 or bootstrap < 10:
        usage_error("need --min-speed >= 0 and --bootstrap >= 10")
    sg_window = _window(window)
    if not 1 <= order <= 9:
        usage_error(f"--order must lie in 1..9, got {order}")
    if not (math.isfinite(bandwidth) and bandwidth > 0 and math.isfinite(jerk_window) and jerk_window > 0):
        usage_error("need --bandwidth > 0 and --jerk-window > 0")
    params = UsageParams(
        min_speed=min_speed * KMH,
        sg_window=sg_window,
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
        if figures is not None:
            _write_figures(result, figures, dpi)
    except InputError as err:
        input_error(err)
    finally:
        umbrella.close()
    if targets_out is not None:
        from asc_sizing.output.yaml.usage import targets_yaml

        write_output(targets_yaml(result), targets_out)
    emit("usage", result, fmt, output)
    raise typer.Exit(EXIT_PASS)


def _write_figures(result, directory: Path, dpi: float) -> None:
    """Figs. 5, 9 and 10 as PNG files into ``directory`` (created), named and stamped like every
    figure (``fig05-fleet-lateral-acceleration.png``, ...); InputError when matplotlib is missing
    or a file cannot be written."""
    from asc_sizing.cli._figures import fleet_items
    from asc_sizing.output.figures import PlotError, encode_figures, write_bytes
    from asc_sizing.schema.loader import Problem

    try:
        drawn = encode_figures([(fleet_items, (result,))], "png", jobs=1, dpi=dpi)
    except PlotError as exc:
        raise InputError([Problem("--figures", None, None, "", str(exc))]) from None
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError([Problem(str(directory), None, None, "", f"cannot create: {exc.strerror}")]) from None
    for item in drawn:
        try:
            write_bytes(directory / f"{item.name}.png", item.data)
        except PlotError as exc:
            raise InputError([Problem(str(directory / item.name), None, None, "", str(exc))]) from None


@usage_app.command("synth")
def synth(
    output: Path = typer.Option(..., "-o", "--output", help="Directory to write the fleet into."),
    vehicles: int = typer.Option(20, "--vehicles", help="Number of vehicles."),
    hours: float = typer.Option(100.0, "--hours", help="Hours of driving of the whole fleet."),
    seed: int = typer.Option(0, "--seed", help="Seed of the generator."),
    rate: float = typer.Option(50.0, "--rate", help="Sample rate [Hz]."),
    config: Path = typer.Option(None, "--config", help="Spec whose vehicle is driven (default: the reference)."),
) -> None:
    """Write a synthetic fleet as partitioned Parquet (vehicle=.../trip=...), with its generating
    parameters in DIR/_synth.json."""
    import sys

    from asc_sizing.usage.synth import Sensors, VehicleModel, plan_fleet, write_fleet

    if vehicles < 1 or hours <= 0 or rate <= 0:
        usage_error("need --vehicles >= 1, --hours > 0 and --rate > 0")
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        usage_error("writing Parquet needs pyarrow, the fleet extra: pip install -e '.[fleet]' in a clone")
    if output.exists() and any(output.iterdir()):
        usage_error(f"{output} exists and is not empty; choose a new directory")
    cfg, _, _ = load_spec(config)
    plan = plan_fleet(vehicles, hours, seed, VehicleModel.from_spec(cfg), Sensors(rate=rate))
    from asc_sizing import progress

    with progress.task("trips written", len(plan.trips)) as bar:
        write_fleet(output, plan, progress=bar.advance)
    n = sum(int(p.duration * rate) for p in plan.trips)
    sys.stderr.write(f"wrote {len(plan.trips)} trips of {vehicles} vehicles, about {n} samples, to {output}\n")
    raise typer.Exit(EXIT_PASS)
