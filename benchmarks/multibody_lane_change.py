"""Make the test fixture tests/data/multibody-lane-change-bmw320i.csv: CommonRoad's multi-body
vehicle model driven through asc's ISO 3888-1 double lane change at 60 km/h.

1. asc's preview driver steers the multi-body BMW 320i as mapped onto a spec
   (``tests/multibody_oracle.py``: ``mapped_spec``) through the course; its road-wheel angle is
   the input of the multi-body model (``vehicle_dynamics_mb``), followed by a steering-rate
   command with a stiff correction, with a proportional speed hold at 60 km/h. The preview
   driver's single-track model takes the multi-body tyres' linear cornering stiffness.
2. The multi-body model starts from (nearly) steady straight running and is integrated with
   scipy ``solve_ivp`` (LSODA, rtol 1e-8, atol 1e-10, output every 1 ms).
3. Written every 5 ms: the lateral acceleration of the sprung mass's centre of gravity
   ``a_G = sum(Y_s)/m_s`` (``dv_y/dt + r*v_x``), that of the body point on the roll axis
   ``a_R = a_G - h_s*phi''`` and the body's roll against the road ``phi``.

About 2.5 minutes on a shared 2-core machine. Needs the test extra (commonroad-vehicle-models,
scipy, pyyaml). Run: ``.venv/bin/python benchmarks/multibody_lane_change.py [-o FILE]``; it
prints the peak roll and accelerations (fixture: 4.196 deg, 4.51 and 4.21 m/s^2).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

import multibody_oracle as mb  # noqa: E402

DT = 0.001  # [s] output step of the integration
KEEP = 5  # every KEEP-th output step is written


def driver_steering(p):
    """Road-wheel angle [rad] and speed [m/s] of asc's ISO 3888-1 driver on the mapped vehicle."""
    import yaml

    from asc_sizing.drive import manoeuvres
    from asc_sizing.drive.simulate import drive_spec
    from asc_sizing.schema.loader import load_config_bytes

    spec = mb.mapped_spec(p)
    l = p.a + p.b
    Fz_f = (p.m_s * mb.G_MB * p.b / l + p.m_uf * mb.G_MB) / 2
    Fz_r = (p.m_s * mb.G_MB * p.a / l + p.m_ur * mb.G_MB) / 2
    spec["drive"]["cornering_stiffness_front"] = f"{2 * abs(p.tire.p_ky1) * Fz_f!r} N/rad"
    spec["drive"]["cornering_stiffness_rear"] = f"{2 * abs(p.tire.p_ky1) * Fz_r!r} N/rad"
    cfg, _, _ = load_config_bytes(yaml.safe_dump(spec, sort_keys=False).encode(), "multibody.yaml")
    d = drive_spec(cfg)
    inp = manoeuvres.iso3888(cfg, d)
    return inp.steering / d.steering_ratio, float(inp.speed[0])


def simulate(p, delta: np.ndarray, v0: float, tail: float = 1.0):
    """The multi-body run: time, a_G, a_R [m/s^2] and the body roll [rad]."""
    from scipy.integrate import solve_ivp
    from vehiclemodels.vehicle_dynamics_mb import vehicle_dynamics_mb

    delta = np.concatenate([delta, np.full(int(tail / DT), delta[-1])])
    n = delta.size
    t = np.arange(n) * DT
    rate = np.gradient(delta, DT)
    # straight running: the root finder stops with derivatives up to about 0.01 left at zero wheel
    # angle (the fixture was made from this start); the 20 m lead-in of the course settles them
    x0 = mb.steady_state(p, v0, float(delta[0]), tol=math.inf)

    def rhs(time_s, x):
        k = min(int(time_s / DT), n - 1)
        steer_rate = rate[k] + 50.0 * (delta[k] - x[2])
        return vehicle_dynamics_mb(list(x), [steer_rate, 2.0 * (v0 - x[3])], p)

    sol = solve_ivp(rhs, (0.0, t[-1]), x0, method="LSODA", t_eval=t, rtol=1e-8, atol=1e-10, max_step=0.005)
    if not sol.success:
        raise RuntimeError(sol.message)
    X = sol.y.T
    F = np.array([vehicle_dynamics_mb(list(x), [0.0, 0.0], p) for x in X])
    a_G = F[:, 10] + X[:, 5] * X[:, 3]
    a_R = a_G - (p.h_s - 0.5 * (p.h_raf + p.h_rar)) * F[:, 7]
    return t, a_G, a_R, X[:, 6]


def main() -> None:
    import vehiclemodels

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", type=Path, default=ROOT / "tests" / "data" / "multibody-lane-change-bmw320i.csv")
    args = ap.parse_args()
    t0 = time.perf_counter()
    p = mb.parameters(2)
    delta, v0 = driver_steering(p)
    t, a_G, a_R, phi = simulate(p, delta, v0)
    version = getattr(vehiclemodels, "__version__", "3.0.2")
    lines = [
        f"# CommonRoad multi-body vehicle model (commonroad-vehicle-models {version}, vehicle_dynamics_mb,",
        "# parameter set 2: BMW 320i) driven through the ISO 3888-1 double lane change at 60 km/h by the",
        "# road-wheel angle of asc's preview driver; integrated with scipy LSODA (rtol 1e-8), every 5th",
        "# millisecond kept. a_G: lateral acceleration of the sprung mass's centre of gravity; a_R: of the",
        "# body point on the roll axis, a_G - h_s*phi''; roll: the body's roll against the road (left turn",
        "# negative). Made by benchmarks/multibody_lane_change.py.",
        "time [s],a_G [m/s^2],a_R [m/s^2],roll [deg]",
    ]
    for k in range(0, t.size, KEEP):
        lines.append(f"{t[k]:.7g},{a_G[k]:.7g},{a_R[k]:.7g},{np.degrees(phi[k]):.7g}")
    args.output.write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(f"peak roll {np.degrees(np.max(np.abs(phi))):.4f} deg, peak a_G {np.max(np.abs(a_G)):.3f} m/s^2, ")
    print(f"peak a_R {np.max(np.abs(a_R)):.3f} m/s^2; {time.perf_counter() - t0:.0f} s; wrote {args.output}")


if __name__ == "__main__":
    main()
