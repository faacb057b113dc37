"""The figures' inputs, computed once per test process and shared by every module here."""

from __future__ import annotations

import pytest

from experiments.studies.figure_inputs import FigureInputs
from reach.params import GameParams


@pytest.fixture(scope="session")
def inputs():
    """The figures' inputs at the quick sizes (the paper's parameters), computed on first
    use (:class:`experiments.studies.figure_inputs.FigureInputs`)."""
    return FigureInputs(GameParams.paper(), quick=True)
