"""One style for everything the toolkit draws: sizes, fonts, colours, line weights.

Importing this module sets the shared rcParams (:func:`apply`), so every figure made
afterwards (:func:`paper_figures.canvas.new_figure`) carries them. Three sizes
(:data:`SIZES`, ``dubins-defense figures --size``):

- ``column``: one column of the IEEE two-column template, 3.5 in wide;
- ``page``: the full text width, 7.16 in;
- ``slides``: the page layout with every font 1.25 times larger (and legends in fewer
  columns), so that text projected on a slide stays readable.

Each paper figure has a natural size (its module's ``SIZE``); :func:`styled` draws it at
that size or at the one asked for, inside the size's rcParams. Fonts: DejaVu Serif and its
mathtext, both bundled with matplotlib (the same glyphs on every machine); PDF embeds them
as TrueType (``pdf.fonttype`` 42) and SVG draws glyphs as paths, so neither needs a font
installed where it is opened. Colours: the paper's colour code (defender blue, intruder red,
target green, TSR brown, guarding arc pink, L yellow, U dark green) taken from the
Okabe-Ito palette, which stays distinct under the common colour-vision deficiencies.
The readings' titles take their names from :mod:`reach.game.readings`.
"""

from __future__ import annotations

import functools
import logging
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import matplotlib
import matplotlib.colors
from cycler import cycler

from reach.game.readings import HEAD_ON, POINTWISE

__all__ = [
    "ARC",
    "ARC_L",
    "ARC_U",
    "C_EDGE",
    "C_FILL",
    "DEFENDER",
    "DEFENDER_GAMES",
    "DOUBLE",
    "GAME_COLOURS",
    "INTRUDER",
    "INTRUDER_DASH",
    "INTRUDER_GAMES",
    "KEY_GREY",
    "MC_MEAN",
    "MC_THEORY",
    "MC_TRIAL",
    "NOTE_SIZE",
    "OKABE_ITO",
    "PREVIEW",
    "READING_LABEL",
    "READING_SHORT",
    "SENSING_FILL",
    "SINGLE",
    "SIZES",
    "TARGET_EDGE",
    "TARGET_FILL",
    "TSR_EDGE",
    "TSR_FILL",
    "FigureSize",
    "apply",
    "chars",
    "fs",
    "rc_size",
    "size_named",
    "styled",
    "tint",
    "wrap",
]

#: Width of one IEEE column and of the full text (inches).
SINGLE = 3.5
DOUBLE = 7.16

#: The Okabe-Ito palette (Okabe and Ito, "Color Universal Design", 2008): black, orange,
#: sky blue, bluish green, yellow, blue, vermillion, reddish purple.
OKABE_ITO = ("#000000", "#e69f00", "#56b4e9", "#009e73", "#f0e442", "#0072b2", "#d55e00",
             "#cc79a7")

# Agents and regions (the paper's colour code, in Okabe-Ito hues where the paper names one).
DEFENDER = "#0072b2"  # blue
INTRUDER = "#d55e00"  # vermillion: the paper's red
TARGET_FILL = "#b7e1a1"  # light green
TARGET_EDGE = "#2e7d32"
TSR_EDGE = "#8c510a"  # brown
TSR_FILL = "#f3e6cf"
SENSING_FILL = "#f6cdb5"  # a tint of the intruder's colour: its sensing disk
C_EDGE = "black"  # the dominance region C: black line, light fill
C_FILL = "#d9d9d9"
ARC = "#cc79a7"  # reddish purple: the paper's pink guarding arc
ARC_L = "#e69f00"  # orange: the paper's yellow L
ARC_U = "#009e73"  # bluish green: the paper's dark green U
MC_TRIAL = "#b3b3b3"  # grey per-trial curves
MC_MEAN = "#c51b7d"  # the paper's magenta empirical mean
MC_THEORY = "#0096c7"  # the paper's cyan theory (darker than sky blue, to read on white)

#: Per-game colours of the trajectories (paper, Fig. 8): defender blue, teal, cyan;
#: intruders red, purple, orange (kept for readers who compare with the paper's caption).
DEFENDER_GAMES = ("#1f4fbf", "#008080", "#00b7d6")
INTRUDER_GAMES = ("#d62728", "#7b3294", "#f28e00")

#: How each reading of r_D* is named in titles.
READING_LABEL = {
    POINTWISE: "pointwise reading (all of $\\mathcal{C}$)",
    HEAD_ON: "head-on reading (paper's numbers)",
}
#: ... and where room is short (row headers, legends).
READING_SHORT = {POINTWISE: "pointwise", HEAD_ON: "head-on"}

# Trajectory figures (Fig. 8, ``simulate --plot``): one colour per game, from the Okabe-Ito
# palette without black and yellow (too light on white), the agent told by the line style
# (defender solid, intruder dashed); legend keys in neutral grey. Games beyond the palette
# are drawn in light grey (no colour is used twice).
GAME_COLOURS = ("#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9")
INTRUDER_DASH = (0, (4, 1.6))
KEY_GREY = "0.35"
#: Colour of the note that marks a reduced (quick) preview of a figure.
PREVIEW = "#b2182b"

_BASE = {  # the paper's sizes (points); a FigureSize scales them
    "font.size": 8.0,
    "axes.titlesize": 8.0,
    "axes.labelsize": 8.0,
    "xtick.labelsize": 7.0,
    "ytick.labelsize": 7.0,
    "legend.fontsize": 6.5,
    "legend.title_fontsize": 6.5,
    "figure.titlesize": 8.0,
    "figure.labelsize": 8.0,
}
_RC = {
    **_BASE,
    "legend.frameon": True,
    "legend.framealpha": 0.9,
    "legend.edgecolor": "0.8",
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
    "svg.fonttype": "path",
    "savefig.dpi": 300,
    "figure.dpi": 150,
    "figure.constrained_layout.use": True,
    "image.cmap": "viridis",
    # series without a colour of their own: the Okabe-Ito hues, black last
    "axes.prop_cycle": cycler(color=[*OKABE_ITO[5:], *OKABE_ITO[1:5], OKABE_ITO[0]]),
}

#: Relative sizes of the small texts (times ``font.size``): :func:`fs`.
_RELATIVE = {"text": 1.0, "note": 0.8125, "small": 0.75, "tiny": 0.6875, "big": 1.25}
#: Font size (points) of explanatory notes at the paper's size (``fs("note")`` scales).
NOTE_SIZE = _BASE["font.size"] * _RELATIVE["note"]


@dataclass(frozen=True)
class FigureSize:
    """A size the figures are drawn at.

    Attributes
    ----------
    name : str
        ``column``, ``page`` or ``slides``.
    width : float
        Figure width (inches).
    font_scale : float
        Every font size of the style times this.
    """

    name: str
    width: float
    font_scale: float

    @property
    def narrow(self) -> bool:
        """True for a column-wide figure: panels side by side at page width go one under
        another."""
        return self.width < 0.75 * DOUBLE

    def figsize(self, height: float) -> tuple[float, float]:
        """(width, height) in inches of a figure ``height`` tall at the paper's font size:
        taller by the font scale, room for the larger texts (a figure that fits its height
        to the drawing, :func:`paper_figures.canvas.fit_height`, then drops what is left)."""
        return (self.width, height * self.font_scale)

    def columns(self, n: int) -> int:
        """How many legend columns take the room of ``n`` at the paper's font size."""
        return max(1, round(n / self.font_scale))

    def rc(self) -> dict[str, Any]:
        """The rcParams of the style at this size."""
        return {**_RC, **{k: v * self.font_scale for k, v in _BASE.items()}}


#: The sizes by name (``--size``).
SIZES: dict[str, FigureSize] = {
    "column": FigureSize("column", SINGLE, 1.0),
    "page": FigureSize("page", DOUBLE, 1.0),
    "slides": FigureSize("slides", DOUBLE, 1.25),
}


def size_named(name: str | FigureSize) -> FigureSize:
    """The :class:`FigureSize` called ``name`` (a FigureSize is returned as it is).

    Raises
    ------
    ValueError
        ``name`` is not a key of :data:`SIZES`.
    """
    if isinstance(name, FigureSize):
        return name
    if name not in SIZES:
        raise ValueError(f"size must be one of {', '.join(SIZES)}, got {name!r}")
    return SIZES[name]


def apply(size: str | FigureSize = "page") -> None:
    """Set the shared rcParams at ``size`` (idempotent)."""
    matplotlib.rcParams.update(size_named(size).rc())


def rc_size(key: str) -> float:
    """The shared font size (points) of the rcParams entry ``key`` (e.g. ``"axes.titlesize"``).

    For artists that take a size but not an rcParams name (a sub-figure's title). The sizes
    of :func:`apply` are numbers, so no name such as ``"large"`` has to be resolved.
    """
    return float(matplotlib.rcParams[key])


def fs(kind: str = "text") -> float:
    """Font size (points) of a kind of text at the size in force: ``text`` (the base size),
    ``note`` (explanations, numbers under panels), ``small`` (dense labels), ``tiny``, or
    ``big`` (node names)."""
    return float(matplotlib.rcParams["font.size"]) * _RELATIVE[kind]


def tint(colour: str, amount: float) -> tuple[float, float, float]:
    """``colour`` mixed with white: ``amount`` 0 is the colour, 1 is white."""
    r, g, b = matplotlib.colors.to_rgb(colour)
    return (r + (1 - r) * amount, g + (1 - g) * amount, b + (1 - b) * amount)


def chars(width: float, kind: str = "note") -> int:
    """About how many characters of the text ``kind`` (:func:`fs`) fit ``width`` inches."""
    return max(20, int(width * 72.0 / (0.58 * fs(kind))))  # DejaVu Serif: ~0.58 em a character


def _visible(word: str) -> int:
    """About how many characters ``word`` shows: mathtext commands and markup count little."""
    return len(re.sub(r"\\[a-zA-Z]+|[{}$^_\\]", "", word)) + word.count("\\mathcal")


def wrap(text: str, width: int) -> str:
    """``text`` broken into lines of at most ``width`` characters (a longer word keeps its
    line) at spaces outside mathtext (``$...$`` stays whole); existing line breaks kept."""
    out = []
    for para in text.split("\n"):
        words, line, inside = [], "", False
        for ch in para:  # split at spaces outside $...$
            if ch == "$":
                inside = not inside
            if ch == " " and not inside:
                words.append(line)
                line = ""
            else:
                line += ch
        words.append(line)
        cur, cur_len = "", 0
        for w in words:
            n = _visible(w)
            if cur and cur_len + 1 + n > width:
                out.append(cur)
                cur, cur_len = w, n
            else:
                cur, cur_len = (f"{cur} {w}", cur_len + 1 + n) if cur else (w, n)
        out.append(cur)
    return "\n".join(out)


def styled(natural: str) -> Callable:
    """Decorate a figure's ``draw(..., size)``: it runs inside the rcParams of its size.

    The decorated function takes ``size=None`` (the figure's ``natural`` size, a name of
    :data:`SIZES` or a :class:`FigureSize`) and is called with the :class:`FigureSize`.
    The figure is drawn once inside the rcParams, so the tick labels, which matplotlib
    makes at the first draw, take the size's fonts too.
    """
    size_named(natural)

    def wrap(fn: Callable) -> Callable:
        @functools.wraps(fn)
        def draw(*args: Any, size: str | FigureSize | None = None, **kwargs: Any):
            sz = size_named(natural if size is None else size)
            with matplotlib.rc_context(sz.rc()):
                fig = fn(*args, size=sz, **kwargs)
                fig.canvas.draw()
            return fig

        draw.natural_size = natural
        return draw

    return wrap


# fontTools, which subsets the embedded fonts of a PDF, warns about the creation dates of
# matplotlib's bundled DejaVu fonts (stored as Unix times) on every save: nothing to act on.
logging.getLogger("fontTools.ttLib.tables._h_e_a_d").setLevel(logging.ERROR)

apply()
