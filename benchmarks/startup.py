"""Start-up of ``asc size`` in CPU time against the bare import of its five dependencies.

Runs, interleaved and ``--runs`` times each (min-of-N, since other load on the machine only
adds time): the bare ``python -c "import numpy, pydantic, typer, rich, yaml"``, ``asc size``
(table), ``asc size --format json`` and the same two with ``--no-cache`` (the transient model run
every time). CPU time is user + system time of the child process (``os.wait4``), so waiting for
a busy machine does not count. The package is byte-compiled first, as an installed one is.

Run: ``.venv/bin/python benchmarks/startup.py [--runs 15]``. Target: ``asc size`` <= 1.6 x the
bare import (cache warm), in CPU.
"""

from __future__ import annotations

import argparse
import compileall
import statistics
import subprocess
import sys
from pathlib import Path

import _measure as measure

ROOT = Path(__file__).resolve().parents[1]
PY = sys.executable
TARGET = 1.6


def cpu_and_wall(args: list[str]) -> tuple[float, float]:
    """CPU (user + system) and wall time [s] of one run of ``args``."""
    r = measure.run(args, cwd=ROOT, codes=None)
    return r.cpu, r.wall


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=15)
    args = ap.parse_args()
    compileall.compile_dir(str(ROOT / "asc_sizing"), quiet=1)
    asc = str(Path(PY).with_name("asc"))
    commands = {
        "bare import (numpy, pydantic, typer, rich, yaml)": [PY, "-c", "import numpy, pydantic, typer, rich, yaml"],
        "asc size (table)": [asc, "size"],
        "asc size --format json": [asc, "size", "--format", "json"],
        "asc size --no-cache (table)": [asc, "size", "--no-cache"],
        "asc size --no-cache --format json": [asc, "size", "--no-cache", "--format", "json"],
    }
    subprocess.run([asc, "size"], cwd=ROOT, capture_output=True)  # fill the cache
    cpu: dict[str, list[float]] = {k: [] for k in commands}
    wall: dict[str, list[float]] = {k: [] for k in commands}
    for _ in range(args.runs):
        for name, cmd in commands.items():
            c, w = cpu_and_wall(cmd)
            cpu[name].append(c)
            wall[name].append(w)
    bare = min(next(iter(cpu.values())))
    print(f"{'':52s} {'CPU min':>8s} {'CPU med':>8s} {'wall min':>9s}   CPU min / bare")
    for name in commands:
        ratio = min(cpu[name]) / bare
        print(
            f"{name:52s} {min(cpu[name]) * 1e3:6.0f} ms {statistics.median(cpu[name]) * 1e3:6.0f} ms "
            f"{min(wall[name]) * 1e3:7.0f} ms   {ratio:5.2f} x"
        )
    size = min(cpu["asc size (table)"]) / bare
    print(f"target: asc size <= {TARGET} x the bare import in CPU: {'met' if size <= TARGET else 'NOT met'}")


if __name__ == "__main__":
    main()
