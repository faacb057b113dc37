"""The Examples sections of the public entry points run, and say what they print (issue 33).

The entry points are the functions (and the classes a user constructs) that ``import reach``
and each layer's package export: ``reach``, ``reach.params``, ``reach.dubins``,
``reach.sets``, ``reach.certify``, ``reach.game`` and ``ocp``. Each must have an
``Examples`` section (numpydoc), and every example is run as a doctest, one test per object,
in the namespace of the module that defines it. :data:`NO_EXAMPLE` lists the exported
helpers without one, each with the reason.
"""

from __future__ import annotations

import doctest
import importlib
import inspect

import pytest

PACKAGES = ("reach", "reach.params", "reach.dubins", "reach.sets", "reach.certify",
            "reach.game", "ocp")
#: Classes a user builds (the other exported classes are results, returned by functions).
CONSTRUCTED = {"GameParams", "DubinsTimeField", "DiskTimeField", "TwoStateChain",
               "LatticeResolution", "DefenderModel", "SearchOptions", "OCPTimeField"}
#: Exported helpers with no example of their own, and why.
NO_EXAMPLE = {
    "separation_bounds": "a compiled kernel of the simulator's event search, on raw arrays",
    "bisect_segments": "a step of grid_loops, on a field and segment arrays",
    "grid_loops": "the contour step of dominance_region's boundary, shown there",
    "free_radii": "a step of engagement_radius, on loops and a membership test",
    "touching_candidates": "a step of free_radii",
    "disk_reach": "a step of free_radii",
    "get_transcription": "the CasADi problem behind ocp.solve_to_*, shown there",
    "Indexing": "a type alias (the chain's two indexings of percentage(n))",
    "play_game": "one game of simulate, on the simulator's running state; shown there",
    "paper_reading": "analyze_reading's step for a checked name and a base boundary, shown there",
}
#: Entry points whose examples are in their package's docstring: their modules are at the
#: length limit (400 lines) and being changed by other tasks.
IN_PACKAGE = {
    "reach.dubins": ("DiskTimeField", "solve_to_disk"),
    "reach.certify": ("breach_search",),
}
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE
IN_PACKAGE_OBJECTS = [getattr(importlib.import_module(pkg), n)
                      for pkg, names in IN_PACKAGE.items() for n in names]


def entry_points() -> dict[str, object]:
    """Name -> object of every entry point, once each (an object exported by several
    packages under its defining module's name)."""
    out: dict[str, object] = {}
    for pkg in PACKAGES:
        mod = importlib.import_module(pkg)
        for name in mod.__all__:
            obj = getattr(mod, name)
            if name in NO_EXAMPLE or not callable(obj) or obj in IN_PACKAGE_OBJECTS:
                continue
            if inspect.isclass(obj) and name not in CONSTRUCTED:
                continue
            home = getattr(getattr(obj, "py_func", obj), "__module__", pkg)
            out.setdefault(f"{home}.{name}", obj)
    return out


ENTRY_POINTS = entry_points()


def test_there_are_entry_points():
    assert len(ENTRY_POINTS) > 60
    assert {"reach.game.analysis.analyze", "reach.dubins.shortest.path_to_point",
            "reach.params.GameParams"} <= set(ENTRY_POINTS)


@pytest.mark.parametrize("name", sorted(ENTRY_POINTS))
def test_entry_point_example_runs(name):
    obj = ENTRY_POINTS[name]
    doc = inspect.getdoc(obj) or ""
    assert "Examples\n--------" in doc, f"{name} has no Examples section"
    module = importlib.import_module(name.rpartition(".")[0])
    tests = doctest.DocTestFinder(recurse=False).find(obj, name, module=module,
                                                      globs=dict(vars(module)))
    assert tests and tests[0].examples, f"{name}: no doctest found"
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    for t in tests:
        runner.run(t)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{name}: {result.failed} of {result.attempted} examples failed"


@pytest.mark.parametrize("pkg", ["reach", *IN_PACKAGE])
def test_package_example_runs(pkg):
    module = importlib.import_module(pkg)
    test = doctest.DocTestFinder(recurse=False).find(module, pkg, globs={})
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    for t in test:
        runner.run(t)
    result = runner.summarize(verbose=False)
    assert result.attempted > 0 and result.failed == 0
    for name in IN_PACKAGE.get(pkg, ()):  # each named entry point is used in the example
        assert f"{name}(" in module.__doc__, name
