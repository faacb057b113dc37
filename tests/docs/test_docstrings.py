"""Every public name has a numpydoc docstring with the sections it needs (issue 19).

The public names are those in the ``__all__`` of every module and package of ``reach``,
``ocp``, ``experiments`` and (where its extra, Panel, is installed) ``explorer`` (found by
walking the packages). Each object is checked once, in the module that defines it (where a
fix goes), by one test per module:

- a function or method-like callable needs a docstring; with parameters (other than
  ``*args`` / ``**kwargs``) a ``Parameters`` section; returning a value (a return annotation
  other than ``None``, or a ``return <value>`` in its body) a ``Returns`` (or ``Yields``)
  section;
- a class needs a docstring, and when its constructor takes parameters a ``Parameters`` or
  ``Attributes`` section (in the class docstring or ``__init__``'s);
- any other object (a constant, a type alias) needs a docstring after its assignment or a
  ``#:`` comment before it or on its line.

A section is a title line followed by a line of dashes, as numpydoc writes it.

``docstring_debt.txt`` beside this file lists the failures known when the check was added
(modules still being rewritten). It can only shrink: a failure not on it fails the test, and
so does an entry on it that no longer fails (delete the line).
"""

from __future__ import annotations

import ast
import dataclasses
import importlib
import importlib.util
import inspect
import pkgutil
import re
import textwrap
from collections import defaultdict
from pathlib import Path
from types import ModuleType

import pytest

ROOTS = ("reach", "ocp", "experiments") + (
    ("explorer",) if importlib.util.find_spec("panel") else ())  # explorer needs its extra


def walk(root: str) -> list[str]:
    pkg = importlib.import_module(root)
    names = [root]
    for info in pkgutil.walk_packages(pkg.__path__, prefix=root + "."):
        if not info.name.endswith(".__main__"):
            names.append(info.name)
    return names


def sections(doc: str | None) -> set[str]:
    """Titles of the numpydoc sections of ``doc``."""
    lines = inspect.cleandoc(doc or "").splitlines()
    return {a.strip() for a, b in zip(lines, lines[1:], strict=False)
            if a.strip() and re.fullmatch(r"\s*-{3,}\s*", b) and len(b.strip()) >= len(a.strip())}


def has_parameters(fn) -> bool:
    try:
        params = inspect.signature(fn).parameters.values()
    except (TypeError, ValueError):
        return False
    return any(p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD) and p.name not in ("self", "cls")
               for p in params)


def returns_value(fn) -> bool:
    try:
        ann = inspect.signature(fn).return_annotation
    except (TypeError, ValueError):
        ann = inspect.Signature.empty
    if ann is not inspect.Signature.empty:
        return ann not in (None, "None", "NoReturn", "typing.NoReturn")
    try:
        tree = ast.parse(textwrap.dedent(inspect.getsource(fn)))
    except (OSError, TypeError, SyntaxError):
        return False
    body = tree.body[0]
    nested = {id(n) for node in ast.walk(body) if node is not body
              and isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda)
              for n in ast.walk(node)}
    return any(isinstance(n, ast.Return | ast.Yield | ast.YieldFrom)
               and getattr(n, "value", None) is not None and id(n) not in nested
               for n in ast.walk(body))


def documented_constants(module: ModuleType) -> tuple[set[str], set[str]]:
    """(names assigned at the top level of ``module``, those with a docstring or ``#:``)."""
    try:
        source = inspect.getsource(module)
    except (OSError, TypeError):
        return set(), set()
    lines = source.splitlines()
    body = ast.parse(source).body
    assigned, documented = set(), set()
    for i, node in enumerate(body):
        if not isinstance(node, ast.Assign | ast.AnnAssign):
            continue
        targets = node.targets if isinstance(node, ast.Assign) else [node.target]
        names = {n.id for t in targets for n in ast.walk(t) if isinstance(n, ast.Name)}
        assigned |= names
        nxt = body[i + 1] if i + 1 < len(body) else None
        after = (isinstance(nxt, ast.Expr) and isinstance(nxt.value, ast.Constant)
                 and isinstance(nxt.value.value, str))
        before = node.lineno >= 2 and lines[node.lineno - 2].lstrip().startswith("#:")
        inline = "#:" in lines[node.end_lineno - 1]
        if after or before or inline:
            documented |= names
    return assigned, documented


def own_class_doc(cls: type) -> str | None:
    """The class's own docstring (not the signature dataclasses put there when it has none)."""
    doc = cls.__doc__
    if not doc or not doc.strip():
        return None
    if dataclasses.is_dataclass(cls) and doc.startswith(cls.__name__ + "("):
        return None
    return doc


def problems_of(name: str, obj: object, consts: tuple[set[str], set[str]]) -> list[str]:
    if inspect.isclass(obj):
        if own_class_doc(obj) is None:
            return ["no docstring"]
        init_doc = obj.__init__.__doc__ if "__init__" in vars(obj) else None
        found = sections(obj.__doc__) | sections(init_doc)
        if has_parameters(obj) and not found & {"Parameters", "Attributes"}:
            return ["no Parameters or Attributes section"]
        return []
    fn = getattr(obj, "py_func", obj)  # a numba dispatcher: the Python function it compiles
    if inspect.isroutine(fn):
        doc = fn.__doc__
        if not doc or not doc.strip():
            return ["no docstring"]
        found, out = sections(doc), []
        if has_parameters(fn) and "Parameters" not in found:
            out.append("no Parameters section")
        if returns_value(fn) and not found & {"Returns", "Yields"}:
            out.append("no Returns section")
        return out
    assigned, documented = consts
    if name in assigned and name not in documented:
        return ["constant without a docstring or #: comment"]
    return []


def public_objects() -> dict[str, list[tuple[str, object]]]:
    """Defining module -> [(name, object)], each public object once."""
    mods = {m: importlib.import_module(m) for root in ROOTS for m in walk(root)}
    seen: set[tuple[str, int]] = set()
    by_home: dict[str, list[tuple[str, object]]] = defaultdict(list)
    for modname, mod in mods.items():
        for name in getattr(mod, "__all__", ()):
            obj = getattr(mod, name)
            if (name, id(obj)) in seen:
                continue
            seen.add((name, id(obj)))
            home = getattr(obj, "__module__", None) if (
                inspect.isclass(obj) or inspect.isroutine(obj)) else None
            if home not in mods:  # a constant: the first exporter that assigns it
                home = next((m for m in mods if name in getattr(mods[m], "__all__", ())
                             and getattr(mods[m], name) is obj
                             and name in documented_constants(mods[m])[0]), modname)
            by_home[home].append((name, obj))
    return dict(by_home)


OBJECTS = public_objects()
DEBT_FILE = Path(__file__).with_name("docstring_debt.txt")
DEBT = {line.strip() for line in DEBT_FILE.read_text().splitlines()
        if line.strip() and not line.startswith("#")}


def test_section_parser():
    doc = """Summary.

    Parameters
    ----------
    x : float

    Returns
    -------
    float
    """
    assert sections(doc) == {"Parameters", "Returns"}
    assert sections("Summary.\n\nParameters\n\nx : float") == set()


def test_the_walk_finds_public_names():
    assert sum(len(v) for v in OBJECTS.values()) > 100


@pytest.mark.parametrize("module", sorted(OBJECTS))
def test_public_names_have_numpydoc_docstrings(module):
    consts = documented_constants(importlib.import_module(module))
    failures = {f"{module}.{name}: {p}" for name, obj in OBJECTS[module]
                for p in problems_of(name, obj, consts)}
    new = sorted(failures - DEBT)
    assert not new, "\n".join(new)
    paid = sorted(d for d in DEBT if d.startswith(f"{module}.") and d not in failures
                  and d.split(":")[0].rsplit(".", 1)[0] == module)
    assert not paid, "fixed; delete from docstring_debt.txt:\n" + "\n".join(paid)


def test_debt_names_only_public_objects_that_exist():
    known = {f"{m}.{name}" for m, objs in OBJECTS.items() for name, _ in objs}
    stale = sorted(d for d in DEBT if d.split(":")[0] not in known)
    assert not stale, "\n".join(stale)
