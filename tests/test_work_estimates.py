"""One work estimate before every data-sized run: drive logs, manoeuvres, fleet statistics,
tolerance and design-space batches are refused above their caps, with the estimate, before
anything is allocated (they used to end in a MemoryError, exit 3, or run for hours)."""

from __future__ import annotations

import pytest
from io_samples import write_log, write_spec

DRIVE_STEPS = 10_000_000  # the documented default of asc drive --max-steps


def _log(path, rows, header="time [s],lateral_acceleration [m/s^2]"):
    path.write_text(header + "\n" + "\n".join(",".join(map(str, r)) for r in rows) + "\n", encoding="utf-8")
    return path


def test_a_long_drive_log_is_refused_with_its_estimate(run_cli, tmp_path):
    # two rows 10^6 s apart at the 1 ms control step: 10^9 + 1 steps
    res = run_cli(["drive", _log(tmp_path / "long.csv", [(0, 1), (1e6, 2)])])
    assert res.exit_code == 2, res.output
    assert "would take 1,000,000,001 control steps (about 60 s of computing, about 186 GiB of memory)" in res.stderr
    assert f"more than the cap of {DRIVE_STEPS:,}" in res.stderr and "MemoryError" not in res.stderr


def test_a_csv_log_too_large_to_parse_within_the_memory_cap_is_refused_before_it_is_read(run_cli, tmp_path):
    # 20,000 rows of about 30 bytes: 24 bytes of memory a byte estimate about 14 MB for its rows
    log = write_log(tmp_path / "log.csv", 20_000, 0.001)
    size = log.stat().st_size
    res = run_cli(["--max-memory", "4MB", "drive", log, "--python"])
    assert res.exit_code == 2, res.output
    assert f"reading {log} ({size:,} bytes) as rows of text would take {size:,} bytes" in res.stderr
    assert "more than the memory cap of 3.81 MiB" in res.stderr and "give the log as Parquet" in res.stderr
    res = run_cli(["--max-memory", "4MB", "usage", log, "--bootstrap", "10"])
    assert res.exit_code == 2 and "as rows of text" in res.stderr, res.output


def test_a_log_in_the_wrong_time_unit_is_refused(run_cli, tmp_path):
    # seconds written under an hour header: 30 "h" = 108,000 s = 1.08e8 steps
    rows = [(t / 100, 0.5) for t in range(3001)]
    res = run_cli(["drive", _log(tmp_path / "h.csv", rows, "time [h],lateral_acceleration [m/s^2]")])
    assert res.exit_code == 2 and "would take 108,000,001 control steps" in res.stderr


@pytest.mark.parametrize(
    "row, cell, message",
    [
        ((1, 1e5 * 9.80665), "3:3", "980665 (980665 m/s^2) lies beyond the plausible range of lateral_acceleration"),
        ((1e300, 1), "3:1", "1e+300 (1e+300 s) lies beyond the plausible range of time"),
        ((1, 1e308), "3:3", "1e+308 (1e+308 m/s^2) lies beyond"),
    ],
)
def test_implausible_log_values_are_refused_at_their_cell(run_cli, tmp_path, row, cell, message):
    path = _log(tmp_path / "x.csv", [(0, 0), row, (2e300 if row[0] > 1 else 2, 0)])
    res = run_cli(["drive", path])
    assert res.exit_code == 2, res.output
    assert res.error_lines()[0].startswith(f"error: {path}:{cell}: ") and message in res.stderr


def test_the_drive_cap_can_be_raised(run_cli, tmp_path):
    log = _log(tmp_path / "short.csv", [(0, 0.5), (0.5, 1.0)])  # 501 control steps
    assert run_cli(["drive", log, "--python", "--max-steps", "400"]).exit_code == 2
    res = run_cli(["drive", log, "--python", "--max-steps", "600", "-f", "json"])
    assert res.exit_code == 0, res.output


@pytest.mark.parametrize(
    "old, new, manoeuvre, unit",
    [
        ("distance: 20 km", "distance: 1e9 m", "roads", "metres of road"),
        ("ramp_rate: 0.1 m/s^3", "ramp_rate: 1e-9 m/s^3", "iso4138", "control steps"),
        ("lane_change_speed: 60 km/h", "lane_change_speed: 1e-6 km/h", "iso3888-1", "control steps"),
    ],
)
def test_a_manoeuvre_of_the_spec_is_bounded_too(run_cli, tmp_path, old, new, manoeuvre, unit):
    spec = write_spec(tmp_path / "drive.yaml", "configs/reference-drive.yaml")
    spec.write_text(spec.read_text(encoding="utf-8").replace(old, new, 1), encoding="utf-8")
    res = run_cli(["drive", "-c", spec, "-m", manoeuvre])
    assert res.exit_code == 2, res.output
    assert f"the {manoeuvre} drive would take" in res.stderr and unit in res.stderr


# ---------------------------------------------------------------- fleet statistics
def test_a_time_column_in_the_wrong_unit_is_refused(run_cli, tmp_path):
    # seconds under a nanosecond header: a 0.02 s step reads as 2e-11 s, the 0.25 s window as 1.25e10 samples
    log = write_log(tmp_path / "log.csv")
    log.write_text(log.read_text().replace("time [s]", "time [ns]"))
    res = run_cli(["usage", log, "--bootstrap", "10"])
    assert res.exit_code == 2, res.output
    assert "the --jerk-window of 0.25 s spans 12,500,000,000 samples" in res.stderr
    assert "is the unit of the time column right?" in res.stderr


@pytest.mark.parametrize(
    "option, message",
    [
        (["--window", "1e9"], "--window: must be at most 60 s, got '1e9'"),
        (["--window", "inf"], "--window: "),
        (["--window", "nan"], "--window: "),
        (["--window", "0"], "--window: must be positive"),
        (["--min-speed", "-5"], "--min-speed: must be zero or more"),
        (["--min-speed", "1e9 km/h"], "--min-speed: must be at most 400 km/h"),
        (["--workers", "1000000"], "--workers must lie between 1 and"),
        (["--threads", "0"], "--threads must lie between 1 and"),
        (["--bootstrap", "1000000000"], "the bootstrap of 1,000,000,000 resamples over 1 trips would take"),
    ],
)
def test_fleet_options_are_bounded(run_cli, tmp_path, option, message):
    res = run_cli(["usage", write_log(tmp_path / "log.csv"), *option])
    assert res.exit_code == 2, res.output
    assert message in res.stderr and "Traceback" not in res.output


def test_the_memory_cap_is_an_option_of_every_command(run_cli, tmp_path):
    log = write_log(tmp_path / "log.csv")
    res = run_cli(["--max-memory", "100KiB", "usage", log, "--bootstrap", "10"])
    assert res.exit_code == 2 and "more than the memory cap of 100 KiB" in res.stderr
    assert "asc --max-memory SIZE" in res.stderr
    assert run_cli(["--max-memory", "lots", "size"]).exit_code == 2


# ---------------------------------------------------------------- design batches
def test_a_tolerance_batch_is_estimated_before_it_is_drawn(run_cli, tmp_path):
    tol = write_spec(tmp_path / "tol.yaml", "configs/tolerances.yaml")
    res = run_cli(["tolerance", tol, "--samples", "1000000000"])
    assert res.exit_code == 2, res.output
    assert "design points" in res.stderr and "raise --max-steps" in res.stderr
    res = run_cli(["tolerance", tol, "--samples", "16", "--sobol-base", str(2**41)])
    assert res.exit_code == 2 and "--sobol-base must be a power of two" in res.stderr


def test_an_exploration_is_estimated(run_cli):
    res = run_cli(["explore", "--vary", "vehicle.sprung_mass=1500:2000", "--points", "101", "--max-steps", "100"])
    assert res.exit_code == 2 and "would take 102 design points" in res.stderr


def test_the_fleet_statistics_of_a_report_are_estimated_like_asc_usage(tmp_path):
    # asc report --fleet and asc figures --fleet reach the bootstrap through fleet_statistics,
    # which used to skip the estimate asc usage makes: 2,000 resamples need about 53 MB here
    from asc_sizing.io.work import WorkError, set_memory_cap
    from asc_sizing.usage.params import UsageParams
    from asc_sizing.usage.run import fleet_statistics

    set_memory_cap(1_000_000)
    try:
        with pytest.raises(WorkError, match="the bootstrap of 2,000 resamples over 1 trips would take"):
            fleet_statistics([write_log(tmp_path / "log.csv")], UsageParams(bootstrap=2000))
    finally:
        set_memory_cap(None)
