"""Lattice (a) against the path-constrained OCP (b) on the guaranteed region G.

For one head-on engagement (local frame) and a list of lattice resolutions:

- **Boundary points.** ``n_boundary`` points are drawn (seeded) on the boundary of G from the
  finest lattice, half on the stretches where G's boundary is not C's (where the path
  constraint matters: the region behind the defender), half uniformly, plus the point of G
  farthest along -x (the tip that sets the guaranteed r_D*). Along each point's outward normal
  the OCP's largest certified margin M(delta) is evaluated at ``offsets`` and its sign change
  refined by Brent's method: that is the OCP boundary point.
- **Classification.** At every evaluated point p = base + delta n, the OCP says p in G iff it
  found a path with exact certificate margin > 0; each lattice says p in G iff its anchor
  field is > 0. Both are certificates (inner approximations), so a disagreement means one of
  them missed a certified path.
- **Boundary distance.** The distance from each OCP boundary point to each lattice's
  boundary polygon.

Each resolution is reported twice: ``cells`` (the plain lattice: reached cells, their
indicator's contour; timing without the boundary step) and ``field`` (with the anchor
field and its traced boundary, :mod:`reach.certify.guaranteed`).

``run_study`` returns a :class:`GuaranteedStudy` (``quick``: :data:`QUICK_RESOLUTIONS` and
:data:`QUICK_BOUNDARY` probes), which :mod:`experiments.present` presents as tables and JSON.
``dubins-defense guaranteed-study [--quick]`` runs the paper's engagement.

Its records (:class:`BoundaryProbe`, :class:`ResolutionRow`, :class:`GuaranteedStudy`) are
defined in :mod:`experiments.studies.guaranteed_records`.
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np
from scipy.optimize import brentq
from scipy.spatial import cKDTree

from experiments.studies.guaranteed_records import BoundaryProbe, GuaranteedStudy, ResolutionRow
from reach.certify.certificate import path_margin
from reach.certify.guaranteed import GuaranteedRegion, LatticeResolution
from reach.dubins import DubinsTimeField
from reach.game import HEAD_ON, engagement_radius, head_on, head_on_guaranteed
from reach.params import GameParams
from reach.sets.contour import vertex_normals

__all__ = [
    "DEFAULT_RESOLUTIONS",
    "QUICK_BOUNDARY",
    "QUICK_RESOLUTIONS",
    "BoundaryProbe",
    "GuaranteedStudy",
    "ResolutionRow",
    "run_study",
]

DEFAULT_RESOLUTIONS = (
    LatticeResolution(0.1, 16),
    LatticeResolution(0.07, 24),
    LatticeResolution(0.05, 32),
    LatticeResolution(0.025, 64),
)
"""The study's lattice resolutions (spacing in length units, headings), coarse to fine."""
QUICK_RESOLUTIONS = (LatticeResolution(0.07, 24), LatticeResolution(0.05, 32))
"""Two coarse resolutions: the study's ``quick`` run."""
QUICK_BOUNDARY = 6
"""Boundary probes of the ``quick`` run (16 otherwise)."""




def _dense(loops, step):
    pts = []
    for lp in loops:
        v = np.vstack([lp.vertices, lp.vertices[:1]])
        for a, b in zip(v[:-1], v[1:], strict=True):
            n = max(1, int(math.ceil(np.linalg.norm(b - a) / step)))
            pts.append(a + (b - a) * np.linspace(0, 1, n, endpoint=False)[:, None])
    return np.vstack(pts) if pts else np.empty((0, 2))


def _pick(region: GuaranteedRegion, c_loops, n, rng):
    """(base, normal, kind) of n boundary points: half where G's boundary is not C's."""
    V = np.concatenate([lp.vertices for lp in region.loops])
    N = np.concatenate([vertex_normals(lp.vertices) for lp in region.loops])
    dC, _ = cKDTree(_dense(c_loops, region.spacing / 10)).query(V)
    constrained = np.flatnonzero(dC > 2 * region.spacing)
    out = []
    k_tip = int(np.argmin(V[:, 0]))
    out.append((V[k_tip], np.array([-1.0, 0.0]), "tip"))
    n_c = n // 2 if constrained.size else 0
    for k in rng.choice(constrained, size=min(n_c, constrained.size), replace=False):
        out.append((V[k], N[k], "constrained"))
    for k in rng.choice(len(V), size=n - n_c, replace=False):
        out.append((V[k], N[k], "uniform"))
    return out


def run_study(
    quick: bool = False,
    *,
    params: GameParams | None = None,
    r: float | None = None,
    resolutions: tuple[LatticeResolution, ...] | None = None,
    n_boundary: int | None = None,
    offsets: tuple[float, ...] = (-0.04, -0.015, 0.015, 0.04),
    seed: int = 0,
    max_seeds: int = 6,
    progress: bool = False,
) -> GuaranteedStudy:
    """Compare the lattice at ``resolutions`` with the OCP (module docstring).

    The last resolution is the reference whose boundary supplies the probe points.
    ``quick`` picks :data:`QUICK_RESOLUTIONS` and :data:`QUICK_BOUNDARY` probes (else
    :data:`DEFAULT_RESOLUTIONS` and 16) where ``resolutions`` / ``n_boundary`` are not given.

    Parameters
    ----------
    quick : bool
        The quick defaults (above).
    params : GameParams, optional
        Game parameters; default the paper's.
    r : float, optional
        Head-on engagement radius (length); default the ``head-on`` reading's r_D*.
    resolutions : tuple of LatticeResolution, optional
        The lattices compared, the last the reference.
    n_boundary : int, optional
        Boundary probes drawn on the reference (plus the tip).
    offsets : tuple of float
        Signed offsets along each probe's outward normal (length), increasing.
    seed : int
        Seed of the probe draw.
    max_seeds : int
        Seeds per certified OCP solve (:func:`ocp.certified.solve_certified`).
    progress : bool
        Print a line per lattice and per probe.

    Returns
    -------
    GuaranteedStudy
    """
    from ocp.certified import solve_certified, td_surrogate  # heavy (CasADi), optional

    if resolutions is None:
        resolutions = QUICK_RESOLUTIONS if quick else DEFAULT_RESOLUTIONS
    if n_boundary is None:
        n_boundary = QUICK_BOUNDARY if quick else 16
    params = GameParams.paper() if params is None else params
    base = head_on(params, 0.0)  # both time fields, once
    if r is None:
        r = float(engagement_radius(base, HEAD_ON).r_D)
    e = base.at(r)
    regions = []
    for res in resolutions:
        regions.append(head_on_guaranteed(e, res))
        if progress:
            print(f"lattice {res.label()}: {regions[-1].timings.total:.1f} s", flush=True,
                  file=sys.stderr)
    ref = regions[-1]
    C = e.region("local").boundary()
    rng = np.random.default_rng(seed)
    picks = _pick(ref, C.loops, n_boundary, rng)
    fA = e.field_A
    fD = DubinsTimeField(1.0, params.omega_D)  # point capture: the OCP's certificates
    v = C.vertices()
    sur = td_surrogate(e.xi_D_local, fD, v.min(0) - 2.0, v.max(0) + 2.0)
    t0 = time.perf_counter()
    n_solve = [0]

    def exact_margin(path, step):
        """The closed-form certificate margin of an OCP seed or replayed path."""
        return path_margin(path, params.nu, fD, e.xi_D_local, step=step).value

    def M(p):
        n_solve[0] += 1
        res = solve_certified(e.xi_A_local, fA, sur, p, exact_margin, max_seeds=max_seeds)
        return res.margin

    dense = {}
    for res, g in zip(resolutions, regions, strict=True):
        dense[res.label() + " field"] = cKDTree(_dense(g.loops, g.spacing / 20))
        dense[res.label() + " cells"] = cKDTree(_dense(g.cell_loops(), g.spacing / 20))
    probes = []
    for i, (base, nrm, kind) in enumerate(picks):
        offs = list(offsets)
        ms = [M(base + d * nrm) for d in offs]
        root = None
        pos = [i for i, m in enumerate(ms) if math.isfinite(m) and m > 0]
        neg = [i for i, m in enumerate(ms) if math.isfinite(m) and m <= 0]
        if pos and neg and min(neg) > max(pos):
            a, b = max(pos), min(neg)

            def along(d, nrm=nrm, base=base):
                m = M(base + d * nrm)
                return m if math.isfinite(m) else -1.0  # no converged seed: not certified

            try:
                root = brentq(along, offs[a], offs[b], xtol=2e-4)
            except ValueError:
                root = None
        pts = np.array([base + d * nrm for d in offs])
        lat = {}
        for res, g in zip(resolutions, regions, strict=True):
            for meth in ("field", "cells"):
                lat[f"{res.label()} {meth}"] = tuple(bool(x) for x in g.contains(pts, meth))
        dist = {}
        if root is not None:
            q = base + root * nrm
            dist = {k: float(tree.query(q)[0]) for k, tree in dense.items()}
        probes.append(BoundaryProbe(base=tuple(float(x) for x in base),
                                    normal=tuple(float(x) for x in nrm), kind=kind,
                                    offsets=tuple(offs), ocp_margin=tuple(float(m) for m in ms),
                                    ocp_offset=None if root is None else float(root),
                                    lattice_in=lat, distance=dist))
        if progress:
            print(f"probe {i + 1}/{len(picks)} {kind} at ({base[0]:.3f}, {base[1]:.3f}): "
                  f"OCP boundary offset {root}", flush=True, file=sys.stderr)
    rows = []
    for (res, g), meth in ((rg, m) for m in ("cells", "field")
                           for rg in zip(resolutions, regions, strict=True)):
        lab = f"{res.label()} {meth}"
        agree = total = 0
        for pr in probes:
            for m, li in zip(pr.ocp_margin, pr.lattice_in[lab], strict=True):
                if not math.isfinite(m):
                    continue
                total += 1
                agree += (m > 0) == li
        d = np.array([pr.distance[lab] for pr in probes if lab in pr.distance])
        loops = g.loops if meth == "field" else g.cell_loops()
        V = np.concatenate([lp.vertices for lp in loops])
        area = float(sum(lp.signed_area for lp in loops))
        bsec = g.timings.boundary if meth == "field" else 0.0
        med, p90, top = (float(np.percentile(d, q)) if d.size else math.nan
                         for q in (50, 90, 100))
        rows.append(ResolutionRow(
            label=lab, spacing=res.spacing, headings=res.headings, n_states=g.n_states,
            search_seconds=g.timings.search, boundary_seconds=bsec,
            total_seconds=g.timings.window + g.timings.search + bsec, area=area,
            tip_x=float(V[:, 0].min()), n_points=total, n_agree=agree, distance_median=med,
            distance_p90=p90, distance_max=top,
        ))
    return GuaranteedStudy(params=params, r=float(r), rows=tuple(rows), probes=tuple(probes),
                           ocp_solves=n_solve[0], ocp_seconds=time.perf_counter() - t0,
                           seed=seed)
