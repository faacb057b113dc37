"""The records of a played sequence of games (the paper's Algorithm 1, reach.game.simulation).

Times are absolute (the first intruder appears at 0), points and headings global (target at
the origin); lengths in the paper's units, the defender's speed 1. Light to import: the CLI
takes :data:`CAPTURE_SIDES` from here before any kernel is compiled.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # annotations only: the records import nothing heavy
    from reach.dubins.motion import Piece
    from reach.game.reading_result import ReadingResult
    from reach.params import GameParams
    from reach.params.arrivals import ArrivalModel

__all__ = ["CAPTURE_SIDES", "GameRecord", "Simulation"]

CAPTURE_SIDES = ("ccw", "cw", "random")  #: Which mirror capture point the intruder takes.


@dataclass(frozen=True, kw_only=True)
class GameRecord:
    """One game of the sequence.

    Times are absolute (the first intruder appears at 0); points are global.

    Attributes
    ----------
    index : int
        Position in the sequence, from 0.
    phi : float
        The intruder's arrival angle (rad, in [-pi, pi]).
    outcome : str
        ``"capture"`` or ``"breach"``.
    t_appear, t_end : float
        When the intruder appears on the TSR boundary and when the game ends (capture or
        breach) (time).
    t_engage : float or None
        Time of the head-on engagement; None when the defender does not engage.
    x_engage : tuple of float or None
        The defender's engagement point (length); None without an engagement.
    x_end : tuple of float
        Capture point (the intruder's position at capture), or the breach point on the
        target circle (length).
    defender_heading_end : float
        The defender's heading when the game ends (rad).
    predicted_capture_time : float or None
        t_engage plus the analysis' capture time (time); None for a breach.
    violations : tuple of str
        What departed from the analysis (early sensing, arrival-time mismatch, ...).
    defender, intruder : tuple of Piece
        The agents' motions during the game.
    """

    index: int
    phi: float
    outcome: str  # "capture" or "breach"
    t_appear: float
    t_engage: float | None
    t_end: float
    x_engage: tuple[float, float] | None
    x_end: tuple[float, float]
    defender_heading_end: float
    predicted_capture_time: float | None
    violations: tuple[str, ...]
    defender: tuple[Piece, ...] = field(repr=False)
    intruder: tuple[Piece, ...] = field(repr=False)


@dataclass(frozen=True, kw_only=True)
class Simulation:
    """A played sequence of games under one reading of r_D*.

    Attributes
    ----------
    params : GameParams
        The game's parameters.
    reading : str
        ``pointwise`` or ``head-on`` (:mod:`reach.game.readings`).
    analysis : ReadingResult
        The reading's analysis the games follow.
    games : tuple of GameRecord
        The games, in order.
    capture_side : str
        One of :data:`CAPTURE_SIDES`.
    drawn_from : ArrivalModel or None
        The law the arrival angles were drawn from; None when they were given.
    """

    params: GameParams
    reading: str
    analysis: ReadingResult = field(repr=False)
    games: tuple[GameRecord, ...]
    capture_side: str
    drawn_from: ArrivalModel | None = None

    @property
    def outcomes(self) -> tuple[str, ...]:
        return tuple(g.outcome for g in self.games)

    def __repr__(self) -> str:
        n_cap = self.outcomes.count("capture")
        n_viol = sum(1 for g in self.games if g.violations)
        return (f"Simulation({self.reading}, {len(self.games)} games: {n_cap} captures, "
                f"{len(self.games) - n_cap} breaches, {n_viol} with violations; "
                f"capture side {self.capture_side})")
