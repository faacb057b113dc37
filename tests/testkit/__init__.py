"""Helpers shared by the tests (on ``sys.path`` through pytest's ``pythonpath``):

- :mod:`testkit.waiting`: :func:`~testkit.waiting.wait_until`, a hang guard; the only
  module of the tests that reads a clock (``tests/test_no_clock_races.py`` holds this);
- :mod:`testkit.cli`: the command line in a subprocess, with the modules it imported (so
  that "refused at once" is checked by what the process did, not by how long it took).
"""
