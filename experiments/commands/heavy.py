"""The modules a subcommand needs only once its input is checked, each imported on first use.

This is the command line's one mechanism for lazy imports. ``--help``, a typo or a bad path
must be answered at once and before any work, but the computing modules load the compiled
kernels (numba), CasADi, matplotlib, scipy or tqdm, which take seconds to import. So the
modules of :mod:`experiments.commands` and :mod:`experiments.cli` import only light
modules at their top and no module inside a function; everything else they reach through
this module by a short name of :data:`MODULES`: ``heavy.game.analyze(params)`` imports
:mod:`reach.game` the first time a command reads ``heavy.game``, which it does once its
input has passed the checks. (The packages of ``reach`` re-export their names lazily in the
same way, :func:`reach.exports.lazy_exports`.)

``tests/experiments/test_cli_imports.py`` checks that building the parser imports none of
these modules' heavy dependencies, that no command module imports inside a function, and
that every name here resolves.
"""

from __future__ import annotations

import importlib
from types import ModuleType

__all__ = ["MODULES"]

MODULES = {
    # the computations
    "dubins": "reach.dubins",
    "game": "reach.game",
    "sets": "reach.sets",
    "montecarlo": "experiments.simulation.montecarlo",
    "guaranteed_region": "experiments.studies.guaranteed",
    "guaranteed_study": "experiments.studies.guaranteed_study",
    "capture_study": "experiments.studies.capture_study",
    "density_study": "experiments.studies.density_study",
    "holonomic_study": "experiments.studies.holonomic_study",
    "bench": "experiments.studies.bench",
    "bench_certify": "experiments.studies.bench_certify",
    "figures": "experiments.studies.figures",
    "sweep": "experiments.studies.sweep",
    "validate": "experiments.studies.validate",
    "validate_report": "experiments.studies.validate_report",
    "validate_sets": "experiments.studies.validate_sets",
    # the outputs: kept work, progress, presentation, tables, worker processes
    "checkpoint": "experiments.io.checkpoint",
    "progress": "experiments.io.progress",
    "present": "experiments.present",
    "present_tables": "experiments.present.tables",
    "tables": "experiments.io.tables",
    "workers": "experiments.io.workers",
    # the figures (matplotlib)
    "backend_bases": "matplotlib.backend_bases",
    "capture_plot": "paper_figures.capture_plot",
    "density_plot": "paper_figures.density_plot",
    "guaranteed_plot": "paper_figures.guaranteed_plot",
    "holonomic_plot": "paper_figures.holonomic_plot",
    "montecarlo_plot": "paper_figures.montecarlo_plot",
    "sweep_plot": "paper_figures.sweep_plot",
    "trajectory_plot": "paper_figures.trajectory_plot",
    "validate_plot": "paper_figures.validate_plot",
    # the live explorer (Panel, the explore extra; read by the explore subcommand only)
    "explorer": "explorer.server",
}
"""Short name -> the module it imports on first use (absolute dotted name)."""


def __getattr__(name: str) -> ModuleType:
    target = MODULES.get(name)
    if target is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}: add it to "
                             "MODULES to import it lazily")
    module = importlib.import_module(target)
    globals()[name] = module  # later reads skip this function
    return module

