"""New figures that belong to no pyplot state: ``new_figure(**kwargs) -> Figure``.

Every drawing function of :mod:`paper_figures` returns a :class:`matplotlib.figure.Figure`
made here, with its own Agg canvas (rendering without a display). pyplot does not know these
figures, so nothing has to close them and nothing selects a backend; the caller saves them
(``fig.savefig(path)``, the format from the suffix) and drops them. The rcParams in force
when the figure is made apply (:mod:`paper_figures.style` sets the paper's).
"""

from __future__ import annotations

from typing import Any

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

__all__ = ["new_figure"]


def new_figure(**kwargs: Any) -> Figure:
    """A :class:`~matplotlib.figure.Figure` with an Agg canvas.

    Parameters
    ----------
    **kwargs
        Passed to :class:`~matplotlib.figure.Figure` (``figsize`` in inches, ``layout``, ...).
    """
    fig = Figure(**kwargs)
    FigureCanvasAgg(fig)
    return fig
