"""``asc diff``: the CI gate on spec changes (requirements changed, verdicts changed, bench coverage)."""

from __future__ import annotations

from pathlib import Path

import typer

from asc_sizing.cli.app import app
from asc_sizing.cli.common import EXIT_FAIL, EXIT_PASS, FORMAT_HELP, emit, input_error, output_format
from asc_sizing.cli.params import input_argument, input_option, output_option
from asc_sizing.output import format_enum
from asc_sizing.schema.loader import InputError

DiffFormat = format_enum("diff", "DiffFormat")


@app.command("diff")
def diff(
    base: str = input_argument(
        "spec",
        "Old spec: a YAML file or REV:path read through git (origin/main:configs/x.yaml).",
        required=True,
        revisions=True,
    ),
    new: str = input_argument("spec", "New spec: a YAML file or REV:path.", required=True, revisions=True),
    bench: list[Path] = input_option(
        "bench",
        "--bench",
        "-b",
        help="Bench file or directory whose evidence must still cover the spec.",
        directories=True,
    ),
    fmt: DiffFormat = typer.Option(None, "--format", "-f", help=FORMAT_HELP, show_default=False),
    output: Path = output_option("-o", "--output", help="Write to FILE instead of stdout."),
    strict: bool = typer.Option(
        False, "--strict", help="Warnings fail the new spec; a tightened requirement needs evidence."
    ),
    base_targets: str = input_option(
        "fragment",
        "--base-targets",
        help="Targets fragment (file or REV:path) laid over the old spec.",
        revisions=True,
    ),
    new_targets: str = input_option(
        "fragment",
        "--new-targets",
        help="Targets fragment (file or REV:path) laid over the new spec.",
        revisions=True,
    ),
    no_cache: bool = typer.Option(
        False, "--no-cache", help="Compute the sheet even when the cache holds it for this spec and tool version."
    ),
) -> None:
    """List requirement changes between two specs and gate them (exit 0 pass, 1 fail, 2 bad input, 3 internal error).

    Fails when the new spec fails its checks, or when a tightened requirement is no longer
    covered by the bench evidence given with --bench.
    """
    fmt = output_format("diff", fmt, output, [base, new, *(bench or [])])
    from asc_sizing.bench.check import load_bench
    from asc_sizing.sheet.diff import run_diff

    try:
        data = load_bench(bench) if bench else None
        report = run_diff(base, new, data, strict=strict, use_cache=not no_cache, targets=(base_targets, new_targets))
    except InputError as err:
        input_error(err)
    emit("diff", report, fmt, output)
    raise typer.Exit(EXIT_PASS if report.passed else EXIT_FAIL)
