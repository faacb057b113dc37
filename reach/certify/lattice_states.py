"""The settled states of the guaranteed region's lattice sweep, and the paths they stand for.

The sweep (:func:`reach.certify.lattice.lattice_search`) settles each (cell, heading) state
of the lattice by its first admissible arrival; :class:`LatticeStates` holds them in
visiting (arrival-time) order with their exact positions, the tree of parents and the
certified margins. Frame: that of xi_A and xi_D (e.g. the head-on local frame); lengths,
times, radians.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.certify.defender import DefenderModel
from reach.certify.kernel_records import IntruderRecord, LatticeRecord
from reach.certify.resolution import LatticeResolution
from reach.dubins import DubinsPath, TimeField

__all__ = ["LatticeStates"]


def _moved(xi: tuple[float, float, float], dx: float, dy: float) -> tuple[float, float, float]:
    return (xi[0] + dx, xi[1] + dy, xi[2])


@dataclass(frozen=True, kw_only=True, eq=False)
class LatticeStates:
    """The states the lattice sweep settled.

    Attributes
    ----------
    xi_A, xi_D : tuple of float
        Intruder and defender configurations at time 0 (frame of the lattice).
    field_A, field_D : TimeField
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
    truncated : bool
        True when the sweep stopped at its state budget (the states are then incomplete).
    """

    xi_A: tuple[float, float, float]
    xi_D: tuple[float, float, float]
    field_A: TimeField
    field_D: TimeField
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
    truncated: bool

    def __repr__(self) -> str:
        nx, ny = self.shape
        return (f"LatticeStates({self.resolution.label()}, {nx} x {ny} cells, "
                f"{self.n_states} states{', truncated' if self.truncated else ''})")

    # ---------------------------------------------------------------- lattice quantities
    @property
    def spacing(self) -> float:
        """Cell side h (length)."""
        return self.resolution.spacing

    @property
    def radius_A(self) -> float:
        """The intruder's minimum turning radius (length)."""
        return self.field_A.radius

    @property
    def primitive_length(self) -> float:
        """Length of every motion primitive (length)."""
        return self.resolution.primitive_length(self.radius_A)

    @property
    def time_step(self) -> float:
        """Time of one primitive, ell / nu."""
        return self.primitive_length / self.field_A.speed

    @property
    def n_states(self) -> int:
        return int(self.x.size)

    @cached_property
    def times(self) -> NDArray[np.float64]:
        """Arrival time of every state (time; computed once: every field evaluation reads it)."""
        return self.steps * self.time_step

    @cached_property
    def headings(self) -> NDArray[np.float64]:
        """Heading of every state (rad, not wrapped; computed once)."""
        return self.xi_A[2] + self.heading_index * (2.0 * math.pi / self.resolution.headings)

    @cached_property
    def defender(self) -> DefenderModel:
        """The defender as the kernels see it."""
        return DefenderModel.from_field(self.xi_D, self.field_D)

    @cached_property
    def intruder_record(self) -> IntruderRecord:
        """The intruder at time 0 as the kernels read it."""
        return IntruderRecord.of(self.xi_A, self.field_A)

    @cached_property
    def lattice_record(self) -> LatticeRecord:
        """The lattice as the kernels read it."""
        return LatticeRecord.on(self.origin, self.shape, self.resolution, self.radius_A)

    def node_positions(self) -> NDArray[np.float64]:
        """Exact positions of all settled states, shape (n, 2)."""
        return np.column_stack([self.x, self.y])

    def cell_index(self, points: ArrayLike) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """(i, j) cell indices of ``points`` (..., 2); may fall outside the window."""
        p = np.asarray(points, float)
        i = np.floor((p[..., 0] - self.origin[0]) / self.spacing).astype(np.int64)
        j = np.floor((p[..., 1] - self.origin[1]) / self.spacing).astype(np.int64)
        return i, j

    @cached_property
    def reached(self) -> NDArray[np.bool_]:
        """Cells holding at least one settled state, shape (ny, nx)."""
        nx, ny = self.shape
        i, j = self.cell_index(self.node_positions())
        r = np.zeros((ny, nx), bool)
        r[j, i] = True
        r.flags.writeable = False
        return r

    @cached_property
    def cell_groups(self) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """The states grouped by cell id j nx + i: (start, order), the states of cell c being
        ``order[start[c]:start[c + 1]]``."""
        nx, ny = self.shape
        i, j = self.cell_index(self.node_positions())
        cid = j * nx + i
        order = np.argsort(cid, kind="stable").astype(np.int64)
        start = np.searchsorted(cid[order], np.arange(nx * ny + 1)).astype(np.int64)
        return start, order

    def contains(self, points: ArrayLike) -> NDArray[np.bool_]:
        """Whether each point's cell holds a settled state (False outside the window)."""
        nx, ny = self.shape
        i, j = self.cell_index(points)
        ok = (i >= 0) & (j >= 0) & (i < nx) & (j < ny)
        out = np.zeros(np.shape(i), bool)
        out[ok] = self.reached[j[ok], i[ok]]
        return out

    def translated(self, dx: float, dy: float) -> LatticeStates:
        """The same states moved by (dx, dy) (length), with the cells they were settled in.

        Both time fields are translation invariant, so the lattice of configurations moved
        by (dx, dy) is this one moved: its states, margins and parents are these, at
        positions (x + dx, y + dy). The cell of each state is carried over (not recomputed
        from the moved positions, which could round across a cell edge).
        """
        moved = dataclasses.replace(
            self, xi_A=_moved(self.xi_A, dx, dy), xi_D=_moved(self.xi_D, dx, dy),
            origin=(self.origin[0] + dx, self.origin[1] + dy), x=self.x + dx, y=self.y + dy)
        for name in ("reached", "cell_groups", "times", "headings"):  # unmoved by a move
            moved.__dict__[name] = getattr(self, name)
        return moved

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
