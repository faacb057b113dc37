"""The subcommands of ``dubins-defense``, a module per group; :mod:`experiments.cli` builds
the parser from them and dispatches.

- :mod:`~experiments.commands.args`: shared argument types, the game-parameter flags,
  ``--reading`` from the registry, printing a result (:mod:`experiments.present`);
- :mod:`~experiments.commands.game`: ``path``, ``analyze``, ``check``;
- :mod:`~experiments.commands.simulation`: ``simulate``, ``montecarlo``;
- :mod:`~experiments.commands.studies`: ``validate``, ``sweep``, ``guaranteed``,
  ``guaranteed-study``, ``bench``, ``figures``;
- :mod:`~experiments.commands.explore`: ``explore`` (the live explorer, the package ``explorer``).
- :mod:`~experiments.commands.capture`: ``capture-study`` (issue 21, the capture radius).
"""
