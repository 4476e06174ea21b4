"""A seeded, stratified random sample of the mutation-testing scope, run and summarised.

The whole scope of ``make mutate`` ([tool.mutmut] only_mutate in pyproject.toml) is several
thousand mutants, hours of CPU on two cores. This script draws a repeatable sample per source
file (a stratum), runs only those mutants through mutmut, and estimates the kill rate of the
whole scope from the sample, with its uncertainty. docs/mutation.md records the last run.

    python benchmarks/mutation_sample.py generate      # write the mutants (no tests run; run does it too)
    python benchmarks/mutation_sample.py list          # the sample: one mutant name a line
    python benchmarks/mutation_sample.py run           # nice -n 19 mutmut run --max-children 1 <sample>
    python benchmarks/mutation_sample.py report        # per-file table and the estimate (Markdown)
    python benchmarks/mutation_sample.py report --also OLD   # ... counting verdicts kept in a copy OLD of mutants/

Options (all subcommands): ``--seed`` (default 18), ``--scale`` (multiplies every stratum's size).
``run`` accepts ``--workers`` (mutmut --max-children, default 1), ``--no-nice`` and ``--again``.
mutmut runs the named mutants fastest first (by the time of the tests that cover each), so a run
stopped early (Ctrl-C) has left out the mutants whose tests are slowest; ``report`` counts what
was run and says what was not. A second ``run`` goes on with the mutants that have no verdict
yet (``--again``: all of them).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MUTANTS = ROOT / "mutants"

# Sample size per source file. More weight on the sheet relations, the engine (the paper's
# equations) and the strain-wave gear; the small engine files are taken whole.
STRATA: dict[str, int] = {
    "asc_sizing/checks/relations.py": 60,
    "asc_sizing/engine/torques.py": 28,
    "asc_sizing/engine/roll.py": 20,
    "asc_sizing/engine/curves.py": 15,
    "asc_sizing/engine/holding.py": 17,
    "asc_sizing/engine/rate.py": 4,
    "asc_sizing/engine/stiffness.py": 5,
    "asc_sizing/gear.py": 45,
    "asc_sizing/checks/chain.py": 20,
    "asc_sizing/design/tolerance.py": 30,
    "asc_sizing/usage/stats.py": 30,
    "asc_sizing/drive/discrete.py": 20,
}

# mutmut's exit codes, as its `results` reads them (mutmut.stats.status_by_exit_code)
KILLED = {1, 3}
SURVIVED = {0}
TIMEOUT = {36, -24, 24, 152, 255}
NO_TESTS = {5, 33}


def _mutmut() -> str:
    return str(Path(sys.executable).with_name("mutmut"))


def generate() -> None:
    """Write mutants/ as ``mutmut run`` does before it runs any test (the same calls, in order)."""
    os.chdir(ROOT)
    from mutmut.__main__ import (
        copy_also_copy_files,
        copy_src_dir,
        create_mutants,
        set_mutant_under_test,
        setup_source_paths,
        store_lines_covered_by_tests,
    )
    from mutmut.configuration import config, get_mutants_dir

    set_mutant_under_test("mutant_generation")
    config()
    os.makedirs(get_mutants_dir(), exist_ok=True)
    copy_src_dir()
    copy_also_copy_files()
    setup_source_paths()
    store_lines_covered_by_tests()
    print(create_mutants(1))


EARLIER: list[Path] = []  # report --also: copies of an earlier mutants/ whose verdicts fill gaps


def _meta(path: str) -> dict:
    meta = MUTANTS / (path + ".meta")
    if not meta.exists():
        raise SystemExit(f"{meta} is missing: run `{sys.argv[0]} generate` first")
    data = json.loads(meta.read_text(encoding="utf-8"))
    codes = data["exit_code_by_key"]
    for root in EARLIER:
        old = root / (path + ".meta")
        if old.exists():
            for name, code in json.loads(old.read_text(encoding="utf-8"))["exit_code_by_key"].items():
                if name in codes and codes[name] is None and code is not None:
                    codes[name] = code
    return data


def population() -> dict[str, list[str]]:
    """Every mutant name of the scope, per source file, sorted (the sample must not depend on order)."""
    return {path: sorted(_meta(path)["exit_code_by_key"]) for path in STRATA}


def sample(seed: int, scale: float) -> dict[str, list[str]]:
    rng = random.Random(seed)
    drawn = {}
    for path, names in population().items():
        k = min(len(names), max(1, round(STRATA[path] * scale)))
        drawn[path] = sorted(rng.sample(names, k))
    return drawn


def _status(code: int | None) -> str:
    if code is None:
        return "not run"
    if code in KILLED:
        return "killed"
    if code in SURVIVED:
        return "survived"
    if code in TIMEOUT:
        return "timeout"
    if code in NO_TESTS:
        return "no tests"
    return "suspicious"


def report(seed: int, scale: float) -> None:
    """Per-file counts of the sample and a stratified estimate of the whole scope's kill rate.

    Estimate: p = sum_h W_h p_h over the files h (W_h = N_h / N, p_h the killed share of the
    mutants of h that have a verdict; a timeout counts as killed, as mutmut's score does, a
    mutant no test reaches as not killed), variance
    sum_h W_h^2 p_h (1 - p_h) / (n_h - 1) (1 - n_h / N_h) (sampling without replacement).
    A file with p_h of 0 or 1 contributes no variance by that formula, so its term uses the
    Agresti-Coull-adjusted share (k + 2) / (n + 4) instead, which keeps a small file honest.
    """
    pop = population()
    drawn = sample(seed, scale)
    total_n = sum(len(v) for v in pop.values())
    cols = ["killed", "survived", "timeout", "suspicious", "no tests", "not run"]
    print(f"| file | mutants | sampled | {' | '.join(cols)} |")
    print("|---|" + "---:|" * (len(cols) + 2))
    p_hat = 0.0
    var = 0.0
    weight_run = 0.0
    survivors = []
    sums = dict.fromkeys(cols, 0)
    for path, names in drawn.items():
        codes = _meta(path)["exit_code_by_key"]
        counts = dict.fromkeys(cols, 0)
        for name in names:
            status = _status(codes.get(name))
            counts[status] += 1
            if status in ("survived", "suspicious", "no tests", "timeout"):
                survivors.append((status, name))
        for c in cols:
            sums[c] += counts[c]
        print(
            f"| `{path.removeprefix('asc_sizing/')}` | {len(pop[path])} | {len(names)} | "
            + " | ".join(str(counts[c]) for c in cols)
            + " |"
        )
        # a mutant no test reaches counts as not killed; one whose worker died (suspicious) too
        run = sum(counts[c] for c in ("killed", "timeout", "survived", "suspicious", "no tests"))
        if run:
            w = len(pop[path]) / total_n
            k = counts["killed"] + counts["timeout"]
            p = k / run
            weight_run += w
            p_hat += w * p
            p_var = p if 0 < p < 1 else (k + 2) / (run + 4)
            fpc = 1 - run / len(pop[path])
            var += w * w * p_var * (1 - p_var) / max(run - 1, 1) * fpc
    print(
        f"| **all** | {total_n} | {sum(len(v) for v in drawn.values())} | "
        + " | ".join(str(sums[c]) for c in cols)
        + " |"
    )
    if weight_run:
        est = p_hat / weight_run
        se = math.sqrt(var) / weight_run
        print()
        print(
            f"Estimated kill rate of the scope: {100 * est:.1f} % "
            f"(standard error {100 * se:.1f} points; 95 % interval {100 * (est - 1.96 * se):.1f}"
            f"-{100 * min(1.0, est + 1.96 * se):.1f} %), files weighted by their mutant count"
            + ("" if weight_run > 0.999 else f", over the files that were run ({100 * weight_run:.0f} % of the scope)")
        )
    if survivors:
        print()
        for status, name in survivors:
            print(f"- {status}: `{name}`")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=["generate", "list", "run", "report"])
    ap.add_argument("--seed", type=int, default=18)
    ap.add_argument("--scale", type=float, default=1.0)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--no-nice", action="store_true")
    ap.add_argument("--again", action="store_true", help="run: rerun the mutants that have a verdict too")
    ap.add_argument(
        "--also",
        action="append",
        default=[],
        type=Path,
        help="report: a copy of an earlier mutants/ directory; its verdicts count where mutants/ has none",
    )
    a = ap.parse_args(argv)
    EARLIER.extend(a.also)
    if a.what == "generate":
        generate()
    elif a.what == "list":
        for names in sample(a.seed, a.scale).values():
            print("\n".join(names))
    elif a.what == "run":
        if not all((MUTANTS / (path + ".meta")).exists() for path in STRATA):
            generate()
        names = []
        for path, drawn in sample(a.seed, a.scale).items():
            codes = _meta(path)["exit_code_by_key"]
            # a verdict stands unless --again; a worker that died (no verdict of its own) is rerun
            names += [n for n in drawn if a.again or _status(codes.get(n)) in ("not run", "suspicious")]
        if not names:
            print("every mutant of the sample has a verdict (--again reruns them)")
            return 0
        cmd = [_mutmut(), "run", "--max-children", str(a.workers), *names]
        if not a.no_nice:
            cmd = ["nice", "-n", "19", *cmd]
        env = dict(os.environ, PYTHONDONTWRITEBYTECODE="")
        return subprocess.call(cmd, cwd=ROOT, env=env)
    else:
        report(a.seed, a.scale)
    return 0


if __name__ == "__main__":
    sys.exit(main())
