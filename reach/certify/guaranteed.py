"""The intruder's guaranteed region G(xi_A, xi_D), by a lattice minimum-time search.

G is the set of points the intruder reaches along a trajectory whose certificate margin
(:mod:`reach.certify.certificate`) is positive all the way: at every time t of the trajectory the
defender's free-heading minimum time to the intruder's position exceeds t, so no defender
strategy, whatever it knows, can be there at that time. G is a subset of the dominance region
C = {t_A <= t_D} (at a point of G the intruder arrives at some s >= t_A with s < t_D), and
for Dubins agents it can be much smaller: the intruder's shortest path to a point of C can
run through points the defender reaches first.

Method (frame: that of xi_A and xi_D, e.g. the head-on local frame; lengths, times, rad):

1. **Lattice sweep** (:func:`reach.certify.lattice.lattice_search`, its result
   :class:`reach.certify.lattice_states.LatticeStates`). States are (cell, heading):
   square cells of side ``spacing`` and ``headings`` exact headings psi_A + k 2 pi / K.
   Motion primitives are the right arc, the straight and the left arc of one length
   ell = arc_bins R_A 2 pi / K (an arc turns by exactly arc_bins heading bins), so every edge
   costs ell / nu and a breadth-first sweep visits states in order of arrival time. A state is
   settled by its first admissible arrival and keeps its exact continuous position. Arriving
   earlier is never worse (the constraint t_D(x) > t only gets easier), so the sweep is a
   minimum-time search; a primitive is admissible when its certified margin is > 0 (event
   checks: exact outside the defender's turning circles, where the margin strictly
   decreases, and at every circle entry; sampled inside the circles).
2. **Anchor field** (:mod:`reach.certify.anchor_field`): the margin of the best path made of
   a path to an anchor state followed by the intruder's exact shortest leg to p,
   f(p) = max_a min(margin of the path to a, certified margin of the leg a -> p), the gate
   poses behind the defender optimized continuously where the sign of f decides the
   boundary. f > 0 is a certificate that p is in G (up to the sampled checks inside the
   circles); the legs remove the lattice's time quantization and heading wiggle.
3. **Boundary** (:mod:`reach.certify.field_boundary`): the loops of {f >= 0} traced on the
   cell centres around the reached cells (``boundary="field"``), or the loops of the
   reached-cell indicator (``boundary="cells"``).

Resolution is a parameter (:class:`reach.certify.resolution.LatticeResolution`); the error
of the boundary and its convergence are measured against the path-constrained OCP by
``experiments.studies.guaranteed``.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import asdict, dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.certify.anchor_field import AnchorField
from reach.certify.defender import DefenderModel
from reach.certify.field_boundary import cell_loops, field_loops
from reach.certify.kernel_records import IntruderRecord, LatticeRecord
from reach.certify.lattice import lattice_search
from reach.certify.lattice_states import LatticeStates
from reach.certify.resolution import DEFAULT_RESOLUTION, LatticeResolution
from reach.dubins import DubinsPath, TimeField
from reach.sets.contour import Loop
from reach.sets.dominance import DominanceRegion, ResolutionError

__all__ = [
    "DEFAULT_RESOLUTION",
    "MAX_LATTICE_BYTES",
    "GuaranteedRegion",
    "LatticeResolution",
    "LatticeTimings",
    "guaranteed_region",
]

MAX_LATTICE_BYTES = 3_000_000_000
"""Largest (cells x headings) visited table the search allocates (one byte per state)."""

BOUNDARY_KINDS = ("field", "cells")


@dataclass(frozen=True, kw_only=True)
class LatticeTimings:
    """Seconds spent building a :class:`GuaranteedRegion`.

    Attributes
    ----------
    window : float
        Locating the lattice window (the bounding box of C).
    search : float
        The lattice sweep and the anchors' polishing.
    boundary : float
        Tracing the boundary.
    """

    window: float
    search: float
    boundary: float

    @property
    def total(self) -> float:
        return self.window + self.search + self.boundary

    def as_dict(self) -> dict[str, float]:
        """The timings and their total, by name (JSON-ready)."""
        return {**asdict(self), "total": self.total}


@dataclass(frozen=True, kw_only=True, eq=False)
class GuaranteedRegion:
    """The lattice's G: its settled states, anchor field and boundary.

    Attributes
    ----------
    field : AnchorField
        The anchor field, over the lattice's settled states (``field.states``) and its
        global anchors (``field.anchors``).
    loops : tuple of Loop
        Boundary of G (outer loops counter-clockwise, holes clockwise).
    boundary_kind : str
        "field" (anchor field, bilinear zero) or "cells" (reached-cell indicator).
    timings : LatticeTimings
    n_field_evaluations : int
        Anchor-field evaluations spent on the boundary.
    """

    field: AnchorField
    loops: tuple[Loop, ...]
    boundary_kind: str
    timings: LatticeTimings
    n_field_evaluations: int = 0

    def __repr__(self) -> str:
        s = self.states
        return (f"GuaranteedRegion({s.resolution.label()}, {s.n_states} states"
                f"{' (TRUNCATED)' if s.truncated else ''}, {len(self.loops)} "
                f"{self.boundary_kind} loop(s), area {self.area:.6g}, "
                f"{self.timings.total:.3g} s)")

    # ---------------------------------------------------------------- the lattice
    @property
    def states(self) -> LatticeStates:
        """The lattice's settled states (positions, parents, margins, paths)."""
        return self.field.states

    @property
    def xi_A(self) -> tuple[float, float, float]:
        return self.states.xi_A

    @property
    def xi_D(self) -> tuple[float, float, float]:
        return self.states.xi_D

    @property
    def resolution(self) -> LatticeResolution:
        return self.states.resolution

    @property
    def spacing(self) -> float:
        """Cell side h (length)."""
        return self.states.spacing

    @property
    def primitive_length(self) -> float:
        """Length of every motion primitive (length)."""
        return self.states.primitive_length

    @property
    def n_states(self) -> int:
        return self.states.n_states

    @property
    def truncated(self) -> bool:
        """True when the search stopped at its state budget (G is then incomplete)."""
        return self.states.truncated

    def translated(self, dx: float, dy: float) -> GuaranteedRegion:
        """G of the configurations moved by (dx, dy) (length): this G moved with them.

        The time fields are translation invariant, so G of (xi_A + d, xi_D + d) is G + d
        (the head-on engagement at radius r is the one at 0 moved by (r, 0): one lattice
        serves every radius). The field, its anchors and the boundary loops move; the cells
        of the lattice are carried over.
        """
        return dataclasses.replace(
            self, field=self.field.translated(dx, dy),
            loops=tuple(Loop(lp.vertices + (dx, dy), lp.residual) for lp in self.loops))

    # ---------------------------------------------------------------- membership
    def certified_margin(
        self, points: ArrayLike, floor: float | None = None, refine: bool = True
    ) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
        """The anchor field f at ``points`` (..., 2) and the anchor realizing it
        (:meth:`reach.certify.anchor_field.AnchorField.certified_margin`); f > 0 certifies
        the point in G."""
        return self.field.certified_margin(points, floor, refine)

    def contains(self, points: ArrayLike, method: str = "field") -> NDArray[np.bool_]:
        """Membership of G by the anchor field (f > 0) or by reached cells (``"cells"``)."""
        if method == "field":
            return self.certified_margin(points)[0] > 0.0
        if method == "cells":
            return self.states.contains(points)
        raise ValueError(f"method must be 'field' or 'cells', got {method!r}")

    def path_to(self, point: ArrayLike) -> tuple[DubinsPath, float]:
        """The anchor-field path to ``point`` and f there
        (:meth:`reach.certify.anchor_field.AnchorField.path_to`)."""
        return self.field.path_to(point)

    # ---------------------------------------------------------------- boundary measures
    @property
    def area(self) -> float:
        """Area of G from the boundary polygons."""
        return float(sum(lp.signed_area for lp in self.loops))

    def vertices(self) -> NDArray[np.float64]:
        """All boundary vertices stacked, shape (n, 2)."""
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

    @cached_property
    def _cell_loops(self) -> tuple[Loop, ...]:
        return tuple(cell_loops(self.states))

    def cell_loops(self) -> tuple[Loop, ...]:
        """Boundary of the reached cells alone (no anchor field): vertices half-way between a
        reached and an unreached cell centre; the plain lattice's answer."""
        return self._cell_loops

    def meets_disk(self, centre: ArrayLike, radius: float) -> bool:
        """Whether G meets the open disk (by the boundary, or the centre lying in G)."""
        return self.closest_to(centre)[1] < radius


# -------------------------------------------------------------------------- construction


def _window(xi_A, xi_D, field_A, field_D, h):
    """The bounding box of C (which contains G), padded; a box around x_A when C is empty."""
    b = DominanceRegion(tuple(xi_A), tuple(xi_D), field_A, field_D).boundary()
    v = b.vertices()
    if len(v) == 0:
        lo = np.asarray(xi_A[:2]) - 2 * field_A.radius
        hi = np.asarray(xi_A[:2]) + 2 * field_A.radius
    else:
        pad = 2 * b.spacing + 2 * h
        lo, hi = v.min(axis=0) - pad, v.max(axis=0) + pad
    return lo, hi


def _sweep(xi_A, xi_D, field_A, field_D, resolution, lo, hi, max_states) -> LatticeStates:
    """The lattice sweep over the window [lo, hi] (module docstring, step 1)."""
    h = resolution.spacing
    nx = int(math.ceil((hi[0] - lo[0]) / h))
    ny = int(math.ceil((hi[1] - lo[1]) / h))
    K = resolution.headings
    if nx * ny * K > MAX_LATTICE_BYTES:
        raise ResolutionError(
            f"guaranteed region: a {nx} x {ny} x {K} lattice (spacing {h:g}) needs more than "
            f"{MAX_LATTICE_BYTES} bytes of visited table; coarsen the resolution"
        )
    dfd = DefenderModel.from_field(xi_D, field_D).record()
    lattice = LatticeRecord.on(lo, (nx, ny), resolution, field_A.radius)
    x, y, k, s, par, marg, nmarg, trunc = lattice_search(
        IntruderRecord.of(xi_A, field_A), dfd, lattice, 0.0, int(max_states))
    if x.size == 0:
        raise ValueError("guaranteed region: the intruder's start is not in G (t_D(x_A) <= 0) "
                         "or lies outside the window")
    return LatticeStates(
        xi_A=xi_A, xi_D=xi_D, field_A=field_A, field_D=field_D, resolution=resolution,
        origin=(float(lo[0]), float(lo[1])), shape=(nx, ny), x=x, y=y, heading_index=k,
        steps=s, parent=par, margin=marg, node_margin=nmarg, truncated=bool(trunc),
    )


def guaranteed_region(
    xi_A: ArrayLike,
    xi_D: ArrayLike,
    field_A: TimeField,
    field_D: TimeField,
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
    field_A, field_D : TimeField
        Their closed-form time fields; the intruder must be slower.
    resolution : LatticeResolution
    boundary : {"field", "cells"}
        How the boundary is traced (module docstring).
    window : (lower-left, upper-right), optional
        Lattice window; default: the bounding box of C (which contains G), padded.
    max_states : int
        State budget; the result says ``truncated`` when it is reached.

    Returns
    -------
    GuaranteedRegion
        The anchor field over the lattice's settled states and the boundary loops of G
        (frame of ``xi_A``, ``xi_D``; lengths).

    Raises
    ------
    ResolutionError
        When the visited table would exceed :data:`MAX_LATTICE_BYTES`.

    See Also
    --------
    reach.game.head_on_guaranteed : At the head-on engagement.
    reach.sets.dominance_region : The pointwise dominance region C, which holds G.

    Examples
    --------
    >>> import math
    >>> from reach.certify import LatticeResolution, guaranteed_region
    >>> from reach.dubins import DubinsTimeField
    >>> coarse = LatticeResolution(spacing=0.25, headings=16)  # fast, approximate
    >>> G = guaranteed_region((11.0, 0.0, math.pi), (8.0, 0.0, 0.0), DubinsTimeField(0.8, 1.5),
    ...                       DubinsTimeField(1.0, 0.5), coarse)
    >>> bool(G.contains([(10.5, 0.0)])[0]), bool(G.contains([(4.0, 0.0)])[0])
    (True, True)
    """
    t0 = time.perf_counter()
    xi_A = tuple(float(v) for v in np.asarray(xi_A, float))
    xi_D = tuple(float(v) for v in np.asarray(xi_D, float))
    if not field_A.speed < field_D.speed:
        raise ValueError("guaranteed region: the intruder must be slower than the defender")
    if boundary not in BOUNDARY_KINDS:
        raise ValueError(f"boundary must be 'field' or 'cells', got {boundary!r}")
    if window is None:
        lo, hi = _window(xi_A, xi_D, field_A, field_D, resolution.spacing)
    else:
        lo, hi = (np.asarray(w, float) for w in window)
    t1 = time.perf_counter()
    field = AnchorField.build(_sweep(xi_A, xi_D, field_A, field_D, resolution, lo, hi,
                                     max_states))
    t2 = time.perf_counter()
    if boundary == "field":
        loops, n_eval = field_loops(field)
    else:
        loops, n_eval = cell_loops(field.states), 0
    t3 = time.perf_counter()
    return GuaranteedRegion(
        field=field, loops=tuple(loops), boundary_kind=boundary,
        timings=LatticeTimings(window=t1 - t0, search=t2 - t1, boundary=t3 - t2),
        n_field_evaluations=int(n_eval),
    )
