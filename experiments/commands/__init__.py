"""The subcommands of ``dubins-defense``, a module per group; :mod:`experiments.cli` builds
the parser from them and dispatches.

- :mod:`~experiments.commands.args`: shared argument types, the game-parameter flags,
  ``--reading`` from the registry, printing a result (:mod:`experiments.present`);
- :mod:`~experiments.commands.game`: ``path``, ``analyze``, ``check``;
- :mod:`~experiments.commands.simulation`: ``simulate``, ``montecarlo``;
- :mod:`~experiments.commands.validate`: ``validate``;
- :mod:`~experiments.commands.guaranteed`: ``guaranteed``, ``guaranteed-study``;
- :mod:`~experiments.commands.sweep`: ``sweep``;
- :mod:`~experiments.commands.studies`: ``bench``, ``figures``;
- :mod:`~experiments.commands.explore`: ``explore`` (the live explorer, the package ``explorer``);
- :mod:`~experiments.commands.capture`: ``capture-study`` (the capture radius);
- :mod:`~experiments.commands.density`: ``density-study`` (the arrival angle's law), and
  :mod:`~experiments.commands.arrivals_args` the ``--arrivals-density`` flag;
- :mod:`~experiments.commands.holonomic`: ``holonomic-study`` (what the turning constraints
  cost);
- :mod:`~experiments.commands.outputs`, :mod:`~experiments.commands.limits`,
  :mod:`~experiments.commands.resume`, :mod:`~experiments.commands.runtime`: output paths,
  sizes, kept work and the behaviour of a long command (progress, Ctrl-C, ``--json`` and
  ``--quiet``);
- :mod:`~experiments.commands.heavy`: the modules a command needs once its input is checked,
  each imported on first use (the parser imports none of them).
"""
