"""Every output format of every result, registered in one place.

A renderer is a function ``(result) -> str | rich renderable`` (a ``table`` renderer returns a
rich renderable, the others text) registered for a result kind and a format name with
:func:`renderer`. The commands take their ``--format`` choices from :func:`formats` and render
with :func:`render`. Each entry imports its module when called, so listing the formats costs
nothing at start-up.

Result kinds: ``"sheet"`` (:class:`~asc_sizing.sheet.types.Sheet`, ``asc size``), ``"check"``
(:class:`~asc_sizing.sheet.verdict.CheckReport`, ``asc check``), ``"diff"``
(:class:`~asc_sizing.sheet.diff.DiffReport`, ``asc diff``), ``"motor"``
(:class:`~asc_sizing.motor.study.MotorStudy`, ``asc motor``), ``"explore"``
(:class:`~asc_sizing.design.explore.ExploreResult`, ``asc explore``), ``"tolerance"``
(:class:`~asc_sizing.design.tolerance.ToleranceResult`, ``asc tolerance``), ``"drive"`` (the
summary dict of :func:`asc_sizing.drive.summary.summarize`, ``asc drive``), ``"usage"``
(:class:`~asc_sizing.usage.stats.UsageResult`, ``asc usage``).

To add a format, add one function here, e.g.::

    @renderer("sheet", "junit")
    def _sheet_junit(sheet):
        from asc_sizing.render import junit

        return junit.render_sheet(sheet)
"""

from __future__ import annotations

from collections.abc import Callable
from enum import Enum

Renderer = Callable[[object], object]
_RENDERERS: dict[str, dict[str, Renderer]] = {}


def renderer(result: str, fmt: str) -> Callable[[Renderer], Renderer]:
    """Register the decorated function as the ``fmt`` renderer of ``result``."""

    def register(fn: Renderer) -> Renderer:
        _RENDERERS.setdefault(result, {})[fmt] = fn
        return fn

    return register


def formats(result: str) -> tuple[str, ...]:
    """Format names of ``result``, in registration order (the first is the default)."""
    return tuple(_RENDERERS[result])


def format_enum(result: str, name: str) -> type[Enum]:
    """A ``str`` Enum of the formats of ``result`` for a command's ``--format`` option."""
    return Enum(name, {f: f for f in formats(result)}, type=str)


def get_renderer(result: str, fmt: str) -> Renderer:
    """The renderer of ``result`` in format ``fmt`` (KeyError when none is registered)."""
    return _RENDERERS[result][fmt]


def render(result: str, fmt: str, obj):
    """Render ``obj`` (a result of kind ``result``) in format ``fmt``."""
    return get_renderer(result, fmt)(obj)


# ---------------------------------------------------------------- asc size: Sheet
@renderer("sheet", "table")
def _sheet_table(sheet):
    from asc_sizing.render import sheet_table

    return sheet_table.render(sheet)


@renderer("sheet", "json")
def _sheet_json(sheet):
    from asc_sizing.render import sheet_json

    return sheet_json.render(sheet)


@renderer("sheet", "markdown")
def _sheet_markdown(sheet):
    from asc_sizing.render import sheet_markdown

    return sheet_markdown.render(sheet)


@renderer("sheet", "junit")
def _sheet_junit(sheet):
    from asc_sizing.render import junit

    return junit.render_sheet(sheet)


# ---------------------------------------------------------------- asc check: CheckReport
@renderer("check", "table")
def _check_table(report):
    from asc_sizing.render import bench_check

    return bench_check.render_table(report)


@renderer("check", "json")
def _check_json(report):
    from asc_sizing.render import bench_check

    return bench_check.render_json(report)


@renderer("check", "markdown")
def _check_markdown(report):
    from asc_sizing.render import bench_check

    return bench_check.render_markdown(report)


@renderer("check", "junit")
def _check_junit(report):
    from asc_sizing.render import junit

    return junit.render_check(report)


# ---------------------------------------------------------------- asc diff: DiffReport
@renderer("diff", "table")
def _diff_table(report):
    from asc_sizing.render import bench_diff

    return bench_diff.render_table(report)


@renderer("diff", "json")
def _diff_json(report):
    from asc_sizing.render import bench_diff

    return bench_diff.render_json(report)


@renderer("diff", "markdown")
def _diff_markdown(report):
    from asc_sizing.render import bench_diff

    return bench_diff.render_markdown(report)


@renderer("diff", "junit")
def _diff_junit(report):
    from asc_sizing.render import junit

    return junit.render_diff(report)


# ---------------------------------------------------------------- asc motor: MotorStudy
@renderer("motor", "table")
def _motor_table(study):
    from asc_sizing.render import motor_table

    return motor_table.render(study)


@renderer("motor", "json")
def _motor_json(study):
    from asc_sizing.render import motor_json

    return motor_json.render(study)


@renderer("motor", "markdown")
def _motor_markdown(study):
    from asc_sizing.render import motor_markdown

    return motor_markdown.render(study)


# ---------------------------------------------------------------- asc explore / asc tolerance
def _design(kind: str, fmt: str) -> None:
    module = {"explore": "explore_out", "tolerance": "tolerance_out"}[kind]
    fn = {"table": "render_table", "json": "render_json", "markdown": "render_markdown"}[fmt]

    @renderer(kind, fmt)
    def _render(result):
        import importlib

        return getattr(importlib.import_module(f"asc_sizing.render.{module}"), fn)(result)


for _kind in ("explore", "tolerance"):
    for _fmt in ("table", "json", "markdown"):
        _design(_kind, _fmt)


# ---------------------------------------------------------------- asc drive: summary dict
@renderer("drive", "table")
def _drive_table(summary):
    from asc_sizing.render import drive

    return drive.to_table(summary)


@renderer("drive", "json")
def _drive_json(summary):
    from asc_sizing.render import drive

    return drive.to_json(summary)


@renderer("drive", "markdown")
def _drive_markdown(summary):
    from asc_sizing.render import drive

    return drive.to_markdown(summary)


# ---------------------------------------------------------------- asc usage: UsageResult
@renderer("usage", "table")
def _usage_table(result):
    from asc_sizing.usage import render as usage_render

    return usage_render.render_table(result)


@renderer("usage", "json")
def _usage_json(result):
    from asc_sizing.usage import render as usage_render

    return usage_render.render_json(result)


@renderer("usage", "markdown")
def _usage_markdown(result):
    from asc_sizing.usage import render as usage_render

    return usage_render.render_markdown(result)
