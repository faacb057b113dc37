"""Monte Carlo studies of the sequential game, with their worker pools and progress.

- :mod:`~experiments.simulation.montecarlo`: :func:`run_montecarlo`, trials of the simulator
  (:func:`reach.game.simulate`, the paper's Algorithm 1 with exact trajectories) or of the
  chain against the chain's percentage(n) (:class:`MonteCarloResult`).
"""
