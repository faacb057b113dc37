"""The readings of r_D*: one registry of their names, and the per-reading result.

- ``pointwise``: r_D* as the paper defines it, over the whole dominance region C with exact
  Dubins times (:mod:`reach.game.engagement`);
- ``head-on``: only the straight head-on meeting point kept out of the target, which the
  paper's printed r_D* = 8.33 and t_A* = 23.33 follow (:mod:`reach.game.engagement`);
- ``guaranteed``: beyond the paper, the smallest radius at which the breach search found no
  certified breach (:mod:`reach.game.guaranteed_reading`): a lower bound on any radius at
  which capture could be guaranteed (point capture).

Everything that names a reading (``analyze``, the CLI choices, the sweep, the figures) takes
the names from here.
"""

from __future__ import annotations

from dataclasses import dataclass

from reach.game.capture import CapturePoint
from reach.game.engagement import EngagementRadius
from reach.game.guarding import GuardingArc
from reach.game.markov import TwoStateChain
from reach.sets.dominance import DominanceBoundary

__all__ = [
    "PAPER_READINGS",
    "READINGS",
    "READING_GROUPS",
    "ReadingResult",
    "normalize_reading",
    "resolve_readings",
]

READINGS: tuple[str, ...] = ("pointwise", "head-on", "guaranteed")
"""Every reading of r_D*, in the order results are reported."""

PAPER_READINGS: tuple[str, ...] = ("pointwise", "head-on")
"""The two readings of the paper's own definition (fast: no lattice search)."""

READING_GROUPS: dict[str, tuple[str, ...]] = {"both": PAPER_READINGS, "all": READINGS}
"""Names that stand for several readings."""

_ALIASES = {"head_on": "head-on"}


def normalize_reading(name: str) -> str:
    """The registry's spelling of one reading (``head_on`` is accepted as ``head-on``).

    Raises
    ------
    ValueError
        For a name that is not a reading; the message lists the valid ones.
    """
    name = _ALIASES.get(name, name)
    if name not in READINGS:
        raise ValueError(f"reading must be one of {', '.join(READINGS)}; got {name!r}")
    return name


def resolve_readings(name: str) -> tuple[str, ...]:
    """The readings a name stands for: one reading, or a group (``both``, ``all``).

    Raises
    ------
    ValueError
        For an unknown name; the message lists the readings and the groups.
    """
    if name in READING_GROUPS:
        return READING_GROUPS[name]
    try:
        return (normalize_reading(name),)
    except ValueError:
        raise ValueError(
            f"reading must be one of {', '.join((*READINGS, *READING_GROUPS))}; got {name!r}"
        ) from None


@dataclass(frozen=True, kw_only=True)
class ReadingResult:
    """Every quantity of the analysis under one reading of r_D*.

    Attributes
    ----------
    reading : str
        A name of :data:`READINGS`.
    radius : EngagementRadius
        r_D*, t_A* and the evidence for them.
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
