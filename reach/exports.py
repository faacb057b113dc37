"""Lazy re-exports for package ``__init__`` modules (PEP 562).

A package lists which of its modules defines each public name; a name is imported on first
use, so ``import reach`` (or importing one small module such as ``reach.game.readings``,
which runs every parent ``__init__``) does not load numba and compile kernels before
anything asks for them. ``dubins-defense --help`` and a parameter error stay fast.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable

__all__ = ["lazy_exports"]


def lazy_exports(
    package: str, sources: dict[str, tuple[str, ...]]
) -> tuple[list[str], Callable[[str], object], Callable[[], list[str]]]:
    """``__all__``, ``__getattr__`` and ``__dir__`` for a package re-exporting names lazily.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    sources : dict of str to tuple of str
        Module (absolute dotted name) -> the public names it defines.

    Returns
    -------
    tuple
        ``(__all__, __getattr__, __dir__)`` to assign in the package's namespace.
    """
    where = {name: module for module, names in sources.items() for name in names}
    namespace = importlib.import_module(package).__dict__

    def __getattr__(name: str) -> object:
        module = where.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module), name)
        namespace[name] = value  # later lookups skip this function
        return value

    def __dir__() -> list[str]:
        return sorted(set(namespace) | set(where))

    return sorted(where), __getattr__, __dir__
