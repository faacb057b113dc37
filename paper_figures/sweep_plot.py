"""Heatmaps of a two-axis parameter sweep, hatched where an assumption check fails.

Reads a :class:`experiments.studies.sweep.SweepResult`; recomputes nothing; the caller saves
the figures (at :data:`HEATMAP_DPI`). They keep matplotlib's own style (this module does not
import :mod:`paper_figures.style`).
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from paper_figures.canvas import new_figure

__all__ = ["HEATMAP_DPI", "heatmap_figures"]

HEATMAP_DPI = 150
"""Resolution the heatmaps are saved at (dots per inch)."""


def _heatmap(result, key: str) -> Figure:
    (xa, xv), (ya, yv) = result.spec.axes
    rows = {(r[xa], r[ya]): r for r in result.rows}
    Z = np.full((len(yv), len(xv)), np.nan)
    fail = np.zeros_like(Z, dtype=bool)
    bad = np.zeros_like(Z, dtype=bool)
    for i, y in enumerate(yv):
        for j, x in enumerate(xv):
            r = rows.get((float(x), float(y)))
            if r is None or r.get("status") != "ok":
                bad[i, j] = True
                continue
            v = r.get(key)
            Z[i, j] = np.nan if v is None else float(v)
            fail[i, j] = any(r[k] is False for k in r if k.endswith(".holds"))
    fig = new_figure(figsize=(3.5, 2.8), layout="constrained")
    ax = fig.subplots()
    dx = (xv[1] - xv[0]) / 2 if len(xv) > 1 else 0.5
    dy = (yv[1] - yv[0]) / 2 if len(yv) > 1 else 0.5
    ext = (xv[0] - dx, xv[-1] + dx, yv[0] - dy, yv[-1] + dy)
    im = ax.imshow(Z, origin="lower", extent=ext, aspect="auto", cmap="viridis")
    fig.colorbar(im, ax=ax, label=key)
    for i, y in enumerate(yv):
        for j, x in enumerate(xv):
            if bad[i, j]:
                ax.add_patch(Rectangle((x - dx, y - dy), 2 * dx, 2 * dy, color="0.7"))
            elif fail[i, j]:
                ax.add_patch(Rectangle((x - dx, y - dy), 2 * dx, 2 * dy, fill=False,
                                       hatch="///", lw=0, ec="w"))
    ax.set_xlabel(xa)
    ax.set_ylabel(ya)
    ax.set_title(f"{key}\nhatched: a check fails; grey: invalid; blank: undefined", fontsize=6)
    return fig


def heatmap_figures(result) -> dict[str, Figure]:
    """One heatmap per output quantity over the sweep's two axes, by file name.

    The file name is the quantity with dots made underscores, ``.png``. Cells where the
    point is invalid or failed are grey; cells where any ``check.*`` fails are hatched.
    """
    keys = sorted({k for r in result.rows for k in r if "." in k and not k.startswith("check.")})
    return {f"{key.replace('.', '_')}.png": _heatmap(result, key) for key in keys}

