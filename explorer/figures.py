"""The explorer's Bokeh figures: built once per page, then redrawn by replacing their data.

Drawing only: every number comes from :mod:`explorer.scene` (the toolkit). Frame of the
engagement figure: the head-on local frame (target at the origin, the intruder arriving
along +x); of the game figure: global. Lengths in the paper's units.
"""

from __future__ import annotations

import math

import numpy as np
from bokeh.models import (
    ColorBar,
    ColumnDataSource,
    HoverTool,
    LinearColorMapper,
    Range1d,
    TapTool,
)
from bokeh.palettes import RdBu11, Viridis256
from bokeh.plotting import figure

from explorer.scene import QuickScene, c_polygons
from reach.game.engagement import EngagementRadius
from reach.game.reading_result import ReadingResult
from reach.game.readings import READINGS

__all__ = [
    "READING_COLOURS",
    "arc_xy",
    "chain_figure",
    "circle_xy",
    "engagement_columns",
    "engagement_figure",
    "game_figure",
]

FRAME = 440  #: px of the engagement figure's (square) frame: equal scales on both axes

READING_COLOURS = dict(zip(READINGS, ("#d62728", "#1f77b4", "#2ca02c"), strict=True))
"""One colour per reading, in the engagement view and the chain plot."""

HEAT_TITLES = {"defender": "t_D (time)", "intruder": "t_A (time)",
               "margin": "t_D - t_A (time; 0 on C's edge)"}
"""The colour bar's title of each heatmap."""


def heat_palette(agent: str) -> tuple[str, ...]:
    """The heatmap's palette: sequential for a time, diverging (centred by the caller on 0)
    for the margin t_D - t_A."""
    return tuple(reversed(RdBu11)) if agent == "margin" else Viridis256

AGENT_COLOURS = {"defender": "#1f4fbf", "intruder": "#c0392b"}

LAYER_LEGEND = (  # (the sources that draw it, label, CSS of its swatch)
    (("arena",), "target (red disk), TSR (yellow annulus)",
     "background:#f4b6b6;border:1px solid #b03030"),
    (("C",), "C: points the intruder reaches first (t_A <= t_D)",
     "background:#ffc999;border:1px solid #b35900"),
    (("G",), "G: certified breach region", "background:#bfe5bf;border:1px solid #2ca02c"),
    (("rings",), "r_D* circle of each reading (dashed, labelled)",
     "border-top:2px dashed #555;height:0"),
    (("capture",), "capture point x_cap and its mirror (stars)", "color:black;content:'*'"),
    (("capture_circle",), "capture circle |x_cap| (dotted)", "border-top:2px dotted #444;height:0"),
    (("arcs",), "guarding arc, defender at the centre", "border-top:5px solid #6a3d9a;height:0"),
    (("arcs2",), "guarding arc, defender at x_cap", "border-top:5px solid #17becf;height:0"),
    (("agents",), "defender (blue), intruder (red), headings",
     "background:linear-gradient(90deg,#1f4fbf 50%,#c0392b 50%);border-radius:50%"),
    (("sensing",), "intruder sensing disk rho_A (dash-dot)",
     "border-top:2px dashed #c0392b;height:0"),
    (("paths",), "shortest paths to the clicked point (x)",
     "border-top:3px solid #1f4fbf;height:0"),
    (("candidates",), "other words to the point (dotted)",
     "border-top:2px dotted #1f4fbf;height:0"),
    (("breach",), "best breach path (o: its entry)", "border-top:3px solid black;height:0"),
    (("heat",), "heatmap: see the colour bar", "background:linear-gradient(90deg,#b2182b,"
     "#f7f7f7,#2166ac)"),
)
"""The engagement view's legend: each layer listed while its sources hold data."""
ARC_COLOURS = ("#6a3d9a", "#17becf")  #: guarding arcs from the centre, from x_cap


def circle_xy(r: float, centre=(0.0, 0.0), n: int = 361) -> tuple[np.ndarray, np.ndarray]:
    """Points of the circle of radius ``r`` about ``centre``.

    Parameters
    ----------
    r : float
        Radius (length).
    centre : tuple of float
        Centre (x, y).
    n : int
        Points (the first repeated at the end).

    Returns
    -------
    tuple of ndarray
        x and y, shape (n,).
    """
    a = np.linspace(0.0, 2.0 * math.pi, n)
    return centre[0] + r * np.cos(a), centre[1] + r * np.sin(a)


def arc_xy(r: float, lo: float, hi: float, n: int = 181) -> tuple[np.ndarray, np.ndarray]:
    """Points of the arc of radius ``r`` about the origin from angle ``lo`` to ``hi``.

    Parameters
    ----------
    r : float
        Radius (length).
    lo, hi : float
        First and last angle (rad, counter-clockwise from +x), lo <= hi.
    n : int
        Points of a full circle (an arc gets its share, at least 2).

    Returns
    -------
    tuple of ndarray
        x and y.
    """
    a = np.linspace(lo, hi, max(2, int(n * (hi - lo) / (2 * math.pi)) + 2))
    return r * np.cos(a), r * np.sin(a)


def _sources(names: tuple[str, ...], **columns) -> dict[str, ColumnDataSource]:
    return {k: ColumnDataSource({c: [] for c in columns.get(k, ("x", "y"))}) for k in names}


def engagement_figure() -> tuple[figure, dict[str, ColumnDataSource], dict[str, object]]:
    """The engagement view: empty glyphs whose sources the app fills.

    Returns
    -------
    figure
        A Bokeh figure with equal axes (local frame) that sends tap events.
    dict of str to ColumnDataSource
        The data of each layer: ``heat`` (image), ``arena`` (target and TSR circles),
        ``C`` (multi-polygons with holes), ``rings`` (r_D* circles), ``capture``,
        ``capture_circle``, ``arcs`` and ``arcs2`` (guarding arcs), ``agents``,
        ``sensing``, ``paths``, ``candidates``, ``goal``, ``breach``, ``G``.
    dict of str to object
        Glyph renderers and annotations the app toggles or edits (``heat``, ``ring_labels``).
    """
    fig = figure(frame_width=FRAME, frame_height=FRAME, tools="pan,wheel_zoom,reset,save",
                 active_scroll="wheel_zoom", title="Engagement (head-on local frame)",
                 x_axis_label="x", y_axis_label="y", output_backend="canvas")
    fig.x_range = Range1d(-34.0, 34.0)
    fig.y_range = Range1d(-32.0, 32.0)
    src = _sources(
        ("heat", "arena", "C", "rings", "capture", "capture_circle", "arcs", "agents",
         "sensing", "paths", "candidates", "goal", "breach", "G", "ring_text", "arcs2",
         "breach_end"),
        heat=("image", "x", "y", "dw", "dh"),
        arena=("x", "y", "fill", "line", "alpha", "label"),
        C=("xs", "ys"),
        rings=("x", "y", "colour", "label"),
        capture=("x", "y", "label"),
        capture_circle=("x", "y"),
        arcs=("x", "y"),
        arcs2=("x", "y"),
        agents=("x", "y", "heading", "colour", "label"),
        sensing=("x", "y"),
        paths=("x", "y", "colour", "label"),
        candidates=("x", "y", "colour", "label"),
        goal=("x", "y"),
        breach=("x", "y", "label"),
        G=("xs", "ys"),
        ring_text=("x", "y", "text", "colour"),
    )
    mapper = LinearColorMapper(palette="Viridis256")
    heat = fig.image(image="image", x="x", y="y", dw="dw", dh="dh", source=src["heat"],
                     color_mapper=mapper, alpha=0.85, level="underlay")
    bar = ColorBar(color_mapper=mapper, title="time", height=8, visible=False,
                   orientation="horizontal", title_text_font_size="9pt")
    fig.add_layout(bar, "above")
    fig.patches("x", "y", fill_color="fill", line_color="line", fill_alpha="alpha",
                source=src["arena"], legend_label="target (red), TSR (yellow)")
    g = fig.multi_polygons("xs", "ys", source=src["G"], fill_color="#2ca02c", fill_alpha=0.25,
                           line_color="#2ca02c", line_width=1.5, legend_label="G (guaranteed)")
    c = fig.multi_polygons("xs", "ys", source=src["C"], fill_color="#ff7f0e", fill_alpha=0.35,
                           line_color="#b35900", line_width=1.5, legend_label="C (t_A <= t_D)")
    fig.multi_line("x", "y", source=src["rings"], line_color="colour", line_dash="dashed",
                   line_width=2, legend_label="r_D* circle of each reading (labelled)")
    fig.text("x", "y", "text", source=src["ring_text"], text_color="colour",
             text_font_size="11pt", text_font_style="bold")
    fig.line("x", "y", source=src["capture_circle"], line_color="#444", line_dash="dotted",
             line_width=1.5, legend_label="capture circle")
    for key, colour, label in (("arcs", ARC_COLOURS[0], "guarding arc, D at the centre"),
                               ("arcs2", ARC_COLOURS[1], "guarding arc, D at x_cap")):
        fig.multi_line("x", "y", source=src[key], line_color=colour, line_width=5, alpha=0.8,
                       legend_label=label)
    fig.line("x", "y", source=src["sensing"], line_color=AGENT_COLOURS["intruder"],
             line_dash="dashdot", legend_label="intruder sensing disk")
    fig.multi_line("x", "y", source=src["candidates"], line_color="colour", line_dash="dotted",
                   line_width=1.2, alpha=0.7, legend_label="other words to the point")
    fig.line("x", "y", source=src["breach"], line_color="black", line_width=3,
             legend_label="best breach path (o: entry)")
    fig.scatter("x", "y", source=src["breach_end"], marker="circle", size=9,
                fill_color="white", line_color="black", line_width=2)
    fig.scatter("x", "y", source=src["capture"], marker="star", size=16, color="black",
                legend_label="capture point")
    fig.scatter("x", "y", source=src["goal"], marker="x", size=14, color="black", line_width=3,
                legend_label="clicked point")
    fig.ray("x", "y", length=26, length_units="screen", angle="heading", source=src["agents"],
            line_color="colour", line_width=3)
    agents = fig.scatter("x", "y", source=src["agents"], marker="circle", size=11,
                         color="colour", line_color="black",
                         legend_label="defender (blue), intruder (red)")
    fig.multi_line("x", "y", source=src["paths"], line_color="colour", line_width=3,
                   legend_label="shortest paths to the point")
    fig.add_tools(HoverTool(renderers=[agents], tooltips=[("", "@label")]))
    tap = TapTool(behavior="inspect")  # a click picks a point: it selects no glyph (which
    fig.add_tools(tap)  # would fade the others)
    fig.toolbar.active_tap = tap
    fig.legend[0].visible = False  # the page lists the drawn layers beside the figure
    # (LAYER_LEGEND): a legend under the frame would push the numbers below the fold
    return fig, src, {"heat": heat, "C": c, "G": g, "colour_bar": bar, "mapper": mapper}


def chain_figure() -> tuple[figure, dict[str, ColumnDataSource]]:
    """percentage(n) of each reading with its infinite limit (dashed).

    Returns
    -------
    figure
        Percentage (%) against the number of games n.
    dict of str to ColumnDataSource
        ``curve-<reading>`` (n, pct) and ``limit-<reading>`` (n, pct) per reading.
    """
    fig = figure(width=760, height=420, title="Capture percentage after n games",
                 x_axis_label="games n", y_axis_label="percentage (%)",
                 tools="pan,wheel_zoom,reset,save")
    fig.y_range = Range1d(-2.0, 102.0)
    src = {}
    for name in READINGS:
        colour = READING_COLOURS[name]
        src[f"curve-{name}"] = ColumnDataSource({"n": [], "pct": []})
        src[f"limit-{name}"] = ColumnDataSource({"n": [], "pct": []})
        fig.line("n", "pct", source=src[f"curve-{name}"], line_color=colour, line_width=2.5,
                 legend_label=f"{name}: percentage(n)")
        fig.scatter("n", "pct", source=src[f"curve-{name}"], color=colour, size=4)
        fig.line("n", "pct", source=src[f"limit-{name}"], line_color=colour, line_width=1.5,
                 line_dash="dashed", legend_label=f"{name}: n -> inf")
    fig.legend.location = "bottom_right"
    return fig, src


def chain_columns(result: ReadingResult, n_max: int) -> tuple[dict, dict]:
    """(curve, limit) columns of percentage(n), n = 1 .. n_max, of one reading's chain.

    Parameters
    ----------
    result : ReadingResult
        The reading's analysis; empty columns when its chain is undefined.
    n_max : int
        The largest number of games.

    Returns
    -------
    tuple of dict
        Columns ``n`` and ``pct`` (%) for the curve and for the limit line.
    """
    if result.chain is None:
        return {"n": [], "pct": []}, {"n": [], "pct": []}
    n = np.arange(1, n_max + 1)
    pct = np.asarray(result.percentage(n), dtype=float)
    lim = float(result.percentage_inf)
    return {"n": n, "pct": pct}, {"n": [1, n_max], "pct": [lim, lim]}


def game_figure() -> tuple[figure, dict[str, ColumnDataSource]]:
    """The sequential game, global frame: target, TSR, both agents' tracks and poses.

    Returns
    -------
    figure
        Equal axes, global frame.
    dict of str to ColumnDataSource
        ``arena``, ``tracks`` (multi-line), ``agents`` (markers and headings), ``capture``
        (capture points), ``rd_ring`` and ``capture_ring`` (the r_D* and capture circles).
    """
    fig = figure(width=560, height=560, match_aspect=True, title="The game (global frame)",
                 tools="pan,wheel_zoom,reset,save", x_axis_label="x", y_axis_label="y")
    fig.x_range = Range1d(-34.0, 34.0)
    fig.y_range = Range1d(-34.0, 34.0)
    src = _sources(("arena", "tracks", "agents", "capture", "rd_ring", "capture_ring"),
                   arena=("x", "y", "fill", "line", "alpha", "label"),
                   tracks=("x", "y", "colour"),
                   agents=("x", "y", "heading", "colour", "label"),
                   capture=("x", "y"))
    fig.patches("x", "y", fill_color="fill", line_color="line", fill_alpha="alpha",
                source=src["arena"], legend_label="target (red), TSR (yellow)")
    fig.line("x", "y", source=src["rd_ring"], line_color="#1f77b4", line_dash="dashed",
             line_width=2, legend_label="r_D* circle (engagement)")
    fig.line("x", "y", source=src["capture_ring"], line_color="#444", line_dash="dotted",
             line_width=2, legend_label="capture circle |x_cap|")
    fig.multi_line("x", "y", source=src["tracks"], line_color="colour", line_width=2,
                   legend_label="tracks: defender (blue), intruders (red)")
    fig.scatter("x", "y", source=src["capture"], marker="star", size=14, color="black",
                legend_label="captures")
    fig.ray("x", "y", length=24, length_units="screen", angle="heading", source=src["agents"],
            line_color="colour", line_width=3)
    fig.scatter("x", "y", source=src["agents"], marker="circle", size=10, color="colour",
                line_color="black", legend_label="agents now, with headings")
    fig.legend.location = "top_left"
    fig.legend.label_text_font_size = "9pt"
    fig.legend.background_fill_alpha = 0.7
    return fig, src


def arena_columns(r_T: float, r_spawn: float, faint: bool = False) -> dict[str, list]:
    """The target disk and the TSR annulus as patches (the annulus drawn under the disk);
    ``faint``: nearly transparent fills (over a heatmap)."""
    tx, ty = circle_xy(r_T)
    sx, sy = circle_xy(r_spawn)
    return {"x": [sx, tx], "y": [sy, ty], "fill": ["#fff3c4", "#f4b6b6"],
            "line": ["#c9a400", "#b03030"], "alpha": [0.05, 0.25] if faint else [0.5, 0.8],
            "label": ["TSR (sensing region)", "target"]}


def engagement_columns(scene: QuickScene, radii: dict[str, EngagementRadius],
                       r: float) -> dict[str, dict]:
    """The engagement view's data for C, the r_D* circles and labels, the agents and the
    intruder's sensing disk, at the engagement radius ``r`` (local frame, lengths).

    Parameters
    ----------
    scene : QuickScene
        C at r = 0.
    radii : dict of str to EngagementRadius
        The r_D* drawn, per reading (those known).
    r : float
        The drawn engagement radius (length).

    Returns
    -------
    dict of str to dict
        Columns per source of :func:`engagement_figure`: ``C``, ``rings``, ``ring_text``,
        ``agents``, ``sensing``.
    """
    p = scene.params
    polys = c_polygons(scene.base.loops, r)
    out = {"C": {"xs": [[[g[:, 0] for g in poly]] for poly in polys],
                 "ys": [[[g[:, 1] for g in poly]] for poly in polys]}}
    rings = {"x": [], "y": [], "colour": [], "label": []}
    labels = {"x": [], "y": [], "text": [], "colour": []}
    for k, (name, rad) in enumerate(radii.items()):
        if rad.r_D is None:
            continue
        colour = READING_COLOURS[name]
        x, y = circle_xy(rad.r_D)
        rings["x"].append(x)
        rings["y"].append(y)
        rings["colour"].append(colour)
        rings["label"].append(name)
        a = math.radians(100 + 40 * k)  # one angle per reading: labels apart
        labels["x"].append(rad.r_D * math.cos(a) - 1.0)
        labels["y"].append(rad.r_D * math.sin(a) + 0.6)
        labels["text"].append(f"{name} r_D* = {rad.r_D:.3f}")
        labels["colour"].append(colour)
    out["rings"], out["ring_text"] = rings, labels
    out["agents"] = {
        "x": [r, r + p.rho_A], "y": [0.0, 0.0], "heading": [0.0, math.pi],
        "colour": [AGENT_COLOURS["defender"], AGENT_COLOURS["intruder"]],
        "label": [f"defender ({r:.3f}, 0) heading 0",
                  f"intruder ({r + p.rho_A:.3f}, 0) heading pi"]}
    sx, sy = circle_xy(p.rho_A, (r + p.rho_A, 0.0))
    out["sensing"] = {"x": sx, "y": sy}
    return out
