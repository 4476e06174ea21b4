"""What a drive gave: the summary (roll against lateral acceleration, Fig. 22; energy, Figs. 23-24)
and the recorded series."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from asc_sizing.constants import DEG_PER_RAD
from asc_sizing.drive import kernel
from asc_sizing.drive.simulate import AXLES, DriveRun

TARGET_WINDOW = 0.25  # half-width of the |a_y| window of the roll at the target [m/s^2]
HYSTERESIS_MIN_PEAK = 1.0  # half-waves of |a_y| below this peak are left out [m/s^2]


def folded(a_y, phi):
    """``|a_y|`` and the roll angle signed like ``a_y`` (left and right turns on one curve)."""
    sgn = np.where(a_y < 0, -1.0, 1.0)
    return np.abs(a_y), phi * sgn


def roll_at(a_abs, phi_f, target: float, window: float = TARGET_WINDOW) -> float | None:
    """Roll angle at ``|a_y| = target`` [rad], approached from below: a straight line fitted to
    the samples with ``target - 2*window <= |a_y| <= target`` (the target curve has a kink at
    the blend start, which is often the target point), evaluated at the target; None when fewer
    than 3 samples or when they do not reach within ``window`` of the target."""
    sel = (a_abs >= target - 2.0 * window) & (a_abs <= target)
    if np.count_nonzero(sel) < 3:
        return None
    x, y = a_abs[sel], phi_f[sel]
    if x.max() < target - window or np.ptp(x) < 0.2 * window:
        return None
    slope, icpt = np.polyfit(x - target, y, 1)
    return float(icpt)


def roll_gradient(a_abs, phi_f, limit: float) -> float | None:
    """Least-squares roll gradient through the origin of the samples with ``|a_y| <= limit``
    [rad/(m/s^2)]; None when there are none."""
    sel = (a_abs <= limit) & (a_abs > 0.05 * limit)
    if np.count_nonzero(sel) < 3:
        return None
    x, y = a_abs[sel], phi_f[sel]
    return float(np.dot(x, y) / np.dot(x, x))


def hysteresis_width(a_y, phi, min_peak: float = HYSTERESIS_MIN_PEAK) -> float | None:
    """Largest roll difference between loading and unloading at equal ``|a_y|`` [rad].

    Every half-wave of ``a_y`` (between sign changes) whose peak ``|a_y|`` reaches ``min_peak``
    is split at its peak; the loading and unloading branches are interpolated at common levels
    between 20 % and 95 % of the peak, and the largest ``|difference|`` over all half-waves is
    returned (None without such a half-wave).
    """
    a_abs, phi_f = folded(a_y, phi)
    sign = np.sign(a_y)
    cuts = np.flatnonzero(np.diff(sign) != 0) + 1
    bounds = np.concatenate([[0], cuts, [a_y.size]])
    best = None
    for s0, s1 in zip(bounds[:-1], bounds[1:]):
        seg_a, seg_p = a_abs[s0:s1], phi_f[s0:s1]
        if seg_a.size < 5 or seg_a.max() < min_peak:
            continue
        k = int(np.argmax(seg_a))
        up_a, up_p = seg_a[: k + 1], seg_p[: k + 1]
        dn_a, dn_p = seg_a[k:][::-1], seg_p[k:][::-1]
        peak = seg_a[k]
        levels = np.linspace(0.2 * peak, 0.95 * peak, 40)
        if up_a.size < 2 or dn_a.size < 2:
            continue
        up = np.interp(levels, np.maximum.accumulate(up_a), up_p)
        dn = np.interp(levels, np.maximum.accumulate(dn_a), dn_p)
        w = float(np.max(np.abs(up - dn)))
        best = w if best is None else max(best, w)
    return best


def _num(x, digits: int = 6):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return None
    return float(f"{x:.{digits}g}")


def model_data(run: DriveRun) -> dict:
    """The model values of a run the paper does not give, with where each comes from: the roll
    inertia (about the sprung mass's centre of gravity, and the one the roll plane uses), the
    feed-forward gain, the tyres' roll stiffness (SI)."""
    from asc_sizing.drive.control import feedforward_gain
    from asc_sizing.drive.vehicle import ROLL_GYRATION_PER_TRACK, roll_inertia_cg

    cfg, drive, body = run.cfg, run.drive, run.body
    I_cg, assumed = roll_inertia_cg(cfg, drive)
    k_ff, k_src = feedforward_gain(cfg, drive)
    at = run.inputs.lateral_acceleration_at
    return {
        "roll_inertia_cg": _num(I_cg),
        "roll_inertia_cg_source": (
            f"ASSUMED: W_s*({ROLL_GYRATION_PER_TRACK:g}*mean track)^2" if assumed else "spec drive.roll_inertia_cg"
        ),
        "roll_inertia": _num(body.I_x),
        "roll_inertia_axis": "centre of gravity" if at == "centre_of_gravity" else "roll axis",
        "feedforward_gain": _num(k_ff),
        "feedforward_gain_source": k_src if k_src != "spec" else "spec drive.feedforward_gain",
        "tyre_roll_stiffness": None if body.K_t is None else [_num(k) if k is not None else None for k in body.K_t],
    }


def summarize(run: DriveRun) -> dict:
    """The JSON summary of a run (SI unless a name says otherwise)."""
    cfg, drive, inp = run.cfg, run.drive, run.inputs
    idx = np.arange(0, inp.n_steps, run.rec_every)
    a_y = inp.a_y[idx]
    phi = run.channel(kernel.REC_PHI)
    a_abs, phi_f = folded(a_y, phi)
    duration = inp.n_steps * inp.dt
    target_a = cfg.targets.roll_angle_at
    r_t = roll_at(a_abs, phi_f, target_a)
    grad = roll_gradient(a_abs, phi_f, cfg.targets.blend_start)
    hyst = hysteresis_width(a_y, phi)
    acc = run.acc
    total_e = float(acc[:, :, kernel.ACC_E].sum())
    distance = inp.distance
    axles = {}
    for a, axle in enumerate(AXLES):
        t_tot = float(acc[:, a, kernel.ACC_TIME].sum())
        axles[axle] = {
            "mean_power": _num(float(acc[:, a, kernel.ACC_E].sum()) / duration),
            "energy": _num(float(acc[:, a, kernel.ACC_E].sum())),
            "regenerated_energy": _num(float(acc[:, a, kernel.ACC_REGEN].sum())),
            "peak_current": _num(float(acc[:, a, kernel.ACC_IPEAK].max())),
            "rms_current": _num(math.sqrt(float(acc[:, a, kernel.ACC_I2].sum()) / t_tot)),
            "holding_share": _num(float(acc[:, a, kernel.ACC_HELD].sum()) / t_tot),
            "peak_torque": _num(float(acc[:, a, kernel.ACC_TPEAK].max())),
        }
    out = {
        "manoeuvre": inp.name,
        "mode": _mode(run),
        "duration": _num(duration),
        "control_dt": _num(inp.dt),
        "target_roll_deg": _num(cfg.targets.roll_angle * DEG_PER_RAD),
        "target_lateral_acceleration": _num(target_a),
        "roll_at_target_deg": _num(r_t * DEG_PER_RAD) if r_t is not None else None,
        "roll_gradient_deg_per_mps2": _num(grad * DEG_PER_RAD) if grad is not None else None,
        "hysteresis_width_deg": _num(hyst * DEG_PER_RAD) if hyst is not None else None,
        "peak_lateral_acceleration": _num(float(np.max(np.abs(inp.a_y)))),
        "peak_roll_deg": _num(float(np.max(np.abs(phi))) * DEG_PER_RAD),
        "mean_power": _num(total_e / duration),
        "energy": _num(total_e),
        "regenerated_energy": _num(float(acc[:, :, kernel.ACC_REGEN].sum())),
        "peak_current": _num(float(acc[:, :, kernel.ACC_IPEAK].max())),
        "rms_current": _num(math.sqrt(float(acc[:, :, kernel.ACC_I2].sum()) / float(acc[:, :, kernel.ACC_TIME].sum()))),
        "holding_share": _num(float(acc[:, :, kernel.ACC_HELD].sum()) / float(acc[:, :, kernel.ACC_TIME].sum())),
        "distance": _num(distance) if distance is not None else None,
        "energy_per_distance": _num(total_e / 3600.0 / (distance / 1000.0)) if distance else None,
        "hydraulic_baseline_power": _num(drive.hydraulic_baseline_power),
        "hydraulic_baseline_source": drive.hydraulic_baseline_source,
        "hydraulic_ratio": _num(drive.hydraulic_baseline_power / (total_e / duration)) if total_e > 0 else None,
        "model": model_data(run),
        "axles": axles,
    }
    if len(inp.segments) > 1 or inp.name == "roads":
        roads = []
        for j, name in enumerate(inp.segments):
            t_j = float(acc[j, 0, kernel.ACC_TIME])
            sel = inp.segment == j
            dist = float(np.sum(inp.speed[sel]) * inp.dt) if inp.speed is not None else None
            e_j = float(acc[j, :, kernel.ACC_E].sum())
            roads.append(
                {
                    "name": name,
                    "distance": _num(dist) if dist is not None else None,
                    "duration": _num(t_j),
                    "mean_power": _num(e_j / t_j) if t_j > 0 else None,
                    "energy": _num(e_j),
                    "peak_lateral_acceleration": _num(float(np.max(np.abs(inp.a_y[sel])))) if sel.any() else None,
                }
            )
        out["roads"] = roads
    out["units"] = {
        "mean_power": "W",
        "energy": "J",
        "current": "A",
        "distance": "m",
        "duration": "s",
        "energy_per_distance": "Wh/km",
        "lateral_acceleration": "m/s^2",
        "torque": "N*m",
        "inertia": "kg*m^2",
        "roll_stiffness": "N*m/rad",
    }
    return out


CSV_COLUMNS = (
    ("time", "s"),
    ("lateral_acceleration", "m/s^2"),
    ("target_roll", "deg"),
    ("roll", "deg"),
    ("front_target_angle", "deg"),
    ("front_angle", "deg"),
    ("front_torque", "N*m"),
    ("front_current", "A"),
    ("front_power", "W"),
    ("rear_target_angle", "deg"),
    ("rear_angle", "deg"),
    ("rear_torque", "N*m"),
    ("rear_current", "A"),
    ("rear_power", "W"),
)


@dataclass(frozen=True)
class AxleSeries:
    """One actuator's recorded series over a drive.

    Attributes
    ----------
    target_angle : numpy.ndarray
        Target output angle [rad]
    angle : numpy.ndarray
        Output angle [rad]
    torque : numpy.ndarray
        Bar torque [N*m]
    current : numpy.ndarray
        Motor current [A]
    power : numpy.ndarray
        Electrical power into the motor [W] (negative: regenerating)
    held : numpy.ndarray
        Whether the hold logic held the current at that sample (bool)
    """

    target_angle: np.ndarray
    angle: np.ndarray
    torque: np.ndarray
    current: np.ndarray
    power: np.ndarray
    held: np.ndarray


@dataclass(frozen=True)
class DriveSeries:
    """The recorded series of a run at its record rate (what Figs. 22 and 23 and ``-o run.csv``
    show).

    Attributes
    ----------
    name : str
        Manoeuvre or log name
    mode : str
        ``active``, ``passive`` or ``active, no reduction``
    t : numpy.ndarray
        Time [s]
    lateral_acceleration : numpy.ndarray
        [m/s^2]
    target_roll, roll : numpy.ndarray
        Target and actual roll angle [rad]
    axles : dict
        ``{"front": AxleSeries, "rear": AxleSeries}``
    """

    name: str
    mode: str
    t: np.ndarray
    lateral_acceleration: np.ndarray
    target_roll: np.ndarray
    roll: np.ndarray
    axles: dict


def _mode(run: DriveRun) -> str:
    return "passive" if run.passive else ("active" if run.reduction else "active, no reduction")


def series(run: DriveRun) -> DriveSeries:
    """The recorded series of ``run`` (actuator angles are output angles)."""
    inp = run.inputs
    idx = np.arange(0, inp.n_steps, run.rec_every)
    ch = run.channel  # a run that kept every record channel
    axles = {}
    for a, axle in enumerate(AXLES):
        axles[axle] = AxleSeries(
            target_angle=run.theta_ref[idx, a] / run.acts[a].n,
            angle=ch(kernel.REC_TH0 + a),
            torque=ch(kernel.REC_T0 + a),
            current=ch(kernel.REC_I0 + a),
            power=ch(kernel.REC_P0 + a),
            held=ch(kernel.REC_H0 + a) > 0.5,
        )
    return DriveSeries(inp.name, _mode(run), idx * inp.dt, inp.a_y[idx], run.phi_target[idx], ch(kernel.REC_PHI), axles)


@dataclass(frozen=True)
class DriveResult:
    """A finished drive as the figures and the report take it.

    Attributes
    ----------
    series : DriveSeries
        The recorded series.
    summary : dict
        :func:`summarize` of the run.
    """

    series: DriveSeries
    summary: dict

    @classmethod
    def of(cls, run: DriveRun) -> DriveResult:
        """The series and the summary of ``run``."""
        return cls(series(run), summarize(run))


def series_csv(run: DriveRun) -> str:
    """The recorded series as CSV (actuator angles are output angles)."""
    s = series(run)
    cols = [s.t, s.lateral_acceleration, s.target_roll * DEG_PER_RAD, s.roll * DEG_PER_RAD]
    for axle in AXLES:
        x = s.axles[axle]
        cols += [x.target_angle * DEG_PER_RAD, x.angle * DEG_PER_RAD, x.torque, x.current, x.power]
    data = np.column_stack(cols)
    lines = [",".join(f"{name} [{unit}]" for name, unit in CSV_COLUMNS)]
    lines += [",".join(f"{v:.7g}" for v in row) for row in data]
    return "\n".join(lines) + "\n"
