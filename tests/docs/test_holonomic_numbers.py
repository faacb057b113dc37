"""The README's section "Holonomic agents" follows ``holonomic-study``: its two tables are
built here from the study's result, formatted as the README prints them, so a change that
moves a number fails until the text follows (the message shows the row expected)."""

from __future__ import annotations

from pathlib import Path

import pytest

from experiments.studies.holonomic_study import run_holonomic_study

README = Path(__file__).resolve().parents[2] / "README.md"


def _v(v: float, d: int = 4) -> str:
    return f"{v:.{d}f}"


def convergence_rows(st) -> list[str]:
    """The convergence table's body rows: value (error) per omega, the limit, the slope."""
    ho = "head-on"
    spec = (("r_D* (both readings)", f"{ho}.r_D", 4), ("p1*", f"{ho}.p1", 4),
            ("p2*", f"{ho}.p2", 4), ("percentage(inf) %", f"{ho}.percentage_inf", 2),
            ("capture circle radius", f"{ho}.capture_circle_radius", 4))
    rows = []
    for label, key, d in spec:
        cells = []
        for r in st.convergence:
            e = r[f"error.{key}"]
            cells.append(_v(r[key], d) + ("" if e == 0.0 else f" ({e:+.2e})"))
        slope = st.slopes[key]
        cells += [_v(st.limit[key], d), "exact" if slope is None else f"{slope:.3f}"]
        rows.append("| " + " | ".join([label, *cells]) + " |")
    return rows


def pairing_rows(st) -> list[str]:
    """The pairings table's body rows."""
    rows = []
    for r in st.pairings:
        intruder, defender = r["pairing"].split("-")
        cells = [intruder, defender, _v(r["pointwise.r_D"]), _v(r["head-on.r_D"]),
                 _v(r["head-on.p2"]), _v(r["head-on.percentage_inf"], 2),
                 _v(r["pointwise.percentage_inf"], 2)]
        rows.append("| " + " | ".join(cells) + " |")
    return rows


@pytest.fixture(scope="module")
def study():
    return run_holonomic_study()


def test_readme_section_follows_the_study(study):
    text = README.read_text()
    assert "## Holonomic agents" in text
    section = text.split("## Holonomic agents", 1)[1].split("\n## ", 1)[0]
    for row in [*convergence_rows(study), *pairing_rows(study)]:
        assert row in section, f"README.md's Holonomic agents section should say: {row!r}"
    assert "dubins-defense holonomic-study" in section
    assert "docs/images/holonomic_study.png" in section
    assert (README.parent / "docs" / "images" / "holonomic_study.png").is_file()


def test_readme_section_comes_after_capture_radius_or_arrival_densities():
    heads = [line for line in README.read_text().splitlines() if line.startswith("## ")]
    i = heads.index("## Holonomic agents")
    assert heads[i - 1] in ("## Arrival densities", "## Capture radius")
