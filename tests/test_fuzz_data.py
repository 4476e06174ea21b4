"""Property-based fuzzing of the data a command reads and of the options that size its work:
drive logs, fleet Parquet (dtypes, NaN/inf, gaps, timestamps, units in names and metadata), the
tolerance and explore options. Every run exits 0, 1 or 2 -- never 3 (an internal error), never a
traceback -- and holds a bounded amount of memory (numpy's allocations are traced).

A handful of examples per property run with every test run; ``-m slow`` runs the long corpora
(``ASC_FUZZ_EXAMPLES`` sets their size). The seed is fixed (``derandomize``)."""

from __future__ import annotations

import math
import os
import tracemalloc

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from io_samples import ROOT

from asc_sizing.cli import app

LONG = int(os.environ.get("ASC_FUZZ_EXAMPLES", "150"))
PEAK_BYTES = 600 * 2**20  # a run of these small inputs holds far less; a runaway one far more


def _run(args) -> None:
    """Run ``asc ARGS`` and hold it to the contract (exit 0/1/2, no traceback, bounded memory)."""
    from typer.testing import CliRunner

    tracemalloc.start()
    try:
        res = CliRunner().invoke(app, [str(a) for a in args], catch_exceptions=True)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    if res.exception is not None and not isinstance(res.exception, SystemExit):
        raise res.exception
    assert res.exit_code in (0, 1, 2), f"exit {res.exit_code}: {res.stderr[-600:]}"
    assert "Traceback" not in res.stdout + res.stderr
    assert peak < PEAK_BYTES, f"{peak / 2**20:.0f} MiB held"


def _settings(n: int):
    return settings(
        max_examples=n,
        deadline=None,
        derandomize=True,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture, HealthCheck.data_too_large],
    )


# ---------------------------------------------------------------- values
NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.sampled_from([0.0, -0.0, 1e-300, 1e300, -1e308, 1e308, 5e-324, 9.80665e5, 1e12, 1.7e9]),
    st.floats(min_value=-10, max_value=10),
)
TIME_UNITS = st.sampled_from(["s", "ms", "us", "ns", "h", "min", "kg", "", "m/s"])
AY_UNITS = st.sampled_from(["m/s^2", "g0", "mm/s^2", "m/s", "g"])
SPEED_UNITS = st.sampled_from(["km/h", "m/s", "mph", "rad"])


@st.composite
def drive_logs(draw):
    n = draw(st.integers(0, 40))
    dt = draw(st.sampled_from([0.01, 0.001, 1.0, 1e-9, 1e3, -0.01, 0.0]))
    t0 = draw(st.sampled_from([0.0, 1.7e9, -5.0, 1e300]))
    times = [t0 + i * dt for i in range(n)]
    for i in draw(st.lists(st.integers(0, max(n - 1, 0)), max_size=3)):
        if times:
            times[i] = draw(NUMBERS)  # a gap, a step back, a NaN
    ay = [draw(NUMBERS) if draw(st.integers(0, 5)) == 0 else 2.0 * math.sin(i / 5) for i in range(n)]
    header = [f"time [{draw(TIME_UNITS)}]", f"lateral_acceleration [{draw(AY_UNITS)}]"]
    rows = [[times[i], ay[i]] for i in range(n)]
    if draw(st.booleans()):
        header.append(f"speed [{draw(SPEED_UNITS)}]")
        for r in rows:
            r.append(draw(st.sampled_from([50.0, -50.0, 0.0, 1e9, math.nan])))
    return ",".join(header) + "\n" + "".join(",".join(repr(v) for v in r) + "\n" for r in rows)


def _drive(tmp_path, text):
    log = tmp_path / "log.csv"
    log.write_text(text, encoding="utf-8")
    _run(["drive", log, "--python", "--max-steps", "20000", "-f", "json"])


@_settings(5)
@given(text=drive_logs())
@example(text="time [s],lateral_acceleration [m/s^2]\n0,1\n1000000,2\n")  # was a MemoryError
@example(text="time [s],lateral_acceleration [m/s^2]\n0,0\n1,1e308\n2,-1e308\n")  # was exit 3
def test_drive_logs_never_crash(tmp_path, text):
    _drive(tmp_path, text)


@pytest.mark.slow
@_settings(LONG)
@given(text=drive_logs())
def test_drive_logs_never_crash_long(tmp_path, text):
    _drive(tmp_path, text)


# ---------------------------------------------------------------- fleet Parquet
@st.composite
def fleet_tables(draw):
    pa = pytest.importorskip("pyarrow")
    n = draw(st.sampled_from([0, 1, 7, 40, 600]))
    dt = draw(st.sampled_from([0.02, 1.0, 1e-7, 0.0]))
    t = [i * dt for i in range(n)]
    if n and draw(st.booleans()):
        k = draw(st.integers(0, n - 1))
        t = t[:k] + [x + draw(st.sampled_from([30.0, -1.0, 0.0])) for x in t[k:]]  # a gap or a step back
    base = {
        "time": t,
        "speed": [50.0 + (i % 13) for i in range(n)],
        "steering_angle": [30.0 * math.sin(i / 9) for i in range(n)],
        "lateral_acceleration": [2.0 * math.sin(i / 9) for i in range(n)],
    }
    units = {"time": "s", "speed": "km/h", "steering_angle": "deg", "lateral_acceleration": "m/s^2"}
    columns, metadata = {}, {}
    for ch, values in base.items():
        pattern = draw(st.sampled_from(["clean", "nan7", "inf11", "null", "huge", "one"]))
        if pattern == "nan7":
            values = [math.nan if i % 7 == 0 else v for i, v in enumerate(values)]
        elif pattern == "inf11":
            values = [math.inf if i % 11 == 0 else v for i, v in enumerate(values)]
        elif pattern == "huge":
            values = [1e308 if i % 50 == 0 else v for i, v in enumerate(values)]
        elif pattern == "one" and n:
            values = [draw(NUMBERS)] + values[1:]
        dtype = draw(
            st.sampled_from(
                ["float64", "float32", "int32", "int64", "timestamp", "duration", "string", "bool", "list", "null"]
            )
            if draw(st.integers(0, 3)) == 0
            else st.just("float64")
        )
        if pattern == "null":
            arr = pa.array([None if i % 5 == 0 else v for i, v in enumerate(values)], pa.float64())
        elif dtype in ("float64", "float32"):
            arr = pa.array(values, getattr(pa, dtype)())
        elif dtype in ("int32", "int64"):
            arr = pa.array([int(v) if math.isfinite(v) and abs(v) < 2**31 else 0 for v in values], getattr(pa, dtype)())
        elif dtype in ("timestamp", "duration"):
            unit = draw(st.sampled_from(["s", "ms", "us", "ns"]))
            scale = {"s": 1, "ms": 1e3, "us": 1e6, "ns": 1e9}[unit]
            ints = [int(v * scale) if math.isfinite(v) and abs(v * scale) < 2**62 else 0 for v in values]
            arr = pa.array(ints, pa.timestamp(unit) if dtype == "timestamp" else pa.duration(unit))
        elif dtype == "string":
            arr = pa.array([repr(v) for v in values], pa.string())
        elif dtype == "bool":
            arr = pa.array([v > 0 for v in values], pa.bool_())
        elif dtype == "list":
            arr = pa.array([[v] for v in values], pa.list_(pa.float64()))
        else:
            arr = pa.nulls(n)
        where = draw(st.sampled_from(["name", "metadata", "none", "wrong"]))
        unit = units[ch] if where != "wrong" else draw(st.sampled_from(["kg", "s", "deg", "m"]))
        name = f"{ch} [{unit}]" if where in ("name", "wrong") else ch
        columns[name] = arr
        if where == "metadata":
            metadata[name] = {"unit": unit}
    return columns, metadata


def _usage(tmp_path, table):
    from io_samples import write_parquet

    columns, metadata = table
    path = write_parquet(tmp_path / "fleet.parquet", columns, metadata)
    _run(["usage", path, "--bootstrap", "10", "-f", "json", "-t", tmp_path / "t.yaml"])


@_settings(10)
@given(table=fleet_tables())
def test_fleet_parquet_never_crashes(tmp_path, table):
    _usage(tmp_path, table)


@pytest.mark.slow
@_settings(LONG)
@given(table=fleet_tables())
def test_fleet_parquet_never_crashes_long(tmp_path, table):
    _usage(tmp_path, table)


# ---------------------------------------------------------------- tolerance and explore options
TOLERANCE_OPTIONS = st.fixed_dictionaries(
    {},
    optional={
        "--samples": st.sampled_from(["0", "1", "7", "64", "-3", "1e9", "nan", "1000000000000"]),
        "--sobol-base": st.sampled_from(["16", "3", "0", "-8", "1099511627776", "2199023255552"]),
        "--min-probability": st.sampled_from(["0.5", "-1", "2", "nan", "inf", "0"]),
        "--seed": st.sampled_from(["0", "-1", "99999999999999999999", "x"]),
        "--max-steps": st.sampled_from(["1", "100", "0"]),
    },
)


def _tolerance(tmp_path, options):
    spec = tmp_path / "tol.yaml"
    spec.write_bytes((ROOT / "configs" / "tolerances.yaml").read_bytes())
    args = ["tolerance", spec, "-f", "json", "--max-steps", "3000"]
    for k, v in options.items():
        args += [k, v]
    _run(args)


@_settings(3)
@given(options=TOLERANCE_OPTIONS)
def test_tolerance_options_never_crash(tmp_path, options):
    _tolerance(tmp_path, options)


@pytest.mark.slow
@_settings(max(LONG // 5, 10))
@given(options=TOLERANCE_OPTIONS)
def test_tolerance_options_never_crash_long(tmp_path, options):
    _tolerance(tmp_path, options)


PATHS = st.sampled_from(
    [
        "vehicle.sprung_mass",
        "actuators.front.gear.ratio",
        "actuators.front.gear.eta_p",
        "actuators.rear.motor.torque_constant",
        "simulation.sine_cycles",
        "no.such.path",
        "actuators.front.motor_design.candidate_poles",
    ]
)
BOUNDS = st.sampled_from(["1500", "2000", "0", "-1", "nan", "inf", "1e308", "0.5", "1e-300", "100 kg", "3 m", ""])


@st.composite
def vary_options(draw):
    args = []
    for _ in range(draw(st.integers(1, 3))):
        args += ["--vary", f"{draw(PATHS)}={draw(BOUNDS)}:{draw(BOUNDS)}"]
    args += ["--points", draw(st.sampled_from(["2", "3", "1", "0", "402", "-5", "1e9"]))]
    if draw(st.booleans()):
        args += ["--sample", draw(st.sampled_from(["grid", "sobol", "other"]))]
    return args


def _explore(options):
    _run(["explore", *options, "-f", "json", "--max-steps", "50"])


@_settings(6)
@given(options=vary_options())
def test_explore_options_never_crash(options):
    _explore(options)


@pytest.mark.slow
@_settings(LONG)
@given(options=vary_options())
def test_explore_options_never_crash_long(options):
    _explore(options)
