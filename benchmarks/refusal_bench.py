"""How fast bad or oversized input is refused, in CPU time against sizing the reference spec.

The speed goals the tests once asserted as wall-clock limits live here as ratios (a test only
guards against a hang, through the suite's per-test timeout). Each case runs in a fresh process,
interleaved with the others, ``--runs`` times (min-of-N: other load on the machine only adds
time); CPU time is user + system time of the child (``os.wait4``). Ratios are against
``asc size --no-cache --format json`` of the reference spec (the work a good spec costs); the
bare ``python -c "import numpy, pydantic, typer, rich, yaml"`` is shown as the floor.

Cases and targets (CPU, against sizing the reference):

* an alias bomb (``a9`` = 9^9 copies of a string through YAML anchors): refused by the node
  budget before expansion, <= 1 x (a refusal costs less than the work it refuses);
* ``asc simulate step --dt 1e-7`` (12 million steps): refused with the estimate before the run,
  <= 1 x;
* a FIFO given as the spec: refused without opening it (no reader blocks), <= 1 x;
* the worst of ``--mutations`` seeded random mutations of the reference spec (a value replaced by
  a hostile one: NaN, inf, 1e308, a wrong unit, a string, a list), exit 0, 1 or 2: <= 3 x
  (the fuzz tests once allowed 10 s per example).

Run: ``.venv/bin/python benchmarks/refusal_bench.py [--runs 5] [--mutations 30]``.
"""

from __future__ import annotations

import argparse
import compileall
import os
import random
import sys
import tempfile
from pathlib import Path

import _measure as measure
import yaml

ROOT = Path(__file__).resolve().parents[1]
PY = sys.executable
REFERENCE = ROOT / "configs" / "reference.yaml"
HOSTILE = [float("nan"), float("inf"), -1.0, 0.0, 1e308, "12 parsecs", "1e999 N*m", "banana", [1, 2], {"a": 1}, None]


def cpu(args: list[str]) -> tuple[float, int]:
    """CPU time (user + system) [s] and exit code of one run of ``args``."""
    r = measure.run(args, cwd=ROOT, codes=None)
    return r.cpu, r.code


def alias_bomb(levels: int = 9, width: int = 9) -> str:
    lines = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(1, levels + 1):
        lines.append(f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * width)}]")
    return "\n".join(lines) + "\n"


def leaves(node, prefix=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, (*prefix, i))
    else:
        yield prefix


def mutations(n: int, directory: Path) -> list[Path]:
    """``n`` copies of the reference spec, each with one leaf replaced by a hostile value (seeded)."""
    data = yaml.safe_load(REFERENCE.read_text(encoding="utf-8"))
    paths = list(leaves(data))
    rng = random.Random(2024)
    out = []
    for j in range(n):
        copy = yaml.safe_load(REFERENCE.read_text(encoding="utf-8"))
        *parent, key = rng.choice(paths)
        node = copy
        for p in parent:
            node = node[p]
        node[key] = rng.choice(HOSTILE)
        path = directory / f"mutated-{j:03d}.yaml"
        path.write_text(yaml.safe_dump(copy, sort_keys=False), encoding="utf-8")
        out.append(path)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--mutations", type=int, default=30)
    args = ap.parse_args()
    compileall.compile_dir(str(ROOT / "asc_sizing"), quiet=1)
    asc = str(Path(PY).with_name("asc"))
    with tempfile.TemporaryDirectory(prefix="asc-refusal-") as tmp:
        d = Path(tmp)
        bomb = d / "bomb.yaml"
        bomb.write_text(alias_bomb(), encoding="utf-8")
        fifo = d / "spec.yaml"
        os.mkfifo(fifo)
        cases = {
            "bare import (floor)": [PY, "-c", "import numpy, pydantic, typer, rich, yaml"],
            "alias bomb": [asc, "size", str(bomb)],
            "simulate step --dt 1e-7": [asc, "simulate", "step", "--dt", "1e-7"],
            "FIFO as the spec": [asc, "size", str(fifo)],
            "reference, --no-cache --format json": [asc, "size", str(REFERENCE), "--no-cache", "--format", "json"],
        }
        best = {k: float("inf") for k in cases}
        codes = {}
        for _ in range(args.runs):
            for name, cmd in cases.items():
                c, code = cpu(cmd)
                best[name] = min(best[name], c)
                codes[name] = code
        worst, worst_code = 0.0, None
        for path in mutations(args.mutations, d):
            c, code = cpu([asc, "size", str(path), "--no-cache", "--format", "json"])
            if c > worst:
                worst, worst_code = c, code
    ref_name = "reference, --no-cache --format json"
    ref = best[ref_name]
    print(f"{'case':<40} {'CPU min':>9} {'exit':>5} {'x ref':>7}  target")
    for name, target in (
        ("bare import (floor)", None),
        (ref_name, None),
        ("alias bomb", 1.0),
        ("simulate step --dt 1e-7", 1.0),
        ("FIFO as the spec", 1.0),
    ):
        ratio = best[name] / ref
        verdict = "" if target is None else f"<= {target:g} x: {'met' if ratio <= target else 'NOT met'}"
        print(f"{name:<40} {best[name] * 1e3:>7.0f} ms {codes[name]:>5} {ratio:>6.2f}x  {verdict}")
    label = f"worst of {args.mutations} mutated specs"
    ratio = worst / ref
    verdict = "met" if ratio <= 3 else "NOT met"
    print(f"{label:<40} {worst * 1e3:>7.0f} ms {worst_code:>5} {ratio:>6.2f}x  <= 3 x: {verdict}")


if __name__ == "__main__":
    main()
