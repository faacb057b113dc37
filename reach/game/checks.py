"""One assumption check, the witness of Assumption 1 as worded, and what each kind rests on.

The vocabulary shared by the catalogue of checks (:mod:`reach.game.assumptions`) and the
search behind Assumption 1 as worded (:mod:`reach.game.as_worded`). Lengths in the paper's
units, times with the defender's speed 1, angles in radians.
"""

from __future__ import annotations

from dataclasses import dataclass

from reach.params import GameParams

__all__ = ["DEPENDS", "Check", "Witness", "rho_hat", "undefined_check"]

DEPENDS: dict[str, tuple[str, ...]] = {
    "disjoint": ("r_D*", "theta_G", "p1*", "p2*", "percentage(n)", "percentage(inf)"),
    "max_radius": ("capture circle", "no escape from the TSR", "no deadlock", "p2*",
                   "percentage(inf)"),
    "as_worded": ("existence of a capturing head-on strategy (well-posedness)", "r_D*"),
    "assumption2": ("reset to the target centre", "two-state Markov chain", "p1*",
                    "percentage(n)", "percentage(inf)"),
    "reset": ("reset to the target centre", "two-state Markov chain", "p1*", "percentage(n)",
              "percentage(inf)"),
    "inside": ("capture circle", "p2*", "percentage(n)", "percentage(inf)"),
    "deadlock": ("game phases (partial / full information)", "r_D*", "theta_G", "p2*",
                 "percentage(inf)"),
}
"""Which later results rest on each kind of check."""


@dataclass(frozen=True, kw_only=True)
class Witness:
    """A configuration meeting (or, if none does, coming closest to) Assumption 1 as worded.

    Global frame, target at the origin, the defender on the +x axis.

    Attributes
    ----------
    xi_A, xi_D : tuple of float
        Intruder and defender configurations (x, y, heading); |x_A - x_D| = rho_A.
    r : float
        |x_D| (length).
    bearing : float
        angle(x_A - x_D), the intruder's bearing from the defender (rad, in [-pi, pi)).
    min_radius, max_radius : float
        min and max |x| over C(xi_A, xi_D), from its exact boundary.
    worst_margin : float
        min(min_radius - r_T, rho_hat - max_radius).
    """

    xi_A: tuple[float, float, float]
    xi_D: tuple[float, float, float]
    r: float
    bearing: float
    min_radius: float
    max_radius: float
    worst_margin: float


@dataclass(frozen=True, kw_only=True)
class Check:
    """One assumption check.

    Attributes
    ----------
    name : str
    holds : bool or None
        None when the check cannot be evaluated (the note says why).
    lhs, rhs : float or None
        The two sides of the condition (:mod:`reach.game.assumptions` says what they are for
        each check).
    margin : float or None
        Signed slack, positive exactly when the check holds.
    note : str
    depends_on : tuple of str
        Later results that rest on this condition.
    witness : Witness or None
        For ``assumption1_as_worded``: the best configuration found.
    """

    name: str
    holds: bool | None
    lhs: float | None
    rhs: float | None
    margin: float | None
    note: str
    depends_on: tuple[str, ...]
    witness: Witness | None = None

    def __repr__(self) -> str:
        def f(v):
            return "None" if v is None else f"{v:.6g}"

        note = self.note if len(self.note) <= 120 else self.note[:117] + "..."
        return (f"Check({self.name!r}, holds={self.holds}, lhs={f(self.lhs)}, "
                f"rhs={f(self.rhs)}, margin={f(self.margin)}, note={note!r})")


def undefined_check(name: str, kind: str, why: str) -> Check:
    """A check of ``kind`` (a key of :data:`DEPENDS`) that cannot be evaluated, and why.

    Parameters
    ----------
    name : str
        The check's name.
    kind : str
        A key of :data:`DEPENDS` (which later results rest on the check).
    why : str
        Why the check cannot be evaluated (put in the note after ``undefined:``).

    Returns
    -------
    Check
        ``holds``, ``lhs``, ``rhs`` and ``margin`` all None.
    """
    return Check(name=name, holds=None, lhs=None, rhs=None, margin=None,
                 note=f"undefined: {why}", depends_on=DEPENDS[kind])


def rho_hat(params: GameParams) -> float:
    """r_T + rho_T - rho_A (length): the largest radius from which a defender cannot be
    sensed by an intruder on the TSR boundary circle.

    Parameters
    ----------
    params : GameParams
        The game's parameters.

    Returns
    -------
    float
        rho_hat (length).

    See Also
    --------
    reach.sets.r_max : The same radius, as the largest engagement radius.

    Examples
    --------
    >>> from reach.game import rho_hat
    >>> from reach.params import GameParams
    >>> rho_hat(GameParams.paper())
    27.0
    """
    return params.r_T + params.rho_T - params.rho_A
