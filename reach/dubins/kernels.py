"""Compiled Dubins shortest paths: one function per word, the minimum, the batch loops.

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

Kept optimization (``dubins-defense bench`` prints its gain, measured in the same run): the
batch loops run in parallel (numba ``prange``) from ``jit.PARALLEL_MIN`` rows.

Tried and not kept (same-run measurements, one thread, CPU time; below 1.3x, or see why):
inlining the words into :func:`pose_word` and :func:`point_word` at numba-IR level
(``inline="always"``: 1.1-1.2x on poses, 1.0x on points); skipping words by lower bounds of
their length (1.1x); numba ``fastmath`` without nnan / ninf (1.05x; with them the inf / nan
markers below break); a rational atan2 alone (1.05-1.2x); Intel SVML (not usable: numba
reports "llvmlite Using SVML Patched LLVM: False" for PyPI's llvmlite, so
``intel-cmplr-lib-rt`` cannot help on this machine). One more that does buy speed and is
still not kept: polynomial atan2, sincos and acos (Cephes / fdlibm coefficients) with
``error_model="numpy"`` and every word always evaluated, so that LLVM vectorizes the batch
loop (4 doubles per AVX2 instruction): 1.7x on the pose batch (252 -> 150 ns per pair).
It would bring back the hand-written transcendental functions and branch-free word code
this kernel was written to replace; whether to is an open decision (issue 17). The cost of
not having it, or the old SIMD kernel: ``guaranteed`` took 19.2 s of CPU with this kernel
against 16.5-17.5 s with the old one, ``analyze --reading all`` 11.6 s against 10.0 s.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from reach.dubins.jit import by_size, compiled

TWO_PI = 2.0 * math.pi
HALF_PI = 0.5 * math.pi
ANGLE_SNAP = 1e-10
CLIP_TOL = 1e-10
CC_MARGIN = (1.0 + 1e-6) ** 2
POSE_WORDS = ("LSL", "LSR", "RSL", "RSR", "RLR", "LRL")
POINT_WORDS = ("LS", "RS", "LR", "RL")
NONE = (math.inf, 0.0, 0.0, 0.0)  # (length, segments): an infeasible or skipped word


@compiled
def mod2pi(a: float) -> float:
    """``a`` reduced to [0, 2 pi), an arc within ``ANGLE_SNAP`` below 2 pi set to 0."""
    r = a - TWO_PI * math.floor(a / TWO_PI)
    return 0.0 if r >= TWO_PI - ANGLE_SNAP else r


@compiled
def wrap_pi(a: float) -> float:
    """``a`` reduced to [-pi, pi)."""
    return a - TWO_PI * math.floor((a + math.pi) / TWO_PI)


# ---------------------------------------------------------------- words to the pose (x, y, b)
# Each returns (length, t, p, q), or NONE.


@compiled
def lsl(x, y, sb, cb, b):
    """LSL: the outer tangent of the left circles; t + q = b (mod 2 pi)."""
    vx, vy = x - sb, y + cb - 1.0  # the goal's left centre less the start's
    p = math.sqrt(vx * vx + vy * vy)
    th = math.atan2(vy, vx)  # the straight's direction
    t, q = mod2pi(th), mod2pi(b - th)
    return t + p + q, t, p, q


@compiled
def rsr(x, y, sb, cb, b):
    """RSR: the outer tangent of the right circles; t + q = -b (mod 2 pi)."""
    vx, vy = x + sb, y - cb + 1.0
    p = math.sqrt(vx * vx + vy * vy)
    th = math.atan2(vy, vx)
    t, q = mod2pi(-th), mod2pi(th - b)
    return t + p + q, t, p, q


@compiled
def lsr(x, y, sb, cb, b):
    """LSR: the inner tangent from the start's left circle to the goal's right one."""
    vx, vy = x + sb, y - cb - 1.0
    d2 = vx * vx + vy * vy - 4.0  # straight^2 = centre distance^2 - (1 + 1)^2
    p = math.sqrt(max(d2, 0.0))
    if d2 < -4.0 * CLIP_TOL:
        return NONE  # the circles overlap
    th = math.atan2(vy * p + 2.0 * vx, vx * p - 2.0 * vy)  # angle(v) + atan2(2, p)
    t, q = mod2pi(th), mod2pi(th - b)
    return t + p + q, t, p, q


@compiled
def rsl(x, y, sb, cb, b):
    """RSL: the inner tangent from the start's right circle to the goal's left one."""
    vx, vy = x - sb, y + cb + 1.0
    d2 = vx * vx + vy * vy - 4.0
    p = math.sqrt(max(d2, 0.0))
    if d2 < -4.0 * CLIP_TOL:
        return NONE
    th = math.atan2(vy * p - 2.0 * vx, vx * p + 2.0 * vy)  # angle(v) - atan2(2, p)
    t, q = mod2pi(-th), mod2pi(b - th)
    return t + p + q, t, p, q


@compiled
def middle_circle(vx, vy):
    """delta of the CCC roots on end circles offset by (vx, vy); nan if over 4 apart.

    The centres form a triangle of sides 2, 2 and D = |v|: the middle centre is at
    angle(v) -+ delta from the start's, cos(delta) = D / 4, and the middle arc is
    pi + 2 delta (the long root) or pi - 2 delta (the short one).
    """
    D = math.sqrt(vx * vx + vy * vy)
    return math.acos(min(D / 4.0, 1.0)) if D <= 4.0 * (1.0 + CLIP_TOL) else math.nan


@compiled
def rlr(x, y, sb, cb, b):
    """RLR: a left middle circle touching both right circles (the shorter root);
    t + q = p - b (mod 2 pi)."""
    vx, vy = x + sb, y - cb + 1.0
    delta = middle_circle(vx, vy)
    if delta != delta:
        return NONE  # the end circles are over 4 apart: no middle circle touches both
    base, out = math.atan2(vy, vx), NONE
    for a, p in ((base - delta, math.pi + 2.0 * delta), (base + delta, math.pi - 2.0 * delta)):
        t = mod2pi(HALF_PI - a)  # a: the direction to the middle centre
        q = mod2pi(p - b - t)
        out = (t + p + q, t, p, q) if t + p + q < out[0] else out  # false for nan
    return out


@compiled
def lrl(x, y, sb, cb, b):
    """LRL: a right middle circle touching both left circles (the shorter root);
    t + q = b + p (mod 2 pi)."""
    vx, vy = x - sb, y + cb - 1.0
    delta = middle_circle(vx, vy)
    if delta != delta:
        return NONE  # the end circles are over 4 apart: no middle circle touches both
    base, out = math.atan2(vy, vx), NONE
    for a, p in ((base + delta, math.pi + 2.0 * delta), (base - delta, math.pi - 2.0 * delta)):
        t = mod2pi(a + HALF_PI)
        q = mod2pi(b - t + p)
        out = (t + p + q, t, p, q) if t + p + q < out[0] else out
    return out


@compiled
def shorter(best, word, path):
    """``best`` (length, word, 3 numbers) or the ``word``'s ``path`` if it is shorter."""
    return (path[0], word, path[1], path[2], path[3]) if path[0] < best[0] else best


@compiled
def pose_word(x: float, y: float, b: float, segments: bool = True):
    """Shortest path to the pose (x, y, b): (length, word, t, p, q); on a tie, the first
    of LSL, RSR, LSR, RSL, RLR, LRL. ``segments`` is ignored (they are always computed)."""
    sb, cb = math.sin(b), math.cos(b)
    best = shorter((math.inf, -1, 0.0, 0.0, 0.0), 0, lsl(x, y, sb, cb, b))
    best = shorter(best, 3, rsr(x, y, sb, cb, b))
    best = shorter(best, 1, lsr(x, y, sb, cb, b))
    best = shorter(best, 2, rsl(x, y, sb, cb, b))
    if best[0] <= math.pi:  # an optimal CCC path is longer than pi
        return best
    best = shorter(best, 4, rlr(x, y, sb, cb, b))
    return shorter(best, 5, lrl(x, y, sb, cb, b))


# ------------------------------------------------------------- words to the point (x, y)
# Each returns (length, t, u, arrival heading), or NONE.


@compiled
def ls(x, y):
    """LS: left arc, then the tangent from the left circle (0, 1) to the point."""
    r2 = x * x + y * (y - 2.0)  # |point - centre|^2 - 1, without cancelling the 1s
    s = math.sqrt(max(r2, 0.0))
    if r2 < -2.0 * CLIP_TOL:  # inside the circle: no tangent
        return NONE
    h = math.atan2((y - 1.0) * s + x, x * s - (y - 1.0))  # the straight's heading
    return mod2pi(h) + s, mod2pi(h), s, h


@compiled
def rs(x, y):
    """RS: right arc, then the tangent from the right circle (0, -1) to the point."""
    r2 = x * x + y * (y + 2.0)
    s = math.sqrt(max(r2, 0.0))
    if r2 < -2.0 * CLIP_TOL:
        return NONE
    h = math.atan2((y + 1.0) * s - x, x * s + (y + 1.0))
    return mod2pi(-h) + s, mod2pi(-h), s, h


@compiled
def second_circles(x, y, cy):
    """The two CC roots (a, centre x, centre y) of circles touching the first circle
    (centre (0, cy)) and through the point (x, y); nan where there are none.

    A second centre is 2 from the first, in the direction a = angle(q) -+ delta, q the
    point less the first centre (a triangle of sides 2, rho = |q| and 1).
    """
    qy = y - cy
    rho = math.sqrt(x * x + qy * qy)
    feasible = 1.0 - CLIP_TOL <= rho <= 3.0 * (1.0 + CLIP_TOL)
    delta = math.acos(min((rho * rho + 3.0) / (4.0 * rho), 1.0)) if feasible else math.nan
    base = math.atan2(qy, x)
    a1, a2 = base - delta, base + delta
    return ((a1, 2.0 * math.cos(a1), cy + 2.0 * math.sin(a1)),
            (a2, 2.0 * math.cos(a2), cy + 2.0 * math.sin(a2)))


@compiled
def lr(x, y):
    """LR: left arc on (0, 1), then a right arc to the point (the shorter root)."""
    out = NONE
    for a, cx, cy in second_circles(x, y, 1.0):
        g = math.atan2(y - cy, x - cx)  # the point's direction from the second centre
        t, u = mod2pi(a + HALF_PI), mod2pi(a + math.pi - g)
        out = (t + u, t, u, g - HALF_PI) if t + u < out[0] else out  # false for nan
    return out


@compiled
def rl(x, y):
    """RL: right arc on (0, -1), then a left arc to the point (the shorter root)."""
    out = NONE
    for a, cx, cy in second_circles(x, y, -1.0):
        g = math.atan2(y - cy, x - cx)
        t, u = mod2pi(HALF_PI - a), mod2pi(g - a - math.pi)
        out = (t + u, t, u, g + HALF_PI) if t + u < out[0] else out
    return out


@compiled
def point_word(x: float, y: float):
    """Shortest path to the point (x, y), heading free: (length, word, t, u, heading), the
    arrival heading in this frame, not reduced; on a tie, the first of LS, RS, LR, RL."""
    best = shorter(shorter((math.inf, -1, 0.0, 0.0, 0.0), 0, ls(x, y)), 1, rs(x, y))
    if best[0] <= math.pi or min(x * x + (y - 1.0) ** 2, x * x + (y + 1.0) ** 2) > CC_MARGIN:
        return best  # an optimal CC path is longer than pi, and ends inside a circle
    return shorter(shorter(best, 2, lr(x, y)), 3, rl(x, y))


# -------------------------------------------------------------- global frame, any radius


@compiled
def to_local(x0, y0, psi0, x1, y1, radius):
    """(x1, y1) in the frame of the start (x0, y0, psi0), in radii."""
    s, c = math.sin(psi0), math.cos(psi0)
    dx, dy = x1 - x0, y1 - y0
    return (c * dx + s * dy) / radius, (-s * dx + c * dy) / radius


@compiled
def pose_solve(x0, y0, psi0, radius, x, y, psi):
    """Shortest path to a pose, global frame: (length, word, t, p, q) in length units."""
    lx, ly = to_local(x0, y0, psi0, x, y, radius)
    L, w, t, p, q = pose_word(lx, ly, psi - psi0)
    return L * radius, w, t * radius, p * radius, q * radius


@compiled
def point_solve(x0, y0, psi0, radius, x, y):
    """Shortest path to a point, global frame: (length, word, t, u, arrival heading)."""
    lx, ly = to_local(x0, y0, psi0, x, y, radius)
    L, w, t, u, h = point_word(lx, ly)
    return L * radius, w, t * radius, u * radius, wrap_pi(h + psi0)


@compiled
def pose_length(x0, y0, psi0, radius, x, y, psi):
    """Shortest length to the pose (x, y, psi), global frame, in length units."""
    return pose_solve(x0, y0, psi0, radius, x, y, psi)[0]


@compiled
def point_length(x0, y0, psi0, radius, x, y):
    """Shortest free-heading length to (x, y) and the arrival heading, global frame."""
    L, _, _, _, h = point_solve(x0, y0, psi0, radius, x, y)
    return L, h


def _pose_batch(start, goal, radius, out_len, out_word, out_seg):
    """Shortest paths to poses: lengths, words, segments (inputs flat: start (n, 3), goal
    (n, 3) or point (n, 2), radius (n,), as in the two loops below)."""
    for i in nb.prange(out_len.shape[0]):
        out_len[i], out_word[i], out_seg[i, 0], out_seg[i, 1], out_seg[i, 2] = pose_solve(
            start[i, 0], start[i, 1], start[i, 2], radius[i], goal[i, 0], goal[i, 1], goal[i, 2])


def _pose_length_batch(start, goal, radius, out_len):
    """Shortest lengths to poses."""
    for i in nb.prange(out_len.shape[0]):
        R = radius[i]
        lx, ly = to_local(start[i, 0], start[i, 1], start[i, 2], goal[i, 0], goal[i, 1], R)
        out_len[i] = pose_word(lx, ly, goal[i, 2] - start[i, 2])[0] * R


def _point_batch(start, point, radius, out_len, out_head, out_word, out_seg):
    """Shortest paths to points, heading free: lengths, arrival headings, words, segments."""
    for i in nb.prange(out_len.shape[0]):
        R = radius[i]
        lx, ly = to_local(start[i, 0], start[i, 1], start[i, 2], point[i, 0], point[i, 1], R)
        L, out_word[i], t, u, h = point_word(lx, ly)
        out_len[i], out_seg[i, 0], out_seg[i, 1] = L * R, t * R, u * R
        out_head[i] = wrap_pi(h + start[i, 2])


pose_batch = by_size(_pose_batch, 0)
pose_length_batch = by_size(_pose_length_batch, 0)
point_batch = by_size(_point_batch, 0)


def warmup() -> None:
    """Compile (or load from the cache) the batch kernels, serial and parallel."""
    s, g, r = np.zeros((1, 3)), np.ones((1, 3)), np.ones(1)
    for mode in ("serial", "parallel"):
        getattr(pose_batch, mode)(s, g, r, np.empty(1), np.empty(1, np.int64), np.empty((1, 3)))
        getattr(pose_length_batch, mode)(s, g, r, np.empty(1))
        getattr(point_batch, mode)(s, g[:, :2].copy(), r, np.empty(1), np.empty(1),
                                   np.empty(1, np.int64), np.empty((1, 2)))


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
