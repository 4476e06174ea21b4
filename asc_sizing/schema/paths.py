"""Dotted spec paths: what they point at, in which unit, within which limits, and how to put a
value there.

A path names a numeric field of the schema the way the YAML nests it, for instance
``actuators.front.gear.ratio`` or ``vehicle.sprung_mass``. Values are SI floats (the unit of the
field, :func:`field_ref`); :func:`parse_value` reads ``"0.16 N*m/A"`` or a bare number.

Every function takes the spec (or, for :func:`field_ref`, the schema class) it resolves against,
so this module needs nothing of :mod:`asc_sizing.schema.models`, which uses it to validate the
``tolerances`` section.
"""

from __future__ import annotations

import types
import typing
from dataclasses import dataclass

from pydantic import BaseModel

from asc_sizing.units import to_si


class PathError(ValueError):
    """A path that names no numeric field, or a value it cannot take (the CLI exits 2).
    ``key`` is the ``tolerances`` entry at fault, where there is one."""

    key: str | None = None


def _tolerance_error(path: str, message: str) -> PathError:
    exc = PathError(f"tolerances.{path}: {message}")
    exc.key, exc.message = path, message
    return exc


@dataclass(frozen=True)
class FieldRef:
    """A numeric spec field.

    Attributes
    ----------
    path : dotted path
    unit : SI unit of the stored value (``"-"`` for a plain number)
    description : the schema's description
    lower, upper : limits of the field (``None``: unbounded)
    lower_open, upper_open : the limit itself is excluded (``gt``/``lt``)
    integer : the field holds an integer
    """

    path: str
    unit: str
    description: str
    lower: float | None
    upper: float | None
    lower_open: bool
    upper_open: bool
    integer: bool

    def admits(self, x):
        """Whether the field accepts the SI value ``x``: a bool for a number, a boolean array for
        an array of values."""
        import numpy as np  # not at import: the schema module imports this one

        a = np.asarray(x, dtype=float)
        ok = np.isfinite(a)
        if self.lower is not None:
            ok &= (a > self.lower) if self.lower_open else (a >= self.lower)
        if self.upper is not None:
            ok &= (a < self.upper) if self.upper_open else (a <= self.upper)
        return bool(ok) if ok.ndim == 0 else ok

    def limits_text(self) -> str:
        lo = "" if self.lower is None else f"{'>' if self.lower_open else '>='} {self.lower:g}"
        hi = "" if self.upper is None else f"{'<' if self.upper_open else '<='} {self.upper:g}"
        return " and ".join(s for s in (lo, hi) if s) or "any finite value"


def _model_of(annotation) -> type[BaseModel] | None:
    """The pydantic model inside ``annotation`` (``X`` or ``X | None``), else None."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in getattr(annotation, "__args__", ()) or ():
        if isinstance(arg, type) and issubclass(arg, BaseModel):
            return arg
    return None


def _number_parts(info) -> tuple[bool, bool, list, dict]:
    """(numeric, integer, constraint metadata, json extra) of a field: ``float``, ``int``,
    ``Q(...)`` or ``Q(...) | None``."""
    annotation = info.annotation
    union = typing.get_origin(annotation) in (typing.Union, types.UnionType)
    members = [a for a in (typing.get_args(annotation) if union else (annotation,)) if a is not type(None)]
    # a number that may also be a keyword (``float | Literal["auto"]``) is numeric where a number is given
    members = [a for a in members if typing.get_origin(a) is not typing.Literal] if union else members
    metadata = list(info.metadata)
    extra = info.json_schema_extra if isinstance(info.json_schema_extra, dict) else {}
    kinds = []
    for a in members:
        if hasattr(a, "__metadata__"):  # Annotated[float, ...] inside a union
            for m in a.__metadata__:
                metadata += list(getattr(m, "metadata", []))
                if isinstance(getattr(m, "json_schema_extra", None), dict):
                    extra = {**m.json_schema_extra, **extra}
            a = a.__origin__
        kinds.append(a)
    if kinds and all(a in (float, int) for a in kinds):
        return True, all(a is int for a in kinds), metadata, extra
    return False, False, metadata, extra


def field_ref(schema: BaseModel | type[BaseModel], path: str) -> FieldRef:
    """Resolve ``path`` against ``schema`` (the spec schema class, or a validated spec); raises
    :class:`PathError` naming the bad part."""
    parts = path.split(".")
    model: type[BaseModel] = schema if isinstance(schema, type) else type(schema)
    for k, part in enumerate(parts):
        fields = model.model_fields
        if part not in fields:
            where = ".".join(parts[:k]) or "the top level"
            raise PathError(f"{path}: {where} has no field {part!r} (fields: {', '.join(fields)})")
        info = fields[part]
        last = k == len(parts) - 1
        sub = _model_of(info.annotation)
        if not last:
            if sub is None:
                raise PathError(f"{path}: {'.'.join(parts[: k + 1])} is a value, not a section")
            model = sub
            continue
        numeric, integer, metadata, extra = _number_parts(info)
        if not numeric:
            raise PathError(f"{path}: not a numeric field (a section or a list); name one of its numbers")
        lower = upper = None
        lower_open = upper_open = False
        for m in metadata:
            for attr, is_lower, is_open in (
                ("gt", True, True),
                ("ge", True, False),
                ("lt", False, True),
                ("le", False, False),
            ):
                v = getattr(m, attr, None)
                if v is None:
                    continue
                if is_lower:
                    lower, lower_open = float(v), is_open
                else:
                    upper, upper_open = float(v), is_open
        return FieldRef(
            path=path,
            unit=str(extra.get("x-unit", "-")),
            description=info.description or "",
            lower=lower,
            upper=upper,
            lower_open=lower_open,
            upper_open=upper_open,
            integer=integer,
        )
    raise PathError(f"{path}: empty path")


def get_value(cfg, path: str) -> float:
    """The SI value at ``path`` in a validated spec; a derived default (``emf_constant`` unset)
    reads as the value in effect (``K_e = K_t``)."""
    obj = cfg
    parts = path.split(".")
    for k, part in enumerate(parts):
        if obj is None:
            raise PathError(f"{path}: {'.'.join(parts[:k])} is not set in the spec (no value to vary around)")
        parent, obj = obj, getattr(obj, part)
    if obj is None and parts[-1] == "emf_constant":
        return float(parent.K_e)
    if obj is None:
        raise PathError(f"{path}: not set in the spec (no value to vary around)")
    if isinstance(obj, str):
        raise PathError(f"{path}: the spec gives {obj!r}, not a number (no value to vary around)")
    return float(obj)


def parse_range(cfg, text: str, option: str = "--vary") -> tuple[FieldRef, float, float]:
    """``PATH=LO:HI`` (quantities or bare SI numbers): the field and the range in SI, low below high,
    both inside the field's limits; raises :class:`PathError`. One syntax for every command that
    varies a spec value (``asc explore --vary``, ``asc drive --vary``)."""
    if "=" not in text or ":" not in text.split("=", 1)[1]:
        raise PathError(f"{option} takes PATH=LO:HI (e.g. actuators.front.gear.ratio=120:300), got {text!r}")
    path, rng = text.split("=", 1)
    ref = field_ref(cfg, path.strip())
    lo_t, hi_t = rng.split(":", 1)
    lo, hi = parse_value(lo_t, ref), parse_value(hi_t, ref)
    if not lo < hi:
        raise PathError(f"{ref.path}: the range must run from low to high, got {lo:g}:{hi:g} {ref.unit}")
    check_value(ref, lo)
    check_value(ref, hi)
    return ref, lo, hi


def parse_value(text: str, ref: FieldRef) -> float:
    """``"0.16 N*m/A"``, ``"150 deg/s"`` or a bare number (in the field's SI unit) as an SI float."""
    text = text.strip()
    try:
        if ref.unit == "-":
            return float(text[:-1]) / 100.0 if text.endswith("%") else float(text)
        return to_si(text, ref.unit)
    except ValueError as exc:  # UnitError is a ValueError
        raise PathError(f"{ref.path}: {exc}") from None


def check_value(ref: FieldRef, x: float) -> None:
    if not ref.admits(x):
        raise PathError(f"{ref.path}: {x:.6g} {ref.unit} is outside the field's limits ({ref.limits_text()})")


def apply(cfg, changes: dict[str, float]):
    """A new validated spec with the SI values of ``changes`` put at their paths.

    Raises :class:`PathError` when a value is outside its field's limits or the changed spec
    fails validation (e.g. ``l_f + l_r`` no longer equals the wheelbase).
    """
    from pydantic import ValidationError

    data = cfg.model_dump()
    for path, x in changes.items():
        ref = field_ref(cfg, path)
        check_value(ref, float(x))
        node = data
        parts = path.split(".")
        for k, part in enumerate(parts[:-1]):
            node = node[part]
            if node is None:
                raise PathError(f"{path}: {'.'.join(parts[: k + 1])} is not set in the spec")
        node[parts[-1]] = int(round(x)) if ref.integer else float(x)
    try:
        return type(cfg).model_validate(data)
    except ValidationError as exc:
        first = exc.errors(include_url=False)[0]
        where = ".".join(str(p) for p in first["loc"])
        raise PathError(f"the changed spec is invalid at {where or 'the top level'}: {first['msg']}") from None


@dataclass(frozen=True)
class Toleranced:
    """One toleranced spec value, resolved to SI.

    ``scale`` is the standard deviation (normal) or the half-width (uniform, triangular);
    ``lo``/``hi`` the bounds used for the worst-case corners and the tornado: nominal -/+ 3 sd
    (normal) or -/+ the half-width.
    """

    path: str
    distribution: str
    nominal: float
    scale: float
    unit: str

    @property
    def k(self) -> float:
        return 3.0 if self.distribution == "normal" else 1.0

    @property
    def lo(self) -> float:
        return self.nominal - self.k * self.scale

    @property
    def hi(self) -> float:
        return self.nominal + self.k * self.scale


def _spread(text, ref: FieldRef, nominal: float) -> float:
    if isinstance(text, str) and text.strip().endswith("%"):
        try:
            return abs(nominal) * float(text.strip()[:-1]) / 100.0
        except ValueError:
            raise PathError(f"{ref.path}: expected a percentage like '2 %', got {text!r}") from None
    if isinstance(text, str):
        return parse_value(text, ref)
    return float(text)


def resolve_tolerances(cfg) -> tuple[Toleranced, ...]:
    """The ``tolerances`` section of ``cfg`` in SI, in the order written; raises ValueError
    (a bad path, a spread that is not positive, or bounds outside the field's limits)."""
    out = []
    for path, tol in cfg.tolerances.items():
        if path.startswith("simulation."):
            raise _tolerance_error(path, "simulation settings are not design parameters")
        try:
            ref = field_ref(cfg, path)
        except PathError as exc:
            raise _tolerance_error(path, str(exc)) from None
        if ref.integer:
            raise _tolerance_error(path, "an integer field cannot carry a tolerance")
        try:
            x0 = get_value(cfg, path)
        except PathError as exc:
            raise _tolerance_error(path, str(exc).removeprefix(f"{path}: ")) from None
        raw = tol.sd if tol.distribution == "normal" else tol.plus_minus
        scale = _spread(raw, ref, x0)
        if not scale > 0:
            raise _tolerance_error(path, f"the spread must be positive, got {raw!r}")
        t = Toleranced(path, tol.distribution, x0, scale, ref.unit)
        for x in (t.lo, t.hi):
            if not ref.admits(x):
                what = "nominal -/+ 3 sd" if tol.distribution == "normal" else "nominal -/+ plus_minus"
                raise _tolerance_error(
                    path, f"{what} reaches {x:.6g} {ref.unit}, outside the field's limits ({ref.limits_text()})"
                )
        out.append(t)
    return tuple(out)
