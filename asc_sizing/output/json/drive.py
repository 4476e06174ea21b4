"""The ``asc drive`` summary as JSON: the summary dict of
:func:`asc_sizing.drive.summary.summarize` as it stands (its numbers are rounded there)."""

from __future__ import annotations

from asc_sizing.output.json import dumps


def render(s: dict) -> str:
    return dumps(s, ensure_ascii=True)
