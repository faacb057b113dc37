"""Fig. 3: reachable sets R(xi_A, T) of the intruder for T = 5, with the OCP ground truth.

Left: nu_A = 0.9 and omega_A = 1, 1.5, 2; right: omega_A = 1 and nu_A = 0.3, 0.6, 0.9 (the
paper's caption). The start is the origin, heading up. Curves: the exact closed-form boundary
(:func:`reach.sets.reachable.reachable_boundary`, CS/CC families, holes included).

Markers: the optimal-control ground truth. For a few vertices on the CS fronts of each
boundary (where the boundary is the level set t = T), the minimum time t_OCP to that point is
solved by CasADi collocation (:class:`ocp.OCPTimeField`, multi-start), and the marker is drawn
where the OCP puts the level set t = T: the vertex moved along the outward normal by
(T - t_OCP) nu_A (on a CS front the time grows at 1 / nu_A along the normal). A marker on the
curve means the OCP agrees; the largest |t_OCP - T| of each panel is in its legend. The
turning-circle arcs of the boundary (where t < T and the set ends because t jumps) and the
CC pieces carry no markers. ``quick`` solves 3 points per set instead of 12.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ocp import OCPTimeField
from reach.sets.reachable import reachable_boundary

from . import style as S
from .style import plt

NAME = "fig03_reachable_sets"
T = 5.0
START = (0.0, 0.0, math.pi / 2)
LEFT = [(0.9, w) for w in (1.0, 1.5, 2.0)]  # (nu_A, omega_A)
RIGHT = [(nu, 1.0) for nu in (0.9, 0.6, 0.3)]
# the set both panels share (nu_A = 0.9, omega_A = 1) has the same colour in both
COLORS = ("#3b0f70", "#de4968", "#fca636")


def _front_indices(loop, n: int) -> np.ndarray:
    """``n`` vertex indices spread over the CS (LS, RS) pieces of a boundary loop."""
    idx = np.concatenate([np.arange(p.start, p.stop) for p in loop.pieces
                          if p.word in ("LS", "RS")])
    idx = idx[loop.level_set[idx]]
    if len(idx) == 0:
        return idx
    # skip the pieces' ends (corners) and spread evenly
    pick = np.linspace(0, len(idx) - 1, n + 2)[1:-1].round().astype(int)
    return idx[pick]


def _ocp_markers(b, n: int, cache: dict | None):
    """Marker positions and |t_OCP - T| for ``n`` front vertices of boundary ``b``."""
    key = ("fig03-ocp", float(b.speed), float(b.turn_rate), n)
    if cache is not None and key in cache:
        return cache[key]
    loop = b.loops[0]
    k = _front_indices(loop, n)
    pts = loop.vertices[k]
    field = OCPTimeField(b.speed, b.turn_rate)
    t, _ = field(np.asarray(b.start), pts)
    ok = np.isfinite(t)
    moved = pts + ((T - t) * b.speed)[:, None] * loop.normals[k]
    out = (moved[ok], np.abs(t[ok] - T), int((~ok).sum()))
    if cache is not None:
        cache[key] = out
    return out


def make(out_dir: str | Path, quick: bool = False, cache: dict | None = None) -> list[Path]:
    """Draw Fig. 3 into ``out_dir``; returns the files written (pdf, png)."""
    n_ocp = 3 if quick else 12
    fig, axes = plt.subplots(1, 2, figsize=(S.SINGLE, 2.35))
    for ax, sets, vary in ((axes[0], LEFT, "omega"), (axes[1], RIGHT, "nu")):
        worst = 0.0
        failed = 0
        for (nu, w), color in zip(sets, COLORS, strict=True):
            b = reachable_boundary(START, T, nu, w, n_vertices=800)
            lab = f"$\\omega_A={w:g}$" if vary == "omega" else f"$\\nu_A={nu:g}$"
            for j, v in enumerate(b.polylines):
                c = np.vstack([v, v[:1]])
                ax.plot(c[:, 0], c[:, 1], color=color, lw=1.0, label=lab if j == 0 else None,
                        zorder=3)
            pts, err, nf = _ocp_markers(b, n_ocp, cache)
            failed += nf
            if len(err):
                worst = max(worst, float(err.max()))
            ax.plot(pts[:, 0], pts[:, 1], "o", ms=2.6, mfc="white", mec=color, mew=0.7,
                    zorder=5)
        lab = f"OCP $|\\Delta t|\\leq${worst:.0e}" + (f", {failed} failed" if failed else "")
        ax.plot([], [], "o", ms=2.6, mfc="white", mec="k", mew=0.7, label=lab)
        ax.plot(*START[:2], "k^", ms=3.5, zorder=6)
        ax.set_aspect("equal")
        ax.tick_params(labelsize=6)
        ax.set_xlabel("$x$", fontsize=7)
        ax.legend(loc="lower center", ncol=2, fontsize=5.3, handlelength=1.1, borderpad=0.25,
                  labelspacing=0.2, columnspacing=0.6, handletextpad=0.4)
    axes[0].set_title(f"$\\nu_A=0.9$, $T={T:g}$", fontsize=7.5)
    axes[1].set_title(f"$\\omega_A=1$, $T={T:g}$", fontsize=7.5)
    axes[0].set_ylabel("$y$", fontsize=7)
    for ax in axes:
        ax.set_xlim(-4.9, 4.9)
        ax.set_ylim(-5.9, 5.0)
    return S.save(fig, out_dir, NAME)
