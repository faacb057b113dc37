"""Drawing only: every function reads results and returns a matplotlib Figure.

Nothing here solves, classifies or simulates, and nothing imports :mod:`experiments` or
:mod:`ocp` (an import-linter contract); the inputs are computed by
:mod:`experiments.studies.figure_inputs` (the paper's figures, ``dubins-defense figures``,
written by :mod:`experiments.studies.figures`) or by the CLI's subcommands, which also save
the figures.

- :mod:`~paper_figures.style`: one style for everything drawn: sizes (column, page,
  slides), fonts, the colour-blind-safe palette, line weights (set on import);
- :mod:`~paper_figures.canvas`: ``new_figure``, a Figure outside pyplot with an Agg canvas,
  and ``fit_height``, the height fitted to the drawing at a given width;
- :mod:`~paper_figures.plots`: drawing pieces (arena, agents, paths, regions, arcs);
- :mod:`~paper_figures.label_placement`: point labels placed clear of other texts, markers
  and (as far as possible) the drawn curves, once the layout is fixed;
- ``figNN_*``: the paper's figures, each ``NAME`` (its file stem), ``SIZE`` (its natural
  width), ``draw(..., size=None)`` and ``caption(...)`` (what it shows, which reading and
  parameters, how it differs from the paper's figure);
- :mod:`~paper_figures.trajectory_plot`, :mod:`~paper_figures.montecarlo_plot`,
  :mod:`~paper_figures.guaranteed_plot`, :mod:`~paper_figures.capture_plot`,
  :mod:`~paper_figures.sweep_plot`, :mod:`~paper_figures.validate_plot`: the figures of
  ``simulate --plot``, ``montecarlo --plot``, ``guaranteed --plot``,
  ``capture-study --plot``, ``sweep`` and ``validate``.

``python -m paper_figures`` runs ``dubins-defense figures``.
"""
