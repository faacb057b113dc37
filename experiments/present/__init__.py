"""Presentation: every result of the toolkit as JSON-ready data and as a short text table.

``to_json(result) -> dict`` and ``to_text(result) -> str`` dispatch on the result's type; the
per-type functions are public too. Presenters read results and recompute nothing; numbers go
to JSON through :func:`json_number` (finite float or ``null``).

- :mod:`~experiments.present.layout`: :func:`json_number`, aligned tables, the parameter line;
- :mod:`~experiments.present.game`: :class:`~reach.game.Analysis` (one column per reading),
  :class:`~reach.game.ReadingResult`, :class:`~reach.game.AssumptionReport`,
  :class:`~reach.dubins.DubinsPath`;
- :mod:`~experiments.present.arrivals`: :class:`~reach.game.DensityAnalysis` (the analysis
  under an arrival model);
- :mod:`~experiments.present.density_study`:
  :class:`~experiments.studies.density_study.DensityStudy`;
- :mod:`~experiments.present.simulation`: :class:`~reach.game.Simulation`,
  :class:`~reach.game.GameRecord`,
  :class:`~experiments.simulation.montecarlo.MonteCarloResult`;
- :mod:`~experiments.present.studies`: :class:`~experiments.studies.sweep_grid.SweepSpec`,
  :class:`~experiments.studies.sweep_grid.SweepResult`,
  :class:`~experiments.studies.guaranteed.GuaranteedReport`;
- :mod:`~experiments.present.parameter_studies`:
  :class:`~experiments.studies.capture_study.CaptureStudy`,
  :class:`~experiments.studies.guaranteed_study.GuaranteedStudy`;
- :mod:`~experiments.present.holonomic`:
  :class:`~experiments.studies.holonomic_study.HolonomicStudy`;
- :mod:`~experiments.present.bench`: :class:`~experiments.studies.bench.BenchReport`,
  :class:`~experiments.studies.bench_certify.CertifyBench`;
- :mod:`~experiments.present.validation`:
  :class:`~experiments.studies.validate_records.ValidationReport` and its
  :class:`~experiments.studies.validate_sets.SetsReport`, registered when a report
  is first presented (:data:`DEFERRED`: its records load CasADi, which no other output
  needs).

A module of presenters lists what it presents in ``PRESENTS``: (result type, JSON function,
text function) triples. What a command keeps to resume from is stored, not presented: the
kept units by :mod:`experiments.io.checkpoint`, a sweep point's fields and the manifest's
grid by :mod:`experiments.studies.sweep_store`; none goes through these functions.
"""

from __future__ import annotations

import importlib
from functools import singledispatch

from experiments.present import arrivals, bench, density_study, holonomic, parameter_studies
from experiments.present.bench import (
    bench_to_json,
    certify_bench_to_json,
    format_bench,
    format_certify_bench,
)
from experiments.present.game import (
    PAPER_VALUES,
    analysis_to_json,
    check_to_json,
    format_analysis,
    format_check,
    format_path,
    path_to_json,
    reading_to_json,
)
from experiments.present.layout import json_number
from experiments.present.parameter_studies import (
    capture_study_to_json,
    format_capture_study,
    format_study,
    study_to_json,
)
from experiments.present.simulation import (
    format_montecarlo,
    format_simulation,
    game_to_json,
    montecarlo_to_json,
    simulation_to_json,
)
from experiments.present.studies import (
    format_guaranteed,
    format_sweep,
    guaranteed_to_json,
    sweep_spec_to_json,
    sweep_to_json,
)
from experiments.simulation.montecarlo import MonteCarloResult
from experiments.studies.guaranteed import GuaranteedReport
from experiments.studies.sweep_grid import SweepResult, SweepSpec
from reach.dubins import DubinsPath
from reach.game import Analysis, AssumptionReport, ReadingResult
from reach.game.simulation_records import GameRecord, Simulation

__all__ = [
    "DEFERRED",
    "PAPER_VALUES",
    "analysis_to_json",
    "bench_to_json",
    "capture_study_to_json",
    "certify_bench_to_json",
    "check_to_json",
    "format_analysis",
    "format_bench",
    "format_capture_study",
    "format_certify_bench",
    "format_check",
    "format_guaranteed",
    "format_montecarlo",
    "format_path",
    "format_simulation",
    "format_study",
    "format_sweep",
    "game_to_json",
    "guaranteed_to_json",
    "json_number",
    "montecarlo_to_json",
    "path_to_json",
    "reading_to_json",
    "simulation_to_json",
    "study_to_json",
    "sweep_spec_to_json",
    "sweep_to_json",
    "to_json",
    "to_text",
]


@singledispatch
def to_json(result) -> dict:
    """``result`` as a JSON-ready dict (finite numbers or ``null``; lists, not tuples).

    Parameters
    ----------
    result : object
        A result type registered here (an analysis, a check report, a path, a
        simulation, a Monte Carlo, a sweep, a guaranteed report).

    Returns
    -------
    dict
        The JSON-ready record.
    """
    if _register_deferred(result):
        return to_json(result)
    raise TypeError(f"no JSON presentation for {type(result).__name__}")


@singledispatch
def to_text(result) -> str:
    """``result`` as a short human-readable text (a table where there are columns).

    Parameters
    ----------
    result : object
        A result type registered with a text presenter.

    Returns
    -------
    str
        The text, several lines.
    """
    if _register_deferred(result):
        return to_text(result)
    raise TypeError(f"no text presentation for {type(result).__name__}")


def _register(kind: type, json_fn, text_fn=None) -> None:
    to_json.register(kind, json_fn)
    if text_fn is not None:
        to_text.register(kind, text_fn)


DEFERRED = {"experiments.studies.validate_records": "experiments.present.validation",
            "experiments.studies.validate_sets": "experiments.present.validation"}
"""Result modules whose presenters are imported when one of their results is first presented
(module of the result type: module of its presenters, with ``PRESENTS``)."""


_REGISTERED: set[str] = set()  # the deferred presenter modules registered so far


def _register_deferred(result) -> bool:
    """Register the deferred presenters of ``result``'s module, if any (once); whether any
    were registered. Its module is loaded already, since ``result`` exists."""
    presenter = DEFERRED.get(type(result).__module__)
    if presenter is None or presenter in _REGISTERED:
        return False
    for kind, json_fn, text_fn in importlib.import_module(presenter).PRESENTS:
        _register(kind, json_fn, text_fn)
    _REGISTERED.add(presenter)
    return True


_register(Analysis, analysis_to_json, format_analysis)
_register(ReadingResult, reading_to_json)
_register(AssumptionReport, check_to_json, format_check)
_register(DubinsPath, path_to_json, format_path)
_register(Simulation, simulation_to_json, format_simulation)
_register(GameRecord, game_to_json)
_register(MonteCarloResult, montecarlo_to_json, format_montecarlo)
_register(SweepSpec, sweep_spec_to_json)
_register(SweepResult, sweep_to_json, format_sweep)
_register(GuaranteedReport, guaranteed_to_json, format_guaranteed)
for _kind, _json_fn, _text_fn in (*arrivals.PRESENTS, *bench.PRESENTS, *density_study.PRESENTS,
                                  *holonomic.PRESENTS, *parameter_studies.PRESENTS):
    _register(_kind, _json_fn, _text_fn)
