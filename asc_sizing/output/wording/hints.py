"""Hints under the verdict: the range of each design parameter over which every required check
of the actuator passes (``extra["hints"]`` of each actuator sheet)."""

from __future__ import annotations

from asc_sizing.output.numbers import fmt
from asc_sizing.sheet import Sheet


def shown(h: dict) -> tuple[float, str]:
    """The factor from SI and the unit a hint is shown in: the sheet's N*m/deg for the actuator's
    stiffness (the spec holds it in N*m/rad), the field's unit otherwise."""
    from asc_sizing.constants import RAD_PER_DEG

    if h["unit"] == "N*m/rad" and ".stiffness." in h["parameter"]:
        return RAD_PER_DEG, "N*m/deg"
    return 1.0, h["unit"]


def _range(h: dict) -> str:
    k, u = shown(h)
    unit = "" if u == "-" else f" {u}"
    lo_s, hi_s = (x * k for x in h["searched"])
    if h["feasible"] is None:
        best = h["limited_by"][0]
        at_best = f" (at best, {', '.join(best)} fails)" if best else ""
        return f"no value in {fmt(lo_s)}–{fmt(hi_s)}{unit} passes{at_best}"
    lo, hi = (None if x is None else x * k for x in h["feasible"])
    if lo is None and hi is None:
        text = f"passes over all of {fmt(lo_s)}–{fmt(hi_s)}{unit}"
    elif lo is None:
        text = f"passes up to {fmt(hi)}{unit} (and down to at least {fmt(lo_s)})"
    elif hi is None:
        text = f"passes from {fmt(lo)}{unit} (and up to at least {fmt(hi_s)})"
    else:
        text = f"passes with {fmt(lo)}–{fmt(hi)}{unit}"
    lim_lo, lim_hi = h["limited_by"]
    bounds = [f"{w}: {', '.join(ids)}" for w, ids in (("below", lim_lo), ("above", lim_hi)) if ids]
    return text + (f" ({'; '.join(bounds)} fails)" if bounds else "")


def hint_lines(sheet: Sheet) -> list[str]:
    """Plain-text lines, one block per actuator and temperature, one line per parameter."""
    lines: list[str] = []
    for a in sheet.actuators:
        hints = a.extra.get("hints") or []
        blocks: dict = {}
        for h in hints:
            blocks.setdefault(h["temperature"], {}).setdefault(h["parameter"], []).append(h)
        for T, by_param in blocks.items():
            checks = sorted({h["check"] for hs in by_param.values() for h in hs})
            at = "" if T is None else f" to pass at {T:g} degC (spec values at its reference temperature)"
            lines.append(
                f"Hints, {a.axle} actuator{at} ({', '.join(checks)}): one parameter at a time, the others held"
            )
            for hs in by_param.values():
                lines.append(f"  {hint_text(hs[0], temperature=False)}")
    return lines


def hint_text(h: dict, temperature: bool = True) -> str:
    """One hint in words: ``gear ratio n passes with 133.6–224.7 (...); the spec has 300``
    (with ``temperature``, the corner it holds at)."""
    k, u = shown(h)
    unit = "" if u == "-" else f" {u}"
    at = "" if not temperature or h.get("temperature") is None else f" (to pass at {h['temperature']:g} degC)"
    return f"{h['label']} {_range(h)}; the spec has {fmt(h['current'] * k)}{unit}{at}"
