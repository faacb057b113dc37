"""Experiments on the toolkit: the command line, the simulator, the studies, and how their
results are shown and written.

- :mod:`~experiments.cli`: ``dubins-defense``, the only argument parser; a module per group of
  subcommands in :mod:`~experiments.commands`;
- :mod:`~experiments.simulation`: the game played with exact trajectories, and the Monte Carlo;
- :mod:`~experiments.studies`: validation against the OCPs, sweeps, the guaranteed region and
  its convergence study, the benchmark, the paper's figures;
- :mod:`~experiments.present`: every result as JSON (``to_json``) and text (``to_text``);
- :mod:`~experiments.io`: atomic files, worker processes, progress bars.

Data flows one way: ``commands`` -> ``studies`` / ``simulation`` -> ``reach`` (and ``ocp``);
``commands`` -> ``present`` -> the result types; ``paper_figures`` draws what they return.
"""
