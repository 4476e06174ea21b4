"""Words of the ``asc tolerance`` result that the table and Markdown forms share."""

from __future__ import annotations

from asc_sizing.output.numbers import fmt

SOBOL_NOTE = (
    "Sobol indices: Saltelli (2010) estimators with 95 % bootstrap intervals, clipped to [0, 1] "
    "(an estimate outside it, marked *, is sampling error)."
)


def pct(x: float) -> str:
    """A probability in per cent: ``99.5 %``."""
    return f"{x * 100:.4g} %"


def short_path(path: str) -> str:
    """A spec path without the leading ``actuators.``."""
    return path.removeprefix("actuators.")


def unit_of(c: dict) -> str:
    """The check's unit for a cell: ``""`` for a dimensionless check, else `` N*m`` (with a space)."""
    return "" if c["unit"] in ("", "-") else f" {c['unit']}"


def percentiles_text(p: dict, unit: str) -> str:
    """``854.6 / 894.2 / 934.8 N*m``: P5 / P50 / P95 with the unit."""
    return f"{fmt(p['p5'])} / {fmt(p['p50'])} / {fmt(p['p95'])}{unit}"


def worst_case_text(c: dict) -> str:
    """``pass`` or ``FAIL, margin -22.5 N*m/s`` at the worst corner; ``-`` when not computed."""
    wc = c.get("worst_case")
    if wc is None:
        return "-"
    return "pass" if wc["passed"] else f"FAIL, margin {fmt(wc['margin'])}{unit_of(c)}"


def tornado_rows(c: dict, top: int = 3) -> list[str]:
    """The largest swings of the margin, in the check's unit: ``path: margin at low … at high bound``."""
    swing = sorted(c["tornado"], key=lambda t: -abs(t["margin_high"] - t["margin_low"]))
    unit = unit_of(c)
    return [
        f"{short_path(t['path'])} {fmt(t['margin_low'])} … {fmt(t['margin_high'])}{unit}"
        for t in swing[:top]
        if t["margin_high"] != t["margin_low"]
    ]


def _index(x: float, ci: list) -> str:
    return f"{x:.2f} [{ci[0]:.2f}, {ci[1]:.2f}]"


def sobol_rows(c: dict, top: int = 3) -> list[str]:
    """The largest total-order indices: ``path first [lo, hi] / total [lo, hi]`` (``*`` clipped)."""
    if not c["sobol"]:
        return []
    items = sorted(c["sobol"].items(), key=lambda kv: -kv[1]["total"])[:top]
    return [
        f"{short_path(p)} {_index(s['first'], s['first_ci95'])} / {_index(s['total'], s['total_ci95'])}"
        + ("*" if s.get("clipped") else "")
        for p, s in items
        if s["total"] > 0.005
    ]


def headline(r) -> list[str]:
    lo, hi = r.sheet_ci95
    wc = {None: "not computed (too many toleranced values)", True: "every check passes", False: "a check fails"}
    return [
        f"{r.samples} samples (seed {r.seed}), Sobol indices from {r.sobol_base} x ({len(r.parameters)} + 2) runs",
        f"P(every required check passes) = {pct(r.sheet_pass_probability)} (95 % CI {pct(lo)} – {pct(hi)})",
        f"worst-case corners: {wc[r.worst_case_pass]}",
    ]
