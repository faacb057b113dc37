"""Point labels that cover no other text, no marker and as little of the drawing as possible.

:func:`queue_labels` records labels for an axes; :func:`settle` fixes the figure's layout
once (the layout engine is run and switched off, so saving does not move the axes again) and
then places every queued label with :func:`place_clear_labels`. Each label is tried on
twelve sides of its point at six distances (the farther ones with a leader line), and the
position with the least cost is kept:

- forbidden (cost 1000 each): overlapping a label placed before, any other text of the axes
  that is already drawn (a note, a box, an in-axes legend), a marker to avoid, or leaving
  the axes;
- soft (cost 3 per covered pixel of curve): covering the sampled curves given (trajectories,
  circles) with the label or crossing them with its leader line, so a label sits in empty
  space when there is some;
- ambiguous (cost 60): a label without leader line that is nearer to another marker than
  to its own point, so it could be read as that marker's;
- a small cost for distance and for turning away from the preferred side.

Sizes are in display pixels of the figure's canvas; nothing of the drawn results is
recomputed (the curves passed in are the drawn ones).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np
from matplotlib.text import Text
from matplotlib.transforms import Bbox

from paper_figures.style import fs

__all__ = ["place_clear_labels", "queue_labels", "settle", "text_extents"]

SIDES = 12  # directions tried around a point
RINGS = (1.0, 1.7, 2.5, 3.4, 4.5, 6.0)  # multiples of the offset; beyond the first, a leader
HARD = 1000.0  # cost of one forbidden overlap
PAD_PT = 2.5  # clearance (points) kept between a label and other texts or labels
MARK_PT = 3.0  # radius (points) of a marker's keep-out disk
LEADER_PT = 1.5  # a curve sample this close (points) to a leader line counts as crossed
RING_COST = 8.0  # cost of each step outwards
CURVE_COST = 3.0  # cost of each pixel of curve a label covers or its leader crosses
AMBIGUOUS = 60.0  # cost of a label (without leader) nearer another marker than its own

_PENDING = "_paper_figures_clear_labels"


def text_extents(ax, renderer, *, exclude: Iterable = ()) -> list[Bbox]:
    """Window extents (pixels) of the visible, non-empty texts drawn in ``ax``.

    Texts with a box (``bbox=``) count with their box, annotations without their leader
    line; the axes' own title and tick labels are outside the axes and not included. An
    in-axes legend counts as one box.
    """
    skip = {id(t) for t in exclude}
    out = []
    for t in ax.texts:
        if id(t) in skip or not t.get_visible() or not t.get_text():
            continue
        patch = t.get_bbox_patch()  # positioned by the last draw
        box = Text.get_window_extent(t, renderer)  # the text, not an annotation's leader
        if patch is not None:
            box = Bbox.union([box, patch.get_window_extent(renderer)])
        out.append(box)
    leg = ax.get_legend()
    if leg is not None and leg.get_visible():
        out.append(leg.get_window_extent(renderer))
    return out


def _box(anchor, size, dx, dy):
    """Bbox of a text of ``size`` (w, h) offset by (dx, dy) pixels from ``anchor``, aligned
    away from the point (left of it when dx < 0, ...)."""
    w, h = size
    x = anchor[0] + dx - (w if dx < -1 else (w / 2 if abs(dx) <= 1 else 0.0))
    y = anchor[1] + dy - (h if dy < -1 else (h / 2 if abs(dy) <= 1 else 0.0))
    return Bbox.from_bounds(x, y, w, h)


def _nearest_point(box, p):
    """The point of ``box`` nearest to ``p`` (pixels)."""
    return np.array([min(max(p[0], box.x0), box.x1), min(max(p[1], box.y0), box.y1)])


def _box_distance(box, pts) -> np.ndarray:
    """Distance (pixels) from each point of ``pts`` (n, 2) to ``box`` (0 inside)."""
    dx = np.maximum(np.maximum(box.x0 - pts[:, 0], pts[:, 0] - box.x1), 0.0)
    dy = np.maximum(np.maximum(box.y0 - pts[:, 1], pts[:, 1] - box.y1), 0.0)
    return np.hypot(dx, dy)


def _near_segment(cloud, a, b, tol) -> int:
    """How many points of ``cloud`` lie within ``tol`` of the segment a-b (pixels)."""
    ab = b - a
    den = float(ab @ ab)
    if den == 0.0:
        return 0
    t = np.clip((cloud - a) @ ab / den, 0.0, 1.0)
    d = cloud - (a + t[:, None] * ab)
    return int(np.sum(np.einsum("ij,ij->i", d, d) < tol * tol))


def _align(dx, dy):
    ha = "left" if dx > 1 else ("right" if dx < -1 else "center")
    va = "bottom" if dy > 1 else ("top" if dy < -1 else "center")
    return ha, va


def place_clear_labels(ax, items, *, avoid: Sequence = (), curves: Sequence = (),
                       dist: float = 7.0, fontsize: float | None = None) -> list:
    """Place labels next to points, clear of other texts, markers and (softly) curves.

    The figure's layout must be final (see :func:`settle`).

    Parameters
    ----------
    ax : Axes
        Its limits must be final.
    items : iterable of (xy, text, color, direction)
        Data point, label text, colour, and the preferred side (rad, screen angle).
    avoid : sequence of (x, y)
        Data points (markers) no label may cover.
    curves : sequence of array_like, shape (n, 2)
        Drawn curves (data coordinates) the labels should cover as little as possible.
    dist : float
        Offset of the nearest ring (points).
    fontsize : float, optional
        Points; default the style's note size (:func:`paper_figures.style.fs`).

    Returns
    -------
    list of Annotation
        The labels, in the order of ``items``.
    """
    fig = ax.figure
    fontsize = fs("note") if fontsize is None else fontsize
    renderer = fig.canvas.get_renderer()
    px = fig.dpi / 72.0
    pad = PAD_PT * px
    axbox = ax.get_window_extent(renderer)
    taken = [b.padded(pad) for b in text_extents(ax, renderer)]
    marks = np.array([ax.transData.transform(p) for p in avoid]).reshape(-1, 2)
    pts = [ax.transData.transform(np.asarray(c, float).reshape(-1, 2)) for c in curves]
    # one sample per covered pixel: the cost is the drawn length, whatever the sampling step
    cloud = np.unique(np.round(np.concatenate(pts)), axis=0) if pts else np.empty((0, 2))
    out = []
    for xy, text, color, direction in items:
        probe = ax.text(0, 0, text, fontsize=fontsize, transform=ax.transAxes)
        w, h = (probe.get_window_extent(renderer).width + 2 * px,
                probe.get_window_extent(renderer).height + 2 * px)
        probe.remove()
        anchor = ax.transData.transform(xy)
        others = marks[np.hypot(*(marks - anchor).T) > 1.0] if len(marks) else marks
        best = None
        for ri, ring in enumerate(RINGS):
            for k in range(SIDES):
                turn = (k + 1) // 2 * (1 if k % 2 else -1)
                d = direction + turn * 2 * math.pi / SIDES
                dx, dy = math.cos(d) * dist * ring * px, math.sin(d) * dist * ring * px
                box = _box(anchor, (w, h), dx, dy)
                inside = (axbox.x0 <= box.x0 and box.x1 <= axbox.x1
                          and axbox.y0 <= box.y0 and box.y1 <= axbox.y1)
                hard = (not inside) + sum(box.overlaps(o) for o in taken)
                if len(marks):
                    near = box.padded(MARK_PT * px)
                    hard += int(np.sum((marks[:, 0] > near.x0) & (marks[:, 0] < near.x1)
                                       & (marks[:, 1] > near.y0) & (marks[:, 1] < near.y1)))
                # the costs only grow from here on: stop as soon as this side cannot win
                cost = HARD * hard + RING_COST * ri + 0.5 * abs(turn)
                if best is not None and cost >= best[0]:
                    continue
                if ri == 0 and len(others):  # no leader: nearer its point than any other
                    d_own = _box_distance(box, anchor[None])[0]
                    if _box_distance(box, others).min() < d_own + MARK_PT * px:
                        cost += AMBIGUOUS
                if len(cloud):
                    cost += CURVE_COST * int(np.sum(
                        (cloud[:, 0] > box.x0) & (cloud[:, 0] < box.x1)
                        & (cloud[:, 1] > box.y0) & (cloud[:, 1] < box.y1)))
                    if ri > 0 and (best is None or cost < best[0]):  # its leader line
                        cost += CURVE_COST * _near_segment(
                            cloud, anchor, _nearest_point(box, anchor), LEADER_PT * px)
                if best is None or cost < best[0]:
                    best = (cost, dx, dy, ri, box)
        _, dx, dy, ri, box = best
        ha, va = _align(dx, dy)
        t = ax.annotate(text, xy=xy, xytext=(dx / px, dy / px), textcoords="offset points",
                        ha=ha, va=va, fontsize=fontsize, color=color, zorder=9,
                        arrowprops=dict(arrowstyle="-", lw=0.4, color=color, shrinkA=0,
                                        shrinkB=1.5) if ri > 0 else None,
                        bbox=dict(boxstyle="square,pad=0.05", fc="white", ec="none",
                                  alpha=0.75))
        taken.append(box.padded(pad))
        out.append(t)
    return out


def queue_labels(ax, items, *, avoid: Sequence = (), curves: Sequence = ()) -> None:
    """Queue labels of ``ax`` for :func:`settle` (arguments of :func:`place_clear_labels`)."""
    setattr(ax, _PENDING, (list(items), list(avoid), list(curves)))


def settle(fig) -> None:
    """Fix the layout of ``fig``, then place every label queued by :func:`queue_labels`."""
    pending = [(ax, getattr(ax, _PENDING)) for ax in fig.axes if hasattr(ax, _PENDING)]
    fig.canvas.draw()
    fig.set_layout_engine("none")
    for ax, (items, avoid, curves) in pending:
        place_clear_labels(ax, items, avoid=avoid, curves=curves)
        delattr(ax, _PENDING)
