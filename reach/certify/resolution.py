"""The resolution of the guaranteed region's lattice (:mod:`reach.certify.guaranteed`).

Lengths in the paper's units, headings in radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["DEFAULT_RESOLUTION", "LatticeResolution"]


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

    See Also
    --------
    reach.game.head_on_guaranteed : The guaranteed region on a lattice.

    Examples
    --------
    >>> from reach.certify import DEFAULT_RESOLUTION, LatticeResolution
    >>> DEFAULT_RESOLUTION.label()
    'h=0.05, K=32'
    >>> LatticeResolution(spacing=0.25, headings=16).label()
    'h=0.25, K=16'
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
"""The default resolution; ``dubins-defense guaranteed-study`` reports its time and its
boundary's distance to the OCP's on the paper's engagement."""
