"""Number formatting shared by the renderers."""

from __future__ import annotations

import math


def rounded(x: float | None, digits: int = 10) -> float | None:
    """Round to ``digits`` significant digits so JSON does not carry floating-point noise."""
    if x is None:
        return None
    x = float(x)
    if x == 0.0 or not math.isfinite(x):
        return x
    return float(f"{x:.{digits}g}")


def jsonable(obj):
    """Recursively round floats in dicts/lists/tuples for JSON output."""
    if isinstance(obj, float):
        return rounded(obj)
    if isinstance(obj, dict):
        return {k: jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    return obj


def fmt(x: float | None, digits: int = 4) -> str:
    """Short human form: 4 significant digits, no exponent for ordinary magnitudes."""
    if x is None:
        return "-"
    if x != 0 and (abs(x) >= 1e6 or abs(x) < 1e-3):
        return f"{x:.{digits - 1}e}"
    s = f"{x:.{digits}g}"
    if "e" in s:  # e.g. 1.4e+03 -> 1400
        s = f"{x:.0f}"
    return s


PREFIXES = {-12: "p", -9: "n", -6: "µ", -3: "m", 3: "k", 6: "M", 9: "G"}
# units an SI prefix may stand in front of (as written in the spec, and their display forms)
PREFIXABLE = {"m", "s", "A", "V", "W", "J", "Hz", "ohm", "H", "T", "N", "N*m", "Pa", "Wh"}
SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")
PLAIN_RANGE = (1e-2, 1e5)  # magnitudes printed as plain numbers


def unit_text(unit: str) -> str:
    """A unit for reading: ``N*m/deg`` -> ``N·m/deg``, ``m/s^2`` -> ``m/s²``, ``ohm`` -> ``Ω``."""
    import re

    if unit in ("", "-"):
        return ""
    text = unit.replace("*", "·").replace("ohm", "Ω")
    return re.sub(r"\^(-?\d+)", lambda m: m.group(1).translate(SUPERSCRIPT), text)


def eng(x: float | None, unit: str = "", digits: int = 4) -> str:
    """A value with its unit in engineering notation: plain between 0.01 and 100 000
    (``46.68 N·m/deg``, ``20000 m``), else an exponent that is a multiple of 3, as an SI prefix
    where the unit takes one (``500 µm``, ``100 µH``) and as a power of ten otherwise
    (``15×10⁶ A/m²``). ``digits`` significant digits; ``–`` for None."""
    if x is None:
        return "–"
    x = float(x)
    shown = unit_text(unit)
    tail = f" {shown}" if shown else ""
    if not math.isfinite(x):
        return f"{x}{tail}"
    if x == 0 or PLAIN_RANGE[0] <= abs(x) < PLAIN_RANGE[1]:
        return f"{_plain(x, digits)}{tail}"
    e3 = 3 * math.floor(math.log10(abs(x)) / 3)
    mant = x / 10.0**e3
    if round(abs(mant), max(digits - 3, 0)) >= 1000:  # 999.96e3 rounds to 1000: next prefix
        e3 += 3
        mant /= 1000.0
    if unit in PREFIXABLE and e3 in PREFIXES:
        return f"{_plain(mant, digits)} {PREFIXES[e3]}{shown}"
    return f"{_plain(mant, digits)}×10{str(e3).translate(SUPERSCRIPT)}{tail}"


def _plain(x: float, digits: int) -> str:
    """``x`` with ``digits`` significant digits and never an exponent (``20000``, ``0.0123``)."""
    if x == 0:
        return "0"
    e = math.floor(math.log10(abs(x)))
    decimals = max(digits - 1 - e, 0)
    s = f"{x:.{decimals}f}"
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    return s


def fixed(x: float | None, digits: int = 4) -> str:
    """``digits`` significant digits without an exponent (``20000`` for 19999.4, ``15850``,
    ``0.2201``); ``-`` for None. For table cells of quantities that stay below about 1e9."""
    if x is None:
        return "-"
    x = float(x)
    if x == 0 or not math.isfinite(x):
        return f"{x:g}"
    e = math.floor(math.log10(abs(x)))
    x = round(x, digits - 1 - e)
    return _plain(x, digits) if abs(x) >= 1 or e >= -6 else f"{x:.{digits - 1}e}"
