"""Run every figure script: ``make_all(out_dir, only=None, quick=False)``.

The scripts share one cache (the analysis under both readings, the boundary of C at the
head-on configuration, simulations), so the expensive results are computed once per run.
"""

from __future__ import annotations

import importlib
import time
from collections.abc import Iterable
from pathlib import Path

__all__ = ["DEFAULT_OUT", "FIGURES", "make_all"]

#: Figure number -> module name (in this package).
FIGURES = {
    1: "fig01_setting",
    2: "fig02_dubins_paths",
    3: "fig03_reachable_sets",
    4: "fig04_outcomes",
    5: "fig05_critical",
    6: "fig06_capture_and_arc",
    7: "fig07_markov",
    8: "fig08_trajectories",
    9: "fig09_montecarlo",
}

#: Default output folder (git-ignored).
DEFAULT_OUT = Path(__file__).resolve().parent / "out"


def _select(only: Iterable[int] | None) -> list[int]:
    if only is None:
        return sorted(FIGURES)
    nums = []
    for n in only:
        if isinstance(n, bool) or int(n) != n or int(n) not in FIGURES:
            raise ValueError(f"unknown figure {n!r}; the figures are "
                             f"{', '.join(map(str, sorted(FIGURES)))}")
        nums.append(int(n))
    return sorted(set(nums))


def make_all(out_dir: str | Path | None = None, only: Iterable[int] | None = None,
             quick: bool = False, log=None) -> list[Path]:
    """Write the figures (``figNN_name.pdf`` and ``.png``) into ``out_dir``.

    Parameters
    ----------
    out_dir : str or Path, optional
        Output folder, created if needed; default :data:`DEFAULT_OUT`.
    only : iterable of int, optional
        Figure numbers to make (default: all of :data:`FIGURES`). An unknown number raises
        ``ValueError`` before anything is written.
    quick : bool
        Reduced Monte Carlo and OCP sizes (for tests and previews).
    log : callable, optional
        Called with one line per figure (number, seconds, files).

    Returns
    -------
    list of Path
        Every file written, in figure order.
    """
    nums = _select(only)
    out = Path(DEFAULT_OUT if out_dir is None else out_dir)
    cache: dict = {}
    files: list[Path] = []
    for n in nums:
        mod = importlib.import_module(f"{__package__}.{FIGURES[n]}")
        t0 = time.perf_counter()
        written = mod.make(out, quick=quick, cache=cache)
        files.extend(written)
        if log is not None:
            log(f"fig {n}: {time.perf_counter() - t0:6.1f} s  "
                + ", ".join(p.name for p in written))
    return files
