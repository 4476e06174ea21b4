"""The spec schema: what a config YAML may say, in which units, with which defaults.

All values are held in SI after validation (kg, m, s, A, V, ohm, H, rad, N*m, N*m/rad). Field
descriptions name the paper's symbol; README's config reference is generated from the same text.
"""

# No ``from __future__ import annotations``: pydantic would evaluate every field annotation from
# its text again (a few ms of start-up for the Q(...) fields).
from typing import Annotated, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, PrivateAttr, field_validator, model_validator

from asc_sizing.constants import G0
from asc_sizing.schema.bench_profile import BenchProfileSpec
from asc_sizing.schema.drive import DriveSpec
from asc_sizing.schema.motor_design import MotorDesignSpec
from asc_sizing.schema.paths import field_ref
from asc_sizing.schema.quantity import Q
from asc_sizing.schema.simulation import SimulationSpec


class AbsentActuatorError(ValueError):
    """The spec has no actuator on the named axle (a single-axle system)."""

    def __init__(self, axle: str):
        super().__init__(f"the spec has no {axle} actuator (actuators.{axle} is not given)")
        self.axle = axle


def _axle_name(name: str) -> str:
    if name not in ("front", "rear"):
        raise ValueError(f"unknown axle {name!r}; expected front or rear")
    return name


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


def _empty_list() -> list:
    """Default factory of list fields. (With ``list`` itself pydantic reads the signature of a
    builtin, which compiles the tokenizer's regular expressions: about 3 ms of start-up.)"""
    return []


# ---------------------------------------------------------------- vehicle (Table 1)
class AxleSpec(_Model):
    """One axle's geometry, roll stiffness and actuator lever (Table 1, suffix f or r)."""

    track: Q("m", "d_f / d_r: track (tread) width", gt=0)
    roll_centre_height: Q("m", "h_f / h_r: roll-centre height above ground", ge=0)
    roll_stiffness: Q("N*m/rad", "K_phi_f / K_phi_r: axle roll stiffness", gt=0)
    coil_roll_rate: Q("N*m/rad", "k_c_phi: single-wheel coil-spring roll rate (Eq. 2)", ge=0)
    torsion_roll_rate: Q("N*m/rad", "k_t_phi: single-wheel actuator torsion-spring roll rate (Eq. 2)", gt=0)
    transmission_ratio: float = Field(
        gt=0, description="gamma_f / gamma_r: roll moment to actuator torque ratio (Eqs. 12-15) [-]"
    )
    tyre_vertical_stiffness: (
        Q(
            "N/m",
            "k_z: vertical stiffness of ONE tyre of this axle, in series with the suspension (extension beyond "
            "the paper: Eqs. 1'-15', docs/paper-reproduction.md); absent: rigid tyres, the paper's Eqs. 1-15",
            gt=0,
        )
        | None
    ) = None


class VehicleSpec(_Model):
    """Vehicle data of Table 1."""

    sprung_mass: Q("kg", "W_s: sprung mass", gt=0)
    roll_arm: Q("m", "h_s: distance from roll axis to centre of gravity", gt=0)
    wheelbase: Q("m", "l: wheelbase", gt=0)
    l_f: Q("m", "l_f: centre of gravity to front axle", gt=0)
    l_r: Q("m", "l_r: centre of gravity to rear axle", gt=0)
    front: AxleSpec
    rear: AxleSpec
    roll_stiffness_ratio: float | None = Field(
        default=None,
        gt=0,
        lt=1,
        description="alpha: front share of the active roll moment (Eq. 3) [-]; default K_phi_f / (K_phi_f + K_phi_r)",
    )

    @model_validator(mode="after")
    def _geometry(self) -> "VehicleSpec":
        if abs(self.l_f + self.l_r - self.wheelbase) > 1e-3 * self.wheelbase:
            raise ValueError(
                f"l_f + l_r = {self.l_f + self.l_r:.4g} m must equal the wheelbase "
                f"{self.wheelbase:.4g} m (within 0.1 %)"
            )
        total = self.front.roll_stiffness + self.rear.roll_stiffness
        overturn = self.sprung_mass * G0 * self.roll_arm
        if total <= overturn:
            raise ValueError(
                f"total roll stiffness K_phi_f + K_phi_r = {total:.6g} N*m/rad must exceed "
                f"W_s*g0*h_s = {overturn:.6g} N*m/rad, otherwise the body has no stable roll angle"
            )
        return self

    @property
    def alpha(self) -> float:
        """Roll-stiffness ratio alpha [-], given or derived from the axle roll stiffnesses."""
        if self.roll_stiffness_ratio is not None:
            return self.roll_stiffness_ratio
        return self.front.roll_stiffness / (self.front.roll_stiffness + self.rear.roll_stiffness)

    def axle(self, name: str) -> AxleSpec:
        """The ``"front"`` or ``"rear"`` axle; any other name is a ``ValueError`` (a bug)."""
        return getattr(self, _axle_name(name))


# ---------------------------------------------------------------- targets (Sec. 2.1.2, 2.1.4)
class JerkRelation(_Model):
    """Fig. 10: lateral jerk observed at a steering rate (a line through the origin)."""

    steering_rate: Q("rad/s", "steering angular velocity of the reference point", gt=0)
    jerk: Q("m/s^3", "lateral jerk at that steering rate (write g0/s for g per second)", gt=0)


class TargetSpec(_Model):
    """Target roll curve, control range and the conditions the requirements are taken at."""

    roll_angle: Q(
        "rad",
        "phi_t: target roll angle of the body against the road at the target lateral acceleration (Fig. 4); "
        "with compliant tyres the axles' roll on their tyres is part of it",
        gt=0,
    )
    roll_angle_at: Q("m/s^2", "lateral acceleration of the target roll angle (Fig. 4)", gt=0)
    blend_start: Q("m/s^2", "lateral acceleration where the linear target roll curve ends (Sec. 2.1.2 b)", gt=0)
    control_range_end: Q("m/s^2", "end of the control range (Sec. 2.1.2 b)", gt=0)
    blend: Literal["hold", "smooth"] = Field(
        default="hold",
        description="shape of the target roll curve between blend_start and control_range_end: "
        "'hold' keeps the active roll moment at its blend-start value (the paper's torque peak at "
        "5 m/s^2); 'smooth' turns the roll gradient smoothly into the passive one (C2 roll curve, "
        "torque peaks at the control-range end)",
    )
    limit_lateral_acceleration: Q("m/s^2", "vehicle limit lateral acceleration for the holding check (Eq. 19)", gt=0)
    beta_range: tuple[float, float] = Field(
        description="beta: range of the front share of the load transfer (Eqs. 8-9) [-]"
    )
    beta_table: list[float] = Field(
        default_factory=_empty_list,
        min_length=1,
        description="beta values to tabulate torque against lateral acceleration (Fig. 8) [-]",
    )
    normal_use_lateral_acceleration: Q(
        "m/s^2", "lateral acceleration of normal use for the torque-rate requirement (Sec. 2.1.4 b)", gt=0
    )
    design_steering_rate: Q("rad/s", "design steering angular velocity (Fig. 9)", gt=0)
    jerk_relation: JerkRelation

    @field_validator("beta_range")
    @classmethod
    def _beta_range(cls, v: tuple[float, float]) -> tuple[float, float]:
        lo, hi = v
        if not (0 < lo <= hi < 1):
            raise ValueError(f"beta_range must satisfy 0 < min <= max < 1, got [{lo}, {hi}]")
        return v

    @field_validator("beta_table")
    @classmethod
    def _beta_table(cls, v: list[float]) -> list[float]:
        for b in v:
            if not 0 < b < 1:
                raise ValueError(f"every beta must lie in (0, 1), got {b}")
        return v

    @model_validator(mode="after")
    def _order(self) -> "TargetSpec":
        if not self.blend_start <= self.control_range_end <= self.limit_lateral_acceleration:
            raise ValueError(
                "need blend_start <= control_range_end <= limit_lateral_acceleration, got "
                f"{self.blend_start:.4g}, {self.control_range_end:.4g}, {self.limit_lateral_acceleration:.4g} m/s^2"
            )
        if self.roll_angle_at > self.blend_start:
            raise ValueError("roll_angle_at must not lie beyond blend_start (the target point is on the linear part)")
        return self


# ---------------------------------------------------------------- actuator (Tables 2, 3, 5)
class GearSpec(_Model):
    """Strain-wave gear (Sec. 2.1.3, Table 5)."""

    ratio: float = Field(gt=1, description="n: reduction ratio, motor turns per output turn [-]")
    eta_p: float = Field(gt=0, le=1, description="eta_p: forward (standard) efficiency [-]")
    eta_n: float = Field(gt=0, le=1, description="eta_n: reverse efficiency [-]")
    loss_constant: Q("N*m", "tau_b: constant torque loss at the wave generator (Table 5)", ge=0) = 0.0
    eta_p_cold: float | None = Field(
        default=None,
        gt=0,
        le=1,
        description="eta_p at the minimum operating temperature [-]; required when operating_temperature starts "
        "below temperature.reference (no default is conservative: docs/design-space.md)",
    )
    eta_n_cold: float | None = Field(
        default=None,
        gt=0,
        le=1,
        description="eta_n at the minimum operating temperature [-]; required when operating_temperature starts "
        "below temperature.reference",
    )


class MotorSpec(_Model):
    """Brushless DC motor (Table 3)."""

    resistance: Q("ohm", "R: phase-to-phase winding resistance", gt=0)
    inertia: Q("kg*m^2", "J: rotor moment of inertia", gt=0)
    torque_constant: Q("N*m/A", "K_t: torque constant", gt=0)
    emf_constant: Q("V*s/rad", "K_e: back-EMF constant; default K_t (equal in SI)", gt=0) | None = None
    pole_pairs: int = Field(gt=0, le=100, description="p: number of pole pairs, at most 100 [-]")
    cogging_torque: Q("N*m", "peak cogging torque", ge=0) = 0.0
    inductance: Q("H", "L: winding self-inductance; not given by the paper, the default is an assumed value", gt=0) = (
        1.0e-4
    )
    viscous_damping: Q("N*m*s/rad", "D: viscous friction coefficient on the rotor (Eq. 26)", ge=0) = 0.0

    @property
    def K_e(self) -> float:
        """Back-EMF constant [V*s/rad]."""
        return self.emf_constant if self.emf_constant is not None else self.torque_constant


class CircuitSpec(_Model):
    """Drive circuit (Table 3) and the test conditions of Table 2."""

    external_resistance: Q("ohm", "harness and driver resistance outside the motor", ge=0) = 0.0
    supply_voltage: Q("V", "power supply voltage", gt=0)
    current_limit: Q("A", "motor current limit; the torque requirement applies at it", gt=0)
    test_voltage: Q("V", "supply voltage at which the torque-rate requirement applies", gt=0)


class PackagingSpec(_Model):
    """Size limits of the main body (Table 2)."""

    max_diameter: Q("m", "maximum outer diameter", gt=0)
    max_length: Q("m", "maximum length of the main body", gt=0)


class StiffnessSpec(_Model):
    """Total torsional stiffness seen at the actuator with both bar ends fixed (Table 2)."""

    total: Q("N*m/rad", "specified total stiffness", gt=0)
    tolerance: Q(
        "N*m/rad", "allowed deviation either side of the total; a percentage ('10 %') is a share of the total", ge=0
    )

    @field_validator("tolerance", mode="before")
    @classmethod
    def _percent_tolerance(cls, value, info):
        """``tolerance: 10 %`` is 10 % of ``total`` (validated first, so already in SI)."""
        if not (isinstance(value, str) and value.strip().endswith("%")):
            return value
        from asc_sizing.units import UnitError, to_si

        try:
            share = to_si(value, "%")
        except UnitError as exc:
            raise ValueError(str(exc)) from None
        if "total" not in info.data:
            raise ValueError("a percentage tolerance needs a valid total")
        return share * info.data["total"]


class _Override(_Model):
    reason: str = Field(min_length=1, description="why the computed value is overridden (required)")

    @field_validator("reason")
    @classmethod
    def _reason(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("an override needs a non-empty reason")
        return v.strip()


class TorqueOverride(_Override):
    """The torque requirement set by the spec instead of the computed one, with the reason."""

    value: Q("N*m", "required torque at the current limit", gt=0)


class TorqueRateOverride(_Override):
    """The torque-rate requirement set by the spec instead of the computed one, with the reason."""

    value: Q("N*m/s", "required torque rate at the test voltage", gt=0)


class OverrideSpec(_Model):
    """Overrides of computed requirements; each needs a reason."""

    torque: TorqueOverride | None = None
    torque_rate: TorqueRateOverride | None = None


class ActuatorSpec(_Model):
    """One axle's actuator: gear, motor, drive circuit, packaging and stiffness."""

    gear: GearSpec
    motor: MotorSpec
    circuit: CircuitSpec
    packaging: PackagingSpec
    stiffness: StiffnessSpec
    overrides: OverrideSpec = OverrideSpec()
    motor_design: MotorDesignSpec = MotorDesignSpec()


_ACTUATOR_SECTION = (
    "the actuator of this axle; at least one of front and rear is required, a front-only or rear-only "
    "system omits the other (its axle keeps its passive stabilizer in the vehicle section)"
)


class ActuatorsSpec(_Model):
    """The active stabilizer actuators: front, rear or both (a single-axle system omits the other)."""

    # An omitted section is None (the default is not validated); a written one must be an
    # ActuatorSpec. No ``| None`` in the type: a union would report every error inside a written
    # section twice (once per branch), and the exported schema asks for the section or nothing.
    front: ActuatorSpec = Field(default=None, description=_ACTUATOR_SECTION)
    rear: ActuatorSpec = Field(default=None, description=_ACTUATOR_SECTION)

    @model_validator(mode="after")
    def _one_axle(self) -> "ActuatorsSpec":
        if self.front is None and self.rear is None:
            raise ValueError("give at least one actuator: front, rear or both")
        return self


class TemperatureSpec(_Model):
    """How the motor data change with temperature (used with ``operating_temperature``)."""

    reference: float = Field(
        default=20.0, ge=-273.15, description="temperature at which the spec's R, K_t, K_e and eta hold [degC]"
    )
    resistance_coefficient: float = Field(
        default=0.00393, ge=0, description="relative change of the winding resistance per kelvin (copper) [1/K]"
    )
    torque_constant_coefficient: float = Field(
        default=-0.001,
        le=0,
        description="relative change of K_t and K_e per kelvin (NdFeB remanence, about -0.1 %/K) [1/K]",
    )


class ToleranceSpec(_Model):
    """The spread of one spec value in production (``asc tolerance``)."""

    distribution: Literal["normal", "uniform", "triangular"] = Field(
        description="normal (give sd), uniform or symmetric triangular (give plus_minus) around the spec value"
    )
    sd: float | str | None = Field(
        default=None, description="standard deviation of a normal tolerance: a quantity in the field's unit or '2 %'"
    )
    plus_minus: float | str | None = Field(
        default=None, description="half-width of a uniform or triangular tolerance: a quantity or '2 %'"
    )

    @model_validator(mode="after")
    def _spread(self) -> "ToleranceSpec":
        want = "sd" if self.distribution == "normal" else "plus_minus"
        other = "plus_minus" if want == "sd" else "sd"
        if getattr(self, want) is None:
            raise ValueError(f"a {self.distribution} tolerance needs {want}")
        if getattr(self, other) is not None:
            raise ValueError(f"a {self.distribution} tolerance takes {want}, not {other}")
        return self


def _tolerance_path(path: str) -> str:
    """A ``tolerances`` key must name a numeric, non-integer spec field outside ``simulation``."""
    if path.startswith("simulation."):
        raise ValueError("simulation settings are not design parameters")
    if field_ref(Config, path).integer:  # raises PathError (a ValueError) for a bad path
        raise ValueError(f"{path}: an integer field cannot carry a tolerance")
    return path


class Config(_Model):
    """A complete spec: vehicle, targets and the actuators (front, rear or both)."""

    vehicle: VehicleSpec
    targets: TargetSpec
    actuators: ActuatorsSpec
    simulation: SimulationSpec = SimulationSpec()
    operating_temperature: tuple[float, float] | None = Field(
        default=None,
        description="[min, max] operating temperature of the actuator [degC]; every required check is "
        "also judged at both ends (default: the reference temperature only)",
    )
    temperature: TemperatureSpec = TemperatureSpec()
    tolerances: dict[Annotated[str, AfterValidator(_tolerance_path)], ToleranceSpec] = Field(
        default_factory=dict,
        description="production spread of spec values, keyed by dotted path (e.g. actuators.front.gear.eta_p)",
    )

    @field_validator("tolerances")
    @classmethod
    def _tolerance_axles(cls, tolerances, info):
        acts = info.data.get("actuators")  # absent when the actuators section itself is invalid
        for path in tolerances if acts is not None else ():
            parts = path.split(".")
            if parts[0] == "actuators" and len(parts) > 1 and getattr(acts, parts[1], None) is None:
                raise ValueError(f"{path}: actuators.{parts[1]} is not set in the spec")
        return tolerances

    @model_validator(mode="after")
    def _temperature(self) -> "Config":
        if self.operating_temperature is None:
            return self
        lo, hi = self.operating_temperature
        if not -273.15 <= lo <= hi:
            raise ValueError(f"operating_temperature must satisfy -273.15 <= min <= max degC, got [{lo:g}, {hi:g}]")
        t = self.temperature
        for name, coef in (
            ("resistance", t.resistance_coefficient),
            ("torque constant", t.torque_constant_coefficient),
        ):
            for T in (lo, hi):
                if 1.0 + coef * (T - t.reference) <= 0:
                    raise ValueError(f"the {name} would not stay positive at {T:g} degC with {coef:g} /K")
        return self

    drive: DriveSpec | None = None

    @field_validator("drive")
    @classmethod
    def _drive_axles(cls, drive, info):
        acts = info.data.get("actuators")  # absent when the actuators section itself is invalid
        if drive is not None and acts is not None and (acts.front is None or acts.rear is None):
            raise ValueError(
                "the vehicle-in-the-loop model drives a front and a rear actuator: a single-axle system "
                "takes no drive section"
            )
        return drive

    bench_profile: BenchProfileSpec | None = Field(
        None, description="channel map of the rig's bench exports (docs/bench-data.md); --profile overrides it"
    )

    # inputs laid over the spec after loading (``--targets`` fragments, :mod:`asc_sizing.schema.overlay`):
    # not spec fields; the sheet judges what they change against the spec alone
    _overlays: tuple = PrivateAttr(default=())

    @property
    def overlays(self) -> tuple:
        """The :class:`~asc_sizing.schema.overlay.TargetsOverlay` laid over this spec, in order."""
        return self._overlays

    @property
    def axles(self) -> tuple[str, ...]:
        """The axles that carry an active stabilizer, front before rear."""
        return tuple(a for a in AXLES if getattr(self.actuators, a) is not None)

    def actuator(self, axle: str) -> ActuatorSpec:
        act = getattr(self.actuators, _axle_name(axle))
        if act is None:
            raise AbsentActuatorError(axle)
        return act


AXLES = ("front", "rear")
