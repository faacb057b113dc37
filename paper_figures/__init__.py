"""Drawing only: every function reads results and returns a matplotlib Figure.

Nothing here solves, classifies or simulates, and nothing imports :mod:`experiments` or
:mod:`ocp` (an import-linter contract); the inputs are computed by
:mod:`experiments.studies.figures` (the paper's figures, ``dubins-defense figures``) or by
the CLI's subcommands, which also save the figures.

- :mod:`~paper_figures.canvas`: ``new_figure``, a Figure outside pyplot with an Agg canvas;
- :mod:`~paper_figures.style`: the paper's sizes, fonts and colours (set on import);
- :mod:`~paper_figures.plots`: drawing pieces (arena, agents, paths, regions, labels) and the
  simulation / Monte Carlo figures of ``simulate --plot`` and ``montecarlo --plot``;
- :mod:`~paper_figures.label_placement`: point labels placed clear of other texts, markers
  and (as far as possible) the drawn curves, once the layout is fixed;
- ``figNN_*``: the paper's figures, each ``NAME`` (its file stem) and ``draw(...)``;
- :mod:`~paper_figures.guaranteed_plot`, :mod:`~paper_figures.sweep_plot`,
  :mod:`~paper_figures.validate_plot`: the figures of ``guaranteed --plot``, ``sweep`` and
  ``validate``.

``python -m paper_figures`` runs ``dubins-defense figures``.
"""
