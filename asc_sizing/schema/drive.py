"""The ``drive`` section of a spec: the vehicle around the actuators, manoeuvres, road mix, checks.

The paper gives the vehicle's roll data (Table 1) but none of what the roll and lateral dynamics
need besides: roll inertia, roll damping, the vehicle's mass and yaw inertia, cornering
stiffnesses, steering ratio. Every such default below is an ASSUMED value for a mid-size saloon
of the paper's sprung mass, marked so in its description; a spec states its own values.
"""

# No ``from __future__ import annotations``: pydantic would evaluate every field annotation from
# its text again.
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from asc_sizing.schema.quantity import Q


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class RoadClass(_Model):
    """One road class of the road mix: a seeded stochastic generator of speed and curvature.

    Curvature and wished speed are first-order (Ornstein-Uhlenbeck) processes over distance; the
    speed is then limited by the curvature (``v**2*|kappa| <= max_lateral_acceleration``) and by
    the longitudinal acceleration and braking limits.
    """

    name: str = Field(min_length=1, description="road class name (urban, rural, ...)")
    share: float = Field(gt=0, le=1, description="share of the total distance driven on this class [-]")
    speed_mean: Q("m/s", "mean wished speed", gt=0)
    speed_sd: Q("m/s", "standard deviation of the wished speed", ge=0)
    speed_correlation_length: Q("m", "correlation length of the wished speed", gt=0) = 500.0
    curvature_sd: Q("1/m", "standard deviation of the path curvature", ge=0)
    curvature_correlation_length: Q("m", "correlation length of the path curvature", gt=0)
    max_lateral_acceleration: Q("m/s^2", "lateral acceleration the driver does not exceed on this class", gt=0)


RETIRED_FIELDS = {
    ("drive", "roll_inertia"): "drive.roll_inertia had no stated axis; give drive.roll_inertia_cg, the roll inertia "
    "of the sprung mass about its own centre of gravity (the model adds W_s*h_s^2 for the roll axis; from an inertia "
    "about the roll axis subtract W_s*h_s^2), or leave it out for the documented default",
}
"""Fields of earlier versions, by location in the spec: the loader explains what replaced them."""


def _kmh(v: float) -> float:
    return v / 3.6


DEFAULT_ROADS = (
    # ASSUMED: no statistics of the paper's 167 km course are published; these classes give a
    # plausible mix of the road types Fig. 24 names (urban, ordinary roads, mountain, highway).
    RoadClass(
        name="urban",
        share=0.25,
        speed_mean=_kmh(40),
        speed_sd=_kmh(8),
        speed_correlation_length=200.0,
        curvature_sd=0.008,
        curvature_correlation_length=40.0,
        max_lateral_acceleration=2.5,
    ),
    RoadClass(
        name="suburban",
        share=0.2,
        speed_mean=_kmh(60),
        speed_sd=_kmh(8),
        speed_correlation_length=300.0,
        curvature_sd=0.004,
        curvature_correlation_length=80.0,
        max_lateral_acceleration=3.0,
    ),
    RoadClass(
        name="rural",
        share=0.2,
        speed_mean=_kmh(80),
        speed_sd=_kmh(10),
        speed_correlation_length=500.0,
        curvature_sd=0.0025,
        curvature_correlation_length=150.0,
        max_lateral_acceleration=3.5,
    ),
    RoadClass(
        name="mountain",
        share=0.1,
        speed_mean=_kmh(50),
        speed_sd=_kmh(10),
        speed_correlation_length=300.0,
        curvature_sd=0.015,
        curvature_correlation_length=50.0,
        max_lateral_acceleration=5.0,
    ),
    RoadClass(
        name="motorway",
        share=0.25,
        speed_mean=_kmh(110),
        speed_sd=_kmh(10),
        speed_correlation_length=1500.0,
        curvature_sd=0.0007,
        curvature_correlation_length=600.0,
        max_lateral_acceleration=2.0,
    ),
)


class RoadMixSpec(_Model):
    """The road mix of Fig. 24: classes, total distance, seed."""

    distance: Q("m", "total distance of the road mix", gt=0) = 20_000.0
    seed: int = Field(default=1, ge=0, description="seed of the road generators [-]")
    longitudinal_acceleration: Q("m/s^2", "largest acceleration of the driver (speed profile)", gt=0) = 1.5
    braking: Q("m/s^2", "largest deceleration of the driver (speed profile)", gt=0) = 2.5
    classes: tuple[RoadClass, ...] = Field(default=DEFAULT_ROADS, min_length=1, description="road classes")

    @field_validator("classes")
    @classmethod
    def _shares(cls, v):
        total = sum(c.share for c in v)
        if abs(total - 1.0) > 1e-6:
            raise ValueError(f"the road-class shares must add up to 1, got {total:.6g}")
        names = [c.name for c in v]
        if len(set(names)) != len(names):
            raise ValueError(f"road-class names must be unique, got {names}")
        return v


class ManoeuvreSpec(_Model):
    """Settings of the built-in manoeuvres (ISO 3888-1, ISO 4138, ISO 7401)."""

    lane_change_speed: Q("m/s", "ISO 3888-1 double lane change: speed (Fig. 22: 60 km/h)", gt=0) = 60 / 3.6
    lane_offset: Q("m", "ISO 3888-1: lateral offset between the entry and the side lane (assumed course)", gt=0) = 3.5
    lane_change_preview: Q("s", "path-following driver: preview time (ASSUMED)", gt=0) = 0.5
    circle_radius: Q("m", "ISO 4138 constant-radius method: circle radius", gt=0) = 100.0
    ramp_rate: Q("m/s^3", "ISO 4138: rate of the quasi-static lateral-acceleration ramp", gt=0) = 0.1
    ramp_end: Q("m/s^2", "ISO 4138: lateral acceleration at the end of the ramp", gt=0) = 6.0
    step_speed: Q("m/s", "ISO 7401 step steer: speed", gt=0) = 80 / 3.6
    step_lateral_acceleration: Q("m/s^2", "ISO 7401: steady-state lateral acceleration", gt=0) = 4.0
    step_rise_time: Q("s", "ISO 7401: time of the steering-wheel ramp", gt=0) = 0.15
    step_duration: Q("s", "ISO 7401: simulated time", gt=0) = 4.0


class DriveChecksSpec(_Model):
    """Sheet checks of the vehicle in the loop."""

    roll_target_tolerance: Q(
        "rad", "allowed roll deviation from the target at the target lateral acceleration", gt=0
    ) = 0.001745329251994330  # 0.1 deg, ASSUMED
    mean_power_limit: Q("W", "largest mean electrical power of both actuators over the road mix (ASSUMED)", gt=0) = 20.0


class DriveSpec(_Model):
    """Vehicle in the loop (Secs. 3.4-4, Figs. 20-24)."""

    roll_inertia_cg: (
        Q(
            "kg*m^2",
            "I_xx,s: roll moment of inertia of the sprung mass about the longitudinal axis through ITS OWN centre of "
            "gravity (as measured or from CAD); the roll plane adds W_s*h_s^2 (parallel axes) for the roll axis. A "
            "data sheet's inertia about the roll axis is converted by subtracting W_s*h_s^2. Default (ASSUMED): "
            "W_s*(0.36*(d_f + d_r)/2)^2, a roll radius of gyration of 0.36 track (docs/drive.md)",
            gt=0,
        )
        | None
    ) = None
    roll_damping: Q("N*m*s/rad", "c_phi: roll damping of the dampers (ASSUMED, about 0.35 of critical)", ge=0) = 5000.0
    roll_damping_front_share: float | None = Field(
        default=None,
        gt=0,
        lt=1,
        description="front axle's share of roll_damping with compliant tyres (each axle's dampers act across "
        "its suspension) [-]; default K_phi_f/(K_phi_f + K_phi_r) (ASSUMED)",
    )
    vehicle_mass: Q("kg", "m: total vehicle mass for the single-track model (ASSUMED: W_s + 200 kg)", gt=0) = 1962.0
    yaw_inertia: Q("kg*m^2", "I_z: yaw inertia for the single-track model (ASSUMED)", gt=0) = 3500.0
    cornering_stiffness_front: Q("N/rad", "C_f: front axle cornering stiffness (ASSUMED)", gt=0) = 120_000.0
    cornering_stiffness_rear: Q("N/rad", "C_r: rear axle cornering stiffness (ASSUMED)", gt=0) = 150_000.0
    steering_ratio: float = Field(
        default=15.0, gt=0, description="steering-wheel angle per road-wheel angle (ASSUMED) [-]"
    )
    control_dt: Q("s", "control and integration step of the drive (1 kHz)", gt=0, le=0.01) = 0.001
    beta: float | None = Field(
        default=None,
        gt=0,
        lt=1,
        description="front share of the load transfer used by the controller (Eqs. 8-9) [-]; default alpha "
        "(the roll-stiffness distribution, Fig. 7)",
    )
    beta_schedule: tuple[tuple[float, float], ...] | None = Field(
        default=None,
        description="beta against |lateral acceleration|: pairs [a_y in m/s^2, beta], linearly interpolated "
        "(overrides beta)",
    )
    feedforward_gain: Annotated[float, Field(ge=0, le=2)] | Literal["auto"] = Field(
        default="auto",
        description="weight of the steering feed-forward: the controller adds this times the part of the "
        "steering-based lateral acceleration that leads the measured one [-]; auto: the low-frequency lag of "
        "the actuators' angle loops over lateral_lag, so that the active moment follows the measured lateral "
        "acceleration without lag (docs/drive.md: the gain against roll and hysteresis)",
    )
    lateral_lag: Q("s", "time constant of the lateral acceleration behind the steering (feed-forward model)", gt=0) = (
        0.12
    )
    setpoint_weight: float = Field(
        default=1.0, ge=0, le=1, description="b: setpoint weight of the angle controller's proportional path [-]"
    )
    hold_target_rate: Q(
        "rad/s", "the target output angle counts as constant (hold allowed) below this rate (ASSUMED)", gt=0
    ) = 0.017453292519943295
    hydraulic_baseline_power: Q(
        "W",
        "power of an equivalent hydraulic system, for comparison (Sec. 4.2: about 190 W oil-circulation loss "
        "driving straight)",
        gt=0,
    ) = 190.0
    hydraulic_baseline_source: str = Field(
        default="paper Sec. 4.2: oil circulation pressure loss of an equivalent hydraulic stabilizer, about 190 W",
        description="where the hydraulic baseline comes from",
    )
    log_lateral_acceleration_at: Literal["roll_axis", "centre_of_gravity"] = Field(
        default="roll_axis",
        description="where a drive log's lateral acceleration was measured: at the roll axis (the path "
        "acceleration, as the built-in manoeuvres' single-track model gives it; the roll plane then uses the "
        "inertia about the roll axis) or at the sprung mass's centre of gravity (it then contains h_s*phi'' and "
        "the roll plane uses roll_inertia_cg alone)",
    )
    manoeuvres: ManoeuvreSpec = ManoeuvreSpec()
    roads: RoadMixSpec = RoadMixSpec()
    checks: DriveChecksSpec = DriveChecksSpec()

    @field_validator("beta_schedule")
    @classmethod
    def _schedule(cls, v):
        if v is None:
            return v
        if len(v) < 1:
            raise ValueError("beta_schedule needs at least one [a_y, beta] pair")
        prev = -1.0
        for a, b in v:
            if not 0 < b < 1:
                raise ValueError(f"every beta must lie in (0, 1), got {b}")
            if a < 0 or a <= prev:
                raise ValueError("beta_schedule lateral accelerations must be >= 0 and increasing")
            prev = a
        return v

    @model_validator(mode="after")
    def _lag(self) -> "DriveSpec":
        if self.lateral_lag < 2 * self.control_dt:
            raise ValueError("lateral_lag must be at least two control steps")
        return self
