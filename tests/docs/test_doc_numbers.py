"""The numbers the README prints follow the commands' JSON: the headline table, the breach
point and margin, the Lemma's percentages, the capture point, the parameters-file example
and the capture-radius paragraph's figures. Each test builds the fragment the README must
contain from a command's JSON, formatted as the README prints it, so a change that moves a
number fails here until the text follows (the message shows the fragment expected).

The analysis and the guaranteed search run once per test process (tests/conftest.py); the
capture-radius study runs one ``capture-study`` (slow)."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from reach.game import TwoStateChain
from reach.params import CERTIFICATE_STATEMENT, capture_condition, certified_claim

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
GUIDE = ROOT / "docs" / "guide"


def flat(path: Path) -> str:
    """The file's text with every run of whitespace one space (line breaks do not count)."""
    return " ".join(path.read_text().split())


def assert_says(text: str, fragment: str, where: str = "README.md") -> None:
    """``fragment`` is in ``text``, both with their whitespace runs made one space."""
    assert " ".join(fragment.split()) in " ".join(text.split()), (
        f"{where} should say: {fragment!r}")


def table_row(label: str) -> list[str]:
    """The cells after the label of the README's headline-table row ``| label | ...``."""
    for line in README.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells and cells[0] == label:
            return cells[1:]
    raise AssertionError(f"README.md has no table row {label!r}")


def cell(v: float, decimals: int) -> str:
    """A probability or percentage as the table prints it: its ends (0, 1, 100) bare."""
    return f"{v:.0f}" if v in (0.0, 1.0, 100.0) else f"{v:.{decimals}f}"


def test_assert_says_can_fail():
    with pytest.raises(AssertionError, match="should say"):
        assert_says("best margin 0.2243", "best margin 0.2244")
    assert_says("best margin\n 0.2243 time", "margin 0.2243 time")


# ------------------------------------------------------------------------- the analysis


@pytest.mark.slow
def test_headline_table_follows_analyze(paper_analysis):
    rd = paper_analysis["readings"]
    names = ("pointwise", "head-on", "guaranteed")
    assert_says(flat(README), "| | pointwise | head-on | guaranteed | paper |")
    rows = {"r_D*": [f"{rd[n]['r_D_star']:.4f}" for n in names],
            "t_A*": [f"{rd[n]['t_A_star']:.4f}" for n in names],
            "p1*, p2*": [f"{cell(rd[n]['p1'], 4)}, {cell(rd[n]['p2'], 4)}" for n in names],
            "capture percentage(inf)": [f"{cell(rd[n]['percentage_inf'], 2)} %"
                                        for n in names]}
    for label, want in rows.items():
        assert table_row(label)[:3] == want, label


@pytest.mark.slow
def test_lemma_capture_point_and_guaranteed_radius_follow_analyze(paper_analysis):
    text = flat(README)
    h = paper_analysis["readings"]["head-on"]
    pc = h["percentage"]
    assert_says(text, f"is {pc['1']:.0f}, {pc['2']:.2f}, {pc['3']:.2f}, {pc['10']:.2f} % under "
                      "the head-on reading")
    chain = TwoStateChain(h["p1"], h["p2"])
    lit = [chain.percentage(n, indexing="paper") for n in (1, 2, 3, 10)]
    assert_says(text, "gives " + ", ".join(f"{v:.2f}" for v in lit) + " %. Both tend to "
                      f"{h['percentage_inf']:.2f} %")
    assert_says(text, f"is at radius {h['capture_circle_radius']:.4f}, "
                      f"{h['capture_time']:.4f} after the engagement")
    g = paper_analysis["readings"]["guaranteed"]
    assert_says(text, f"h = 0.05, K = 32), is {g['r_D_star']:.2f}:")


def test_parameters_file_example_follows_analyze(cli_json, tmp_path):
    text = README.read_text()
    toml = re.search(r"```toml\n(# faster_turns\.toml.*?)```", text, re.S)
    assert toml, "README.md has no faster_turns.toml example"
    f = tmp_path / "faster_turns.toml"
    f.write_text(toml.group(1))
    r = cli_json("analyze", "--params", str(f), "--reading", "head-on")["readings"]["head-on"]
    assert_says(flat(README), f"r_D* = {r['r_D_star']:.4f}, t_A* = {r['t_A_star']:.4f}, "
                              f"p1* = {r['p1']:.4f}, p2* = {r['p2']:.4f} and percentage(inf) "
                              f"= {r['percentage_inf']:.4f} %")


# ------------------------------------------------------------------------- the breach


@pytest.mark.slow
def test_breach_point_and_margin_follow_guaranteed(paper_guaranteed):
    text = flat(README)
    b = paper_guaranteed["breach"]
    assert b["breached"] and b["capture_condition"] == "point capture"
    assert_says(text, f"At r = {paper_guaranteed['r']:.4f} the Dubins dominance region")
    assert_says(text, f"reaches every point at least {b['margin']:.4f} time units after the "
                      "intruder")
    tied = b["tied"]
    tol = f"{b['tie_tol']:g}".replace("e-0", "e-")  # 1e-9, as the README prints it
    assert_says(text, f"the best paths of {len(tied)} of the search's families tie within "
                      f"{tol} of that margin")
    said = re.search(r"e\.g\. the (\w+) path entering at \(([-\d.]+), ([-\d.]+)\)", text)
    assert said, "README.md should name one of the tied paths: 'e.g. the WORD path ...'"
    printed = {(t["word"], f"{t['entry_point'][0]:.3f}", f"{t['entry_point'][1]:.3f}")
               for t in tied}
    assert said.groups() in printed, (said.groups(), printed)


# ------------------------------------------------------------------------- the words


def test_one_statement_of_what_a_certificate_proves():
    # the same statement in the README's glossary, the docs' glossary and the guide
    assert "no defender strategy ever comes within eps of the intruder" in CERTIFICATE_STATEMENT
    assert_says(flat(README), "A certificate is for the capture radius eps it was computed "
                              "with: a positive margin proves that no defender strategy ever "
                              "comes within eps of the intruder along the path")
    for page in ("glossary.md", "guaranteed.md"):
        assert_says(flat(GUIDE / page), "A certificate is for the capture radius "
                                        "$\\varepsilon$ it was computed with: a positive "
                                        "margin proves that no defender strategy ever comes "
                                        "within $\\varepsilon$ of the intruder", page)
    assert capture_condition(0.0) == "point capture"
    assert capture_condition(0.1) == "capture radius eps = 0.1"
    assert "within eps = 0.1 of" in certified_claim(0.1)
    assert "position" in certified_claim(0.0)


def test_point_capture_is_said_only_where_it_is_true():
    """``grep -ri "point capture" docs README.md``: every hit is the paper's model, the
    default (eps = 0), or a statement about eps = 0."""
    allowed = ("paper's model", "paper's point capture", "default", "eps = 0",
               "\\varepsilon = 0", "point capture's", "In the paper", "point capture)",
               "(point capture", "point capture\n  The paper's", "model is point capture")
    hits = []
    for path in [README, *sorted((ROOT / "docs").rglob("*.md"))]:
        lines = path.read_text().splitlines()
        for i, line in enumerate(lines):
            if "point capture" in line.lower():
                around = " ".join(lines[max(0, i - 1):i + 2])
                if not any(a in around for a in allowed):
                    hits.append(f"{path.relative_to(ROOT)}:{i + 1}: {line.strip()}")
    assert not hits, "\n".join(hits)
    for page in (README, GUIDE / "glossary.md", GUIDE / "guaranteed.md"):
        low = flat(page).lower()
        assert "every certificate of the toolkit is for point capture" not in low
        assert "a positive margin no longer proves anything" not in low


# ------------------------------------------------------------------------- capture radius


@pytest.fixture(scope="module")
def capture_study() -> dict:
    """``capture-study`` on the eps the README's capture-radius paragraph cites."""
    proc = subprocess.run([sys.executable, "-m", "experiments.cli", "capture-study", "--eps",
                           "0,0.1,0.175,0.1789,0.1797,0.2,1", "--r-other", "21.0263", "--json",
                           "--quiet"], capture_output=True, text=True, timeout=7200)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


@pytest.mark.slow
def test_capture_radius_paragraph_follows_capture_study(capture_study):
    text = flat(README)
    rows = {r["eps"]: r for r in capture_study["rows"]}
    m = {e: rows[e]["margin"] for e in rows}
    assert_says(text, f"falls from {m[0.0]:+.4f} (eps = 0) to {m[0.1]:+.4f} (eps = 0.1) and "
                      f"{m[0.175]:+.4f} (eps = 0.175), about "
                      f"{(m[0.0] - m[0.175]) / 0.175:.2f} eps per unit eps")
    lo, hi = capture_study["threshold_bracket"]
    assert (lo, hi) == (0.1789, 0.1797)  # the margin changes sign between the two
    assert_says(text, f"turns negative at **eps = {capture_study['threshold']:.4f}** "
                      f"(bisection bracket [{lo:.4f}, {hi:.4f}]")
    pw, ho = "pointwise", "head-on"
    assert_says(text, f"({rows[0.1][f'{ho}.r_D']:.3f} at eps = 0.1)")
    assert_says(text, f"the pointwise r_D* falls from {rows[0.0][f'{pw}.r_D']:.2f} to "
                      f"{rows[0.1][f'{pw}.r_D']:.2f} (eps = 0.1), {rows[0.2][f'{pw}.r_D']:.2f} "
                      f"(0.2) and {rows[1.0][f'{pw}.r_D']:.2f} (1.0)")
    p2 = [rows[e][f"{ho}.p2"] for e in (0.0, 0.1, 0.2, 1.0)]
    pc = [rows[e][f"{ho}.percentage_inf"] for e in (0.0, 0.1, 0.2, 1.0)]
    assert_says(text, f"p2* rises from {p2[0]:.3f} to {p2[1]:.3f}, {p2[2]:.3f} and "
                      f"{p2[3]:.3f}, percentage(inf) from {pc[0]:.1f} % to {pc[1]:.1f} %, "
                      f"{pc[2]:.1f} % and {pc[3]:.1f} %")
    o = {e: rows[e]["margin_other"] for e in rows}
    assert capture_study["r_other"] == 21.0263
    assert_says(text, f"even at eps = 0 (best margin {o[0.0]:+.4f},")
    assert_says(text, f"falls by about {(o[0.0] - o[1.0]) / 1.0:.1f} per unit eps "
                      f"({o[0.1]:+.3f} at eps = 0.1, {o[1.0]:+.3f} at 1)")
