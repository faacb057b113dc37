"""Compiled Dubins shortest paths: one function per word, and the minimum over them.

Frame: unit turning radius in the start's frame (start at the origin heading along +x);
lengths in radii, arcs in radians. A path is a word (an index into ``POSE_WORDS`` or
``POINT_WORDS``) and its segment lengths.

Every word is built from its turning circles (Dubins 1957; the six pose words as in Shkel
& Lumelsky 2001, the free-heading words LS, RS, LR, RL as in Bui, Soueres, Boissonnat &
Laumond 1994): the start's circles have centres (0, +-1), the goal's (x -+ sin b,
y +- cos b) (left, right). A CSC word's straight is a common tangent of its circles (outer
for LSL and RSR, inner for LSR and RSL) and its arcs follow from the straight's direction;
a CCC or CC word's middle circle touches both end circles (or the first circle and the
point), which gives two roots. The straight is a distance between centres, not the square
root of the cancelled sum of the (d, alpha, beta) form: exact to rounding where circles
nearly coincide.

Tolerances: ``ANGLE_SNAP``, an arc within this of 2 pi (after reduction mod 2 pi) is a
full-turn artefact of rounding at the wrap and is set to 0 (the end point moves by at most
that); ``CLIP_TOL``, a sqrt or acos argument that leaves its domain by at most this
(relative) is clipped to the domain's edge, farther out the word is infeasible;
``CC_MARGIN``, CC words are tried only for points within this squared distance (radii) of
a turning-circle centre (a CC path is optimal only inside or on a circle). An optimal CCC
(CC) path has a middle (second) arc > pi, so is longer than pi: CCC and CC words are tried
only when no CSC (CS) path is that short. Both roots are tried: where the tolerances decide
(circles that nearly coincide or touch), a short root can be the shortest to rounding.

The words have no branch and no call (the arcsine, arctangent, sine and cosine are those of
:mod:`reach.dubins.vecmath`; an infeasible word is a conditional expression, which LLVM
turns into a select), and are inlined into their callers by LLVM (numba's ``forceinline``),
so that the loops of :mod:`reach.dubins.batches` over them are vectorized. Every word is
evaluated: CCC (CC) is taken where no CSC (CS) path is shorter than pi (and the point is
near a circle), which gives the path of the classic formulation's early exit.
"""

from __future__ import annotations

import math

import numpy as np

from reach.dubins.jit import compiled, inlined
from reach.dubins.vecmath import acos, atan2, reduced, sin_cos, sincos

TWO_PI = 2.0 * math.pi
HALF_PI = 0.5 * math.pi
ANGLE_SNAP = 1e-10
CLIP_TOL = 1e-10
CC_MARGIN = (1.0 + 1e-6) ** 2
POSE_WORDS = ("LSL", "LSR", "RSL", "RSR", "RLR", "LRL")
POINT_WORDS = ("LS", "RS", "LR", "RL")
NONE = (math.inf, 0.0, 0.0, 0.0)  # (length, segments): an infeasible word


@inlined
def mod2pi(a: float) -> float:
    """``a`` reduced to [0, 2 pi), an arc within ``ANGLE_SNAP`` below 2 pi set to 0."""
    r = a - TWO_PI * math.floor(a / TWO_PI)
    return 0.0 if r >= TWO_PI - ANGLE_SNAP else r


@inlined
def wrap_pi(a: float) -> float:
    """``a`` reduced to [-pi, pi)."""
    return a - TWO_PI * math.floor((a + math.pi) / TWO_PI)


@inlined
def feasible(ok, path):
    """``path`` (length, 3 numbers) where ``ok``, else ``NONE`` (a select, not a branch)."""
    return path if ok else NONE


@inlined
def shorter(best, path):
    """The shorter of two paths (tuples led by their length); ``best`` on a tie or where
    ``path``'s length is nan."""
    return path if path[0] < best[0] else best


# ---------------------------------------------------------------- words to the pose (x, y, b)
# Each returns (length, t, p, q), or NONE.


@inlined
def lsl(x, y, sb, cb, b):
    """LSL: the outer tangent of the left circles; t + q = b (mod 2 pi)."""
    vx, vy = x - sb, y + cb - 1.0  # the goal's left centre less the start's
    p = math.sqrt(vx * vx + vy * vy)
    th = atan2(vy, vx)  # the straight's direction
    t, q = mod2pi(th), mod2pi(b - th)
    return t + p + q, t, p, q


@inlined
def rsr(x, y, sb, cb, b):
    """RSR: the outer tangent of the right circles; t + q = -b (mod 2 pi)."""
    vx, vy = x + sb, y - cb + 1.0
    p = math.sqrt(vx * vx + vy * vy)
    th = atan2(vy, vx)
    t, q = mod2pi(-th), mod2pi(th - b)
    return t + p + q, t, p, q


@inlined
def lsr(x, y, sb, cb, b):
    """LSR: the inner tangent from the start's left circle to the goal's right one."""
    vx, vy = x + sb, y - cb - 1.0
    d2 = vx * vx + vy * vy - 4.0  # straight^2 = centre distance^2 - (1 + 1)^2
    p = math.sqrt(max(d2, 0.0))
    th = atan2(vy * p + 2.0 * vx, vx * p - 2.0 * vy)  # angle(v) + atan2(2, p)
    t, q = mod2pi(th), mod2pi(th - b)
    return feasible(d2 >= -4.0 * CLIP_TOL, (t + p + q, t, p, q))  # else the circles overlap


@inlined
def rsl(x, y, sb, cb, b):
    """RSL: the inner tangent from the start's right circle to the goal's left one."""
    vx, vy = x - sb, y + cb + 1.0
    d2 = vx * vx + vy * vy - 4.0
    p = math.sqrt(max(d2, 0.0))
    th = atan2(vy * p - 2.0 * vx, vx * p + 2.0 * vy)  # angle(v) - atan2(2, p)
    t, q = mod2pi(-th), mod2pi(b - th)
    return feasible(d2 >= -4.0 * CLIP_TOL, (t + p + q, t, p, q))


@inlined
def middle_circle(vx, vy):
    """(direction, delta) of the CCC roots on end circles offset by (vx, vy); delta nan if
    they are over 4 apart (no middle circle touches both).

    The centres form a triangle of sides 2, 2 and D = |v|: the middle centre is at
    angle(v) -+ delta from the start's, cos(delta) = D / 4, and the middle arc is
    pi + 2 delta (the long root) or pi - 2 delta (the short one).
    """
    D = math.sqrt(vx * vx + vy * vy)
    delta = acos(min(D / 4.0, 1.0))
    return atan2(vy, vx), (delta if D <= 4.0 * (1.0 + CLIP_TOL) else math.nan)


@inlined
def best_root(roots):
    """The shorter of a CC or CCC word's roots ``(feasible, root, root)``, else ``NONE``."""
    return feasible(roots[0], shorter(roots[1], roots[2]))


@inlined
def rlr_roots(x, y, sb, cb, b):
    """RLR: a left middle circle (its centre in direction a) touching both right circles;
    (feasible, root a = base - delta, root a = base + delta); t + q = p - b (mod 2 pi)."""
    base, delta = middle_circle(x + sb, y - cb + 1.0)
    a1, p1, a2, p2 = base - delta, math.pi + 2.0 * delta, base + delta, math.pi - 2.0 * delta
    t1, t2 = mod2pi(HALF_PI - a1), mod2pi(HALF_PI - a2)
    q1, q2 = mod2pi(p1 - b - t1), mod2pi(p2 - b - t2)
    return delta == delta, (t1 + p1 + q1, t1, p1, q1), (t2 + p2 + q2, t2, p2, q2)


@inlined
def lrl_roots(x, y, sb, cb, b):
    """LRL: a right middle circle touching both left circles; (feasible, root a =
    base + delta, root a = base - delta); t + q = b + p (mod 2 pi)."""
    base, delta = middle_circle(x - sb, y + cb - 1.0)
    a1, p1, a2, p2 = base + delta, math.pi + 2.0 * delta, base - delta, math.pi - 2.0 * delta
    t1, t2 = mod2pi(a1 + HALF_PI), mod2pi(a2 + HALF_PI)
    q1, q2 = mod2pi(b - t1 + p1), mod2pi(b - t2 + p2)
    return delta == delta, (t1 + p1 + q1, t1, p1, q1), (t2 + p2 + q2, t2, p2, q2)


@inlined
def csc_word(x, y, sb, cb, b):
    """The shortest CSC path: (length, t, p, q, word); on a tie, the first of LSL, RSR, LSR,
    RSL (the word an index into ``POSE_WORDS``, as a float)."""
    best = lsl(x, y, sb, cb, b) + (0.0,)
    best = shorter(best, rsr(x, y, sb, cb, b) + (3.0,))
    best = shorter(best, lsr(x, y, sb, cb, b) + (1.0,))
    return shorter(best, rsl(x, y, sb, cb, b) + (2.0,))


@inlined
def ccc_word(x, y, sb, cb, b):
    """The shortest CCC path: (length, t, p, q, word); RLR on a tie."""
    return shorter(best_root(rlr_roots(x, y, sb, cb, b)) + (4.0,),
                   best_root(lrl_roots(x, y, sb, cb, b)) + (5.0,))


@inlined
def pose_path(x, y, sb, cb, b):
    """Shortest path to the pose (x, y, b) given sin b and cos b: (length, t, p, q, word).
    An optimal CCC path is longer than pi: CCC is taken only where no CSC path is that short."""
    csc, ccc = csc_word(x, y, sb, cb, b), ccc_word(x, y, sb, cb, b)
    return shorter(csc, ccc) if csc[0] > math.pi else csc


@compiled
def pose_word(x: float, y: float, b: float):
    """Shortest path to the pose (x, y, b): (length, word, t, p, q); on a tie, the first
    of LSL, RSR, LSR, RSL, RLR, LRL."""
    b = reduced(b)
    sb, cb = sin_cos(b)
    # pose_path's choice with a branch: a scalar call skips the CCC words where they cannot
    # win (the vectorized batches compute every word, branch-free)
    L, t, p, q, w = csc_word(x, y, sb, cb, b)
    if L > math.pi:
        L, t, p, q, w = shorter((L, t, p, q, w), ccc_word(x, y, sb, cb, b))
    return L, int(w), t, p, q


# ------------------------------------------------------------- words to the point (x, y)
# Each returns (length, t, u, arrival heading), or NONE.


@inlined
def ls(x, y):
    """LS: left arc, then the tangent from the left circle (0, 1) to the point."""
    r2 = x * x + y * (y - 2.0)  # |point - centre|^2 - 1, without cancelling the 1s
    s = math.sqrt(max(r2, 0.0))
    h = atan2((y - 1.0) * s + x, x * s - (y - 1.0))  # the straight's heading
    return feasible(r2 >= -2.0 * CLIP_TOL, (mod2pi(h) + s, mod2pi(h), s, h))  # else inside


@inlined
def rs(x, y):
    """RS: right arc, then the tangent from the right circle (0, -1) to the point."""
    r2 = x * x + y * (y + 2.0)
    s = math.sqrt(max(r2, 0.0))
    h = atan2((y + 1.0) * s - x, x * s + (y + 1.0))
    return feasible(r2 >= -2.0 * CLIP_TOL, (mod2pi(-h) + s, mod2pi(-h), s, h))


@inlined
def second_circles(x, y, cy):
    """The two CC roots (a, centre x, centre y) of circles touching the first circle
    (centre (0, cy)) and through the point (x, y); nan where there are none.

    A second centre is 2 from the first, in the direction a = angle(q) -+ delta, q the
    point less the first centre (a triangle of sides 2, rho = |q| and 1).
    """
    qy = y - cy
    rho = math.sqrt(x * x + qy * qy)
    ok = 1.0 - CLIP_TOL <= rho <= 3.0 * (1.0 + CLIP_TOL)
    delta = acos(min((rho * rho + 3.0) / (4.0 * rho), 1.0)) if ok else math.nan
    base = atan2(qy, x)
    a1, a2 = base - delta, base + delta
    s1, c1 = sincos(a1)  # |a| <= 2 pi
    s2, c2 = sincos(a2)
    return (a1, 2.0 * c1, cy + 2.0 * s1), (a2, 2.0 * c2, cy + 2.0 * s2)


@inlined
def lr_roots(x, y):
    """LR: left arc on (0, 1), then a right arc to the point; (feasible, root at a =
    base - delta, root at base + delta), each root (length, t, u, heading)."""
    (a1, cx1, cy1), (a2, cx2, cy2) = second_circles(x, y, 1.0)
    g1, g2 = atan2(y - cy1, x - cx1), atan2(y - cy2, x - cx2)  # the point from the centre
    t1, u1 = mod2pi(a1 + HALF_PI), mod2pi(a1 + math.pi - g1)
    t2, u2 = mod2pi(a2 + HALF_PI), mod2pi(a2 + math.pi - g2)
    return a1 == a1, (t1 + u1, t1, u1, g1 - HALF_PI), (t2 + u2, t2, u2, g2 - HALF_PI)


@inlined
def rl_roots(x, y):
    """RL: right arc on (0, -1), then a left arc to the point; roots as :func:`lr_roots`."""
    (a1, cx1, cy1), (a2, cx2, cy2) = second_circles(x, y, -1.0)
    g1, g2 = atan2(y - cy1, x - cx1), atan2(y - cy2, x - cx2)
    t1, u1 = mod2pi(HALF_PI - a1), mod2pi(g1 - a1 - math.pi)
    t2, u2 = mod2pi(HALF_PI - a2), mod2pi(g2 - a2 - math.pi)
    return a1 == a1, (t1 + u1, t1, u1, g1 + HALF_PI), (t2 + u2, t2, u2, g2 + HALF_PI)


@inlined
def cs_word(x, y):
    """The shortest CS path to the point: (length, t, u, heading, word); LS on a tie."""
    return shorter(ls(x, y) + (0.0,), rs(x, y) + (1.0,))


@inlined
def cc_word(x, y):
    """The shortest CC path to the point (of LR and RL, each its shorter root): (length, t,
    u, heading, word), length inf where neither reaches the point; LR on a tie."""
    return shorter(best_root(lr_roots(x, y)) + (2.0,), best_root(rl_roots(x, y)) + (3.0,))


@inlined
def cc_needed(x, y, cs_length):
    """Whether a CC path can beat the CS one: it is longer than pi, and ends inside a circle."""
    return cs_length > math.pi and min(x * x + (y - 1.0) ** 2, x * x + (y + 1.0) ** 2) <= CC_MARGIN


@inlined
def point_path(x, y):
    """Shortest path to the point (x, y), heading free: (length, t, u, heading, word)."""
    cs, cc = cs_word(x, y), cc_word(x, y)  # both, then a select: the batches' loop vectorizes
    return shorter(cs, cc) if cc_needed(x, y, cs[0]) else cs


@compiled
def point_word(x: float, y: float):
    """Shortest path to the point (x, y), heading free: (length, word, t, u, heading), the
    arrival heading in this frame, not reduced; on a tie, the first of LS, RS, LR, RL."""
    # point_path's choice with a branch: a scalar call skips the CC words where they cannot
    # win (the vectorized batches compute every word, branch-free)
    L, t, u, h, w = cs_word(x, y)
    if cc_needed(x, y, L):
        L, t, u, h, w = shorter((L, t, u, h, w), cc_word(x, y))
    return L, int(w), t, u, h


# -------------------------------------------------------------- global frame, any radius


@inlined
def rotate_in(x0, y0, s0, c0, x1, y1, radius):
    """(x1, y1) in the frame of the start (x0, y0) heading with sine s0 and cosine c0, in radii."""
    dx, dy = x1 - x0, y1 - y0
    return (c0 * dx + s0 * dy) / radius, (-s0 * dx + c0 * dy) / radius


@compiled
def to_local(x0, y0, psi0, x1, y1, radius):
    """(x1, y1) in the frame of the start (x0, y0, psi0), in radii."""
    s0, c0 = sin_cos(psi0)
    return rotate_in(x0, y0, s0, c0, x1, y1, radius)


@compiled
def pose_solve(x0, y0, psi0, radius, x, y, psi):
    """Shortest path to a pose, global frame: (length, word, t, p, q) in length units."""
    lx, ly = to_local(x0, y0, psi0, x, y, radius)
    L, w, t, p, q = pose_word(lx, ly, reduced(psi) - reduced(psi0))  # each exact
    return L * radius, w, t * radius, p * radius, q * radius


@compiled
def point_solve(x0, y0, psi0, radius, x, y):
    """Shortest path to a point, global frame: (length, word, t, u, arrival heading)."""
    lx, ly = to_local(x0, y0, psi0, x, y, radius)
    L, w, t, u, h = point_word(lx, ly)
    return L * radius, w, t * radius, u * radius, wrap_pi(h + reduced(psi0))


@compiled
def pose_length(x0, y0, psi0, radius, x, y, psi):
    """Shortest length to the pose (x, y, psi), global frame, in length units."""
    return pose_solve(x0, y0, psi0, radius, x, y, psi)[0]


@compiled
def point_length(x0, y0, psi0, radius, x, y):
    """Shortest free-heading length to (x, y) and the arrival heading, global frame."""
    L, _, _, _, h = point_solve(x0, y0, psi0, radius, x, y)
    return L, h


# ------------------------------------------------------------------------- along a path


@compiled
def advance(x, y, psi, kind, step, radius):
    """The configuration after ``step`` (length) along one segment: kind +1 L, -1 R, 0 S."""
    if kind == 0:
        return x + step * math.cos(psi), y + step * math.sin(psi), psi
    p1 = psi + kind * step / radius
    return (x + kind * radius * (math.sin(p1) - math.sin(psi)),
            y - kind * radius * (math.cos(p1) - math.cos(psi)), p1)


@compiled
def sample_pieces(x, y, psi, signs, radii, segs, s, out):
    """Configurations at arc lengths ``s`` (clipped to the path) along pieces that turn with
    sign ``signs[k]`` (+1 L, -1 R, 0 S) on radius ``radii[k]`` (ignored for straights) for
    lengths ``segs[k]``; headings unwrapped. Each point is integrated exactly from the
    start through the pieces it passes."""
    n = signs.shape[0]
    total = 0.0
    for k in range(n):
        total += segs[k]
    for i in range(s.shape[0]):
        si, acc = min(max(s[i], 0.0), total), 0.0
        cx, cy, cp = x, y, psi
        for k in range(n):
            d = si - acc
            step = d if (d < segs[k] or k == n - 1) else segs[k]
            cx, cy, cp = advance(cx, cy, cp, signs[k], step, radii[k])
            if d < segs[k]:
                break
            acc += segs[k]
        out[i, 0], out[i, 1], out[i, 2] = cx, cy, cp


@compiled
def sample_path(x, y, psi, radius, kinds, segs, s, out):
    """:func:`sample_pieces` for a Dubins path: segments ``kinds`` (+1 L, -1 R, 0 S), every
    arc on ``radius``."""
    sample_pieces(x, y, psi, kinds, np.full(kinds.shape[0], radius), segs, s, out)
