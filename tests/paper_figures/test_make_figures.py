"""experiments.studies.figures.make_figures and ``python -m paper_figures``: the files
written, atomically, and the errors before anything is written."""

from __future__ import annotations

import subprocess
import sys

import matplotlib.image as mpimg
import numpy as np
import pytest

from experiments.studies.figure_inputs import simulation_problems
from experiments.studies.figures import FIGURES, FORMATS, OUTPUTS, QUICK_DPI, make_figures


@pytest.mark.slow
def test_only_the_figures_asked_for(tmp_path):
    lines = []
    files = make_figures(tmp_path, only={7, 2}, quick=True, log=lines.append)
    assert [p.name for p in files] == [f"{stem}.{ext}" for stem in ("fig02_dubins_paths",
                                                                    "fig07_markov")
                                       for ext in ("pdf", "svg", "png", "txt")]
    # no temporary files left behind by the atomic writes
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(p.name for p in files)
    assert [line.split(":")[0] for line in lines] == ["fig 2", "fig 7"]
    png = mpimg.imread(tmp_path / "fig07_markov.png")
    assert float(np.var(png[..., :3])) > 1e-3


@pytest.mark.parametrize("only", [[3, 12], [0], [True]])
def test_unknown_figures_are_refused_before_anything_is_written(tmp_path, only):
    with pytest.raises(ValueError, match="unknown figure"):
        make_figures(tmp_path / "out", only=only, quick=True)
    assert not (tmp_path / "out").exists()


def test_every_figure_has_a_file_stem():
    assert sorted(FIGURES) == list(range(1, 10))
    assert set(FORMATS) == {"pdf", "png", "svg"}
    assert OUTPUTS == (*FORMATS, "txt")


@pytest.mark.slow
def test_python_m_paper_figures_runs_the_cli(tmp_path):
    run = [sys.executable, "-m", "paper_figures"]
    proc = subprocess.run([*run, "--out", str(tmp_path), "--only", "1", "--quick"],
                          capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "fig01_setting.pdf", "fig01_setting.png", "fig01_setting.svg", "fig01_setting.txt"]
    bad = subprocess.run([*run, "--only", "0,3"], capture_output=True, text=True,
                         cwd=tmp_path)
    assert bad.returncode == 2 and "figure" in bad.stderr


def _game(index, outcome, end, violations=()):
    path = type("P", (), {"end": end, "word": "LSR"})()
    return type("G", (), {"index": index, "outcome": outcome, "violations": list(violations),
                          "defender": [type("Piece", (), {"path": path})()]})()


def test_simulation_problems_merge_games():
    sim = type("S", (), {"games": [
        _game(0, "breach", (0.0, 0.0, 0.0)),
        _game(1, "breach", (3.0, 4.0, 0.0), ["separation lost"]),
        _game(2, "capture", (9.0, 0.0, 0.0), ["separation lost"]),
    ]})()
    assert simulation_problems(sim) == [
        "games 2, 3: separation lost",
        "game 2: the defender ends at |x| = 5.00, not at the centre (LSR)",
    ]


def test_size_sets_the_width_and_an_unknown_size_is_refused(tmp_path):
    from paper_figures.style import SIZES

    files = make_figures(tmp_path, only={7}, quick=True, size="page")
    png = next(p for p in files if p.suffix == ".png")
    # fig 7 is a column figure; --size page draws it at the page's width
    assert mpimg.imread(png).shape[1] == round(SIZES["page"].width * QUICK_DPI)
    with pytest.raises(ValueError, match="size must be one of"):
        make_figures(tmp_path / "none", only={7}, quick=True, size="poster")
    assert not (tmp_path / "none").exists()


def test_the_cli_offers_the_styles_sizes():
    from experiments.commands.studies import FIGURE_SIZES
    from paper_figures.style import SIZES

    assert FIGURE_SIZES == tuple(SIZES)


def test_pdf_and_svg_carry_their_fonts(tmp_path):
    files = make_figures(tmp_path, only={2}, quick=True)
    pdf = next(p for p in files if p.suffix == ".pdf").read_bytes()
    assert b"/FontFile2" in pdf  # TrueType fonts embedded (pdf.fonttype 42)
    svg = next(p for p in files if p.suffix == ".svg").read_text()
    assert "<text" not in svg and "<path" in svg  # glyphs drawn as paths


@pytest.mark.parametrize("number", sorted(FIGURES))
def test_every_caption_says_what_differs_from_the_paper(number, inputs):
    from experiments.studies.figures import figure_caption

    text = figure_caption(number, inputs)
    assert text.startswith(f"Fig. {number}. ")
    assert "Differs from the paper's Fig." in text
    if number == 7:
        assert "contradicts its own text" in text
    if number == 8:  # the paper's printed times beside the toolkit's
        assert "30.94 (paper 30.45)" in text and "60.90" in text
