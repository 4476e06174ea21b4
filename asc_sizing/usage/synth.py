"""A synthetic test fleet: partitioned Parquet drive logs from a documented generative model.

Model (docs/usage.md, "Synthetic fleet"): every trip runs on one road class. Its speed is the
class speed times a smooth start/stop ramp times ``1 + `` a sum of slow sinusoids; the road's
curvature is a sum of sinusoids in distance; the driver steers a steady-state single-track
model of the spec's vehicle through that curvature, ``delta_sw = i_s * (l + K_us v^2) * kappa``
(``K_us`` from the axle loads and cornering stiffnesses), and adds evasive lane-change pulses
and a parking manoeuvre at each end of the trip. The lateral acceleration is the single-track
response ``a_y = v^2 delta_sw / (i_s (l + K_us v^2))``. Sensors add noise and quantisation; the
logger drops samples in gaps and sensor dropouts. All true derivatives are analytic, so the
noise-free truth of every channel is known exactly (:func:`trip_signals`).
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from asc_sizing.constants import RAD_PER_DEG
from asc_sizing.usage.params import KMH


@dataclass(frozen=True)
class RoadClass:
    """Speed and curvature statistics of one road class."""

    speed: float  # mean cruising speed [km/h]
    speed_variation: float  # relative amplitude of the slow speed variation [-]
    curvature_rms: float  # RMS road curvature [1/m]
    wavelengths: tuple[float, float]  # range of curvature wavelengths [m]
    share: float  # share of trips [-]
    trip_minutes: float  # mean trip duration [min]
    lane_changes_per_hour: float  # evasive lane-change pulses [1/h]
    turns_per_hour: float  # turns at junctions (slow down, steer into a tight radius, unwind) [1/h]


ROAD_CLASSES: dict[str, RoadClass] = {
    "urban": RoadClass(40, 0.25, 1 / 120, (40, 400), 0.35, 25, 6, 60),
    "rural": RoadClass(70, 0.15, 1 / 400, (100, 1500), 0.30, 40, 4, 12),
    "mountain": RoadClass(45, 0.20, 1 / 100, (60, 500), 0.10, 40, 4, 6),
    "highway": RoadClass(110, 0.10, 1 / 2000, (500, 5000), 0.25, 60, 2, 0),
}


@dataclass(frozen=True)
class VehicleModel:
    """Steady-state single-track model: ``delta_sw = i_s (l + K_us v^2) kappa``."""

    wheelbase: float  # l [m]
    l_f: float  # [m]
    l_r: float  # [m]
    mass: float  # [kg]
    cornering_front: float = 90_000.0  # C_f, axle cornering stiffness [N/rad]
    cornering_rear: float = 110_000.0  # C_r [N/rad]
    steering_ratio: float = 16.0  # i_s [-]

    @property
    def understeer_gradient(self) -> float:
        """``K_us = m/l * (l_r/C_f - l_f/C_r)`` [rad/(m/s^2)] (single-track model)."""
        return self.mass / self.wheelbase * (self.l_r / self.cornering_front - self.l_f / self.cornering_rear)

    @classmethod
    def from_spec(cls, cfg, mass_factor: float = 1.12) -> VehicleModel:
        """The spec's geometry; total mass = sprung mass * ``mass_factor`` (unsprung parts)."""
        v = cfg.vehicle
        return cls(v.wheelbase, v.l_f, v.l_r, v.sprung_mass * mass_factor)


@dataclass(frozen=True)
class Sensors:
    """Logger and sensor imperfections."""

    rate: float = 50.0  # sample rate [Hz]
    steering_noise: float = 0.1  # [deg] RMS
    steering_resolution: float = 0.1  # [deg]
    lateral_noise: float = 0.05  # [m/s^2] RMS
    speed_noise: float = 0.2  # [km/h] RMS
    gap_probability: float = 0.3  # per trip: one gap of 1-5 s without samples
    dropout_probability: float = 0.1  # per trip: 0.5 s of NaN lateral acceleration


@dataclass(frozen=True)
class TripPlan:
    vehicle: str
    trip: str
    road: str
    duration: float  # [s]
    seed: tuple[int, ...]


@dataclass
class FleetPlan:
    vehicle: VehicleModel
    sensors: Sensors
    trips: list[TripPlan]
    seed: int
    hours: float
    classes: dict[str, RoadClass] = field(default_factory=lambda: dict(ROAD_CLASSES))


def plan_fleet(vehicles: int, hours: float, seed: int, vehicle: VehicleModel, sensors: Sensors | None = None):
    """Trips of ``vehicles`` vehicles sharing ``hours`` of driving in total."""
    sensors = sensors or Sensors()
    rng = np.random.default_rng([seed, 0])
    names = list(ROAD_CLASSES)
    shares = np.array([ROAD_CLASSES[n].share for n in names])
    trips = []
    per_vehicle = hours * 3600.0 / vehicles
    for iv in range(vehicles):
        left, it = per_vehicle, 0
        while left > 1.0:
            road = names[int(rng.choice(len(names), p=shares / shares.sum()))]
            d = max(300.0, rng.exponential(ROAD_CLASSES[road].trip_minutes * 60.0))
            d = min(d, left)
            if d < 120.0 and it > 0:
                break
            trips.append(TripPlan(f"V{iv:03d}", f"T{it:04d}", road, float(round(d, 3)), (seed, iv, it)))
            left -= d
            it += 1
    return FleetPlan(vehicle, sensors, trips, seed, hours)


def _sines(rng, k: int, lo: float, hi: float, rms: float):
    """``k`` sinusoids with wavenumbers log-uniform over [2pi/hi, 2pi/lo] and total RMS ``rms``."""
    lam = np.exp(rng.uniform(math.log(lo), math.log(hi), k))
    w = rng.uniform(0.5, 1.5, k)
    amp = rms * math.sqrt(2.0) * w / math.sqrt((w * w).sum())
    return amp, 2 * math.pi / lam, rng.uniform(0, 2 * math.pi, k)


def _eval(amp, wn, ph, x):
    """Sum of ``amp sin(wn x + ph)`` and its derivative in x."""
    arg = np.multiply.outer(x, wn) + ph
    return np.sin(arg) @ amp, np.cos(arg) @ (amp * wn)


def _smooth_step(x):
    """0 -> 1 over x in [0, 1] as the cycloid ``x - sin(2 pi x) / (2 pi)`` (its first and second
    derivatives vanish at both ends), and its derivative in x."""
    x = np.clip(x, 0.0, 1.0)
    return x - np.sin(2 * math.pi * x) / (2 * math.pi), 1.0 - np.cos(2 * math.pi * x)


def _turns(rng, t, T, Tr, rc: RoadClass, V: float, i_s: float, l: float):
    """Junction turns: the speed falls to 15-25 km/h (factor ``D``), the driver winds the wheel
    to a 10-20 m radius in 1.5-3 s, holds, and unwinds (steering ``turn``). Returns ``D, dD/dt,
    turn, d turn/dt``; turns lie in separate slots of the trip."""
    D, dD = np.ones_like(t), np.zeros_like(t)
    turn, d_turn = np.zeros_like(t), np.zeros_like(t)
    slot = 30.0
    n_slots = int((T - 2 * Tr) // slot)
    n_turns = min(n_slots, int(rng.poisson(rc.turns_per_hour * T / 3600.0)))
    if n_turns == 0:
        return D, dD, turn, d_turn
    for k in np.sort(rng.choice(n_slots, n_turns, replace=False)):
        t0 = Tr + k * slot
        brake, wind, hold = rng.uniform(4, 8), rng.uniform(1.5, 3.0), rng.uniform(1.0, 3.0)
        depth = max(0.0, 1.0 - rng.uniform(15, 25) * KMH / V)
        radius = rng.uniform(10, 20)
        amp = rng.choice([-1.0, 1.0]) * i_s * l / radius  # steering-wheel angle of the radius at low speed [rad]
        # speed: down over `brake`, low while turning, up again over `brake`
        ts = t0 + brake  # turn starts
        te = ts + 2 * wind + hold  # turn ends
        i0, i1 = np.searchsorted(t, [t0, te + brake])
        tt = t[i0:i1]
        down, d_down = _smooth_step((tt - t0) / brake)
        up, d_up = _smooth_step((tt - te) / brake)
        f = down - up
        D[i0:i1] = 1.0 - depth * f
        dD[i0:i1] = -depth * (d_down / brake - d_up / brake)
        on, d_on = _smooth_step((tt - ts) / wind)
        off, d_off = _smooth_step((tt - ts - wind - hold) / wind)
        turn[i0:i1] = amp * (on - off)
        d_turn[i0:i1] = amp * (d_on - d_off) / wind
    return D, dD, turn, d_turn


def trip_signals(plan: TripPlan, fleet: FleetPlan) -> dict[str, np.ndarray]:
    """Noise-free signals of a trip at the sample times (SI): ``t, v, delta, a_y`` and the exact
    derivatives ``omega = d delta/dt`` and ``jerk = d a_y/dt``."""
    rc = fleet.classes[plan.road]
    veh = fleet.vehicle
    rng = np.random.default_rng(list(plan.seed))
    dt = 1.0 / fleet.sensors.rate
    t = np.arange(int(plan.duration / dt)) * dt
    T = plan.duration
    # start/stop ramp R(t): half-cosine over Tr at both ends
    Tr = min(40.0, T / 4)
    R = np.ones_like(t)
    dR = np.zeros_like(t)
    a, b = t < Tr, t > T - Tr
    R[a] = 0.5 * (1 - np.cos(math.pi * t[a] / Tr))
    dR[a] = 0.5 * math.pi / Tr * np.sin(math.pi * t[a] / Tr)
    R[b] = 0.5 * (1 - np.cos(math.pi * (T - t[b]) / Tr))
    dR[b] = -0.5 * math.pi / Tr * np.sin(math.pi * (T - t[b]) / Tr)
    # slow speed variation S(t) = 1 + sum, kept positive
    s_amp, s_wn, s_ph = _sines(rng, 3, 20.0, 300.0, rc.speed_variation / math.sqrt(2))
    s_amp *= min(1.0, 0.7 / np.abs(s_amp).sum())
    S, dS = _eval(s_amp, s_wn, s_ph, t)
    S += 1.0
    V = rc.speed * KMH
    D, dD, turn, d_turn = _turns(rng, t, T, Tr, rc, V, veh.steering_ratio, veh.wheelbase)
    v = V * R * S * D
    dv = V * (dR * S * D + R * dS * D + R * S * dD)
    # distance by the trapezoidal rule, road curvature kappa(s)
    s = np.concatenate(([0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * dt)))
    k_amp, k_wn, k_ph = _sines(rng, 6, *rc.wavelengths, rc.curvature_rms)
    kap, dkap_ds = _eval(k_amp, k_wn, k_ph, s)
    dkap = dkap_ds * v
    i_s, l, K = veh.steering_ratio, veh.wheelbase, veh.understeer_gradient
    G = l + K * v * v
    dG = 2 * K * v * dv
    delta_road = i_s * G * kap
    d_delta_road = i_s * (dG * kap + G * dkap)
    # extra steering: parking manoeuvres while the ramp is low, evasive lane-change pulses
    extra = np.zeros_like(t)
    d_extra = np.zeros_like(t)
    park_amp, park_T = 400 * RAD_PER_DEG, 10.0
    q = (1 - R) ** 4
    dq = -4 * (1 - R) ** 3 * dR
    sp = np.sin(2 * math.pi * t / park_T)
    extra += park_amp * sp * q
    d_extra += park_amp * (2 * math.pi / park_T * np.cos(2 * math.pi * t / park_T) * q + sp * dq)
    n_lc = rng.poisson(rc.lane_changes_per_hour * T / 3600.0)
    for _ in range(n_lc):
        Tp = rng.uniform(1.0, 2.5)
        A = rng.uniform(20, 80) * RAD_PER_DEG * rng.choice([-1.0, 1.0])
        t0 = rng.uniform(Tr, max(Tr, T - Tr - Tp))
        i0, i1 = np.searchsorted(t, [t0, t0 + Tp])
        tau = t[i0:i1] - t0
        ph = 2 * math.pi * tau / Tp
        win = np.sin(ph / 2) ** 2
        extra[i0:i1] += A * np.sin(ph) * win
        d_extra[i0:i1] += A * (2 * math.pi / Tp) * (np.cos(ph) * win + np.sin(ph) * 0.5 * np.sin(ph))
    extra += turn
    d_extra += d_turn
    delta = delta_road + extra
    omega = d_delta_road + d_extra
    # single-track steady-state response to the total steering
    ay = v * v * kap + v * v * extra / (i_s * G)
    g = v * v / (i_s * G)
    dg = (2 * v * dv * G - v * v * dG) / (i_s * G * G)
    jerk = 2 * v * dv * kap + v * v * dkap + dg * extra + g * d_extra
    return {"t": t, "v": v, "delta": delta, "ay": ay, "omega": omega, "jerk": jerk}


def logged(plan: TripPlan, fleet: FleetPlan, truth: dict[str, np.ndarray] | None = None):
    """What the logger records: noisy, quantised channels in the column units, samples removed
    in a gap, a NaN dropout. Returns ``(columns, keep)`` with ``keep`` the kept sample mask."""
    truth = truth or trip_signals(plan, fleet)
    sen = fleet.sensors
    rng = np.random.default_rng([*plan.seed, 1])
    t, n = truth["t"], truth["t"].size
    steer = truth["delta"] / RAD_PER_DEG + rng.normal(0, sen.steering_noise, n)
    steer = np.round(steer / sen.steering_resolution) * sen.steering_resolution
    ay = truth["ay"] + rng.normal(0, sen.lateral_noise, n)
    speed = np.maximum(truth["v"] / KMH + rng.normal(0, sen.speed_noise, n), 0.0)
    keep = np.ones(n, dtype=bool)
    if rng.random() < sen.gap_probability and n > 1000:
        g0 = int(rng.integers(100, n - 600))
        keep[g0 : g0 + int(rng.uniform(1, 5) * sen.rate)] = False
    if rng.random() < sen.dropout_probability and n > 1000:
        d0 = int(rng.integers(100, n - 100))
        ay[d0 : d0 + int(0.5 * sen.rate)] = np.nan
    cols = {
        "time [s]": t[keep],
        "speed [km/h]": speed[keep],
        "steering_angle [deg]": steer[keep],
        "lateral_acceleration [m/s^2]": ay[keep],
    }
    return cols, keep


SYNTHETIC_KEY = b"asc-sizing.synthetic"
"""Parquet key-value metadata of every trip file the generator writes (value ``true``)."""


def fleet_files(fleet: FleetPlan, progress=None):
    """The files of the fleet, one trip at a time, as ``(name, bytes)``: ``vehicle=V/trip=T/part-0.parquet``
    for each trip and ``_synth.json`` (the generating parameters)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    for plan in fleet.trips:
        cols, _ = logged(plan, fleet)
        # the mark travels with the file: copied partitions still say they are synthetic
        table = pa.table(cols).replace_schema_metadata({SYNTHETIC_KEY: b"true", b"asc-sizing.seed": str(fleet.seed)})
        buf = pa.BufferOutputStream()
        pq.write_table(table, buf)
        yield f"vehicle={plan.vehicle}/trip={plan.trip}/part-0.parquet", buf.getvalue().to_pybytes()
        if progress:
            progress(1)
    meta = {
        "generator": "asc usage synth",
        "seed": fleet.seed,
        "hours": fleet.hours,
        "vehicle": asdict(fleet.vehicle) | {"understeer_gradient": fleet.vehicle.understeer_gradient},
        "sensors": asdict(fleet.sensors),
        "road_classes": {k: asdict(v) for k, v in fleet.classes.items()},
        "trips": [asdict(p) for p in fleet.trips],
    }
    yield "_synth.json", json.dumps(meta, indent=1) + "\n"


def write_fleet(out: str | Path, fleet: FleetPlan, progress=None) -> Path:
    """Write the fleet (:func:`fleet_files`) into the directory ``out`` through the output gate.
    Returns the output directory."""
    from asc_sizing.io.outputs import OutputDir

    target = OutputDir(out, "-o")
    for name, data in fleet_files(fleet, progress):
        target.write(name, data)
    return Path(out)


def load_plan(directory: str | Path) -> FleetPlan:
    """The :class:`FleetPlan` recorded in ``DIR/_synth.json``."""
    from asc_sizing.io.inputs import read_bytes

    meta = json.loads(read_bytes(Path(directory) / "_synth.json", "generator record"))
    veh = {k: v for k, v in meta["vehicle"].items() if k != "understeer_gradient"}
    classes = {k: RoadClass(**{**v, "wavelengths": tuple(v["wavelengths"])}) for k, v in meta["road_classes"].items()}
    trips = [TripPlan(**{**p, "seed": tuple(p["seed"])}) for p in meta["trips"]]
    return FleetPlan(VehicleModel(**veh), Sensors(**meta["sensors"]), trips, meta["seed"], meta["hours"], classes)
