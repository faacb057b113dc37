"""The paper's figures: draw each from its inputs, write its images and its caption.

``make_figures(out, only=None, quick=False, size=None)`` writes ``figNN_name`` .pdf, .svg
(fonts embedded), .png and .txt (the caption) for the figures :data:`FIGURES`
(``dubins-defense figures`` wraps it). The inputs are computed by
:class:`experiments.studies.figure_inputs.FigureInputs` with the public API of the toolkit;
:mod:`paper_figures` only draws them (``figNN.draw(...) -> Figure``) and writes each
figure's caption from the same results (``figNN.caption(...)``: what it shows, which
reading, which parameters, how it differs from the paper's figure). Every file is written
atomically (:func:`experiments.io.save_figure`). ``quick`` takes the reduced inputs and
writes the PNGs at :data:`QUICK_DPI` instead of the style's 300 dots per inch (most of the
time of the figures other than 3 and 9 is their drawing and writing); ``size`` one of
:data:`paper_figures.style.SIZES` (default each figure's own).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from pathlib import Path

from matplotlib import rc_context
from matplotlib.figure import Figure

from experiments.io import atomic_write, save_figure
from experiments.studies.figure_inputs import (
    MONTE_CARLO,
    PAPER_FIG8_TIMES,
    PATH_RADIUS,
    PATH_START,
    POINT_CC,
    POINT_CS,
    POSE,
    FigureInputs,
    simulation_problems,
)
from paper_figures import (
    fig01_setting,
    fig02_dubins_paths,
    fig03_reachable_sets,
    fig04_outcomes,
    fig05_critical,
    fig06_capture_and_arc,
    fig07_markov,
    fig08_trajectories,
    fig09_montecarlo,
)
from paper_figures.style import size_named
from reach.dubins import path_to_point, path_to_pose
from reach.params import GameParams

__all__ = [
    "CAPTION",
    "DEFAULT_OUT",
    "FIGURES",
    "FORMATS",
    "OUTPUTS",
    "QUICK_DPI",
    "draw_figure",
    "figure_caption",
    "make_figures",
]

_MODULES = (fig01_setting, fig02_dubins_paths, fig03_reachable_sets, fig04_outcomes,
            fig05_critical, fig06_capture_and_arc, fig07_markov, fig08_trajectories,
            fig09_montecarlo)
FIGURES: dict[int, str] = {n: mod.NAME for n, mod in enumerate(_MODULES, start=1)}
"""Figure number -> file stem (``figNN_name``)."""
FORMATS = ("pdf", "svg", "png")
"""The image files written per figure, by suffix (PDF and SVG with their fonts embedded)."""
CAPTION = "txt"
"""Suffix of the caption file written beside each figure's images."""
OUTPUTS = (*FORMATS, CAPTION)
"""Every file written per figure, by suffix, in order."""
DEFAULT_OUT = Path("paper_figures/out")
"""Default output folder, relative to the working directory."""
QUICK_DPI = 150
"""PNG resolution of a quick preview (dots per inch; full: the style's 300)."""


def _paths(x: FigureInputs) -> tuple:
    return (path_to_point(PATH_START, POINT_CS, PATH_RADIUS),
            path_to_point(PATH_START, POINT_CC, PATH_RADIUS),
            path_to_pose(PATH_START, POSE, PATH_RADIUS))


# figure number -> its inputs: (positional, keyword) arguments of the module's draw and caption
_ARGS: dict[int, Callable[[FigureInputs], tuple[tuple, dict]]] = {
    1: lambda x: ((x.params,), {}),
    2: lambda x: (_paths(x), {}),
    3: lambda x: (x.reachable_sets, {}),
    4: lambda x: ((x.outcomes, x.analysis), {}),
    5: lambda x: ((x.critical, x.params), {}),
    6: lambda x: ((x.analysis, x.capture_paths), {}),
    7: lambda x: ((x.analysis,), {}),
    8: lambda x: ((x.simulations,
                   {k: simulation_problems(s) for k, s in x.simulations.items()},
                   PAPER_FIG8_TIMES), {}),
    9: lambda x: ((x.montecarlo, x.analysis),
                  {"planned": MONTE_CARLO[x.quick], "paper": MONTE_CARLO[False]}),
}


def _select(only: Iterable[int] | None) -> list[int]:
    if only is None:
        return sorted(FIGURES)
    nums = []
    for n in only:
        if isinstance(n, bool) or int(n) != n or int(n) not in FIGURES:
            raise ValueError(f"unknown figure {n!r}; the figures are "
                             f"{', '.join(map(str, sorted(FIGURES)))}")
        nums.append(int(n))
    return sorted(set(nums))


def draw_figure(number: int, inputs: FigureInputs, size: str | None = None) -> Figure:
    """Figure ``number`` of :data:`FIGURES`, drawn from ``inputs`` (computed as needed).

    Parameters
    ----------
    number : int
        A figure number of :data:`FIGURES`.
    inputs : FigureInputs
        The results the figures draw.
    size : str, optional
        ``column``, ``page`` or ``slides`` (:data:`paper_figures.style.SIZES`); default the
        figure's own (its module's ``SIZE``).

    Returns
    -------
    Figure
        The matplotlib figure (not written).
    """
    n = _select([number])[0]
    args, kwargs = _ARGS[n](inputs)
    return _MODULES[n - 1].draw(*args, size=size, **kwargs)


def figure_caption(number: int, inputs: FigureInputs) -> str:
    """The caption of figure ``number``, written by its module from the results it draws:
    what it shows, which reading, which parameters, and how it differs from the paper's.

    Parameters
    ----------
    number : int
        A figure number of :data:`FIGURES`.
    inputs : FigureInputs
        The results the figures draw.

    Returns
    -------
    str
        Plain text, the difference from the paper's figure in its last paragraph.
    """
    n = _select([number])[0]
    args, kwargs = _ARGS[n](inputs)
    text = _MODULES[n - 1].caption(*args, **kwargs)
    sizes = "quick preview sizes (figures --quick)" if inputs.quick else "full sizes"
    return f"Fig. {n}. {text}\nComputed at {sizes}.\n"


def make_figures(out: str | Path = DEFAULT_OUT, only: Iterable[int] | None = None,
                 quick: bool = False, *, size: str | None = None,
                 log: Callable[[str], object] | None = None,
                 on_file: Callable[[Path], object] | None = None) -> list[Path]:
    """Compute, draw and write the paper's figures (``figNN_name`` .pdf, .svg, .png, and
    the caption .txt).

    Parameters
    ----------
    out : str or Path
        Output folder, created if needed (default :data:`DEFAULT_OUT`).
    only : iterable of int, optional
        Figure numbers to make (default: all of :data:`FIGURES`). An unknown number raises
        ``ValueError`` before anything is computed or written.
    quick : bool
        Reduced sizes (module docstring), for tests and previews.
    size : str, optional
        ``column``, ``page`` or ``slides`` (:data:`paper_figures.style.SIZES`); default each
        figure's own. An unknown size raises ``ValueError`` before anything is computed.
    log : callable, optional
        Called with one line per figure (number, seconds, files).
    on_file : callable, optional
        Called with each file's path as soon as it is written.

    Returns
    -------
    list of Path
        Every file written, in figure order, in the order of :data:`OUTPUTS`.
    """
    nums = _select(only)
    if size is not None:
        size_named(size)  # a ValueError naming the sizes, before any work
    out = Path(out)
    inputs = FigureInputs(GameParams.paper(), quick)
    files: list[Path] = []
    for n in nums:
        t0 = time.perf_counter()
        fig = draw_figure(n, inputs, size)
        written = []
        with rc_context(size_named(size or _MODULES[n - 1].SIZE).rc()):
            for fmt in FORMATS:
                kw = {"dpi": QUICK_DPI} if quick and fmt == "png" else {}
                written.append(save_figure(fig, out / f"{FIGURES[n]}.{fmt}", **kw))
                if on_file is not None:
                    on_file(written[-1])
        text = figure_caption(n, inputs)
        written.append(atomic_write(out / f"{FIGURES[n]}.{CAPTION}",
                                    lambda tmp, text=text: Path(tmp).write_text(text)))
        if on_file is not None:
            on_file(written[-1])
        files.extend(written)
        if log is not None:
            log(f"fig {n}: {time.perf_counter() - t0:6.1f} s  "
                + ", ".join(p.name for p in written))
    return files
