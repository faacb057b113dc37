"""The sequential game played with exact Dubins trajectories, and Monte Carlo studies of it.

- :mod:`~experiments.simulation.simulate`: :func:`simulate` plays the paper's Algorithm 1
  (global frame, absolute times) and checks every event (:class:`Simulation`,
  :class:`GameRecord`);
- :mod:`~experiments.simulation.montecarlo`: :func:`run_montecarlo`, trials of the simulator
  or of the chain against the chain's percentage(n) (:class:`MonteCarloResult`).
"""
