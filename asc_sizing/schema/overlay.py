"""A ``targets:`` fragment laid over a spec (``asc size SPEC --targets FILE``).

The fragment is YAML with a ``targets`` mapping (any fields of the spec's ``targets`` section;
each one given replaces the spec's value whole) and an optional ``provenance`` mapping: where the
targets come from (:class:`Provenance`; ``asc usage --targets-out`` writes it). A problem in a
field the fragment supplied is reported at the fragment's file, line and column.

The loaded spec remembers the fragment (:attr:`asc_sizing.schema.models.Config.overlays`: a
:class:`TargetsOverlay` with the spec as it was before), so that the sheet can judge what the
fragment changed against the spec's own derivation.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from asc_sizing.schema.loader import (
    InputError,
    Problem,
    decode_utf8,
    load_config,
    parse_yaml,
    read_text,
    validation_problems,
)

FRAGMENT_KEYS = ("targets", "provenance")


class _Record(BaseModel):
    model_config = ConfigDict(extra="allow", frozen=True)


class QuantileRecord(_Record):
    """A target read as a quantile of the logs, with its bootstrap interval."""

    quantile: float | None = Field(default=None, gt=0, lt=100, description="quantile [%]")
    value: float | None = Field(default=None, description="the quantile, in unit")
    ci95: tuple[float, float] | None = Field(default=None, description="bootstrap 95 % interval, in unit")
    unit: str | None = None


class SampleRate(_Record):
    median: float | None = Field(default=None, gt=0, description="[Hz]")
    min: float | None = Field(default=None, gt=0, description="[Hz]")
    max: float | None = Field(default=None, gt=0, description="[Hz]")


class Provenance(_Record):
    """Where a fragment's targets come from (every field optional; other keys are kept as written)."""

    data_set: list[str] | str | None = None
    logs: int | None = Field(default=None, ge=0)
    vehicles: int | None = Field(default=None, ge=0)
    trips: int | None = Field(default=None, ge=0)
    trips_skipped: int | None = Field(default=None, ge=0)
    distance_km: float | None = Field(default=None, ge=0)
    hours: float | None = Field(default=None, ge=0)
    min_speed_kmh: float | None = Field(default=None, ge=0)
    sample_rate_hz: SampleRate | float | None = None
    design_steering_rate: QuantileRecord | None = None
    normal_use_lateral_acceleration: QuantileRecord | None = None
    jerk_relation: dict | None = None
    bootstrap: dict | None = None
    derivative: dict | None = None
    synthetic: bool | Literal["mixed"] | None = None
    synthetic_share: float | None = Field(default=None, ge=0, le=1)
    generator: dict | None = None
    tool: str | None = None
    date: str | None = None


@dataclass(frozen=True)
class TargetsOverlay:
    """A targets fragment laid over a spec.

    Attributes
    ----------
    file : str
        The fragment as named on the command line
    fields : tuple of str
        The ``targets`` fields it sets
    base : Config
        The spec without the fragment (its own derivation)
    provenance : Provenance or None
        Its ``provenance`` section (None: the fragment does not state its origin)
    """

    file: str
    fields: tuple[str, ...]
    base: object
    provenance: Provenance | None

    @property
    def name(self) -> str:
        """The fragment's file name (without directories), as the sheet's sentences name it."""
        return Path(self.file).name


def read_fragment(path: str | Path, raw: bytes | None = None) -> tuple[dict, dict, bytes]:
    """Parse and check the shape of a targets fragment (read from ``path``, or given as ``raw``
    bytes named ``path``): ``(targets, positions, raw bytes)``; the provenance is checked too
    (:func:`read_provenance`)."""
    file = str(path)
    if raw is None:
        text, raw = read_text(path)
    else:
        text = decode_utf8(raw, file)
    data, pos = parse_yaml(text, file)
    if not isinstance(data, dict):
        raise InputError([Problem(file, 1, 1, "", "expected a mapping with a 'targets' section")])
    holds = ", ".join(FRAGMENT_KEYS)
    problems = [
        Problem(file, *pos.get((k,), (None, None)), str(k), f"unknown section; a fragment holds {holds}")
        for k in data
        if k not in FRAGMENT_KEYS
    ]
    if "targets" not in data:
        problems.append(Problem(file, 1, 1, "targets", "required section is missing"))
    elif not isinstance(data["targets"], dict):
        problems.append(Problem(file, *pos.get(("targets",), (None, None)), "targets", "expected a mapping of fields"))
    if problems:
        raise InputError(problems)
    return data["targets"], pos, raw


def read_provenance(path: str | Path, raw: bytes) -> Provenance | None:
    """The fragment's ``provenance`` section validated (None without one); a bad value is reported
    at the fragment's file, line and column."""
    from pydantic import ValidationError

    file = str(path)
    data, pos = parse_yaml(decode_utf8(raw, file), file)
    if "provenance" not in data or data["provenance"] is None:
        return None
    try:
        return Provenance.model_validate(data["provenance"])
    except ValidationError as exc:
        sub = {k[1:]: v for k, v in pos.items() if k[:1] == ("provenance",)}
        problems = validation_problems(exc, data["provenance"], sub, file)
        raise InputError(
            [Problem(p.file, p.line, p.column, f"provenance.{p.field}", p.message) for p in problems]
        ) from None


def overlay_targets(loaded, fragment: str | Path, fragment_raw: bytes | None = None):
    """Lay a fragment's targets over a loaded spec ``(config, display_path, raw_bytes)`` (as the
    loader returns it) and validate again.

    Returns ``(config, display_path, raw_bytes)``; the display path names both files and the raw
    bytes hold both, so the sheet's provenance changes with the fragment.
    """
    from pydantic import ValidationError

    from asc_sizing.schema.models import Config

    frag_file = str(fragment)
    targets, fpos, fraw = read_fragment(fragment, fragment_raw)
    _, spec_file, sraw = loaded
    data, pos = parse_yaml(decode_utf8(sraw, spec_file), spec_file)
    merged = dict(data.get("targets") or {})
    merged.update(targets)
    data["targets"] = merged
    for path, where in fpos.items():
        if path and path[0] == "targets" and len(path) > 1:
            pos[path] = where
    display = f"{spec_file} + {frag_file}"
    raw = sraw + b"\n# --targets " + frag_file.encode() + b"\n" + fraw
    try:
        cfg = Config.model_validate(data)
    except ValidationError as exc:
        problems = validation_problems(exc, data, pos, spec_file)
        fixed = []
        for p in problems:
            parts = p.field.split(".")
            from_fragment = len(parts) > 1 and parts[0] == "targets" and parts[1] in targets
            fixed.append(Problem(frag_file, p.line, p.column, p.field, p.message) if from_fragment else p)
        raise InputError(fixed) from None
    base = loaded[0]
    layer = TargetsOverlay(frag_file, tuple(targets), base, read_provenance(fragment, fraw))
    cfg._overlays = (*base.overlays, layer)
    return cfg, display, raw


def load_config_with_targets(spec: str | Path | None, fragment: str | Path):
    """Load ``spec`` (None: the embedded reference; it must be valid on its own) with the
    fragment's targets laid over it: ``(config, display_path, raw_bytes)``."""
    return overlay_targets(load_config(spec), fragment)
