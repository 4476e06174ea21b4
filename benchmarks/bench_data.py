"""Benchmark of ``asc check`` on long records and study of the torque-rate reading.

Prints, in one run:

1. wall time and peak memory (max RSS of the child process) of ``asc check`` on a three-row
   summary (the command's fixed cost: imports, spec, sheet) and of ``asc check TRACE --no-model`` on
   a voltage-step trace of 10^6 and 10^7 rows (5 channels, written once to a temporary
   directory), and of ``asc check configs/bench/examples`` with the model, each beside the bare
   ``python -c "import numpy, pydantic, typer, rich, yaml"`` measured in the same run; min of
   ``--runs`` interleaved runs (the machine is shared: the minimum is the least disturbed);
2. the torque-rate reading of one 17 V step of an independent reduced model
   (``tests/independent_actuator.py``) sampled at 1, 10 and 100 kHz with 2 N*m of white noise:
   mean error, scatter, mean stated uncertainty and how often one and two stated uncertainties
   cover the true maximum rate (100 seeded draws at 1 and 10 kHz, 20 at 100 kHz).

Run: ``.venv/bin/python benchmarks/bench_data.py [--runs 5] [--skip io rate]``.
"""

from __future__ import annotations

import argparse
import math
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import _measure as measure
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
PY = sys.executable
ASC = str(Path(PY).with_name("asc"))
BARE = [PY, "-c", "import numpy, pydantic, typer, rich, yaml"]


def run(cmd) -> tuple[float, float, float]:
    """Wall time [s], CPU time (user + system) [s] and peak RSS [MiB] of one child process."""
    r = measure.run(cmd)
    return r.wall, r.cpu, r.rss_mib


def write_trace(path: Path, rows: int, seed: int = 0) -> None:
    """A 17 V step at 100 kHz: time, voltage, current, torque, angle; written in blocks."""
    rng = np.random.default_rng(seed)
    fs = 1e5
    with path.open("w", encoding="ascii") as fh:
        fh.write("# test: voltage_step\n# step_voltage: 17 V\n")
        fh.write("time [s],voltage [V],current [A],torque [N*m],angle [deg]\n")
        block = 500_000
        for a in range(0, rows, block):
            t = np.arange(a, min(rows, a + block)) / fs
            s = np.clip(t - 0.05, 0.0, None)
            T = 900.0 * (1.0 - np.exp(-s / 0.5)) * (1.0 - np.exp(-s / 0.004))
            V = np.where(t >= 0.05, 17.0, 0.0)
            data = np.column_stack(
                [t, V, 40.0 * T / 900.0 + rng.normal(0, 0.2, t.size), T + rng.normal(0, 2, t.size), T / 49.0]
            )
            np.savetxt(fh, data, fmt="%.7g", delimiter=",")


def bench_io(runs: int) -> None:
    subprocess.run([PY, "-m", "compileall", "-q", str(ROOT / "asc_sizing")], check=True)
    with tempfile.TemporaryDirectory() as tmp:
        files = {}
        for rows in (10**6, 10**7):
            p = Path(tmp) / f"trace-{rows}.csv"
            t = time.perf_counter()
            write_trace(p, rows)
            files[rows] = p
            print(f"wrote {rows:,} rows ({p.stat().st_size / 1e6:.0f} MB) in {time.perf_counter() - t:.1f} s")
        cases = {
            "bare import": BARE,
            "check Table 4 summary --no-model": [
                ASC,
                "check",
                str(ROOT / "configs/bench/reference-table4.csv"),
                "--no-model",
            ],
            "check 1e6 rows --no-model": [ASC, "check", str(files[10**6]), "--no-model"],
            "check configs/bench/examples (model)": [ASC, "check", str(ROOT / "configs/bench/examples")],
        }
        best = {k: (math.inf, math.inf, math.inf) for k in cases}
        for _ in range(runs):  # interleaved, so that a burst of load hits every case alike
            for name, cmd in cases.items():
                got = run(cmd)
                best[name] = tuple(min(a, b) for a, b in zip(best[name], got))
        big = (math.inf, math.inf, math.inf)
        for _ in range(max(1, runs // 2)):
            got = run([ASC, "check", str(files[10**7]), "--no-model"])
            big = tuple(min(a, b) for a, b in zip(big, got))
    bare_w, bare_c = best["bare import"][:2]
    print(f"\nmin of {runs} runs (10^7: min of {max(1, runs // 2)}); load average {os.getloadavg()[0]:.1f}")
    print(f"{'case':40s} {'wall [s]':>9s} {'x bare':>7s} {'CPU [s]':>8s} {'x bare':>7s} {'peak [MiB]':>11s}")
    for name, (w, c, m) in {**best, "check 1e7 rows --no-model": big}.items():
        print(f"{name:40s} {w:9.3f} {w / bare_w:7.2f} {c:8.3f} {c / bare_c:7.2f} {m:11.0f}")
    w6, c6 = best["check 1e6 rows --no-model"][:2]
    print(f"10^7 / 10^6 rows: {big[0] / w6:.1f} x the wall time, {big[1] / c6:.1f} x the CPU time")


def bench_rate() -> None:
    sys.path.insert(0, str(ROOT / "tests"))
    from independent_actuator import Truth, sample, step

    from asc_sizing.bench.extract import torque_rate_max

    t, T, _ = step(Truth(R=0.299, tau_b=0.0, I_max=40.0), duration=1.2, t_step=0.1, dt=5e-6)
    true = float(np.max(np.diff(T) / np.diff(t)))
    print(f"\ntorque rate of the independent model's 17 V step: true maximum {true:.1f} N*m/s")
    print(f"{'fs':>8s} {'draws':>5s} {'mean err':>9s} {'sd':>6s} {'mean u':>7s} {'1u cover':>9s} {'2u cover':>9s}")
    for fs, draws in ((1e3, 100), (1e4, 100), (1e5, 20)):
        rng = np.random.default_rng(int(fs))
        ts, y0 = sample(t, T, fs)
        v, u = [], []
        for _ in range(draws):
            r = torque_rate_max(ts, y0 + 6.0 + rng.normal(0.0, 2.0, ts.size))
            v.append(r.value if r.ok else math.nan)
            u.append(r.se if r.ok else math.nan)
        v, u = np.array(v), np.array(u)
        err = v / true - 1
        c1 = np.mean(np.abs(v - true) <= u)
        c2 = np.mean(np.abs(v - true) <= 2 * u)
        print(
            f"{fs:8.0f} {draws:5d} {100 * np.nanmean(err):+8.2f}% {100 * np.nanstd(err):5.2f}% "
            f"{100 * np.nanmean(u) / true:6.2f}% {100 * c1:8.0f}% {100 * c2:8.0f}%"
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--skip", nargs="*", default=[], choices=["io", "rate"])
    args = ap.parse_args()
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    if "io" not in args.skip:
        bench_io(args.runs)
    if "rate" not in args.skip:
        bench_rate()


if __name__ == "__main__":
    main()
