"""The house rules of the code, checked on the source (issue 16).

- the import layers, forbidden and protected imports of ``[tool.importlinter]`` in
  pyproject.toml (import-linter), with no ``ignore_imports`` exception, each contract broken
  by a planted violation in a copy of the tree; no import cycle among the modules;
- below the game floor (``reach.dubins``, ``reach.sets``, ``reach.certify``) no code names
  ``GameParams``: those layers work on time fields and configurations (issue 28);
- no underscore name crosses a module boundary: no ``from m import _x``, and an attribute
  ``obj._x`` is read only in the module that defines ``_x`` (a library's private internals
  included);
- no function-local import, except of an optional or heavy dependency with a comment on the
  line saying so;
- no module over 400 lines (no exception: a long module is split);
- frozen dataclasses with six or more fields are keyword-only; ``object.__setattr__`` only
  in ``__post_init__``;
- the readings' names are spelled only in ``reach/game/readings.py``.
"""

from __future__ import annotations

import ast
import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("reach", "ocp", "experiments", "paper_figures", "explorer")
MAX_LINES = 400
READING_NAMES = {"pointwise", "head-on", "head_on", "guaranteed"}


def sources() -> list[Path]:
    return sorted(p for pkg in PACKAGES for p in (ROOT / pkg).rglob("*.py"))


def module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def tree(path: Path) -> ast.Module:
    return ast.parse(path.read_text(), filename=str(path))


def rel(path: Path) -> str:
    return path.relative_to(ROOT).as_posix() if path.is_relative_to(ROOT) else str(path)


# ------------------------------------------------------------------------------ imports


def test_import_contracts_hold():
    proc = lint_imports(ROOT)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]


def lint_imports(root: Path, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    exe = shutil.which("lint-imports", path=str(Path(sys.executable).parent))
    if exe is None:
        pytest.fail("lint-imports not installed (the test extra has import-linter)")
    return subprocess.run([exe, "--no-cache"], cwd=root, capture_output=True, text=True,
                          env=env)


def contracts() -> list[dict]:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"][
        "contracts"]


def test_import_contracts_have_no_exceptions():
    found = [(c["name"], k) for c in contracts() for k in c if "ignore" in k]
    assert not found, found


# one planted import per contract (the contract's name -> the module planted and its import)
PLANTS = {
    "reach is layered": ("reach/dubins/probe_up.py", "import reach.game.setting"),
    "reach imports none": ("reach/game/probe_ocp.py", "import ocp.timefield"),
    "ocp imports only": ("ocp/probe_sets.py", "import reach.sets.dominance"),
    "paper_figures draws": ("paper_figures/probe_cli.py", "import experiments.io"),
    "explorer draws": ("explorer/probe_cli.py", "import experiments.io"),
    "nothing imports explorer": ("experiments/studies/probe_explorer.py",
                                 "import explorer.scene"),
}


def test_every_import_contract_breaks_on_a_planted_violation(tmp_path):
    names = [c["name"] for c in contracts()]
    assert sorted(names) == sorted(n for n in names if any(n.startswith(k) for k in PLANTS))
    for pkg in PACKAGES:
        shutil.copytree(ROOT / pkg, tmp_path / pkg,
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    shutil.copy(ROOT / "pyproject.toml", tmp_path)
    env = {**os.environ, "PYTHONPATH": str(tmp_path)}  # the copy, ahead of the editable install
    clean = lint_imports(tmp_path, env)
    assert clean.returncode == 0, clean.stdout[-4000:] + clean.stderr[-2000:]
    for rel_path, line in PLANTS.values():
        (tmp_path / rel_path).write_text(line + "\n")
    proc = lint_imports(tmp_path, env)
    assert proc.returncode != 0
    broken = [n for n in names if f"{n} BROKEN" in proc.stdout]
    assert sorted(broken) == sorted(names), proc.stdout[-4000:]


def import_graph() -> dict[str, set[str]]:
    """Module -> first-party modules it imports (any nesting level), resolved to modules."""
    mods = {module_name(p): p for p in sources()}
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for m, path in mods.items():
        is_pkg = path.name == "__init__.py"
        for node in ast.walk(tree(path)):
            targets = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    pkg = m if is_pkg else m.rsplit(".", 1)[0]
                    for _ in range(node.level - 1):
                        pkg = pkg.rsplit(".", 1)[0]
                    base = f"{pkg}.{base}" if base else pkg
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in mods else base
                           for a in node.names]
            for t in targets:
                while t and t not in mods:
                    t = t.rsplit(".", 1)[0] if "." in t else ""
                if t and t != m:
                    graph[m].add(t)
    return graph


def test_no_import_cycles():
    graph = import_graph()
    # a package's __init__ re-exports its submodules; a submodule that imports its own
    # package's __init__ would close a cycle, and so would any longer loop
    index, low, stack, on, cycles = {}, {}, [], set(), []
    counter = [0]

    def strong(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in graph:
        if v not in index:
            strong(v)
    assert not cycles, cycles


# ------------------------------------------------------------------------- the game floor

BELOW_THE_GAME = ("reach/dubins", "reach/sets", "reach/certify")


def names_game_params(path: Path) -> list[str]:
    """Where a module's code names ``GameParams`` (an identifier, attribute, import or string
    annotation; docstrings and comments may mention it)."""
    found = []
    for node in ast.walk(tree(path)):
        hit = ((isinstance(node, ast.Name) and node.id == "GameParams")
               or (isinstance(node, ast.Attribute) and node.attr == "GameParams")
               or (isinstance(node, ast.alias) and "GameParams" in (node.name, node.asname))
               or (isinstance(node, ast.arg) and node.annotation is not None
                   and "GameParams" in ast.unparse(node.annotation)))
        if hit:
            found.append(f"{rel(path)}:{getattr(node, 'lineno', '?')}")
    return found


def test_nothing_below_the_game_names_game_params():
    found = [f for d in BELOW_THE_GAME for p in sorted((ROOT / d).rglob("*.py"))
             for f in names_game_params(p)]
    assert not found, "\n".join(found)


def test_game_params_check_can_fail(tmp_path):
    p = tmp_path / "probe.py"
    p.write_text("from reach.params import GameParams, check_positive_finite\n"
                 "import reach.params as rp\n"
                 "def f(params: 'GameParams'):\n    return rp.GameParams.paper()\n")
    assert len(names_game_params(p)) == 3  # the import, the annotation, the attribute
    p.write_text("from reach.params import check_positive_finite\n")
    assert names_game_params(p) == []


# ------------------------------------------------------------------------ private names


def defined_private_names(t: ast.Module) -> set[str]:
    names = set()
    for node in ast.walk(t):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            names.add(node.name)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            names.add(node.id)
        elif isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store):
            names.add(node.attr)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.arg):
            names.add(node.arg)
        elif isinstance(node, ast.alias):
            names.add((node.asname or node.name).split(".")[0])
    return {n for n in names if n.startswith("_") and not n.startswith("__")}


def is_private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def private_crossings(path: Path) -> list[str]:
    t = tree(path)
    own = defined_private_names(t)
    found = []
    for node in ast.walk(t):
        if isinstance(node, ast.ImportFrom):
            for a in node.names:
                if a.name.startswith("_") and not a.name.startswith("__"):
                    found.append(f"{rel(path)}:{node.lineno}: from {node.module} import {a.name}")
            if node.module and any(map(is_private, node.module.split("."))):
                found.append(f"{rel(path)}:{node.lineno}: import of private {node.module}")
        elif isinstance(node, ast.Import):
            for a in node.names:
                if any(map(is_private, a.name.split("."))):
                    found.append(f"{rel(path)}:{node.lineno}: import of private {a.name}")
        elif isinstance(node, ast.Attribute):
            a = node.attr
            if a.startswith("_") and not a.startswith("__") and a not in own and not (
                    _documented_public(node)):
                found.append(f"{rel(path)}:{node.lineno}: .{a}")
    return found


PUBLIC_UNDERSCORED = {("os", "_exit")}
"""Standard-library names that are public despite the underscore (documented API)."""


def _documented_public(node: ast.Attribute) -> bool:
    return isinstance(node.value, ast.Name) and (node.value.id, node.attr) in PUBLIC_UNDERSCORED


def test_no_private_name_crosses_a_module():
    found = [f for p in sources() for f in private_crossings(p)]
    assert not found, "\n".join(found)


def test_private_check_can_fail(tmp_path):
    p = ROOT / "reach" / "_probe_not_a_module.py"
    try:
        p.write_text("from reach.dubins import kernels as K\nK._x\nfrom a import _y\n")
        assert len(private_crossings(p)) == 2
    finally:
        p.unlink()


# ------------------------------------------------------------------- function-local imports


def local_imports(path: Path) -> list[str]:
    lines = path.read_text().splitlines()
    found = []
    for fn in ast.walk(tree(path)):
        if not isinstance(fn, ast.FunctionDef | ast.AsyncFunctionDef):
            continue
        for node in ast.walk(fn):
            if isinstance(node, ast.Import | ast.ImportFrom):
                line = lines[node.lineno - 1]
                before = lines[node.lineno - 2].strip() if node.lineno > 1 else ""
                if "#" not in line and not before.startswith("#"):
                    found.append(f"{rel(path)}:{node.lineno}: {line.strip()}")
    return found


def test_function_local_imports_say_why():
    found = [f for p in sources() for f in local_imports(p)]
    assert not found, "\n".join(found)


# ------------------------------------------------------------------------------ sizes


def long_modules(paths) -> list[str]:
    """The modules among ``paths`` over ``MAX_LINES`` lines, with their line counts."""
    return [f"{rel(p)}: {n} lines" for p in paths
            if (n := len(p.read_text().splitlines())) > MAX_LINES]


def test_no_module_is_long():
    long = long_modules(sources())
    assert not long, "\n".join(long)


def test_a_long_module_is_caught_whatever_its_docstring_says(tmp_path):
    planted = tmp_path / "long.py"
    planted.write_text('"""Why this module is long: it says so."""\n' + "x = 1\n" * MAX_LINES)
    short = tmp_path / "short.py"
    short.write_text("x = 1\n" * MAX_LINES)
    assert long_modules([planted, short]) == [f"{planted}: {MAX_LINES + 1} lines"]


# -------------------------------------------------------------------------- dataclasses


def dataclass_problems(path: Path) -> list[str]:
    found = []
    t = tree(path)
    for node in ast.walk(t):
        if isinstance(node, ast.ClassDef):
            for d in node.decorator_list:
                if not (isinstance(d, ast.Call) and getattr(d.func, "id", "") == "dataclass"):
                    continue
                kw = {k.arg: k.value for k in d.keywords}
                frozen = getattr(kw.get("frozen"), "value", False)
                kw_only = getattr(kw.get("kw_only"), "value", False)
                fields = [s for s in node.body if isinstance(s, ast.AnnAssign)
                          and "ClassVar" not in ast.unparse(s.annotation)]
                if frozen and len(fields) >= 6 and not kw_only:
                    found.append(f"{rel(path)}:{node.lineno}: {node.name} has {len(fields)} "
                                 "fields and is not kw_only")
        if isinstance(node, ast.FunctionDef) and node.name != "__post_init__":
            for sub in ast.walk(node):
                if (isinstance(sub, ast.Call) and isinstance(sub.func, ast.Attribute)
                        and sub.func.attr == "__setattr__"
                        and getattr(sub.func.value, "id", "") == "object"):
                    found.append(f"{rel(path)}:{sub.lineno}: object.__setattr__ in {node.name}")
    return found


def test_wide_results_are_keyword_only_and_never_patched():
    found = [f for p in sources() for f in dataclass_problems(p)]
    assert not found, "\n".join(found)


# ----------------------------------------------------------------------------- readings


def reading_literals(path: Path) -> list[str]:
    found = []

    def lit(n):
        return isinstance(n, ast.Constant) and n.value in READING_NAMES

    t = tree(path)
    exports = {id(n.value) for n in ast.walk(t) if isinstance(n, ast.Assign)
               and any(getattr(x, "id", None) == "__all__" for x in n.targets)}
    # the lazy re-export tables of the package __init__s name functions, not readings
    exports |= {id(sub) for n in ast.walk(t) if isinstance(n, ast.Call)
                and getattr(n.func, "id", None) == "lazy_exports" for sub in ast.walk(n)}
    for node in ast.walk(t):
        hits = []
        if id(node) in exports:
            continue
        if isinstance(node, ast.Compare):
            hits = [n for n in [node.left, *node.comparators] if lit(n)]
            for c in node.comparators:
                if isinstance(c, ast.Tuple | ast.List | ast.Set):
                    hits += [e for e in c.elts if lit(e)]
        elif isinstance(node, ast.Tuple | ast.List | ast.Set):
            hits = [e for e in node.elts if lit(e)]
        elif isinstance(node, ast.Dict):
            hits = [k for k in node.keys if k is not None and lit(k)]
        elif isinstance(node, ast.keyword) and node.arg in ("reading", "readings"):
            hits = [node.value] if lit(node.value) else []
        elif isinstance(node, ast.FunctionDef):
            defaults = node.args.defaults + node.args.kw_defaults
            hits = [d for d in defaults if d is not None and lit(d)]
        found += [f"{rel(path)}:{h.lineno}: {h.value!r}" for h in hits]
    return sorted(set(found))


def test_reading_names_come_from_the_registry():
    registry = ROOT / "reach" / "game" / "readings.py"
    found = [f for p in sources() if p != registry for f in reading_literals(p)]
    assert not found, "\n".join(found)


# ----------------------------------------------------------------------------- exports


@pytest.mark.parametrize("package", ["reach", "reach.dubins", "reach.sets", "reach.certify",
                                     "reach.game"])
def test_every_lazy_export_is_the_defining_modules_object(package):
    import importlib
    import inspect

    pkg = importlib.import_module(package)
    for name in pkg.__all__:
        value = getattr(pkg, name)
        assert not isinstance(value, type(pkg)), f"{package}.{name} is a module"
        if inspect.isfunction(value) or inspect.isclass(value):
            assert value.__module__.startswith("reach."), (package, name, value.__module__)
