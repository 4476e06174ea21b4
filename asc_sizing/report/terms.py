"""The equation and the named terms of a sheet check, for the report's check table."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Term:
    symbol: str
    value: float | None
    unit: str
    source: str = ""  # spec field or requirement id the number comes from


def check_terms(check) -> tuple[str, tuple[Term, ...]]:
    """(equation, terms) of ``check`` from its structured fields; ("", ()) when it has none."""
    eq = getattr(check, "equation", None) or ""
    terms = tuple(
        Term(getattr(t, "symbol", ""), getattr(t, "value", None), getattr(t, "unit", ""), getattr(t, "source", ""))
        for t in getattr(check, "terms", ()) or ()
    )
    return eq, terms
