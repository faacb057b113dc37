"""The README's picture: the dominance region C at the paper's engagement, with the readings' radii.

Run from the repository root (about a minute: the guaranteed reading runs lattice searches)::

    python docs/readme_figure.py

It writes ``docs/images/dominance_paper_engagement.png``. Computed with the public API
(:func:`reach.analyze` under all three readings, :func:`reach.head_on`,
:func:`reach.game.head_on_breach`), drawn with :mod:`paper_figures`. Head-on local frame:
the target disk at the origin, the defender at (r, 0) heading +x, the intruder at
(r + rho_A, 0) heading -x, with r the head-on reading's r_D* (8.333, the radius implied by
the paper's printed t_A* = 23.33). The dashed circles are the three readings' r_D*.
"""

from __future__ import annotations

import math
from pathlib import Path

from matplotlib.patches import Circle

import reach
from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import draw_agent, draw_arena, draw_path, draw_region
from reach.game import head_on_breach

OUT = Path(__file__).resolve().parent / "images" / "dominance_paper_engagement.png"
RADIUS_STYLE = {"pointwise": ("0.25", (0, (5, 2))), "head-on": (S.DEFENDER, (0, (2, 1.5))),
                "guaranteed": ("#1b5e20", (0, (6, 2, 1, 2)))}


def main() -> Path:
    """Compute, draw and write the picture; returns its path."""
    params = reach.GameParams.paper()
    analysis = reach.analyze(params, "all")
    r = analysis["head-on"].r_D
    engagement = reach.head_on(params, r)
    C = engagement.region("local").boundary()
    breach = head_on_breach(engagement).best

    fig = new_figure(figsize=(S.DOUBLE, 0.5 * S.DOUBLE))
    full, zoom = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.0, 1.45]})
    for ax in (full, zoom):
        draw_arena(ax, params, labels=ax is full)
        draw_region(ax, [loop.vertices for loop in C.loops],
                    label=f"$\\mathcal{{C}}$ at the head-on engagement r = {r:.3f}"
                    if ax is full else None)
        for name, res in analysis.readings.items():
            colour, dash = RADIUS_STYLE[name]
            ax.add_patch(Circle((0, 0), res.r_D, fill=False, ec=colour, ls=dash, lw=0.9,
                                zorder=4))
            if ax is full:
                ax.plot([], [], color=colour, ls=dash, lw=0.9,
                        label=f"{name} $r_D^*$ = {res.r_D:.2f}")
        draw_path(ax, breach.path, color="#e7298a", lw=1.4, zorder=6,
                  label=f"certified breach path, margin {breach.value:+.3f}"
                  if ax is full else None)
        draw_agent(ax, engagement.xi_D_local[:2], 0.0, S.DEFENDER, arrow=1.2, size=3.5,
                   label="defender" if ax is full else None)
        draw_agent(ax, engagement.xi_A_local[:2], math.pi, S.INTRUDER, arrow=1.2, size=3.5,
                   label="intruder" if ax is full else None)
        ax.set_aspect("equal")
        ax.set_xlabel("x (head-on local frame)")
    lim = params.r_spawn + 1.0
    full.set_xlim(-lim, lim)
    full.set_ylim(-lim, lim)
    full.set_ylabel("y")
    full.set_title("the readings' radii $r_D^*$", fontsize=8)
    zoom.set_xlim(-6.0, 16.0)
    zoom.set_ylim(-7.0, 7.0)
    zoom.set_title("the engagement: C covers the target centre", fontsize=8)
    fig.legend(loc="outside lower center", ncol=3, fontsize=6.5)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(OUT, dpi=150, bbox_inches="tight")
    return OUT


if __name__ == "__main__":
    print(main())
