"""Shared inputs of the figure scripts: the paper's parameters and cached results.

The runner passes one ``cache`` dict to every script, so the expensive results (the analysis
under both readings of r_D*, the boundary of C at the head-on configuration) are computed
once per run. A script called alone gets a fresh dict.
"""

from __future__ import annotations

from reach.game import PAPER_READINGS as READINGS
from reach.game.analysis import Analysis, analyze
from reach.params import GameParams

__all__ = ["READINGS", "analysis", "params"]


def params() -> GameParams:
    """The paper's simulation parameters (Section "Simulation Results")."""
    return GameParams.paper()


def analysis(cache: dict | None) -> Analysis:
    """:func:`reach.game.analysis.analyze` of the paper's parameters, both readings, cached."""
    if cache is None:
        cache = {}
    if "analysis" not in cache:
        cache["analysis"] = analyze(params(), "both")
    return cache["analysis"]
