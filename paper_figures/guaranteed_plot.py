"""Figure of one engagement's guaranteed region G (``dubins-defense guaranteed --plot``).

Reads an :class:`experiments.studies.guaranteed.GuaranteedReport`; recomputes nothing. Head-on local
frame: the target disk at the origin, the defender at (r, 0) heading +x, the intruder at
(r + rho_A, 0) heading -x. Drawn: C's boundary (black) and its fill, G (green fill, dark
green boundary), the target disk, the defender's turning circles, both agents, and the best
breach path with the point where its certificate margin is tightest.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np
from matplotlib.patches import Circle, PathPatch  # noqa: E402
from matplotlib.path import Path as MPath  # noqa: E402

from experiments.io import atomic_write  # noqa: E402

from . import style  # noqa: F401  (selects the Agg backend first)
from .style import (
    C_EDGE,
    C_FILL,
    DEFENDER,
    DOUBLE,
    INTRUDER,
    TARGET_EDGE,
    TARGET_FILL,
)

__all__ = ["plot_guaranteed"]

G_FILL = "#8fd18c"
G_EDGE = "#1b5e20"
BREACH = "#e7298a"


def _patch(loops, **kw):
    verts, codes = [], []
    for lp in loops:
        v = np.asarray(lp.vertices)
        if len(v) < 3:
            continue
        verts += [*v, v[0]]
        codes += [MPath.MOVETO] + [MPath.LINETO] * (len(v) - 1) + [MPath.CLOSEPOLY]
    if not verts:
        return None
    return PathPatch(MPath(np.array(verts), codes), **kw)


def plot_guaranteed(report, path: str | Path) -> Path:
    """Draw ``report`` (a :class:`experiments.studies.guaranteed.GuaranteedReport`) to ``path``.

    The format follows the suffix (png, pdf, svg); the file is written atomically.
    """
    p = report.params
    r = report.r
    fig, ax = plt.subplots(figsize=(DOUBLE, 0.42 * DOUBLE))
    ax.add_patch(Circle((0, 0), p.r_T, facecolor=TARGET_FILL, edgecolor=TARGET_EDGE, lw=0.8,
                        alpha=0.5, zorder=0, label="target"))
    c = _patch(report.dominance.loops, facecolor=C_FILL, edgecolor=C_EDGE, lw=0.7, zorder=1,
               label=r"$\mathcal{C}$ (pointwise dominance)")
    if c is not None:
        ax.add_patch(c)
    g = _patch(report.region.loops, facecolor=G_FILL, edgecolor=G_EDGE, lw=0.9, alpha=0.85,
               zorder=2, label=r"$G$ (guaranteed, lattice)")
    if g is not None:
        ax.add_patch(g)
    RD = p.R_D
    for cy in (RD, -RD):
        ax.add_patch(Circle((r, cy), RD, fill=False, ls=":", lw=0.7, color=DEFENDER, zorder=3))
    ax.plot([r], [0], "o", color=DEFENDER, zorder=5, label="defender")
    ax.plot([r + p.rho_A], [0], "o", color=INTRUDER, zorder=5, label="intruder")
    ax.annotate("", xy=(r + 0.8, 0), xytext=(r, 0),
                arrowprops={"arrowstyle": "->", "color": DEFENDER, "lw": 0.8}, zorder=5)
    ax.annotate("", xy=(r + p.rho_A - 0.8, 0), xytext=(r + p.rho_A, 0),
                arrowprops={"arrowstyle": "->", "color": INTRUDER, "lw": 0.8}, zorder=5)
    b = report.breach.best
    if b is not None:
        xy = b.path.sample(min(0.02, b.path.length / 50 + 1e-9))[:, :2]
        lab = (f"best breach path, margin {b.value:+.3g}" if b.value > 0
               else f"best breach attempt, margin {b.value:+.3g} (not certified)")
        ax.plot(xy[:, 0], xy[:, 1], "-", color=BREACH, lw=1.1, zorder=6, label=lab)
        ax.plot(*b.margin.point, "x", color=BREACH, ms=5, zorder=7,
                label="tightest point of its certificate")
    if report.closest_distance > 0:
        ax.plot(*report.closest_point, "s", color=G_EDGE, ms=3, zorder=7,
                label="G's closest approach to the target centre")
    verts = np.concatenate([lp.vertices for lp in report.dominance.loops]) \
        if report.dominance.loops else np.zeros((1, 2))
    lo = np.minimum(verts.min(axis=0), [-p.r_T * 0.2, -1.0]) - 1.0
    hi = verts.max(axis=0) + 1.0
    ax.set_xlim(min(lo[0], r - 3 * RD), hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x (local frame)")
    ax.set_ylabel("y")
    ax.set_title(f"Guaranteed region at the head-on engagement r = {r:.4g} "
                 f"({report.region.resolution.label()}); "
                 + ("G meets the target" if report.meets_target else "G misses the target"))
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    out = atomic_write(Path(path), fig.savefig)
    plt.close(fig)
    return out
