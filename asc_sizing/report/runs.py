"""The model runs behind a spec's Figs. 15, 16 and 21: voltage steps, a sine sweep and the hold
scenario of one actuator with the spec's simulation settings."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

STEP_VOLTAGE_FRACTIONS = (0.6, 0.7, 0.8, 0.9, 1.0)  # Fig. 15 steps, as fractions of the supply voltage


@dataclass(frozen=True)
class ModelRuns:
    """The model runs behind Figs. 15, 16 and 21 for one actuator."""

    axle: str
    step: object  # StepResult
    sweep: object  # SweepResult
    hold: object  # HoldResult
    target_angle: float  # [rad]
    dead_band: float  # [rad]


def step_voltages(params) -> np.ndarray:
    """Fig. 15's step voltages: fractions of the supply voltage and the test voltage [V]."""
    V = [float(params.V) * f for f in STEP_VOLTAGE_FRACTIONS] + [float(params.V_test)]
    return np.array(sorted(set(round(v, 6) for v in V)))


def model_runs(cfg, axle: str) -> ModelRuns:
    """Voltage steps, a sine sweep and the hold scenario of one actuator with the spec's settings."""
    from asc_sizing.model.params import ActuatorParams
    from asc_sizing.model.scenarios import simulate_hold, simulate_step, sine_sweep

    p = ActuatorParams.from_config(cfg, axle)
    s = cfg.simulation
    step = simulate_step(p, step_voltages(p), settings=s)
    sweep = sine_sweep(p, settings=s)
    hold = simulate_hold(p, settings=s)
    return ModelRuns(axle, step, sweep, hold, float(hold.torque) / float(p.k_out), s.hold_dead_band)


@dataclass(frozen=True)
class DriveRuns:
    """The vehicle-in-the-loop runs behind Figs. 22, 23 and 24 (:class:`~asc_sizing.drive.summary.
    DriveResult` each).

    Attributes
    ----------
    lane_change : tuple
        ISO 3888-1 double lane change at the spec's speed (Fig. 22: 60 km/h), active then passive.
    step_steer : tuple
        ISO 7401 step steer with and without the holding-current reduction (Fig. 23).
    road_mix : DriveResult
        The spec's road mix (Fig. 24).
    """

    lane_change: tuple
    step_steer: tuple
    road_mix: object


def drive_runs(cfg) -> DriveRuns:
    """The drives of Figs. 22-24 with the spec's vehicle, actuators and ``drive`` section (its
    defaults when the spec has none). The spec must have both actuators."""
    from asc_sizing.drive import manoeuvres, roads, simulate
    from asc_sizing.drive.summary import DriveResult

    spec = simulate.drive_spec(cfg)
    lane = manoeuvres.iso3888(cfg, spec, None)
    prepared = simulate.prepare(cfg, lane)
    lane_change = tuple(
        DriveResult.of(simulate.run_drive(cfg, lane, passive=p, prepared=prepared)) for p in (False, True)
    )
    step = manoeuvres.iso7401(cfg, spec)
    prepared = simulate.prepare(cfg, step)
    step_steer = tuple(
        DriveResult.of(simulate.run_drive(cfg, step, reduction=red, prepared=prepared)) for red in (True, False)
    )
    mix = roads.road_mix(cfg, spec)
    road_mix = DriveResult.of(simulate.run_drive(cfg, mix, rec_every=simulate.record_step(mix)))
    return DriveRuns(lane_change, step_steer, road_mix)
