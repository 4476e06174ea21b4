"""An independent vehicle model for the tests: CommonRoad's multi-body model (``vehiclemodels``,
``commonroad-vehicle-models`` on PyPI; M. Althoff, G. Wuersching, *CommonRoad: Vehicle Models*,
TU Munich, 2020), with its published BMW 320i parameter set (vehicle 2).

The model has 29 states: a sprung mass that rolls, pitches and heaves on four corner springs and
dampers, anti-roll torsion stiffness per axle, two unsprung axles that roll on compliant tyres
(vertical stiffness ``K_zt``), Pacejka tyre forces. :func:`steady_gradient` solves its steady
cornering directly (every derivative except the pose set to zero, scipy ``root``): no time
integration. :func:`mapped_spec` writes the same vehicle as an asc-sizing spec, so that the
vehicle in the loop can be held against it. Nothing here is imported by the package.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
G_MB = 9.81  # the multi-body model's own gravity [m/s^2]

# unknowns of the steady state (state indices) and the acceleration input that holds the speed
_UNKNOWN = [5, 6, 8, 10, 11, 13, 15, 16, 18, 20, 21, 23, 24, 25, 26, 27, 28]
# derivatives that vanish in steady cornering (all but x, y, yaw and the steering angle)
_EQUATIONS = [3, 5, 7, 9, 10, 12, 14, 15, 17, 19, 20, 22, 23, 24, 25, 26, 27, 28]


def parameters(vehicle_id: int = 2):
    """The published parameter set (1 Ford Escort, 2 BMW 320i, 3 VW Vanagon)."""
    from vehiclemodels.vehicle_parameters import setup_vehicle_parameters

    return setup_vehicle_parameters(vehicle_id=vehicle_id)


def steady_state(p, v: float, delta: float, tol: float = 1e-8) -> np.ndarray:
    """The state of steady cornering at speed ``v`` [m/s] and road-wheel angle ``delta`` [rad]:
    the largest derivative left at most ``tol`` (RuntimeError otherwise)."""
    from scipy.optimize import root
    from vehiclemodels.init_mb import init_mb
    from vehiclemodels.vehicle_dynamics_mb import vehicle_dynamics_mb

    def state(z):
        x = np.zeros(29)
        x[2], x[3] = delta, v
        x[_UNKNOWN] = z[:-1]
        return x

    def residual(z):
        f = np.asarray(vehicle_dynamics_mb(list(state(z)), [0.0, float(z[-1])], p), dtype=float)
        return f[_EQUATIONS]

    x0 = np.asarray(init_mb([0, 0, delta, v, 0, 0, 0], p), dtype=float)
    z0 = np.concatenate([x0[_UNKNOWN], [0.0]])
    z0[_UNKNOWN.index(11)] = 0.5 * (x0[16] + x0[21])  # sprung-mass heave between the axles
    sol = root(residual, z0, method="hybr", options={"xtol": 1e-13})
    left = float(np.max(np.abs(residual(sol.x))))
    if left > tol:  # (hybr may stop short of its xtol yet be converged)
        raise RuntimeError(f"no steady state at delta = {delta:g} rad (derivatives up to {left:.3g}): {sol.message}")
    return state(sol.x)


def steady_gradient(p, speed_kmh: float = 60.0, a_y=(0.5, 1.0, 1.5, 2.0)) -> float:
    """Steady roll gradient of the body against the road [deg/(m/s^2)]: the least-squares slope
    through the origin of ``|phi|`` (state 6) over ``a_y = v_x*r`` for the kinematic wheel angles
    ``l*a/v**2`` of ``a_y`` (the linear range of the tyres)."""
    v = speed_kmh / 3.6
    l = p.a + p.b
    pts = []
    for a in a_y:
        x = steady_state(p, v, l * a / v**2)
        pts.append((abs(x[3] * x[5]), abs(math.degrees(x[6]))))
    A = np.array(pts)
    return float(np.dot(A[:, 0], A[:, 1]) / np.dot(A[:, 0], A[:, 0]))


def mapped_spec(p, tyres: bool = True) -> dict:
    """The multi-body vehicle as an asc-sizing spec (a dict to dump as YAML), on the shipped
    ``configs/reference-drive.yaml`` (targets and actuators kept; a passive drive does not use the
    targets).

    * roll arm ``h_s - h_ra``, axle distances, tracks, roll-centre heights ``h_ra``;
    * suspension roll stiffness per axle ``K_s*T**2/2 - K_ts`` (corner springs plus the anti-roll
      torsion stiffness, negative in the model's sign), the actuator's total stiffness the bar part
      ``-K_ts*gamma**2`` (so that the coil part stays positive);
    * ``tyre_vertical_stiffness`` ``K_zt`` (with ``tyres``);
    * the roll inertia about the sprung mass's centre of gravity ``I_Phi_s`` (the multi-body roll
      equation is about the centre of gravity), the roll damping ``K_sd*T**2/2`` per axle.
    """
    import yaml

    cfg = yaml.safe_load((ROOT / "configs" / "reference-drive.yaml").read_text(encoding="utf-8"))
    v = cfg["vehicle"]
    v.update(
        sprung_mass=f"{p.m_s!r} kg",
        roll_arm=f"{p.h_s - 0.5 * (p.h_raf + p.h_rar)!r} m",
        wheelbase=f"{p.a + p.b!r} m",
        l_f=f"{p.a!r} m",
        l_r=f"{p.b!r} m",
    )
    axles = {
        "front": (p.T_f, p.h_raf, p.K_sf, p.K_tsf, p.K_sdf),
        "rear": (p.T_r, p.h_rar, p.K_sr, p.K_tsr, p.K_sdr),
    }
    damping = {}
    for axle, (T, h, K_s, K_ts, K_sd) in axles.items():
        K_phi, bar = K_s * T**2 / 2 - K_ts, -K_ts
        damping[axle] = K_sd * T**2 / 2
        gamma = v[axle]["transmission_ratio"]
        v[axle].update(
            track=f"{T!r} m",
            roll_centre_height=f"{h!r} m",
            roll_stiffness=f"{K_phi!r} N*m/rad",
            coil_roll_rate=f"{(K_phi - bar) / 2!r} N*m/rad",
            torsion_roll_rate=f"{bar / 2!r} N*m/rad",
        )
        if tyres:
            v[axle]["tyre_vertical_stiffness"] = f"{p.K_zt!r} N/m"
        act = cfg["actuators"][axle]
        act["stiffness"] = {"total": f"{bar * gamma**2!r} N*m/rad", "tolerance": "10 %"}
        act.pop("overrides", None)
    c_total = damping["front"] + damping["rear"]
    cfg["drive"].update(
        roll_inertia_cg=f"{p.I_Phi_s!r} kg*m^2",
        roll_damping=f"{c_total!r} N*m*s/rad",
        roll_damping_front_share=damping["front"] / c_total,
        vehicle_mass=f"{p.m!r} kg",
        yaw_inertia=f"{p.I_z!r} kg*m^2",
    )
    return cfg
