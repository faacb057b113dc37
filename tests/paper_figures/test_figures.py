"""Every paper figure drawn from precomputed results: a Figure, non-blank, in both formats.

The inputs are computed once for the module (:class:`experiments.studies.figure_inputs.
FigureInputs`, quick sizes, the paper's parameters); each ``figNN.draw`` is then given them,
and a few edge cases (an undefined reading, a missing outcome, a failed simulator check)
are drawn from results built here.
"""

from __future__ import annotations

import dataclasses

import matplotlib.image as mpimg
import numpy as np
import pytest
from matplotlib.figure import Figure

from experiments.studies.figures import FIGURES, draw_figure
from paper_figures import (
    fig04_outcomes,
    fig05_critical,
    fig06_capture_and_arc,
    fig08_trajectories,
    fig09_montecarlo,
)
from paper_figures.montecarlo_plot import montecarlo_figure
from paper_figures.trajectory_plot import simulation_figure
from reach.game import BREACH_ONLY, HEAD_ON, OUTCOMES, POINTWISE, ReadingResult

MIN_VARIANCE = 1e-3  # pixel variance of a PNG with anything drawn on it (values in [0, 1])


def assert_drawn(fig: Figure, tmp_path, stem: str = "fig") -> None:
    """``fig`` saves to a non-blank PNG and to a PDF."""
    png, pdf = tmp_path / f"{stem}.png", tmp_path / f"{stem}.pdf"
    fig.savefig(png)
    fig.savefig(pdf)
    img = mpimg.imread(png)
    assert img.ndim == 3 and min(img.shape[:2]) > 100
    assert float(np.var(img[..., :3])) > MIN_VARIANCE, f"{png.name} looks blank"
    assert pdf.read_bytes()[:5] == b"%PDF-" and pdf.stat().st_size > 1000


def texts(fig: Figure) -> str:
    """Every text of the figure (titles, labels, annotations, legends), one per line."""
    return "\n".join(t.get_text() for t in fig.findobj(lambda a: hasattr(a, "get_text")))


@pytest.mark.slow
@pytest.mark.parametrize("number", sorted(FIGURES))
def test_each_figure_is_drawn(number, inputs, tmp_path):
    fig = draw_figure(number, inputs)
    assert isinstance(fig, Figure)
    assert FIGURES[number].startswith(f"fig{number:02d}_")
    assert_drawn(fig, tmp_path, FIGURES[number])


@pytest.mark.slow
def test_fig04_says_when_an_outcome_is_missing(inputs, tmp_path):
    rows = [dataclasses.replace(r, examples={k: v for k, v in r.examples.items()
                                             if k != BREACH_ONLY})
            for r in inputs.outcomes]
    fig = fig04_outcomes.draw(rows, inputs.analysis)
    assert texts(fig).count(f"{BREACH_ONLY}:\nno configuration found") == len(rows)
    assert_drawn(fig, tmp_path)


def test_fig04_panels_print_their_examples(inputs):
    fig = fig04_outcomes.draw(inputs.outcomes, inputs.analysis)
    t = texts(fig)
    for row in inputs.outcomes:
        for outcome in OUTCOMES:
            ex = row.examples[outcome]
            assert (f"defender at $r$ = {ex.r:.2f}; {outcome} for $r$ in "
                    f"[{ex.interval[0]:.2f}, {ex.interval[1]:.2f}]") in t


@pytest.mark.slow
def test_fig05_draws_an_undefined_reading(inputs, tmp_path):
    res = inputs.analysis[HEAD_ON]
    undefined = ReadingResult.undefined(HEAD_ON, dataclasses.replace(res.radius, r_D=None),
                                        ["r_D* undefined: for the test"])
    panels = [inputs.critical[0], fig05_critical.CriticalConfiguration(
        result=undefined, phi=1.1, start=(0.0, 0.0, 0.0), path=None, closest=None)]
    fig = fig05_critical.draw(panels, inputs.params)
    assert "r_D* undefined:\nr_D* undefined: for the test" in texts(fig)
    assert_drawn(fig, tmp_path)


def test_fig06_needs_paths_only_for_a_unique_capture_point(inputs):
    an = inputs.analysis
    assert inputs.capture_paths[POINTWISE] is None  # the paper's pointwise reading
    assert an[POINTWISE].capture.point is None
    fig = fig06_capture_and_arc.draw(an, inputs.capture_paths)
    assert "no unique $\\mathbf{x}_{\\rm cap}$" in texts(fig)
    with pytest.raises(KeyError):
        fig06_capture_and_arc.draw(an, {POINTWISE: None})


@pytest.mark.slow
def test_fig08_prints_the_problems_it_is_given(inputs, tmp_path):
    problems = {HEAD_ON: ["game 2: the defender ends at |x| = 3.00, not at the centre"]}
    fig = fig08_trajectories.draw(inputs.simulations, problems)
    assert "simulator check failed:" in texts(fig)
    assert "simulator check failed:" not in texts(fig08_trajectories.draw(inputs.simulations))
    assert_drawn(fig, tmp_path)


@pytest.mark.slow
def test_fig09_draws_an_undefined_chain(inputs, tmp_path):
    results = dict(inputs.montecarlo)
    results[POINTWISE] = None
    fig = fig09_montecarlo.draw(results, inputs.analysis)
    assert f"{POINTWISE}: chain undefined" in texts(fig)
    assert_drawn(fig, tmp_path)


@pytest.mark.slow
def test_cli_plot_figures(inputs, tmp_path):
    """The simulation and Monte Carlo figures of the CLI's --plot save to any suffix."""
    for fig in (simulation_figure(inputs.simulations[HEAD_ON]),
                montecarlo_figure(inputs.montecarlo[HEAD_ON])):
        assert_drawn(fig, tmp_path)
        fig.savefig(tmp_path / "fig.svg")
        assert (tmp_path / "fig.svg").stat().st_size > 1000
