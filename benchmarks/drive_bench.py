"""Benchmark of ``asc drive``: the coupled body + two-actuator loop, compiled and in Python.

Prints (min of ``--repeat`` runs; the machine is shared, so the minimum is the figure):

1. one hour of the road mix at the spec's control rate (1 kHz, both actuators): kernel time,
   whole run (road generation, targets, kernel, summary), real-time factor. Target <= 5 s.
2. a batch of 100 parameter variants (gear efficiencies, winding resistance) over a 10-minute
   log. Target <= 30 s.
3. the same loop in the Python reference path on a 60 s slice, per step, extrapolated.
4. the fixed cost of the first compiled call in a fresh process (numba import + cached kernel).

Run: ``.venv/bin/python benchmarks/drive_bench.py [--repeat 3]``.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
import time

import numpy as np


def best_of(fn, repeat, cpu=None):
    """Smallest wall time of ``repeat`` runs (and, with ``cpu`` a list, its smallest CPU time,
    all threads of the process, appended to it)."""
    best = best_cpu = math.inf
    out = None
    for _ in range(repeat):
        c = time.process_time()
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
        best_cpu = min(best_cpu, time.process_time() - c)
    if cpu is not None:
        cpu.append(best_cpu)
    return best, out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()

    from asc_sizing.drive import kernel, roads, simulate, summary
    from asc_sizing.drive.inputs import DriveInputs
    from asc_sizing.schema.drive import DriveSpec, RoadMixSpec
    from asc_sizing.schema.loader import load_config

    if not kernel.numba_available():
        sys.exit("numba is not installed: pip install -e '.[drive]'")
    cfg = load_config(None)[0]
    base = DriveSpec()
    # about one hour: the default mix averages ~15.7 m/s
    drive = base.model_copy(update={"roads": RoadMixSpec(distance=56_700.0)})
    c = cfg.model_copy(update={"drive": drive})
    inputs = roads.road_mix(c, drive)
    hours = inputs.n_steps * inputs.dt / 3600.0
    simulate.run_drive(c, DriveInputs("warm", inputs.dt, inputs.a_y[:1000]))  # compile / load the cache

    prepared = simulate.prepare(c, inputs, True)
    t_kernel, run = best_of(
        lambda: simulate.run_drive(c, inputs, rec_every=simulate.record_step(inputs), prepared=prepared), args.repeat
    )

    def whole():
        inp = roads.road_mix(c, drive)
        r = simulate.run_drive(c, inp, rec_every=simulate.record_step(inp))
        return summary.summarize(r)

    cpu_whole: list[float] = []
    t_whole, s = best_of(whole, args.repeat, cpu_whole)
    steps = inputs.n_steps
    print(f"1. road mix: {inputs.n_steps * inputs.dt:.0f} s of driving ({hours:.3f} h), {steps} steps of 1 ms")
    print(f"   kernel {t_kernel:.3f} s ({steps / t_kernel / 1e6:.2f} M steps/s), whole run {t_whole:.3f} s")
    print(
        f"   real-time factor {inputs.n_steps * inputs.dt / t_whole:.0f}x; one hour in {t_whole / hours:.2f} s", end=""
    )
    print(f" ({cpu_whole[0] / hours:.2f} s CPU)")
    print(f"   mean power {s['mean_power']:.3g} W")

    # 2. batch of 100 variants over 10 minutes
    n10 = int(round(600.0 / inputs.dt))
    log = DriveInputs("log", inputs.dt, inputs.a_y[:n10], inputs.speed[:n10], inputs.steering[:n10])
    rng = np.random.default_rng(0)
    changes = [
        {
            axle: {
                "eta_p": float(0.73 * (1 + 0.05 * rng.standard_normal())),
                "eta_n": float(0.51 * (1 + 0.05 * rng.standard_normal())),
                "R": float(0.299 * (1 + 0.05 * rng.standard_normal())),
            }
            for axle in ("front", "rear")
        }
        for _ in range(100)
    ]
    cpu: list[float] = []
    t_batch, runs = best_of(lambda: simulate.run_variants(c, log, changes, compiled=True), max(1, args.repeat - 1), cpu)
    powers = [summary.summarize(r)["mean_power"] for r in runs]
    print(f"2. 100 variants x 10 min: {t_batch:.2f} s wall, {cpu[0]:.2f} s CPU over all threads ", end="")
    print(f"({100 * n10 / t_batch / 1e6:.2f} M steps/s wall); ", end="")
    print(f"mean power {np.min(powers):.3g} .. {np.max(powers):.3g} W")

    # 3. Python reference on a 60 s slice
    n60 = int(round(60.0 / inputs.dt))
    sl = DriveInputs("slice", inputs.dt, inputs.a_y[:n60], inputs.speed[:n60], inputs.steering[:n60])
    t_py, _ = best_of(lambda: simulate.run_drive(c, sl, compiled=False), 1)
    t_nb, _ = best_of(lambda: simulate.run_drive(c, sl, compiled=True), args.repeat)
    per = t_py / n60
    print(f"3. Python reference: {per * 1e6:.1f} us/step -> one hour {per * 3.6e6:.0f} s; ", end="")
    print(f"compiled {t_nb / n60 * 1e9:.0f} ns/step on the same slice ({t_py / t_nb:.0f}x)")

    # 4. first call in a fresh process
    code = (
        "import time; t=time.perf_counter(); from asc_sizing.drive import kernel; kernel.loop('drive_steps', True); "
        "kernel.loop('lowpass', True); print(time.perf_counter()-t)"
    )
    t_first = min(
        float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
        for _ in range(args.repeat)
    )
    print(f"4. numba import + cached kernels in a fresh process: {t_first:.2f} s")


if __name__ == "__main__":
    main()
