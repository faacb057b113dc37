"""Fig. 4: the four outcomes of a head-on engagement, one row per reading of r_D*.

Each panel shows, in the head-on local frame (target centre at the origin, the engagement on
the +x axis), the defender (blue) at radius r heading out, the intruder (red) at r + rho_A
heading in, the intruder's dominance region C (black line, grey fill), the target (green) and
the TSR boundary circle r_T + rho_T (brown). The cross marks the straight head-on meeting
point, where the two agents meet running straight at each other.

How the configurations were chosen (by computation, not by hand). C is computed once, at the
head-on configuration with r = 0 (:meth:`reach.game.engagement.HeadOnEngagement.region`, boundary
by :meth:`reach.sets.dominance.DominanceRegion.boundary`); at radius r it is the same set moved by r
along the axis (both agents move; the time fields are translation invariant; reach.game.analysis
reuses the boundary the same way). For every r on a grid of step 0.005 over [0, r_max],
r_max = r_T + rho_T - rho_A, the engagement is classified:

- *breach possible*: under the pointwise reading, C meets the target disk, i.e. r is not in
  the feasible set of :func:`reach.game.engagement.engagement_radius` (``feasible_set``, computed
  over all of C); under the head-on reading, the straight meeting point lies inside the
  target (r < r_D* of that reading: the reading keeps only that point out of the target);
- *escape possible*: C reaches beyond the TSR boundary circle (the largest |x| over the
  boundary vertices of C exceeds r_T + rho_T; the same under both readings).

Breach only = breach and not escape; escape only = escape and not breach; capture only =
neither; breach or escape = both. Each panel shows the midpoint of the longest run of grid
radii in its class. When no radius produces a class with the paper's parameters, the TSR
width rho_T is reduced step by step (C does not depend on it) until one does; the panel then
says which rho_T it uses (such parameters need not satisfy the paper's assumptions). Each
panel prints the closest and farthest distance of C from the target centre (refined on the
boundary, :meth:`reach.sets.dominance.DominanceBoundary.closest_to` / ``farthest_from``).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.legend_handler import HandlerTuple
from matplotlib.patches import Patch

from reach.game.engagement import engagement_radius
from reach.sets import head_on

from . import _common
from . import style as S
from .plots import draw_agent, draw_arena, draw_region
from .style import plt

NAME = "fig04_outcomes"
OUTCOMES = ("breach only", "escape only", "capture only", "breach or escape")
RHO_T_FALLBACK = (18.0, 16.0, 14.0, 12.0, 10.0, 8.0, 6.0, 5.0, 4.0)
STEP = 0.005
VIEW = (27.0, 13.0)  # panel window (width, height), length units


def base_boundary(cache: dict | None, quick: bool):
    """C at the head-on configuration with r = 0 (local frame), cached."""
    key = ("C0", quick)
    if cache is not None and key in cache:
        return cache[key]
    b = head_on(_common.params(), 0.0).region("local").boundary(spacing=0.12 if quick else None)
    if cache is not None:
        cache[key] = b
    return b


def _runs(mask):
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return []
    return np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1)


def _farthest_on_grid(b0, rs):
    """max |v + (r, 0)| over the boundary vertices of C_0, for each r (chunked)."""
    v = b0.vertices()
    out = np.empty(len(rs))
    for i in range(0, len(rs), 512):
        r = rs[i:i + 512, None]
        out[i:i + 512] = np.sqrt(((v[None, :, 0] + r) ** 2 + v[None, :, 1] ** 2).max(axis=1))
    return out


def classify(params, reading: str, b0, rs):
    """Boolean arrays (breach, escape) over the radii ``rs`` (see the module docstring)."""
    if reading == "pointwise":
        er = engagement_radius(params, "pointwise", boundary=b0)
        free = np.zeros(len(rs), dtype=bool)
        for lo, hi in er.feasible_set:
            free |= (rs >= lo) & (rs <= hi)
        breach = ~free
    else:
        er = engagement_radius(params, "head-on")
        breach = rs < er.r_D if er.r_D is not None else np.ones(len(rs), dtype=bool)
    escape = _farthest_on_grid(b0, rs) > params.r_spawn
    return breach, escape


def choose(reading: str, b0):
    """For each outcome: (params, r, reading's r_D*) chosen by the scan, or None."""
    base = _common.params()
    chosen = {}
    for rho_T in (base.rho_T,) + RHO_T_FALLBACK:
        if len(chosen) == len(OUTCOMES):
            break
        if rho_T <= base.rho_A:
            continue
        p = base.replace(rho_T=rho_T)
        rs = np.arange(0.0, p.r_T + p.rho_T - p.rho_A + STEP / 2, STEP)
        breach, escape = classify(p, reading, b0, rs)
        masks = {
            "breach only": breach & ~escape,
            "escape only": escape & ~breach,
            "capture only": ~breach & ~escape,
            "breach or escape": breach & escape,
        }
        for name, m in masks.items():
            if name in chosen:
                continue
            runs = _runs(m)
            if runs:
                run = max(runs, key=len)
                chosen[name] = (p, float(rs[run].mean()), (float(rs[run[0]]),
                                                          float(rs[run[-1]])))
    return chosen


def _panel(ax, b0, p, r, reading, interval, outcome, meet_offset):
    draw_arena(ax, p, labels=False, lw=1.1)
    v = b0.vertices()
    xc = r + 0.5 * (v[:, 0].min() + v[:, 0].max())
    W, H = VIEW
    ax.set_xlim(xc - W / 2, xc + W / 2)
    ax.set_ylim(-H / 2, H / 2)
    ax.set_aspect("equal")
    draw_region(ax, [lp.vertices + (r, 0.0) for lp in b0.loops], label=None, lw=0.7)
    draw_agent(ax, (r, 0), 0.0, S.DEFENDER, arrow=2.0, size=3.2, zorder=7)
    draw_agent(ax, (r + p.rho_A, 0), math.pi, S.INTRUDER, arrow=0.0, size=3.2, zorder=7)
    ax.plot(r + meet_offset, 0, "x", color="k", ms=4, mew=0.9, zorder=8)
    near = b0.closest_to((-r, 0.0))
    far = b0.farthest_from((-r, 0.0))
    dmin = 0.0 if near.inside else near.distance
    ax.plot(near.point[0] + r, near.point[1], "o", ms=2.2, color=S.TARGET_EDGE, zorder=8)
    ax.plot(far.point[0] + r, far.point[1], "o", ms=2.2, color=S.TSR_EDGE, zorder=8)
    txt = (f"$r={r:.2f}\\in[{interval[0]:.2f}, {interval[1]:.2f}]$\n"
           f"min$|\\mathbf{{x}}|$={dmin:.2f}, max$|\\mathbf{{x}}|$={far.distance:.2f}")
    ax.text(0.015, 0.025, txt, transform=ax.transAxes, fontsize=5.0, va="bottom", ha="left",
            bbox=dict(boxstyle="square,pad=0.15", fc="white", ec="none", alpha=0.85), zorder=10)
    title = outcome
    if p.rho_T != _common.params().rho_T:
        title += f" ($\\rho_T={p.rho_T:g}$)"
    ax.set_title(title, fontsize=7, pad=2)
    ax.set_xticks([])
    ax.set_yticks([])


def make(out_dir: str | Path, quick: bool = False, cache: dict | None = None) -> list[Path]:
    """Draw Fig. 4 into ``out_dir``; returns the files written (pdf, png)."""
    b0 = base_boundary(cache, quick)
    an = _common.analysis(cache)
    readings = list(an.readings)
    fig, axes = plt.subplots(len(readings), len(OUTCOMES),
                             figsize=(S.DOUBLE, 1.02 * len(readings) + 0.45), squeeze=False)
    for row, reading in zip(axes, readings, strict=True):
        chosen = choose(reading, b0)
        er_ho = engagement_radius(_common.params(), "head-on")
        meet = er_ho.closest_point[0] - er_ho.r_D  # straight meeting point ahead of the defender
        for ax, outcome in zip(row, OUTCOMES, strict=True):
            if outcome not in chosen:
                ax.text(0.5, 0.5, f"{outcome}:\nno configuration found", ha="center",
                        va="center", transform=ax.transAxes, fontsize=6)
                ax.set_xticks([])
                ax.set_yticks([])
                continue
            p, r, interval = chosen[outcome]
            _panel(ax, b0, p, r, reading, interval, outcome, meet)
        rd = an[reading].r_D
        row[0].set_ylabel(f"{reading}\n$r_D^*$ = " + ("undefined" if rd is None else f"{rd:.2f}"),
                          fontsize=7)
    handles = [
        plt.Line2D([], [], marker="o", color=S.DEFENDER, ls="none", ms=3.5, label="defender"),
        plt.Line2D([], [], marker="o", color=S.INTRUDER, ls="none", ms=3.5, label="intruder"),
        Patch(facecolor=S.C_FILL, edgecolor=S.C_EDGE,
                                     label="$\\mathcal{C}(\\xi_A,\\xi_D)$"),
        Patch(facecolor=S.TARGET_FILL, edgecolor=S.TARGET_EDGE,
                                     label="target"),
        plt.Line2D([], [], color=S.TSR_EDGE, label="TSR boundary"),
        plt.Line2D([], [], marker="x", color="k", ls="none", ms=4,
                   label="straight meeting point"),
        (plt.Line2D([], [], marker="o", color=S.TARGET_EDGE, ls="none", ms=2.5),
         plt.Line2D([], [], marker="o", color=S.TSR_EDGE, ls="none", ms=2.5)),
    ]
    labels = [h.get_label() for h in handles[:-1]] + [
        "closest / farthest point of $\\mathcal{C}$ from the target centre"]
    fig.legend(handles, labels, loc="outside lower center", ncol=7, fontsize=5.8,
               handlelength=1.3, columnspacing=1.0,
               handler_map={tuple: HandlerTuple(ndivide=None, pad=0.4)})
    return S.save(fig, out_dir, NAME)
