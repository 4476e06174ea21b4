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
PY = sys.executable
ASC = str(Path(PY).with_name("asc"))
BARE = [PY, "-c", "import numpy, pydantic, typer, rich, yaml"]
BARE_PLOT = [PY, "-c", "import numpy, pydantic, typer, rich, yaml, matplotlib.pyplot"]
print = functools.partial(print, flush=True)  # noqa: A001 (progress lines of a long run)


def load() -> str:
    return "load average {:.2f} {:.2f} {:.2f}".format(*os.getloadavg())


def child(cmd, env=None) -> tuple[float, float]:
    """CPU time (user + system) and wall time of one child process [s]."""
    t = time.perf_counter()
    pid = os.fork()
    if pid == 0:
        fd = os.open(os.devnull, os.O_WRONLY)
        os.dup2(fd, 1)
        os.dup2(fd, 2)
        if env is not None:
            os.execve(cmd[0], cmd, env)
        os.execv(cmd[0], cmd)
    _, status, usage = os.wait4(pid, 0)
    code = os.waitstatus_to_exitcode(status)
    if code not in (0, 1):
        raise SystemExit(f"{cmd} exited {code}")
    return usage.ru_utime + usage.ru_stime, time.perf_counter() - t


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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="interleaved pairs of whole commands")
    ap.add_argument("--repeat", type=int, default=3, help="repeats of in-process timings (best)")
    ap.add_argument("--fleet", type=Path, default=None, help="fleet directory (default: 2e7 samples written once)")
    ap.add_argument(
        "--skip",
        nargs="*",
        default=[],
        choices=["model-1", "model-batch", "check-examples", "check-1e6", "usage", "usage-workers", "size", "report"],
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
    print(load())


if __name__ == "__main__":
    main()
