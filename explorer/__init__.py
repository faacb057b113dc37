"""The live explorer: ``dubins-defense explore`` serves a local web page (Panel on a Bokeh
server) to slide the game's parameters and see the exact sets, the readings, the paths, the
chain and the game, computed by the toolkit.

- :mod:`~explorer.scene`: what is shown, computed with :mod:`reach` (never reimplemented);
- :mod:`~explorer.text`: tables, messages (the CLI's wording), the exported file and command;
- :mod:`~explorer.figures`: the Bokeh figures (drawing only); :mod:`~explorer.views` drawing
  into the engagement view and the chain; :mod:`~explorer.picture` the view as PNG or SVG;
- :mod:`~explorer.app`: one session's page and its callbacks; :mod:`~explorer.controls` its
  inputs, :mod:`~explorer.layout` its layout, :mod:`~explorer.share` its URL and exported
  numbers, :mod:`~explorer.background` the guaranteed reading off the interaction path,
  :mod:`~explorer.connection` the lost-connection banner and the exception handler;
  :mod:`~explorer.game_tab` the game's animation, :mod:`~explorer.guaranteed_tab` the
  breach path and G on demand;
- :mod:`~explorer.server`: :func:`~explorer.server.serve`;
  :mod:`~explorer.timing`: the redraw's server time, measured and printed;
  :mod:`~explorer.bench_browser`: input to redraw in a real browser, measured and printed.

Nothing outside this package imports it except ``experiments.commands.explore`` (lazily: the
web framework is the ``explore`` extra, needed by no other command). Importing this package
itself loads no web framework (the G child process imports :mod:`explorer.scene` only).
"""
