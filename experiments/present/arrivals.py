"""The analysis under an arrival model (:class:`~reach.game.DensityAnalysis`) as JSON-ready
data and text: the analysis as :mod:`experiments.present.game` shows it, then per reading the
chain on the defender's configuration under the model.

Reads result objects only; recomputes nothing. Percentages in [0, 100], angles in radians.
"""

from __future__ import annotations

from experiments.present.game import PERCENTAGE_GAMES, analysis_to_json, format_analysis
from experiments.present.layout import json_number, note_lines, table
from reach.game.density_analysis import DensityAnalysis
from reach.params.arrivals import ArrivalModel

__all__ = ["PRESENTS", "arrivals_json", "density_analysis_to_json", "format_density_analysis"]


def arrivals_json(model: ArrivalModel) -> dict:
    """The arrival model as JSON-ready data (``model`` and its parameters).

    Parameters
    ----------
    model : ArrivalModel
        The law of the arrival angle.

    Returns
    -------
    dict
    """
    return {**model.as_dict(), "description": model.describe()}


def density_analysis_to_json(a: DensityAnalysis) -> dict:
    """The analysis' record with ``arrivals`` (the model) and ``arrival_chains`` (per
    reading: capture probability of the first intruder, the stationary mean capture
    probability on the capture circle, percentage(n), percentage(inf); null where
    undefined, with a note).

    Parameters
    ----------
    a : DensityAnalysis
        The analysis under an arrival model.

    Returns
    -------
    dict
    """
    chains = {}
    for name, chain in a.chains.items():
        if chain is None:
            chains[name] = {"note": a.notes.get(name, "")}
            continue
        curve = a.percentages[name]
        chains[name] = {
            "n_grid": chain.n_grid,
            "capture_side": chain.side,
            "p_first": json_number(chain.p_start),
            "p_circle_stationary": json_number(chain.mean_circle_capture),
            "percentage": {str(n): json_number(curve[n - 1]) for n in PERCENTAGE_GAMES
                           if n <= len(curve)},
            "percentage_inf": json_number(chain.percentage_inf),
            "converged": chain.converged,
        }
    return {**analysis_to_json(a.analysis), "arrivals": arrivals_json(a.arrivals),
            "arrival_chains": chains}


def format_density_analysis(a: DensityAnalysis) -> str:
    """The analysis' table, then the chains under the arrival model.

    Parameters
    ----------
    a : DensityAnalysis
        The analysis under an arrival model.

    Returns
    -------
    str
    """
    names = list(a.chains)
    rec = density_analysis_to_json(a)["arrival_chains"]

    def cell(name, key, n=None):
        v = rec[name].get(key)
        v = v.get(str(n)) if n is not None and v is not None else v
        return "-" if v is None else f"{v:.4f}"

    rows = [["under the arrival model", *names],
            ["P(first intruder captured)", *(cell(n, "p_first") for n in names)],
            ["p(capture | circle), stationary", *(cell(n, "p_circle_stationary")
                                                  for n in names)]]
    rows += [[f"percentage({k}) %", *(cell(n, "percentage", k) for n in names)]
             for k in PERCENTAGE_GAMES]
    rows.append(["percentage(inf) %", *(cell(n, "percentage_inf") for n in names)])
    grid = {c.n_grid for c in a.chains.values() if c is not None}
    notes = [("arrivals", f"{a.arrivals.describe()}: r_D*, the capture point and the "
              "guarding arcs above do not depend on it; p1*, p2* and the percentages above "
              "are the uniform law's, those below this law's, from the chain on the "
              "defender's configuration"
              + (f" ({', '.join(map(str, sorted(grid)))} cells on the capture circle)"
                 if grid else ""))]
    notes += [(n, a.notes[n]) for n in names if n in a.notes]
    notes += [(n, "the limit did not converge") for n, c in a.chains.items()
              if c is not None and not c.converged]
    return "\n".join([format_analysis(a.analysis), "", *table(rows), "", *note_lines(notes)])


PRESENTS = ((DensityAnalysis, density_analysis_to_json, format_density_analysis),)
"""The result types this module presents, with their JSON and text functions."""
