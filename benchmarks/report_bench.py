"""Time of ``asc report`` (and ``asc figures``) against the bare import of the five core
dependencies plus matplotlib, the floor a figure-drawing command cannot go below.

Each command runs ``--runs`` times in a fresh interpreter, interleaved with the bare import, and
the best and the median of each are printed (best-of-N: the machine may be shared), with the CPU
time (user + system, workers included) beside the wall time. Target:
``asc report`` of the reference spec within 4 x the bare import + matplotlib.

Run: ``.venv/bin/python benchmarks/report_bench.py [--runs 5]``
"""

from __future__ import annotations

import argparse
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ASC = str(Path(sys.executable).with_name("asc"))
BARE = [sys.executable, "-c", "import numpy, pydantic, typer, rich, yaml, matplotlib.pyplot"]


def wall(cmd: list[str]) -> tuple[float, float]:
    """(wall time, CPU time of the process and its children) [s]."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    dt = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return dt, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(ROOT / "asc_sizing")], check=True)
    with tempfile.TemporaryDirectory() as tmp:
        cmds = {
            "bare import + matplotlib": BARE,
            "asc size --format json": [ASC, "size", "--format", "json"],
            "asc report -o r.html": [ASC, "report", str(ROOT / "configs/reference.yaml"), "-o", f"{tmp}/r.html"],
            "asc figures -o DIR (svg)": [ASC, "figures", "-o", f"{tmp}/figs"],
            "asc report --bench examples": [
                ASC,
                "report",
                "--bench",
                str(ROOT / "configs/bench/examples"),
                "-o",
                f"{tmp}/rb.html",
            ],
        }
        times: dict[str, list[tuple[float, float]]] = {k: [] for k in cmds}
        for cmd in cmds.values():  # warm the file cache
            wall(cmd)
        for _ in range(args.runs):
            for name, cmd in cmds.items():
                times[name].append(wall(cmd))
    floor = min(w for w, _ in times["bare import + matplotlib"])
    cpu_floor = min(c for _, c in times["bare import + matplotlib"])
    print(
        f"{'command':<30} {'best [s]':>9} {'median [s]':>11} {'best/floor':>11} {'CPU best [s]':>13} {'CPU/floor':>10}"
    )
    for name, ts in times.items():
        w = [x for x, _ in ts]
        c = [y for _, y in ts]
        print(
            f"{name:<30} {min(w):>9.3f} {statistics.median(w):>11.3f} {min(w) / floor:>10.2f}x "
            f"{min(c):>13.3f} {min(c) / cpu_floor:>9.2f}x"
        )
    ratio = min(w for w, _ in times["asc report -o r.html"]) / floor
    print(f"\nasc report / (bare import + matplotlib), wall, best of {args.runs}: {ratio:.2f} (target <= 4)")


if __name__ == "__main__":
    main()
