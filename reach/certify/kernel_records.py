"""The arguments of the certificate kernels as records: the intruder, the lattice, the field.

Frame: that of the region (e.g. the head-on local frame); lengths, times, radians. Each
record is a :class:`typing.NamedTuple`, which numba passes to a compiled kernel by value and
reads by name; only the constructors here (and :meth:`reach.certify.DefenderModel.record`
for the defender) know which value goes where. A kernel then takes a few records instead of
a long run of positional numbers.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from reach.certify.defender import DefenderRecord
from reach.dubins import TimeField

__all__ = ["FieldRecord", "GateSearch", "IntruderRecord", "LatticeRecord"]


class IntruderRecord(NamedTuple):
    """The intruder at time 0 as the kernels read it.

    Attributes
    ----------
    x, y : float
        Position, frame of the region, length units.
    heading : float
        Heading, radians from the frame's x axis.
    radius : float
        Minimum turning radius R_A, length units.
    speed : float
        Speed nu, length per time unit.
    """

    x: float
    y: float
    heading: float
    radius: float
    speed: float

    @classmethod
    def of(cls, xi_A, field_A: TimeField) -> IntruderRecord:
        """The intruder at ``xi_A`` (x, y, heading) with the radius and speed of ``field_A``."""
        x, y, p = (float(v) for v in xi_A)
        return cls(x, y, p, float(field_A.radius), float(field_A.speed))


class LatticeRecord(NamedTuple):
    """The (cell, heading) lattice of the sweep :func:`reach.certify.lattice.lattice_search`.

    Attributes
    ----------
    x0, y0 : float
        Lower-left corner of the window; cell (i, j) is [x0 + i h, x0 + (i + 1) h) x
        [y0 + j h, y0 + (j + 1) h).
    spacing : float
        Cell side h (length).
    nx, ny : int
        Cells along x and y.
    headings : int
        Headings K: psi_A + k 2 pi / K.
    bins : int
        Heading bins m one primitive turns through (its length is m R_A 2 pi / K).
    substeps : int
        Inside samples per primitive.
    """

    x0: float
    y0: float
    spacing: float
    nx: int
    ny: int
    headings: int
    bins: int
    substeps: int

    @classmethod
    def on(cls, origin, shape, resolution, radius_A: float) -> LatticeRecord:
        """The lattice of corner ``origin`` (x0, y0), ``shape`` (nx, ny) cells and
        ``resolution`` (a :class:`reach.certify.resolution.LatticeResolution`) for an
        intruder of turning radius ``radius_A`` (length)."""
        return cls(float(origin[0]), float(origin[1]), resolution.spacing, int(shape[0]),
                   int(shape[1]), resolution.headings, resolution.bins(radius_A),
                   resolution.substeps)


class GateSearch(NamedTuple):
    """The Nelder-Mead over a gate pose (:func:`reach.certify.gates.refine_gate`).

    Attributes
    ----------
    samples : int
        Inside samples per defender radius of path length.
    d_theta, d_psi : float
        The initial simplex's steps in the gate angle and the gate heading (rad).
    max_eval : int
        Evaluations of the gate value at most.
    """

    samples: int
    d_theta: float
    d_psi: float
    max_eval: int


class FieldRecord(NamedTuple):
    """The anchor field's anchors and the cells that group its lattice states.

    Attributes
    ----------
    anchor_x, anchor_y, anchor_heading, anchor_time, anchor_margin : ndarray
        The global anchors' poses, arrival times and certified margins, by decreasing margin.
    anchor_circle : ndarray of int
        The defender turning circle (0 left, 1 right) each global anchor lies in, or -1.
    state_x, state_y, state_heading, state_time, state_margin : ndarray
        The lattice states, likewise.
    cell_start, cell_order : ndarray of int
        The states grouped by cell id j * nx + i: those of cell c are
        ``cell_order[cell_start[c]:cell_start[c + 1]]``.
    lattice : LatticeRecord
        The lattice the states were settled on.
    neighbourhood : int
        Cells w about a point's cell whose states are its anchors.
    samples : int
        Inside samples per defender radius of leg length.
    intruder : IntruderRecord
    defender : DefenderRecord
    """

    anchor_x: NDArray[np.float64]
    anchor_y: NDArray[np.float64]
    anchor_heading: NDArray[np.float64]
    anchor_time: NDArray[np.float64]
    anchor_margin: NDArray[np.float64]
    anchor_circle: NDArray[np.int64]
    state_x: NDArray[np.float64]
    state_y: NDArray[np.float64]
    state_heading: NDArray[np.float64]
    state_time: NDArray[np.float64]
    state_margin: NDArray[np.float64]
    cell_start: NDArray[np.int64]
    cell_order: NDArray[np.int64]
    lattice: LatticeRecord
    neighbourhood: int
    samples: int
    intruder: IntruderRecord
    defender: DefenderRecord
