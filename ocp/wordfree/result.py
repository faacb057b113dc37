"""Results of the word-free search: one IPOPT attempt, and the best converged path.

Global frame and the caller's units (lengths; time = length / speed; rad).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

__all__ = ["WordFreeAttempt", "WordFreeResult"]


@dataclass(frozen=True, kw_only=True)
class WordFreeAttempt:
    """One IPOPT solve of the multi-start.

    Attributes
    ----------
    label : str
        ``"<level>:<start>"``. Level ``coarse`` means the search mesh and ``fine`` the
        result's mesh. The start is ``straight``, ``straight_slack``, ``left_loop``,
        ``right_loop``, ``curve_<j>`` or ``profile_<j>``; for a disk also ``straight@<j>``,
        ``left_loop@<j>`` and ``right_loop@<j>``, aimed at its j-th rim point. A fine
        attempt keeps the name of the coarse start it refines, with ``+polish`` appended
        for the re-solve of ``polish`` (:mod:`ocp.wordfree.search`).
    success : bool
        IPOPT returned ``Solve_Succeeded`` and the replayed path meets the target within
        :data:`~ocp.wordfree.TERMINAL_TOL`.
    status : str
        IPOPT's return status, or ``"terminal_miss"`` when IPOPT succeeded but the replay
        missed the target.
    time : float
        Time of the converged path (time unit); NaN unless ``success``.
    iterations : int
        IPOPT iterations, including a feasibility phase if there was one.
    n_intervals : int
        Mesh intervals of this solve.
    terminal_error : float
        Miss of the replayed path (length unit; see :data:`~ocp.wordfree.TERMINAL_TOL`).
    wall_time : float
        Seconds spent.
    """

    label: str
    success: bool
    status: str
    time: float
    iterations: int
    n_intervals: int
    terminal_error: float
    wall_time: float


@dataclass(frozen=True, kw_only=True, repr=False)
class WordFreeResult:
    """The best converged path of a word-free minimum-time solve.

    Global frame and the caller's units (lengths; time = length / speed; rad). A failed
    solve has ``success`` False, NaN ``time``, ``length`` and ``heading_final``, and empty
    ``controls`` and ``states``; ``status`` and ``message`` say why.

    Attributes
    ----------
    kind : {"point", "pose", "disk"}
    start : tuple of float
        Start configuration (x, y, heading).
    target : tuple of float
        Target point (x, y), pose (x, y, heading) or disk (x, y, eps).
    radius, speed : float
        Turning radius R (length) and speed v (length / time).
    time : float
        Time of the best path, ``length / speed``.
    length : float
        Its length L.
    heading_final : float
        Heading on arrival, wrapped to [-pi, pi).
    success : bool
    status : str
        ``"ok"``, ``"no_start_converged"`` or ``"time_bound_below_distance"``.
    message : str
        Summary (on failure, the status of every attempt).
    n_intervals : int
        Mesh intervals N of the path.
    starts_tried, starts_converged : int
        Attempts (coarse starts and fine refinements), and how many converged.
    best_start : str
        Start whose refinement won ("" on failure).
    controls : ndarray, shape (N,)
        Curvature of each interval in units of 1 / R, in [-1, 1] (see :attr:`turn_rates`).
    states : ndarray, shape (N + 1, 3)
        (x, y, heading) at the interval ends of the exactly replayed path; heading
        unwrapped.
    terminal_error : float
        Miss of the replayed path at the target (length; for a pose, plus R times the chord
        of the heading miss).
    wall_time : float
        Seconds for the whole multi-start.
    attempts : tuple of WordFreeAttempt
        Every solve, in the order run.
    """

    kind: str
    start: tuple[float, float, float]
    target: tuple[float, ...]
    radius: float
    speed: float
    time: float
    length: float
    heading_final: float
    success: bool
    status: str
    message: str
    n_intervals: int
    starts_tried: int
    starts_converged: int
    best_start: str
    controls: NDArray[np.float64] = field(compare=False)
    states: NDArray[np.float64] = field(compare=False)
    terminal_error: float = math.nan
    wall_time: float = 0.0
    attempts: tuple[WordFreeAttempt, ...] = ()

    def __repr__(self) -> str:
        head = (f"WordFreeResult({self.kind} {self.start} -> {self.target}, R={self.radius:g}, "
                f"v={self.speed:g}, N={self.n_intervals})")
        if not self.success:
            return f"{head}\n  FAILED {self.status}: {self.message}"
        return (f"{head}\n  time={self.time:.12g} length={self.length:.12g} "
                f"heading_final={self.heading_final:.6f} miss={self.terminal_error:.1e}\n"
                f"  best={self.best_start!r}, {self.starts_converged}/{self.starts_tried} "
                f"attempts converged, {self.wall_time:.3f} s")

    @property
    def turn_rates(self) -> NDArray[np.float64]:
        """Turn rate of each interval (rad / time unit): ``controls * speed / radius``."""
        return self.controls * (self.speed / self.radius)

    def path_points(self, n: int = 200) -> NDArray[np.float64]:
        """``n`` configurations (x, y, heading) equally spaced in arc length along the exact
        path, start and end included; shape (n, 3), global frame (empty on failure)."""
        if not self.success:
            return np.empty((0, 3))
        N, L, R = self.n_intervals, self.length, self.radius
        s = np.linspace(0.0, L, int(n))
        j = np.minimum((s / (L / N)).astype(int), N - 1)
        ds = s - j * (L / N)
        a = self.controls[j] * ds / R
        mid = self.states[j, 2] + 0.5 * a
        chord = ds * np.sinc(0.5 * a / np.pi)
        return np.column_stack([self.states[j, 0] + chord * np.cos(mid),
                                self.states[j, 1] + chord * np.sin(mid),
                                self.states[j, 2] + a])
