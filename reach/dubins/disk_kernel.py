"""The exact shortest Dubins path into a closed disk: one compiled kernel and its batch.

:func:`disk_solve` is the kernel (its length and heading, :func:`disk_length`, is the
capture-disk time of the certificate kernels); :func:`disk_rows` runs it over rows, with
the far rows' point times from the vectorized loop of :mod:`reach.dubins.batches`.

Frame: the kernels take and return the global frame (a configuration is (x, y, heading),
heading in radians from +x, counter-clockwise positive; lengths in the paper's units, the
turning radius R). The construction works in the start's frame in radii: start at the
origin heading +x, R = 1, e = eps / R, the left turning circle's centre c1 = (0, 1); the
candidates that turn right first are those that turn left first mirrored by y -> -y.

T(P) = min { T : |x(T) - P| <= e } over paths x of unit speed and curvature at most 1.

Proof that T(P) is the minimum of the candidates below. Each candidate is the length of
a path that reaches the closed disk, so each is >= T(P); the optimum is among them, so
their minimum is T(P).

0. *The start in the closed disk*: T = 0. Otherwise an optimal path exists (the paths of
   length <= T form a compact set) and ends at its first contact q, |q - P| = e. It is a
   shortest free-heading path to q (a shorter one would reach the disk sooner), so it is
   C, CS or CC, S being CS with no arc (Bui, Soueres, Boissonnat & Laumond 1994).
1. *Transversality.* Pontryagin's principle with the disk as terminal set and the heading
   free: the costate (p_x, p_y) is constant and normal to the disk at q, so parallel to
   q - P, and p_theta(T) = 0. It is not 0 (p_theta would then be constant, so 0, and the
   Hamiltonian, p_0, too: every multiplier 0). As p_theta' = p_x sin theta - p_y cos theta
   = d/dt (p_x y - p_y x), p_theta(t) = cross(p, x(t) - q): a straight (singular, p_theta
   = 0 all along) and every switch between arcs (a zero of p_theta) lie on the line
   through q and P.
2. *The candidates.*
   (a) CS: by 1 the straight lies on the line through P; it arrives at q heading towards
   P (heading away, it was in the disk before q). Extended by e it is the CS path to P
   (LS(P), :func:`reach.dubins.kernels.ls`, or RS(P)), whose straight is then >= e: the
   candidate is that path less e, where its straight is >= e.
   (b) C: the first entry of the start's left (right) circle into the disk
   (:func:`arc_entry`).
   (c) CC, left then right: turn left by alpha to w = (sin a, 1 - cos a), then right on the
   circle about c2 = 2 w - c1 until its first entry into the disk, a length h(alpha). By 1,
   w lies on the line through q and P, and q, on the circle about c2 like w, is the
   line's second point on it. With n = w - c1 = c2 - w = (sin a, -cos a), Q = P - c1 and
   mu = Q.n / |Q|: |P - w|^2 = D^2 = |Q|^2 + 1 - 2 |Q| mu and q - P = (2 (Q.n - 1) / D - D)
   times the line's direction, so |q - P| = e reads (|Q|^2 + 3 - 4 |Q| mu)^2 = e^2 D^2,
   that is, with z = 4 |Q| mu - |Q|^2 - 3, 2 z^2 + e^2 z - e^2 (|Q|^2 - 1) = 0: two roots
   z, mu = (z + |Q|^2 + 3) / (4 |Q|), and alpha = pi / 2 + angle(Q) -+ arccos(mu): four
   alphas in closed form (where |Q| = 0, D = 1 and |q - P| = 3 for every alpha, so no
   alpha for a start outside the disk; the division gives an alpha that is merely one
   more real path). h(alpha) is the length of a real path for every alpha, so mu is
   clipped to [-1, 1] and the discriminant to >= 0 (an extra alpha adds one more upper
   bound, never a wrong one), and an error in alpha lengthens the path by second order:
   where the entry is transversal, h'(alpha) = 0 exactly where (q - P).J(q - c1) =
   (q - P).v_T (Lagrange, v_T the arrival heading, J the rotation by +90 degrees), which
   reduces to cross(q - w, q - P) = 0: the collinear alphas.
   The optimal path is one of these (its arcs are < 2 pi), with that candidate's length.
   (c) is evaluated only where a CC path can be the optimum (:func:`near_path`).
3. *Far from the turning circles* (the closed disk misses both closed turning disks,
   |P - c| > 1 + e for both centres) it is the centre's time less e, t_point(P) - e, the
   fast path: every q on the circle lies outside both turning circles, where the shortest
   free-heading path is CS and t_point = min(LS, RS) is C^1 with gradient the unit
   arrival heading (on the forward ray both one-sided gradients are the start heading);
   a minimizer over the circle arrives normal to it, towards P (away is not a first
   contact), so it is LS(P) or RS(P) truncated by e, both with straights
   sqrt(|P - c|^2 - 1) >= e there.

Tolerance, in words: the length is exact to rounding (``tests/reach/dubins/test_disk_exact.py``
holds it within 1e-12 R of a brute force from above), except where a named tolerance
decides, always towards a shorter path: an arc that passes within :data:`GRAZE_TOL` R of
the disk counts as entering it (a tangency is found despite rounding, and the small disks
of eps -> 0 are met); the words of (a) and of the fast path carry
:mod:`reach.dubins.kernels`' ``CLIP_TOL`` and ``ANGLE_SNAP`` (1e-10); a start that the
angular test of :func:`arc_entry` puts in the disk (within rounding of its boundary) gets
length 0. At e = 0 the kernel is the free-heading point time itself.
"""

from __future__ import annotations

import math

import numpy as np

from reach.dubins import batches as B
from reach.dubins import kernels as K
from reach.dubins.jit import compiled, inlined, vectorized
from reach.dubins.vecmath import acos, atan2, reduced, sin_cos, sincos

GRAZE_TOL = 1e-12
"""Distance (radii) within which an arc that misses the disk counts as touching it."""
MISS = (math.inf, 0.0, 0.0, 0.0)  # (length, heading, hit x, hit y): no such path


@inlined
def arc_entry(cx, cy, sx, sy, turn, px, py, e):
    """The turn angle in [0, 2 pi) at which the unit circle about (cx, cy), followed from its
    point (sx, sy) to the left (``turn`` +1) or to the right (-1), first enters the closed
    disk about (px, py) of radius e: 0 if (sx, sy) is in it, inf if the circle misses it.

    With rho = |P - c| and r = rho - 1, the circle crosses the disk over the angles within
    gamma of the direction of P, cos gamma = (1 + rho^2 - e^2) / (2 rho); in half-angle form,
    tan(gamma / 2)^2 = (e - r)(e + r) / ((2 + r - e)(2 + r + e)), well-conditioned for small
    e (r is computed without cancelling the 1s). Radii, any frame.
    """
    vx, vy = px - cx, py - cy
    d2 = vx * vx + vy * vy
    r = (d2 - 1.0) / (math.sqrt(d2) + 1.0)
    gam = 2.0 * atan2(math.sqrt(max((e - r) * (e + r), 0.0)),
                      math.sqrt(max((2.0 + r - e) * (2.0 + r + e), 0.0)))
    ux, uy = sx - cx, sy - cy
    ang = atan2(vx * uy - vy * ux, vx * ux + vy * uy)  # the start point seen from P's direction
    b = -turn * ang - gam
    b = 0.0 if abs(ang) <= gam else b - K.TWO_PI * math.floor(b / K.TWO_PI)
    return b if abs(r) <= e + GRAZE_TOL else math.inf


@inlined
def left_then_right(x, y, e, a):
    """Candidate (c) for one alpha: left by ``a`` (rad, in [0, 2 pi)), then right until the
    first entry into the disk about (x, y): (length, heading, hit x, hit y), start frame in
    radii."""
    sa, ca = sincos(a)
    c2x, c2y = 2.0 * sa, 1.0 - 2.0 * ca
    b = arc_entry(c2x, c2y, sa, 1.0 - ca, -1.0, x, y, e)
    sg, cg = sincos(a - b) if b < math.inf else (0.0, 1.0)
    return a + b, a - b, c2x - sg, c2y + cg


@inlined
def straight_or_arc(x, y, e):
    """The shorter of the candidates (a) and (b) that turn left (or go straight) into the
    disk of radius e > 0 about (x, y), start frame in radii: (length, heading, hit x, hit
    y); ``MISS`` if neither applies."""
    La, _, s, h = K.ls(x, y)  # (a) LS(P) truncated by e
    sh, ch = sincos(h)
    best = (La - e, h, x - e * ch, y - e * sh) if s >= e else MISS
    b = arc_entry(0.0, 1.0, 0.0, 0.0, 1.0, x, y, e)  # (b) the left arc's first entry
    sb, cb = sincos(b) if b < math.inf else (0.0, 1.0)
    return K.shorter(best, (b, b, sb, 1.0 - cb))


@inlined
def left_right(x, y, e):
    """The shortest of the four candidates (c) that turn left, then right, into the disk of
    radius e > 0 about (x, y), start frame in radii: (length, heading, hit x, hit y)."""
    m = x * x + y * (y - 2.0)  # |Q|^2 - 1, without cancelling the 1s
    q = math.sqrt(m + 1.0)
    s = math.sqrt(max(e * e + 8.0 * m, 0.0))
    base = atan2(y - 1.0, x) + 0.5 * math.pi
    best = MISS
    for z in (-0.25 * e * (e + s), 2.0 * e * m / (s + e)):  # the roots, without cancellation
        d = acos(min(max((z + m + 4.0) / (4.0 * q), -1.0), 1.0))
        for a in (base - d, base + d):
            best = K.shorter(best, left_then_right(x, y, e, a - K.TWO_PI * math.floor(
                a / K.TWO_PI)))
    return best


@inlined
def mirrored(path):
    """A path of the mirror frame y -> -y in the start's frame: heading and hit y negated."""
    return path[0], -path[1], path[2], -path[3]


@inlined
def near_path(x, y, e):
    """The shortest of all candidates into the disk of radius e > 0 about (x, y), start frame
    in radii: (length, heading, hit x, hit y).

    The CC candidates are evaluated only where one can be the optimum: an optimal CC path
    to a point is longer than pi (its second arc is, Bui et al.), and ends in the closed
    turning disk it does not start on (the second circle of LR touches the left circle
    from outside, so every LR path ends outside it: LR reaches the disk only inside the
    right circle, RL only inside the left one; ``kernels.CC_MARGIN`` widens the test).
    """
    best = K.shorter(straight_or_arc(x, y, e), mirrored(straight_or_arc(x, -y, e)))
    if best[0] > math.pi:
        reach = K.CC_MARGIN * (1.0 + e) ** 2
        if x * x + (y + 1.0) ** 2 <= reach:
            best = K.shorter(best, left_right(x, y, e))
        if x * x + (y - 1.0) ** 2 <= reach:  # right, then left, by the mirror y -> -y
            best = K.shorter(best, mirrored(left_right(x, -y, e)))
    return best


@inlined
def regime(x0, y0, psi0, radius, eps, px, py):
    """(code, lx, ly, e, sin psi0, cos psi0): P in the start's frame in radii and e = eps / R;
    code 0 where the start is in the closed disk, 1 where the fast path applies (fact 3 of
    the module doc, or e = 0: the point time), 2 near the turning circles."""
    s0, c0 = sin_cos(psi0)
    lx, ly = K.rotate_in(x0, y0, s0, c0, px, py, radius)
    e = eps / radius
    far = e == 0.0 or min(lx * lx + (ly - 1.0) ** 2, lx * lx + (ly + 1.0) ** 2) > (1.0 + e) ** 2
    code = 0 if lx * lx + ly * ly <= e * e else (1 if far else 2)
    return code, lx, ly, e, s0, c0


@inlined
def from_point_time(length, heading, eps, px, py):
    """The fast path from the point time to P (``length``, global arrival ``heading``):
    the same path less eps, ending eps before P."""
    sh, ch = sincos(heading)
    return length - eps, heading, px - eps * ch, py - eps * sh


@inlined
def disk_path(x0, y0, psi0, radius, eps, px, py):
    """:func:`disk_solve`, inlined into its callers."""
    code, lx, ly, e, s0, c0 = regime(x0, y0, psi0, radius, eps, px, py)
    p0 = reduced(psi0)
    if code == 0:
        return 0.0, K.wrap_pi(p0), x0, y0
    if code == 1:
        L0, _, _, h0, _ = K.point_path(lx, ly)
        return from_point_time(L0 * radius, K.wrap_pi(h0 + p0), eps, px, py)
    L, h, qx, qy = near_path(lx, ly, e)
    return (L * radius, K.wrap_pi(h + p0), x0 + radius * (c0 * qx - s0 * qy),
            y0 + radius * (s0 * qx + c0 * qy))


@compiled
def disk_solve(x0, y0, psi0, radius, eps, px, py):
    """The shortest Dubins path into a closed disk (the construction of the module doc).

    Parameters
    ----------
    x0, y0, psi0 : float
        Start configuration (lengths, rad), global frame.
    radius : float
        Turning radius R (length), > 0 (not checked: a kernel).
    eps : float
        The disk's radius (length), >= 0.
    px, py : float
        The disk's centre, global frame.

    Returns
    -------
    tuple of float
        (length, arrival heading in [-pi, pi), arrival point x, y), global frame; 0, the
        start heading and the start where the start is in the disk.
    """
    return disk_path(x0, y0, psi0, radius, eps, px, py)


@compiled
def disk_length(x0, y0, psi0, radius, eps, px, py):
    """(length, arrival heading) of :func:`disk_solve`, for :meth:`DiskTimeField.at_point
    <reach.dubins.disk.DiskTimeField.at_point>` and the certificate kernels
    (:mod:`reach.certify.defender_kernels`).

    Parameters
    ----------
    x0, y0, psi0, radius, eps, px, py : float
        As for :func:`disk_solve`.

    Returns
    -------
    tuple of float
        (length, arrival heading in [-pi, pi)), global frame.
    """
    L, h, _, _ = disk_path(x0, y0, psi0, radius, eps, px, py)
    return L, h


@vectorized
def disk_rows(start, point, radius, eps, out, lo, hi):
    """:func:`disk_solve` for the rows ``lo`` to ``hi`` of ``start`` (n, 3), ``point`` (n, 2)
    and ``radius`` (n,): length, heading, hit x, hit y into the columns of ``out`` (4, n).

    Block by block, the point times of every row first, by the vectorized loop of
    :mod:`reach.dubins.batches` (the fast path's answer, the same words on the same
    numbers as :func:`disk_solve`'s, so the rows are its results bit for bit); then each
    row near the turning circles, in the disk, or marked by that loop (a heading beyond
    ``vecmath.SINCOS_MAX``) by :func:`disk_solve`. Releases the GIL
    (:func:`reach.dubins.jit.in_threads` runs it in threads).
    """
    cols, res = np.empty((6, B.BLOCK)), np.empty((5, B.BLOCK))
    for first in range(lo, hi, B.BLOCK):
        m = min(B.BLOCK, hi - first)
        B.to_columns(cols, start, point, radius, first, m)
        B.point_columns(cols, res, m)
        for k in range(m):
            i = first + k
            x0, y0, psi0, R = start[i, 0], start[i, 1], start[i, 2], radius[i]
            px, py = point[i, 0], point[i, 1]
            if regime(x0, y0, psi0, R, eps, px, py)[0] == 1 and res[0, k] == res[0, k]:
                path = from_point_time(res[0, k], res[1, k], eps, px, py)
            else:
                path = disk_solve(x0, y0, psi0, R, eps, px, py)
            out[0, i], out[1, i], out[2, i], out[3, i] = path
