"""Draw every figure of a report as SVG and assemble the HTML page."""

from __future__ import annotations

from asc_sizing.report.build import ReportInputs


def report_html(r: ReportInputs, command: str, date: str) -> str:
    from asc_sizing.figures._backend import close_figure, figure_bytes
    from asc_sizing.report.html import render_report

    figs = []
    for item in r.figure_items():
        fig = item.draw()
        figs.append((item, figure_bytes(fig, "svg", salt=item.name)))
        close_figure(fig)
    return render_report(r, figs, command, date)
