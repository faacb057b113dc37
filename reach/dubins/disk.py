"""The minimum time for a Dubins vehicle to come within a capture radius eps of a point.

Frame: global; a configuration is (x, y, heading), heading in radians from +x,
counter-clockwise positive; lengths in the paper's units, ``radius`` the turning radius R.
Internally the start's frame in radii (start at the origin heading +x, e = eps / R).

t_eps(P) = min { T : |x(T) - P| <= eps } over Dubins paths. Facts used (proofs):

1. *Start in the closed disk*: t_eps = 0.
2. *Otherwise an optimal path ends on the circle |q - P| = eps*, and
   t_eps(P) = min over phi of t_point(P + eps (cos phi, sin phi)): a path that reaches the
   closed disk from outside crosses its boundary first (continuity), so the minimum over the
   disk of the free-heading time t_point is attained on the circle, and a shortest path to
   that boundary point reaches the disk no earlier.
3. *Far from the turning circles it is the centre's time less eps.* If the closed eps-disk
   misses both closed turning disks (|P - c_L| > R + eps and |P - c_R| > R + eps), every q on
   the circle lies outside both, where the shortest free-heading path is CS (Bui, Soueres,
   Boissonnat & Laumond 1994) and t_point = min(LS, RS) is continuous; LS and RS are smooth
   in q away from the forward heading ray, with gradient the unit arrival heading, and on
   that ray both one-sided gradients are the start heading, so t_point is C^1 there. A
   minimizer on the circle is thus a minimizer of one smooth word (at a kink of the min, of
   both), whose gradient, the arrival heading, is normal to the circle: the path arrives
   heading at P or away from it. Away is not first contact (the straight was inside the
   disk just before). So the optimal path is LS(P) or RS(P) truncated by eps (both have a
   straight sqrt(d^2 - R^2) >= eps there): t_eps(P) = t_point(P) - eps / v.
4. *Near the turning circles* (the rest): the minimizer is of one of three kinds. (a) CS
   arriving heading at P (the transversality of 3): LS(P) or RS(P) truncated by eps, where
   its straight is >= eps; (b) a single arc entering the disk (the first crossing of the
   start's turning circle with the eps-circle, in closed form); (c) an arc-ending CC path:
   a local minimum of t_point over the circle, found by sampling ``SAMPLES`` angles phi and
   refining every discrete local minimum by golden-section search in its bracket (t_point
   jumps across the turning circles, so the bracket is refined, never assumed smooth). Every
   candidate is the length of a path that reaches the disk, so the minimum of the candidates
   is an upper bound that the brute-force tests (tests/reach/test_disk.py) hold equal to a
   fine phi grid and to the OCP with a terminal disk constraint. Measured: with as few as 8
   samples the result was never above a 20,000-angle brute force on 1,305 points near the
   circles (eps from 0.02 to 1.5 radii); ``SAMPLES`` = 32 keeps a factor 4 of margin.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins import kernels as K
from reach.dubins.angles import wrap_angles
from reach.dubins.jit import compiled
from reach.dubins.shortest import solve_to_point
from reach.params import check_nonnegative_finite, check_positive_finite

__all__ = ["DiskSolution", "DiskTimeField", "disk_length", "solve_to_disk"]

SAMPLES = 32  #: phi samples on the eps-circle for a point near the turning circles (see below)
GOLDEN_STEPS = 40  #: golden-section steps per bracket (width 2 * 2 pi / SAMPLES * 0.618^40)
CHUNK = 2048  #: near points sampled at once (memory: CHUNK * SAMPLES evaluations)
_GR = (math.sqrt(5.0) - 1.0) / 2.0


@compiled
def disk_length(x0: float, y0: float, psi0: float, radius: float, eps: float, px: float,
                py: float) -> tuple[float, float]:
    """Compiled scalar twin of :func:`solve_to_disk` (the same facts and candidates), for
    :meth:`DiskTimeField.at_point` and the kernels of :mod:`reach.certify.lattice`.

    Parameters
    ----------
    x0, y0, psi0 : float
        Start configuration (lengths, rad), global frame.
    radius : float
        Turning radius R (length), > 0 (not checked: a kernel).
    eps : float
        Capture radius (length), >= 0.
    px, py : float
        Disk centre, global frame.

    Returns
    -------
    tuple of float
        (length until within eps, arrival heading in [-pi, pi)).
    """
    lx, ly = K.to_local(x0, y0, psi0, px, py, radius)
    e = eps / radius
    if lx * lx + ly * ly <= e * e:
        return 0.0, K.wrap_pi(K.reduced(psi0))
    L0, _, _, _, h0 = K.point_word(lx, ly)
    if min(lx * lx + (ly - 1.0) ** 2, lx * lx + (ly + 1.0) ** 2) > (1.0 + e) ** 2:
        return (L0 - e) * radius, K.wrap_pi(h0 + K.reduced(psi0))
    best, bh = math.inf, 0.0
    for sg in (1.0, -1.0):  # the left circle, and the right one by the mirror y -> -y
        y = sg * ly
        La, _, sa, ha = K.ls(lx, y)  # (a) LS truncated by e
        if sa >= e and La - e < best:
            best, bh = La - e, sg * ha
        qy = y - 1.0  # (b) the first entry of the arc into the disk
        rho = math.sqrt(lx * lx + qy * qy)
        if rho > 0.0:
            k = (1.0 + rho * rho - e * e) / (2.0 * rho)
            if k <= 1.0:
                th = K.mod2pi(0.5 * math.pi + math.atan2(qy, lx) - math.acos(max(k, -1.0)))
                if th < best:
                    best, bh = th, sg * th
    f = np.empty(SAMPLES)  # (c) sampled, each discrete local minimum refined
    dphi = 2.0 * math.pi / SAMPLES
    for i in range(SAMPLES):
        f[i] = K.point_word(lx + e * math.cos(i * dphi), ly + e * math.sin(i * dphi))[0]
    ib = -1
    for i in range(SAMPLES):
        if f[i] < best:
            best, ib = f[i], i
    tb = ib * dphi
    for i in range(SAMPLES):
        lo, hi = f[(i - 1) % SAMPLES], f[(i + 1) % SAMPLES]
        if not (f[i] <= lo and f[i] < hi and f[i] < math.inf):
            continue
        a, b = (i - 1) * dphi, (i + 1) * dphi
        c, d = b - _GR * (b - a), a + _GR * (b - a)
        fc = K.point_word(lx + e * math.cos(c), ly + e * math.sin(c))[0]
        fd = K.point_word(lx + e * math.cos(d), ly + e * math.sin(d))[0]
        for _ in range(GOLDEN_STEPS):
            if fc < fd:
                b, d, fd = d, c, fc
                c = b - _GR * (b - a)
                fc = K.point_word(lx + e * math.cos(c), ly + e * math.sin(c))[0]
            else:
                a, c, fc = c, d, fd
                d = a + _GR * (b - a)
                fd = K.point_word(lx + e * math.cos(d), ly + e * math.sin(d))[0]
        if fc < best:
            best, ib, tb = fc, i, c
        if fd < best:
            best, ib, tb = fd, i, d
    if ib >= 0:  # a sampled point won: its heading
        bh = K.point_word(lx + e * math.cos(tb), ly + e * math.sin(tb))[4]
    return best * radius, K.wrap_pi(bh + K.reduced(psi0))


@dataclass(frozen=True)
class DiskSolution:
    """Shortest paths into eps-disks, batched: lengths, arrival headings, arrival points.

    Attributes
    ----------
    length : ndarray, shape (...)
        Minimum length until the distance to the centre is eps (length units).
    heading : ndarray, shape (...)
        Heading on arrival at the disk, global frame, [-pi, pi).
    hit : ndarray, shape (..., 2)
        Position on arrival, global frame: on the circle |q - P| = eps (or the start).
    """

    length: NDArray[np.float64]
    heading: NDArray[np.float64]
    hit: NDArray[np.float64]


def _point_len(q):
    """Shortest free-heading lengths from the origin heading +x, unit radius, to q (n, 2)."""
    return solve_to_point(np.zeros(3), q, 1.0).length


def _left_candidates(x, y, e):
    """Kinds (a) and (b) for the left circle (0, 1), local frame in radii: (length, heading,
    hit x, hit y), inf where the kind does not apply."""
    n = len(x)
    L, H, qx, qy = np.full(n, np.inf), np.zeros(n), np.zeros(n), np.zeros(n)
    # (a) LS(P) truncated by e (kernels.ls, in numpy)
    r2 = x * x + y * (y - 2.0)
    s = np.sqrt(np.maximum(r2, 0.0))
    h = np.arctan2((y - 1.0) * s + x, x * s - (y - 1.0))
    ok = (r2 >= 0.0) & (s >= e)
    La = np.mod(h, 2 * np.pi) + s - e
    L = np.where(ok, La, L)
    H = np.where(ok, h, H)
    qx = np.where(ok, x - e * np.cos(h), qx)
    qy = np.where(ok, y - e * np.sin(h), qy)
    # (b) the left arc's first entry into the disk: the arc point at theta is
    # (sin theta, 1 - cos theta); its distance to P is <= e where cos(theta - pi/2 - a) >= k
    px, py = x, y - 1.0
    rho = np.hypot(px, py)
    with np.errstate(divide="ignore", invalid="ignore"):
        k = (1.0 + rho * rho - e * e) / (2.0 * rho)
    hits = (rho > 0) & (k <= 1.0)
    th = np.mod(0.5 * np.pi + np.arctan2(py, px) - np.arccos(np.clip(k, -1.0, 1.0)), 2 * np.pi)
    better = hits & (th < L)
    L = np.where(better, th, L)
    H = np.where(better, th, H)
    qx = np.where(better, np.sin(th), qx)
    qy = np.where(better, 1.0 - np.cos(th), qy)
    return L, H, qx, qy


def _sampled(x, y, e):
    """Kind (c): the minimum over the circle by sampling and golden-section refinement.
    Returns (length, phi) of the best point found, local frame in radii."""
    n = len(x)
    phi = 2 * np.pi * np.arange(SAMPLES) / SAMPLES
    q = np.stack([x[:, None] + e * np.cos(phi), y[:, None] + e * np.sin(phi)], axis=-1)
    f = _point_len(q.reshape(-1, 2)).reshape(n, SAMPLES)
    best_i = np.argmin(f, axis=1)
    best_f, best_phi = f[np.arange(n), best_i], phi[best_i]
    lo, hi = np.roll(f, 1, axis=1), np.roll(f, -1, axis=1)
    row, col = np.nonzero((f <= lo) & (f < hi) & np.isfinite(f))
    dphi = 2 * np.pi / SAMPLES
    a, b = phi[col] - dphi, phi[col] + dphi
    X, Y = x[row], y[row]

    def g(t):
        return _point_len(np.stack([X + e * np.cos(t), Y + e * np.sin(t)], axis=-1))

    c, d = b - _GR * (b - a), a + _GR * (b - a)
    fc, fd = g(c), g(d)
    for _ in range(GOLDEN_STEPS):
        left = fc < fd  # the minimum is in [a, d]
        a, b = np.where(left, a, c), np.where(left, d, b)
        c_new, d_new = np.where(left, b - _GR * (b - a), d), np.where(left, c, a + _GR * (b - a))
        new = np.where(left, c_new, d_new)
        fnew = g(new)
        fc, fd = np.where(left, fnew, fd), np.where(left, fc, fnew)
        c, d = c_new, d_new
    rows, ts, fs = np.concatenate([row, row]), np.concatenate([c, d]), np.concatenate([fc, fd])
    order = np.lexsort((fs, rows))  # by row, then value: the first of each row is its best
    first = order[np.unique(rows[order], return_index=True)[1]]
    r = rows[first]
    m = fs[first] < best_f[r]
    best_f[r[m]], best_phi[r[m]] = fs[first][m], ts[first][m]
    return best_f, best_phi


def solve_to_disk(start: ArrayLike, point: ArrayLike, radius: float, eps: float) -> DiskSolution:
    """Shortest Dubins paths into the closed disks of radius ``eps`` about ``point``.

    Parameters
    ----------
    start : array_like, shape (..., 3)
        Start configurations (x, y, heading), global frame.
    point : array_like, shape (..., 2)
        Disk centres, global frame; broadcast against ``start``.
    radius : float
        Minimum turning radius R (length), > 0.
    eps : float
        Capture radius (length), >= 0.

    Returns
    -------
    DiskSolution
        Lengths (0 where the start is in the disk), arrival headings and arrival points.
    """
    R = check_positive_finite("radius", radius)
    e = check_nonnegative_finite("eps", eps) / R
    s = np.asarray(start, float)
    p = np.asarray(point, float)
    if s.ndim == 0 or s.shape[-1] != 3 or p.ndim == 0 or p.shape[-1] != 2 or not (
            np.all(np.isfinite(s)) and np.all(np.isfinite(p))):
        raise ValueError(f"start must be finite (..., 3), point (..., 2): {s.shape}, {p.shape}")
    shape = np.broadcast_shapes(s.shape[:-1], p.shape[:-1])
    s = np.broadcast_to(s, shape + (3,)).reshape(-1, 3)
    p = np.broadcast_to(p, shape + (2,)).reshape(-1, 2)
    cs, sn = np.cos(s[:, 2]), np.sin(s[:, 2])
    dx, dy = p[:, 0] - s[:, 0], p[:, 1] - s[:, 1]
    x, y = (cs * dx + sn * dy) / R, (-sn * dx + cs * dy) / R
    base = solve_to_point(np.zeros(3), np.stack([x, y], axis=-1), 1.0)
    L, H = base.length - e, base.heading.copy()
    qx, qy = x - e * np.cos(H), y - e * np.sin(H)
    inside = x * x + y * y <= e * e
    near = ~inside & ((x * x + (y - 1.0) ** 2 <= (1.0 + e) ** 2)
                      | (x * x + (y + 1.0) ** 2 <= (1.0 + e) ** 2))
    for idx in np.array_split(np.flatnonzero(near), max(1, -(-int(near.sum()) // CHUNK))):
        if len(idx) == 0:
            continue  # no near point at all
        X, Y = x[idx], y[idx]
        La, Ha, ax, ay = _left_candidates(X, Y, e)
        Lb, Hb, bx, by = _left_candidates(X, -Y, e)  # the right circle, by the mirror y -> -y
        Hb, by = -Hb, -by
        Lc, phi = _sampled(X, Y, e)
        cx, cy = X + e * np.cos(phi), Y + e * np.sin(phi)
        Hc = solve_to_point(np.zeros(3), np.stack([cx, cy], axis=-1), 1.0).heading
        stack, pick = np.stack([La, Lb, Lc]), np.arange(len(idx))
        k = np.argmin(stack, axis=0)
        L[idx] = stack[k, pick]
        H[idx] = np.stack([Ha, Hb, Hc])[k, pick]
        qx[idx] = np.stack([ax, bx, cx])[k, pick]
        qy[idx] = np.stack([ay, by, cy])[k, pick]
    L[inside], H[inside], qx[inside], qy[inside] = 0.0, 0.0, 0.0, 0.0
    hit = np.stack([s[:, 0] + R * (cs * qx - sn * qy), s[:, 1] + R * (sn * qx + cs * qy)], -1)
    return DiskSolution((L * R).reshape(shape), wrap_angles(H + s[:, 2]).reshape(shape),
                        hit.reshape(shape + (2,)))


@dataclass(frozen=True)
class DiskTimeField:
    """Time field of capture within ``capture_radius``: start + points -> the minimum times
    to come within eps of each point (heading free) and the arrival headings.

    It has the call shape of :class:`reach.dubins.DubinsTimeField` (``__call__``,
    ``at_point``); at eps = 0 it is the free-heading time (the game uses
    :class:`~reach.dubins.DubinsTimeField` itself there). A pose has no capture-disk time:
    :meth:`to_pose` raises.

    Parameters
    ----------
    speed : float
        Constant forward speed (length / time), > 0.
    turn_rate : float
        Turn-rate bound (rad / time), > 0.
    capture_radius : float
        eps (length), >= 0.
    """

    speed: float
    turn_rate: float
    capture_radius: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "speed", check_positive_finite("speed", self.speed))
        object.__setattr__(self, "turn_rate", check_positive_finite("turn_rate", self.turn_rate))
        eps = check_nonnegative_finite("capture_radius", self.capture_radius)
        object.__setattr__(self, "capture_radius", eps)

    @property
    def radius(self) -> float:
        """Minimum turning radius speed / turn_rate (length)."""
        return self.speed / self.turn_rate

    def solve(self, start: ArrayLike, points: ArrayLike) -> DiskSolution:
        """The shortest paths into the disks (lengths, headings, arrival points)."""
        return solve_to_disk(start, points, self.radius, self.capture_radius)

    def __call__(
        self, start: ArrayLike, points: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Minimum times to within eps of ``points`` (..., 2) and arrival headings, global."""
        sol = self.solve(start, points)
        return sol.length / self.speed, sol.heading

    def at_point(
        self, start: tuple[float, float, float], x: float, y: float
    ) -> tuple[float, float]:
        """(time, arrival heading) to within eps of the one point (x, y) (compiled)."""
        L, h = disk_length(float(start[0]), float(start[1]), float(start[2]), self.radius,
                           self.capture_radius, float(x), float(y))
        return L / self.speed, h

    def arrival_states(self, start: ArrayLike, points: ArrayLike) -> NDArray[np.float64]:
        """(x, y, heading) where the shortest path from ``start`` enters the eps-disk about
        each of ``points`` (..., 2) (``DiskSolution.hit``, heading): (..., 3)."""
        sol = self.solve(start, np.asarray(points, float))
        return np.concatenate([sol.hit, sol.heading[..., None]], axis=-1)

    def to_pose(self, start: ArrayLike, goals: ArrayLike) -> NDArray[np.float64]:
        """Not defined for a capture disk: raises ``TypeError``."""
        raise TypeError("a capture-disk time field has no time to a pose")
