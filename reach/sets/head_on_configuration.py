"""The head-on engagement configuration: defender and intruder on one ray from the target.

Frames. The *local* frame has the target at the origin and the intruder's arrival angle
phi = 0: defender at (r, 0) heading 0 (radially out), intruder at (r + rho_A, 0) heading pi.
The *global* frame is the local one rotated by phi. Angles in radians, lengths in the
paper's units, the defender's speed 1.

Both agents' time fields are translation invariant, so the dominance region (and the
guaranteed region) at radius r is the one at r = 0 moved by (r, 0) in the local frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from reach.params import GameParams
from reach.sets.dominance import DominanceRegion, dominance_region

__all__ = ["HeadOnEngagement", "head_on", "r_max", "time_to_engagement"]


def r_max(params: GameParams) -> float:
    """Largest engagement radius r_T + rho_T - rho_A (length): the intruder senses the
    defender as soon as it appears on the TSR boundary.

    Parameters
    ----------
    params : GameParams
        The game's parameters.

    Returns
    -------
    float
        r_max (length).

    See Also
    --------
    reach.sets.time_to_engagement : The intruder's time to an engagement radius.

    Examples
    --------
    >>> from reach.params import GameParams
    >>> from reach.sets import r_max
    >>> r_max(GameParams.paper())
    27.0
    """
    return params.r_T + params.rho_T - params.rho_A


def time_to_engagement(params: GameParams, r: float) -> float:
    """Intruder's time from its appearance to the head-on engagement at radius ``r``,
    (r_T + rho_T - rho_A - r) / nu (time).

    Parameters
    ----------
    params : GameParams
        The game's parameters.
    r : float
        Engagement radius: the defender's distance from the target centre (length).

    Returns
    -------
    float
        t_A (time, with the defender's speed 1).

    See Also
    --------
    reach.sets.r_max : The largest engagement radius.

    Examples
    --------
    >>> from reach.params import GameParams
    >>> from reach.sets import time_to_engagement
    >>> round(time_to_engagement(GameParams.paper(), 25.0 / 3.0), 4)
    23.3333
    """
    return (params.r_T + params.rho_T - params.rho_A - r) / params.nu


@dataclass(frozen=True)
class HeadOnEngagement:
    """The head-on configuration with the defender at radius ``r`` on the ray at ``phi``.

    Parameters
    ----------
    params : GameParams
    r : float
        Defender's distance from the target centre (length).
    phi : float
        Arrival angle of the intruder (rad, global frame).
    """

    params: GameParams
    r: float
    phi: float = 0.0

    @property
    def xi_D_local(self) -> tuple[float, float, float]:
        """Defender configuration (x, y, heading), local frame."""
        return (self.r, 0.0, 0.0)

    @property
    def xi_A_local(self) -> tuple[float, float, float]:
        """Intruder configuration (x, y, heading), local frame."""
        return (self.r + self.params.rho_A, 0.0, math.pi)

    @property
    def xi_D(self) -> tuple[float, float, float]:
        """Defender configuration, global frame."""
        c, s = math.cos(self.phi), math.sin(self.phi)
        return (self.r * c, self.r * s, self.phi)

    @property
    def xi_A(self) -> tuple[float, float, float]:
        """Intruder configuration, global frame."""
        c, s = math.cos(self.phi), math.sin(self.phi)
        ra = self.r + self.params.rho_A
        return (ra * c, ra * s, math.remainder(self.phi + math.pi, 2 * math.pi))

    @property
    def t_A(self) -> float:
        """Time from the intruder's appearance to this engagement (time)."""
        return time_to_engagement(self.params, self.r)

    def region(self, frame: str = "local") -> DominanceRegion:
        """The intruder's dominance region C in the ``local`` or ``global`` frame."""
        if frame == "local":
            return dominance_region(self.params, self.xi_A_local, self.xi_D_local)
        if frame == "global":
            return dominance_region(self.params, self.xi_A, self.xi_D)
        raise ValueError(f"frame must be 'local' or 'global', got {frame!r}")


def head_on(params: GameParams, r: float, phi: float = 0.0) -> HeadOnEngagement:
    """The head-on engagement with the defender at radius ``r`` (length) on the ray at
    ``phi`` (rad).

    Parameters
    ----------
    params : GameParams
        The game's parameters.
    r : float
        Defender's distance from the target centre (length).
    phi : float
        Arrival angle of the intruder (rad, global frame, from +x counter-clockwise).

    Returns
    -------
    HeadOnEngagement
        The configuration: defender at (r, 0) heading 0 and intruder at (r + rho_A, 0)
        heading pi in the local frame (target at the origin), rotated by ``phi`` globally.

    See Also
    --------
    reach.sets.dominance_region : C for any two configurations.
    reach.game.engagement_radius : The radius at which C misses the target.

    Examples
    --------
    >>> from reach.params import GameParams
    >>> from reach.sets import head_on
    >>> eng = head_on(GameParams.paper(), 8.0)
    >>> eng.xi_D, eng.xi_A
    ((8.0, 0.0, 0.0), (11.0, 0.0, 3.141592653589793))
    >>> b = eng.region('local').boundary()
    >>> round(b.closest_to((0.0, 0.0)).distance, 4)
    0.0
    """
    return HeadOnEngagement(params, float(r), float(phi))
