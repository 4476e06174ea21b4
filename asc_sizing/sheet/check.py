"""``asc check`` as a function: build the sheet, judge the bench data against it, identify.

The bench package reads and extracts (:mod:`asc_sizing.bench`); the judging is here.
"""

from __future__ import annotations

from pathlib import Path

from asc_sizing.bench.check import BenchData, require_actuators, response_summaries
from asc_sizing.sheet.cache import cached_build
from asc_sizing.sheet.verdict import CheckReport, evaluate


def run_check(
    cfg,
    config_path: str,
    raw: bytes,
    bench: BenchData,
    strict: bool = False,
    model: bool = True,
    use_cache: bool = True,
) -> CheckReport:
    """Build the sheet of ``cfg`` and judge ``bench`` against it; with ``model``, also identify
    the gear (and motor) constants and compare the transient model with the records
    (:mod:`asc_sizing.bench.model_check`)."""

    require_actuators(bench, cfg.axles)
    sheet = cached_build(cfg, config_path, raw, strict, use_cache)
    rows = evaluate(sheet, list(bench.measurements))
    identification = None
    if model:
        from asc_sizing.bench.model_check import identify_all

        identification = identify_all(cfg, bench) or None
    return CheckReport(
        config_path=sheet.config_path,
        config_sha256=sheet.config_sha256,
        bench_files=tuple(Path(f).as_posix() for f in bench.files),
        rows=tuple(rows),
        strict=strict,
        traces=bench.reports,
        response=response_summaries(bench.reports),
        identification=identification,
    )
