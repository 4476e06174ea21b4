"""Whether a drawn matplotlib figure is readable: no text crosses another text, a legend, a data
line or a data marker. Measured on the renderer's own extents (``get_window_extent``), in
display pixels, after drawing the figure with the Agg backend.

Used by ``tests/test_figure_layout.py``; independent of the package's figure code.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

PAD = 1.0  # [px] boxes are shrunk by this much before testing, so touching is not crossing
RING = 1.4  # an open marker shows another inside it when its radius is this many times larger


@dataclass(frozen=True)
class Box:
    """A drawn element: what it is and its extent in display pixels ``(x0, y0, x1, y1)``."""

    what: str
    x0: float
    y0: float
    x1: float
    y1: float
    axes: object = None  # the axes whose data area holds it (None: outside any)

    def overlaps(self, other: Box, pad: float = PAD) -> bool:
        return (
            min(self.x1, other.x1) - max(self.x0, other.x0) > 2 * pad
            and min(self.y1, other.y1) - max(self.y0, other.y0) > 2 * pad
        )


def _box(what: str, bb, axes=None) -> Box:
    return Box(what, float(bb.x0), float(bb.y0), float(bb.x1), float(bb.y1), axes)


def _visible(artist) -> bool:
    while artist is not None:
        if not artist.get_visible():
            return False
        artist = getattr(artist, "axes", None) if artist is not getattr(artist, "axes", None) else None
    return True


def _tick_labels(axis):
    """``(label, drawn)`` for every tick label of ``axis``; drawn: its tick lies inside the view
    limits (matplotlib draws no other)."""
    lo, hi = sorted(axis.get_view_interval())
    span = (hi - lo) or 1.0
    out = []
    for tick in [*axis.get_major_ticks(), *axis.get_minor_ticks()]:
        loc = tick.get_loc()
        drawn = loc is not None and lo - 1e-9 * span <= loc <= hi + 1e-9 * span
        for label in (tick.label1, tick.label2):
            out.append((label, drawn and label.get_visible() and bool(label.get_text().strip())))
    return out


def texts(fig, renderer) -> list[Box]:
    """Every visible, non-empty text of ``fig``: titles, axis and tick labels, annotations,
    legend entries, figure texts (the stamp)."""
    from matplotlib.legend import Legend
    from matplotlib.text import Text

    boxes = []
    legend_texts = set()
    for leg in fig.findobj(Legend):
        for t in [*leg.get_texts(), leg.get_title()]:
            legend_texts.add(id(t))
    ticks = set()
    for ax in fig.get_axes():
        if not ax.get_visible():
            continue
        for axis in (ax.xaxis, ax.yaxis):
            for label, drawn in _tick_labels(axis):
                ticks.add(id(label))
                if drawn:
                    boxes.append(_box(f"tick label {label.get_text()!r}", label.get_window_extent(renderer)))
    for t in fig.findobj(Text):
        if id(t) in ticks or not t.get_text().strip() or not _visible(t):
            continue
        kind = "legend entry" if id(t) in legend_texts else "text"
        inside = t.axes if (t.axes is not None and t in t.axes.texts) else None
        boxes.append(_box(f"{kind} {t.get_text()!r}", t.get_window_extent(renderer), inside))
    return boxes


def legends(fig, renderer) -> list[Box]:
    from matplotlib.legend import Legend

    out = []
    for leg in fig.findobj(Legend):
        if leg.get_visible():
            out.append(_box("legend", leg.get_window_extent(renderer), leg.axes))
    return out


def _clip_segments(p: np.ndarray, box: Box) -> bool:
    """Whether any segment of the polyline ``p`` (N, 2) [px] enters ``box`` (Liang-Barsky)."""
    if p.shape[0] == 0:
        return False
    x0, y0, x1, y1 = box.x0 + PAD, box.y0 + PAD, box.x1 - PAD, box.y1 - PAD
    if p.shape[0] == 1:
        x, y = p[0]
        return x0 < x < x1 and y0 < y < y1
    a, b = p[:-1], p[1:]
    ok = np.all(np.isfinite(a), axis=1) & np.all(np.isfinite(b), axis=1)
    a, b = a[ok], b[ok]
    d = b - a
    t0 = np.zeros(a.shape[0])
    t1 = np.ones(a.shape[0])
    keep = np.ones(a.shape[0], bool)
    for pk, qk in (
        (-d[:, 0], a[:, 0] - x0),
        (d[:, 0], x1 - a[:, 0]),
        (-d[:, 1], a[:, 1] - y0),
        (d[:, 1], y1 - a[:, 1]),
    ):
        parallel = pk == 0
        keep &= ~(parallel & (qk < 0))
        with np.errstate(divide="ignore", invalid="ignore"):
            r = qk / pk
        t0 = np.where(~parallel & (pk < 0), np.maximum(t0, r), t0)
        t1 = np.where(~parallel & (pk > 0), np.minimum(t1, r), t1)
    return bool(np.any(keep & (t0 < t1)))


def data_lines(fig, renderer) -> list[tuple[str, object, np.ndarray, float]]:
    """``(label, axes, points [px], marker radius [px], has a line, open marker)`` of every visible
    data line."""
    out = []
    for ax in fig.get_axes():
        for line in ax.get_lines():
            if not line.get_visible():
                continue
            xy = np.asarray(line.get_xydata(), float)
            if xy.size == 0:
                continue
            px = line.get_transform().transform(xy)
            marker = line.get_marker() not in (None, "None", "", " ")
            ls = line.get_linestyle() not in ("None", "", " ", "none")
            radius = line.get_markersize() * fig.dpi / 72.0 / 2.0 if marker else 0.0
            open_ = marker and str(line.get_markerfacecolor()).lower() == "none"
            out.append((line.get_label(), ax, px, radius, ls, open_))
    return out


def _within(box: Box, ax, renderer) -> Box | None:
    """``box`` cut to the data area of ``ax`` (None when they do not meet)."""
    bb = ax.get_window_extent(renderer)
    x0, y0, x1, y1 = max(box.x0, bb.x0), max(box.y0, bb.y0), min(box.x1, bb.x1), min(box.y1, bb.y1)
    if x1 <= x0 or y1 <= y0:
        return None
    return Box(box.what, x0, y0, x1, y1, ax)


def layout_problems(fig) -> list[str]:
    """What crosses what in ``fig`` (empty when it is readable): text on text, text on a legend,
    a data line or marker through a text or a legend inside an axes, a figure-level legend or
    text over an axes."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    boxes = texts(fig, renderer)
    legs = legends(fig, renderer)
    problems = []
    for i, a in enumerate(boxes):
        for b in boxes[i + 1 :]:
            if a.overlaps(b):
                problems.append(f"{a.what} overlaps {b.what}")
    for leg in legs:
        for t in boxes:
            if t.what.startswith("legend entry"):
                continue
            if leg.overlaps(t):
                problems.append(f"legend overlaps {t.what}")
    axes_boxes = [_box("axes", ax.get_window_extent(renderer), ax) for ax in fig.get_axes() if ax.get_visible()]
    for leg in legs:
        if leg.axes is None:
            for ab in axes_boxes:
                if leg.overlaps(ab):
                    problems.append("a figure legend covers an axes")
    lines = data_lines(fig, renderer)
    # a marker hides another when they overlap, unless one is an open ring clearly around the other
    marks = [(label, ax, px, r, o) for label, ax, px, r, ls, o in lines if r > 0 and px.shape[0] <= 50]
    for i, (la, axa, pa, ra, oa) in enumerate(marks):
        for lb, axb, pb, rb, ob in marks[i + 1 :]:
            if axa is not axb:
                continue
            d = np.hypot(pa[:, None, 0] - pb[None, :, 0], pa[:, None, 1] - pb[None, :, 1])
            ringed = (oa & (ra >= RING * rb + d)) | (ob & (rb >= RING * ra + d))
            if np.any((d < 0.75 * (ra + rb)) & ~ringed):
                problems.append(f"marker of {la!r} hides a marker of {lb!r}")
    for label, ax, px, radius, ls, _ in lines:
        targets = [t for t in boxes if t.axes is ax] + [g for g in legs if g.axes is ax]
        for target in targets:
            cut = _within(target, ax, renderer)
            if cut is None:
                continue
            hit = ls and _clip_segments(px, cut)
            if not hit and radius > 0:
                grown = Box(cut.what, cut.x0 - radius, cut.y0 - radius, cut.x1 + radius, cut.y1 + radius)
                hit = bool(
                    np.any(
                        (px[:, 0] > grown.x0 + PAD)
                        & (px[:, 0] < grown.x1 - PAD)
                        & (px[:, 1] > grown.y0 + PAD)
                        & (px[:, 1] < grown.y1 - PAD)
                    )
                )
            if hit:
                problems.append(f"data line {label!r} crosses {target.what}")
    return problems
