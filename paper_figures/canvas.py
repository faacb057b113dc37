"""New figures that belong to no pyplot state, and their height fitted to what they hold.

Every drawing function of :mod:`paper_figures` returns a :class:`matplotlib.figure.Figure`
made by :func:`new_figure`, with its own Agg canvas (rendering without a display). pyplot
does not know these figures, so nothing has to close them and nothing selects a backend; the
caller saves them (``fig.savefig(path)``, the format from the suffix) and drops them. The
rcParams in force when the figure is made apply (:mod:`paper_figures.style` sets the
paper's).

:func:`fit_height` removes the empty bands that equal-aspect panels leave in a figure of a
given width: the width is the column's or the page's, the height follows the drawing.
"""

from __future__ import annotations

from typing import Any

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

__all__ = ["fit_height", "new_figure"]

FIT_PAD = 0.04  # inches kept around the drawing by fit_height
FIT_ROUNDS = 4  # the layout moves a little each time the height changes


def new_figure(**kwargs: Any) -> Figure:
    """A :class:`~matplotlib.figure.Figure` with an Agg canvas.

    Parameters
    ----------
    **kwargs
        Passed to :class:`~matplotlib.figure.Figure` (``figsize`` in inches, ``layout``, ...).

    Returns
    -------
    Figure
        The figure, outside pyplot.
    """
    fig = Figure(**kwargs)
    FigureCanvasAgg(fig)
    return fig


def fit_height(fig: Figure, *, pad: float = FIT_PAD) -> Figure:
    """Shrink or grow the height of ``fig`` (its width kept) to the extent of its drawing.

    The figure must use a layout engine (constrained layout, the style's default) so that
    its axes follow the new height; equal-aspect axes are then as wide as before and the
    empty bands above and below them are gone. Call it before
    :func:`paper_figures.label_placement.settle`, which fixes the layout.

    Parameters
    ----------
    fig : Figure
        A complete figure.
    pad : float
        Margin kept around the drawing (inches).

    Returns
    -------
    Figure
        ``fig``, resized.
    """
    w = fig.get_figwidth()
    for _ in range(FIT_ROUNDS):
        fig.canvas.draw()
        box = fig.get_tightbbox(fig.canvas.get_renderer())
        want = box.height + 2 * pad
        if abs(want - fig.get_figheight()) < 0.01:
            break
        fig.set_size_inches(w, want)
    return fig
