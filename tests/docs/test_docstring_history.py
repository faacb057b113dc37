"""No docstring of the packages carries history: dates, measured timings, machines (issue 29).

Measured figures live in what measures them (``dubins-defense bench`` and its ``--certify``
table, the validation report, the docs); a docstring says what a thing computes and why, and
goes stale when it quotes a run. Checked here on every docstring the source holds: modules,
classes, functions, and the attribute docstrings (a string right after an assignment, as
Sphinx reads them), and on the comments of ``pyproject.toml``.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("reach", "ocp", "experiments", "paper_figures", "explorer")

MONTHS = r"(Jan|Feb|Mar|Apr|May|Jun|Jul|Aug|Sep|Sept|Oct|Nov|Dec)[a-z]*\.?"
HISTORY = {
    # 2026-12-24, Dec 2026, 24 December 2026
    "a date": re.compile(rf"\b(19|20)\d\d-[01]\d-[0-3]\d\b|\b{MONTHS}\s+(19|20)\d\d\b"),
    # 13 ns, ~0.6 ms, 4.9 s, 60 us, 6 min; not a budget (a requirement, not a measurement)
    "a timing figure": re.compile(
        r"(?<!budget )(?<![\w.])~?\d+(\.\d+)?"
        r"(\s+(ns|µs|us|ms|s|min|seconds|minutes)|(ns|µs|us|ms))\b(?![-\w])"),
    "a measurement quoted": re.compile(r"\bmeasured\s*[:,)]|\(measured\b", re.I),
    "a machine": re.compile(
        r"\b(idle|busy|loaded|quiet)\s+machine\b|\b\d+-core\b|\bEPYC\b|"
        r"\bload(\s+average)?\s+(of\s+)?\d", re.I),
    "a history note": re.compile(
        r"\btried and not kept\b|\bprevious review\b|\bbefore \w+ existed\b|"
        r"\bpoint capture throughout\b|\bwas seen to\b", re.I),
}


def docstrings(source: str) -> list[tuple[int, str]]:
    """(line, text) of every docstring in ``source``, attribute docstrings included."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef):
            doc = ast.get_docstring(node, clean=False)
            if doc:
                found.append((getattr(node, "lineno", 1), doc))
        body = getattr(node, "body", None)
        if isinstance(body, list):
            for a, b in zip(body, body[1:], strict=False):
                if (isinstance(a, ast.Assign | ast.AnnAssign) and isinstance(b, ast.Expr)
                        and isinstance(b.value, ast.Constant) and isinstance(b.value.value, str)):
                    found.append((b.lineno, b.value.value))
    return found


def history_in(text: str) -> list[str]:
    """What of :data:`HISTORY` ``text`` holds, each with the words around it."""
    hits = []
    for what, pattern in HISTORY.items():
        for m in pattern.finditer(text):
            around = " ".join(text[max(m.start() - 40, 0):m.end() + 20].split())
            hits.append(f"{what}: ...{around}...")
    return hits


def sources() -> list[Path]:
    return sorted(p for pkg in PACKAGES for p in (ROOT / pkg).rglob("*.py"))


def test_there_are_sources():
    assert len(sources()) > 100


def test_no_docstring_holds_history():
    found = [f"{p.relative_to(ROOT)}:{line}: {hit}"
             for p in sources() for line, doc in docstrings(p.read_text())
             for hit in history_in(doc)]
    assert not found, "\n".join(found)


def test_no_pyproject_comment_holds_history():
    comments = [(i, line.split("#", 1)[1]) for i, line in
                enumerate((ROOT / "pyproject.toml").read_text().splitlines(), 1) if "#" in line]
    found = [f"pyproject.toml:{i}: {hit}" for i, c in comments for hit in history_in(c)]
    assert not found, "\n".join(found)


@pytest.mark.parametrize("planted", [
    "Figures of 2026-12-24 on the CI runner.",
    "Measured in Dec 2026.",
    "20 -> 13 ns per pose pair through length_to_pose.",
    "A batch took 4.9 s to compile.",
    "costs ~60 us per argument",
    "took 6 min",
    "(measured: 8 of the 10 starts)",
    "cheap and, measured, better",
    "on an idle machine",
    "an AMD EPYC with AVX-512",
    "took 115ns",
    "at load 1.4",
    "on the 2-core CI runner",
    "Tried and not kept: numba-IR inlining.",
    "26 at the previous review",
    "the same code as before eps existed",
    "point capture throughout",
])
def test_a_planted_history_note_is_caught(planted):
    source = f'"""Module.\n\n{planted}\n"""\n\nX = 1\n"""An attribute."""\n'
    assert history_in(docstrings(source)[0][1])
    attribute = f'"""Module."""\n\nX = 1\n"""{planted}"""\n'
    assert any(history_in(d) for _, d in docstrings(attribute))


@pytest.mark.parametrize("clean", [
    "Time in the paper's time units; angles in radians.",
    "The arrival angle phi is measured at the target centre from the x axis.",
    "The load average (1-, 5- and 15-minute) around the run.",
    "Each of the 3 segments; 1e-9 of a radius; the 1s of the matrix.",
    "Redraw within its budget 300 ms.",
    "Every figure is measured in the same process.",
    "the redraw's server time, measured and printed",
    "8 columns per AVX-512 instruction",
])
def test_what_is_not_history_passes(clean):
    assert not history_in(clean), history_in(clean)
