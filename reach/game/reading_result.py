"""The result of the analysis under one reading of r_D* (:mod:`reach.game.readings`).

Frame of its geometry: the head-on local frame at the engagement; lengths in the paper's
units, times with the defender's speed 1, angles in radians.
"""

from __future__ import annotations

from dataclasses import dataclass

from reach.game.capture import CapturePoint
from reach.game.engagement import EngagementRadius
from reach.game.guarding import GuardingArc
from reach.game.markov import TwoStateChain
from reach.game.setting import HeadOnEngagement
from reach.sets.dominance import DominanceBoundary

__all__ = ["ReadingResult"]


@dataclass(frozen=True, kw_only=True)
class ReadingResult:
    """Every quantity of the analysis under one reading of r_D*.

    Attributes
    ----------
    reading : str
        A name of :data:`READINGS`.
    radius : EngagementRadius
        r_D*, t_A* and the evidence for them.
    engagement : HeadOnEngagement or None
        The head-on engagement at r_D* (parameters, time fields; None when undefined).
    boundary : DominanceBoundary or None
        C at the engagement configuration, local frame (None when r_D* is undefined).
    capture : CapturePoint or None
        The capture point on the capture circle (None when undefined).
    arc_centre : GuardingArc or None
        theta_G of a defender at the target centre (heading 0): p1* = |arc| / 2 pi.
    arc_capture : GuardingArc or None
        theta_G of a defender on the capture circle, (r_cap, 0, -theta_cap) in the local
        frame: p2* = |arc| / 2 pi.
    p1, p2 : float or None
        The chain's capture probabilities from S1 (defender at the centre) and S2 (on the
        capture circle), dimensionless.
    chain : TwoStateChain or None
        The two-state Markov chain of consecutive games.
    notes : tuple of str
        Why a quantity is undefined, or what it rests on.
    """

    reading: str
    radius: EngagementRadius
    engagement: HeadOnEngagement | None = None
    boundary: DominanceBoundary | None = None
    capture: CapturePoint | None = None
    arc_centre: GuardingArc | None = None
    arc_capture: GuardingArc | None = None
    p1: float | None = None
    p2: float | None = None
    chain: TwoStateChain | None = None
    notes: tuple[str, ...] = ()

    @classmethod
    def undefined(cls, reading: str, radius: EngagementRadius,
                  notes: tuple[str, ...] | list[str] = ()) -> ReadingResult:
        """The result of a reading whose r_D* is undefined (every quantity None)."""
        return cls(reading=reading, radius=radius, notes=tuple(notes))

    @property
    def r_D(self) -> float | None:
        """The engagement radius r_D* (length), or None."""
        return self.radius.r_D

    @property
    def t_A(self) -> float | None:
        """The intruder's time t_A* to the engagement (time), or None."""
        return self.radius.t_A

    @property
    def percentage_inf(self) -> float | None:
        """The chain's capture percentage over an infinite sequence, or None."""
        return None if self.chain is None else self.chain.percentage_inf

    def percentage(self, n):
        """Expected capture percentage after n games (start-of-game indexing), or None."""
        return None if self.chain is None else self.chain.percentage(n)

    def __repr__(self) -> str:
        def f(v):
            return "None" if v is None else f"{v:.6g}"

        return (f"ReadingResult(reading={self.reading!r}, r_D={f(self.r_D)}, "
                f"t_A={f(self.t_A)}, p1={f(self.p1)}, p2={f(self.p2)}, "
                f"percentage_inf={f(self.percentage_inf)}, notes={len(self.notes)})")
