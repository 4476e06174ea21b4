"""Fig. 24: the road mix's mean power with the drive defaults, and what the paper's 167 km course
would need to give its 8.8 W (the figures of docs/drive.md, "Fig. 24").

The reference vehicle on the default road classes (`asc drive -m roads`), numba kernel:

1. the default 20 km mix, seeds 1-3, and the paper's course length of 167 km, seeds 1-3, with
   the mean power of each road class;
2. the mountain class's share of the distance (the others scaled to keep their proportions):
   0, 0.05, 0.20, and the share at which the 167 km mix draws 8.8 W (bisection on seed 1,
   checked on seeds 2 and 3);
3. the mountain class's largest lateral acceleration 4.0, 3.0, 2.5, 2.0 m/s^2 at the default
   share, with the p99.9 of |a_y| of the course (Fig. 5 gives 5.5 m/s^2 as the course's maximum).

Mean power = net electrical energy of both actuators / driving time (the drive summary's). About
2-4 minutes with numba. Run: ``.venv/bin/python benchmarks/road_mix_study.py``.
"""

from __future__ import annotations

import time

import numpy as np

PAPER_MEAN_POWER = 8.8  # [W] Fig. 24, "average value for all roads"
COURSE = 167_000.0  # [m] the paper's driving course (Sec. 2.1.2 b)


def with_roads(cfg, distance=None, seed=None, classes=None):
    from asc_sizing.drive.simulate import drive_spec

    d = drive_spec(cfg)
    upd = {k: v for k, v in (("distance", distance), ("seed", seed), ("classes", classes)) if v is not None}
    return cfg.model_copy(update={"drive": d.model_copy(update={"roads": d.roads.model_copy(update=upd)})})


def mountain_share(share: float):
    """The default classes with the mountain class at ``share`` of the distance, the others scaled."""
    from asc_sizing.schema.drive import DEFAULT_ROADS

    rest = sum(c.share for c in DEFAULT_ROADS if c.name != "mountain")
    out = []
    for c in DEFAULT_ROADS:
        s = share if c.name == "mountain" else c.share * (1.0 - share) / rest
        if s > 0:
            out.append(c.model_copy(update={"share": s}))
    return tuple(out)


def mountain_limit(a_max: float):
    from asc_sizing.schema.drive import DEFAULT_ROADS

    return tuple(
        c.model_copy(update={"max_lateral_acceleration": a_max}) if c.name == "mountain" else c for c in DEFAULT_ROADS
    )


def run(cfg):
    from asc_sizing.drive import roads, simulate, summary

    d = simulate.drive_spec(cfg)
    inp = roads.road_mix(cfg, d)
    s = summary.summarize(simulate.run_drive(cfg, inp, rec_every=simulate.record_step(inp)))
    return s, float(np.percentile(np.abs(inp.a_y), 99.9))


def main() -> None:
    from asc_sizing.schema.loader import load_config

    t0 = time.perf_counter()
    cfg, _, _ = load_config(None)

    def show(label, c):
        s, p999 = run(c)
        classes = ", ".join(f"{r['name']} {r['mean_power']:.3g}" for r in s["roads"])
        print(
            f"{label}: {s['mean_power']:.4g} W ({s['energy_per_distance']:.3g} Wh/km, hydraulic/electric "
            f"{s['hydraulic_ratio']:.3g}); p99.9 |a_y| {p999:.3g} m/s^2; classes [W]: {classes}",
            flush=True,
        )
        return s["mean_power"]

    for seed in (1, 2, 3):
        show(f"20 km, seed {seed}", with_roads(cfg, seed=seed))
    course = [show(f"167 km, seed {seed}", with_roads(cfg, COURSE, seed)) for seed in (1, 2, 3)]
    print(f"167 km: {np.mean(course):.3g} +/- {np.std(course, ddof=1):.2g} W (mean and sd of three seeds)")
    for share in (0.0, 0.05, 0.20):
        show(f"167 km, mountain share {share:g}", with_roads(cfg, COURSE, 1, mountain_share(share)))
    lo, hi = 0.0, 0.10
    for _ in range(8):
        mid = 0.5 * (lo + hi)
        p, _ = run(with_roads(cfg, COURSE, 1, mountain_share(mid)))
        lo, hi = (mid, hi) if p["mean_power"] < PAPER_MEAN_POWER else (lo, mid)
    share = 0.5 * (lo + hi)
    print(f"mountain share for {PAPER_MEAN_POWER} W on seed 1: {share:.4f}")
    for seed in (2, 3):
        show(f"167 km, mountain share {share:.4f}, seed {seed}", with_roads(cfg, COURSE, seed, mountain_share(share)))
    for a in (4.0, 3.0, 2.5, 2.0):
        show(f"167 km, mountain a_y limit {a:g} m/s^2", with_roads(cfg, COURSE, 1, mountain_limit(a)))
    print(f"{time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
