"""The fast lane covers every test module (issue 30): ``pytest -m "not slow"`` runs at least
one test of each, so that no module is seen only by the full suite. A module marked slow as
a whole (``pytestmark``) or with every test marked slow fails here; a planted module shows
the check can fail.
"""

from __future__ import annotations

import ast
from pathlib import Path

TESTS = Path(__file__).resolve().parent


def _is_slow(decorator: ast.expr) -> bool:
    return "mark.slow" in ast.unparse(decorator)


def fast_tests(path: Path) -> list[str]:
    """The test functions of ``path`` not marked slow (none when the module is)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Name) and t.id == "pytestmark" for t in node.targets) \
                and "mark.slow" in ast.unparse(node.value):
            return []
    return [n.name for n in ast.walk(tree)
            if isinstance(n, ast.FunctionDef) and n.name.startswith("test_")
            and not any(_is_slow(d) for d in n.decorator_list)]


def test_every_test_module_has_a_fast_test():
    modules = sorted(TESTS.rglob("test_*.py"))
    assert len(modules) > 50
    empty = [str(p.relative_to(TESTS)) for p in modules if not fast_tests(p)]
    assert not empty, f"test modules with no test in the fast lane: {empty}"


def test_the_check_can_fail(tmp_path):
    planted = tmp_path / "test_planted.py"
    planted.write_text("import pytest\n\n\n@pytest.mark.slow\ndef test_a():\n    pass\n")
    assert fast_tests(planted) == []
    planted.write_text("import pytest\npytestmark = pytest.mark.slow\n\n\ndef test_a():\n"
                       "    pass\n")
    assert fast_tests(planted) == []
    planted.write_text("def test_a():\n    pass\n")
    assert fast_tests(planted) == ["test_a"]
