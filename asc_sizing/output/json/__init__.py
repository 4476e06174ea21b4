"""JSON, one module per result type: the stable, documented documents (README, "JSON output").

Every document opens with the :func:`tool` block; floats are rounded to 10 significant digits
(:func:`~asc_sizing.output.numbers.jsonable`) and keys keep a fixed order, so the same input
gives the same bytes. Every document is written by :func:`dumps`, where a float that is no finite
number becomes ``null``: no JSON output carries ``NaN`` or ``Infinity``.
"""

from __future__ import annotations

import json


def tool() -> dict:
    """The ``tool`` block every document carries: name and version of the program."""
    from asc_sizing import __version__

    return {"name": "asc-sizing", "version": __version__}


def finite(obj):
    """``obj`` with every float that is no finite number (NaN, infinities) replaced by None."""
    if isinstance(obj, float):
        return obj if obj == obj and obj not in (float("inf"), float("-inf")) else None
    if isinstance(obj, dict):
        return {k: finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite(v) for v in obj]
    return obj


def dumps(doc: dict, ensure_ascii: bool = False) -> str:
    """``doc`` as indented JSON text with a final newline (UTF-8 unless ``ensure_ascii``), NaN and
    infinities as ``null``."""
    return json.dumps(finite(doc), indent=2, ensure_ascii=ensure_ascii, allow_nan=False) + "\n"
