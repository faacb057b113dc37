"""Results that explain themselves (issue 18, item 7), from the real commands' text output:
analyze says in one short line why a reading's probabilities are all zero and prints every
note once, wrapped to the terminal width; check says per check what it tests and what exit
status 1 means; montecarlo shows a zero-variance z as exact instead of nan.
"""

from __future__ import annotations

import colorsys
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
WIDTH = 88


def cli(*args):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore",
           "COLUMNS": str(WIDTH)}
    return subprocess.run([sys.executable, "-m", "experiments.cli", *args, "--quiet"],
                          capture_output=True, text=True, timeout=300, env=env, cwd=ROOT)


def test_analyze_says_why_pointwise_is_zero_and_wraps_notes():
    r = cli("analyze")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    notes = lines[next(i for i, x in enumerate(lines) if x.startswith("[")):]
    assert all(len(x) <= WIDTH for x in notes), [x for x in notes if len(x) > WIDTH]
    why = [x for x in notes if x.startswith("[pointwise] p1* = 0")]
    assert len(why) == 1, notes
    block = " ".join(x.strip() for x in notes[notes.index(why[0]):][:3])
    assert "r_D* = 22.64" in block and "t_A* = 5.446" in block, block
    # every note part is printed once
    text = " ".join(x.strip() for x in notes)
    parts = [p.strip() for p in re.split(r"; |\[[^\]]+\] ", text) if p.strip()]
    assert len(parts) == len(set(parts)), parts
    assert text.count("the capture point is not unique)") == 1


@pytest.mark.slow
def test_check_says_what_each_check_tests_and_what_exit_1_means():
    r = cli("check")
    assert r.returncode == 1, r.stderr
    out = r.stdout
    names = re.findall(r"^(\w+)\s+(?:yes|NO|undef)\s", out, flags=re.M)
    assert len(names) == 12
    for name in names:
        assert re.search(rf"^{name}: tests that \S", out, flags=re.M), name
    last = " ".join(out.strip().splitlines()[-3:])
    assert "exit status 1" in last and "assumption" in last and "fails" in last, last
    assert all(len(x) <= WIDTH for x in out.splitlines()[16:])  # the notes are wrapped


def test_montecarlo_zero_variance_z_is_exact_not_nan():
    r = cli("montecarlo", "--mode", "chain", "--trials", "5", "--arrivals", "3")
    assert r.returncode == 0, r.stderr
    assert "nan" not in r.stdout
    row1 = next(x for x in r.stdout.splitlines() if x.split()[:1] == ["1"])
    assert row1.split()[-1] == "exact", row1
    assert "z exact: " in r.stdout


@pytest.mark.slow
def test_montecarlo_plot_shows_the_early_games_band_and_inputs(tmp_path):
    """Issue 18 item 8 (montecarlo --plot): the command writes the figure; drawn again from
    the same run (chain mode, seeded), it has a logarithmic n axis (the informative n < 25
    gets room), the mean's 2-standard-error band, and the run's inputs."""
    r = subprocess.run([sys.executable, "-m", "experiments.cli", "montecarlo", "--mode",
                        "chain", "--trials", "30", "--arrivals", "100", "--plot",
                        str(tmp_path / "mc.png"), "--quiet"], capture_output=True, text=True,
                       timeout=300, cwd=ROOT,
                       env={**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"})
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "mc.png").stat().st_size > 10_000

    from matplotlib.collections import PolyCollection

    from experiments.simulation.montecarlo import run_montecarlo
    from paper_figures.montecarlo_plot import montecarlo_figure

    fig = montecarlo_figure(run_montecarlo(trials=30, arrivals=100, mode="chain"))
    ax = fig.axes[0]
    assert ax.get_xscale() == "linear"  # as the paper's Fig. 9 (issue 33)
    bands = [c for c in ax.collections if isinstance(c, PolyCollection)]
    assert len(bands) == 1 and "standard error" in bands[0].get_label()
    assert "30 trials x 100 arrivals, seed 0" in fig.get_supxlabel()
    assert r"\nu$=0.8" in fig.get_supxlabel()


@pytest.mark.slow
def test_validate_figure_explains_its_counts(tmp_path):
    """Issue 18 item 8 (validate figure): the title says why there are more solves than
    cases, and the count axis has whole-number ticks. The command runs for real (its JSON is
    drawn again to read the figure's texts)."""
    import json

    r = subprocess.run([sys.executable, "-m", "experiments.cli", "validate", "--n", "14",
                        "--independent", "0", "--workers", "1", "--json", "--out",
                        str(tmp_path), "--quiet"], capture_output=True, text=True,
                       timeout=600, cwd=ROOT,
                       env={**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"})
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "validation.png").is_file()
    report = json.loads(r.stdout)

    from paper_figures.validate_plot import validation_figure

    ax = validation_figure(report).axes[1]
    n_solves = sum(len(c["solves"]) for c in report["cases"])
    twice = n_solves - 14
    assert twice > 0  # the dominance-boundary cases: one solve per agent
    assert f"of {n_solves}" in ax.get_title()
    assert f"14 cases; {twice} of them solved twice, once per agent" in ax.get_title()
    ticks = [t for t in ax.get_yticks() if ax.get_ylim()[0] <= t <= ax.get_ylim()[1]]
    assert all(float(t).is_integer() for t in ticks), ticks


@pytest.mark.slow
def test_guaranteed_plot_tells_g_from_the_target(tmp_path):
    """Issue 18 item 8 (guaranteed --plot): G's fill is not the target's green, and the
    turning circles are in the legend. The command writes the figure; it is drawn again
    from the same computation to read its colours and legend."""
    r = subprocess.run([sys.executable, "-m", "experiments.cli", "guaranteed", "--no-radius",
                        "--plot", str(tmp_path / "g.png"), "--quiet"], capture_output=True,
                       text=True, timeout=600, cwd=ROOT,
                       env={**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"})
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "g.png").stat().st_size > 10_000

    from matplotlib.colors import to_rgb

    from experiments.studies.guaranteed import run_guaranteed
    from paper_figures.guaranteed_plot import G_FILL, guaranteed_figure
    from paper_figures.style import TARGET_FILL

    hue_g, hue_t = (colorsys.rgb_to_hsv(*to_rgb(c))[0] for c in (G_FILL, TARGET_FILL))
    gap = min(abs(hue_g - hue_t), 1 - abs(hue_g - hue_t))
    assert gap > 0.15, gap  # another hue (the old fill was a green like the target's)
    fig = guaranteed_figure(run_guaranteed(with_radius=False))
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert any("turning circles" in x for x in labels), labels
