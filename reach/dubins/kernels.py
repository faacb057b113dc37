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

import numpy as np

from reach.dubins.jit import compiled, in_threads, inlined, vectorized
from reach.dubins.vecmath import SINCOS_MAX, acos, atan2, sin_cos, sincos

TWO_PI = 2.0 * math.pi
HALF_PI = 0.5 * math.pi
ANGLE_SNAP = 1e-10
CLIP_TOL = 1e-10
CC_MARGIN = (1.0 + 1e-6) ** 2
POSE_WORDS = ("LSL", "LSR", "RSL", "RSR", "RLR", "LRL")
POINT_WORDS = ("LS", "RS", "LR", "RL")
NONE = (math.inf, 0.0, 0.0, 0.0)  # (length, segments): an infeasible or skipped word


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
    """``path`` (length, 3 numbers) where ``ok``, else ``NONE``."""
    return path if ok else NONE


@inlined
def shorter(best, path):
    """The shorter of two (length, 3 numbers) paths; ``best`` on a tie (or a nan length)."""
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
def rlr(x, y, sb, cb, b):
    """RLR: a left middle circle touching both right circles (the shorter root);
    t + q = p - b (mod 2 pi). a: the direction to the middle centre."""
    base, delta = middle_circle(x + sb, y - cb + 1.0)
    a1, p1, a2, p2 = base - delta, math.pi + 2.0 * delta, base + delta, math.pi - 2.0 * delta
    t1, t2 = mod2pi(HALF_PI - a1), mod2pi(HALF_PI - a2)
    q1, q2 = mod2pi(p1 - b - t1), mod2pi(p2 - b - t2)
    return feasible(delta == delta, shorter((t1 + p1 + q1, t1, p1, q1), (t2 + p2 + q2, t2, p2, q2)))


@inlined
def lrl(x, y, sb, cb, b):
    """LRL: a right middle circle touching both left circles (the shorter root);
    t + q = b + p (mod 2 pi)."""
    base, delta = middle_circle(x - sb, y + cb - 1.0)
    a1, p1, a2, p2 = base + delta, math.pi + 2.0 * delta, base - delta, math.pi - 2.0 * delta
    t1, t2 = mod2pi(a1 + HALF_PI), mod2pi(a2 + HALF_PI)
    q1, q2 = mod2pi(b - t1 + p1), mod2pi(b - t2 + p2)
    return feasible(delta == delta, shorter((t1 + p1 + q1, t1, p1, q1), (t2 + p2 + q2, t2, p2, q2)))


@inlined
def csc_word(x, y, sb, cb, b):
    """The shortest CSC path: (length, word, t, p, q); on a tie, the first of LSL, RSR, LSR,
    RSL (the word an index into ``POSE_WORDS``)."""
    best = lsl(x, y, sb, cb, b) + (0.0,)
    best = shorter(best, rsr(x, y, sb, cb, b) + (3.0,))
    best = shorter(best, lsr(x, y, sb, cb, b) + (1.0,))
    return shorter(best, rsl(x, y, sb, cb, b) + (2.0,))


@inlined
def ccc_word(x, y, sb, cb, b):
    """The shortest CCC path: (length, word, t, p, q); RLR on a tie."""
    return shorter(rlr(x, y, sb, cb, b) + (4.0,), lrl(x, y, sb, cb, b) + (5.0,))


@inlined
def pose_path(x, y, sb, cb, b):
    """Shortest path to the pose (x, y, b) given sin b and cos b: (length, t, p, q, word).
    An optimal CCC path is longer than pi: CCC is taken only where no CSC path is that short."""
    csc, ccc = csc_word(x, y, sb, cb, b), ccc_word(x, y, sb, cb, b)
    return shorter(csc, ccc) if csc[0] > math.pi else csc


@compiled
def pose_word(x: float, y: float, b: float, segments: bool = True):
    """Shortest path to the pose (x, y, b): (length, word, t, p, q); on a tie, the first
    of LSL, RSR, LSR, RSL, RLR, LRL. ``segments`` is ignored (they are always computed)."""
    sb, cb = sin_cos(b)
    L, t, p, q, w = pose_path(x, y, sb, cb, b)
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
def lr(x, y):
    """LR: left arc on (0, 1), then a right arc to the point (the shorter root)."""
    (a1, cx1, cy1), (a2, cx2, cy2) = second_circles(x, y, 1.0)
    g1, g2 = atan2(y - cy1, x - cx1), atan2(y - cy2, x - cx2)  # the point from the centre
    t1, u1 = mod2pi(a1 + HALF_PI), mod2pi(a1 + math.pi - g1)
    t2, u2 = mod2pi(a2 + HALF_PI), mod2pi(a2 + math.pi - g2)
    return feasible(a1 == a1, shorter((t1 + u1, t1, u1, g1 - HALF_PI),
                                      (t2 + u2, t2, u2, g2 - HALF_PI)))


@inlined
def rl(x, y):
    """RL: right arc on (0, -1), then a left arc to the point (the shorter root)."""
    (a1, cx1, cy1), (a2, cx2, cy2) = second_circles(x, y, -1.0)
    g1, g2 = atan2(y - cy1, x - cx1), atan2(y - cy2, x - cx2)
    t1, u1 = mod2pi(HALF_PI - a1), mod2pi(g1 - a1 - math.pi)
    t2, u2 = mod2pi(HALF_PI - a2), mod2pi(g2 - a2 - math.pi)
    return feasible(a1 == a1, shorter((t1 + u1, t1, u1, g1 + HALF_PI),
                                      (t2 + u2, t2, u2, g2 + HALF_PI)))


@inlined
def cs_word(x, y):
    """The shortest CS path to the point: (length, t, u, heading, word); LS on a tie."""
    return shorter(ls(x, y) + (0.0,), rs(x, y) + (1.0,))


@inlined
def cc_needed(x, y, cs_length):
    """Whether a CC path can beat the CS one: it is longer than pi, and ends inside a circle."""
    return cs_length > math.pi and min(x * x + (y - 1.0) ** 2, x * x + (y + 1.0) ** 2) <= CC_MARGIN


@inlined
def point_path(x, y):
    """Shortest path to the point (x, y), heading free: (length, t, u, heading, word)."""
    cs = cs_word(x, y)
    cc = shorter(lr(x, y) + (2.0,), rl(x, y) + (3.0,))
    return shorter(cs, cc) if cc_needed(x, y, cs[0]) else cs


@compiled
def point_word(x: float, y: float):
    """Shortest path to the point (x, y), heading free: (length, word, t, u, heading), the
    arrival heading in this frame, not reduced; on a tie, the first of LS, RS, LR, RL."""
    L, t, u, h, w = point_path(x, y)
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


# The batches. A loop over columns of inputs (start x, y, heading, goal x, y[, heading],
# radius) is vectorized by LLVM: every word is evaluated, and the loop marks with a nan
# length each column it cannot do (a heading beyond SINCOS_MAX), which ``redo_*`` then does
# one by one with the C library's sin and cos. The inputs arrive as rows (start (n, 3) ...);
# each thread copies BLOCK of them at a time into columns, which stay in the cache.

BLOCK = 256


@inlined
def to_columns(cols, start, target, radius, first, m):
    """Rows ``first`` to ``first + m`` of the inputs into the columns of ``cols``."""
    w = target.shape[1]
    for k in range(m):
        j = first + k
        cols[0, k], cols[1, k], cols[2, k], cols[3 + w, k] = (start[j, 0], start[j, 1],
                                                              start[j, 2], radius[j])
        for c in range(w):
            cols[3 + c, k] = target[j, c]


@inlined
def from_columns(out, res, first, m):
    """The first ``out.shape[0]`` rows of the results ``res`` into ``out``'s columns."""
    for r in range(out.shape[0]):
        for k in range(m):
            out[r, first + k] = res[r, k]


@inlined
def pose_columns(cols, res, m):
    """Shortest paths to poses: ``res`` rows length, word, t, p, q (length units)."""
    for i in range(np.uint64(m)):  # unsigned: no wraparound of i < 0, which LLVM would check
        x0, y0, h0, R, b = cols[0, i], cols[1, i], cols[2, i], cols[6, i], cols[5, i] - cols[2, i]
        s0, c0 = sincos(h0)
        sb, cb = sincos(b)
        L, t, p, q, w = pose_path(*rotate_in(x0, y0, s0, c0, cols[3, i], cols[4, i], R), sb, cb, b)
        res[0, i] = L * R if max(abs(h0), abs(b)) <= SINCOS_MAX else math.nan
        res[1, i], res[2, i], res[3, i], res[4, i] = w, t * R, p * R, q * R


@inlined
def point_columns(cols, res, m):
    """Shortest paths to points: ``res`` rows length, arrival heading (global frame, in
    [-pi, pi)), word, t, u."""
    for i in range(np.uint64(m)):
        x0, y0, h0, R = cols[0, i], cols[1, i], cols[2, i], cols[5, i]
        s0, c0 = sincos(h0)
        L, t, u, h, w = point_path(*rotate_in(x0, y0, s0, c0, cols[3, i], cols[4, i], R))
        res[0, i] = L * R if abs(h0) <= SINCOS_MAX else math.nan
        res[1, i], res[2, i], res[3, i], res[4, i] = wrap_pi(h + h0), w, t * R, u * R


@vectorized
def pose_paths(start, goal, radius, out, lo, hi):
    """:func:`pose_columns` for the rows ``lo`` to ``hi`` of start (n, 3), goal (n, 3) and
    radius (n,), its first ``out.shape[0]`` results into ``out`` (k, n)."""
    cols, res = np.empty((7, BLOCK)), np.empty((5, BLOCK))
    for first in range(lo, hi, BLOCK):
        m = min(BLOCK, hi - first)
        to_columns(cols, start, goal, radius, first, m)
        pose_columns(cols, res, m)
        from_columns(out, res, first, m)


@vectorized
def point_paths(start, point, radius, out, lo, hi):
    """:func:`pose_paths` for points (n, 2) and :func:`point_columns`."""
    cols, res = np.empty((6, BLOCK)), np.empty((5, BLOCK))
    for first in range(lo, hi, BLOCK):
        m = min(BLOCK, hi - first)
        to_columns(cols, start, point, radius, first, m)
        point_columns(cols, res, m)
        from_columns(out, res, first, m)


@compiled
def redo_poses(start, goal, radius, out, index):
    """:func:`pose_paths` one row at a time, for the rows ``index``."""
    for i in index:
        L, w, t, p, q = pose_solve(start[i, 0], start[i, 1], start[i, 2], radius[i], goal[i, 0],
                                   goal[i, 1], goal[i, 2])
        path = (L, float(w), t, p, q)
        for r in range(out.shape[0]):
            out[r, i] = path[r]


@compiled
def redo_points(start, point, radius, out, index):
    """:func:`point_paths` one row at a time, for the rows ``index``."""
    for i in index:
        L, w, t, u, h = point_solve(start[i, 0], start[i, 1], start[i, 2], radius[i],
                                    point[i, 0], point[i, 1])
        path = (L, h, float(w), t, u)
        for r in range(out.shape[0]):
            out[r, i] = path[r]


def solve_rows(start, target, radius, out):
    """The shortest paths from the rows of ``start`` (n, 3) to ``target`` (n, 3) poses or
    (n, 2) points on ``radius`` (n,), the first ``out.shape[0]`` rows of the results into
    ``out``; in threads from ``PARALLEL_MIN`` rows, then the rows the loop marked."""
    loop, redo = (pose_paths, redo_poses) if target.shape[1] == 3 else (point_paths, redo_points)
    in_threads(loop, len(radius), start, target, radius, out)
    redo(start, target, radius, out, np.flatnonzero(np.isnan(out[0])))


def warmup() -> None:
    """Compile (or load from the cache) the batch kernels."""
    for width, redo in ((3, redo_poses), (2, redo_points)):
        start, target, radius = (read_only(np.ones(shape)) for shape in ((1, 3), (1, width), 1))
        solve_rows(start, target, radius, np.empty((5, 1)))
        redo(start, target, radius, np.empty((5, 1)), np.zeros(1, np.int64))


def read_only(a):
    """A read-only view of ``a``: the batches take their inputs read-only, so that one
    compilation serves views and copies alike."""
    v = a.view()
    v.flags.writeable = False
    return v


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
