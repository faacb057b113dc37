"""The engagement view as a file (PNG or SVG): the figure's layers redrawn with matplotlib
from the very data the page shows (its Bokeh sources), nothing recomputed.

Frame: the head-on local frame; lengths in the paper's units.
"""

from __future__ import annotations

import io

import numpy as np
from matplotlib.colors import LinearSegmentedColormap
from matplotlib.figure import Figure  # a bare Figure: no pyplot, no window, no backend state
from matplotlib.patches import PathPatch
from matplotlib.path import Path

__all__ = ["FORMATS", "view_picture"]

FORMATS = ("png", "svg")  #: the picture's file formats


def _polygons(ax, data, **style) -> bool:
    """Bokeh multi-polygons (xs[i][0] = [outer, holes...]) as patches with holes."""
    drawn = False
    for xs, ys in zip(data.get("xs", []), data.get("ys", []), strict=True):
        for rings_x, rings_y in zip(xs, ys, strict=True):
            verts, codes = [], []
            for x, y in zip(rings_x, rings_y, strict=True):
                pts = np.column_stack([x, y])
                verts.extend(pts)
                codes.extend([Path.MOVETO] + [Path.LINETO] * (len(pts) - 1))
            if verts:
                ax.add_patch(PathPatch(Path(np.asarray(verts), codes), **style))
                style.pop("label", None)  # one legend entry
                drawn = True
    return drawn


def view_picture(view, fmt: str, title: str) -> bytes:
    """The engagement view's layers as a PNG or SVG file.

    Parameters
    ----------
    view : explorer.views.EngagementView
        The page's view (its sources and ranges).
    fmt : {"png", "svg"}
        The file format.
    title : str
        The picture's title (the figure's).

    Returns
    -------
    bytes
        The file's content.
    """
    if fmt not in FORMATS:
        raise ValueError(f"format must be one of {', '.join(FORMATS)}, got {fmt!r}")
    src, fig_b = view.src, view.fig
    fig = Figure(figsize=(8, 8.6), layout="constrained")
    ax = fig.add_subplot()
    heat = src["heat"].data
    if heat.get("image"):
        mapper = view.renderers["mapper"]
        cmap = LinearSegmentedColormap.from_list("view", list(mapper.palette))
        x0, y0, w, h = heat["x"][0], heat["y"][0], heat["dw"][0], heat["dh"][0]
        im = ax.imshow(np.asarray(heat["image"][0]), origin="lower", cmap=cmap,
                       extent=(x0, x0 + w, y0, y0 + h), vmin=mapper.low, vmax=mapper.high,
                       alpha=0.85)
        fig.colorbar(im, ax=ax, shrink=0.7, label=view.renderers["colour_bar"].title)
    arena = src["arena"].data
    for x, y, fill, line, alpha, label in zip(arena["x"], arena["y"], arena["fill"],
                                              arena["line"], arena["alpha"], arena["label"],
                                              strict=True):
        ax.fill(x, y, facecolor=fill, edgecolor=line, alpha=alpha, label=label)
    _polygons(ax, src["G"].data, facecolor="#2ca02c", alpha=0.25, edgecolor="#2ca02c",
              label="G (guaranteed)")
    _polygons(ax, src["C"].data, facecolor="#ff7f0e", alpha=0.35, edgecolor="#b35900",
              label="C (t_A <= t_D)")
    rings = src["rings"].data
    for x, y, colour, label in zip(rings["x"], rings["y"], rings["colour"], rings["label"],
                                   strict=True):
        ax.plot(x, y, "--", color=colour, lw=2, label=f"{label} r_D*")
    for x, y, t, colour in zip(*(src["ring_text"].data[k] for k in ("x", "y", "text",
                                                                   "colour")), strict=True):
        ax.text(x, y, t, color=colour, fontsize=10, fontweight="bold")
    layers = (("capture_circle", dict(color="#444", ls=":", lw=1.5, label="capture circle")),
              ("sensing", dict(color="#c0392b", ls="-.", label="intruder sensing disk")),
              ("breach", dict(color="black", lw=3, label="best breach path")))
    for key, style in layers:
        d = src[key].data
        if len(d.get("x", [])):
            ax.plot(d["x"], d["y"], **style)
    for key, colour, label in (("arcs", "#6a3d9a", "guarding arc, defender at the centre"),
                               ("arcs2", "#17becf", "guarding arc, defender at x_cap")):
        for i, (x, y) in enumerate(zip(src[key].data["x"], src[key].data["y"], strict=True)):
            ax.plot(x, y, color=colour, lw=5, alpha=0.8, label=label if i == 0 else None)
    for key, ls, lw in (("candidates", ":", 1.2), ("paths", "-", 3)):
        d = src[key].data
        for x, y, colour in zip(d["x"], d["y"], d["colour"], strict=True):
            ax.plot(x, y, ls, color=colour, lw=lw)
    cap = src["capture"].data
    if len(cap["x"]):
        ax.plot(cap["x"], cap["y"], "k*", ms=14, label="capture point")
    agents = src["agents"].data
    for x, y, colour, label in zip(agents["x"], agents["y"], agents["colour"],
                                   agents["label"], strict=True):
        ax.plot([x], [y], "o", color=colour, mec="black", ms=9, label=label)
    goal = src["goal"].data
    if len(goal["x"]):
        ax.plot(goal["x"], goal["y"], "kx", ms=12, mew=3, label="clicked point")
    ax.set(xlim=(fig_b.x_range.start, fig_b.x_range.end),
           ylim=(fig_b.y_range.start, fig_b.y_range.end), aspect="equal", xlabel="x",
           ylabel="y", title=title)
    fig.legend(loc="outside lower center", ncols=3, fontsize=8)
    out = io.BytesIO()
    fig.savefig(out, format=fmt)
    return out.getvalue()
