"""The config reference (every field, its unit and default) generated from the spec models, so
the README cannot drift from the schema: ``asc schema --format markdown`` prints it."""

from __future__ import annotations

import types
import typing

from pydantic import BaseModel
from pydantic_core import PydanticUndefined


def _model_of(annotation) -> type[BaseModel] | None:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        for arg in typing.get_args(annotation):
            m = _model_of(arg)
            if m is not None:
                return m
    return None


def _item_model(annotation) -> type[BaseModel] | None:
    """The section type of a ``tuple[Section, ...]`` / ``list[Section]`` field, else None."""
    if typing.get_origin(annotation) in (list, tuple):
        args = [a for a in typing.get_args(annotation) if a is not Ellipsis]
        if len(args) == 1:
            return _model_of(args[0])
    return None


def _type_name(annotation) -> str:
    origin = typing.get_origin(annotation)
    if origin is typing.Literal:
        return " \\| ".join(f"`{a}`" for a in typing.get_args(annotation))
    if origin in (typing.Union, types.UnionType):
        return " or ".join(_type_name(a) for a in typing.get_args(annotation) if a is not type(None))
    if origin in (list, tuple):
        args = [a for a in typing.get_args(annotation) if a is not Ellipsis]
        return f"list of {_type_name(args[0])}" if args else "list"
    if origin is typing.Annotated:
        return _type_name(typing.get_args(annotation)[0])
    return getattr(annotation, "__name__", str(annotation))


def _default(field) -> str:
    if field.is_required():
        return "required"
    if field.default_factory is not None:
        value = field.default_factory()
        return "(section)" if isinstance(value, BaseModel) else f"`{value!r}`"
    value = field.default
    if isinstance(value, (list, tuple)) and value and isinstance(value[0], BaseModel):
        return f"{len(value)} built-in entries"
    if value is PydanticUndefined or value is None:
        return "—"
    if isinstance(value, BaseModel):
        return "(section)"
    return f"`{value!r}`"


def _unit_and_description(field) -> tuple[str | None, str]:
    """Unit and description of a field, also when the quantity sits inside ``X | None``."""
    extra = field.json_schema_extra if isinstance(field.json_schema_extra, dict) else {}
    if extra.get("x-unit") or field.description:
        return extra.get("x-unit"), field.description or ""
    for arg in typing.get_args(field.annotation):
        for meta in getattr(arg, "__metadata__", ()):
            meta_extra = getattr(meta, "json_schema_extra", None)
            if isinstance(meta_extra, dict) and "x-unit" in meta_extra:
                return meta_extra["x-unit"], getattr(meta, "description", "") or ""
    return None, ""


def rows(model: type[BaseModel], prefix: str = "") -> list[tuple[str, str, str, str]]:
    """(path, unit or type, default, description) for every leaf field, in schema order."""
    out = []
    for name, field in model.model_fields.items():
        path = f"{prefix}{name}"
        sub = _model_of(field.annotation)
        if sub is not None:
            if not field.is_required() and field.default is None and field.description:
                out.append((path, "section", "optional", " ".join(field.description.split())))
            out += rows(sub, path + ".")
            continue
        item = _item_model(field.annotation)
        if item is not None:  # a list of sections: one row for the list, then the item's fields
            out.append((path, f"list of {item.__name__}", _default(field), " ".join((field.description or "").split())))
            out += rows(item, path + "[].")
            continue
        unit, desc = _unit_and_description(field)
        kind = f"quantity [{unit}]" if unit else _type_name(field.annotation)
        desc = " ".join(desc.split())
        out.append((path, kind, _default(field), desc))
    return out


def config_reference_markdown() -> str:
    """The config reference table in Markdown."""
    from asc_sizing.schema.models import Config
    from asc_sizing.schema.typical import TYPICAL

    lines = ["| Field | Unit / type | Default | Meaning |", "|---|---|---|---|"]
    for path, kind, default, desc in rows(Config):
        if path in TYPICAL:
            desc = f"{desc}; {TYPICAL[path].text()}"
        path = (
            path.replace("front", "{front,rear}", 1)
            if path.startswith(("vehicle.front.", "actuators.front.")) or path == "actuators.front"
            else path
        )
        if path.startswith(("vehicle.rear.", "actuators.rear.")) or path == "actuators.rear":
            continue
        lines.append(f"| `{path}` | {kind} | {default} | {desc.replace('|', '/')} |")
    return "\n".join(lines) + "\n"
