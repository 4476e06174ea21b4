"""``asc report -o report.pdf``: the report's summary page and figure pages through matplotlib's
PDF backend (the ``plot`` extra, no system service). The HTML report is the complete one; the
PDF carries the header, the verdicts, the requirement rows, the check states and every figure
with its caption."""

from __future__ import annotations

import io
import textwrap

from asc_sizing.output.numbers import fmt
from asc_sizing.output.wording.sheet import check_state
from asc_sizing.report.inputs import ReportInputs

A4 = (8.27, 11.69)  # [in]


def _summary_page(r: ReportInputs, command: str, date: str):
    from asc_sizing import __version__
    from asc_sizing.output.figures._backend import pyplot

    fig = pyplot().figure(figsize=A4)
    lines = [
        ("Electric active stabilizer actuator: design report", 15, "bold"),
        (f"Spec {r.path}   sha256 {r.sha256}", 7, "normal"),
        (f"asc-sizing {__version__}   {date}   {command}", 7, "normal"),
        (f"Sheet verdict: {r.sheet.verdict.upper()}", 12, "bold"),
    ]
    if r.check is not None:
        lines.append((f"Bench verdict: {r.check.verdict.upper()} ({len(r.check.bench_files)} file(s))", 11, "bold"))
    for a in r.sheet.actuators:
        lines.append((f"{a.axle.capitalize()} actuator: requirements", 10, "bold"))
        for q in a.requirements:
            comp = "-" if q.computed is None else fmt(q.computed)
            ov = "  (override)" if q.override_reason else ""
            lines.append(
                (
                    f"  {q.label}: computed {comp}, effective {fmt(q.value)} {q.unit.replace('*', '·')} "
                    f"{q.condition_text}{ov}",
                    8,
                    "normal",
                )
            )
        lines.append((f"{a.axle.capitalize()} actuator: checks", 10, "bold"))
        for c in a.checks:
            state = check_state(c, r.sheet.strict)
            text = textwrap.shorten(f"  [{state}] {c.id}: {c.detail}", 150)
            lines.append((text, 6.5, "normal"))
    y = 0.97
    for text, size, weight in lines:
        fig.text(0.06, y, text, fontsize=size, weight=weight, va="top", family="DejaVu Sans")
        y -= size / 72.0 / A4[1] * 1.55
    fig.text(
        0.06,
        0.02,
        "The HTML report holds the inputs with their spec lines, the terms of every check, "
        "the assumptions and the paper reproduction.",
        fontsize=7,
        color="0.4",
    )
    return fig


def _figure_page(item, number: int):
    from asc_sizing.output.figures._backend import pyplot

    fig = pyplot().figure(figsize=A4)
    w, h = item.size
    scale = min(0.9 * A4[0] / w, 0.8 * A4[1] / h)
    sub_h = h * scale / A4[1]
    top = 0.95
    sub = fig.add_subfigure(fig.add_gridspec(1, 1, left=0.05, right=0.95, top=top, bottom=top - sub_h)[0, 0])
    item.draw(sub)
    caption = textwrap.fill(f"Figure {number} ({item.paper}). {item.caption}", 110)
    fig.text(0.06, top - sub_h - 0.01, caption, fontsize=8, va="top")
    return fig


def render(r: ReportInputs, items, command: str, date: str, dpi: float | None = None) -> bytes:
    """The PDF of the report inputs ``r``: the summary page, then a page per figure item of
    ``items`` (:class:`~asc_sizing.output.figures.FigureItem`, in paper order); rasterized parts
    at ``dpi`` (default the figures' DPI)."""
    from matplotlib.backends.backend_pdf import PdfPages

    from asc_sizing.output.figures._backend import DPI, close_figure

    dpi = DPI if dpi is None else dpi

    buf = io.BytesIO()
    with PdfPages(buf, metadata={"CreationDate": None, "ModDate": None, "Title": f"asc-sizing report {r.path}"}) as pdf:
        fig = _summary_page(r, command, date)
        pdf.savefig(fig)
        close_figure(fig)
        for k, item in enumerate(items, start=1):
            fig = _figure_page(item, k)
            pdf.savefig(fig, dpi=dpi)
            close_figure(fig)
    return buf.getvalue()
