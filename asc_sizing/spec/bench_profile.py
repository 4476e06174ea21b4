"""Channel map of a bench export: which recorded channel is ``time``, ``torque``... and in which
unit, for files whose names are not the documented ones (docs/bench-data.md, "Channel maps").

Given as a YAML file (``asc check --profile rig.yaml``) or as the ``bench_profile:`` section of a
spec. Values stay as written (unit text, scale, offset); the bench readers apply them.
"""

import math
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

ChannelName = Literal["time", "voltage", "current", "torque", "angle", "torque_ref", "frequency"]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class ChannelSpec(_Model):
    """One recorded channel: ``value = (recorded * scale + offset)`` in ``unit``."""

    name: str = Field(min_length=1, description="recorded channel or column name (without its [unit])")
    unit: str | None = Field(
        None, description="unit of the recorded values (e.g. Nm, kN*m, deg); default: the header's [unit]"
    )
    scale: float = Field(1.0, description="factor applied to the recorded values before the unit")
    offset: float = Field(0.0, description="added after the scale, in the unit of the channel")
    group: int | None = Field(None, ge=0, description="MDF4 only: data group of the channel where names repeat")
    index: int | None = Field(None, ge=0, description="MDF4 only: channel index within the group")

    @field_validator("scale", "offset")
    @classmethod
    def _finite(cls, v: float) -> float:
        if not math.isfinite(v):
            raise ValueError("must be a finite number")
        return v

    @field_validator("scale")
    @classmethod
    def _nonzero(cls, v: float) -> float:
        if v == 0:
            raise ValueError("a scale of 0 erases the channel; expected a non-zero factor")
        return v


class BenchProfileSpec(_Model):
    """A channel map: recorded names and units mapped to the channels ``asc check`` reads."""

    channels: dict[ChannelName, ChannelSpec] = Field(description="channel -> recorded channel")
    decimal: Literal[".", ","] | None = Field(None, description="decimal mark of CSV numbers; default: detected")
    delimiter: Literal[",", ";", "tab"] | None = Field(None, description="CSV field separator; default: detected")
    sample_rate: str | None = Field(None, description="sample rate (e.g. '1 kHz') of a record without time channel")
    conditions: dict[str, str] = Field(
        default_factory=dict,
        description="defaults for test, actuator, step_voltage, current_limit, frequency, amplitude",
    )

    @model_validator(mode="before")
    @classmethod
    def _short_form(cls, data):
        """``torque: Moment`` is short for ``torque: {name: Moment}``."""
        if isinstance(data, dict) and isinstance(data.get("channels"), dict):
            chans = {k: ({"name": v} if isinstance(v, str) else v) for k, v in data["channels"].items()}
            data = {**data, "channels": chans}
        return data

    @field_validator("conditions")
    @classmethod
    def _known_conditions(cls, v: dict) -> dict:
        known = ("test", "actuator", "step_voltage", "current_limit", "frequency", "amplitude")
        for key in v:
            if key not in known:
                raise ValueError(f"unknown condition {key!r}; expected one of {', '.join(known)}")
        return v


def load_profile(path):
    """Read and validate a channel-map YAML file; problems raise
    :class:`~asc_sizing.spec.loader.InputError` with file, line and field."""
    from pydantic import ValidationError

    from asc_sizing.spec.loader import InputError, Problem, parse_yaml, read_text, validation_problems

    text, _ = read_text(path)
    data, pos = parse_yaml(text, str(path))
    if isinstance(data, dict) and "bench_profile" in data and "channels" not in data:
        data = data["bench_profile"]
        pos = {k[1:]: v for k, v in pos.items() if k[:1] == ("bench_profile",)}
    if not isinstance(data, dict):
        raise InputError([Problem(str(path), 1, 1, "", "expected a mapping with 'channels:' at the top level")])
    try:
        return BenchProfileSpec.model_validate(data)
    except ValidationError as exc:
        raise InputError(validation_problems(exc, data, pos, str(path))) from None
