"""Heatmaps of a two-axis parameter sweep, hatched where an assumption check fails.

Titles and colour bars name the quantity and the reading in words, the ticks sit at the
sampled values (up to :data:`MAX_TICKS`), a field constant over the grid has no colour bar
(its value is in the title), and the hatching is explained only when the checks ran, with
the names of the checks that fail somewhere on the grid.

Reads a :class:`experiments.studies.sweep.SweepResult`; recomputes nothing; the caller saves
the figures (at :data:`HEATMAP_DPI`), drawn in the style of every figure of the toolkit
(:mod:`paper_figures.style`, column width).
"""

from __future__ import annotations

import textwrap

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from paper_figures import style as S
from paper_figures.canvas import new_figure

__all__ = ["HEATMAP_DPI", "heatmap_figures"]

HEATMAP_DPI = 200
"""Resolution the heatmaps are saved at (dots per inch): a column-wide heatmap 700 pixels
wide, readable on a screen."""

_PARAM_LABELS = {"r_T": "$r_T$", "rho_T": r"$\rho_T$", "rho_A": r"$\rho_A$", "nu": r"$\nu$",
                 "omega_A": r"$\omega_A$", "omega_D": r"$\omega_D$"}
_FIELD_LABELS = {"r_D_star": "$r_D^*$", "t_A_star": "$t_A^*$", "p1": "$p_1^*$",
                 "p2": "$p_2^*$", "percentage_inf": r"percentage($\infty$) %",
                 "capture_circle_radius": "capture circle radius",
                 "theta_cap": r"$\theta_{cap}$ (rad)", "capture_time": "capture time"}
MAX_TICKS = 10
"""Up to this many sampled values, every one is a tick."""


def _label(key: str) -> str:
    """``head-on.percentage_inf`` -> ``percentage(inf) % (head-on reading)``."""
    reading, _, field = key.partition(".")
    return f"{_FIELD_LABELS.get(field, field)} ({reading} reading)"


def _failing(row) -> list[str]:
    """The names of the checks that fail at a sweep point (``check.<name>.holds`` False)."""
    return [k.removeprefix("check.").removesuffix(".holds") for k in row
            if k.endswith(".holds") and row[k] is False]


@S.styled("column")
def _heatmap(result, key: str, *, size: S.FigureSize) -> Figure:
    (xa, xv), (ya, yv) = result.spec.axes
    rows = {(r[xa], r[ya]): r for r in result.rows}
    Z = np.full((len(yv), len(xv)), np.nan)
    fail = np.zeros_like(Z, dtype=bool)
    bad = np.zeros_like(Z, dtype=bool)
    failing: dict[str, None] = {}
    for i, y in enumerate(yv):
        for j, x in enumerate(xv):
            r = rows.get((float(x), float(y)))
            if r is None or r.get("status") != "ok":
                bad[i, j] = True
                continue
            v = r.get(key)
            Z[i, j] = np.nan if v is None else float(v)
            names = _failing(r)
            fail[i, j] = bool(names)
            failing.update(dict.fromkeys(names))
    fig = new_figure(figsize=size.figsize(0.86 * size.width), layout="constrained")
    ax = fig.subplots()
    dx = (xv[1] - xv[0]) / 2 if len(xv) > 1 else 0.5
    dy = (yv[1] - yv[0]) / 2 if len(yv) > 1 else 0.5
    ext = (xv[0] - dx, xv[-1] + dx, yv[0] - dy, yv[-1] + dy)
    im = ax.imshow(Z, origin="lower", extent=ext, aspect="auto", cmap="viridis")
    finite = Z[np.isfinite(Z)]
    constant = finite.size > 0 and np.ptp(finite) <= 1e-12 * max(1.0, np.abs(finite).max())
    if not constant:
        fig.colorbar(im, ax=ax, label=_label(key))
    for i, y in enumerate(yv):
        for j, x in enumerate(xv):
            if bad[i, j]:
                ax.add_patch(Rectangle((x - dx, y - dy), 2 * dx, 2 * dy, color="0.7"))
            elif fail[i, j]:
                ax.add_patch(Rectangle((x - dx, y - dy), 2 * dx, 2 * dy, fill=False,
                                       hatch="///", lw=0, ec="w"))
    ax.set_xlabel(_PARAM_LABELS.get(xa, xa))
    ax.set_ylabel(_PARAM_LABELS.get(ya, ya))
    if len(xv) <= MAX_TICKS:
        ax.set_xticks(list(xv), [f"{v:.3g}" for v in xv])
    if len(yv) <= MAX_TICKS:
        ax.set_yticks(list(yv), [f"{v:.3g}" for v in yv])
    legend = ["grey: invalid", "blank: undefined"]
    if any(k.startswith("check.") for r in result.rows for k in r):  # the checks ran
        legend.insert(0, "hatched: fails " + ", ".join(failing) if failing
                      else "hatched: a check fails (none does)")
    title = _label(key)
    if constant:
        title += f": {finite[0]:.4g} at every defined point"
    note = "\n".join(textwrap.wrap("; ".join(legend), 60))
    ax.set_title(f"{title}\n{note}", fontsize=S.fs("small"))
    return fig


def heatmap_figures(result) -> dict[str, Figure]:
    """One heatmap per output quantity over the sweep's two axes, by file name.

    The file name is the quantity with dots made underscores, ``.png``. Cells where the
    point is invalid or failed are grey; cells where any ``check.*`` fails are hatched.
    """
    keys = sorted({k for r in result.rows for k in r if "." in k and not k.startswith("check.")
                   and not k.endswith(".note")})  # the notes say why a value is blank
    return {f"{key.replace('.', '_')}.png": _heatmap(result, key) for key in keys}

