"""Every figure script in quick mode: each file is written, non-empty and not blank."""

from __future__ import annotations

import importlib

import matplotlib.image as mpimg
import numpy as np
import pytest

from paper_figures.make_all import FIGURES, make_all

MIN_VARIANCE = 1e-3  # pixel variance of a PNG with anything drawn on it (values in [0, 1])


@pytest.fixture(scope="module")
def cache():
    """One cache for the module, as the runner shares it between the scripts."""
    return {}


def _check_files(files, name):
    suffixes = sorted(p.suffix for p in files)
    assert suffixes == [".pdf", ".png"], files
    for p in files:
        assert p.exists() and p.stat().st_size > 1000, p
        assert p.stem == name
    png = next(p for p in files if p.suffix == ".png")
    img = mpimg.imread(png)
    assert img.ndim == 3 and min(img.shape[:2]) > 100
    assert float(np.var(img[..., :3])) > MIN_VARIANCE, f"{png.name} looks blank"
    pdf = next(p for p in files if p.suffix == ".pdf")
    assert pdf.read_bytes()[:5] == b"%PDF-"


@pytest.mark.parametrize("number", sorted(FIGURES))
def test_figure_quick(number, tmp_path, cache):
    mod = importlib.import_module(f"paper_figures.{FIGURES[number]}")
    files = mod.make(tmp_path, quick=True, cache=cache)
    _check_files(files, mod.NAME)
    assert mod.NAME.startswith(f"fig{number:02d}_")
    # no temporary files left behind by the atomic writes
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(p.name for p in files)


def test_make_all_only(tmp_path):
    files = make_all(tmp_path, only=[7, 2], quick=True)
    assert [p.name for p in files] == ["fig02_dubins_paths.pdf", "fig02_dubins_paths.png",
                                       "fig07_markov.pdf", "fig07_markov.png"]


def test_make_all_rejects_unknown_figure(tmp_path):
    with pytest.raises(ValueError, match="unknown figure"):
        make_all(tmp_path, only=[3, 12], quick=True)
    assert not any(tmp_path.iterdir())


def test_cli_plot_functions(tmp_path, cache):
    """The two names the CLI imports draw a Simulation and a MonteCarloResult to any suffix."""
    from experiments.simulation.montecarlo import run_montecarlo
    from experiments.simulation.simulate import simulate
    from paper_figures import _common
    from paper_figures.plots import plot_montecarlo, plot_simulation

    an = _common.analysis(cache)
    res = an["head-on"]
    sim = simulate([1.1, 0.2, -2.0], an.params, "head-on", result=res)
    mc = run_montecarlo(an.params, "head-on", 3, 10, 0, "chain", result=res)
    for suffix in (".png", ".pdf", ".svg"):
        for fn, obj in ((plot_simulation, sim), (plot_montecarlo, mc)):
            path = tmp_path / f"{fn.__name__}{suffix}"
            assert fn(obj, path) == path
            assert path.stat().st_size > 1000
    img = mpimg.imread(tmp_path / "plot_simulation.png")
    assert float(np.var(img[..., :3])) > MIN_VARIANCE


def test_main_quick(tmp_path, capsys):
    from paper_figures.__main__ import main

    assert main(["--out", str(tmp_path), "--only", "1", "--quick"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig01_setting.pdf",
                                                          "fig01_setting.png"]
    with pytest.raises(SystemExit):
        main(["--only", "0,3"])
