"""One style for every paper figure: IEEE two-column sizes, fonts, colours.

Importing this module sets the shared rcParams (:func:`apply`), so every figure made
afterwards (:func:`paper_figures.canvas.new_figure`) carries them. Sizes follow the IEEE
two-column template: a single column is 3.5 in wide, the full text width 7.16 in. The
readings' titles take their names from :mod:`reach.game.readings`.
"""

from __future__ import annotations

import matplotlib

from reach.game.readings import HEAD_ON, POINTWISE

__all__ = [
    "GAME_COLOURS",
    "INTRUDER_DASH",
    "KEY_GREY",
    "PREVIEW",
    "ARC",
    "ARC_L",
    "ARC_U",
    "C_EDGE",
    "C_FILL",
    "DEFENDER",
    "DEFENDER_GAMES",
    "DOUBLE",
    "INTRUDER",
    "INTRUDER_GAMES",
    "MC_MEAN",
    "MC_THEORY",
    "MC_TRIAL",
    "NOTE_SIZE",
    "READING_LABEL",
    "SENSING_FILL",
    "SINGLE",
    "TARGET_EDGE",
    "TARGET_FILL",
    "TSR_EDGE",
    "TSR_FILL",
    "apply",
    "rc_size",
]

#: Width of one IEEE column and of the full text (inches).
SINGLE = 3.5
DOUBLE = 7.16

# Agents and regions (the paper's colour code).
DEFENDER = "#1f4fbf"  # blue
INTRUDER = "#d62728"  # red
TARGET_FILL = "#b7e1a1"  # green
TARGET_EDGE = "#2e7d32"
TSR_EDGE = "#8c510a"  # brown
TSR_FILL = "#f3e6cf"
SENSING_FILL = "#f8c9c4"  # light red: the intruder's sensing disk
C_EDGE = "black"  # the dominance region C: black line, light fill
C_FILL = "#d9d9d9"
ARC = "#d01c8b"  # magenta: guarding arc
ARC_L = "#e6a800"  # yellow: its lower end angle L
ARC_U = "#00572a"  # dark green: its upper end angle U
MC_TRIAL = "#b3b3b3"  # grey per-trial curves
MC_MEAN = "#e7298a"  # magenta empirical mean
MC_THEORY = "#00bcd4"  # cyan theory

#: Per-game colours of the trajectories (paper, Fig. 8): defender blue, teal, cyan;
#: intruders red, purple, orange; cycled for longer sequences.
DEFENDER_GAMES = ("#1f4fbf", "#008080", "#00b7d6")
INTRUDER_GAMES = ("#d62728", "#7b3294", "#f28e00")

#: How each reading of r_D* is named in titles.
READING_LABEL = {
    POINTWISE: "pointwise reading (all of $\\mathcal{C}$)",
    HEAD_ON: "head-on reading (paper's numbers)",
}

_RC = {
    "font.size": 8,
    "axes.titlesize": 8,
    "axes.labelsize": 8,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "legend.fontsize": 6.5,
    "legend.frameon": True,
    "legend.framealpha": 0.9,
    "legend.borderpad": 0.3,
    "legend.handlelength": 1.6,
    "lines.linewidth": 1.0,
    "lines.markersize": 4,
    "axes.linewidth": 0.6,
    "xtick.major.width": 0.6,
    "ytick.major.width": 0.6,
    "xtick.major.size": 2.5,
    "ytick.major.size": 2.5,
    "font.family": "serif",
    "font.serif": ["DejaVu Serif"],
    "mathtext.fontset": "dejavuserif",
    "pdf.fonttype": 42,
    "ps.fonttype": 42,
    "savefig.dpi": 300,
    "figure.dpi": 150,
    "figure.constrained_layout.use": True,
}


def apply() -> None:
    """Set the shared rcParams (idempotent)."""
    matplotlib.rcParams.update(_RC)


apply()


# Sizes of the small texts, so that every figure uses the same.

#: Font size (points) of explanatory notes and of the numbers printed under panels.
NOTE_SIZE = 6.5


def rc_size(key: str) -> float:
    """The shared font size (points) of the rcParams entry ``key`` (e.g. ``"axes.titlesize"``).

    For artists that take a size but not an rcParams name (a sub-figure's title). The sizes
    of :func:`apply` are numbers, so no name such as ``"large"`` has to be resolved.
    """
    return float(matplotlib.rcParams[key])


# Trajectory figures (Fig. 8, ``simulate --plot``): one colour per game, from the Okabe-Ito
# palette (distinct under the common colour-vision deficiencies), cycled; the agent is told
# by the line style (defender solid, intruder dashed); legend keys in neutral grey.
GAME_COLOURS = ("#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9")
INTRUDER_DASH = (0, (4, 1.6))
KEY_GREY = "0.35"
#: Colour of the note that marks a reduced (quick) preview of a figure.
PREVIEW = "#b2182b"
