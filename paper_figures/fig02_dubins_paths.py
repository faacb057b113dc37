"""Fig. 2: Dubins shortest paths.

Left: the final heading free (:func:`reach.dubins.path_to_point`): a CS path to a point
outside the turning circles, and a CC path to a point inside the left turning circle (where
CS does not exist). Right: the final heading fixed (:func:`reach.dubins.path_to_pose`): a CSC
path. Turning circles (radius R) dashed; arrows are the initial and final headings. The words
drawn are the ones the toolkit returns (named in the legends). Unit turning radius.
"""

from __future__ import annotations

import math
from pathlib import Path

from reach.dubins import path_to_point, path_to_pose

from . import style as S
from .plots import arc_circle, draw_agent, draw_path, turning_circles
from .style import plt

NAME = "fig02_dubins_paths"
R = 1.0
START = (0.0, 0.0, math.pi / 2)
POINT_CS = (3.4, 2.6)
POINT_CC = (-1.35, 0.45)  # inside the left turning circle (centre (-1, 0))
POSE = (3.2, 2.2, -math.pi / 3)


def _arc_circles(ax, path, color):
    """The turning circle of every arc of ``path`` (dashed, in the path's colour)."""
    s = 0.0
    for kind, seg in zip(path.word, path.segments, strict=True):
        if kind in "LR" and seg > 1e-9:
            arc_circle(ax, path.at(s), path.radius, kind, color=color, alpha=0.6)
        s += seg


def make(out_dir: str | Path, quick: bool = False, cache: dict | None = None) -> list[Path]:
    """Draw Fig. 2 into ``out_dir``; returns the files written (pdf, png)."""
    fig, axes = plt.subplots(1, 2, figsize=(S.SINGLE, 1.8), sharey=True)
    cs = path_to_point(START, POINT_CS, R)
    cc = path_to_point(START, POINT_CC, R)
    csc = path_to_pose(START, POSE, R)
    ax = axes[0]
    turning_circles(ax, START, R)
    for path, color in ((cs, S.DEFENDER), (cc, "#7b3294")):
        _arc_circles(ax, path, color)
        draw_path(ax, path, color=color, lw=1.2, label=f"{path.word}, free $\\psi_f$",
                  zorder=4)
        end = path.end
        draw_agent(ax, end[:2], end[2], color, arrow=0.7, size=3.0, marker="s")
    draw_agent(ax, START[:2], START[2], "k", arrow=0.8, size=3.5)
    ax.text(0.15, -0.35, "$\\mathbf{x}_0,\\psi_0$", fontsize=7, ha="left", va="top")
    ax.text(POINT_CS[0], POINT_CS[1] + 0.35, "$\\mathbf{x}_f$", fontsize=7, ha="center",
            va="bottom", color=S.DEFENDER)
    ax.text(POINT_CC[0] - 0.2, POINT_CC[1] - 0.1, "$\\mathbf{x}_f'$", fontsize=7, ha="right",
            va="top", color="#7b3294")
    ax.set_title("final heading free", fontsize=7.5)
    ax = axes[1]
    turning_circles(ax, START, R)
    turning_circles(ax, POSE, R, color="0.7")
    _arc_circles(ax, csc, S.DEFENDER)
    draw_path(ax, csc, color=S.DEFENDER, lw=1.2, label=f"{csc.word}, fixed $\\psi_f$",
              zorder=4)
    draw_agent(ax, START[:2], START[2], "k", arrow=0.8, size=3.5)
    draw_agent(ax, POSE[:2], POSE[2], S.DEFENDER, arrow=0.8, size=3.0, marker="s")
    ax.text(0.15, -0.35, "$\\mathbf{x}_0,\\psi_0$", fontsize=7, ha="left", va="top")
    ax.text(POSE[0] + 0.3, POSE[1] + 0.3, "$\\mathbf{x}_f,\\psi_f$", fontsize=7, ha="left",
            va="bottom", color=S.DEFENDER)
    ax.set_title("final heading fixed", fontsize=7.5)
    for ax in axes:
        ax.set_xlim(-2.4, 5.0)
        ax.set_ylim(-1.6, 4.0)
        ax.set_aspect("equal")
        ax.tick_params(labelsize=6)
        ax.legend(loc="upper left", fontsize=5.8, handlelength=1.2, borderpad=0.25)
        ax.set_xlabel("$x/R$", fontsize=7)
    axes[0].set_ylabel("$y/R$", fontsize=7)
    return S.save(fig, out_dir, NAME)
