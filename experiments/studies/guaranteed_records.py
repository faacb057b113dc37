"""The records of the guaranteed-region study (:mod:`experiments.studies.guaranteed_study`).

Frame: the head-on local frame of the engagement (target at the origin); lengths in the
paper's units, margins and times in its time units, wall times in seconds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from reach.params import GameParams

__all__ = ["BoundaryProbe", "GuaranteedStudy", "ResolutionRow"]


@dataclass(frozen=True, kw_only=True)
class BoundaryProbe:
    """One boundary point of the reference lattice and what the OCP says along its normal.

    Attributes
    ----------
    base : tuple of float
        The boundary point (local frame).
    normal : tuple of float
        Outward unit normal there.
    kind : str
        ``"constrained"`` (G's boundary away from C's), ``"uniform"`` or ``"tip"``.
    offsets : tuple of float
        Signed offsets delta evaluated (length, > 0 outward).
    ocp_margin : tuple of float
        The OCP's largest exact certificate margin at base + delta n (time; NaN when no
        seed converged).
    ocp_offset : float or None
        The OCP boundary: the root of the margin along the normal (None without a sign
        change).
    lattice_in : dict of str to tuple of bool
        Per "resolution method" label (method ``field``: the anchor field; ``cells``: the
        reached cells alone): the lattice's classification at each offset.
    distance : dict of str to float
        Per label: distance from the OCP boundary point to that lattice boundary polygon.
    """

    base: tuple[float, float]
    normal: tuple[float, float]
    kind: str
    offsets: tuple[float, ...]
    ocp_margin: tuple[float, ...]
    ocp_offset: float | None
    lattice_in: dict
    distance: dict


@dataclass(frozen=True, kw_only=True)
class ResolutionRow:
    """Per-resolution figures: timing, size, agreement with the OCP, boundary distance.

    Attributes
    ----------
    label : str
        The resolution's label and the method, ``"cells"`` or ``"field"`` (module docstring).
    spacing, headings : float, int
        The lattice's cell side (length) and number of headings.
    n_states : int
        Lattice states reached.
    search_seconds, boundary_seconds, total_seconds : float
        Wall time (s) of the search, the boundary step (0 for ``cells``) and all with the
        window.
    area, tip_x : float
        Area of G (length^2) and the x of its point farthest along -x (local frame).
    n_points, n_agree : int
        Probe offsets with a finite OCP margin, and those where lattice and OCP agree.
    distance_median, distance_p90, distance_max : float
        Distance (length) from the OCP boundary points to this lattice's boundary polygon:
        median, 90th percentile, largest (NaN without OCP boundary points).
    """

    label: str
    spacing: float
    headings: int
    n_states: int
    search_seconds: float
    boundary_seconds: float
    total_seconds: float
    area: float
    tip_x: float
    n_points: int
    n_agree: int
    distance_median: float
    distance_p90: float
    distance_max: float

    @property
    def agreement(self) -> float:
        return self.n_agree / self.n_points if self.n_points else math.nan


@dataclass(frozen=True, kw_only=True)
class GuaranteedStudy:
    """Result of :func:`run_study`: one row per (resolution, method), the probes, OCP cost.

    Attributes
    ----------
    params : GameParams
    r : float
        Head-on engagement radius studied (length).
    rows : tuple of ResolutionRow
        The ``cells`` rows, then the ``field`` rows, each coarse to fine.
    probes : tuple of BoundaryProbe
    ocp_solves : int
        Certified OCP solves made.
    ocp_seconds : float
        Wall time (s) of the OCP part.
    seed : int
        Seed of the probe draw.
    """

    params: GameParams
    r: float
    rows: tuple[ResolutionRow, ...]
    probes: tuple[BoundaryProbe, ...]
    ocp_solves: int
    ocp_seconds: float
    seed: int
