"""No test races the clock (issue 30): a test asserts what a command did, never how long it
took, so that the suite passes on a machine shared with other jobs.

The clock (``time.perf_counter``, ``time.time``, ``time.monotonic`` and their ``_ns``
forms, ``timeit``) is read in one module of the tests only, ``testkit/waiting.py``, whose
``wait_until`` is a hang guard; every other test module must not read it. A planted
offender in a temporary file shows that the search finds each form.
"""

from __future__ import annotations

import ast
from pathlib import Path

TESTS = Path(__file__).resolve().parent
ALLOWED = {TESTS / "testkit" / "waiting.py"}
CLOCKS = {"perf_counter", "perf_counter_ns", "monotonic", "monotonic_ns", "time", "time_ns",
          "process_time", "thread_time"}


def clock_reads(path: Path) -> list[str]:
    """``file:line: name`` for every read of a clock in ``path``: a call of ``time.<clock>``
    or of a clock imported from ``time`` by name, and any import of ``timeit``."""
    tree = ast.parse(path.read_text(), filename=str(path))
    imported = set()
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module == "time":
            imported |= {a.asname or a.name for a in node.names if a.name in CLOCKS}
        if isinstance(node, ast.Import | ast.ImportFrom):
            names = [a.name for a in node.names] + [node.module or ""] if isinstance(
                node, ast.ImportFrom) else [a.name for a in node.names]
            if "timeit" in names:
                found.append(f"{path.name}:{node.lineno}: timeit")
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        f = node.func
        if isinstance(f, ast.Attribute) and f.attr in CLOCKS and isinstance(f.value, ast.Name) \
                and f.value.id == "time":
            found.append(f"{path.name}:{node.lineno}: time.{f.attr}()")
        elif isinstance(f, ast.Name) and f.id in imported:
            found.append(f"{path.name}:{node.lineno}: {f.id}()")
    return found


def test_no_test_reads_the_clock():
    found = [hit for p in sorted(TESTS.rglob("*.py")) if p not in ALLOWED
             for hit in clock_reads(p)]
    assert not found, "wall-time reads in tests (use testkit.waiting.wait_until as a hang " \
                      "guard, and assert behaviour):\n" + "\n".join(found)


def test_the_search_finds_each_form(tmp_path):
    planted = tmp_path / "test_planted.py"
    planted.write_text(
        "import time\nfrom time import perf_counter as pc, monotonic\nimport timeit\n"
        "def test_x():\n    t0 = time.perf_counter()\n    assert pc() - t0 < 1.5\n"
        "    assert monotonic() < 2 and time.time() > 0\n")
    hits = clock_reads(planted)
    assert len(hits) == 5, hits  # timeit, time.perf_counter, pc, monotonic, time.time
