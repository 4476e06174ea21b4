"""Draw every figure of a report as SVG and assemble the HTML page."""

from __future__ import annotations

from asc_sizing.report.build import ReportInputs


def report_html(r: ReportInputs, command: str, date: str) -> str:
    from asc_sizing.figures.collect import encode_figures
    from asc_sizing.report.html import render_report

    return render_report(r, encode_figures(r.figure_groups(), "svg"), command, date)
