"""matplotlib set-up, the stamp every figure carries, and atomic saving as PNG, SVG or PDF.

matplotlib is the optional ``plot`` extra: it is imported here, on the first figure, never on the
path of a command that draws nothing.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

FORMATS = ("png", "svg", "pdf")
DPI = 150.0  # [dots per inch] of PNG files and of rasterized parts; --dpi 300 for print


class PlotError(Exception):
    """A figure cannot be made or written (matplotlib missing, unknown format, unwritable file)."""


@dataclass(frozen=True)
class Stamp:
    """What a figure shows: spec name, the first 8 hex digits of its sha256, axle, tool version."""

    spec: str
    sha256: str
    axle: str
    version: str

    @classmethod
    def of(cls, config_path: str, raw: bytes, axle: str) -> Stamp:
        from asc_sizing import __version__

        return cls(Path(config_path).name, hashlib.sha256(raw).hexdigest(), axle, __version__)

    def for_axle(self, axle: str) -> Stamp:
        return Stamp(self.spec, self.sha256, axle, self.version)

    @property
    def text(self) -> str:
        return f"{self.spec} · sha256 {self.sha256[:8]} · {self.axle} · asc-sizing {self.version}"


def agg_pyplot(
    missing: str = "figures need matplotlib, the plot extra: pip install -e '.[plot]' in a clone",
):
    """``matplotlib.pyplot`` on the Agg backend (no display); :class:`PlotError` with the message
    ``missing`` when matplotlib is not installed."""
    try:
        import matplotlib
    except ImportError:
        raise PlotError(missing) from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def pyplot():
    """``matplotlib.pyplot`` on the Agg backend with the project's rc settings; PlotError when
    matplotlib is not installed."""
    plt = agg_pyplot()
    import matplotlib

    rc = matplotlib.rcParams
    rc["svg.fonttype"] = "none"  # SVG text stays text: searchable and editable
    rc["svg.hashsalt"] = "asc-sizing"  # stable element ids
    rc["pdf.fonttype"] = 42  # TrueType in PDF, text selectable
    rc["axes.grid"] = True
    rc["grid.alpha"] = 0.3
    rc["legend.fontsize"] = 8
    rc["axes.titlesize"] = 10
    rc["font.size"] = 9
    return plt


MARGINS = (0.75, 0.22, 0.62, 0.38)  # left, right, bottom, top [in]: room for labels, title and stamp


LEGEND_ROW = 0.19  # [in] height of one row of a legend below the axes
STAMP_ROOM = 0.16  # [in] kept free above the bottom edge for the stamp


def new_figure(
    stamp: Stamp,
    ncols: int = 1,
    nrows: int = 1,
    figsize=(7.0, 4.2),
    parent=None,
    legend_rows: int = 0,
    suptitle: bool = False,
    **kw,
):
    """A figure (or, with ``parent``, a subfigure of it) with its axes and the stamp in the lower
    right corner. ``figsize`` [in] applies to a new figure only; ``legend_rows`` rows of room are
    kept below the axes for :func:`legend_below`; ``suptitle`` keeps a row above the axes' titles
    for the figure's title.

    The margins are fixed (:data:`MARGINS`) rather than computed by a layout engine: a
    constrained layout draws every figure twice and doubled the time of ``asc report``.
    """
    extra = legend_rows * LEGEND_ROW + (0.08 if legend_rows else 0.0)
    if parent is None:
        fig = pyplot().figure(figsize=figsize)
        width, height = figsize
    else:
        fig = parent
        bbox = parent.bbox
        width, height = bbox.width / parent.dpi, bbox.height / parent.dpi
    left, right, bottom, top = MARGINS
    bottom += extra
    top += 0.28 if suptitle else 0.0
    fig.subplots_adjust(
        left=left / width,
        right=1.0 - right / width,
        bottom=bottom / height,
        top=1.0 - top / height,
        wspace=0.9 / (width / ncols),
        hspace=0.9 / (height / nrows) if not kw.get("sharex") else 0.35 / (height / nrows),
    )
    axes = fig.subplots(nrows, ncols, squeeze=False, **kw)
    fig.text(0.995, 0.005, stamp.text, ha="right", va="bottom", fontsize=6.5, color="0.35", gid="stamp")
    return fig, axes


def legend_below_axes(fig, ax, ncol: int = 1, **kw):
    """The legend of ``ax`` under it, in the room :func:`new_figure` kept below the axes
    (``legend_rows``), clear of the data, the axis labels and the stamp."""
    height = fig.bbox.height / fig.dpi
    pos = ax.get_position()
    return ax.legend(
        loc="lower center",
        bbox_to_anchor=(pos.x0 + pos.width / 2, STAMP_ROOM / height),
        bbox_transform=fig.transSubfigure,
        ncol=ncol,
        frameon=False,
        borderaxespad=0.0,
        **kw,
    )


def legend_below(fig, handles, labels, ncol: int = 1, **kw):
    """The legend of ``fig`` in the room :func:`new_figure` kept below its axes (``legend_rows``),
    clear of the data, the axis labels and the stamp."""
    height = fig.bbox.height / fig.dpi
    return fig.legend(
        handles,
        labels,
        loc="lower center",
        bbox_to_anchor=(0.5, STAMP_ROOM / height),
        ncol=ncol,
        frameon=False,
        borderaxespad=0.0,
        **kw,
    )


def stacked_figure(items):
    """One figure holding ``items`` (objects with ``size`` [in] and ``draw(parent)``) one below
    the other, for a single ``--plot`` file of several figures."""
    width = max(it.size[0] for it in items)
    heights = [it.size[1] for it in items]
    fig = pyplot().figure(figsize=(width, sum(heights)))
    subs = fig.subfigures(len(items), 1, height_ratios=heights, squeeze=False)[:, 0]
    for it, sub in zip(items, subs):
        it.draw(sub)
    return fig


def format_of(path: Path) -> str:
    suffix = Path(path).suffix.lower().lstrip(".")
    if suffix not in FORMATS:
        raise PlotError(f"a figure file ends in .png, .svg or .pdf, got {str(path)!r}")
    return suffix


def figure_bytes(fig, fmt: str, salt: str = "asc-sizing", dpi: float = DPI) -> bytes:
    """The figure encoded as ``fmt`` (png, svg, pdf) at ``dpi``, without dates, so that output
    is stable. ``salt`` seeds the SVG element ids (give figures embedded in one page different
    salts)."""
    import io

    import matplotlib

    matplotlib.rcParams["svg.hashsalt"] = salt

    meta = {"png": {"Software": None}, "svg": {"Date": None}, "pdf": {"CreationDate": None, "ModDate": None}}[fmt]
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=dpi, metadata=meta)
    return buf.getvalue()


def save_figure(fig, path: Path, close: bool = True, dpi: float = DPI) -> None:
    """Write ``fig`` to ``path`` in the format of its extension at ``dpi``, atomically (temp
    file + rename); an existing file is untouched when writing fails."""
    path = Path(path)
    fmt = format_of(path)
    try:
        data = figure_bytes(fig, fmt, dpi=dpi)
    finally:
        if close:
            close_figure(fig)
    write_bytes(path, data)


def write_bytes(path: Path, data: bytes) -> None:
    """Write figure bytes to ``path`` through the output gate (:func:`asc_sizing.io.outputs.write`:
    atomic, mode kept, links written through, never over an input of the run)."""
    from asc_sizing.io.outputs import write

    write(path, data, "--plot")


def save_items(items, path: Path, dpi: float = DPI) -> None:
    """Write several figures into one file at ``dpi``: a page each in PDF, stacked on one page
    otherwise."""
    path = Path(path)
    fmt = format_of(path)
    if fmt == "pdf":
        import io

        from matplotlib.backends.backend_pdf import PdfPages

        buf = io.BytesIO()
        with PdfPages(buf, metadata={"CreationDate": None, "ModDate": None}) as pdf:
            for it in items:
                fig = it.draw()
                pdf.savefig(fig, dpi=dpi)
                close_figure(fig)
        write_bytes(path, buf.getvalue())
    else:
        save_figure(items[0].draw() if len(items) == 1 else stacked_figure(items), path, dpi=dpi)


def close_figure(fig) -> None:
    pyplot().close(fig)


# offsets [points] tried in turn by :func:`annotate_clear`: beside, above and below the point
NOTE_OFFSETS = (
    (10, -26),
    (10, 8),
    (-10, 8),
    (-10, -26),
    (14, -46),
    (-14, -46),
    (14, 24),
    (-14, 24),
    (30, -12),
    (-30, -12),
    (10, -66),
    (-10, -66),
    (10, 44),
    (-10, 44),
)


def _segments_cross(points, x0, y0, x1, y1) -> int:
    """How many segments of the polyline ``points`` (N, 2) [px] enter the box (Liang-Barsky)."""
    import numpy as np

    p = np.asarray(points, float)
    if p.shape[0] < 2:
        return int(np.sum((p[:, 0] > x0) & (p[:, 0] < x1) & (p[:, 1] > y0) & (p[:, 1] < y1))) if p.size else 0
    a, b = p[:-1], p[1:]
    ok = np.all(np.isfinite(a), axis=1) & np.all(np.isfinite(b), axis=1)
    a, d = a[ok], (b - a)[ok]
    t0, t1 = np.zeros(a.shape[0]), np.ones(a.shape[0])
    keep = np.ones(a.shape[0], bool)
    for pk, qk in (
        (-d[:, 0], a[:, 0] - x0),
        (d[:, 0], x1 - a[:, 0]),
        (-d[:, 1], a[:, 1] - y0),
        (d[:, 1], y1 - a[:, 1]),
    ):
        flat = pk == 0
        keep &= ~(flat & (qk < 0))
        with np.errstate(divide="ignore", invalid="ignore"):
            r = qk / pk
        t0 = np.where(~flat & (pk < 0), np.maximum(t0, r), t0)
        t1 = np.where(~flat & (pk > 0), np.minimum(t1, r), t1)
    return int(np.sum(keep & (t0 < t1)))


def annotate_clear(ax, text: str, xy, offsets=NOTE_OFFSETS, pad: float = 3.0, **kw):
    """``ax.annotate(text, xy)`` at the first offset of ``offsets`` [points] where the text's box
    (grown by ``pad`` px) stays inside the axes and meets no data line, marker, earlier text or
    legend of ``ax``; where none is clear, the offset with the fewest crossings.

    Call it once the axes' data and limits are final: it measures the drawn extents.
    """
    root = ax.get_figure(root=True)
    renderer = root.canvas.get_renderer()
    ax.get_xlim(), ax.get_ylim()  # settle the autoscaled limits before measuring
    frame = ax.get_window_extent(renderer)
    import numpy as np

    lines = []
    for line in ax.get_lines():
        if line.get_visible() and len(line.get_xdata()):
            px = line.get_transform().transform(np.column_stack([line.get_xdata(), line.get_ydata()]).astype(float))
            r = line.get_markersize() * root.dpi / 72.0 / 2.0 if line.get_marker() not in (None, "None", "") else 0.0
            lines.append((px, line.get_linestyle() not in ("None", "", " ", "none"), r))
    others = [t.get_window_extent(renderer) for t in ax.texts]
    leg = ax.get_legend()
    if leg is not None:
        others.append(leg.get_window_extent(renderer))
    best, best_score = None, None
    for off in offsets:
        note = ax.annotate(text, xy, textcoords="offset points", xytext=off, **kw)
        bb = note.get_window_extent(renderer)
        x0, y0, x1, y1 = bb.x0 - pad, bb.y0 - pad, bb.x1 + pad, bb.y1 + pad
        score = 0 if (x0 >= frame.x0 and x1 <= frame.x1 and y0 >= frame.y0 and y1 <= frame.y1) else 100
        for px, drawn, r in lines:
            if drawn:
                score += _segments_cross(px, x0, y0, x1, y1)
            if r:
                inside = (px[:, 0] > x0 - r) & (px[:, 0] < x1 + r) & (px[:, 1] > y0 - r) & (px[:, 1] < y1 + r)
                score += int(inside.sum())
        for o in others:
            if min(x1, o.x1) > max(x0, o.x0) and min(y1, o.y1) > max(y0, o.y0):
                score += 10
        if score == 0:
            return note
        note.remove()
        if best_score is None or score < best_score:
            best, best_score = off, score
    return ax.annotate(text, xy, textcoords="offset points", xytext=best, **kw)
