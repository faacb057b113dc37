"""The certified margin of an intruder path piece against the defender, by its events.

Frame: whatever frame the intruder and the defender share (the callers use the head-on local
frame). Lengths in the paper's units, times in its time units, angles in radians.

The margin m = t_D(x) - t of an intruder at x at time t is certified along a path piece by
events, not by dense samples, using one fact: outside the defender's two turning circles its
free-heading time t_D is continuous and 1/v_D-Lipschitz (its shortest path there is CS, and
the gradient of a CS length is the unit arrival heading), so along any intruder path with
speed nu < v_D the margin strictly *decreases* while the path stays outside the circles. The
minimum of m over a piece (made of up to three constant-turn segments) is therefore attained
at one of

- the end of the piece;
- an entry into, or a touch of, a turning circle (t_D jumps up across the circle; the lower,
  outside limit counts). Entries are computed analytically (line-circle and circle-circle
  intersections) and evaluated at the entry point pushed radially out by 1e-12 R_D. A piece
  through the defender's own position x_D, where the two circles touch, touches both there
  (t_D = 0);
- inside a circle, where t_D is not Lipschitz near the circle (gradient ~ 1/sqrt(distance)).
  There t_D > pi R_D / v_D (its infimum over the interior, approached at the far end of the
  circle; checked numerically on 4e6 points), and m is evaluated at ``n`` uniform samples of
  the piece wherever that bound does not already exceed the running minimum: not a rigorous
  bound between samples (reported paths are re-certified by
  :func:`reach.certify.certificate.path_margin`).

With a capture radius eps > 0 (``dfd.eps``), t_D is the time to come within eps
(``reach.dubins.disk.disk_length``) and the same events hold with the circles of radius
R_D + eps about the turning centres: outside them t_D,eps = t_D - eps / v_D (fact 3 of
:mod:`reach.dubins.disk`), so the margin decreases there as before; t_D,eps is continuous
across them; inside them it has no bound like pi R_D / v_D (it is 0 near x_D): an inside
sample is skipped only where the straight-line bound (|x - x_D| - eps) / v_D already exceeds the
running minimum. At eps = 0 the kernels take their point-capture branches.


A piece starts at a pose (x, y, psi) and is up to three segments ``segs = (k1, l1, k2, l2,
k3, l3)``: kind +1 L, -1 R, 0 S, length (zero for an absent segment), integrated by
:func:`reach.dubins.kernels.advance`. The intruder is a
:class:`reach.certify.kernel_records.IntruderRecord` (its radius and speed drive the piece),
the defender a :class:`reach.certify.defender.DefenderRecord`.
"""

from __future__ import annotations

import math

import numpy as np

from reach.certify.defender_kernels import centre, deep_inside_bound, inside, t_D
from reach.dubins import kernels as K
from reach.dubins.jit import compiled

NO_SEGMENT = np.int64(0)
"""The kind of an absent segment of a piece (with length 0.0): a typed integer, where a
literal ``0`` in the tuple would make numba compile every piece kernel once more for it."""


@compiled
def segment_starts(pose, R, segs):
    """The starts of the three segments of ``segs`` from ``pose``: (pose, (x2, y2, p2),
    (x3, y3, p3))."""
    x, y, psi = pose
    x2, y2, p2 = K.advance(x, y, psi, segs[0], segs[1], R)
    return pose, (x2, y2, p2), K.advance(x2, y2, p2, segs[2], segs[3], R)


@compiled
def point_from(starts, R, segs, s):
    """(x, y, heading) at arc length s along the segments ``segs``, given their starts
    (:func:`segment_starts`): at most one :func:`reach.dubins.kernels.advance` per point."""
    (x, y, psi), (x2, y2, p2), (x3, y3, p3) = starts
    k1, l1, k2, l2, k3, l3 = segs
    if s <= l1:
        return K.advance(x, y, psi, k1, s, R)
    r = s - l1
    if l2 + l3 <= 0.0:
        return x2, y2, p2
    if r <= l2:
        return K.advance(x2, y2, p2, k2, r, R)
    r -= l2
    if l3 <= 0.0:
        return x3, y3, p3
    return K.advance(x3, y3, p3, k3, min(r, l3), R)


@compiled
def circle_entries(x, y, psi, R, k, ln, cx, cy, RD):
    """Where one segment (k = +1 L, -1 R, 0 S, from (x, y, psi)) enters or touches the
    circle (cx, cy, RD): (count, s1, s2), count in 0..2 arc lengths in (0, ln], in order
    found (no array: the kernels call this for every primitive)."""
    tol = 1e-12 * (RD + R)
    if k == 0:
        ux = math.cos(psi)
        uy = math.sin(psi)
        wx = x - cx
        wy = y - cy
        b = ux * wx + uy * wy
        c = wx * wx + wy * wy - RD * RD
        disc = b * b - c
        if disc < -tol * RD:
            return 0, 0.0, 0.0
        sq = math.sqrt(max(disc, 0.0))
        s1 = -b - sq  # the entry (or the touching point when disc ~ 0)
        if 0.0 < s1 <= ln:
            return 1, s1, 0.0
        return 0, 0.0, 0.0
    # arc: intersect the path's own circle (centre ca, radius R) with the defender's
    ax = x - k * R * math.sin(psi)
    ay = y + k * R * math.cos(psi)
    dx = cx - ax
    dy = cy - ay
    d = math.hypot(dx, dy)
    if d > R + RD + tol or d < abs(RD - R) - tol or d == 0.0:
        return 0, 0.0, 0.0
    a = (R * R - RD * RD + d * d) / (2.0 * d)
    hh = math.sqrt(max(R * R - a * a, 0.0))
    ex = dx / d
    ey = dy / d
    phi0 = math.atan2(y - ay, x - ax)
    n = 0
    found = (0.0, 0.0)
    for sg in (-1.0, 1.0):
        qx = ax + a * ex - sg * hh * ey
        qy = ay + a * ey + sg * hh * ex
        th = math.atan2(qy - ay, qx - ax)
        sv = R * K.mod2pi(k * (th - phi0))
        if sv <= 0.0 or sv > ln:
            continue
        # entering when the velocity points into the defender's circle
        hd = psi + k * sv / R
        if (qx - cx) * math.cos(hd) + (qy - cy) * math.sin(hd) <= tol:
            found = (sv, 0.0) if n == 0 else (found[0], sv)
            n += 1
        if hh == 0.0:
            break
    return n, found[0], found[1]


@compiled
def piece_margin(pose, segs, t0, ia, dfd, n, eps):
    """Certified lower margin over the piece ``segs`` from ``pose``, entered at time t0 by
    the intruder ``ia``.

    Events as in the module docstring: analytic circle entries and touches (outside limit),
    ``n`` uniform samples inside the circles where the bound pi R_D / v_D - t does not
    already exceed the running minimum, and the end. Returns (lower, end margin); stops
    early, returning the value, once lower <= eps.
    """
    R = ia.radius
    nu = ia.speed
    k1, l1, k2, l2, k3, l3 = segs
    RD = dfd.radius
    vD = dfd.speed
    t_in = math.pi * RD / vD
    eps_D = dfd.eps
    if eps_D > 0.0:  # capture radius: the circles where t_D,eps = t_D - eps / v_D ends
        RD = RD + eps_D
    L = l1 + l2 + l3
    starts = segment_starts(pose, R, segs)
    # the end first: the minimum is the same in any order, and a small running minimum lets
    # the inside samples below be skipped by their bound
    px, py, _ = point_from(starts, R, segs, L)
    v_end = t_D(dfd, px, py) - (t0 + L / nu)
    lower = v_end
    if lower <= eps:
        return lower, v_end
    off = 0.0
    for seg in range(3):
        k = k1 if seg == 0 else (k2 if seg == 1 else k3)
        ln = l1 if seg == 0 else (l2 if seg == 1 else l3)
        if ln <= 0.0:
            continue
        sx, sy, sp = starts[0] if seg == 0 else (starts[1] if seg == 1 else starts[2])
        for cidx in range(2):
            ccx, ccy = centre(dfd, cidx)
            nh, e1, e2 = circle_entries(sx, sy, sp, R, k, ln, ccx, ccy, RD)
            for j in range(nh):
                sv = (e1 if j == 0 else e2) + off
                hx, hy, _ = point_from(starts, R, segs, sv)
                for c2 in range(2):  # push out of the circle it lies on
                    cx, cy = centre(dfd, c2)
                    dd = math.hypot(hx - cx, hy - cy)
                    if abs(dd - RD) <= 1e-9 * RD and dd > 0.0:
                        sc = RD * (1.0 + 1e-12) / dd
                        hx = cx + (hx - cx) * sc
                        hy = cy + (hy - cy) * sc
                v = t_D(dfd, hx, hy) - (t0 + sv / nu)
                if v < lower:
                    lower = v
                    if lower <= eps:
                        return lower, v_end
        off += ln
    for q in range(1, n):
        sv = L * q / n
        if eps_D == 0.0 and t_in - (t0 + sv / nu) >= lower:
            continue
        px, py, _ = point_from(starts, R, segs, sv)
        # with a capture radius: the straight-line bound (|x - x_D| - eps) / v_D, or pi R_D /
        # v_D where the whole eps-disk lies inside one turning circle
        if eps_D > 0.0 and max(deep_inside_bound(dfd, px, py), (math.hypot(
                px - dfd.x, py - dfd.y) - eps_D) / vD) - (t0 + sv / nu) >= lower:
            continue
        if inside(dfd, px, py) != 0:
            v = t_D(dfd, px, py) - (t0 + sv / nu)
            if v < lower:
                lower = v
                if lower <= eps:
                    return lower, v_end
    return lower, v_end
