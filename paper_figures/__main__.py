"""``python -m paper_figures [--out DIR] [--only 3,5] [--quick]``: ``dubins-defense figures``.

The command line has one parser (:mod:`experiments.cli`), and the figures' inputs are
computed in :mod:`experiments.studies.figure_inputs`; :mod:`paper_figures` only draws and imports
neither. So this entry runs the command line as a script, with the arguments of its
``figures`` subcommand, instead of importing it.
"""

import runpy
import sys

sys.argv = ["dubins-defense", "figures", *sys.argv[1:]]
runpy.run_module("experiments.cli", run_name="__main__", alter_sys=True)
