"""The speed goals of the bench model, the identification and the fleet statistics, each as a ratio.

One run measures every row (benchmarks/README.md, "Speed rows" states goal, anchor and figure):

1. ``model-1``: the bench model, one scenario, on the compiled kernel: steps per second of CPU
   (a 17 V voltage step at 10 us steps, which turns throughout, and the +/-130 N*m sine at 1 Hz
   through the angle controller). Goal >= 10 M steps/s.
2. ``model-batch``: 10,000 scenarios (motor, gear and bar data scattered) of a 650-step voltage
   step, set-up included: scenario-steps per second of CPU, and the peak of traced memory per
   scenario. Goal >= 150 M scenario-steps/s, <= 1 KB per scenario. The numpy path beside it.
3. ``check-examples``: ``asc check configs/bench/examples`` (with the model; sheet cache warm)
   against the bare ``import numpy, pydantic, typer, rich, yaml``: CPU of the child processes,
   interleaved pairs, the median of the ratios. Goal <= 3 x.
4. ``check-1e6``: the same for a 10^6-row voltage-step trace (bench_data.write_trace) with the
   model, and ``--no-model`` beside it. Goal <= 5 x (with the model).
5. ``usage``: the fleet statistics in this process (per-trip summaries and the merge, one thread)
   against a bare pyarrow read of the same four columns, CPU, best of ``--repeat``. Goal >= 0.6.
6. ``usage-workers``: ``asc usage --workers 2`` against the in-process run, whole commands, wall
   time (the point of workers), and the Dask path itself (a local cluster of two workers, started
   inside the clock and kept for a second run) against the in-process run. Goal >= 1.6 x at fleet
   scale, never slower at 2e7 samples.
7. ``size``: ``asc size --no-cache`` (table on a pipe, and JSON) and ``asc size`` with the sheet
   cache warm, against the bare import, CPU of the child, interleaved pairs. Goal <= 1.6 x without
   the cache; the cache hit stays at about 1 x and never imports numba.
8. ``report``: ``asc report -o r.html`` of the reference spec against the bare import plus
   ``matplotlib.pyplot``, CPU of the command and its two figure workers. Goal <= 4 x.
9. ``drive-variants``: ``run_variants`` of 100 actuator variants (gear efficiencies and winding
    resistance scattered by 5 %) over ten minutes of the road mix at 1 kHz, set-up and summaries
    included: M scenario-steps per second of CPU (all threads) and of wall time, the kernel's share,
    and the peak of traced memory per scenario-step. Beside it, the same variants driven one by one
    with every record channel (the structure before the batch kernel). Goal >= 150 M/s.
10. ``drive-hour-python``: ``asc drive LOG`` of a one-hour log (100 Hz CSV) with numba hidden from
    the import system (what a machine without it runs: the Python path) and with numba: CPU of the
    whole commands, their ratio, and what the run without numba printed on stderr (the notice; the
    progress bar is drawn on a terminal only). Goal: a clear hint and progress.

Run: ``.venv/bin/python benchmarks/speed_rows.py [--runs 5] [--repeat 3] [--fleet DIR] [--skip ROW ...]``.
The machine is shared: the load average is printed before and after, and CPU time is the figure.
"""

from __future__ import annotations

import argparse
import functools
import os
import statistics
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import _measure as measure  # noqa: E402 (benchmarks/ is on the path)

PY = sys.executable
ASC = str(Path(PY).with_name("asc"))
BARE = [PY, "-c", "import numpy, pydantic, typer, rich, yaml"]
BARE_PLOT = [PY, "-c", "import numpy, pydantic, typer, rich, yaml, matplotlib.pyplot"]
print = functools.partial(print, flush=True)  # noqa: A001 (progress lines of a long run)


def load() -> str:
    return "load average {:.2f} {:.2f} {:.2f}".format(*os.getloadavg())


def child(cmd, env=None) -> tuple[float, float]:
    """CPU time (user + system) and wall time of one child process [s]."""
    r = measure.run(cmd, env)
    return r.cpu, r.wall


def paired(cmd, base, runs: int, env=None) -> tuple[float, float, float]:
    """Median CPU of ``cmd`` and ``base`` and the median of their pairwise ratio (interleaved)."""
    child(cmd, env)  # warm: caches, byte code, numba's kernels
    a, b, r = [], [], []
    for _ in range(runs):
        ca, _ = child(cmd, env)
        cb, _ = child(base)
        a.append(ca)
        b.append(cb)
        r.append(ca / cb)
    return statistics.median(a), statistics.median(b), statistics.median(r)


def cpu_best(fn, repeat: int):
    best, out = 1e9, None
    for _ in range(repeat):
        t = time.process_time()
        out = fn()
        best = min(best, time.process_time() - t)
    return best, out


def model_one(repeat: int) -> None:
    from asc_sizing.model import ActuatorParams, simulate_sine
    from asc_sizing.model._advance import advance
    from asc_sizing.model._control import VoltageStep
    from asc_sizing.schema.loader import load_config

    p = ActuatorParams.from_config(load_config(None)[0], "front").flat()
    n = 65_000

    def step(compiled):
        return advance(p, np.array([1e-5]), VoltageStep(np.array([40.0]), np.array([17.0])), n, record=False,
                       compiled=compiled)  # fmt: skip

    step(True)
    t_c, _ = cpu_best(lambda: step(True), repeat)
    t_n, _ = cpu_best(lambda: step(False), 1)
    print(f"  voltage step, N = 1, {n} steps: compiled {n / t_c / 1e6:.1f} M steps/s; numpy {n / t_n / 1e6:.3f} M/s")
    t_s, res = cpu_best(lambda: simulate_sine(p, 1.0, cycles=40, record=False, compiled=True), repeat)
    m = res.cycles * res.steps_per_period
    print(f"  sine through the controller, N = 1, {m} steps (set-up and result included): {m / t_s / 1e6:.1f} M/s")


def model_batch(repeat: int) -> None:
    from asc_sizing.model import ActuatorParams
    from asc_sizing.model._advance import advance
    from asc_sizing.model._control import VoltageStep
    from asc_sizing.schema.loader import load_config

    base = ActuatorParams.from_config(load_config(None)[0], "front")
    rng = np.random.default_rng(0)
    nb, n = 10_000, 650
    p = base.replace(
        K_t=rng.normal(0.15, 0.005, nb),
        R_total=rng.normal(0.299, 0.01, nb),
        eta_p=rng.normal(0.73, 0.01, nb),
        eta_n=rng.normal(0.51, 0.01, nb),
        k_out=rng.normal(2807.0, 50.0, nb),
        J=rng.normal(1.96e-4, 5e-6, nb),
    ).flat()

    def batch(compiled):
        return advance(p, np.full(nb, 2e-3), VoltageStep(np.full(nb, 40.0), np.full(nb, 17.0)), n, record=False,
                       compiled=compiled)  # fmt: skip

    batch(True)
    t_c, _ = cpu_best(lambda: batch(True), repeat)
    t_n, _ = cpu_best(lambda: batch(False), max(1, repeat // 2))
    tracemalloc.start()
    batch(True)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    print(
        f"  {nb} scenarios x {n} steps, set-up included: compiled {nb * n / t_c / 1e6:.0f} M scenario-steps/s "
        f"({t_c * 1e3:.0f} ms), numpy {nb * n / t_n / 1e6:.0f} M/s; peak traced memory {peak / nb:.0f} B/scenario"
    )


def check_rows(runs: int, skip) -> None:
    env = dict(os.environ, XDG_CACHE_HOME=tempfile.mkdtemp(prefix="asc-bench-cache-"))
    if "check-examples" not in skip:
        cmd = [ASC, "check", str(ROOT / "configs" / "bench" / "examples"), "-f", "json", "-o", os.devnull]
        a, b, r = paired(cmd, BARE, runs, env)
        print(f"  asc check configs/bench/examples: {a:.2f} s CPU vs bare import {b:.2f} s: {r:.2f} x (goal <= 3)")
    if "check-1e6" not in skip:
        from bench_data import write_trace

        with tempfile.TemporaryDirectory() as tmp:
            trace = Path(tmp) / "trace-1e6.csv"
            write_trace(trace, 10**6)
            cmd = [ASC, "check", str(trace), "-f", "json", "-o", os.devnull]
            a, b, r = paired(cmd, BARE, runs, env)
            print(f"  asc check 10^6-row trace, with the model: {a:.2f} s CPU vs {b:.2f} s: {r:.2f} x (goal <= 5)")
            a2, b2, r2 = paired(cmd + ["--no-model"], BARE, runs, env)
            print(f"  the same, --no-model: {a2:.2f} s CPU: {r2:.2f} x; the model's share {a - a2:.2f} s")


def size_rows(runs: int) -> None:
    env = dict(os.environ, XDG_CACHE_HOME=tempfile.mkdtemp(prefix="asc-bench-cache-"))
    for label, args in (
        ("asc size --no-cache (table, on a pipe)", ["size", "--no-cache"]),
        ("asc size --no-cache -f json", ["size", "--no-cache", "-f", "json"]),
        ("asc size (cache hit)", ["size"]),
    ):
        a, b, r = paired([ASC, *args], BARE, runs, env)
        print(f"  {label}: {a:.3f} s CPU vs bare import {b:.3f} s: {r:.2f} x (goal <= 1.6)")


def report_row(runs: int) -> None:
    env = dict(os.environ, XDG_CACHE_HOME=tempfile.mkdtemp(prefix="asc-bench-cache-"))
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [ASC, "report", "-o", str(Path(tmp) / "r.html")]
        a, b, r = paired(cmd, BARE_PLOT, runs, env)
        print(f"  asc report -o r.html: {a:.2f} s CPU vs bare import + matplotlib {b:.2f} s: {r:.2f} x (goal <= 4)")


def usage_rows(fleet: Path, repeat: int, runs: int, skip) -> None:
    import importlib

    from usage_bench import read_only

    from asc_sizing.usage.params import UsageParams
    from asc_sizing.usage.sources import discover
    from asc_sizing.usage.stats import merge

    run_mod = importlib.import_module("asc_sizing.usage.run")
    sources = discover([fleet])
    params = UsageParams()
    n = run_mod.estimated_samples(sources)
    if "usage" not in skip:
        run_mod.run_local(sources[:2], params, threads=1, compiled=True)
        t_read, _ = cpu_best(lambda: read_only(sources), repeat)
        t_stat, summ = cpu_best(lambda: run_mod.run_local(sources, params, threads=1, compiled=True), repeat)
        t_merge, _ = cpu_best(lambda: merge(summ, params), repeat)
        t_np, _ = cpu_best(lambda: run_mod.run_local(sources, params, threads=1, compiled=False), 1)
        ratio = t_read / (t_stat + t_merge)
        print(
            f"  {n:.2g} samples: bare read {t_read:.2f} s CPU; statistics {t_stat + t_merge:.2f} s "
            f"(fused pass; numpy block {t_np + t_merge:.2f} s): {ratio:.2f} of the read throughput (goal >= 0.6)"
        )
    if "usage-workers" not in skip:
        cmd = [ASC, "usage", str(fleet), "-f", "json", "-o", os.devnull]
        child(cmd)
        w_in, w_wk, ratio = [], [], []
        for _ in range(runs):  # interleaved pairs
            w_in.append(child(cmd)[1])
            w_wk.append(child(cmd + ["--workers", "2"])[1])
            ratio.append(w_in[-1] / w_wk[-1])
        print(
            f"  asc usage (wall): in-process {statistics.median(w_in):.2f} s, --workers 2 "
            f"{statistics.median(w_wk):.2f} s: {statistics.median(ratio):.2f} x (median of pairs)"
        )
        t = time.perf_counter()
        run_mod.run_local(sources, params, threads=2)
        t_local = time.perf_counter() - t
        t = time.perf_counter()
        client = run_mod.local_client(2)
        run_mod.run_dask(sources, params, client=client)
        t_cold = time.perf_counter() - t
        t = time.perf_counter()
        run_mod.run_dask(sources, params, client=client)
        t_warm = time.perf_counter() - t
        run_mod.close_local_clients()
        print(
            f"  Dask itself (wall): in-process 2 threads {t_local:.2f} s; local cluster of 2 workers {t_cold:.2f} s "
            f"with its start, {t_warm:.2f} s reused: {t_local / t_cold:.2f} x / {t_local / t_warm:.2f} x"
        )


def _drive_log(n_variants: int = 100, minutes: float = 10.0):
    """The reference spec with a road mix of about ``minutes``, its inputs and the variants."""
    from asc_sizing.drive import roads
    from asc_sizing.drive.inputs import DriveInputs
    from asc_sizing.schema.drive import DriveSpec, RoadMixSpec
    from asc_sizing.schema.loader import load_config

    cfg = load_config(None)[0]
    drive = DriveSpec().model_copy(update={"roads": RoadMixSpec(distance=15.75 * 60.0 * minutes)})
    c = cfg.model_copy(update={"drive": drive})
    mix = roads.road_mix(c, drive)
    n = min(mix.n_steps, int(round(60.0 * minutes / mix.dt)))
    log = DriveInputs("log", mix.dt, mix.a_y[:n], mix.speed[:n], mix.steering[:n])
    rng = np.random.default_rng(0)
    scatter = {"eta_p": 0.73, "eta_n": 0.51, "R": 0.299}
    changes = [
        {a: {k: float(v * (1 + 0.05 * rng.standard_normal())) for k, v in scatter.items()} for a in ("front", "rear")}
        for _ in range(n_variants)
    ]
    return c, log, changes


def drive_variants(repeat: int) -> None:
    from asc_sizing.drive import batch, simulate, summary

    c, log, changes = _drive_log()
    steps = len(changes) * log.n_steps
    simulate.run_variants(c, type(log)("warm", log.dt, log.a_y[:2000]), changes[:2], compiled=True)
    kernel_cpu: list[float] = []
    run = batch.run

    def timed_run(*a, **k):
        t = time.process_time()
        out = run(*a, **k)
        kernel_cpu.append(time.process_time() - t)
        return out

    def whole():
        return [summary.summarize(r)["mean_power"] for r in simulate.run_variants(c, log, changes, compiled=True)]

    batch.run = timed_run
    try:
        wall, cpu = [], []
        for _ in range(repeat):
            t, p = time.perf_counter(), time.process_time()
            powers = whole()
            wall.append(time.perf_counter() - t)
            cpu.append(time.process_time() - p)
    finally:
        batch.run = run
    tracemalloc.start()
    simulate.run_variants(c, log, changes, compiled=True)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    print(
        f"  {len(changes)} variants x {log.n_steps} steps, set-up and summaries included: "
        f"{steps / min(cpu) / 1e6:.1f} M scenario-steps/s of CPU ({min(cpu):.2f} s), "
        f"{steps / min(wall) / 1e6:.1f} M/s of wall ({min(wall):.2f} s); the kernel {min(kernel_cpu):.2f} s CPU "
        f"({steps / min(kernel_cpu) / 1e6:.1f} M/s); peak traced memory {peak / steps:.2f} B/scenario-step; "
        f"mean power {min(powers):.3g} .. {max(powers):.3g} W"
    )
    sub = changes[:10]  # one by one with every channel, on one thread: the structure before the batch kernel
    prepared = simulate.prepare(c, log, True)
    t_one, _ = cpu_best(
        lambda: [simulate.run_drive(c, log, rec_every=1, prepared=prepared) for _ in sub], max(1, repeat // 2)
    )
    t_bat, _ = cpu_best(lambda: simulate.run_variants(c, log, sub, compiled=True, rec_every=1, workers=1), repeat)
    n_sub = len(sub) * log.n_steps
    print(
        f"  10 of them, every channel at every step, one thread: one run each {n_sub / t_one / 1e6:.1f} M/s, "
        f"one batch {n_sub / t_bat / 1e6:.1f} M/s of CPU ({t_one / t_bat:.2f} x)"
    )


def drive_floor(repeat: int) -> None:
    """The arithmetic floor of a drive step: the step-matrix product alone (10 rows x 13 columns
    of one mode pair, no mode logic, controller, stops or accumulators), over 16 scenarios, with
    the scenarios outermost as in the kernel and innermost (the layout a SIMD loop needs)."""
    from asc_sizing import _fast

    numba = _fast.import_numba()

    @numba.njit(nogil=True, error_model="numpy")
    def outer(T, X, ay, K, y):
        for k in range(K):
            for s in range(X.shape[0]):
                x, Tm = X[s], T[s, k % 9]
                for r in range(10):
                    acc = Tm[10, r] * 0.1 + Tm[11, r] * 0.2 + Tm[12, r] * ay[k]
                    for j in range(8):
                        acc += Tm[j, r] * x[j]
                    y[r] = acc
                for j in range(8):
                    x[j] = y[j]

    @numba.njit(nogil=True, error_model="numpy")
    def inner(T, X, ay, K, y):
        for k in range(K):
            Tm = T[k % 9]
            for r in range(10):
                for s in range(X.shape[1]):
                    acc = Tm[10, r, s] * 0.1 + Tm[11, r, s] * 0.2 + Tm[12, r, s] * ay[k]
                    for j in range(8):
                        acc += Tm[j, r, s] * X[j, s]
                    y[r, s] = acc
            for j in range(8):
                for s in range(X.shape[1]):
                    X[j, s] = y[j, s]

    S, K = 16, 200_000
    rng = np.random.default_rng(0)
    T = rng.random((S, 9, 13, 10)) * 0.08
    ay = rng.random(K)
    T2 = np.ascontiguousarray(T.transpose(1, 2, 3, 0))
    outer(T, np.zeros((S, 10)), ay, 10, np.zeros(10))
    inner(T2, np.zeros((10, S)), ay, 10, np.zeros((10, S)))
    t_o, _ = cpu_best(lambda: outer(T, np.zeros((S, 10)), ay, K, np.zeros(10)), repeat)
    t_i, _ = cpu_best(lambda: inner(T2, np.zeros((10, S)), ay, K, np.zeros((10, S))), repeat)
    print(
        f"  floor, the step-matrix product alone, one thread: {t_o / (S * K) * 1e9:.0f} ns/scenario-step "
        f"scenarios outermost ({S * K / t_o / 1e6:.0f} M/s), {t_i / (S * K) * 1e9:.0f} ns innermost "
        f"({S * K / t_i / 1e6:.0f} M/s)"
    )


NO_NUMBA = "import sys; sys.modules['numba'] = None; sys.argv[0] = 'asc'; from asc_sizing.cli import main; main()"


def _child_stderr(cmd, env=None) -> tuple[float, float, str]:
    """CPU time, wall time and standard error of one child process."""
    r = measure.run(cmd, env, stderr=True, codes=None)
    return r.cpu, r.wall, r.stderr


def drive_hour_python(runs: int) -> None:
    from asc_sizing.drive import roads

    c, _log, _ = _drive_log(0, 60.0)
    mix = roads.road_mix(c, c.drive)
    every = int(round(0.01 / mix.dt))
    idx = np.arange(0, mix.n_steps, every)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "hour.csv"
        rows = np.column_stack([idx * mix.dt, mix.a_y[idx], mix.speed[idx] * 3.6])
        head = "time [s],lateral_acceleration [m/s^2],speed [km/h]"
        np.savetxt(path, rows, delimiter=",", header=head, comments="", fmt="%.6f")
        args = ["drive", str(path), "-f", "json"]
        env = {k: v for k, v in os.environ.items() if k != "ASC_KERNEL"}
        child([ASC, *args], env)  # warm: byte code, numba's cached kernel
        t_py, t_nb, w_py = [], [], []
        shown = ""
        for _ in range(runs):  # without numba (hidden from the import system), then with it
            c_py, wall, shown = _child_stderr([PY, "-c", NO_NUMBA, *args], env)
            t_py.append(c_py)
            w_py.append(wall)
            t_nb.append(child([ASC, *args], env)[0])
    print(
        f"  {idx.size * 0.01 / 3600:.2f} h log: without numba {statistics.median(t_py):.1f} s CPU "
        f"({statistics.median(w_py):.1f} s wall), with numba {statistics.median(t_nb):.2f} s: "
        f"{statistics.median(t_py) / statistics.median(t_nb):.0f} x"
    )
    for line in shown.strip().splitlines()[-6:]:
        print(f"  stderr | {line.strip()[:200]}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="interleaved pairs of whole commands")
    ap.add_argument("--repeat", type=int, default=3, help="repeats of in-process timings (best)")
    ap.add_argument("--fleet", type=Path, default=None, help="fleet directory (default: 2e7 samples written once)")
    ap.add_argument(
        "--skip",
        nargs="*",
        default=[],
        choices=[
            "model-1",
            "model-batch",
            "check-examples",
            "check-1e6",
            "usage",
            "usage-workers",
            "size",
            "report",
            "drive-variants",
            "drive-hour-python",
        ],
    )
    a = ap.parse_args()
    subprocess.run([PY, "-m", "compileall", "-q", str(ROOT / "asc_sizing")], check=True)
    print(load())
    if "model-1" not in a.skip:
        print("bench model, one scenario (goal >= 10 M steps/s)")
        model_one(a.repeat)
    if "model-batch" not in a.skip:
        print("bench model, 10^4 scenarios (goal >= 150 M scenario-steps/s, <= 1 KB/scenario)")
        model_batch(a.repeat)
    if {"check-examples", "check-1e6"} - set(a.skip):
        print("asc check against the bare import")
        check_rows(a.runs, a.skip)
    if "size" not in a.skip:
        print("asc size against the bare import")
        size_rows(a.runs)
    if "report" not in a.skip:
        print("asc report against the bare import + matplotlib")
        report_row(a.runs)
    if {"usage", "usage-workers"} - set(a.skip):
        fleet = a.fleet
        if fleet is None:
            from usage_bench import fleet as write_fleet

            fleet = write_fleet(Path(os.environ.get("TMPDIR", "/tmp")) / "asc-usage-bench", 2e7)
        print(f"fleet statistics ({fleet})")
        usage_rows(fleet, a.repeat, a.runs, a.skip)
    if "drive-variants" not in a.skip:
        print("asc drive variants (goal >= 150 M scenario-steps/s)")
        drive_variants(a.repeat)
        drive_floor(a.repeat)
    if "drive-hour-python" not in a.skip:
        print("asc drive of a one-hour log without numba (goal: a clear hint and progress)")
        drive_hour_python(max(1, a.runs // 5))
    print(load())


if __name__ == "__main__":
    main()
