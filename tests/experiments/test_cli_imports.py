"""The command line's one mechanism for lazy imports (issue 29): building the parser loads
no heavy module; the command modules import nothing inside a function (what they need late
they read from :mod:`experiments.commands.heavy`); every name there resolves; only the
``explore`` subcommand reaches the explorer. What is checked is which modules get imported,
not how long it takes.
"""

from __future__ import annotations

import ast
import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest
from testkit.cli import HEAVY

from experiments.commands import heavy

ROOT = Path(__file__).resolve().parents[2]
COMMAND_MODULES = sorted((ROOT / "experiments" / "commands").glob("*.py")) + [
    ROOT / "experiments" / "cli.py"]
NOT_AT_START = (*HEAVY, "llvmlite", "tqdm", "panel", "pyarrow", "distributed", "ompl")
"""Modules whose import costs a noticeable part of a second or more (or an optional extra):
none may be loaded by building the parser."""


def test_building_the_parser_imports_nothing_heavy():
    code = ("import json, sys; from experiments.cli import build_parser; build_parser(); "
            "print(json.dumps(sorted(sys.modules)))")
    loaded = json.loads(subprocess.run([sys.executable, "-c", code], capture_output=True,
                                       text=True, check=True, cwd=ROOT).stdout)
    bad = [m for m in loaded if m.split(".")[0] in NOT_AT_START or m in NOT_AT_START]
    assert bad == []


def local_imports(paths) -> list[str]:
    """Every import statement below the top level of ``paths`` (file:line)."""
    found = []
    for p in paths:
        tree = ast.parse(p.read_text())
        top = {id(n) for n in tree.body}
        found += [f"{p.name}:{n.lineno}" for n in ast.walk(tree)
                  if isinstance(n, ast.Import | ast.ImportFrom) and id(n) not in top]
    return found


def test_command_modules_import_only_at_their_top():
    assert local_imports(COMMAND_MODULES) == []


def test_a_planted_local_import_is_found(tmp_path):
    planted = tmp_path / "planted.py"
    planted.write_text("import os\n\n\ndef run(args):\n    from reach.game import analyze\n"
                       "    return analyze\n")
    assert local_imports([planted]) == ["planted.py:5"]


@pytest.mark.parametrize("name", sorted(heavy.MODULES))
def test_every_lazy_name_resolves(name):
    assert importlib.util.find_spec(heavy.MODULES[name]) is not None, heavy.MODULES[name]


def test_every_lazy_name_is_read():
    """No stale entry: each name of the table is read as ``heavy.<name>`` by a command."""
    text = "".join(p.read_text() for p in COMMAND_MODULES)
    assert [n for n in heavy.MODULES if f"heavy.{n}" not in text] == []


def test_an_unknown_name_says_where_to_add_it():
    with pytest.raises(AttributeError, match="MODULES"):
        heavy.no_such_module  # noqa: B018


def test_only_the_explore_subcommand_reaches_the_explorer():
    """The import contract protects ``explorer`` from every importer but the explore
    subcommand; read through :mod:`experiments.commands.heavy`, the same rule holds here."""
    readers = sorted({p.name for p in COMMAND_MODULES for n in ast.walk(ast.parse(p.read_text()))
                      if isinstance(n, ast.Attribute) and n.attr == "explorer"
                      and getattr(n.value, "id", None) == "heavy"})
    assert readers == ["explore.py"]
