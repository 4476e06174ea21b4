"""The fused block pass of the fleet statistics against the numpy block, and how runs are placed.

:func:`asc_sizing.usage._kernel.block_pass` (compiled) must give every trip summary bit for bit as
the numpy block does (histograms, sums, counts, maxima, events), on clean logs and on logs with
missing values, time gaps and a time step backwards. Placement: trips are grouped by vehicle for
Dask, a small fleet given ``--workers`` stays in-process, a local cluster is started once.
"""

from __future__ import annotations

import importlib
import warnings

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from asc_sizing.output.json.usage import to_dict
from asc_sizing.schema.loader import load_config
from asc_sizing.usage.params import UsageParams
from asc_sizing.usage.run import summarise_trip, vehicle_of, vehicle_tasks
from asc_sizing.usage.sources import discover
from asc_sizing.usage.stats import merge
from asc_sizing.usage.synth import FleetPlan, Sensors, TripPlan, VehicleModel, write_fleet
from asc_sizing.usage.trip import Layout

pytest.importorskip("numba")
PARAMS = UsageParams(bootstrap=50)
usage_run = importlib.import_module("asc_sizing.usage.run")  # the module (the package exports its run())


@pytest.fixture(scope="module")
def fleet(tmp_path_factory):
    """12 trips of 4 vehicles at 50 Hz, several blocks each."""
    cfg, _, _ = load_config(None)
    roads = ["urban", "rural", "mountain", "highway"]
    trips = [TripPlan(f"V{i % 4:03d}", f"T{i:04d}", roads[i % 4], 700.0 + 113 * i, (3, i % 4, i)) for i in range(12)]
    plan = FleetPlan(VehicleModel.from_spec(cfg), Sensors(rate=50.0), trips, 3, 4.0)
    return write_fleet(tmp_path_factory.mktemp("fleet") / "fleet", plan)


def _same(a, b) -> None:
    assert a.key == b.key and a.notes == b.notes
    if a.vector is None:
        assert b.vector is None
        return
    assert np.array_equal(a.vector, b.vector), np.flatnonzero(a.vector != b.vector)
    assert np.array_equal(a.events, b.events)


def test_fused_pass_equals_the_numpy_block_on_a_fleet(fleet):
    for src in discover([fleet]):
        _same(summarise_trip(src, PARAMS, compiled=False), summarise_trip(src, PARAMS, compiled=True))


def _log(path, t, v_kmh, steer_deg, ay):
    table = pa.table(
        {
            "time [s]": t,
            "speed [km/h]": v_kmh,
            "steering_angle [deg]": steer_deg,
            "lateral_acceleration [m/s^2]": ay,
        }
    )
    pq.write_table(table, path, row_group_size=5000)
    return path


@pytest.fixture
def damaged(tmp_path):
    """A 40,000-sample log with dropouts of single channels, a NaN run, time gaps and a stop."""
    rng = np.random.default_rng(4)
    n = 40_000
    t = np.arange(n) * 0.02
    t[12_000:] += 0.5  # a gap
    t[30_001:] += 0.07  # a short gap (above 1.5 steps)
    v = 60.0 + 30.0 * np.sin(t / 40.0)
    v[20_000:21_000] = 3.0  # below the minimum speed
    steer = 40.0 * np.sin(t / 3.0) + rng.normal(0.0, 0.5, n)
    ay = 2.0 * np.sin(t / 3.0) + rng.normal(0.0, 0.05, n)
    steer[rng.choice(n, 40, replace=False)] = np.nan
    ay[5_000:5_030] = np.nan
    v[rng.choice(n, 20, replace=False)] = np.inf
    return _log(tmp_path / "damaged.parquet", t, v, steer, ay)


def test_fused_pass_equals_the_numpy_block_on_a_damaged_log(damaged):
    (src,) = discover([damaged])
    a, b = summarise_trip(src, PARAMS, compiled=False), summarise_trip(src, PARAMS, compiled=True)
    _same(a, b)
    L = Layout.of(PARAMS)
    assert a.vector[L["gaps"]] >= 2 and a.vector[L["finite"]] < a.vector[L["samples"]]
    assert a.events.shape[0] > 0


def test_fused_pass_reports_time_going_backwards_as_the_numpy_block(tmp_path):
    n = 30_000
    t = np.arange(n) * 0.02
    t[25_000] = t[24_998]
    path = _log(tmp_path / "back.parquet", t, np.full(n, 50.0), np.zeros(n), np.zeros(n))
    (src,) = discover([path])
    a, b = summarise_trip(src, PARAMS, compiled=False), summarise_trip(src, PARAMS, compiled=True)
    assert a.vector is None
    assert "time goes back at sample 25,001 of the trip (t = 499.96 s after 499.98 s)" in a.notes[0]
    _same(a, b)


def test_tasks_keep_each_vehicles_trips_together(fleet):
    sources = discover([fleet])
    tasks = vehicle_tasks(sources, 3)
    assert len(tasks) == 3
    assert sorted(s.key for t in tasks for s in t) == sorted(s.key for s in sources)
    for task in tasks:
        for other in tasks:
            if other is not task:
                assert not {vehicle_of(s.key) for s in task} & {vehicle_of(s.key) for s in other}
    assert vehicle_of("fleet/vehicle=V01/trip=T0003") == "fleet/vehicle=V01"
    assert vehicle_of("drive.parquet") == "drive.parquet"


def test_a_small_fleet_given_workers_stays_in_process_with_the_same_result(fleet):
    pytest.importorskip("distributed")
    sources = discover([fleet])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        local = usage_run.run(sources, PARAMS, workers=2)
    assert any(issubclass(w.category, usage_run.InProcessNotice) for w in caught)
    on_dask = usage_run.run_dask(sources, PARAMS, workers=2, processes=False)
    assert to_dict(merge(local, PARAMS)) == to_dict(merge(on_dask, PARAMS))  # the JSON document


def test_a_local_cluster_is_started_once(fleet):
    pytest.importorskip("distributed")
    first = usage_run.local_client(2, processes=False)
    assert usage_run.local_client(2, processes=False) is first
