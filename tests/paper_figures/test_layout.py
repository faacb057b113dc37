"""Layout properties of Figs. 6, 8, 9 and ``simulate --plot``, checked on the drawn figures.

After a full draw, the window extents (pixels) of the texts are compared: no two texts of an
axes overlap, no label leaves its axes, every marker kind drawn is in a legend, the guarding
arc's L / U labels stay off the circle the arc is drawn on, no panel holds only text, notes
are short, and a reduced Monte Carlo run says so. The inputs are the quick figure inputs of
the paper's parameters (:class:`experiments.studies.figure_inputs.FigureInputs`).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from matplotlib.lines import Line2D
from matplotlib.text import Text
from matplotlib.transforms import Bbox

from experiments.studies.figures import draw_figure
from paper_figures import fig06_capture_and_arc, fig08_trajectories
from paper_figures.canvas import new_figure
from paper_figures.label_placement import place_clear_labels
from paper_figures.trajectory_plot import simulation_figure
from reach.game import HEAD_ON, POINTWISE, ReadingResult, simulate

NO_MARKER = {"None", "none", "", " ", None}


def drawn(fig):
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def text_box(t: Text, renderer) -> Bbox:
    """A text's extent with its box (``bbox=``) when it has one (an annotation's text, not
    its leader line)."""
    box = Text.get_window_extent(t, renderer)
    patch = t.get_bbox_patch()
    return Bbox.union([box, patch.get_window_extent(renderer)]) if patch is not None else box


def axes_texts(ax):
    return [t for t in ax.texts if t.get_visible() and t.get_text().strip()]


def overlapping_pairs(fig):
    """(axes index, text a, text b) for every two overlapping texts inside one axes."""
    r = drawn(fig)
    out = []
    for i, ax in enumerate(fig.axes):
        ts = axes_texts(ax)
        boxes = [text_box(t, r) for t in ts]
        for a in range(len(ts)):
            for b in range(a + 1, len(ts)):
                if boxes[a].overlaps(boxes[b]):
                    out.append((i, ts[a].get_text(), ts[b].get_text()))
    return out


def markers_drawn(ax):
    return {ln.get_marker() for ln in ax.get_lines() if ln.get_marker() not in NO_MARKER
            and len(ln.get_xdata()) > 0}


def markers_in_legends(fig):
    legends = [ax.get_legend() for ax in fig.axes] + list(fig.legends)
    return {ln.get_marker() for leg in legends if leg is not None
            for ln in leg.findobj(Line2D) if ln.get_marker() not in NO_MARKER}


# ------------------------------------------------------------------------------ Fig. 8


@pytest.fixture(scope="module")
def fig08(inputs):
    return fig08_trajectories.draw(inputs.simulations)


@pytest.fixture(scope="module")
def sim_fig(inputs):
    return simulation_figure(inputs.simulations[HEAD_ON])


@pytest.mark.slow
@pytest.mark.parametrize("which", ["fig08", "sim_fig"])
def test_trajectory_labels_do_not_overlap(which, request):
    fig = request.getfixturevalue(which)
    assert overlapping_pairs(fig) == []


@pytest.mark.parametrize("which", ["fig08", "sim_fig"])
def test_trajectory_labels_stay_inside_their_axes(which, request):
    fig = request.getfixturevalue(which)
    r = drawn(fig)
    for ax in fig.axes:
        box = ax.get_window_extent(r)
        for t in axes_texts(ax):
            b = t.get_window_extent(r)
            assert box.x0 <= b.x0 and b.x1 <= box.x1 and box.y0 <= b.y0 and b.y1 <= box.y1, \
                t.get_text()


@pytest.mark.parametrize("which", ["fig08", "sim_fig"])
def test_every_trajectory_marker_kind_is_in_a_legend(which, request):
    fig = request.getfixturevalue(which)
    drawn(fig)
    used = set().union(*(markers_drawn(ax) for ax in fig.axes))
    assert {"v", "X", "*", "o"} <= used  # the paper's example has captures and a breach
    assert used <= markers_in_legends(fig)


@pytest.mark.parametrize("which", ["fig08", "sim_fig"])
def test_target_and_tsr_are_in_a_legend(which, request):
    fig = request.getfixturevalue(which)
    legends = [ax.get_legend() for ax in fig.axes] + list(fig.legends)
    words = " ".join(t.get_text() for leg in legends if leg is not None
                     for t in leg.get_texts())
    assert "target" in words and "TSR" in words


def test_time_labels_are_all_drawn(inputs, sim_fig):
    # the labels were placed (none lost), one per event of the three labelled games
    sim = inputs.simulations[HEAD_ON]
    want = 1 + sum(3 if g.outcome == "capture" else 2 for g in sim.games[:3])
    got = [t.get_text() for t in sim_fig.axes[0].texts if t.get_text().startswith("$t_")]
    assert len(got) == want


def test_a_long_sequence_keeps_its_axes_and_its_labels_apart(inputs):
    # ten seeded random arrivals: the legend grows (games beyond six folded, colours
    # repeating) but the axes keep most of the width, and the labels still do not overlap
    phis = np.random.default_rng(3).uniform(-math.pi, math.pi, 10)
    sim = simulate(phis, inputs.params, HEAD_ON, capture_side="ccw",
                   result=inputs.analysis[HEAD_ON])
    fig = simulation_figure(sim)
    r = drawn(fig)
    ax = fig.axes[0]
    assert ax.get_window_extent(r).width > 0.6 * fig.bbox.width
    assert fig.legends[0].get_window_extent(r).width <= fig.bbox.width
    assert overlapping_pairs(fig) == []


def test_label_placer_keeps_crowded_labels_apart():
    # eight labels on nearly one point, next to a boxed note: all placed, none overlapping
    fig = new_figure(figsize=(3.0, 3.0))
    ax = fig.subplots()
    ax.set_xlim(-10, 10)
    ax.set_ylim(-10, 10)
    ax.text(0.5, 0.62, "a note in the way", transform=ax.transAxes, ha="center",
            bbox=dict(fc="white"))
    fig.canvas.draw()
    items = [((0.1 * k, 0.0), f"$t_{k}={k * 1.5:.2f}$", "k", math.pi / 2) for k in range(8)]
    place_clear_labels(ax, items, avoid=[(0.0, 0.0)])
    assert overlapping_pairs(fig) == []


# ------------------------------------------------------------------------------ Fig. 6


@pytest.fixture(scope="module")
def fig06(inputs):
    fig = fig06_capture_and_arc.draw(inputs.analysis, inputs.capture_paths)
    drawn(fig)
    return fig


def test_fig06_texts_do_not_overlap_and_are_short(fig06):
    assert overlapping_pairs(fig06) == []
    for ax in fig06.axes:
        for t in axes_texts(ax):
            assert t.get_text().count("\n") <= 1, t.get_text()


def test_fig06_has_no_panel_of_text_only(fig06):
    # beyond the arena (target and TSR circles) every panel draws something
    for ax in fig06.axes:
        assert len(ax.patches) > 2 or len(ax.get_lines()) > 0, ax.get_title()


def test_fig06_arc_lives_on_the_tsr_boundary_and_says_so(inputs, fig06):
    p = inputs.params
    arcs = [ax for ax in fig06.axes if ax.get_title().startswith("guarding arc")]
    assert len(arcs) == 1  # the head-on reading; the pointwise one has no unique x_cap
    ax = arcs[0]
    assert "TSR boundary" in ax.get_title() and "capture circle" not in ax.get_title()
    wedges = [w for w in ax.patches if type(w).__name__ == "Wedge"]
    assert wedges and all(abs(w.r - w.width / 2 - p.r_spawn) < 1e-9 for w in wedges)


def test_fig06_end_angle_labels_stay_off_the_circle(inputs, fig06):
    p = inputs.params
    r = fig06.canvas.get_renderer()
    ax, labels = next((ax, ts) for ax in fig06.axes
                      if len(ts := [t for t in ax.texts
                                    if t.get_text().startswith(("$L=", "$U="))]) == 2)
    # the circle and the magenta ring on it (outer edge R + 1)
    ang = np.linspace(0, 2 * math.pi, 3601)
    for rad in (p.r_spawn, p.r_spawn + 1.0):
        ring = ax.transData.transform(np.column_stack([rad * np.cos(ang), rad * np.sin(ang)]))
        for t in labels:
            b = text_box(t, r)
            inside = ((ring[:, 0] > b.x0) & (ring[:, 0] < b.x1) & (ring[:, 1] > b.y0)
                      & (ring[:, 1] < b.y1))
            assert not inside.any(), t.get_text()


def test_fig06_marks_the_tied_minimizers_of_a_non_unique_capture_point(inputs, fig06):
    cap = inputs.analysis[POINTWISE].capture
    assert not cap.unique and len(cap.minimizers) > 1
    rad = np.hypot(*np.asarray(cap.minimizers).T)
    lo, hi = cap.ranges["capture_circle_radius"]
    assert rad.min() == pytest.approx(lo) and rad.max() == pytest.approx(hi)
    v = inputs.analysis[POINTWISE].boundary.vertices()
    gap = np.min(np.linalg.norm(np.asarray(cap.minimizers)[:, None] - v[None], axis=2), 1)
    assert gap.max() < 1e-9  # boundary vertices of C
    n = len(cap.minimizers)
    assert any(len(ln.get_xdata()) == n for ax in fig06.axes for ln in ax.get_lines())
    # said under the panel (under its x label, where it covers nothing)
    assert any(f"the {n} marked candidates" in t.get_text() for ax in fig06.axes
               for t in ax.texts)


# ------------------------------------------------------------------------------ Fig. 9


@pytest.mark.slow
def test_fig09_quick_is_marked_and_its_trial_counts_explained(inputs):
    fig = draw_figure(9, inputs)
    drawn(fig)
    title = fig.get_suptitle()
    assert title.startswith("quick preview: 12 trials of 40 arrivals"), title
    assert "100 trials of 200" in title
    mcs = inputs.montecarlo
    assert mcs[POINTWISE].trials == 10 and mcs[HEAD_ON].trials == 12
    notes = " ".join(t.get_text() for ax in fig.axes for t in ax.texts)
    assert "10 run, not 12" in notes
    assert overlapping_pairs(fig) == []


def test_fig06_draws_an_undefined_reading(inputs):
    an = inputs.analysis
    res = an[HEAD_ON]
    undefined = ReadingResult.undefined(HEAD_ON, dataclasses.replace(res.radius, r_D=None),
                                        ["r_D* undefined: for the test"])
    an2 = dataclasses.replace(an, readings={POINTWISE: an[POINTWISE], HEAD_ON: undefined})
    fig = fig06_capture_and_arc.draw(an2, {POINTWISE: None, HEAD_ON: None})
    drawn(fig)
    notes = [t.get_text() for ax in fig.axes for t in ax.texts]
    assert any(t.endswith("undefined:\nr_D* undefined: for the test") for t in notes), notes
    with pytest.raises(KeyError):
        fig06_capture_and_arc.draw(an2, {POINTWISE: None})
