"""Result values of the minimum-time solves (frozen dataclasses, global frame, physical units)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .mesh import Mesh

__all__ = ["OCPResult", "SeedAttempt"]


@dataclass(frozen=True, kw_only=True)
class SeedAttempt:
    """One start of the multi-start.

    Attributes
    ----------
    label : str
        Seed name: a word label from :mod:`ocp.words` (e.g. ``"LS"``, ``"LR+"``) or
        ``"generic"`` (straight-line guess, no word).
    success : bool
        IPOPT converged (``Solve_Succeeded``) and the replayed trajectory reaches the target.
    status : str
        IPOPT return status of the last stage run for this seed.
    time : float
        Minimum time found (time units); NaN unless ``success``.
    iterations : int
        IPOPT iterations over all stages of this seed.
    wall_time : float
        Seconds spent on this seed.
    """

    label: str
    success: bool
    status: str
    time: float
    iterations: int
    wall_time: float


@dataclass(frozen=True, kw_only=True)
class OCPResult:
    """Minimum-time solution to a point or pose, the best converged seed of a multi-start.

    All quantities are in the global frame and physical units (lengths, time units, rad).
    A failed solve has ``success`` False, ``time`` and ``final_heading`` NaN and empty
    trajectory arrays; its ``status``/``message`` say why.

    Attributes
    ----------
    kind : {"point", "pose", "disk"}
    start : tuple of float
        Start configuration (x, y, heading).
    target : tuple of float
        Target point (x, y), pose (x, y, heading) or disk (x, y, eps).
    speed, turn_rate : float
        Vehicle speed (length / time) and turn-rate bound (rad / time).
    mesh : Mesh
        Collocation mesh of every phase.
    success : bool
    status : str
        ``"ok"`` or the reason of failure (e.g. ``"no_seed_converged"``).
    message : str
        Human-readable summary (the statuses of the seeds on failure).
    time : float
        Minimum time (time units).
    final_heading : float
        Heading on arrival, wrapped to [-pi, pi).
    t : ndarray, shape (n,)
        Times of the state points (interval ends and collocation points, all phases).
    states : ndarray, shape (n, 3)
        (x, y, heading) at ``t``; heading unwrapped.
    control_t : ndarray, shape (m,)
        Start times of the control intervals.
    controls : ndarray, shape (m,)
        Turn rate (rad / time) on each interval, in [-turn_rate, turn_rate].
    phase_durations : ndarray, shape (P,)
        Duration of each phase (time units).
    iterations : int
        IPOPT iterations of the winning seed.
    wall_time : float
        Seconds for the whole multi-start.
    seed : str
        Label of the winning seed ("" on failure).
    attempts : tuple of SeedAttempt
        Every seed tried, in order.
    endpoint_error : float
        Distance (length) between the target and the end of the trajectory obtained by
        integrating the piecewise-constant control exactly; for a pose, plus R times the
        heading miss. Bounds the collocation error.
    """

    kind: str
    start: tuple[float, float, float]
    target: tuple[float, ...]
    speed: float
    turn_rate: float
    mesh: Mesh
    success: bool
    status: str
    message: str
    time: float
    final_heading: float
    t: NDArray[np.float64]
    states: NDArray[np.float64]
    control_t: NDArray[np.float64]
    controls: NDArray[np.float64]
    phase_durations: NDArray[np.float64]
    iterations: int
    wall_time: float
    seed: str
    attempts: tuple[SeedAttempt, ...]
    endpoint_error: float

    @property
    def radius(self) -> float:
        """Turning radius speed / turn_rate (length)."""
        return self.speed / self.turn_rate

    @property
    def seed_wall_times(self) -> tuple[float, ...]:
        """Seconds per seed, in the order of ``attempts``."""
        return tuple(a.wall_time for a in self.attempts)
