"""Which output formats each result type has, and where their renderers live.

A renderer is the function ``render(result)`` of the module ``asc_sizing.output.<format>.<result>``
(``asc_sizing.output.json.sheet.render``): a ``table`` renderer returns a rich renderable, the
others return text. :data:`FORMATS` lists the formats of every result type, the default first;
the commands take their ``--format`` choices from :func:`formats` and render with :func:`render`.
A renderer module is imported when it is first used, so listing the formats costs nothing at
start-up.

Result types: ``"sheet"`` (:class:`~asc_sizing.sheet.types.Sheet`, ``asc size``), ``"check"``
(:class:`~asc_sizing.sheet.verdict.CheckReport`, ``asc check``), ``"diff"``
(:class:`~asc_sizing.sheet.diff.DiffReport`, ``asc diff``), ``"motor"``
(:class:`~asc_sizing.motor.study.MotorStudy`, ``asc motor``), ``"explore"``
(:class:`~asc_sizing.design.explore.ExploreResult`, ``asc explore``), ``"tolerance"``
(:class:`~asc_sizing.design.tolerance.ToleranceResult`, ``asc tolerance``), ``"drive"`` (the
summary dict of :func:`asc_sizing.drive.summary.summarize`, ``asc drive``), ``"drive_sweep"``
(:class:`~asc_sizing.drive.sweep.DriveSweep`, ``asc drive --vary``), ``"usage"``
(:class:`~asc_sizing.usage.stats.UsageResult`, ``asc usage``), ``"simulate"`` (the summary
document of :func:`asc_sizing.output.json.simulate.document`, ``asc simulate``).

A new format of a result type is one module, ``asc_sizing/output/<format>/<result>.py`` with a
``render`` function, and its name in the result's row of :data:`FORMATS`; a new result type is
one row and one module per format.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from enum import Enum

Renderer = Callable[[object], object]

FORMATS: dict[str, tuple[str, ...]] = {
    "sheet": ("table", "json", "markdown", "junit"),
    "check": ("table", "json", "markdown", "junit"),
    "diff": ("table", "json", "markdown", "junit"),
    "motor": ("table", "json", "markdown"),
    "explore": ("table", "json", "markdown"),
    "tolerance": ("table", "json", "markdown"),
    "drive": ("table", "json", "markdown"),
    "drive_sweep": ("table", "json", "markdown"),
    "usage": ("table", "json", "markdown"),
    "simulate": ("table", "json"),
}


def formats(result: str) -> tuple[str, ...]:
    """Format names of ``result``, the default first (KeyError for an unknown result type)."""
    return FORMATS[result]


def format_enum(result: str, name: str) -> type[Enum]:
    """A ``str`` Enum of the formats of ``result`` for a command's ``--format`` option."""
    return Enum(name, {f: f for f in formats(result)}, type=str)


def get_renderer(result: str, fmt: str) -> Renderer:
    """The renderer of ``result`` in format ``fmt`` (KeyError when the pair is not registered)."""
    if fmt not in formats(result):
        raise KeyError(f"no {fmt!r} format for {result!r} results")
    return importlib.import_module(f"asc_sizing.output.{fmt}.{result}").render


def render(result: str, fmt: str, obj):
    """Render ``obj`` (a result of type ``result``) in format ``fmt``."""
    return get_renderer(result, fmt)(obj)
