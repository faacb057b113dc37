"""Image regression: every figure the toolkit draws, against a committed baseline PNG.

pytest-mpl (``--mpl`` is in the project's pytest options) renders each figure at its quick
size and compares it with ``baseline/<test name>.png`` by the RMS difference of the pixels
(0-255 scale); above :data:`TOLERANCE` the test fails and pytest-mpl writes the result, the
baseline and their difference to its results folder. The figures are drawn in the
toolkit's own style (each draw function sets it, whatever style pytest-mpl put in force),
with matplotlib's bundled DejaVu fonts, so the baselines hold on any machine of the same
kind. The tolerance is far below what a moved label costs: a time label of Fig. 8 moved
onto its path gives an RMS of several units (shown once in the report of issue 33).

Regenerate the baselines after an intended change of a figure, and look at every one::

    python -m pytest -n 0 tests/paper_figures/test_images.py \\
        --mpl-generate-path=tests/paper_figures/baseline

The inputs: the paper's figures from the quick figure inputs (:mod:`conftest`); the CLI's
figures from small results built here, seeded (a three-arrival simulation, a chain-mode Monte
Carlo, a coarse guaranteed region, a capture study's data, a sweep, a validation report, the
holonomic study of the paper's parameters).
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import pytest

from experiments.present import to_json
from experiments.simulation.montecarlo import run_montecarlo
from experiments.studies.figures import FIGURES, draw_figure
from experiments.studies.guaranteed import run_guaranteed
from experiments.studies.holonomic_study import run_holonomic_study
from paper_figures import style as S
from paper_figures.capture_plot import capture_figure
from paper_figures.guaranteed_plot import guaranteed_figure
from paper_figures.holonomic_plot import holonomic_figure
from paper_figures.montecarlo_plot import montecarlo_figure
from paper_figures.sweep_plot import heatmap_figures
from paper_figures.trajectory_plot import simulation_figure
from paper_figures.validate_plot import validation_figure
from reach.certify import LatticeResolution
from reach.game import HEAD_ON

pytest.importorskip("pytest_mpl", reason="pytest-mpl is not installed (the test extra has it)")

TOLERANCE = 2.0  # RMS pixel difference (0-255) above which a figure has changed
DPI = 100  # the baselines' resolution (dots per inch): small files, every label legible
COMPARE = dict(baseline_dir="baseline", tolerance=TOLERANCE, savefig_kwargs={"dpi": DPI},
               style=S.SIZES["page"].rc())


@pytest.mark.mpl_image_compare(**COMPARE)
@pytest.mark.parametrize("number", sorted(FIGURES))
def test_paper_figure(number, inputs):
    return draw_figure(number, inputs)


@pytest.mark.mpl_image_compare(**COMPARE)
def test_simulate_plot(inputs):
    return simulation_figure(inputs.simulations[HEAD_ON])


@pytest.mark.mpl_image_compare(**COMPARE)
def test_montecarlo_plot():
    return montecarlo_figure(run_montecarlo(trials=30, arrivals=100, seed=0, mode="chain"))


@pytest.mark.mpl_image_compare(**COMPARE)
def test_guaranteed_plot():
    coarse = LatticeResolution(spacing=0.2, headings=16)  # a few seconds, the same drawing
    return guaranteed_figure(run_guaranteed(resolution=coarse, with_radius=False))


CAPTURE_ROWS = [  # the shape of capture_study_to_json's rows (values of a real run, rounded)
    {"eps": e, "pointwise.r_D": 22.64 - 3.3 * e, "head-on.r_D": 8.333 - 0.4 * e,
     "pointwise.p1": 0.0, "head-on.p1": 1.0, "pointwise.p2": 0.0, "head-on.p2": 0.499 + 0.3 * e,
     "pointwise.percentage_inf": 0.0, "head-on.percentage_inf": 66.6 + 14 * e,
     "margin": 0.224 - 1.25 * e, "margin_other": None}
    for e in (0.0, 0.1, 0.2, 0.3)]


@pytest.mark.mpl_image_compare(**COMPARE)
def test_capture_study_plot():
    return capture_figure({"rows": CAPTURE_ROWS, "r_engage": 8.333, "r_other": None,
                           "threshold": 0.179})


def _sweep():
    nus, rhos = [0.6, 0.7, 0.8], [2.0, 3.0, 4.0]
    rows = []
    for i, nu in enumerate(nus):
        for j, rho in enumerate(rhos):
            rows.append({"nu": nu, "rho_A": rho, "status": "ok",
                         "head-on.r_D_star": 12.0 * nu - rho + 0.3 * math.sin(i + 2 * j),
                         "check.reset_head_on.holds": (i, j) != (2, 2),
                         "check.assumption2_as_stated.holds": j != 0})
    rows[1] = {"nu": nus[0], "rho_A": rhos[1], "status": "invalid"}
    return SimpleNamespace(spec=SimpleNamespace(axes=(("nu", nus), ("rho_A", rhos))),
                           rows=rows)


@pytest.mark.mpl_image_compare(**COMPARE)
def test_sweep_heatmap():
    return heatmap_figures(_sweep())["head-on_r_D_star.png"]


def _solve(t, err, ok=True):
    return {"t_closed": t, "t_ocp": t * (1 + err) if ok else None, "success": ok,
            "rel_err": err if ok else None}


@pytest.mark.mpl_image_compare(**COMPARE)
def test_validate_plot():
    kinds = ("pose", "point_far", "point_near", "dominance_boundary")
    cases = [{"kind": kinds[k % 4], "solves": [_solve(1.0 + 0.7 * k, 10.0 ** (-6 - k % 5))]}
             for k in range(16)]
    cases[3]["solves"].append(_solve(3.1, 0.0, ok=False))
    return validation_figure({"cases": cases, "per_kind": dict.fromkeys(kinds, {})})


@pytest.mark.mpl_image_compare(**COMPARE)
def test_holonomic_study_plot():
    return holonomic_figure(to_json(run_holonomic_study()))
