"""Fleet-log statistics (asc usage): Savitzky-Golay derivative, weighting and quantiles against
hand calculations, merge invariance in-process and on a two-worker dask.distributed cluster,
estimates against the synthetic generator's noise-free truth, bad logs, the targets overlay."""

from __future__ import annotations

import json
import math
import random
from dataclasses import replace

import numpy as np
import pytest
from conftest import needs

from asc_sizing.constants import RAD_PER_DEG
from asc_sizing.schema.loader import load_config
from asc_sizing.usage.params import KMH, UsageParams
from asc_sizing.usage.run import partitions, run_dask, summarise_partition
from asc_sizing.usage.sg import derivative_coefficients, savgol_derivative
from asc_sizing.usage.sources import discover
from asc_sizing.usage.stats import histogram_quantiles, merge
from asc_sizing.usage.synth import FleetPlan, Sensors, TripPlan, VehicleModel, logged, trip_signals, write_fleet
from asc_sizing.usage.trip import TripAccumulator

pytestmark = needs("pyarrow")  # the fleet logs are Parquet files

from conftest import FLEET_FIGURES  # noqa: E402

PARAMS = UsageParams(bootstrap=300, chunk=4096)
COLS = ["time [s]", "speed [km/h]", "steering_angle [deg]", "lateral_acceleration [m/s^2]"]


# ---------------------------------------------------------------- Savitzky-Golay
def test_sg_coefficients_match_scipy():
    signal = pytest.importorskip("scipy.signal")
    for n, order in ((13, 3), (25, 3), (7, 2)):
        ours = derivative_coefficients(n, order)
        # scipy's "conv" coefficients are reversed relative to a dot product over the window
        ref = signal.savgol_coeffs(n, order, deriv=1, use="dot")
        np.testing.assert_allclose(ours, ref, atol=1e-12)


def test_sg_derivative_against_analytic():
    dt, n = 0.02, 13
    t = np.arange(0, 10, dt)
    c = derivative_coefficients(n, 3)
    h = n // 2
    # a cubic is reproduced exactly by a degree-3 fit
    x = 0.3 * t**3 - 2 * t**2 + t
    d = savgol_derivative(x, dt, c)
    np.testing.assert_allclose(d, (0.9 * t**2 - 4 * t + 1)[h:-h], rtol=0, atol=1e-8)
    # a 1 Hz steering sine (amplitude 30 deg: peak rate 188 deg/s): the degree-3 fit over
    # 0.26 s misses the slope by the window's truncation error, which for a sine is
    # (w h dt)^4 / 120 * (some O(1) factor); here below 0.2 % of the amplitude of the rate
    w, A = 2 * math.pi, 30 * RAD_PER_DEG
    x = A * np.sin(w * t)
    d = savgol_derivative(x, dt, c)
    exact = (A * w * np.cos(w * t))[h:-h]
    assert np.max(np.abs(d - exact)) < 2e-3 * A * w


@pytest.mark.parametrize("n, order", [(13, 3), (15, 5), (31, 5), (7, 3)])
def test_sg_gain_matches_scipy_frequency_response(n, order):
    """gain() against scipy's own Savitzky-Golay weights and frequency response (freqz)."""
    signal = pytest.importorskip("scipy.signal")
    from asc_sizing.usage.sg import gain

    dt = 0.02
    f = np.array([0.5, 1.0, 2.0, 3.0, 4.5])
    c = signal.savgol_coeffs(n, order, deriv=1, delta=dt, use="dot")
    _, H = signal.freqz(c[::-1], worN=2 * np.pi * f * dt)
    # the two weight sets agree to a few 1e-12 (least squares by pseudo-inverse here, by lstsq there)
    np.testing.assert_allclose(gain(n, order, f, dt), np.abs(H) / (2 * np.pi * f), rtol=1e-10)


def test_sg_window_rule_meets_the_bias_at_3_hz():
    """The steering window from the sample rate: order 5, widest window with at most 1 % bias at
    3 Hz -- 9, 15 and 31 samples at 25, 50 and 100 Hz; the next wider window misses the bound."""
    from asc_sizing.usage.sg import gain

    for rate, samples in ((25.0, 9), (50.0, 15), (100.0, 31)):
        f = UsageParams().steering_filter(1.0 / rate)
        assert (f.samples, f.order, f.meets_bias) == (samples, 5, True), rate
        assert 0.99 <= f.gain_at_bandwidth <= 1.0
        assert gain(samples + 2, 5, 3.0, 1.0 / rate) < 0.99
    # the jerk keeps its own cubic 0.25 s filter: 13 samples at 50 Hz
    j = UsageParams().jerk_filter(0.02)
    assert (j.samples, j.order) == (13, 3)


def _two_sine_quantile(a1: float, a2: float, q: float, m: int = 2000) -> float:
    """Exact q-quantile of |a1 cos(th1) + a2 cos(th2)| for independent uniform phases, on a dense
    m x m midpoint grid of the two phases (the distribution of |omega| over a long record of two
    incommensurate sines)."""
    th = (np.arange(m) + 0.5) * 2 * np.pi / m
    x = np.abs(a1 * np.cos(th)[:, None] + a2 * np.cos(th)[None, :]).ravel()
    return float(np.quantile(x, q))


def test_design_steering_rate_of_2_to_3_hz_steering_is_not_biased_low(tmp_path, run_cli):
    """Steering 4 deg at 2 Hz + 3 deg at 2.83 Hz (incommensurate) for 600 s at 50 Hz, end to end
    through `asc usage`: the p97.7 of |steering rate| within 1 % of the exact value of the phase
    distribution; the former default filter (0.25 s, cubic) reads it 2.85 % low."""
    fs, T = 50.0, 600.0
    t = np.arange(int(T * fs)) / fs
    A1, f1, A2, f2 = 4.0, 2.0, 3.0, 2.0 * math.sqrt(2.0)
    delta = A1 * np.sin(2 * np.pi * f1 * t) + A2 * np.sin(2 * np.pi * f2 * t + 0.7)  # [deg]
    exact = _two_sine_quantile(A1 * 2 * np.pi * f1, A2 * 2 * np.pi * f2, 0.977)  # [deg/s]
    assert exact == pytest.approx(99.873, rel=1e-4)
    log = _csv(tmp_path / "two-sines.csv", t, np.full_like(t, 60.0), delta, np.full_like(t, 1.0))
    found = {}
    for name, extra in (("auto", []), ("old", ["--window", "0.25", "--order", "3"])):
        r = run_cli(["usage", log, "--bootstrap", "10", "--format", "json", *extra])
        assert r.exit_code == 0, r.output
        d = json.loads(r.stdout)
        found[name] = d["steering_rate"]["quantiles"]["p97_7"]
        if name == "auto":
            steer = d["method"]["derivative"]["steering"]
            assert (steer["samples"], steer["order"]) == (15, 5)
    assert found["auto"] / exact - 1.0 == pytest.approx(0.0, abs=0.01)
    assert found["old"] / exact - 1.0 == pytest.approx(-0.0285, abs=0.002)


# ---------------------------------------------------------------- weighting, bins, quantiles
def _csv(path, t, v_kmh, steer_deg, ay):
    lines = [",".join(COLS)] + [f"{a:.6f},{b:.6f},{c:.6f},{d:.6f}" for a, b, c, d in zip(t, v_kmh, steer_deg, ay)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def test_distance_weighting_and_minimum_speed(tmp_path):
    # three 10 s blocks at 50 Hz: 36 km/h with a_y 1.01, 72 km/h with 3.01, 5 km/h with 5.01
    n = 500
    t = np.arange(3 * n) * 0.02
    v = np.repeat([36.0, 72.0, 5.0], n)
    ay = np.repeat([1.01, 3.01, 5.01], n)
    f = _csv(tmp_path / "hand.csv", t, v, np.zeros_like(t), ay)
    res = merge(summarise_partition(discover([f]), PARAMS), PARAMS)
    # distances: 10 m/s * 10 s = 100 m and 200 m; the 5 km/h block is below 10 km/h
    assert res.distance_used == pytest.approx(300.0, rel=1e-12)
    lat = res.lateral_acceleration
    assert lat.mean == pytest.approx((1.01 * 100 + 3.01 * 200) / 300, rel=1e-12)
    assert lat.sd == pytest.approx(math.sqrt(100 * 200) / 300 * 2.0, rel=1e-9)
    assert lat.rms == pytest.approx(math.sqrt((1.01**2 * 100 + 3.01**2 * 200) / 300), rel=1e-12)
    # p50 lies in bin [3.00, 3.05) holding 2/3 of the distance: 3.00 + (0.5 - 1/3) / (2/3) * 0.05
    assert lat.quantiles["p50"] == pytest.approx(3.0125, abs=1e-12)
    share = np.array(lat.distance_share)
    assert share[20] == pytest.approx(1 / 3) and share[60] == pytest.approx(2 / 3) and share[100] == 0


def test_histogram_quantiles_hand_case():
    H = np.zeros(10)
    H[2], H[5] = 1.0, 3.0  # a quarter of the weight in [2, 3), three quarters in [5, 6)
    q = histogram_quantiles(H, 1.0, [10.0, 25.0, 50.0, 100.0])
    np.testing.assert_allclose(q, [2.4, 3.0, 5.0 + (0.5 - 0.25) / 0.75, 6.0], atol=1e-12)


# ---------------------------------------------------------------- the jerk relation
def test_jerk_relation_exact_line():
    # a_y = c * delta at every sample, so with the same filter for both derivatives jerk = c * omega
    # and each event's peaks lie on y = c x
    params = replace(PARAMS, sg_window=PARAMS.jerk_window, sg_order=PARAMS.jerk_order)
    c = 3.0  # m/s^3 per rad/s
    dt = 0.02
    t = np.arange(0, 120, dt)
    delta = np.zeros_like(t)
    rng = np.random.default_rng(3)
    for t0 in np.arange(5, 115, 6.0):
        A, T = rng.uniform(0.2, 1.5), rng.uniform(1.0, 2.5)
        m = (t >= t0) & (t <= t0 + T)
        ph = 2 * math.pi * (t[m] - t0) / T
        delta[m] += A * np.sin(ph) * np.sin(ph / 2) ** 2
    acc = TripAccumulator("exact", params)
    acc.feed(np.vstack([t, np.full_like(t, 60 * KMH), delta, c * delta]))
    res = merge([acc.finish()], params)
    j = res.jerk_relation
    assert j.events >= 18
    assert j.slope == pytest.approx(c * RAD_PER_DEG, rel=1e-9)  # per deg/s
    assert j.intercept == pytest.approx(0.0, abs=1e-9)
    # the events' points are (deg/s, m/s^3, km/h): the trip runs at 60 km/h throughout
    np.testing.assert_allclose(j.points[:, 2], 60.0, rtol=1e-12)


# ---------------------------------------------------------------- synthetic fleet
@pytest.fixture(scope="module")
def fleet(tmp_path_factory):
    """24 short trips (four road classes) of the reference vehicle at 25 Hz."""
    cfg, _, _ = load_config(None)
    roads = ["urban", "rural", "mountain", "highway"]
    trips = [TripPlan(f"V{i % 4:03d}", f"T{i:04d}", roads[i % 4], 420.0 + 37 * i, (11, i % 4, i)) for i in range(24)]
    plan = FleetPlan(VehicleModel.from_spec(cfg), Sensors(rate=25.0), trips, 11, 4.0)
    out = write_fleet(tmp_path_factory.mktemp("fleet") / "fleet", plan)
    return out, plan


@pytest.fixture(scope="module")
def merged(fleet):
    """The statistics of the whole fleet, in this process (one partition)."""
    out, _ = fleet
    return merge(summarise_partition(discover([out]), PARAMS), PARAMS)


def _key_stats(res):
    return (
        res.lateral_acceleration.distance_share,
        res.steering_rate.distance_share,
        res.lateral_acceleration.quantiles,
        res.steering_rate.quantiles,
        res.lateral_acceleration.ci95,
        res.steering_rate.ci95,
        res.jerk_relation.slope,
        res.jerk_relation.at_design_steering_rate,
        res.distance,
    )


def test_jerk_fit_errors_from_the_event_points_by_hand(merged):
    """The Fig. 10 line's errors from the textbook OLS formulas on the events' own points,
    written out here (centred sums, where the fit uses running sums): s^2 = SSR/(n - 2),
    se(slope) = s/sqrt(Sxx), se of the line at the design rate x0 = s*sqrt(1/n + (x0 - xbar)^2/Sxx).
    The two ways of summing agree to about 1e-9 here; rel=1e-6 leaves room for that only."""
    j = merged.jerk_relation
    x, y = j.points[:, 0] * RAD_PER_DEG, j.points[:, 1]  # rad/s, m/s^3
    n = x.size
    assert n == j.events and n >= 10
    xbar = x.mean()
    Sxx = float(((x - xbar) ** 2).sum())
    slope = float(((x - xbar) * (y - y.mean())).sum()) / Sxx
    icpt = y.mean() - slope * xbar
    s2 = float(((y - icpt - slope * x) ** 2).sum()) / (n - 2)
    x0 = j.design_steering_rate * RAD_PER_DEG
    assert j.slope == pytest.approx(slope * RAD_PER_DEG, rel=1e-6)
    assert j.residual_sd == pytest.approx(math.sqrt(s2), rel=1e-6)
    assert j.slope_se == pytest.approx(math.sqrt(s2 / Sxx) * RAD_PER_DEG, rel=1e-6)
    assert j.at_design_se == pytest.approx(math.sqrt(s2 * (1.0 / n + (x0 - xbar) ** 2 / Sxx)), rel=1e-6)


def test_merge_invariance(fleet, merged):
    out, _ = fleet
    sources = discover([out])
    assert len(sources) == 24
    one = merged
    # 64 partitions (some empty), results shuffled
    many = []
    for part in partitions(sources, 64):
        many += summarise_partition(part, PARAMS)
    random.Random(5).shuffle(many)
    shuffled = merge(many, PARAMS)
    assert _key_stats(one) == _key_stats(shuffled)


@pytest.mark.slow  # writes the fleet again as 64 Parquet files and reads them back
def test_merge_invariance_over_files_cut_anywhere(fleet, merged, tmp_path):
    import pyarrow.parquet as pq

    out, _ = fleet
    sources = discover([out])
    one = merged
    # the same data written as 64 files: 20 trips cut at random rows into three parts
    rng = np.random.default_rng(1)
    split = tmp_path / "fleet"
    files = 0
    for i, src in enumerate(sources):
        table = pq.read_table(src.files[0])
        cuts = np.sort(rng.choice(np.arange(1, table.num_rows), 2, replace=False)) if i < 20 else []
        bounds = [0, *cuts, table.num_rows]
        d = split / src.key.split("/", 1)[1]
        d.mkdir(parents=True)
        for k in range(len(bounds) - 1):
            piece = table.slice(bounds[k], bounds[k + 1] - bounds[k])
            pq.write_table(piece, d / f"part-{k:03d}.parquet", row_group_size=777)
            files += 1
    assert files == 64
    resplit = merge(summarise_partition(discover([split]), PARAMS), PARAMS)
    assert _key_stats(one) == _key_stats(resplit)


@pytest.mark.slow  # starts a two-worker dask.distributed cluster
@needs("distributed")
def test_dask_local_cluster_identical(fleet, merged):
    out, _ = fleet
    sources = discover([out])
    local = merged
    on_dask = merge(run_dask(sources, PARAMS, workers=2, processes=False), PARAMS)
    assert _key_stats(local) == _key_stats(on_dask)


def _weighted_quantile(x, w, q):
    """Independent weighted quantile: sort, cumulate, interpolate (truth side of the test)."""
    order = np.argsort(x)
    xs, cw = x[order], np.cumsum(w[order])
    return float(np.interp(q / 100 * cw[-1], cw, xs))


def test_estimates_against_generator_truth(fleet, merged):
    out, plan = fleet
    res = merged
    a_all, r_all, w_all = [], [], []
    for trip in plan.trips:
        s = trip_signals(trip, plan)
        _, keep = logged(trip, plan, s)
        m = keep & (s["v"] >= PARAMS.min_speed)
        a_all.append(np.abs(s["ay"][m]))
        r_all.append(np.abs(s["omega"][m]) / RAD_PER_DEG)
        w_all.append(s["v"][m])  # equal time steps: distance weight proportional to speed
    a, r, w = (np.concatenate(x) for x in (a_all, r_all, w_all))
    for key, q in (("p50", 50), ("p90", 90), ("p97_7", 97.7), ("p99", 99)):
        ta, tr = _weighted_quantile(a, w, q), _weighted_quantile(r, w, q)
        lo, hi = res.lateral_acceleration.ci95[key]
        assert lo <= ta <= hi, (key, ta, lo, hi)
        # tighter: estimator error (bins of 0.05 m/s^2, sensor noise)
        assert res.lateral_acceleration.quantiles[key] == pytest.approx(ta, abs=0.03 + 0.02 * ta)
        if q < 90:
            # the median steering rate (about 1 deg/s) is below the derivative's noise floor:
            # 0.1 deg of angle noise through a 7-sample window at 25 Hz gives about 1 deg/s
            continue
        lo, hi = res.steering_rate.ci95[key]
        assert lo <= tr <= hi, (key, tr, lo, hi)
        # bins of 2 deg/s, the noise floor, SG smoothing of the peaks
        assert res.steering_rate.quantiles[key] == pytest.approx(tr, abs=1.0 + 0.03 * tr)
    assert res.lateral_acceleration.mean == pytest.approx(np.average(a, weights=w), rel=0.02)


# ---------------------------------------------------------------- bad logs, CLI, overlay
def test_bad_logs(tmp_path, run_cli):
    t = np.arange(1000) * 0.02
    v = np.full_like(t, 50.0)
    good = _csv(tmp_path / "good.csv", t, v, 10 * np.sin(t), np.sin(t))
    missing = tmp_path / "missing.csv"
    missing.write_text("time [s],speed [km/h],lateral_acceleration [m/s^2]\n0,50,0\n0.02,50,0\n")
    r = run_cli(["usage", missing])
    assert r.exit_code == 2 and "steering_angle" in r.stderr and "missing.csv" in r.stderr
    wrong = tmp_path / "wrong.csv"
    wrong.write_text("time [s],speed [m],steering_angle [deg],lateral_acceleration [m/s^2]\n0,1,0,0\n")
    r = run_cli(["usage", wrong])
    assert r.exit_code == 2 and f"{wrong}:1:10: speed [m]:" in r.stderr and "expected m/s" in r.stderr
    # a channel under another name, mapped on the command line
    renamed = tmp_path / "renamed.csv"
    renamed.write_text(good.read_text().replace("steering_angle [deg]", "SWA"))
    r = run_cli(["usage", renamed, "--channel", "steering_angle=SWA [deg]", "-f", "json", "--bootstrap", "20"])
    assert r.exit_code == 0, r.output
    assert json.loads(r.stdout)["samples_used"] == 1000
    back = t.copy()
    back[600:] -= 3.0  # time runs backwards: the trip is skipped with a note
    _csv(tmp_path / "back.csv", back, v, 10 * np.sin(t), np.sin(t))
    nan = np.sin(t)
    nan[300:340] = np.nan  # a NaN run: those samples are left out
    _csv(tmp_path / "nan.csv", t, v, 10 * np.sin(t), nan)
    r = run_cli(["usage", good, tmp_path / "back.csv", tmp_path / "nan.csv", "-f", "json", "--bootstrap", "50"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert d["trips"] == 2 and d["trips_skipped"] == 1
    # the note names the file and the sample: back[600] = 12 s - 3 s after back[599] = 11.98 s
    back_note = next(n for n in d["notes"] if n.startswith("trip back.csv ("))
    assert back_note.endswith("back.csv) skipped: time goes back at sample 601 of the trip (t = 9 s after 11.98 s)")
    assert "trip nan.csv: 40 samples with a missing channel left out" in d["notes"]
    assert d["samples_used"] == 2000 - 40 and d["gaps"] == 1
    assert "Traceback" not in r.output


def test_cli_json_and_targets_overlay(fleet, tmp_path, run_cli):
    out, plan = fleet
    frag = tmp_path / "targets.yaml"
    r = run_cli(["usage", out, "-f", "json", "--bootstrap", "20", "-t", frag])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert (d["trips"], d["trips_skipped"]) == (len(plan.trips), 0)
    assert 0 < d["samples_used"] <= d["samples"] and 0 < d["distance_used"] <= d["distance"]
    q, ci = d["steering_rate"]["quantiles"], d["steering_rate"]["ci95"]
    keys = ["p50", "p90", "p97_7", "p99", "p99_9"]
    assert list(q) == keys and [q[k] for k in keys] == sorted(q[k] for k in keys)
    assert all(ci[k][0] <= q[k] <= ci[k][1] for k in keys)  # each interval holds its estimate
    j = d["jerk_relation"]
    # the design steering rate is the p97.7 of the distribution, and the jerk there is the fitted
    # line's value (JSON rounds to 10 significant digits)
    assert j["design_steering_rate"] == q["p97_7"]
    assert j["at_design_steering_rate"] == pytest.approx(j["intercept"] + j["slope"] * q["p97_7"], rel=1e-9)
    assert (j["unit"], j["slope_unit"]) == ("m/s^3", "m/s^3 per deg/s")
    r2 = run_cli(["usage", out, "-f", "json", "--bootstrap", "20"])
    assert r2.stdout == r.stdout  # deterministic
    # the fragment goes into asc size: the torque-rate inputs are the fragment's values
    s = run_cli(["size", "--targets", frag, "-f", "json"])
    # the synthetic fleet drives more gently than the paper's design point: the sheet still passes
    assert s.exit_code == 0, s.output
    text = frag.read_text()
    assert f"{d['targets']['targets']['design_steering_rate']}" in text
    jerk = float(d["targets"]["targets"]["jerk_relation"]["jerk"].split()[0])
    assert f"{jerk:.5g} m/s^3" in text
    assert str(frag) in s.stdout
    # the fragment states where it comes from, that the logs are synthetic, and the sheet says so
    import yaml

    prov = yaml.safe_load(text)["provenance"]
    assert prov["synthetic"] is True and prov["generator"]["name"] == "asc usage synth"
    assert (prov["trips"], prov["vehicles"], prov["logs"]) == (len(plan.trips), 4, len(plan.trips))
    assert prov["sample_rate_hz"] == {"median": 25.0, "min": 25.0, "max": 25.0}
    assert prov["derivative"]["steering"]["samples"] == 9  # order 5 at 25 Hz (1 % at 3 Hz)
    sj = json.loads(run_cli(["size", "--targets", frag, "-f", "json"]).stdout)
    (syn,) = [c for c in sj["actuators"][0]["checks"] if c["id"] == "targets_synthetic"]
    assert syn["passed"] is False and "synthetic drive logs" in syn["detail"]
    assert run_cli(["size", "--targets", frag, "--strict"]).exit_code == 1
    rows = {r["id"]: r for r in sj["actuators"][1]["requirements"]}
    assert (
        "SYNTHETIC" in rows["torque_rate"]["provenance"]
        and f"{len(plan.trips)} trips of 4 vehicles" in (rows["torque_rate"]["provenance"])
    )
    # partitions copied without the generator's _synth.json still say they are synthetic
    import shutil

    from asc_sizing.usage.sources import origin

    copy = tmp_path / "copied"
    shutil.copytree(out, copy, ignore=shutil.ignore_patterns("_synth.json"))
    o = origin([copy], discover([copy]))
    assert (o.synthetic, o.synthetic_share, o.logs) == (True, 1.0, len(plan.trips))
    # asc diff shows how the sheet moves when the fleet's targets replace the spec's
    g = run_cli(["diff", "configs/reference.yaml", "configs/reference.yaml", "--new-targets", frag, "-f", "json"])
    assert g.exit_code == 0, g.output  # the requirements change, the new sheet passes
    changed = {(c["actuator"], c["id"]) for c in json.loads(g.stdout)["requirements"] if c["changed"]}
    assert ("rear", "torque_rate") in changed
    # a bad value in the fragment is reported at the fragment's line and column
    bad = tmp_path / "bad.yaml"
    bad.write_text("targets:\n  design_steering_rate: -3 deg/s\n")
    b = run_cli(["size", "--targets", bad])
    assert b.exit_code == 2
    assert f"{bad}:2:3: targets.design_steering_rate:" in b.stderr
    bad.write_text("targets:\n  design_steering_rate: 150 deg/s\nextra: 1\n")
    b = run_cli(["size", "--targets", bad])
    assert b.exit_code == 2 and f"{bad}:3:1: extra:" in b.stderr


@needs("matplotlib")
def test_figures_5_9_10_draw_the_fleet_statistics(merged):
    """Each figure draws the result's numbers: the distance shares as bars (in %), the quantile
    used as the requirement as a vertical line, the jerk relation's events and line (jerk in
    g0/s, as the sheet states it), with the quantities' units on the axes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from asc_sizing.constants import G0
    from asc_sizing.output.figures.usage import figure_5, figure_9, figure_10, fleet_stamp

    res = merged
    stamp = fleet_stamp(res, b"{}")
    for fn, dist, mark, label in (
        (
            figure_5,
            res.lateral_acceleration,
            res.normal_use_lateral_acceleration,
            "|lateral acceleration| $|a_y|$ [m/s²]",
        ),
        (
            figure_9,
            res.steering_rate,
            res.design_steering_rate,
            r"|steering angular velocity| $|\dot\delta_H|$ [deg/s]",
        ),
    ):
        fig = fn(res, stamp)
        ax = fig.axes[0]
        assert (ax.get_xlabel(), ax.get_ylabel()) == (label, "share of distance [%]")
        heights = [p.get_height() for p in ax.patches]
        share = 100.0 * np.array(dist.distance_share)
        assert heights == pytest.approx(list(share[: len(heights)]), rel=1e-12)
        assert share[len(heights) :].sum() == 0.0  # every occupied bin is drawn
        (line,) = ax.get_lines()
        assert line.get_xdata()[0] == mark
        plt.close(fig)
    fig = figure_10(res, stamp)
    a10 = fig.axes[0]
    assert a10.get_xlabel() == r"peak |steering angular velocity| $|\dot\delta_H|$ [deg/s]"
    assert a10.get_ylabel() == "peak |lateral jerk| [g0/s]"
    events, fit, design = a10.get_lines()
    j = res.jerk_relation
    assert len(events.get_xdata()) == j.events
    x = np.asarray(fit.get_xdata())
    assert np.allclose(fit.get_ydata(), (j.intercept + j.slope * x) / G0, rtol=1e-12, atol=1e-12)
    assert (design.get_xdata()[0], design.get_ydata()[0]) == (
        j.design_steering_rate,
        pytest.approx(j.at_design_steering_rate / G0, rel=1e-15),
    )
    plt.close(fig)


@pytest.mark.slow  # draws and encodes three PNG figures (the figures' content is tested above)
@needs("matplotlib")
def test_cli_figures_writes_three_pngs(fleet, tmp_path, run_cli):
    out, _ = fleet
    figs = tmp_path / "figs"
    r = run_cli(["usage", out, "-f", "json", "--bootstrap", "20", "--figures", figs])
    assert r.exit_code == 0, r.output
    assert sorted(p.name for p in figs.iterdir()) == sorted(f"{n}.png" for n in FLEET_FIGURES)
    for p in figs.iterdir():  # PNG signature, then the IHDR size: 6.6 x 4.4 in at the default 150 dpi
        png = p.read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n"
        assert (int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")) == (990, 660)


def test_params_replace_keeps_defaults():
    p = replace(PARAMS, min_speed=20 * KMH)
    assert p.sg_window is None and p.sg_order == 5 and p.jerk_window == 0.25 and p.lateral_bins.width == 0.05


@pytest.mark.slow
def test_report_shows_the_fleet_of_its_logs_or_of_a_targets_fragment(fleet, tmp_path, run_cli):
    """Figs. 5, 9, 10 and the fleet's statistics in the design report, from ``--fleet`` logs or
    from the logs a targets fragment's provenance names; a fragment whose logs are gone says so."""
    pytest.importorskip("matplotlib")
    from asc_sizing.cli._figures import figure_groups, fleet_items
    from asc_sizing.output.figures import encode_figures
    from asc_sizing.output.html.report import render
    from asc_sizing.report.inputs import load_inputs

    out, _ = fleet
    frag = tmp_path / "targets.yaml"
    assert run_cli(["usage", out, "--bootstrap", "20", "-t", frag, "-f", "json"]).exit_code == 0
    by_frag = load_inputs(None, None, targets=frag)
    assert by_frag.fleet.result is not None and by_frag.fleet.result.trips == 24
    assert str(out) in by_frag.fleet.source
    # the fragment's targets are the sheet's (its normal-use a_y is the fleet's p99.9)
    normal = by_frag.fleet.result.normal_use_lateral_acceleration
    assert by_frag.cfg.targets.normal_use_lateral_acceleration == pytest.approx(normal, rel=1e-4)
    assert any(fn is fleet_items for fn, _ in figure_groups(by_frag))
    figs = encode_figures([(fleet_items, (by_frag.fleet.result,))], "svg", jobs=1)
    assert sorted(f.name for f in figs) == sorted(FLEET_FIGURES)
    page = render(by_frag, figs, "asc report --targets targets.yaml", "2024-01-01 00:00 UTC")
    assert "<section id='fleet'><h2>5. Fleet statistics</h2>" in page
    assert all(f"data-figure='{n}'" in page for n in FLEET_FIGURES)
    assert f"{frag}:" in page  # the targets the fragment sets are listed with its file and line

    gone = tmp_path / "gone.yaml"
    gone.write_text(frag.read_text(encoding="utf-8").replace(str(out), str(tmp_path / "nowhere")), encoding="utf-8")
    missing = load_inputs(None, None, targets=gone)
    assert missing.fleet.result is None and "not found" in missing.fleet.note
    assert not any(fn is fleet_items for fn, _ in figure_groups(missing))
