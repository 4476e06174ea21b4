"""The data columns of fleet logs are checked where they are read (asc_sizing/io/columns.py):
types, timestamps in their own unit, missing samples counted and never turned into NaN in a
result, implausible values refused, and every trip that cannot be used named with its reason."""

from __future__ import annotations

import json
import math
import re

import pytest
from io_samples import LOG_COLUMNS, fleet_columns, write_log, write_parquet

pa = pytest.importorskip("pyarrow")

T, V, D, A = LOG_COLUMNS.split(",")


def _fleet(tmp_path, columns, metadata=None, name="fleet.parquet"):
    return write_parquet(tmp_path / name, columns, metadata)


@pytest.mark.parametrize(
    "column, values, message",
    [
        (A, [1e308] * 600, "lies beyond the plausible range of lateral_acceleration"),
        (A, pa.array([[1.0]] * 600), "holds lists (list<"),
        (A, ["1.0"] * 600, "holds text, expected numbers"),
        (V, pa.array([True] * 600), "holds true/false values, expected numbers"),
        (D, pa.array([0] * 600, pa.timestamp("ms")), "holds timestamp[ms], expected numbers"),
    ],
    ids=["1e308", "list", "strings", "bools", "timestamp-angle"],
)
def test_a_bad_column_is_exit_2_naming_it(run_cli, tmp_path, column, values, message):
    cols = fleet_columns()
    cols[column] = values
    res = run_cli(["usage", _fleet(tmp_path, cols), "--bootstrap", "10"])
    assert res.exit_code == 2, res.output  # was exit 3
    assert message in res.stderr and column in res.stderr and "Traceback" not in res.output


def test_a_timestamp_time_column_is_read_in_its_own_unit(run_cli, tmp_path):
    # 12 h at 1 Hz as timestamp[us] under a "time [s]" name: read as seconds, not as microseconds
    n, dt = 12 * 3600, 1.0
    cols = fleet_columns(n, dt)
    start = 1_700_000_000_000_000  # us since 1970
    cols[T] = pa.array([start + int(i * dt * 1e6) for i in range(n)], pa.timestamp("us"))
    res = run_cli(["usage", _fleet(tmp_path, cols), "--bootstrap", "10", "--window", "10 s", "-f", "json"])
    assert res.exit_code == 0, res.output
    d = json.loads(res.stdout)
    assert d["duration"] == pytest.approx(12 * 3600, rel=1e-12)  # n samples of dt each; was 23 years
    # 50 km/h +/- 5 km/h for 12 h: about 600 km (was 1.35e10 m)
    assert 5.5e5 < d["distance"] < 6.5e5


def test_missing_samples_are_counted_and_never_become_nan_in_the_targets(run_cli, tmp_path):
    # NaN every 7th and inf every 11th lateral-acceleration sample: every derivative window holds one
    cols = fleet_columns(3000)
    cols[A] = [math.nan if i % 7 == 0 else (math.inf if i % 11 == 0 else a) for i, a in enumerate(cols[A])]
    targets = tmp_path / "targets.yaml"
    res = run_cli(["usage", _fleet(tmp_path, cols), "--bootstrap", "10", "--window", "0.25 s", "-t", targets])
    assert res.exit_code == 2, res.output  # was exit 0, steering rate 0.0 and 'nan deg/s' in the fragment
    assert "no steering-rate sample: every Savitzky-Golay window of 0.25 s holds a missing sample" in res.stderr
    n_missing = sum(1 for i in range(3000) if i % 7 == 0 or i % 11 == 0)
    assert f"{n_missing:,} of 3,000 samples have a missing channel" in res.stderr
    assert not targets.exists()


def test_missing_samples_under_the_auto_window_are_exit_2_naming_its_length(run_cli, tmp_path):
    # the default --window auto: the refusal names the window chosen (was a TypeError, exit 3)
    cols = fleet_columns(3000)
    cols[A] = [math.nan if i % 7 == 0 else a for i, a in enumerate(cols[A])]
    res = run_cli(["usage", _fleet(tmp_path, cols), "--bootstrap", "10"])
    assert res.exit_code == 2, res.output
    refusal = r"no steering-rate sample: every Savitzky-Golay window of 0\.\d+ s holds a missing sample"
    assert re.search(refusal, res.stderr), res.stderr


def test_a_window_too_short_for_its_fit_is_exit_2_naming_the_option(run_cli, tmp_path):
    # 5 s at 1 Hz is 5 samples, too few for the quintic fit (was a ValueError, exit 3)
    res = run_cli(["usage", _fleet(tmp_path, fleet_columns(600, 1.0)), "--bootstrap", "10", "--window", "5 s"])
    assert res.exit_code == 2, res.output
    assert "--window: 5 s holds only 5 samples" in res.stderr and "--order" in res.stderr


def test_missing_samples_are_reported_per_column(run_cli, tmp_path):
    cols = fleet_columns(3000)
    cols[A] = [math.nan if 1000 <= i < 1010 else a for i, a in enumerate(cols[A])]
    res = run_cli(["usage", _fleet(tmp_path, cols), "--bootstrap", "10", "-f", "json"])
    assert res.exit_code == 0, res.output
    notes = json.loads(res.stdout)["notes"]
    assert any(f"column '{A}': 10 missing samples (NaN, infinite or null) left out" in n for n in notes), notes


def test_a_quantile_beyond_the_histogram_is_a_lower_bound_and_no_target(run_cli, tmp_path):
    # a_y of 20 m/s^2 (beyond the 15 m/s^2 histogram) on a tenth of the distance
    cols = fleet_columns(3000)
    cols[A] = [20.0 if i % 10 == 0 else a for i, a in enumerate(cols[A])]
    targets = tmp_path / "targets.yaml"
    res = run_cli(["usage", _fleet(tmp_path, cols), "--bootstrap", "10", "-f", "json", "-t", targets])
    assert res.exit_code == 2, res.output  # wrote normal_use_lateral_acceleration: '15 m/s^2' before
    assert "normal_use_lateral_acceleration: p99.9 lies beyond 14.95 m/s^2" in res.stderr
    assert "warning: p99.9 of |a_y| lies in the histogram's last bin" in res.stderr
    assert not targets.exists()
    res = run_cli(["usage", _fleet(tmp_path, cols), "--bootstrap", "10", "-f", "json"])
    assert res.exit_code == 0 and any("only a lower bound" in n for n in json.loads(res.stdout)["notes"])


@pytest.mark.parametrize(
    "times, reason",
    [
        ([0.0, 0.02, 0.04, 0.04, 0.08] + [0.1 + 0.02 * i for i in range(595)], "time repeats at sample 4"),
        ([0.02 * i for i in range(300)] + [0.02 * i - 5 for i in range(300, 600)], "time goes back at sample 301"),
    ],
    ids=["duplicated", "backwards"],
)
def test_a_trip_without_increasing_time_is_named_with_its_sample(run_cli, tmp_path, times, reason):
    cols = fleet_columns()
    cols[T] = times
    path = _fleet(tmp_path, cols)
    res = run_cli(["usage", path])
    assert res.exit_code == 2, res.output
    assert f"no usable trip: trip {path.name} ({path}) skipped: {reason} of the trip" in res.stderr


@pytest.mark.parametrize("rows, reason", [(0, "no samples"), (1, "only 1 sample")])
def test_a_trip_of_no_or_one_row_is_named(run_cli, tmp_path, rows, reason):
    cols = {k: pa.array(v[:rows], pa.float64()) for k, v in fleet_columns().items()}
    path = _fleet(tmp_path, cols, name="short.parquet")
    res = run_cli(["usage", path])
    assert res.exit_code == 2, res.output  # said only "no usable trip in the logs"
    assert f"trip short.parquet ({path}) skipped: {reason}; a trip needs at least 8" in res.stderr


def test_a_window_longer_than_every_trip_is_exit_2(run_cli, tmp_path):
    res = run_cli(["usage", write_log(tmp_path / "log.csv", n=300), "--window", "30 s"])
    assert res.exit_code == 2, res.output
    assert "the --window of 30 s is longer than every trip (the longest has 6 s)" in res.stderr  # 300 x 0.02 s


def test_units_in_field_metadata_read_as_in_names(run_cli, tmp_path):
    # the same fleet, units once in the column names, once in the Parquet field metadata under bare
    # names (the bench records' convention): the same statistics
    cols = fleet_columns(3000)
    bare = {k.split(" [")[0]: v for k, v in cols.items()}
    meta = {k.split(" [")[0]: {"unit": k.split("[")[1].rstrip("]")} for k in cols}
    named = run_cli(["usage", _fleet(tmp_path, cols, name="a.parquet"), "--bootstrap", "10", "-f", "json"])
    tagged = run_cli(["usage", _fleet(tmp_path, bare, meta, name="a.parquet"), "--bootstrap", "10", "-f", "json"])
    assert named.exit_code == tagged.exit_code == 0, tagged.output
    strip = lambda d: {k: v for k, v in json.loads(d).items() if k not in ("dataset", "date")}  # noqa: E731
    assert strip(named.stdout) == strip(tagged.stdout)
    meta[V.split(" [")[0]] = {"unit": "kg"}
    res = run_cli(["usage", _fleet(tmp_path, bare, meta), "--bootstrap", "10"])
    assert res.exit_code == 2 and "speed [kg]" in res.stderr and "expected m/s" in res.stderr
