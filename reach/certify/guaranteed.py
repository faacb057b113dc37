"""The intruder's guaranteed region G(xi_A, xi_D), by a lattice minimum-time search.

G is the set of points the intruder reaches along a trajectory whose certificate margin
(:mod:`reach.certify.certificate`) is positive all the way: at every time t of the trajectory the
defender's free-heading minimum time to the intruder's position exceeds t, so no defender
strategy, whatever it knows, can be there at that time. G is a subset of the dominance region
C = {t_A <= t_D} (at a point of G the intruder arrives at some s >= t_A with s < t_D), and
for Dubins agents it can be much smaller: the intruder's shortest path to a point of C can
run through points the defender reaches first.

Method (frame: that of xi_A and xi_D, e.g. the head-on local frame; lengths, times, rad):

1. **Lattice sweep** (:func:`reach.certify.lattice.lattice_search`). States are (cell, heading):
   square cells of side ``spacing`` and ``headings`` exact headings psi_A + k 2 pi / K.
   Motion primitives are the right arc, the straight and the left arc of one length
   ell = arc_bins R_A 2 pi / K (an arc turns by exactly arc_bins heading bins), so every edge
   costs ell / nu and a breadth-first sweep visits states in order of arrival time. A state is
   settled by its first admissible arrival and keeps its exact continuous position. Arriving
   earlier is never worse (the constraint t_D(x) > t only gets easier), so the sweep is a
   minimum-time search; a primitive is admissible when its certified margin is > 0 (event
   checks: exact outside the defender's turning circles, where the margin strictly
   decreases, and at every circle entry; sampled inside the circles).
2. **Anchor field** (:func:`reach.certify.lattice.anchor_field`): the margin of the best path made
   of a path to an anchor state followed by the intruder's exact shortest leg to p,
   f(p) = max_a min(margin of the path to a, certified margin of the leg a -> p). The anchors
   are the start, every state that has just entered a defender turning circle (the paths
   behind the defender pass these "gates"; each gate's lattice path is replaced by the
   intruder's exact shortest path to the same pose when that one is certified too) and the
   states in the cells around p. Where the sign of f decides the boundary, the gate pose of
   the best gate anchor of each circle is then optimized continuously (Nelder-Mead over the
   angle on the circle and the heading, :func:`reach.certify.lattice.refine_gate`): the two-leg
   path start -> gate pose -> p, both legs exact shortest paths. f > 0 is a certificate that
   p is in G (up to the sampled checks inside the circles); the legs remove the lattice's
   time quantization and heading wiggle.
3. **Boundary**: f is evaluated at the cell centres in a band around the reached cells,
   flood-filled outward while f > 0 and inward while f <= 0, and the loops of {f >= 0} are
   traced by :func:`reach.sets.contour.grid_loops` on the bilinear interpolant of those values
   (vertices at the linear zero of f on each grid edge). ``boundary="cells"`` instead traces
   the reached-cell indicator (vertices half-way between a reached and an unreached centre).

Resolution is a parameter (:class:`LatticeResolution`); the error of the boundary and its
convergence are measured against the path-constrained OCP by ``experiments.studies.guaranteed``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.certify import lattice as KL
from reach.dubins import DubinsPath, DubinsTimeField
from reach.params import GameParams
from reach.sets.contour import Loop, grid_loops
from reach.sets.dominance import ResolutionError, dominance_region

__all__ = [
    "DEFAULT_RESOLUTION",
    "MAX_LATTICE_BYTES",
    "GuaranteedRegion",
    "LatticeResolution",
    "guaranteed_region",
    "head_on_guaranteed",
]

MAX_LATTICE_BYTES = 3_000_000_000
"""Largest (cells x headings) visited table the search allocates (one byte per state)."""

_INSIDE_SAMPLES = 8  # samples of a leg per defender radius of length (inside checks)
_GATE_EVALS = 300  # Nelder-Mead evaluations of one gate-pose refinement
_GATE_DTHETA = 0.05  # its initial simplex: gate angle on the circle (rad) ...
_GATE_DPSI = 0.2  # ... and heading (rad)


@dataclass(frozen=True)
class LatticeResolution:
    """Resolution of the lattice.

    Parameters
    ----------
    spacing : float
        Cell side h (length).
    headings : int
        Number K of exact headings (bins of 2 pi / K rad).
    arc_bins : int, optional
        Heading bins turned by one arc primitive; the primitive length is
        arc_bins R_A 2 pi / K. Default: the smallest with primitive length >= 1.5 h (so every
        primitive leaves its cell).
    substeps : int
        Samples per primitive used to locate the events of the margin check (>= 1).
    neighbourhood : int
        Cells (each way) whose states are anchors of the field at a point (>= 0).
    """

    spacing: float
    headings: int
    arc_bins: int | None = None
    substeps: int = 4
    neighbourhood: int = 1

    def __post_init__(self) -> None:
        if not (math.isfinite(self.spacing) and self.spacing > 0):
            raise ValueError(f"spacing must be > 0 and finite, got {self.spacing}")
        if not (isinstance(self.headings, int) and self.headings >= 8):
            raise ValueError(f"headings must be an integer >= 8, got {self.headings!r}")
        if self.arc_bins is not None and not (
            isinstance(self.arc_bins, int) and 1 <= self.arc_bins < self.headings // 2
        ):
            raise ValueError(f"arc_bins must be an integer in [1, headings/2), got "
                             f"{self.arc_bins!r}")
        if not (isinstance(self.substeps, int) and self.substeps >= 1):
            raise ValueError(f"substeps must be an integer >= 1, got {self.substeps!r}")
        if not (isinstance(self.neighbourhood, int) and self.neighbourhood >= 0):
            raise ValueError(f"neighbourhood must be an integer >= 0, got {self.neighbourhood!r}")

    def bins(self, radius_A: float) -> int:
        """The arc_bins in effect for an intruder of turning radius ``radius_A``."""
        if self.arc_bins is not None:
            return self.arc_bins
        per_bin = radius_A * 2.0 * math.pi / self.headings
        return max(1, math.ceil(1.5 * self.spacing / per_bin - 1e-12))

    def primitive_length(self, radius_A: float) -> float:
        """Length of every motion primitive (length)."""
        return self.bins(radius_A) * radius_A * 2.0 * math.pi / self.headings

    def label(self) -> str:
        return f"h={self.spacing:g}, K={self.headings}"


DEFAULT_RESOLUTION = LatticeResolution(spacing=0.05, headings=32)
"""The default: on the paper's engagement ~5 s, boundary within 0.0014 of the OCP's at 90 %
of the probed points (``experiments.studies.guaranteed_study``)."""


@dataclass(frozen=True, eq=False)
class GuaranteedRegion:
    """The lattice's G: its states, anchor field and boundary.

    Attributes
    ----------
    xi_A, xi_D : tuple of float
        Intruder and defender configurations at time 0 (frame of the region).
    field_A, field_D : DubinsTimeField
        Their time fields (speeds and turn rates).
    resolution : LatticeResolution
    origin : tuple of float
        Lower-left corner (x0, y0) of the lattice window; cell (i, j) is
        [x0 + i h, x0 + (i + 1) h) x [y0 + j h, y0 + (j + 1) h).
    shape : tuple of int
        (nx, ny) cells.
    x, y : ndarray
        Exact positions of the settled states, in visiting (arrival-time) order.
    heading_index : ndarray of int
        k: heading psi_A + k 2 pi / K.
    steps : ndarray of int
        Primitives from the start: arrival time steps * ell / nu.
    parent : ndarray of int
        Index of the state it came from (-1 for the start).
    margin : ndarray
        Certified margin of the lattice path to the state (min over its pieces; time).
    node_margin : ndarray
        t_D(x) - t at the state itself (time).
    anchors : dict of ndarray
        The global anchors of the field (the start and every circle entry), by decreasing
        margin: ``state`` (lattice state), ``x, y, heading, time, margin`` (after polishing),
        ``circle`` (the turning circle, 0 left, 1 right, it lies in; -1 for the start),
        ``word`` (index into :data:`reach.dubins.POSE_WORDS` of the shortest path that
        replaced the lattice path, -1 if kept) and ``segments`` (its lengths, (n, 3)).
    loops : tuple of Loop
        Boundary of G (outer loops counter-clockwise, holes clockwise).
    boundary_kind : str
        "field" (anchor field, bilinear zero) or "cells" (reached-cell indicator).
    truncated : bool
        True when the search stopped at its state budget (G is then incomplete).
    timings : dict
        Seconds spent: "window", "search", "boundary", "total".
    n_field_evaluations : int
        Anchor-field evaluations spent on the boundary.
    """

    xi_A: tuple[float, float, float]
    xi_D: tuple[float, float, float]
    field_A: DubinsTimeField
    field_D: DubinsTimeField
    resolution: LatticeResolution
    origin: tuple[float, float]
    shape: tuple[int, int]
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    heading_index: NDArray[np.int32]
    steps: NDArray[np.int32]
    parent: NDArray[np.int64]
    margin: NDArray[np.float64]
    node_margin: NDArray[np.float64]
    anchors: dict
    loops: tuple[Loop, ...]
    boundary_kind: str
    truncated: bool
    timings: dict
    n_field_evaluations: int = 0
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    # ---------------------------------------------------------------- lattice quantities
    @property
    def spacing(self) -> float:
        return self.resolution.spacing

    @property
    def radius_A(self) -> float:
        return self.field_A.radius

    @property
    def primitive_length(self) -> float:
        return self.resolution.primitive_length(self.radius_A)

    @property
    def time_step(self) -> float:
        """Time of one primitive, ell / nu."""
        return self.primitive_length / self.field_A.speed

    @property
    def field_floor(self) -> float:
        """Clamp of the anchor field from below (time): 8 (1/v_D + 1/v_A) h, several times
        what f changes over one cell, so the bilinear zero between nodes is unaffected."""
        return 8.0 * (1.0 / self.field_D.speed + 1.0 / self.field_A.speed) * self.spacing

    @property
    def n_states(self) -> int:
        return int(self.x.size)

    @property
    def times(self) -> NDArray[np.float64]:
        """Arrival time of every state (time)."""
        return self.steps * self.time_step

    @property
    def headings(self) -> NDArray[np.float64]:
        """Heading of every state (rad, not wrapped)."""
        return self.xi_A[2] + self.heading_index * (2.0 * math.pi / self.resolution.headings)

    def cell_index(self, points: ArrayLike) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """(i, j) cell indices of ``points`` (..., 2); may fall outside the window."""
        p = np.asarray(points, float)
        i = np.floor((p[..., 0] - self.origin[0]) / self.spacing).astype(np.int64)
        j = np.floor((p[..., 1] - self.origin[1]) / self.spacing).astype(np.int64)
        return i, j

    @property
    def reached(self) -> NDArray[np.bool_]:
        """Cells holding at least one settled state, shape (ny, nx)."""
        if "reached" not in self._cache:
            nx, ny = self.shape
            i, j = self.cell_index(np.column_stack([self.x, self.y]))
            r = np.zeros((ny, nx), bool)
            r[j, i] = True
            self._cache["reached"] = r
        return self._cache["reached"]

    def node_positions(self) -> NDArray[np.float64]:
        """Exact positions of all settled states, shape (n, 2)."""
        return np.column_stack([self.x, self.y])

    # ---------------------------------------------------------------- anchor field
    def _csr(self):
        if "csr" not in self._cache:
            nx, ny = self.shape
            i, j = self.cell_index(np.column_stack([self.x, self.y]))
            cid = j * nx + i
            order = np.argsort(cid, kind="stable").astype(np.int64)
            start = np.searchsorted(cid[order], np.arange(nx * ny + 1)).astype(np.int64)
            self._cache["csr"] = (start, order)
        return self._cache["csr"]

    def _field(self, points, floor=None):
        """Unrefined anchor field at ``points`` (n, 2): (f, anchor, best global anchor)."""
        floor = -self.field_floor if floor is None else float(floor)
        flat = np.ascontiguousarray(np.asarray(points, float).reshape(-1, 2))
        start, order = self._csr()
        nx, ny = self.shape
        g = self.anchors
        return KL.anchor_field(
            flat[:, 0].copy(), flat[:, 1].copy(), g["x"], g["y"], g["heading"], g["time"],
            g["margin"], g["circle"], self.x, self.y, np.ascontiguousarray(self.headings),
            np.ascontiguousarray(self.times), self.margin, start, order, nx, ny,
            self.origin[0], self.origin[1], self.spacing, self.resolution.neighbourhood,
            self.radius_A, self.field_A.speed, self._dfd, _INSIDE_SAMPLES, floor,
        )

    @property
    def _dfd(self):
        return KL.defender_array(self.xi_D, self.field_D.radius, self.field_D.speed)

    def _refine(self, points, f, glob):
        """Gate-pose refinement (Nelder-Mead) from the best global anchor in each turning
        circle (``glob``, (n, 2)); returns the improved f and the gates (circle, theta, psi;
        circle -1 where not improved)."""
        flat = np.asarray(points, float).reshape(-1, 2)
        n = len(flat)
        gate = np.full(n, -1, np.int64)
        th = np.zeros(n)
        ps = np.zeros(n)
        f = np.array(f, float, copy=True)
        g = self.anchors
        dfd = self._dfd
        glob = np.asarray(glob).reshape(n, 2)
        for c in (0, 1):
            sel = np.flatnonzero(glob[:, c] >= 0)
            if sel.size == 0:
                continue
            a = glob[sel, c]
            th0 = np.arctan2(g["y"][a] - dfd[6 + 2 * c], g["x"][a] - dfd[5 + 2 * c])
            v, t1, p1 = KL.gate_field(
                np.ascontiguousarray(flat[sel, 0]), np.ascontiguousarray(flat[sel, 1]),
                np.full(sel.size, c, np.int64), th0, g["heading"][a].copy(), self.xi_A[0],
                self.xi_A[1], self.xi_A[2], self.radius_A, self.field_A.speed, dfd,
                _INSIDE_SAMPLES, _GATE_DTHETA, _GATE_DPSI, _GATE_EVALS,
            )
            better = v > f[sel]
            idx = sel[better]
            f[idx] = v[better]
            gate[idx] = c
            th[idx] = t1[better]
            ps[idx] = p1[better]
        return f, gate, th, ps

    def certified_margin(
        self, points: ArrayLike, floor: float | None = None, refine: bool = True
    ) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
        """Anchor field f at ``points`` (..., 2) and the anchor realizing it.

        f(p) > 0 certifies p in G: it is the certified margin of a path to an anchor followed
        by the intruder's shortest leg to p (module docstring); with ``refine`` the gate pose
        is optimized wherever the best anchor is a gate (the returned anchor is then still
        the gate anchor the search started from). Values below ``floor`` (time; default
        -:attr:`field_floor`) are returned as ``floor``, with anchor -1. The anchor is a
        global anchor g >= 0 or the lattice state -(anchor + 2).
        """
        shape = np.shape(points)[:-1]
        f, arg, glob = self._field(points, floor)
        if refine:
            f2, gate, _, _ = self._refine(points, f, glob)
            gi = np.take_along_axis(glob, np.maximum(gate, 0)[:, None], axis=1)[:, 0]
            arg = np.where(gate >= 0, gi, arg)
            f = f2
        return f.reshape(shape), arg.reshape(shape)

    def contains(self, points: ArrayLike, method: str = "field") -> NDArray[np.bool_]:
        """Membership of G by the anchor field (f > 0) or by reached cells (``"cells"``)."""
        if method == "field":
            return self.certified_margin(points)[0] > 0.0
        if method == "cells":
            nx, ny = self.shape
            i, j = self.cell_index(points)
            ok = (i >= 0) & (j >= 0) & (i < nx) & (j < ny)
            out = np.zeros(np.shape(i), bool)
            out[ok] = self.reached[j[ok], i[ok]]
            return out
        raise ValueError(f"method must be 'field' or 'cells', got {method!r}")

    # ---------------------------------------------------------------- paths
    def path_to_state(self, index: int) -> DubinsPath:
        """The lattice path (primitives merged into segments) from the start to a state."""
        chain = []
        i = int(index)
        while i >= 0:
            chain.append(i)
            i = int(self.parent[i])
        chain.reverse()
        K = self.resolution.headings
        ks = self.heading_index[chain]
        dk = np.mod(np.diff(ks), K)
        letters = np.where(dk == 0, "S", np.where(dk < K // 2, "L", "R"))
        word, segs = [], []
        ell = self.primitive_length
        for c in letters:
            if word and word[-1] == c:
                segs[-1] += ell
            else:
                word.append(str(c))
                segs.append(ell)
        if not word:
            word, segs = ["S"], [0.0]
        return DubinsPath(self.xi_A, self.radius_A, "".join(word), tuple(segs))

    def path_to_anchor(self, which: int) -> tuple[DubinsPath, tuple[float, float, float]]:
        """The path to an anchor as returned by :meth:`certified_margin` (global anchor
        g >= 0, or lattice state -(s + 2)), and the anchor's pose."""
        from reach.dubins import POSE_WORDS

        if which >= 0:
            g = self.anchors
            pose = (float(g["x"][which]), float(g["y"][which]), float(g["heading"][which]))
            w = int(g["word"][which])
            if w >= 0:
                segs = tuple(float(v) for v in g["segments"][which])
                return DubinsPath(self.xi_A, self.radius_A, POSE_WORDS[w], segs), pose
            return self.path_to_state(int(g["state"][which])), pose
        if which <= -2:
            s = -(which + 2)
            return self.path_to_state(s), (float(self.x[s]), float(self.y[s]),
                                           float(self.headings[s]))
        raise ValueError("no anchor")

    def path_to(self, point: ArrayLike) -> tuple[DubinsPath, float]:
        """The anchor-field path to ``point``: path to the best anchor (or refined gate
        pose) + shortest leg, and f there (its certified margin by the kernels' checks)."""
        from reach.dubins import path_to_pose

        p = np.asarray(point, float).reshape(2)
        f, arg, glob = self._field(p[None])
        f, gc, gth, gps = self._refine(p[None], f, glob)
        if int(arg[0]) == -1:
            raise ValueError(f"no anchor reaches {tuple(p)} with a margin above the floor")
        if gc[0] >= 0:
            c = int(gc[0])
            RD = self.field_D.radius
            cx, cy = self._dfd[5 + 2 * c: 7 + 2 * c]
            pose = (cx + RD * (1 + 1e-9) * math.cos(gth[0]),
                    cy + RD * (1 + 1e-9) * math.sin(gth[0]), float(gps[0]))
            base = path_to_pose(self.xi_A, pose, self.radius_A)
        else:
            base, pose = self.path_to_anchor(int(arg[0]))
        k1, l1, k2, l2, _ = KL.leg(pose[0], pose[1], pose[2], self.radius_A, p[0], p[1])
        letter = {1: "L", -1: "R", 0: "S"}
        word = base.word + letter[k1] + letter[k2]
        segs = base.segments + (float(l1), float(l2))
        return DubinsPath(self.xi_A, self.radius_A, word, segs), float(f[0])

    # ---------------------------------------------------------------- boundary measures
    @property
    def area(self) -> float:
        """Area of G from the boundary polygons."""
        return float(sum(lp.signed_area for lp in self.loops))

    def vertices(self) -> NDArray[np.float64]:
        if not self.loops:
            return np.empty((0, 2))
        return np.concatenate([lp.vertices for lp in self.loops])

    def closest_to(self, centre: ArrayLike = (0.0, 0.0)) -> tuple[tuple[float, float], float]:
        """(point, distance) of the boundary vertex of G closest to ``centre``; distance 0
        (the centre itself) when the centre is in G."""
        c = np.asarray(centre, float)
        if bool(self.contains(c[None])[0]):
            return (float(c[0]), float(c[1])), 0.0
        v = self.vertices()
        if len(v) == 0:
            return (math.nan, math.nan), math.inf
        d = np.hypot(v[:, 0] - c[0], v[:, 1] - c[1])
        k = int(np.argmin(d))
        return (float(v[k, 0]), float(v[k, 1])), float(d[k])

    def cell_loops(self) -> tuple[Loop, ...]:
        """Boundary of the reached cells alone (no anchor field): vertices half-way between a
        reached and an unreached cell centre; the plain lattice's answer."""
        if "cell_loops" not in self._cache:
            self._cache["cell_loops"] = tuple(_cell_loops(self))
        return self._cache["cell_loops"]

    def meets_disk(self, centre: ArrayLike, radius: float) -> bool:
        """Whether G meets the open disk (by the boundary, or the centre lying in G)."""
        return self.closest_to(centre)[1] < radius


# -------------------------------------------------------------------------- construction


def _window(xi_A, xi_D, field_A, field_D, h):
    from reach.sets.dominance import DominanceRegion

    reg = DominanceRegion(tuple(xi_A), tuple(xi_D), field_A, field_D)
    b = reg.boundary()
    v = b.vertices()
    if len(v) == 0:
        lo = np.asarray(xi_A[:2]) - 2 * field_A.radius
        hi = np.asarray(xi_A[:2]) + 2 * field_A.radius
    else:
        pad = 2 * b.spacing + 2 * h
        lo, hi = v.min(axis=0) - pad, v.max(axis=0) + pad
    return lo, hi


def _entry_anchors(x, y, parent, margin, dfd):
    """Indices of the start and of every state that has just entered a defender turning
    circle (the "gates" of the paths behind the defender)."""
    R2 = dfd[3] ** 2
    inside = ((x - dfd[5]) ** 2 + (y - dfd[6]) ** 2 < R2) | ((x - dfd[7]) ** 2 + (y - dfd[8]) ** 2
                                                          < R2)
    par = np.maximum(parent, 0)
    entry = inside & ~inside[par]
    entry[0] = True
    idx = np.flatnonzero(entry)
    return idx.astype(np.int64)


def _global_anchors(xi_A, field_A, dfd, x, y, headings, times, parent, margin):
    """The global anchors, polished (:func:`reach.certify.lattice.polish`), by decreasing margin."""
    idx = _entry_anchors(x, y, parent, margin, dfd)
    ax, ay, ap = x[idx], y[idx], headings[idx]
    t, m, w, segs = KL.polish(xi_A[0], xi_A[1], xi_A[2], field_A.radius, field_A.speed, dfd,
                              ax, ay, ap, times[idx], margin[idx], 64)
    order = np.argsort(-m, kind="stable")
    R2 = dfd[3] ** 2
    circle = np.where((ax - dfd[5]) ** 2 + (ay - dfd[6]) ** 2 < R2, 0,
                      np.where((ax - dfd[7]) ** 2 + (ay - dfd[8]) ** 2 < R2, 1, -1))
    return {
        "state": idx[order], "circle": circle[order].astype(np.int64), "x": ax[order].copy(),
        "y": ay[order].copy(), "heading": ap[order].copy(), "time": t[order].copy(),
        "margin": m[order].copy(), "word": w[order].copy(), "segments": segs[order].copy(),
    }


def guaranteed_region(
    xi_A: ArrayLike,
    xi_D: ArrayLike,
    field_A: DubinsTimeField,
    field_D: DubinsTimeField,
    resolution: LatticeResolution = DEFAULT_RESOLUTION,
    *,
    boundary: str = "field",
    window: tuple[ArrayLike, ArrayLike] | None = None,
    max_states: int = 400_000_000,
) -> GuaranteedRegion:
    """Compute G(xi_A, xi_D) on a lattice (module docstring).

    Parameters
    ----------
    xi_A, xi_D : array_like, shape (3,)
        Intruder and defender configurations at time 0 (one frame, e.g. head-on local).
    field_A, field_D : DubinsTimeField
        Their closed-form time fields; the intruder must be slower.
    resolution : LatticeResolution
    boundary : {"field", "cells"}
        How the boundary is traced (module docstring).
    window : (lower-left, upper-right), optional
        Lattice window; default: the bounding box of C (which contains G), padded.
    max_states : int
        State budget; the result says ``truncated`` when it is reached.

    Raises
    ------
    ResolutionError
        When the visited table would exceed :data:`MAX_LATTICE_BYTES`.
    """
    t0 = time.perf_counter()
    xi_A = tuple(float(v) for v in np.asarray(xi_A, float))
    xi_D = tuple(float(v) for v in np.asarray(xi_D, float))
    if not field_A.speed < field_D.speed:
        raise ValueError("guaranteed region: the intruder must be slower than the defender")
    if boundary not in ("field", "cells"):
        raise ValueError(f"boundary must be 'field' or 'cells', got {boundary!r}")
    h = resolution.spacing
    if window is None:
        lo, hi = _window(xi_A, xi_D, field_A, field_D, h)
    else:
        lo, hi = (np.asarray(w, float) for w in window)
    nx = int(math.ceil((hi[0] - lo[0]) / h))
    ny = int(math.ceil((hi[1] - lo[1]) / h))
    K = resolution.headings
    if nx * ny * K > MAX_LATTICE_BYTES:
        raise ResolutionError(
            f"guaranteed region: a {nx} x {ny} x {K} lattice (spacing {h:g}) needs more than "
            f"{MAX_LATTICE_BYTES} bytes of visited table; coarsen the resolution"
        )
    t1 = time.perf_counter()
    dfd = KL.defender_array(xi_D, field_D.radius, field_D.speed)
    m = resolution.bins(field_A.radius)
    x, y, k, s, par, marg, nmarg, trunc = KL.lattice_search(
        xi_A[0], xi_A[1], xi_A[2], field_A.radius, field_A.speed, dfd, float(lo[0]),
        float(lo[1]), h, nx, ny, K, m, resolution.substeps, 0.0, int(max_states),
    )
    if x.size == 0:
        raise ValueError("guaranteed region: the intruder's start is not in G (t_D(x_A) <= 0) "
                         "or lies outside the window")
    t2 = time.perf_counter()
    dpsi = 2.0 * math.pi / K
    dt = resolution.primitive_length(field_A.radius) / field_A.speed
    anchors = _global_anchors(xi_A, field_A, dfd, x, y, xi_A[2] + k * dpsi, s * dt, par, marg)
    region = GuaranteedRegion(
        xi_A, xi_D, field_A, field_D, resolution, (float(lo[0]), float(lo[1])), (nx, ny),
        x, y, k, s, par, marg, nmarg, anchors, (), boundary, bool(trunc), {},
    )
    if boundary == "field":
        loops, n_eval = _field_loops(region)
    else:
        loops, n_eval = _cell_loops(region), 0
    t3 = time.perf_counter()
    object.__setattr__(region, "loops", tuple(loops))
    object.__setattr__(region, "n_field_evaluations", int(n_eval))
    object.__setattr__(region, "timings", {"window": t1 - t0, "search": t2 - t1,
                                           "boundary": t3 - t2, "total": t3 - t0})
    return region


def head_on_guaranteed(
    params: GameParams, r: float, resolution: LatticeResolution = DEFAULT_RESOLUTION, **kw
) -> GuaranteedRegion:
    """G at the head-on engagement with the defender at radius ``r`` (local frame: target at
    the origin, defender (r, 0, 0), intruder (r + rho_A, 0, pi))."""
    from reach.sets import head_on

    e = head_on(params, r)
    reg = dominance_region(params, e.xi_A_local, e.xi_D_local)
    return guaranteed_region(e.xi_A_local, e.xi_D_local, reg.field_A, reg.field_D, resolution,
                             **kw)


# -------------------------------------------------------------------------- boundaries


def _padded_nodes(region: GuaranteedRegion, pad: int = 2):
    nx, ny = region.shape
    h = region.spacing
    xs = region.origin[0] + (np.arange(-pad, nx + pad) + 0.5) * h
    ys = region.origin[1] + (np.arange(-pad, ny + pad) + 0.5) * h
    ind = np.zeros((ny + 2 * pad, nx + 2 * pad), bool)
    ind[pad:-pad, pad:-pad] = region.reached
    return xs, ys, ind


def _bilinear(xs, ys, V):
    h = xs[1] - xs[0]

    def f(points):
        p = np.asarray(points, float)
        u = (p[..., 0] - xs[0]) / h
        v = (p[..., 1] - ys[0]) / h
        i = np.clip(np.floor(u).astype(np.int64), 0, len(xs) - 2)
        j = np.clip(np.floor(v).astype(np.int64), 0, len(ys) - 2)
        a = u - i
        b = v - j
        return ((1 - a) * (1 - b) * V[j, i] + a * (1 - b) * V[j, i + 1]
                + (1 - a) * b * V[j + 1, i] + a * b * V[j + 1, i + 1])

    return f


def _cell_loops(region: GuaranteedRegion) -> list[Loop]:
    xs, ys, ind = _padded_nodes(region)
    V = np.where(ind, 1.0, -1.0)
    return grid_loops(_bilinear(xs, ys, V), xs, ys, values=V)


def _neighbours(mask: NDArray[np.bool_]) -> NDArray[np.bool_]:
    out = mask.copy()
    out[1:] |= mask[:-1]
    out[:-1] |= mask[1:]
    out[:, 1:] |= mask[:, :-1]
    out[:, :-1] |= mask[:, 1:]
    return out


def _sign_change(V: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Evaluated nodes with an evaluated 4-neighbour of the other sign."""
    pos = V > 0
    neg = V <= 0
    ev = ~np.isnan(V)
    out = np.zeros_like(ev)
    for a, b in ((slice(1, None), slice(None, -1)), (slice(None, -1), slice(1, None))):
        out[a, :] |= ev[a, :] & ev[b, :] & (pos[a, :] != pos[b, :])
        out[:, a] |= ev[:, a] & ev[:, b] & (pos[:, a] != pos[:, b])
    return out & (pos | neg)


def _field_loops(region: GuaranteedRegion) -> tuple[list[Loop], int]:
    xs, ys, ind = _padded_nodes(region)
    ny, nx = ind.shape
    V = np.full((ny, nx), np.nan)
    A = np.full((ny, nx, 2), -1, np.int64)
    refined = np.zeros((ny, nx), bool)
    X, Y = np.meshgrid(xs, ys)
    # the band: nodes next to a change of the reached-cell indicator
    todo = _neighbours(ind) & _neighbours(~ind)
    n_eval = 0
    for _ in range(10 * max(nx, ny)):
        todo = todo & np.isnan(V)
        todo[[0, -1], :] = False
        todo[:, [0, -1]] = False
        if todo.any():
            jj, ii = np.nonzero(todo)
            f, _, glob = region._field(np.column_stack([X[jj, ii], Y[jj, ii]]))
            V[jj, ii] = f
            A[jj, ii] = glob
            n_eval += len(f)
        # refine the gate poses where the sign changes (only f near 0 decides the boundary)
        sc = _sign_change(V) & ~refined & (A >= 0).any(axis=-1)
        if sc.any():
            jj, ii = np.nonzero(sc)
            pts = np.column_stack([X[jj, ii], Y[jj, ii]])
            V[jj, ii] = region._refine(pts, V[jj, ii], A[jj, ii])[0]
            refined[jj, ii] = True
        ev = ~np.isnan(V)
        pos = ev & (V > 0)
        neg = ev & (V <= 0)
        # grow outward where the field still certifies, inward where it does not
        todo = (_neighbours(pos) & ~ind) | (_neighbours(neg) & ind)
        todo &= np.isnan(V)
        todo[[0, -1], :] = False
        todo[:, [0, -1]] = False
        if not todo.any() and not (_sign_change(V) & ~refined & (A >= 0).any(axis=-1)).any():
            break
    V = np.where(np.isnan(V), np.where(ind, 1.0, -1.0), V)
    V[[0, -1], :] = np.minimum(V[[0, -1], :], -1.0)
    V[:, [0, -1]] = np.minimum(V[:, [0, -1]], -1.0)
    bil = _bilinear(xs, ys, V)
    big = region.field_floor  # several times what f changes over a cell where continuous
    h = xs[1] - xs[0]
    counter = [0]

    def f(points):
        # bilinear, except in cells across which f jumps (the defender's turning circles):
        # there the field itself, so the vertex lands on the jump, not between the nodes
        p = np.asarray(points, float)
        out = bil(p)
        i = np.clip(np.floor((p[..., 0] - xs[0]) / h).astype(np.int64), 0, len(xs) - 2)
        j = np.clip(np.floor((p[..., 1] - ys[0]) / h).astype(np.int64), 0, len(ys) - 2)
        c = np.stack([V[j, i], V[j, i + 1], V[j + 1, i], V[j + 1, i + 1]], -1)
        sel = (c.max(-1) > big) & (c.min(-1) <= 0)
        if sel.any():
            q = p[sel]
            out[sel] = region._field(q.reshape(-1, 2))[0]
            counter[0] += int(sel.sum())
        return out

    loops = grid_loops(f, xs, ys, values=V, tol=1e-6 * h)
    return loops, n_eval + counter[0]


# -------------------------------------------------------------------------- r_D* reading
