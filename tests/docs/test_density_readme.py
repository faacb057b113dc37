"""The README's "Arrival densities" table follows the study: each row of the table is built
from :func:`experiments.studies.density_study.run_density_study`, formatted as the README
prints it, so a change that moves a number fails here until the text follows."""

from __future__ import annotations

from pathlib import Path

from experiments.studies.density_study import run_density_study

README = Path(__file__).resolve().parents[2] / "README.md"
KAPPAS = (0, 1, 2, 3, 4, 5, 6, 8, 10, 15, 20)


def test_the_readme_table_is_the_studys():
    text = README.read_text()
    section = text[text.index("## Arrival densities"):text.index("## From Python")]
    study = run_density_study([float(k) for k in KAPPAS])
    header = "| KAPPA | " + " | ".join(str(k) for k in KAPPAS) + " |"
    pct = "| percentage(inf) % | " + " | ".join(f"{r['percentage_inf']:.4f}"
                                               for r in study.rows) + " |"
    circ = "| p(capture \\| circle) | " + " | ".join(f"{r['p_circle']:.4f}"
                                                   for r in study.rows) + " |"
    for line in (header, pct, circ):
        assert line in section, f"README.md should say: {line!r}"
    assert text.index("## Capture radius") < text.index("## Arrival densities")
