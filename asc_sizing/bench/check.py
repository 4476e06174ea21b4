"""Bench files of one ``asc check`` run: read, expand, analyse traces, pool the sine points.

Judging against the requirement sheet belongs to the sheet layer (``asc check``).
"""

from __future__ import annotations

import glob
from dataclasses import dataclass
from pathlib import Path

from asc_sizing.bench.traces import SinePoint, TraceReport, analyse_trace
from asc_sizing.bench.types import Measurement, Trace
from asc_sizing.schema.loader import InputError, Problem

BENCH_SUFFIXES = (".csv", ".tsv", ".txt", ".mf4", ".mdf", ".parquet", ".pq")
PHASE_LAG_TARGET = 45.0  # Fig. 16: response frequency at 45 deg phase lag [deg]


@dataclass(frozen=True)
class ResponseSummary:
    """Frequency response of one actuator from its sine tests (Fig. 16)."""

    actuator: str
    points: tuple[SinePoint, ...]
    f_45: float | None  # frequency at 45 deg phase lag [Hz]
    note: str


@dataclass(frozen=True)
class BenchData:
    """Everything read from the bench files of one run."""

    files: tuple[str, ...]
    measurements: tuple[Measurement, ...]  # summary rows and trace figures
    traces: tuple[Trace, ...]
    reports: tuple[TraceReport, ...]


def require_actuators(bench: BenchData, axles, absent: str = "the spec has no") -> None:
    """Every record of ``bench`` names an actuator in ``axles``: a record of an actuator the spec
    does not have (a front-only or rear-only system) is an :class:`InputError` at its file and line."""
    problems = []
    seen = set()
    for src, actuator in [(m.source, m.actuator) for m in bench.measurements] + [
        (t.file, t.actuator) for t in bench.traces
    ]:
        if actuator in axles or (src, actuator) in seen:
            continue
        seen.add((src, actuator))
        file, _, line = src.rpartition(":")
        at = (file, int(line)) if file and line.isdigit() else (src, None)
        has = " and ".join(axles)
        problems.append(Problem(*at, None, "actuator", f"{actuator}: {absent} {actuator} actuator (only {has})"))
    if problems:
        raise InputError(problems)


def expand_paths(paths) -> list[Path]:
    """Bench arguments as files: a directory stands for its bench files (``*.csv``, ``*.tsv``,
    ``*.txt``, ``*.mf4``, ``*.mdf``, ``*.parquet``), a pattern with
    ``*``, ``?`` or ``[`` that names no file for its matches (sorted)."""
    from asc_sizing.io.inputs import files_in

    out: list[Path] = []
    problems = []
    for arg in paths:
        p = Path(arg)
        if p.is_dir():
            # a FIFO or device among the bench files is refused, not waited on
            found = files_in(p, lambda name: Path(name).suffix.lower() in BENCH_SUFFIXES)
            if not found:
                problems.append(Problem(str(arg), None, None, "", "directory holds no bench file (*.csv, *.mf4, ...)"))
            out += found
        elif not p.exists() and any(c in str(arg) for c in "*?["):
            found = sorted(Path(m) for m in glob.glob(str(arg)))
            if not found:
                problems.append(Problem(str(arg), None, None, "", "pattern matches no file"))
            out += found
        else:
            out.append(p)
    if problems:
        raise InputError(problems)
    return out


def load_bench(
    paths, defaults: dict[str, str] | None = None, profile=None, decimal: str | None = None, axles=None
) -> BenchData:
    """Read summaries and traces (see :func:`expand_paths`); problems of all files are reported
    together. ``profile`` is a channel map, ``decimal`` the decimal mark of CSV files; ``axles``
    the spec's actuators (a record that states no actuator is the only one of a single-axle spec)."""
    from asc_sizing.bench.channels import UNSTATED_ACTUATOR
    from asc_sizing.bench.readers import read_bench

    if axles is not None and len(axles) == 1:
        defaults = {**(defaults or {}), UNSTATED_ACTUATOR: axles[0]}

    paths = expand_paths(paths)
    problems = []
    measurements: list[Measurement] = []
    traces: list[Trace] = []
    reports: list[TraceReport] = []
    for p in paths:
        try:
            got = read_bench(p, defaults, profile, decimal)
        except InputError as exc:
            problems.extend(exc.problems)
            continue
        if isinstance(got, Trace):
            traces.append(got)
            rep = analyse_trace(got)
            reports.append(rep)
            measurements.extend(rep.measurements)
        else:
            measurements.extend(got)
    if problems:
        raise InputError(problems)
    return BenchData(tuple(str(p) for p in paths), tuple(measurements), tuple(traces), tuple(reports))


def response_summaries(reports) -> tuple[ResponseSummary, ...]:
    """Pool the sine points of each actuator and find the 45 deg phase-lag frequency."""
    from asc_sizing.bench.extract import frequency_at_phase_lag

    out = []
    for actuator in sorted({r.actuator for r in reports if r.sine}):
        points = sorted((p for r in reports if r.actuator == actuator for p in r.sine), key=lambda p: p.frequency)
        ok = [p for p in points if p.usable]
        f45, note = frequency_at_phase_lag([p.frequency for p in ok], [p.lag for p in ok], PHASE_LAG_TARGET)
        out.append(ResponseSummary(actuator, tuple(points), f45, note))
    return tuple(out)
