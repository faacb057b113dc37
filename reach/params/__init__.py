"""Game parameters, validated at construction.

Units: lengths in the paper's units, the defender's speed is 1, time in the same units
(time = length / speed), angular rates in rad per time unit.

- :mod:`~reach.params.checks`: the checks of one number (positive, nonnegative, a turn rate,
  a probability), each a ``ValueError`` naming the quantity;
- :mod:`~reach.params.claims`: what a certificate proves and the capture condition, in the
  words every output uses;
- here: :class:`GameParams` and the vehicle models.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields

from reach.params.checks import (
    check_nonnegative_finite,
    check_positive_finite,
    check_probability,
    check_turn_rate,
)
from reach.params.claims import CERTIFICATE_STATEMENT, capture_condition, certified_claim

__all__ = ["CERTIFICATE_STATEMENT", "DUBINS", "HOLONOMIC", "VEHICLE_MODELS", "GameParams",
           "capture_condition", "certified_claim", "check_nonnegative_finite",
           "check_positive_finite", "check_probability", "check_turn_rate"]

#: The vehicle models of either agent: ``dubins`` (a turn-rate bound omega) or ``holonomic``
#: (no turn constraint: omega = inf, turning radius 0).
VEHICLE_MODELS: tuple[str, ...] = ("dubins", "holonomic")
DUBINS, HOLONOMIC = VEHICLE_MODELS  #: The model names: omega finite, and omega = inf.

@dataclass(frozen=True, kw_only=True)
class GameParams:
    """Parameters of the sequential target-defense game (Pourghorban & Maity).

    Parameters
    ----------
    r_T : float
        Radius of the target disk (length).
    rho_T : float
        Width of the target sensing region (TSR): intruders appear on the circle of radius
        ``r_T + rho_T`` (length).
    rho_A : float
        Sensing radius of an intruder (length); must be ``< rho_T``.
    nu : float
        Intruder speed as a fraction of the defender's (unit) speed, in (0, 1).
    omega_A : float
        Intruder's maximum turn rate (rad / time); ``inf``: a holonomic intruder (no turn
        constraint, turning radius 0).
    omega_D : float
        Defender's maximum turn rate (rad / time); ``inf``: a holonomic defender.
    capture_radius : float, optional
        The defender's capture radius eps (length): it captures when its distance to the
        intruder reaches eps. ``0 <= eps < rho_A``; the default 0 is the paper's point capture.

    See Also
    --------
    reach.analyze : The analysis of a parameter set under the readings of r_D*.

    Examples
    --------
    >>> from reach.params import GameParams
    >>> p = GameParams.paper()
    >>> p.R_D, p.R_A, p.r_spawn
    (2.0, 0.5333333333333333, 30.0)
    >>> GameParams.paper().replace(nu=0.7).nu
    0.7
    >>> try:
    ...     GameParams.paper().replace(nu=1.2)
    ... except ValueError as e:
    ...     print(e)
    nu must be < 1 (the defender is faster), got 1.2
    """

    r_T: float
    rho_T: float
    rho_A: float
    nu: float
    omega_A: float
    omega_D: float
    capture_radius: float = 0.0

    def __post_init__(self) -> None:
        for f in fields(self):
            if f.name in ("omega_A", "omega_D"):
                object.__setattr__(self, f.name, check_turn_rate(f.name, getattr(self, f.name)))
            elif f.name != "capture_radius":
                v = check_positive_finite(f.name, getattr(self, f.name))
                object.__setattr__(self, f.name, v)
        eps = check_nonnegative_finite("capture_radius", self.capture_radius)
        object.__setattr__(self, "capture_radius", eps)
        if not self.nu < 1.0:
            raise ValueError(f"nu must be < 1 (the defender is faster), got {self.nu}")
        if not self.rho_A < self.rho_T:
            raise ValueError(
                f"rho_A must be < rho_T, got rho_A={self.rho_A} >= rho_T={self.rho_T}"
            )
        if not self.capture_radius < self.rho_A:
            raise ValueError(
                f"capture_radius must be < rho_A, got capture_radius={self.capture_radius} "
                f">= rho_A={self.rho_A}"
            )

    @classmethod
    def paper(cls) -> GameParams:
        """The paper's simulation values (Section "Simulation Results")."""
        return cls(r_T=10.0, rho_T=20.0, rho_A=3.0, nu=0.8, omega_A=1.5, omega_D=0.5)

    @classmethod
    def from_mapping(cls, values: dict) -> GameParams:
        """Build from a mapping, starting from the paper's values.

        Unknown keys raise ``ValueError`` naming them.
        """
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise ValueError(
                f"unknown parameter(s) {', '.join(unknown)}; expected a subset of "
                f"{', '.join(sorted(known))}"
            )
        base = asdict(cls.paper())
        base.update(values)
        return cls(**base)

    def replace(self, **changes: float) -> GameParams:
        """A copy with some fields changed (validated again)."""
        return GameParams.from_mapping({**asdict(self), **changes})

    def as_dict(self) -> dict[str, float]:
        return asdict(self)

    @property
    def capture_condition(self) -> str:
        """:func:`capture_condition` of ``capture_radius``: what capture means here."""
        return capture_condition(self.capture_radius)

    @property
    def R_A(self) -> float:
        """Intruder's minimum turning radius nu / omega_A (length; 0 when holonomic)."""
        return self.nu / self.omega_A

    @property
    def R_D(self) -> float:
        """Defender's minimum turning radius 1 / omega_D (length; 0 when holonomic)."""
        return 1.0 / self.omega_D

    @property
    def intruder_model(self) -> str:
        """``holonomic`` when omega_A = inf, else ``dubins`` (:data:`VEHICLE_MODELS`)."""
        return HOLONOMIC if self.omega_A == math.inf else DUBINS

    @property
    def defender_model(self) -> str:
        """``holonomic`` when omega_D = inf, else ``dubins`` (:data:`VEHICLE_MODELS`)."""
        return HOLONOMIC if self.omega_D == math.inf else DUBINS

    @property
    def r_spawn(self) -> float:
        """Radius r_T + rho_T of the TSR boundary circle where intruders appear (length)."""
        return self.r_T + self.rho_T

    @property
    def r_max(self) -> float:
        """Largest engagement radius r_T + rho_T - rho_A (length), the paper's rho_hat_T: the
        intruder senses a defender there as soon as it appears on the TSR boundary circle."""
        return self.r_T + self.rho_T - self.rho_A

    def require_dubins(self, stage: str) -> None:
        """Raise ``ValueError`` naming omega_A or omega_D when that agent is holonomic
        (omega = inf) and ``stage`` (e.g. "the certificates") is built for Dubins agents only.

        Parameters
        ----------
        stage : str
            What refuses a holonomic agent, and why, for the message.
        """
        for name, who in (("omega_A", "intruder"), ("omega_D", "defender")):
            if getattr(self, name) == math.inf:
                raise ValueError(f"{name} must be finite for {stage}, got a holonomic {who} "
                                 f"({name} = inf)")

    def time_to_engagement(self, r: float) -> float:
        """The intruder's time from its appearance to the head-on engagement at radius ``r``,
        (r_max - r) / nu (time; ``r`` the defender's distance from the target centre, length)."""
        return (self.r_max - r) / self.nu
