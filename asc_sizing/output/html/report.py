"""The design report as one self-contained HTML page: inline CSS and SVG, no script, no
external resource, A4 print styles. Every interpolated string goes through :func:`_e`; the HTML
escaper, :func:`asc_sizing.output.escape.html`); every element id goes through :func:`_id` (the slug,
:func:`asc_sizing.output.escape.slug`).

The page opens with a one-page summary (verdict, every requirement with its computed, effective,
design and measured value and margin, the checks that fail or warn, the hints), then the sheet,
the checks, the bench verdict, the figures at the full width of the column, the fleet
statistics, the model assumptions, and as appendices the inputs (the values the spec sets and
those marked ASSUMED; the defaults behind a toggle) and the paper-reproduction notes, rendered
from their Markdown by markdown-it-py. Numbers carry their units, in engineering notation
(:func:`asc_sizing.output.numbers.eng`).
"""

from __future__ import annotations

import math
import re

from asc_sizing.constants import DEG_PER_RAD
from asc_sizing.output.escape import html, slug
from asc_sizing.output.numbers import eng, unit_text
from asc_sizing.output.wording.sheet import check_state
from asc_sizing.report.inputs import ReportInputs

CSS = """
:root { --ok: #1a7f37; --bad: #cf222e; --warn: #9a6700; --mute: #57606a; --line: #d0d7de; --bg: #f6f8fa; }
* { box-sizing: border-box; }
html { -webkit-text-size-adjust: 100%; }
body { font: 10.5pt/1.45 "DejaVu Sans", "Liberation Sans", Arial, sans-serif; color: #1f2328;
       max-width: 1400px; margin: 0 auto; padding: 14px 24px 32px; }
h1 { font-size: 16pt; margin: 0 0 2pt; } h2 { font-size: 13pt; border-bottom: 1px solid var(--line);
     padding-bottom: 2pt; margin: 20pt 0 6pt; break-after: avoid; } h3 { font-size: 11pt; margin: 10pt 0 4pt; }
h4 { font-size: 10.5pt; margin: 10pt 0 4pt; } h5 { font-size: 10pt; margin: 8pt 0 3pt; }
p, li { max-width: 120ch; }
table { border-collapse: collapse; width: 100%; margin: 4pt 0 8pt; font-size: 9pt; }
th, td { border: 1px solid var(--line); padding: 2pt 5pt; vertical-align: top; text-align: left; }
th { background: var(--bg); }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
.q { white-space: nowrap; }
code, .mono { font-family: "DejaVu Sans Mono", "Liberation Mono", monospace; font-size: 0.9em; }
.pass { color: var(--ok); font-weight: bold; } .fail { color: var(--bad); font-weight: bold; }
.warn, .not_verified { color: var(--warn); font-weight: bold; } .info { color: var(--mute); }
.verdict { font-size: 13pt; padding: 3pt 8pt; border: 2px solid; display: inline-block; margin: 2pt 8pt 4pt 0; }
dl.meta { display: flex; flex-wrap: wrap; gap: 0 18pt; margin: 4pt 0; font-size: 8.5pt; color: var(--mute); }
dl.meta div { display: flex; gap: 4pt; } dl.meta dt { font-weight: bold; } dl.meta dd { margin: 0; }
section.summary { border: 1px solid var(--line); background: #fbfcfd; padding: 6pt 10pt; margin-top: 6pt; }
section.summary h2 { margin-top: 2pt; }
ul.findings { margin: 2pt 0 4pt; padding-left: 16pt; } ul.findings li { margin: 1pt 0; }
nav { font-size: 8.5pt; color: var(--mute); margin: 6pt 0; }
figure { margin: 12pt 0; break-inside: avoid; page-break-inside: avoid; }
figure svg { width: 100%; height: auto; display: block; }
figcaption { font-size: 9pt; color: var(--mute); margin-top: 2pt; max-width: 120ch; }
tr.assumed td.field::after { content: " ASSUMED"; color: var(--warn); font-size: 7.5pt; font-weight: bold; }
tr.section td { background: var(--bg); font-weight: bold; }
details > summary { cursor: pointer; color: var(--mute); margin: 6pt 0; }
.small { font-size: 8.5pt; color: var(--mute); }
@page { size: A4; margin: 12mm 10mm; }
@media print { body { padding: 0; max-width: none; font-size: 9pt; } table { break-inside: auto; font-size: 8pt; }
               h2 { margin-top: 12pt; } .verdict { font-size: 11pt; }
               tr { break-inside: avoid; } a { color: inherit; text-decoration: none; }
               section.summary { break-after: page; border: none; padding: 0; }
               details > summary { display: none; } details { display: block; } }
"""


def _e(x) -> str:
    return html(x)


def _id(*parts) -> str:
    """An element id from its parts, ``[a-z0-9-]`` only (the one slug function)."""
    return "-".join(slug(p) for p in parts)


def _b(x) -> str:
    """Text escaped like :func:`_e`, with line-break opportunities after the ``/``, ``.`` and
    ``_`` of long tokens (file paths, test names), so that a narrow column never breaks a word."""
    from asc_sizing.output.html.assumptions import breakable

    return breakable(str(x))


def _q(x, unit: str = "", digits: int = 4) -> str:
    """A number with its unit in engineering notation, escaped, kept on one line."""
    return f"<span class='q'>{_e(eng(None if x is None else float(x), unit, digits))}</span>"


def _status(word: str | None) -> str:
    if word is None:
        return '<span class="info">info</span>'
    return f'<span class="{_e(word)}">{_e(word.replace("_", " "))}</span>'


def _field_anchor(field: str) -> str:
    return _id("in", field)


# angles and the actuator stiffness are shown as the sheet shows them (deg, deg/s, N*m/deg)
DISPLAY_UNITS = {"rad": ("deg", DEG_PER_RAD), "rad/s": ("deg/s", DEG_PER_RAD), "N*m/rad": ("N*m/deg", 1 / DEG_PER_RAD)}
ROLL_RATES = ("roll_stiffness", "coil_roll_rate", "torsion_roll_rate")  # kept in N*m/rad, as Table 1


def display(value: float, unit: str, field: str = "") -> tuple[float, str]:
    """``(value, unit)`` as the report shows a spec value: angles in degrees, the actuator's
    stiffness in N*m/deg, the vehicle's roll rates in N*m/rad (Table 1), anything else in SI."""
    if unit == "N*m/rad" and field.rsplit(".", 1)[-1] in ROLL_RATES:
        return value, unit
    if unit in DISPLAY_UNITS:
        shown, factor = DISPLAY_UNITS[unit]
        return value * factor, shown
    return value, unit


class _Lines:
    """Field path -> spec line, to link every requirement input to its line."""

    def __init__(self, inputs):
        self.by_field = {i.field: i for i in inputs}

    def link(self, field: str) -> str:
        hits = [i for f, i in self.by_field.items() if f == field or f.startswith(field + ".")]
        if not hits:
            return f"<code>{_e(field)}</code>"
        lines = sorted({i.line for i in hits if i.line is not None})
        span = f"lines {lines[0]:d}-{lines[-1]:d}" if lines else "default"
        where = f"line {lines[0]:d}" if len(lines) == 1 else span
        flag = " ASSUMED" if any(i.assumed for i in hits) else ""
        return f'<a href="#{_field_anchor(hits[0].field)}"><code>{_e(field)}</code></a> ({where}){_e(flag)}'


def header(r: ReportInputs, command: str, date: str) -> str:
    from asc_sizing import __version__

    spec = r.path if r.targets_path is None else r.path
    return f"""<header>
<h1>Electric active stabilizer actuator: design report</h1>
<dl class="meta">
<div><dt>Spec</dt><dd><code>{_b(spec)}</code></dd></div>
<div><dt>sha256</dt><dd><code>{_e(r.sha256)}</code></dd></div>
<div><dt>Tool</dt><dd>asc-sizing {_e(__version__)}</dd></div>
<div><dt>Date</dt><dd>{_e(date)}</dd></div>
<div><dt>Command</dt><dd><code>{_b(command)}</code></dd></div>
</dl>
</header>"""


# requirement id -> the sheet checks that judge the design against it (the first present is shown)
DESIGN_CHECKS = {
    "torque": ("torque_model", "torque_at_current_limit"),
    "torque_rate": ("torque_rate_model",),
    "total_stiffness": ("total_stiffness_consistency",),
    "diameter": ("motor_fit",),
}


def check_margin(c) -> float | None:
    """How far a check's value lies on the good side of its limit, in its unit (None when it
    has no limit): ``value - limit`` (>=), ``limit - value`` (<=), ``tolerance - |value - limit|``."""
    if c.value is None or c.limit is None:
        return None
    if c.op == ">=":
        return c.value - c.limit
    if c.op == "<=":
        return c.limit - c.value
    tol = next((t.value for t in c.terms if t.name == "tolerance"), None)
    return None if tol is None else tol - abs(c.value - c.limit)


def _margin_cell(m: float | None, limit: float | None, unit: str) -> str:
    if m is None:
        return "–"
    pct = f" <span class='q'>({m / abs(limit) * 100:+.1f} %)</span>" if limit else ""
    return f"{'+' if m >= 0 else ''}{_q(m, unit)}{pct}"


def _requirement_text(q) -> str:
    """``min. 585 N·m``, ``49 ± 4.9 N·m/deg``, ``max. 103 mm`` with its unit."""
    if q.kind == "nominal":
        tol = f" ± {eng(q.tolerance, '', 3)}" if q.tolerance else ""
        return f"<span class='q'>{_e(f'{eng(q.value, str())}{tol} {unit_text(q.unit)}')}</span>"
    return f"{_e(q.kind)}. {_q(q.value, q.unit)}"


def _design(a, q):
    """The check of actuator ``a`` that judges the design against requirement ``q``, or None."""
    for cid in DESIGN_CHECKS.get(q.id, ()):
        try:
            return a.check(cid)
        except KeyError:
            continue
    return None


def summary_section(r: ReportInputs) -> str:
    s, ch = r.sheet, r.check
    out = ["<section id='summary' class='summary'><h2>Summary</h2>"]
    out.append(
        f"<div class='verdict {_e(s.verdict)}'>Sheet verdict: {_e(s.verdict.upper())}"
        f"{' (strict)' if s.strict else ''}</div>"
    )
    if ch is not None:
        out.append(
            f"<div class='verdict {_e(ch.verdict)}'>Bench verdict: {_e(ch.verdict.upper())} "
            f"({len(ch.bench_files)} file(s))</div>"
        )
    rows = {(row.actuator, row.requirement.id): row for row in (ch.rows if ch is not None else ())}
    out.append(
        "<table class='requirements'><tr><th>Requirement</th><th class='num'>Computed</th>"
        "<th class='num'>Effective</th><th class='num'>Design</th><th class='num'>Measured</th>"
        "<th class='num'>Margin</th><th>State</th></tr>"
    )
    for a in s.actuators:
        out.append(f"<tr class='section'><td colspan='7'>{_e(a.axle.capitalize())} actuator</td></tr>")
        for q in a.requirements:
            c = _design(a, q)
            row = rows.get((a.axle, q.id))
            design = (
                "–"
                if c is None or c.value is None
                else f"<a href='#{_id('check', a.axle, c.id)}' title='{_e(c.id)}'>{_q(c.value, c.unit)}</a>"
            )
            measured = "–" if row is None or row.measured is None else _q(row.measured, q.unit)
            if row is not None and row.margin is not None:
                margin = _margin_cell(row.margin, q.value, q.unit) + " <span class='small'>bench</span>"
                state = _status(row.status)
            elif c is not None:
                margin = _margin_cell(check_margin(c), c.limit, c.unit) + " <span class='small'>design</span>"
                state = _status(check_state(c, s.strict))
                if row is not None:
                    state += f" · bench {_status(row.status)}"
            else:
                margin, state = "–", _status(row.status) if row is not None else "–"
            flag = " ⚑" if q.override_reason else ""
            out.append(
                f"<tr><td><a href='#{_id('req', a.axle, q.id)}'>{_e(q.label)}</a>"
                f"<span class='small'> {_e(q.condition_text)}</span></td>"
                f"<td class='num'>{_q(q.computed, q.unit)}</td><td class='num'>{_requirement_text(q)}{_e(flag)}</td>"
                f"<td class='num'>{design}</td><td class='num'>{measured}</td><td class='num'>{margin}</td>"
                f"<td>{state}</td></tr>"
            )
    out.append("</table>")
    out.append(
        "<p class='small'>Computed: what the equations give; effective: the requirement (⚑: an override, its "
        "reason in the sheet); design: the value of the check that judges the design against it (linked); "
        "measured: the bench evidence; margin: of the measured value where there is one, else of the design.</p>"
    )
    findings = []
    for a in s.actuators:
        for c in a.checks:
            word = check_state(c, s.strict)
            if word in ("fail", "warn"):
                findings.append(
                    f"<li>{_status(word)} <a href='#{_id('check', a.axle, c.id)}'><code>{_e(a.axle)}.{_e(c.id)}</code>"
                    f"</a>: {_e(c.detail)}</li>"
                )
    if ch is not None:
        for row in ch.rows:
            if row.fails(ch.strict):
                findings.append(
                    f"<li>{_status('fail')} bench, <code>{_e(row.actuator)}.{_e(row.requirement.id)}</code>: "
                    f"measured {_q(row.measured, row.requirement.unit)} against {_requirement_text(row.requirement)}"
                    "</li>"
                )
    if findings:
        out.append("<h3>Checks that fail or warn</h3><ul class='findings'>" + "".join(findings) + "</ul>")
    else:
        out.append("<p>Every check passes; no warning.</p>")
    hints = hints_html(s)
    if hints:
        out.append(hints)
    if r.fleet is not None:
        out.append(f"<p class='small'>Fleet statistics: {_fleet_line(r)}</p>")
    out.append("</section>")
    return "\n".join(out)


def hints_html(sheet) -> str:
    """The hints of the failing or marginal checks: each searched input's passing range."""
    from asc_sizing.output.wording.hints import hint_text

    items = []
    for a in sheet.actuators:
        for h in a.extra.get("hints", ()):
            items.append(f"<li><code>{_e(a.axle)}.{_e(h['check'])}</code>: {_e(hint_text(h))}</li>")
    if not items:
        return ""
    return "<h3>Hints: one input at a time, the others held</h3><ul class='findings'>" + "".join(items) + "</ul>"


def sheet_section(r: ReportInputs, lines: _Lines) -> str:
    out = ["<section id='sheet'><h2>1. Requirement sheet</h2>"]
    out.append(
        "<p class='small'>Computed: what the equations give; effective: the requirement (an override's value "
        "when the spec sets one, with its reason). Every row names its equations and inputs.</p>"
    )
    for a in r.sheet.actuators:
        out.append(f"<h3>{_e(a.axle.capitalize())} actuator</h3>")
        out.append(
            "<table><tr><th>Requirement</th><th>Kind</th><th class='num'>Computed</th><th class='num'>Effective</th>"
            "<th>Condition</th><th>Equations and inputs</th></tr>"
        )
        for q in a.requirements:
            ov = ""
            if q.override_reason:
                ov = f"<div class='small'><b>Override:</b> {_e(q.override_reason)}</div>"
            ins = ", ".join(lines.link(f) for f in q.basis.get("inputs", []))
            at = _basis_html(q.basis)
            out.append(
                f"<tr id='{_id('req', a.axle, q.id)}'><td>{_e(q.label)}</td><td>{_e(q.kind)}</td>"
                f"<td class='num'>{_q(q.computed, q.unit)}</td><td class='num'>{_requirement_text(q)}</td>"
                f"<td>{_e(q.condition_text)}</td>"
                f"<td>{_e(q.source)}{at}<div class='small'>inputs: {ins}</div>{ov}</td></tr>"
            )
        out.append("</table>")
    out.append("</section>")
    return "\n".join(out)


BASIS_TERMS = {  # requirement basis key -> (symbol, unit)
    "beta": ("β", "-"),
    "a_y": ("a_y", "m/s^2"),
    "roll_angle_deg": ("roll angle φ", "deg"),
    "jerk": ("jerk", "m/s^3"),
    "m_a_normal_use": ("m_a at normal use", "N*m"),
}


def _basis_html(basis: dict) -> str:
    """The numbers a requirement row was computed at (its basis), e.g. β, a_y and the roll angle."""
    parts = []
    for key, value in basis.items():
        if key == "inputs" or not isinstance(value, (int, float)):
            continue
        sym, unit = BASIS_TERMS.get(key, (key, "-"))
        parts.append(f"{_e(sym)} = {_q(value, unit)}")
    return f"<div class='small'>at: {'; '.join(parts)}</div>" if parts else ""


def _terms_html(c) -> str:
    """The structured content of a check: its relation and every term with value and unit."""
    parts = []
    if c.expression:
        parts.append(f"<div><code>{_e(c.expression)}</code></div>")
    if c.terms:
        parts.append(
            "<div class='small'>"
            + "; ".join(f"<code>{_e(t.sym)}</code> = {_q(t.value, t.unit)}" for t in c.terms)
            + "</div>"
        )
    parts.extend(f"<div class='small'>{_e(note)}</div>" for note in c.notes)
    return "".join(parts)


def checks_section(r: ReportInputs) -> str:
    from asc_sizing.checks.registry import check_def

    out = ["<section id='checks'><h2>2. Checks</h2>"]
    out.append(
        "<p class='small'>Required checks decide the verdict, warnings decide it under --strict, info checks "
        "report a figure. Margin: how far the value is on the good side of the limit. Each check shows its "
        "equation, its relation in the paper's symbols and the numbers of every term.</p>"
    )
    for a in r.sheet.actuators:
        out.append(f"<h3>{_e(a.axle.capitalize())} actuator</h3>")
        out.append(
            "<table class='checks'><tr><th>Check</th><th>State</th><th class='num'>Value and limit</th>"
            "<th class='num'>Margin</th><th>Equation, terms and numbers</th></tr>"
        )
        for c in a.checks:
            title = check_def(c.id).title
            op = {">=": "≥", "<=": "≤", "within": "within"}.get(c.op, c.op)
            judged = _q(c.value, c.unit) + (f" {_e(op)} {_q(c.limit, c.unit)}" if c.limit is not None else "")
            out.append(
                f"<tr id='{_id('check', a.axle, c.id)}'><td>{_e(title)}<div class='small'><code>{_e(c.id)}</code>"
                f"</div></td><td>{_status(check_state(c, r.sheet.strict))}<div class='small'>{_e(c.level)}</div></td>"
                f"<td class='num'>{judged}</td><td class='num'>{_margin_cell(check_margin(c), c.limit, c.unit)}</td>"
                f"<td>{('<b>' + _e(c.eq) + '</b>') if c.eq else ''}{_terms_html(c)}"
                f"<div class='small'>{_e(c.detail)}</div></td></tr>"
            )
        out.append("</table>")
    out.append("</section>")
    return "\n".join(out)


def bench_section(r: ReportInputs) -> str:
    if r.check is None:
        return (
            "<section id='bench'><h2>3. Bench verdict</h2><p>No bench data was given "
            "(<code>--bench FILE</code> adds the verdict, the evidence and the overlays).</p></section>"
        )
    ch = r.check
    out = [
        "<section id='bench'><h2>3. Bench verdict</h2>",
        f"<p>Verdict: <span class='{_e(ch.verdict)}'>{_e(ch.verdict.upper())}</span>; files: "
        + ", ".join(f"<code>{_b(f)}</code>" for f in ch.bench_files)
        + "</p>",
        "<table><tr><th>Actuator</th><th>Requirement</th><th class='num'>Effective</th><th class='num'>Measured</th>"
        "<th class='num'>Margin</th><th>State</th><th>Evidence</th></tr>",
    ]
    for row in ch.rows:
        q = row.requirement
        ev = (
            "<br>".join(f"{_b(e.measurement.source)}: {_status(e.status)} {_b(e.detail)}" for e in row.evidence)
            or "no evidence"
        )
        out.append(
            f"<tr><td>{_e(row.actuator)}</td><td>{_e(q.label)}</td>"
            f"<td class='num'>{_requirement_text(q)}</td>"
            f"<td class='num'>{_q(row.measured, q.unit)}</td>"
            f"<td class='num'>{_margin_cell(row.margin, q.value, q.unit)}</td>"
            f"<td>{_status(row.status)}</td><td class='small'>{ev}</td></tr>"
        )
    out.append("</table>")
    for ident in ch.identification or ():
        out.append(f"<h3>Identified parameters, {_e(ident.actuator)} actuator</h3>")
        out.append(
            "<table><tr><th>Parameter</th><th class='num'>Value</th><th class='num'>± se</th><th class='num'>Spec</th>"
            "<th>Method, source</th></tr>"
        )
        for v in ident.values:
            out.append(
                f"<tr><td>{_e(v.name)}</td><td class='num'>{_q(v.value, v.unit)}</td>"
                f"<td class='num'>{_q(v.se, v.unit)}</td><td class='num'>{_q(v.spec, v.unit)}</td>"
                f"<td class='small'>{_b(v.method)}; {_b(v.source)}</td></tr>"
            )
        out.append("</table>")
        if ident.comparisons:
            out.append(
                "<table><tr><th>Record</th><th>Figure</th><th class='num'>Measured</th>"
                "<th class='num'>Model (spec)</th><th class='num'>Model (identified)</th>"
                "<th class='num'>RMS torque error, spec / identified</th></tr>"
            )
            for c in ident.comparisons:
                rms = "–" if c.rms_spec is None else f"{_q(c.rms_spec, 'N*m', 3)} / {_q(c.rms_fit, 'N*m', 3)}"
                out.append(
                    f"<tr><td class='small'>{_b(c.source)}</td><td>{_e(c.figure)}</td>"
                    f"<td class='num'>{_q(c.measured, c.unit)}</td><td class='num'>{_q(c.model_spec, c.unit)}</td>"
                    f"<td class='num'>{_q(c.model_fit, c.unit)}</td><td class='num'>{rms}</td></tr>"
                )
            out.append("</table>")
    out.append("</section>")
    return "\n".join(out)


def _fleet_line(r: ReportInputs) -> str:
    f = r.fleet
    if f.result is None:
        return f"{_b(f.source)}: {_b(f.note)}"
    u = f.result
    t = r.cfg.targets
    return (
        f"{_b(f.source)}: {u.trips:d} trips, {_q(u.distance_used / 1000, '', 4)} km used; normal use "
        f"p{u.params.normal_use_quantile:g} of |a_y| = {_q(u.normal_use_lateral_acceleration, 'm/s^2')} (spec "
        f"{_q(t.normal_use_lateral_acceleration, 'm/s^2')}); design steering rate p{u.params.design_quantile:g} = "
        f"{_q(u.design_steering_rate, 'deg/s')} (spec {_q(t.design_steering_rate * DEG_PER_RAD, 'deg/s')})"
    )


def fleet_section(r: ReportInputs, number: int) -> str:
    if r.fleet is None:
        return ""
    out = [f"<section id='fleet'><h2>{number:d}. Fleet statistics</h2><p>{_fleet_line(r)}</p>"]
    u = r.fleet.result
    if u is not None:
        j = u.jerk_relation
        out.append(
            "<table><tr><th>Quantity</th><th class='num'>Mean</th><th class='num'>SD</th><th class='num'>p99</th>"
            "<th class='num'>p99.9</th><th class='num'>Max.</th></tr>"
        )
        for name, d in (("|lateral acceleration|", u.lateral_acceleration), ("|steering rate|", u.steering_rate)):
            q = d.quantiles
            out.append(
                f"<tr><td>{_e(name)}</td><td class='num'>{_q(d.mean, d.unit)}</td>"
                f"<td class='num'>{_q(d.sd, d.unit)}</td>"
                f"<td class='num'>{_q(q.get('p99'), d.unit)}</td><td class='num'>{_q(q.get('p99_9'), d.unit)}</td>"
                f"<td class='num'>{_q(d.max, d.unit)}</td></tr>"
            )
        out.append("</table>")
        if math.isfinite(j.slope):
            out.append(
                f"<p>Jerk relation (Fig. 10, {j.events:d} steering events): "
                f"{_q(j.at_design_steering_rate, 'm/s^3')} at "
                f"{_q(j.design_steering_rate, 'deg/s')}.</p>"
            )
    out.append("</section>")
    return "\n".join(out)


def _svg_inline(data: bytes, name: str) -> str:
    """A matplotlib SVG for inlining: the XML prologue dropped, the fixed size replaced by the
    viewBox (the figure takes the column's width) and every element id (and every reference to
    one) prefixed with the slug of the figure's ``name``, so that the ids of several figures on
    one page stay unique and no name can put markup into the page."""
    prefix = slug(name)
    text = data.decode("utf-8")
    text = text[text.index("<svg") :]
    head_end = text.index(">")
    head = re.sub(r'\s(width|height)="[^"]*"', "", text[:head_end])
    text = head + text[head_end:]
    text = re.sub(r'\bid="([^"]+)"', lambda m: f'id="{prefix}-{m.group(1)}"', text)
    text = re.sub(r"url\(#([^)]+)\)", lambda m: f"url(#{prefix}-{m.group(1)})", text)
    return re.sub(r'href="#([^"]+)"', lambda m: f'href="#{prefix}-{m.group(1)}"', text)


def figures_section(figs, number: int = 4) -> str:
    """``figs``: :class:`~asc_sizing.output.figures.EncodedFigure` objects holding SVG."""
    out = [f"<section id='figures'><h2>{number:d}. Figures</h2>"]
    for k, item in enumerate(figs, start=1):
        out.append(
            f"<figure id='{_id('fig', item.name)}' data-figure='{_e(item.name)}'>{_svg_inline(item.data, item.name)}"
            f"<figcaption><b>Figure {k:d} ({_e(item.paper)}).</b> {_e(item.caption)}</figcaption></figure>"
        )
    out.append("</section>")
    return "\n".join(out)


def assumptions_section(r: ReportInputs, number: int) -> str:
    from asc_sizing.output.html.assumptions import model_assumptions

    items = "".join(f"<li>{_e(a)}</li>" for a in model_assumptions(r.cfg))
    return f"<section id='assumptions'><h2>{number:d}. Model assumptions</h2><ul>{items}</ul></section>"


def _section_of(field: str) -> tuple[str, str]:
    """``(section path, leaf)`` of a dotted field: ``actuators.front.gear``, ``ratio``."""
    head, _, leaf = field.rpartition(".")
    return head, leaf


def _input_rows(items, kinds) -> list[str]:
    out = []
    section = None
    for i in items:
        head, leaf = _section_of(i.field)
        if head != section:
            section = head
            out.append(f"<tr class='section'><td colspan='5'><code>{_e(head or '(top level)')}</code></td></tr>")
        kind, desc = kinds.get(i.field, ("", ""))
        unit = kind[kind.index("[") + 1 : -1] if kind.startswith("quantity [") else ""
        cls = " ".join(c for c, on in (("assumed", i.assumed), ("default", i.default)) if on)
        number = isinstance(i.value, float)
        if i.value is None:
            val = "not set (derived)"
        elif number:
            val = _q(*display(i.value, unit, i.field), 4)
        else:
            val = _value_text(i.value)
        where = "default" if i.line is None else (f"{_e(i.file)}:{i.line:d}" if i.file else f"{i.line:d}")
        out.append(
            f"<tr id='{_field_anchor(i.field)}' class='{_e(cls)}'><td class='field'><code>{_e(leaf)}</code></td>"
            f"<td class='num'>{where}</td><td><code>{_e(i.written)}</code></td>"
            f"<td{' class=num' if number else ''}>{val}</td>"
            f"<td class='small'>{_e(i.comment or desc)}</td></tr>"
        )
    return out


def _value_text(value) -> str:
    """A non-numeric spec value for reading: a list as ``a, b, c``, a list of sections one per
    line (``name: urban, share: 0.25, ...``), anything else as text; escaped."""
    if isinstance(value, (list, tuple)):
        if value and all(isinstance(v, dict) for v in value):
            return "<br>".join(_e(", ".join(f"{k}: {_scalar(x)}" for k, x in v.items())) for v in value)
        return _e(", ".join(_scalar(v) for v in value))
    if isinstance(value, dict):
        return _e(", ".join(f"{k}: {_scalar(x)}" for k, x in value.items())) or "–"
    return _e(value)


def _scalar(v) -> str:
    return eng(v) if isinstance(v, float) else str(v)


INPUTS_HEAD = (
    "<table class='inputs'><tr><th>Field</th><th class='num'>Line</th><th>As written</th><th class='num'>Value</th>"
    "<th>Comment / meaning</th></tr>"
)


def inputs_appendix(r: ReportInputs) -> str:
    from asc_sizing.schema.models import Config
    from asc_sizing.schema.reference_doc import rows

    kinds = {p: (k, d) for p, k, _, d in rows(Config)}
    given = [i for i in r.inputs if not i.default]
    defaults = [i for i in r.inputs if i.default]
    n_assumed = sum(i.assumed for i in given)
    where = f"<code>{_b(r.path)}</code>"
    out = [
        "<section id='inputs'><h2>Appendix A. Inputs</h2>",
        f"<p class='small'>The {len(given)} values {where} sets, with their lines and as written; "
        f"{n_assumed:d} of them are marked ASSUMED in the spec's comments. Values are shown in SI, angles in "
        "degrees and the "
        f"actuator stiffness in N·m/deg. The {len(defaults)} fields the spec leaves out take their defaults "
        "(below, behind the toggle; the config reference in the README explains each).</p>",
        INPUTS_HEAD,
        *_input_rows(given, kinds),
        "</table>",
        f"<details id='defaults'><summary>{len(defaults)} defaults the spec does not set</summary>",
        INPUTS_HEAD,
        *_input_rows(defaults, kinds),
        "</table></details></section>",
    ]
    return "\n".join(out)


def reproduction_appendix(r: ReportInputs) -> str:
    from asc_sizing.output.html.assumptions import reproduction_html

    other = (
        ""
        if r.path.endswith("reference.yaml")
        else "This spec is not the reference vehicle: the table documents the method, not this design."
    )
    return (
        "<section id='reproduction'><h2>Appendix B. Paper reproduction</h2>"
        "<p class='small'>The paper's quoted numbers against what the printed equations give for the paper's "
        "reference vehicle (<code>configs/reference.yaml</code>), and why they differ where they do. "
        f"{other}</p>{reproduction_html()}</section>"
    )


def render(r: ReportInputs, figs, command: str, date: str) -> str:
    """The whole page of the report inputs ``r`` with its encoded SVG figures ``figs``, the
    command that made it and the date."""
    fleet_no = 5
    assumptions_no = 6 if r.fleet is not None else 5
    nav = [
        ("summary", "Summary"),
        ("sheet", "1 Sheet"),
        ("checks", "2 Checks"),
        ("bench", "3 Bench"),
        ("figures", "4 Figures"),
    ]
    if r.fleet is not None:
        nav.append(("fleet", f"{fleet_no} Fleet"))
    nav += [("assumptions", f"{assumptions_no} Assumptions"), ("inputs", "A Inputs"), ("reproduction", "B Paper")]
    body = "\n".join(
        (
            header(r, command, date),
            "<nav>" + " · ".join(f"<a href='#{_e(k)}'>{_e(t)}</a>" for k, t in nav) + "</nav>",
            summary_section(r),
            sheet_section(r, _Lines(r.inputs)),
            checks_section(r),
            bench_section(r),
            figures_section(figs),
            fleet_section(r, fleet_no),
            assumptions_section(r, assumptions_no),
            inputs_appendix(r),
            reproduction_appendix(r),
        )
    )
    title = f"asc-sizing report: {r.path}"
    return (
        "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
        "<meta name='viewport' content='width=device-width, initial-scale=1'>"
        "<meta http-equiv='Content-Security-Policy' content=\"default-src 'none'; style-src 'unsafe-inline'; "
        'img-src data:">'
        f"<title>{_e(title)}</title><style>{CSS}</style></head>\n<body>\n{body}\n</body></html>\n"
    )
