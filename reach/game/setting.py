"""The game's setting: the parameters, both vehicles' time fields, the head-on engagement at r.

Everything below :mod:`reach.game` works on time fields and configurations; this is where the
game's parameters become them, once. :func:`head_on` builds the two fields and the
:class:`HeadOnEngagement` at a radius; :meth:`HeadOnEngagement.at` moves it to another radius
with the same fields, so a whole analysis builds each field once.

Frames. The *local* frame has the target at the origin and the intruder's arrival angle
phi = 0: defender at (r, 0) heading 0 (radially out), intruder at (r + rho_A, 0) heading pi.
The *global* frame is the local one rotated by phi. Angles in radians, lengths in the
paper's units, the defender's speed 1.

Both agents' time fields are translation invariant, so the dominance region (and the
guaranteed region) at radius r is the one at r = 0 moved by (r, 0) in the local frame.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from functools import cached_property

from reach.dubins import DiskTimeField, DubinsTimeField, HolonomicTimeField, TimeField
from reach.dubins.angles import wrap_to_pi
from reach.params import HOLONOMIC, GameParams
from reach.sets.dominance import DominanceRegion, dominance_region

__all__ = ["HeadOnEngagement", "defender_field", "engagement_of", "head_on", "intruder_field",
           "vehicle_field"]


def vehicle_field(speed: float, turn_rate: float) -> DubinsTimeField | HolonomicTimeField:
    """The point-capture time field of a vehicle with ``speed`` (length / time) and
    ``turn_rate`` (rad / time): Dubins, or holonomic when ``turn_rate`` is inf.

    Parameters
    ----------
    speed : float
        The vehicle's speed (length / time), > 0.
    turn_rate : float
        Its turn-rate bound (rad / time), > 0; inf for a holonomic vehicle.

    Returns
    -------
    DubinsTimeField or HolonomicTimeField
        Free-heading times to points (time) and arrival headings (rad).
    """
    if turn_rate == math.inf:
        return HolonomicTimeField(speed)
    return DubinsTimeField(speed, turn_rate)


def intruder_field(params: GameParams) -> DubinsTimeField | HolonomicTimeField:
    """The game's intruder (speed nu, rate omega_A) as a closed-form time field: a
    :class:`~reach.dubins.HolonomicTimeField` when omega_A = inf.

    Parameters
    ----------
    params : GameParams
        The game's parameters (``nu``, ``omega_A``).

    Returns
    -------
    DubinsTimeField or HolonomicTimeField
        Free-heading times (time) and arrival headings (rad) of the intruder.

    Examples
    --------
    >>> from reach.game import intruder_field
    >>> from reach.params import GameParams
    >>> intruder_field(GameParams.paper())
    DubinsTimeField(speed=0.8, turn_rate=1.5)
    """
    return vehicle_field(params.nu, params.omega_A)


def defender_field(params: GameParams) -> DubinsTimeField | DiskTimeField | HolonomicTimeField:
    """The game's defender (speed 1, rate omega_D) as a time field of its capture: the
    free-heading :class:`~reach.dubins.DubinsTimeField` itself at eps = 0 (point capture:
    the paper's model), else a
    :class:`~reach.dubins.DiskTimeField`; a :class:`~reach.dubins.HolonomicTimeField` (with
    the capture radius) when omega_D = inf.

    Parameters
    ----------
    params : GameParams
        The game's parameters (``omega_D``, ``capture_radius``).

    Returns
    -------
    DubinsTimeField or DiskTimeField or HolonomicTimeField
        Times (defender speed 1) and arrival headings; ``capture_radius`` is eps.

    Examples
    --------
    >>> from reach.game import defender_field
    >>> from reach.params import GameParams
    >>> defender_field(GameParams.paper())
    DubinsTimeField(speed=1.0, turn_rate=0.5)
    >>> type(defender_field(GameParams.paper().replace(capture_radius=0.5))).__name__
    'DiskTimeField'
    """
    if params.defender_model == HOLONOMIC:
        return HolonomicTimeField(1.0, params.capture_radius)
    if params.capture_radius == 0.0:
        return DubinsTimeField(1.0, params.omega_D)
    return DiskTimeField(1.0, params.omega_D, params.capture_radius)


@dataclass(frozen=True, kw_only=True)
class HeadOnEngagement:
    """The head-on engagement with the defender at radius ``r`` on the ray at ``phi``, and
    the two vehicles' time fields it is played with.

    Build it with :func:`head_on`; :meth:`at` gives the engagement at another radius with
    the same fields.

    Parameters
    ----------
    params : GameParams
        The game's parameters.
    r : float
        Defender's distance from the target centre (length).
    field_A : TimeField
        The intruder's time field (:func:`intruder_field` of ``params``).
    field_D : TimeField
        The defender's, with its capture radius (:func:`defender_field` of ``params``).
    phi : float
        Arrival angle of the intruder (rad, global frame).
    """

    params: GameParams
    r: float
    field_A: TimeField
    field_D: TimeField
    phi: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "r", float(self.r))
        object.__setattr__(self, "phi", float(self.phi))

    def __repr__(self) -> str:
        return (f"HeadOnEngagement(r={self.r:.6g}, phi={self.phi:.6g}, t_A={self.t_A:.6g}, "
                f"capture_radius={self.capture_radius:g}, params={self.params!r})")

    def at(self, r: float) -> HeadOnEngagement:
        """The engagement at radius ``r`` (length), same fields and arrival angle (``self``
        when ``r`` is already its radius)."""
        r = float(r)
        return self if r == self.r else dataclasses.replace(self, r=r)

    @property
    def capture_radius(self) -> float:
        """The defender's capture radius eps (length; 0 for point capture)."""
        return self.field_D.capture_radius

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
        return (ra * c, ra * s, wrap_to_pi(self.phi + math.pi))

    @property
    def t_A(self) -> float:
        """Time from the intruder's appearance to this engagement (time)."""
        return self.params.time_to_engagement(self.r)

    @cached_property
    def local_region(self) -> DominanceRegion:
        """C in the local frame (built once per engagement)."""
        return dominance_region(self.xi_A_local, self.xi_D_local, self.field_A, self.field_D)

    @cached_property
    def global_region(self) -> DominanceRegion:
        """C in the global frame (built once per engagement)."""
        return dominance_region(self.xi_A, self.xi_D, self.field_A, self.field_D)

    def region(self, frame: str = "local") -> DominanceRegion:
        """The intruder's dominance region C in the ``local`` or ``global`` frame."""
        if frame == "local":
            return self.local_region
        if frame == "global":
            return self.global_region
        raise ValueError(f"frame must be 'local' or 'global', got {frame!r}")


def head_on(params: GameParams, r: float = 0.0, phi: float = 0.0) -> HeadOnEngagement:
    """The head-on engagement with the defender at radius ``r`` (length) on the ray at
    ``phi`` (rad), with the game's two time fields built from ``params``.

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
        heading pi in the local frame (target at the origin), rotated by ``phi`` globally;
        the fields :func:`intruder_field` and :func:`defender_field` of ``params``.

    Examples
    --------
    >>> from reach.game import head_on
    >>> from reach.params import GameParams
    >>> eng = head_on(GameParams.paper(), 8.0)
    >>> eng.xi_D_local, eng.xi_A_local
    ((8.0, 0.0, 0.0), (11.0, 0.0, 3.141592653589793))
    >>> round(eng.t_A, 4)  # the intruder's time from the TSR's edge to the engagement
    23.75
    """
    if not isinstance(params, GameParams):
        raise TypeError(f"params must be a GameParams, got {type(params).__name__}")
    return HeadOnEngagement(params=params, r=r, phi=phi, field_A=intruder_field(params),
                            field_D=defender_field(params))


def engagement_of(game: GameParams | HeadOnEngagement) -> HeadOnEngagement:
    """The engagement an entry point works on: ``game`` itself, or the head-on engagement at
    r = 0 of the parameters ``game`` (its fields built here, once).

    Parameters
    ----------
    game : GameParams or HeadOnEngagement
        The game's parameters, or an engagement whose fields are to be reused.

    Returns
    -------
    HeadOnEngagement
        ``game``, or :func:`head_on` ``(game, 0.0)``.

    Examples
    --------
    >>> from reach.game import engagement_of, head_on
    >>> from reach.params import GameParams
    >>> engagement_of(GameParams.paper()).r  # the parameters alone: the engagement at r = 0
    0.0
    >>> eng = head_on(GameParams.paper(), 8.0)
    >>> engagement_of(eng) is eng
    True
    """
    if isinstance(game, HeadOnEngagement):
        return game
    return head_on(game, 0.0)
