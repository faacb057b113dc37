"""Wall time of the certified answers, and of each kept optimization, measured in one run.

Run as ``dubins-defense bench --certify [--baseline DIR] [--quick]``. The workloads are what
a user runs: the guaranteed region G at the paper's engagement, the breach search, the
``guaranteed`` reading of r_D*, ``dubins-defense guaranteed`` (G once, the breach search and
the reading) and ``analyze --reading all``, on the paper's parameters (point capture, and a
capture radius of 0.1 unless ``--quick``). Each runs in a fresh process on warm kernels
(one untimed call first), ``repeats`` times (once with a capture radius); the median is
reported.

``--baseline DIR`` runs the same workload script on another checkout of the toolkit (e.g. a
``git worktree`` of the commit before a change), interleaved with ours round by round, so
that a change in machine load hits both sides of each printed ratio (baseline / ours).

The kept optimizations that can be switched off inside one version are measured directly:
one lattice for every engagement radius
(:meth:`reach.certify.GuaranteedRegion.translated`) against a second lattice; the scalar
Dubins words with branches (``reach.dubins.kernels.point_word``) against the branch-free
choice the vectorized batches make (:func:`reach.dubins.kernels.point_path`). The others
(the defender record, the end of a piece first, the distance pre-test, the segments'
starts) live in the kernels' code and are measured by ``--baseline`` as a whole.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from statistics import median

__all__ = ["KEEP_GAIN", "PAIRS", "CertifyBench", "WORKLOAD", "run_certify_bench"]

WORKLOAD = r'''
import json, sys, time
import numpy as np
from reach.params import GameParams
try:  # the engagement's entry points moved to reach.game and take an engagement
    from reach.game import head_on, head_on_breach, head_on_guaranteed
    def G(p, r):
        return head_on_guaranteed(head_on(p, r))
    def B(p, r, lattice):
        return head_on_breach(head_on(p, r), lattice=lattice)
except ImportError:
    from reach.certify.breach import head_on_breach as B
    from reach.certify.guaranteed import head_on_guaranteed as G
from reach.game import analyze, guaranteed_engagement_radius
from experiments.studies.guaranteed import run_guaranteed
eps_list, repeats, own = json.loads(sys.argv[1])
r = 8.333333333333334
out = {}
def timed(name, f, n=None):
    f()
    ts = []
    for _ in range(repeats if n is None else n):
        t = time.perf_counter(); f(); ts.append(time.perf_counter() - t)
    out[name] = ts
for eps in eps_list:
    p = GameParams.paper().replace(capture_radius=eps)
    tag, n = f" (eps {eps:g})", (None if eps == 0.0 else 1)
    g0 = G(p, 0.0)
    g = g0.translated(r, 0.0) if own else G(p, r)
    timed("G at the engagement" + tag, lambda: G(p, r), n)
    timed("breach search with G" + tag, lambda: B(p, r, lattice=g), n)
    timed("guaranteed r_D*" + tag, lambda: guaranteed_engagement_radius(p, region=g0), n)
    timed("dubins-defense guaranteed" + tag, lambda: run_guaranteed(p), n)
    timed("analyze --reading all" + tag, lambda: analyze(p, "all"), n)
    if own:
        timed("[lattice] G at r = 0 and at r" + tag,
              lambda: (G(p, 0.0), G(p, r)), n)
        timed("[lattice] G at r = 0, moved to r" + tag,
              lambda: G(p, 0.0).translated(r, 0.0), n)
if own:
    from numba import njit
    from reach.dubins import kernels as K
    rng = np.random.default_rng(0)
    pts = rng.uniform(-6.0, 6.0, (200_000, 2))
    @njit(cache=False)
    def branchy(p):
        s = 0.0
        for i in range(p.shape[0]):
            s += K.point_word(p[i, 0], p[i, 1])[0]
        return s
    @njit(cache=False)
    def branch_free(p):
        s = 0.0
        for i in range(p.shape[0]):
            s += K.point_path(p[i, 0], p[i, 1])[0]
        return s
    timed("[words] point time, branch-free choice, 2e5 points", lambda: branch_free(pts))
    timed("[words] point time, scalar with branches, 2e5 points", lambda: branchy(pts))
print(json.dumps(out))
'''
"""The workload script, run as ``python -c`` in the checkout measured (it uses only entry
points both sides of a change have)."""

PAIRS = (("[lattice] G at r = 0 and at r", "[lattice] G at r = 0, moved to r"),
         ("[words] point time, branch-free choice, 2e5 points",
          "[words] point time, scalar with branches, 2e5 points"))
"""(without, with) for each optimization measured inside one version (the eps tag is
appended where the workload has one)."""
KEEP_GAIN = 1.3
"""The least gain (time without / time with, medians of one run) that keeps an optimization
in the code, the project's rule: the bench marks every kept optimization measured below it
(the kernel bench's too)."""


@dataclass(frozen=True, kw_only=True)
class CertifyBench:
    """Timings of :func:`run_certify_bench` (seconds, per repeat, by workload).

    Attributes
    ----------
    ours : dict of str to list of float
    baseline : dict of str to list of float, or None
    baseline_dir : str or None
    load_before, load_after : tuple of float
        The load average (1-, 5- and 15-minute) around the run.
    """

    ours: dict[str, list[float]]
    baseline: dict[str, list[float]] | None
    baseline_dir: str | None
    load_before: tuple[float, ...]
    load_after: tuple[float, ...]

    def kept_pairs(self) -> list[tuple[str, float, float]]:
        """(name, median seconds without, median seconds with) of each kept optimization
        timed in this run (:data:`PAIRS`, the name with its eps tag)."""
        tags = sorted({n[n.index(" (eps"):] for n in self.ours if " (eps" in n}) or [""]
        out = []
        for without, with_ in PAIRS:
            for tag in (tags if "[words]" not in without else [""]):
                a, b = self.ours.get(without + tag), self.ours.get(with_ + tag)
                if a and b:
                    out.append((with_[1:with_.index("]")] + tag, median(a), median(b)))
        return out

    def gains(self) -> dict[str, float]:
        """Per kept optimization timed (:meth:`kept_pairs`): time without / time with."""
        return {name: a / b for name, a, b in self.kept_pairs()}


def _run(root: Path, eps: list[float], repeats: int, own: bool) -> dict[str, list[float]]:
    env = {**os.environ, "PYTHONPATH": str(root)}
    proc = subprocess.run([sys.executable, "-c", WORKLOAD, json.dumps([eps, repeats, own])],
                          cwd=root, env=env, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        tail = (proc.stderr.strip().splitlines() or ["no output"])[-1]
        raise RuntimeError(f"the workload failed in {root}: {tail}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def run_certify_bench(baseline: str | Path | None = None, quick: bool = False,
                      repeats: int = 3, rounds: int = 2) -> CertifyBench:
    """Time the workloads (module docstring) in ``rounds`` interleaved rounds.

    Parameters
    ----------
    baseline : path, optional
        A checkout of another version of the toolkit to time beside this one.
    quick : bool
        Point capture only (no eps = 0.1 workloads).
    repeats : int
        Timed calls per workload and round.
    rounds : int
        Alternations of ours and the baseline.

    Returns
    -------
    CertifyBench
    """
    here = Path(__file__).resolve().parents[2]
    eps = [0.0] if quick else [0.0, 0.1]
    before = os.getloadavg()
    ours: dict[str, list[float]] = {}
    base: dict[str, list[float]] | None = {} if baseline is not None else None
    for _ in range(rounds):
        for k, v in _run(here, eps, repeats, True).items():
            ours.setdefault(k, []).extend(v)
        if base is not None:
            for k, v in _run(Path(baseline).resolve(), eps, repeats, False).items():
                base.setdefault(k, []).extend(v)
    return CertifyBench(ours=ours, baseline=base,
                        baseline_dir=None if baseline is None else str(baseline),
                        load_before=before, load_after=os.getloadavg())
