"""The engagement view and the chain plot of one page: their figures, and drawing into them.

Drawing only: every number comes from :mod:`explorer.scene` and the readings' results.
Frame: the head-on local frame at the drawn engagement radius; lengths in the paper's units,
times with the defender's speed 1.
"""

from __future__ import annotations

import html
import time

import numpy as np
import panel as pn

from explorer import figures
from explorer.scene import QuickScene, agent_paths, kernel_guard, time_field_grid
from reach.game.engagement import EngagementRadius
from reach.game.reading_result import ReadingResult
from reach.game.readings import READINGS

__all__ = ["CHAIN_N", "HEAT_N", "MARGIN_CLIP", "EngagementView"]

HEAT_N = 500  #: points per side of the time-field heatmap
CHAIN_N = 60  #: games on the chain plot
MARGIN_CLIP = 20.0  #: the margin heatmap's colours saturate beyond +-this (time)

_EMPTY_HEAT = {"image": [], "x": [], "y": [], "dw": [], "dh": []}


class EngagementView:
    """The engagement figure and the chain figure, with their data sources."""

    def __init__(self) -> None:
        self.fig, self.src, self.renderers = figures.engagement_figure()
        self.chain_fig, self.chain_src = figures.chain_figure()
        self.timings: dict[str, float] = {}
        self.legend = pn.pane.HTML("", css_classes=["legend-pane"], width=350)
        self.notes: dict[str, tuple[str, str]] = {}
        """Per layer (its first source's key): text appended to its legend label, and its
        tooltip (which resolution G is drawn at, and what that certifies)."""

    def extent(self, scene: QuickScene, r: float) -> float:
        """Half the side of the square drawn (length): the TSR, and C wherever it reaches."""
        p = scene.params
        ext = p.r_T + p.rho_T + 4.0
        for loop in scene.base.loops:
            v = loop.vertices
            ext = max(ext, float(np.abs(v[:, 0] + r).max()) + 1.0,
                      float(np.abs(v[:, 1]).max()) + 1.0)
        return ext

    def draw_quick(self, scene: QuickScene, radii: dict[str, EngagementRadius],
                   r: float) -> None:
        """C, the r_D* circles, the agents and the sensing disk at radius ``r``; the slower
        layers (capture point, arcs) are cleared until their results arrive."""
        ext = self.extent(scene, r)
        self.fig.x_range.update(start=-ext, end=ext)
        self.fig.y_range.update(start=-ext, end=ext)
        for key, data in figures.engagement_columns(scene, radii, r).items():
            self.src[key].data = data
        for key in ("capture", "capture_circle", "arcs", "arcs2"):
            self.src[key].data = {c: [] for c in self.src[key].data}

    def draw_capture(self, res: ReadingResult, r_spawn: float) -> None:
        """The capture point, its mirror, the capture circle and the guarding arcs."""
        cap = res.capture
        if cap is not None and cap.point is not None:
            (x, y), (mx, my) = cap.point, cap.mirror
            self.src["capture"].data = {"x": [x, mx], "y": [y, my],
                                        "label": ["x_cap", "mirror"]}
            cx, cy = figures.circle_xy(cap.capture_circle_radius)
            self.src["capture_circle"].data = {"x": cx, "y": cy}
        for key, arc, radius in (("arcs", res.arc_centre, r_spawn + 1.0),
                                 ("arcs2", res.arc_capture, r_spawn + 2.5)):
            xs, ys = [], []
            for lo, hi in (() if arc is None else arc.intervals):
                ax, ay = figures.arc_xy(radius, lo, hi)
                xs.append(ax)
                ys.append(ay)
            self.src[key].data = {"x": xs, "y": ys}

    def draw_heat(self, scene: QuickScene, r: float, agent: str) -> None:
        """The time field of ``agent`` (or none) under the picture; the arena fades over it.
        The margin's diverging palette is centred on 0 (C's edge)."""
        p = scene.params
        self.src["arena"].data = figures.arena_columns(p.r_T, p.r_spawn, faint=agent != "none")
        bar = self.renderers["colour_bar"]
        if agent == "none":
            self.src["heat"].data = dict(_EMPTY_HEAT)
            bar.visible = False
            return
        ext = self.extent(scene, r)
        t0 = time.perf_counter()
        with kernel_guard():
            grid = time_field_grid(p, r, agent, ext, HEAT_N)
        finite = grid[np.isfinite(grid)]
        if agent == "margin":
            grid = np.clip(grid, -MARGIN_CLIP, MARGIN_CLIP)
            m = float(np.abs(grid[np.isfinite(grid)]).max()) if finite.size else 1.0
            lo, hi = -m, m
        else:
            lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
        self.renderers["mapper"].update(low=lo, high=hi, palette=figures.heat_palette(agent))
        bar.update(visible=True, title=figures.HEAT_TITLES[agent])
        self.timings[f"heatmap {HEAT_N}x{HEAT_N}"] = time.perf_counter() - t0
        self.src["heat"].data = {"image": [grid], "x": [-ext], "y": [-ext],
                                 "dw": [2 * ext], "dh": [2 * ext]}

    def draw_paths(self, scene: QuickScene, r: float, point: tuple[float, float]) -> list:
        """Both agents' shortest paths (solid) and other candidate words (dotted) to
        ``point``; returns the agents' :class:`explorer.scene.AgentPaths`.

        Raises
        ------
        ValueError
            When the point is too far (:func:`explorer.scene.agent_paths`).
        """
        with kernel_guard():
            agents = agent_paths(scene.params, r, point)
        paths = {"x": [], "y": [], "colour": [], "label": []}
        cands = {"x": [], "y": [], "colour": [], "label": []}
        for a in agents:
            colour = figures.AGENT_COLOURS[a.agent]
            for c in a.candidates:
                if c.path is None or c.label == a.shortest_label:
                    continue
                xy = c.path.at(np.linspace(0.0, c.length, 200))
                cands["x"].append(xy[:, 0])
                cands["y"].append(xy[:, 1])
                cands["colour"].append(colour)
                cands["label"].append(c.label)
            xy = a.shortest.at(np.linspace(0.0, a.shortest.length, 300))
            paths["x"].append(xy[:, 0])
            paths["y"].append(xy[:, 1])
            paths["colour"].append(colour)
            paths["label"].append(a.shortest_label)
        self.src["paths"].data = paths
        self.src["candidates"].data = cands
        self.src["goal"].data = {"x": [point[0]], "y": [point[1]]}
        return agents

    def drawn_layers(self) -> list[str]:
        """The labels of :data:`explorer.figures.LAYER_LEGEND` whose layers hold data."""
        return [label for keys, label, _ in figures.LAYER_LEGEND
                if any(len(next(iter(self.src[k].data.values()), ())) for k in keys)]

    def update_legend(self) -> None:
        """The legend beside the figure: only the layers drawn, each with its note
        (:attr:`notes`: what is appended to a layer's label, and its tooltip)."""
        drawn = set(self.drawn_layers())

        def item(keys, label, css) -> str:
            suffix, tip = self.notes.get(keys[0], ("", ""))
            title = f" title='{html.escape(tip, quote=True)}'" if tip else ""
            return (f"<li{title}><span style='display:inline-block;width:14px;height:10px;"
                    f"margin-right:5px;vertical-align:middle;{css}'></span>"
                    f"{html.escape(label + suffix)}</li>")

        items = "".join(item(keys, label, css) for keys, label, css in figures.LAYER_LEGEND
                        if label in drawn)
        self.legend.object = (f"<ul class='layer-legend' style='list-style:none;padding:0;"
                              f"margin:2px 0;columns:2;font-size:11px'>{items}</ul>")

    def draw_chain(self, details: dict[str, ReadingResult]) -> None:
        """percentage(n) of each reading whose chain is known."""
        for name in READINGS:
            res = details.get(name)
            curve, limit = (figures.chain_columns(res, CHAIN_N) if res is not None
                            else ({"n": [], "pct": []}, {"n": [], "pct": []}))
            self.chain_src[f"curve-{name}"].data = curve
            self.chain_src[f"limit-{name}"].data = limit
