"""Layout of the paper figures 1-5 and 7, measured on the drawn figure (window extents).

What a reader would see as a defect, checked on the rendered artists: two texts on top of
each other; a text (an annotation box, a label) over the target disk or the region C that a
panel is about; a kind of item drawn that the legend does not name; a title in a font size
other than the shared style's. Each check measures the figure after ``canvas.draw()`` (the
layout engine has placed everything). Extents of patches are their bounding boxes clipped
to the axes, a conservative stand-in for the shape (a text beside a disk but inside its
bounding box counts as covering it).
"""

from __future__ import annotations

import itertools

import matplotlib
import numpy as np
import pytest
from matplotlib.colors import to_rgb
from matplotlib.patches import Circle, PathPatch
from matplotlib.path import Path as MplPath
from matplotlib.text import Annotation, Text
from matplotlib.transforms import Bbox

from experiments.studies.figures import draw_figure
from paper_figures import style as S

MINE = (1, 2, 3, 4, 5, 7)
SLACK = 0.5  # pixels: extents that only touch do not overlap


@pytest.fixture(scope="module")
def drawn(inputs):
    """Each figure, drawn once for the module (its layout final)."""
    out = {}
    for n in MINE:
        fig = draw_figure(n, inputs)
        fig.canvas.draw()
        out[n] = fig
    return out


def _tick_labels(fig):
    """(every tick label, the ones the axes draw: ticks inside the view interval)."""
    every, drawn = [], []
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            lo, hi = sorted(axis.get_view_interval())
            tol = 1e-9 * max(1.0, abs(hi - lo))
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                labels = (tick.label1, tick.label2)
                every.extend(labels)
                loc = tick.get_loc()
                if loc is not None and lo - tol <= loc <= hi + tol:
                    drawn.extend(lb for lb in labels if lb.get_visible())
    return every, drawn


def visible_texts(fig) -> list[Text]:
    """Every visible, non-empty text artist that ``fig`` draws (titles, labels, the tick
    labels inside the view, legends, annotations, table cells)."""
    every, drawn = _tick_labels(fig)
    ticks = {id(t) for t in every}
    texts = [t for t in fig.findobj(Text) if id(t) not in ticks] + drawn
    return [t for t in texts if t.get_visible() and t.get_text().strip()]


def extent(t: Text, renderer) -> Bbox:
    """The text's window extent, with its background box when it has one."""
    bb = t.get_window_extent(renderer)
    patch = t.get_bbox_patch()
    if patch is not None:
        bb = Bbox.union([bb, patch.get_window_extent(renderer)])
    return bb


def overlap(a: Bbox, b: Bbox) -> bool:
    return (min(a.x1, b.x1) - max(a.x0, b.x0) > SLACK
            and min(a.y1, b.y1) - max(a.y0, b.y0) > SLACK)


@pytest.mark.parametrize("number", MINE)
def test_no_two_texts_overlap(number, drawn):
    fig = drawn[number]
    r = fig.canvas.get_renderer()
    texts = visible_texts(fig)
    assert len(texts) > 5
    clashes = [(a.get_text(), b.get_text()) for a, b in itertools.combinations(texts, 2)
               if overlap(extent(a, r), extent(b, r))]
    assert clashes == [], f"fig {number}: texts on top of each other: {clashes}"


def _same_rgb(c, ref) -> bool:
    return all(abs(x - y) < 1e-3 for x, y in zip(to_rgb(c), to_rgb(ref), strict=True))


def covered_patches(ax):
    """The target disks and regions C drawn in ``ax`` (by their fill colours)."""
    out = []
    for p in ax.patches:
        if not p.get_fill():
            continue
        if (isinstance(p, Circle) and _same_rgb(p.get_facecolor(), S.TARGET_FILL)) or (
                isinstance(p, PathPatch) and _same_rgb(p.get_facecolor(), S.C_FILL)):
            out.append(p)
    return out


@pytest.mark.parametrize("number", [4, 5])
def test_no_text_covers_the_target_or_C(number, drawn):
    fig = drawn[number]
    r = fig.canvas.get_renderer()
    texts = visible_texts(fig)
    n_checked = 0
    for ax in fig.axes:
        for p in covered_patches(ax):
            region = Bbox.intersection(p.get_window_extent(r), ax.get_window_extent(r))
            if region is None:
                continue
            n_checked += 1
            hits = [t.get_text() for t in texts if overlap(extent(t, r), region)]
            assert hits == [], f"fig {number}: over the target or C: {hits}"
    assert n_checked >= 4  # every panel has a target or C in view


def test_fig05_legend_names_every_kind_of_item(drawn):
    fig = drawn[5]
    labels = " | ".join(t.get_text() for lg in fig.legends for t in lg.get_texts())
    for item in ("\\rho_A", "arrival point", "start", "target", "TSR",
                 "\\mathcal{C}", "r_D^*", "shortest path"):
        assert item in labels, f"the legend of fig 5 does not name {item!r}: {labels}"


def test_fig02_legend_names_the_turning_circles(drawn):
    labels = " | ".join(t.get_text() for lg in drawn[2].legends for t in lg.get_texts())
    for ax in drawn[2].axes:
        labels += " | " + " | ".join(t.get_text() for t in
                                     (ax.get_legend().get_texts() if ax.get_legend() else []))
    assert "turning circle" in labels
    assert "start" in labels and "end" in labels


@pytest.mark.parametrize("number", MINE)
def test_titles_and_axis_labels_use_the_shared_sizes(number, drawn):
    fig = drawn[number]
    title = float(matplotlib.rcParams["axes.titlesize"])
    label = float(matplotlib.rcParams["axes.labelsize"])
    for ax in fig.axes:
        if ax.title.get_text():
            assert ax.title.get_fontsize() == pytest.approx(title), ax.title.get_text()
        if ax.yaxis.label.get_text():
            assert ax.yaxis.label.get_fontsize() == pytest.approx(label)


def _arrow_points(arrow) -> np.ndarray:
    """The drawn vertices of an arrow (shaft and head), display coordinates (pixels)."""
    path = arrow.get_path()
    keep = path.codes != MplPath.CLOSEPOLY if path.codes is not None else slice(None)
    return arrow.get_transform().transform(path.vertices[keep])


def test_fig01_arrows_keep_apart(drawn):
    """No two arrows (the agents' headings, the r_T, rho_T and rho_A dimensions) come within
    2 points of each other: the rho_A dimension once began, arrowhead and all, on the
    intruder's heading arrow (1.6 px apart at 150 dpi)."""
    fig = drawn[1]
    arrows = [a.arrow_patch for a in fig.axes[0].texts
              if isinstance(a, Annotation) and a.arrow_patch is not None]
    assert len(arrows) >= 5  # two headings, r_T, rho_T, rho_A
    pts = [_arrow_points(a) for a in arrows]
    gap = 2.0 * fig.dpi / 72.0
    close = [(i, j) for (i, a), (j, b) in itertools.combinations(enumerate(pts), 2)
             if np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(-1)).min() < gap]
    assert close == []


def test_fig03_a_curve_on_top_is_narrower(drawn):
    """Where the reachable sets' boundaries coincide (the arc of radius nu_A T that every
    turn rate reaches), the curve drawn later must be narrower than every curve under it,
    so that each shows as a band of its own colour."""
    for ax in drawn[3].axes:
        curves = [ln for ln in ax.get_lines()
                  if ln.get_linestyle() not in ("None", "none", "") and len(ln.get_xdata()) > 10]
        by_colour = {}
        for ln in curves:
            by_colour.setdefault(to_rgb(ln.get_color()), []).append(ln)
        assert len(by_colour) == 3
        layers = sorted(by_colour.values(), key=lambda ls: max(ln.get_zorder() for ln in ls))
        for lower, upper in itertools.pairwise(layers):
            assert (max(ln.get_zorder() for ln in lower)
                    < min(ln.get_zorder() for ln in upper))
            assert (min(ln.get_linewidth() for ln in lower)
                    > max(ln.get_linewidth() for ln in upper))


def _path_samples(ax) -> np.ndarray:
    """Display points (pixels), one per pixel of length, of every drawn line of ``ax`` with
    a line style (paths, rays; not the marker-only lines)."""
    out = []
    for ln in ax.get_lines():
        xy = np.asarray(ln.get_xydata(), float)
        if ln.get_linestyle() in ("None", "none", "") or len(xy) < 2:
            continue
        d = ax.transData.transform(xy)
        for a, b in itertools.pairwise(d):
            n = max(2, int(np.hypot(*(b - a))) + 1)
            out.append(a + np.linspace(0.0, 1.0, n)[:, None] * (b - a))
    return np.concatenate(out) if out else np.empty((0, 2))


@pytest.mark.parametrize("number", [1, 2])
def test_no_label_sits_on_a_path(number, drawn):
    """No text written in an axes (a point's label, a dimension) covers a drawn path: each
    label has its place beside what it names (a planted label moved onto Fig. 2's RS path
    fails here, and in the image comparison)."""
    fig = drawn[number]
    r = fig.canvas.get_renderer()
    checked = 0
    for ax in fig.axes:
        pts = _path_samples(ax)
        for t in ax.texts:
            if not t.get_visible() or not t.get_text().strip():
                continue
            box = Text.get_window_extent(t, r)  # the text, not an annotation's leader
            inside = ((pts[:, 0] > box.x0) & (pts[:, 0] < box.x1) & (pts[:, 1] > box.y0)
                      & (pts[:, 1] < box.y1))
            assert not inside.any(), f"fig {number}: {t.get_text()!r} covers a path"
            checked += 1
    assert checked >= 4
