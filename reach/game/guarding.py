"""Guarding arcs: the arrival angles a defender can meet head-on in time.

theta_G(xi_D) = {phi : tau(xi_D, phi) <= t_A*}, with tau the fixed-heading Dubins time from
xi_D to the engagement pose (r_D* cos phi, r_D* sin phi, heading phi) (paper, Section
"Defender Strategy"). Frame: global, target at the origin; angles in radians.

The fixed-heading Dubins time is discontinuous in the goal, so tau(phi) can jump: interval
ends are found by bisection on the sign of tau - t_A* (which converges to a crossing or to a
jump), never by assuming continuity. A holonomic defender (omega_D = inf) reaches the pose
in the time to its point, |x_D - r_D e(phi)| / v: its arc is one interval about the
defender's bearing, in closed form.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins import kernels as K
from reach.dubins import length_to_pose, wrap_angles
from reach.dubins.jit import compiled
from reach.params import check_positive_finite, check_turn_rate

__all__ = ["GuardingArc", "engagement_time", "guarding_arc", "guarding_arc_unchecked"]

TWO_PI = 2.0 * math.pi


def engagement_time(
    xi_D: ArrayLike, phi: ArrayLike, r_D: float, omega_D: float, speed: float = 1.0
) -> NDArray[np.float64]:
    """tau(xi_D, phi): minimum time to the engagement pose at angle(s) ``phi`` (time).

    The engagement pose at ``phi`` is the point r_D (cos phi, sin phi) with heading phi
    (radially outward); global frame, target at the origin.

    Parameters
    ----------
    xi_D : array_like, shape (..., 3)
        Defender (x, y, heading): lengths, heading in radians from +x counter-clockwise.
    phi : array_like
        Arrival angle(s) of the engagement point (rad).
    r_D : float
        Engagement radius (length).
    omega_D : float
        Defender's turn-rate bound (rad / time); inf: holonomic (the time to the point).
    speed : float
        Defender's speed (1 in the paper).

    Returns
    -------
    ndarray
        Shortest time to each engagement pose (time), broadcast over ``xi_D`` and
        ``phi``.

    See Also
    --------
    reach.game.guarding_arc : The arrival angles met in time.

    Examples
    --------
    >>> from reach.game import engagement_time
    >>> engagement_time((0.0, 0.0, 0.0), [0.0, 1.1], 25.0 / 3.0, 0.5).round(4).tolist()
    [8.3333, 8.8447]
    """
    phi = np.asarray(phi, dtype=float)
    goals = np.stack([r_D * np.cos(phi), r_D * np.sin(phi), phi], axis=-1)
    xi = np.asarray(xi_D, float)
    if omega_D == math.inf:
        return np.hypot(goals[..., 0] - xi[..., 0], goals[..., 1] - xi[..., 1]) / speed
    return length_to_pose(xi, goals, speed / omega_D) / speed


@dataclass(frozen=True, kw_only=True)
class GuardingArc:
    """theta_G as a union of disjoint closed intervals of arrival angle.

    Attributes
    ----------
    xi_D : tuple of float
        Defender configuration (global frame).
    r_D, t_A, omega_D : float
        Engagement radius, the intruder's time to the engagement point, defender turn rate.
    intervals : tuple of (float, float)
        Sorted, disjoint (lo, hi) with lo in [-pi, pi) and lo < hi <= lo + 2 pi; an interval
        may run past pi (it wraps). ``((-pi, pi),)`` is the whole circle.
    tol : float
        Accuracy of the interval ends (rad).
    """

    xi_D: tuple[float, float, float]
    r_D: float
    t_A: float
    omega_D: float
    intervals: tuple[tuple[float, float], ...]
    tol: float

    def __repr__(self) -> str:
        ivs = ", ".join(f"[{lo:.6g}, {hi:.6g}]" for lo, hi in self.intervals[:4])
        more = f" +{len(self.intervals) - 4} more" if len(self.intervals) > 4 else ""
        x, y, p = self.xi_D
        return (f"GuardingArc(xi_D=({x:.6g}, {y:.6g}, {p:.6g}), r_D={self.r_D:.6g}, "
                f"t_A={self.t_A:.6g}, measure={self.measure:.6g}, intervals={ivs or 'none'}"
                f"{more})")

    @property
    def measure(self) -> float:
        """|theta_G| (rad)."""
        return float(sum(hi - lo for lo, hi in self.intervals))

    @property
    def fraction(self) -> float:
        """|theta_G| / (2 pi): the capture probability for a uniform arrival angle."""
        return self.measure / TWO_PI

    @property
    def is_full(self) -> bool:
        return self.measure >= TWO_PI - 2 * self.tol

    def contains(self, phi: ArrayLike) -> NDArray[np.bool_]:
        """Whether each angle lies in the arc (angles taken mod 2 pi)."""
        phi = np.asarray(phi, dtype=float)
        out = np.zeros(phi.shape, dtype=bool)
        for lo, hi in self.intervals:
            out |= np.mod(phi - lo, TWO_PI) <= hi - lo
        return out

    def end_angles(self) -> tuple[tuple[float, float], ...]:
        """The paper's L and U angles of each interval, wrapped to [-pi, pi)."""
        return tuple(
            (lo, float(wrap_angles(hi))) for lo, hi in self.intervals
        )


def guarding_arc(
    xi_D: ArrayLike,
    r_D: float,
    t_A: float,
    omega_D: float,
    speed: float = 1.0,
    n_grid: int = 1440,
    tol: float = 1e-10,
) -> GuardingArc:
    """The guarding arc of a defender at ``xi_D``.

    Parameters
    ----------
    xi_D : array_like, shape (3,)
        Defender (x, y, heading), global frame (target at the origin).
    r_D : float
        Engagement radius r_D* (length), > 0.
    t_A : float
        Time the intruder needs to reach its engagement point (time), >= 0.
    omega_D : float
        Defender's turn-rate bound (rad / time); inf: a holonomic defender (closed form).
    speed : float
        Defender's speed (1 in the paper).
    n_grid : int
        Angles sampled to locate the interval ends; sub-intervals narrower than
        2 pi / n_grid can be missed.
    tol : float
        Bisection tolerance on the ends (rad).

    Returns
    -------
    GuardingArc
        The arrival angles whose engagement pose the defender reaches within t_A, as
        disjoint intervals (rad), and their fraction of the circle.

    See Also
    --------
    reach.game.engagement_time : The time to each engagement pose.
    reach.game.TwoStateChain : The chain p1*, p2* feed.

    Examples
    --------
    >>> from reach.game import guarding_arc
    >>> arc = guarding_arc((0.0, 0.0, 0.0), 25.0 / 3.0, 70.0 / 3.0, 0.5)
    >>> arc.is_full, round(arc.fraction, 4)  # from the centre every arrival can be met
    (True, 1.0)
    """
    xi = tuple(float(v) for v in np.asarray(xi_D, dtype=float))
    if len(xi) != 3 or not all(math.isfinite(v) for v in xi):
        raise ValueError(f"xi_D must be 3 finite numbers, got {xi_D!r}")
    r_D = check_positive_finite("r_D", r_D)
    omega_D = check_turn_rate("omega_D", omega_D)
    if not (math.isfinite(t_A) and t_A >= 0):
        raise ValueError(f"t_A must be finite and >= 0, got {t_A}")
    return guarding_arc_unchecked(xi, r_D, t_A, omega_D, speed, n_grid, tol)


def guarding_arc_unchecked(xi_D: tuple[float, float, float], r_D: float, t_A: float,
                           omega_D: float, speed: float = 1.0, n_grid: int = 1440,
                           tol: float = 1e-10) -> GuardingArc:
    """:func:`guarding_arc` for arguments already checked (the capture point's inner loop).

    Parameters
    ----------
    xi_D : tuple of float
        Defender (x, y, heading), global frame: three finite numbers.
    r_D, t_A, omega_D : float
        Engagement radius (> 0, length), the intruder's time (finite, >= 0) and the
        defender's turn-rate bound (> 0, rad / time; inf: holonomic), as
        :func:`guarding_arc` checks them.
    speed, n_grid, tol
        As :func:`guarding_arc`.

    Returns
    -------
    GuardingArc
        As :func:`guarding_arc`.

    Examples
    --------
    >>> from reach.game.guarding import guarding_arc_unchecked
    >>> arc = guarding_arc_unchecked((0.0, 0.0, 0.0), 25.0 / 3.0, 70.0 / 3.0, 0.5)
    >>> round(arc.measure, 4)  # from the centre every arrival angle is met in time
    6.2832
    """
    xi = (float(xi_D[0]), float(xi_D[1]), float(xi_D[2]))
    if omega_D == math.inf:
        return GuardingArc(xi_D=xi, r_D=r_D, t_A=t_A, omega_D=omega_D, tol=tol,
                           intervals=_holonomic_intervals(xi, r_D, speed * t_A))
    R = speed / omega_D
    step = TWO_PI / n_grid
    grid = _sample_angles(xi, r_D, speed * t_A, R, n_grid)
    args = (xi[0], xi[1], xi[2], R, speed, r_D, t_A)
    tau = _tau_grid(*args[:6], grid)
    inside = tau <= t_A
    nxt_phi = np.roll(grid, -1)
    nxt_phi[-1] += TWO_PI  # the cyclic successor of each sample
    gaps = nxt_phi - grid
    n_iter = int(math.ceil(math.log2(max(step, float(gaps.max())) / tol))) + 1
    dips = _dips(args, grid, nxt_phi, tau, inside, n_iter)
    if inside.all():
        return GuardingArc(xi_D=xi, r_D=r_D, t_A=t_A, omega_D=omega_D,
                           intervals=((-math.pi, math.pi),), tol=tol)
    if not inside.any() and not dips:
        return GuardingArc(xi_D=xi, r_D=r_D, t_A=t_A, omega_D=omega_D, intervals=(), tol=tol)
    # changes between each sample and its successor, refined by bisection
    nxt = np.roll(inside, -1)
    k_up = np.flatnonzero(~inside & nxt)  # entering the arc
    k_dn = np.flatnonzero(inside & ~nxt)  # leaving it
    lo = _bisect(*args, nxt_phi[k_up], grid[k_up], n_iter)  # inside end first
    hi = _bisect(*args, grid[k_dn], nxt_phi[k_dn], n_iter)
    lo = np.concatenate([lo, [a for a, _ in dips]])
    hi = np.concatenate([hi, [b for _, b in dips]])
    # pair each entry with the next exit (cyclically)
    lo = np.sort(lo)
    hi_sorted = np.sort(hi)
    intervals = []
    for a in lo:
        later = hi_sorted[hi_sorted >= a]  # an exit equal to the entry: a single angle
        b = later[0] if later.size else hi_sorted[0] + TWO_PI
        a_w = float(wrap_angles(a))
        intervals.append((a_w, a_w + float(b - a)))
    intervals.sort()
    return GuardingArc(xi_D=xi, r_D=r_D, t_A=t_A, omega_D=omega_D, intervals=tuple(intervals),
                       tol=tol)


def _holonomic_intervals(xi, r_D, reach):
    """The arc of a holonomic defender at ``xi`` that covers ``reach`` (length) in time:
    |x_D - r_D e(phi)| <= reach, i.e. cos(phi - angle(x_D)) >= c (law of cosines)."""
    d0 = math.hypot(xi[0], xi[1])
    if d0 == 0.0:
        return ((-math.pi, math.pi),) if r_D <= reach else ()
    c = (d0 * d0 + r_D * r_D - reach * reach) / (2.0 * d0 * r_D)
    if c <= -1.0:
        return ((-math.pi, math.pi),)
    if c > 1.0:
        return ()
    half = math.acos(c)
    lo = float(wrap_angles(math.atan2(xi[1], xi[0]) - half))
    return ((lo, lo + 2.0 * half),)


@compiled
def _tau(x0, y0, psi0, R, v, r_D, phi):
    """tau(xi_D, phi) (scalar, time)."""
    return K.pose_length(x0, y0, psi0, R, r_D * math.cos(phi), r_D * math.sin(phi), phi) / v


@compiled
def _tau_grid(x0, y0, psi0, R, v, r_D, phis):
    out = np.empty(phis.shape[0])
    for i in range(phis.shape[0]):
        out[i] = _tau(x0, y0, psi0, R, v, r_D, phis[i])
    return out


@compiled
def _golden_min(x0, y0, psi0, R, v, r_D, a, b, n_iter):
    """(argmin, min) of tau on [a, b] by golden-section search."""
    g = 0.5 * (math.sqrt(5.0) - 1.0)
    c = b - g * (b - a)
    d = a + g * (b - a)
    fc = _tau(x0, y0, psi0, R, v, r_D, c)
    fd = _tau(x0, y0, psi0, R, v, r_D, d)
    for _ in range(n_iter):
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = _tau(x0, y0, psi0, R, v, r_D, c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = _tau(x0, y0, psi0, R, v, r_D, d)
    return (c, fc) if fc < fd else (d, fd)


NEAR_RADII = 2.0  # engagement points closer than this many turning radii are sampled finely
NEAR_REFINE = 16  # fine samples per grid step there
MAX_EXTRA = 20  # at most this many times n_grid extra samples


def _sample_angles(xi, r_D, reach, R, n_grid):
    """Sorted arrival angles in [-pi, pi): the uniform grid plus a fine grid where the
    engagement point is within min(reach, NEAR_RADII R) of the defender.

    Close to the defender the pose time tau(phi) has wells narrower than the grid (a short,
    almost straight path exists only for a narrow range of phi; elsewhere a loop is
    needed), so that range is sampled NEAR_REFINE times more densely.
    """
    step = TWO_PI / n_grid
    grid = -math.pi + step * np.arange(n_grid)
    d0 = math.hypot(xi[0], xi[1])
    near = min(reach, NEAR_RADII * R)
    # |x_D - r_D e(phi)| <= near  <=>  cos(phi - angle(x_D)) >= (d0^2 + r_D^2 - near^2)/(2 d0 r_D)
    if d0 == 0.0:
        if abs(r_D) > near:
            return grid
        fine = grid
    else:
        c = (d0 * d0 + r_D * r_D - near * near) / (2.0 * d0 * r_D)
        if c > 1.0:
            return grid
        half = math.pi if c <= -1.0 else math.acos(c)
        centre = math.atan2(xi[1], xi[0])
        n_fine = min(int(math.ceil(2 * half / step)) * NEAR_REFINE, MAX_EXTRA * n_grid)
        fine = centre + np.linspace(-half, half, n_fine + 1)
    fine = wrap_angles(fine)
    return np.unique(np.concatenate([grid, fine]))


def _dips(args, grid, nxt_phi, tau, inside, n_iter):
    """Smooth wells narrower than the sampling: at each local minimum of tau between two
    outside samples that lies within the local variation of tau above t_A, minimize tau;
    a minimum <= t_A is an arc, whose ends are found by bisection. Returns [(lo, hi)]."""
    t_A = args[6]
    prev, nxt = np.roll(tau, 1), np.roll(tau, -1)
    var = np.maximum(np.abs(prev - tau), np.abs(nxt - tau))
    cand = np.flatnonzero(~inside & ~np.roll(inside, 1) & ~np.roll(inside, -1)
                          & (tau <= prev) & (tau <= nxt) & (tau - t_A < var))
    # cyclic predecessor of each sample
    prev_phi = np.where(np.arange(len(grid)) == 0, np.roll(grid, 1) - TWO_PI, np.roll(grid, 1))
    out = []
    for k in cand:
        a, b = float(prev_phi[k]), float(nxt_phi[k])
        phi, val = _golden_min(*args[:6], a, b, 80)
        if val <= t_A:
            lo = _bisect(*args, np.array([phi]), np.array([a]), n_iter)[0]
            hi = _bisect(*args, np.array([phi]), np.array([b]), n_iter)[0]
            out.append((float(lo), float(hi)))
    return out


@compiled
def _ok(x0, y0, psi0, R, v, r_D, t_A, phi):
    """tau(xi_D, phi) <= t_A (scalar)."""
    return _tau(x0, y0, psi0, R, v, r_D, phi) <= t_A


@compiled
def _bisect(x0, y0, psi0, R, v, r_D, t_A, inside_end, outside_end, n_iter):
    """Bisection between angles where tau <= t_A holds (first) and where it does not."""
    a = inside_end.copy()
    b = outside_end.copy()
    for k in range(a.shape[0]):
        for _ in range(n_iter):
            m = 0.5 * (a[k] + b[k])
            if _ok(x0, y0, psi0, R, v, r_D, t_A, m):
                a[k] = m
            else:
                b[k] = m
    return a
