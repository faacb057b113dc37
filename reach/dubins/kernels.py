"""Compiled scalar kernels for Dubins shortest paths (unit turning radius, local frame).

Frame: the start is at the origin heading along +x; the goal is given in that frame, with
lengths divided by the turning radius. A path is a word (``POSE_WORDS`` / ``POINT_WORDS``
index) and its segment lengths: arcs in radians (= arc length at unit radius), straights in
radii.

Numerical tolerances (stated, used everywhere):

- ``ANGLE_SNAP``: an arc within this of 2*pi (after reduction mod 2*pi) is a full-turn
  artefact of rounding at the wrap and is set to 0; the endpoint then moves by at most
  ``ANGLE_SNAP * radius``.
- ``CC_MARGIN``: CC words are tried only for points within this squared distance (in radii)
  of a turning-circle centre (CC is optimal only inside or on a circle).
- ``CLIP_TOL``: sqrt/acos arguments that leave their domain by at most this (relative) are
  clipped to the domain boundary; farther out the word is infeasible.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from reach.dubins.jit import by_size, compiled, compiled_inline

TWO_PI = 2.0 * math.pi
HALF_PI = 0.5 * math.pi
ANGLE_SNAP = 1e-10
CLIP_TOL = 1e-10
CC_MARGIN = (1.0 + 1e-6) ** 2  # squared distance (radii) from a circle centre
# short CCC roots are tried only this near (radii, squared radii, radians) to the
# degenerate configurations where the tolerances let them win (see pose_word)
_SHORT_CCC_NEAR = 1e-4
# mod b + mod -b (radians) below which b = 0 (mod 2 pi) to the rounding of the reduction
# (|b| up to ~100); see snap_turn
_TURN_ROUNDING = 1e-13

POSE_WORDS = ("LSL", "LSR", "RSL", "RSR", "RLR", "LRL")
POINT_WORDS = ("LS", "RS", "LR", "RL")

# compiled_inline, for helpers LLVM would not inline on its own (numba-IR inlining into each
# caller): also pose_word and to_local, which LLVM keeps as calls in the batch loops;
# inlined, the length-only loop loses the call overhead and the tuple through memory, and
# its instructions schedule across the frame change and the words (~8 ns/pair of ~165)


# atan on [0, 1] as Cephes: lo / hi on [0, 0.66], pi / 4 + atan((lo - hi) / (lo + hi)) above,
# by a rational approximation in w^2 (relative error below 2.2e-16); _QUARTER_PI_LO is the
# low part of pi / 4. No table: a lookup does not vectorize (reach.dubins.lanes).
_ATAN_P = (-8.750608600031904122785e-01, -1.615753718733365076637e01,
           -7.500855792314704667340e01, -1.228866684490136173410e02,
           -6.485021904942025371773e01)
_ATAN_Q = (2.485846490142306297962e01, 1.650270098316988542046e02,
           4.328810604912902668951e02, 4.853903996359136964868e02,
           1.945506571482613964425e02)
_QUARTER_PI_LO = 0.5 * 6.123233995736765886130e-17


@compiled_inline
def atan2_nonzero(y: float, x: float) -> float:
    """atan2 off the origin, without branches or tables; within 2 ulp of libm (tested).

    For finite arguments below 8e307 in magnitude (lo + hi must not overflow). At the
    origin it returns 0 whatever the zeros' signs (libm: +-0 or +-pi).
    """
    ax = abs(x)
    ay = abs(y)
    hi = max(ax, ay)
    lo = min(ax, ay)
    big = lo > 0.66 * hi
    w = (lo - hi if big else lo) / (lo + hi if big else hi)  # one division
    w = w if w == w else 0.0  # 0 / 0 at the origin
    w2 = w * w
    p = (((_ATAN_P[0] * w2 + _ATAN_P[1]) * w2 + _ATAN_P[2]) * w2 + _ATAN_P[3]) * w2 + _ATAN_P[4]
    q = ((((w2 + _ATAN_Q[0]) * w2 + _ATAN_Q[1]) * w2 + _ATAN_Q[2]) * w2 + _ATAN_Q[3]) * w2 \
        + _ATAN_Q[4]
    r = w + w * (w2 * p / q)
    r = (0.25 * math.pi + (r + _QUARTER_PI_LO)) if big else r
    r = HALF_PI - r if ay > ax else r
    r = math.pi - r if x < 0.0 else r
    return math.copysign(r, y)


@compiled
def atan2(y: float, x: float) -> float:
    """atan2 within 2 ulp of libm (checked in the tests), faster here; libm's signed zeros."""
    if x == 0.0 and y == 0.0:
        return math.atan2(y, x)  # the signed-zero conventions
    return atan2_nonzero(y, x)


# sin and cos together: reduction by k pi/2 in two parts (the first has 33 bits, so k times it
# is exact for |k| < 2^20) and fdlibm's polynomial kernels on [-pi/4, pi/4] (errors < 1 ulp).
_PIO2_1 = 1.57079632673412561417e+00
_PIO2_1T = 6.07710050650619224932e-11
_INV_PIO2 = 6.36619772367581382433e-01
_SINCOS_MAX = 1e5  # beyond this, libm (the reduction's error grows with k)


@compiled_inline
def sincos(a: float):
    """(sin a, cos a), within 1 ulp of libm plus 1e-20 absolute (checked in the tests).

    Branch-free for |a| <= 1e5 (libm's branches on the argument range mispredict on
    random angles); libm beyond that and for non-finite ``a``.
    """
    if not abs(a) <= _SINCOS_MAX:
        return math.sin(a), math.cos(a)
    return sincos_reduced(a)


@compiled_inline
def sincos_reduced(a: float):
    """:func:`sincos` for |a| <= ``_SINCOS_MAX`` only (no test of the range): branch-free."""
    k = np.floor(a * _INV_PIO2 + 0.5)
    r = a - k * _PIO2_1
    w = k * _PIO2_1T
    x = r - w
    y = (r - x) - w  # x + y = a - k pi/2
    # the polynomials in Estrin's scheme: shorter dependency chains than Horner's
    z = x * x
    zz = z * z
    v = z * x
    ps = (8.33333333332248946124e-03 + z * -1.98412698298579493134e-04) + zz * (
        (2.75573137070700676789e-06 + z * -2.50507602534068634195e-08)
        + zz * 1.58969099521155010221e-10)
    sn = x - ((z * (0.5 * y - v * ps) - y) - v * -1.66666666666666324348e-01)
    pc = z * ((4.16666666666666019037e-02 + z * -1.38888888888741095749e-03)
              + zz * 2.48015872894767294178e-05) + (zz * zz) * (
        (-2.75573143513906633035e-07 + z * 2.08757232129817482790e-09)
        + zz * -1.13596475577881948265e-11)
    hz = 0.5 * z
    om = 1.0 - hz
    cs = om + (((1.0 - om) - hz) + (z * pc - x * y))
    # quadrant k mod 4 = 2 h + o, applied by exact arithmetic: LLVM turns selects on it into
    # branches, mispredicted on random angles
    h2 = np.floor(k * 0.5)
    o = k - 2.0 * h2
    h = h2 - 2.0 * np.floor(k * 0.25)
    s1 = sn * (1.0 - o) - cs * (0.0 - o)  # exact (one term is +0), keeps sin(-0) = -0
    c1 = cs * (1.0 - o) + sn * o
    return s1 * (1.0 - 2.0 * h), c1 * (1.0 - 2.0 * abs(h - o))


# acos on [0, 1] by fdlibm's rational approximation of asin (errors < 1 ulp there)
_PIO2_LO = 6.12323399573676603587e-17


@compiled
def _asin_ratio(z: float) -> float:
    """fdlibm's R(z), asin(s) = s + s R(s^2) for s in [0, 1/2]."""
    p = z * (1.66666666666666657415e-01 + z * (-3.25565818622400915405e-01 + z * (
        2.01212532134862925881e-01 + z * (-4.00555345006794114027e-02 + z * (
            7.91534994289814532176e-04 + z * 3.47933107596021167570e-05)))))
    q = 1.0 + z * (-2.40339491173441421878e+00 + z * (2.02094576023350569471e+00 + z * (
        -6.88283971605453293030e-01 + z * 7.70381505559019352791e-02)))
    return p / q


@compiled
def acos01(x: float) -> float:
    """acos(x) for x in [0, 1], within 1 ulp of libm (checked in the tests), faster here.

    fdlibm's two ranges: pi/2 - asin(x) up to 1/2, 2 asin(sqrt((1 - x) / 2)) above
    (without fdlibm's split of the square root into high and low parts: still <= 1 ulp).
    """
    if x > 0.5:
        z = (1.0 - x) * 0.5
        s = math.sqrt(z)
        return 2.0 * (s + s * _asin_ratio(z))
    return HALF_PI - (x - (_PIO2_LO - x * _asin_ratio(x * x)))

@compiled
def mod2pi(a: float) -> float:
    """Reduce ``a`` to [0, 2*pi), snapping rounding artefacts at the wrap to 0."""
    # np.floor stays a float (math.floor's int costs two conversions); the product differs
    # from a / TWO_PI by an ulp, which moves the floor only within ~1e-15 of the wrap
    r = a - TWO_PI * np.floor(a * (1.0 / TWO_PI))
    if r >= TWO_PI - ANGLE_SNAP:
        return 0.0
    return r


@compiled
def _ccw_within(vx: float, vy: float, norm: float, c: float, s: float, m: float) -> bool:
    """Whether mod2pi(angle(v)) <= m, for m in [0, 2 pi) with (c, s) = (cos m, sin m).

    Decided by cross products, with the tolerance of ``mod2pi``'s snap (an angle within
    ANGLE_SNAP of the wedge's edges counts as inside), so no atan2 is needed.
    """
    tol = ANGLE_SNAP * norm
    cross_m = vx * s - vy * c  # > 0 when v is clockwise of e(m)
    # m <= pi: the two half-planes meet in the wedge [0, m] and, for m near 0, also in the
    # opposite ray; a non-negative component along the bisector e(0) + e(m) excludes it.
    # m > pi: the union of the half-planes. Both as one min / max compared once: branches
    # on m and on v (the short-circuit and / or) mispredict on random poses.
    inner = min(min(vy, cross_m), vx * (1.0 + c) + vy * s)
    outer = max(vy, cross_m)
    return (inner if m <= math.pi else outer) >= -tol


@compiled
def _wedge_sides(vx: float, vy: float, c: float, s: float):
    """_ccw_within's two sides (inner, outer) for (c, s) = (cos m, sin m), m not yet known.

    inner <= outer, so outer < -tol means outside whichever m <= pi or m > pi holds, and
    for sin m clearly > 0 (so m <= pi) inner < -tol does: the long CCC root's wedge test
    can then run before the acos that gives m (the same expressions as _ccw_within).
    """
    cross_m = vx * s - vy * c
    inner = min(min(vy, cross_m), vx * (1.0 + c) + vy * s)
    outer = max(vy, cross_m)
    return inner, outer


@compiled
def _octant(wx: float, wy: float) -> float:
    """Lower edge (a multiple of pi/4) of the octant of angle(w) in [0, 2 pi), no atan2.

    By rotations and float selects (branch-free). Bounds built on it allow 1e-9 for
    rounding and for ``mod2pi``'s snap of angles just below 2 pi to 0.
    """
    neg = wy < 0.0
    lo = math.pi if neg else 0.0
    ux = -wx if neg else wx
    uy = -wy if neg else wy
    left = ux < 0.0
    lo = lo + HALF_PI if left else lo
    ux, uy = (uy, -ux) if left else (ux, uy)
    return lo + 0.25 * math.pi if uy > ux else lo


@compiled
def _arc_pair_bound(wx: float, wy: float, m: float) -> float:
    """Lower bound of t + mod2pi(t - m), t = mod2pi(angle(w)), from the octant of w alone.

    For LSR (m = mod b) and RSL (m = mod -b, w mirrored) the arcs satisfy that relation, so
    a word can be skipped before its atan2. t + mod(t - m) is 2 t - m (+ 2 pi when t < m).
    """
    lo = _octant(wx, wy)
    a = lo - 1e-9
    hi = lo + 0.25 * math.pi + 1e-9
    up = 2.0 * a - m + TWO_PI  # t in [a, m)
    r = 2.0 * a - m if a >= m else (up if hi < m else min(up, m))
    if lo > 1.5 * math.pi + 0.5:  # last octant: t may snap to 0, then t + q = mod(-m)
        r = min(r, (TWO_PI - m if m > 0.0 else 0.0))
    return r - 1e-9


@compiled
def _long_ccc_bound(cd: float, c: float) -> float:
    """Lower bound of p + mod2pi(c + p), p = pi + 2 acos(cd), for cd in [0, 1], no acos.

    That is the long CCC root's length bound (t + q = mod(c + p) with c = b for LRL and
    -b for RLR), used to skip its acos and atan2. acos(cd) = 2 asin(s), s^2 = (1 - cd) / 2
    <= 1/2; asin's Taylor coefficients are positive and decreasing, so its terms to s^5
    bound it from below and the rest is at most (5/112) s^7 / (1 - s^2). Over the
    resulting interval [lo, hi] of p, p + mod(c + p) grows but for one drop at a wrap of
    c + p, after which it is at least the p of the wrap. 1e-9 covers rounding and the
    snap of mod2pi.
    """
    s2 = 0.5 * (1.0 - cd)
    s = math.sqrt(s2)
    head = s * (1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0)))
    tail = (5.0 / 112.0) * s * (s2 * s2 * s2) / (1.0 - s2)
    lo = math.pi + 4.0 * head  # p = pi + 4 asin(s)
    m = mod2pi(c + lo)
    if m + 4.0 * tail >= TWO_PI - 1e-9:  # c + p may wrap within [lo, hi]
        m = min(m, TWO_PI - m)
    return lo + m - 1e-9


@compiled
def _ccc_both_roots(lfx, lfy, rfx, rfy, b, best, bw, bt, bp, bq):
    """Both roots of both CCC words against the incumbent (best, bw, bt, bp, bq).

    For the rare pairs near the degenerate configurations where a short root can win
    (see pose_word); elsewhere only the long root is tried.
    """
    for w in (4, 5):  # RLR: right end circles, left middle; LRL: the mirror
        if best <= math.pi:
            break
        if w == 4:
            vx = rfx
            vy = rfy + 1.0
        else:
            vx = lfx
            vy = lfy - 1.0
        D = math.sqrt(vx * vx + vy * vy)
        if D > 4.0 * (1.0 + CLIP_TOL):
            continue
        cd = min(D / 4.0, 1.0)
        delta = math.acos(cd)
        base = -10.0  # atan2(v), computed once, only if a root survives its bound
        for sgn in (-1.0, 1.0):
            # Which root has the long middle arc: the sense of the turn from c1 - c2 to
            # c3 - c2 is -(e(a) x v) / 2 = sgn * D * sin(delta) / 2, so it is the sgn = +1
            # root for LRL and sgn = -1 for RLR. Below D = 1e-9 rounding decides the sign
            # of the cross product: it is evaluated as before.
            if D > 1e-9:
                cr = sgn
            else:
                sd = math.sin(delta)
                ux, uy = (vx / D, vy / D) if D > 0.0 else (1.0, 0.0)
                ex = ux * cd - sgn * uy * sd  # e(a), a = base + sgn * delta
                ey = uy * cd + sgn * ux * sd
                cr = (-ex) * (vy / 2.0 - ey) - (-ey) * (vx / 2.0 - ex)
            if w == 5:
                p = math.pi - 2.0 * delta if cr <= 0.0 else math.pi + 2.0 * delta
                tq = mod2pi(b + p)  # LRL heading: t - p + q = b (mod 2 pi)
            else:
                p = math.pi - 2.0 * delta if cr >= 0.0 else math.pi + 2.0 * delta
                tq = mod2pi(p - b)  # RLR heading: -t + p - q = b (mod 2 pi)
            if p + tq >= best:
                continue
            if base == -10.0:
                base = atan2(vy, vx)
            a = base + sgn * delta
            if w == 5:
                t = mod2pi(a + HALF_PI)
                q = mod2pi(b - t + p)
            else:
                t = mod2pi(HALF_PI - a)
                q = mod2pi(p - b - t)
            if t + p + q < best:
                best, bw, bt, bp, bq = t + p + q, w, t, p, q
    return best, bw, bt, bp, bq


@compiled_inline
def snap_turn(mb: float, mnb: float) -> float:
    """min(mod b, mod -b) where mod2pi may have snapped one of them (pose_word's gate).

    1 (not near) where mod b + mod -b <= _TURN_ROUNDING, i.e. b = 0 (mod 2 pi) to rounding:
    a snap there moves an LSL / RSR length by less than that, so no short CCC root can win
    by more (pairs with equal headings, common in structured inputs, keep the fast path).
    """
    return min(mb, mnb) if mb + mnb > _TURN_ROUNDING else 1.0


@compiled_inline
def long_root_wedge(vx: float, vy: float, cd: float, sb: float, cb: float, lrl: bool):
    """The long CCC root's wedge test sides (inner, outer) and sin(tq), before its acos.

    (vx, vy): goal circle centre less the start's (left circles for LRL, ``lrl``; right
    for RLR); cd = cos(delta) = D / 4; (sb, cb) = (sin b, cos b). From cos / sin of delta
    and 2 delta only, so no atan2 (see pose_word).
    """
    sd = math.sqrt((1.0 - cd) * (1.0 + cd))
    c2 = (cd - sd) * (cd + sd)
    s2 = 2.0 * cd * sd
    if lrl:
        # e(t) = e(a + pi/2), a = base + delta; e(tq) = -e(b + 2 delta)
        ctq = sb * s2 - cb * c2
        stq = -(sb * c2 + cb * s2)
        inner, outer = _wedge_sides(-(vy * cd + vx * sd), vx * cd - vy * sd, ctq, stq)
    else:
        # mirrored: e(-t) = e(a - pi/2), a = base - delta; e(tq) = -e(2 delta - b)
        ctq = -(c2 * cb + s2 * sb)
        stq = c2 * sb - s2 * cb
        inner, outer = _wedge_sides(vy * cd - vx * sd, vx * cd + vy * sd, ctq, stq)
    return inner, outer, stq


@compiled_inline
def pose_word(x: float, y: float, b: float, segments: bool):
    """Shortest path to the pose (x, y, b); returns (length, word, t, p, q).

    Words are evaluated in order of cost and skipped once a cheap lower bound reaches the
    best length; of each CCC word only the long root (middle arc > pi) is tried, except
    near the degenerate configurations where the tolerances let a short root win. With
    ``segments=False`` the arcs (t, q) of an LSL/RSR winner, and of an LRL/RLR winner
    from its long root, are not computed (returned as 0): the length p + t + q is known
    from a wedge test.
    """
    sb, cb = sincos(b)
    # goal circle centres (left, right); the start circles are (0, 1) and (0, -1)
    lfx = x - sb
    lfy = y + cb
    rfx = x + sb
    rfy = y - cb
    mb = mod2pi(b)
    mnb = mod2pi(-b)
    best = math.inf
    bw = -1
    bt = 0.0
    bp = 0.0
    bq = 0.0

    # LSL: t = mod(th), q = mod(b - th), so t + q = mod(b), or + 2 pi when mod(th) > mod(b).
    vx = lfx
    vy = lfy - 1.0
    p = math.sqrt(vx * vx + vy * vy)
    d_lrl = p  # LSL's straight is LRL's centre distance
    L = p + mb + (0.0 if _ccw_within(vx, vy, p, cb, sb, mb) else TWO_PI)
    if L < best:
        best, bw, bp = L, 0, p
    # RSR: mirror image: t + q = mod(-b), or + 2 pi when mod(-th) > mod(-b).
    vx = rfx
    vy = rfy + 1.0
    p = math.sqrt(vx * vx + vy * vy)
    d_rlr = p  # and RLR's
    L = p + mnb + (0.0 if _ccw_within(vx, -vy, p, cb, -sb, mnb) else TWO_PI)
    if L < best:
        best, bw, bp = L, 3, p
    # LSR / RSL: inner tangents (need centre distance >= 2); t - q = +-b (mod 2 pi) with
    # t, q >= 0, so t + q >= min(mod b, mod -b); the octant of the tangent direction gives
    # a tighter bound (_arc_pair_bound). Both often skip the atan2.
    turn = min(mb, mnb)
    vx = rfx
    vy = rfy - 1.0
    d2 = vx * vx + vy * vy - 4.0
    e2_lsr = d2  # ~0 near the LR / RL paths a short CCC root may give (see below)
    if d2 >= -4.0 * CLIP_TOL:
        p = math.sqrt(max(d2, 0.0))
        # in the frame of the straight the centre offset is (p, -2)
        wx = vx * p - 2.0 * vy
        wy = vy * p + 2.0 * vx
        if p + turn < best and p + _arc_pair_bound(wx, wy, mb) < best:
            th = atan2(wy, wx)
            t = mod2pi(th)
            q = mod2pi(th - b)
            if t + p + q < best:
                best, bw, bt, bp, bq = t + p + q, 1, t, p, q
    vx = lfx
    vy = lfy + 1.0
    d2 = vx * vx + vy * vy - 4.0
    e2_rsl = d2
    if d2 >= -4.0 * CLIP_TOL:
        p = math.sqrt(max(d2, 0.0))
        # centre offset (p, 2)
        wx = vx * p + 2.0 * vy
        wy = vy * p - 2.0 * vx
        if p + turn < best and p + _arc_pair_bound(wx, -wy, mnb) < best:
            th = atan2(wy, wx)
            t = mod2pi(-th)
            q = mod2pi(b - th)
            if t + p + q < best:
                best, bw, bt, bp, bq = t + p + q, 2, t, p, q

    # CCC words: the middle circle (centre c2) touches both end circles, |c2 - c1| = 2,
    # |c3 - c2| = 2. For centre distance D <= 4 the two roots c2 = c1 + 2 e(base +- delta),
    # cos(delta) = D / 4, have middle arcs pi - 2 delta (short) and pi + 2 delta (long); the
    # heading condition gives t + q from the middle arc, so each root's length is bounded
    # below before any atan2 (the long one, pi + 2 delta, even before the acos). An optimal
    # CCC has a middle arc > pi (Dubins 1957): nothing is tried once best <= pi, and a short
    # root is never strictly shorter than the optimum, which the other candidates give
    # exactly except where the tolerances decide them. Only there can a short root win:
    # - an end arc of ~2 pi - 1e-10 snapped to 0: the path is then LR or RL, with LSR's or
    #   RSL's centre distance within ~1e-10 of 2, possibly just outside CLIP_TOL;
    # - the goal circle on a start circle (D ~ 0 = LSL's or RSR's straight), where the
    #   LSL / RSR wedge test is decided by rounding (the direction of a ~1e-16 vector);
    # - b within ANGLE_SNAP of a multiple of 2 pi, where mod2pi's snap of mod(b) or mod(-b)
    #   to 0 makes LSL / RSR a full turn instead of 2 pi - |b|.
    #   (Not b = 0 mod 2 pi to rounding, where a snap moves a length by < 1e-13: snap_turn.)
    # Both roots are evaluated (_ccc_both_roots) within _SHORT_CCC_NEAR of those, far
    # beyond the ~1e-9 they need and hardly ever on random pairs; elsewhere the long one.
    # no CCC word at all when both centre distances exceed 4 (most far pairs): one
    # well-predicted branch instead of the gate and the loop's two tests
    dm = min(d_lrl, d_rlr)
    if dm > 4.0 * (1.0 + CLIP_TOL):
        pass
    elif min(dm, min(abs(e2_lsr), abs(e2_rsl)), snap_turn(mb, mnb)) < _SHORT_CCC_NEAR:
        best, bw, bt, bp, bq = _ccc_both_roots(lfx, lfy, rfx, rfy, b, best, bw, bt, bp, bq)
    else:
        for w in (4, 5):  # RLR: right end circles, left middle; LRL: the mirror
            if best <= math.pi:
                break
            if w == 4:
                vx = rfx
                vy = rfy + 1.0
                D = d_rlr
            else:
                vx = lfx
                vy = lfy - 1.0
                D = d_lrl
            if D > 4.0 * (1.0 + CLIP_TOL):
                continue
            cd = min(D / 4.0, 1.0)
            # the long root's p + mod(t + q) bounded below without acos (skips acos and
            # atan2), tested below together with the wedge test
            lb = _long_ccc_bound(cd, b if w == 5 else -b)
            # the long root, sgn = +1 for LRL and -1 for RLR (see _ccc_both_roots; here
            # D >= _SHORT_CCC_NEAR). t + q is tq, or tq + 2 pi when t > tq: decided by a
            # wedge test on the direction of t, from cos / sin of delta and 2 delta, so no
            # atan2 (t itself only for a winner's segments). The test's edges (t ~ 0 or
            # q ~ 0, i.e. an LR / RL path) are pairs with LSR's or RSL's d^2 - 4 ~ 0, which
            # take _ccc_both_roots: here t and q are well inside (0, 2 pi).
            inner, outer, stq = long_root_wedge(vx, vy, cd, sb, cb, w == 5)
            ntol = -ANGLE_SNAP * D  # minus _ccw_within's tolerance (norm D)
            # Before the acos (tq unknown, its cos / sin known): outside for sure when outer
            # fails, or when inner fails with sin(tq) > 1e-6 (then tq <= pi for sure: tq and
            # its sine are off by ~1e-15, mod2pi's snap moves tq by 1e-10). Then t + q =
            # tq + 2 pi and the length is >= lb + 2 pi: most roots that would lose after the
            # acos are skipped before it. Only a skip: the test that counts is the one below,
            # as before, on the same inner / outer. One branch for both bounds (lb and
            # lb + 2 pi): two mispredict more (~2 ns/pair near).
            if lb + (TWO_PI if (inner if stq > 1e-6 else outer) < ntol else 0.0) >= best:
                continue
            delta = acos01(cd)
            p = math.pi + 2.0 * delta
            if w == 5:
                tq = mod2pi(b + p)  # LRL heading: t - p + q = b (mod 2 pi)
            else:
                tq = mod2pi(p - b)  # RLR heading: -t + p - q = b (mod 2 pi)
            inside = (inner if tq <= math.pi else outer) >= ntol  # = _ccw_within(.., tq)
            L = p + tq + (0.0 if inside else TWO_PI)
            if L < best:
                best, bw, bt, bp, bq = L, w, delta, p, -1.0  # bq < 0: arcs still to find

    if bq < 0.0:  # a long CCC root won here: bt holds its delta, t + q = best - p
        if segments:
            if bw == 5:
                t = mod2pi(atan2(lfy - 1.0, lfx) + bt + HALF_PI)
            else:
                t = mod2pi(HALF_PI - (atan2(rfy + 1.0, rfx) - bt))
            tq = best - bp
            bt = min(t, tq)
            bq = tq - bt
        else:
            bt = 0.0
            bq = 0.0
    if segments and (bw == 0 or bw == 3):
        # the winner's arcs, consistent with the wedge test that fixed t + q
        if bw == 0:
            t = mod2pi(atan2(lfy - 1.0, lfx))
        else:
            t = mod2pi(-atan2(rfy + 1.0, rfx))
        tq = best - bp
        bt = min(t, tq)
        bq = tq - bt
    return best, bw, bt, bp, bq


@compiled
def point_word(x: float, y: float):
    """Shortest path to the point (x, y), final heading free.

    Returns (length, word, t, u, heading): ``t`` the first arc, ``u`` the second segment
    (straight for LS/RS, arc for LR/RL), ``heading`` the arrival heading (local frame).
    """
    best = math.inf
    bw = -1
    bt = 0.0
    bu = 0.0
    bh = 0.0
    # LS: tangent from the left circle (0, 1) to the point; offset (s, -1) in the
    # frame of the straight.
    # r2 = |q|^2 - 1 as x^2 + y (y -+ 2): without the cancellation of the 1s, which near
    # the start (|x|, |y| << 1) costs up to an ulp of 1 in r2, enough to put the straight
    # (s ~ |x|) 1e-9 long and the arc just below 2 pi instead of 0 (a full loop for a point
    # 2e-8 radii ahead)
    qx = x
    qy = y - 1.0
    r2 = x * x + y * (y - 2.0)
    if r2 >= -2.0 * CLIP_TOL:
        s = math.sqrt(max(r2, 0.0))
        th = atan2(qy * s + qx, qx * s - qy)
        t = mod2pi(th)
        if t + s < best:
            best, bw, bt, bu, bh = t + s, 0, t, s, th
    # RS: offset (s, 1).
    qx = x
    qy = y + 1.0
    r2 = x * x + y * (y + 2.0)
    if r2 >= -2.0 * CLIP_TOL:
        s = math.sqrt(max(r2, 0.0))
        wx = qx * s + qy
        wy = qy * s - qx
        lo = _octant(wx, -wy)  # t = mod(-th) >= lo, or 0 if snapped in the last octant
        if s + (lo - 1e-9 if lo < 1.5 * math.pi + 0.5 else 0.0) < best:
            th = atan2(wy, wx)
            t = mod2pi(-th)
            if t + s < best:
                best, bw, bt, bu, bh = t + s, 1, t, s, th
    # CC words (Bui et al. 1994): the second circle touches the first and passes through the
    # point, so its centre is 2 from the first centre and 1 from the point. CC is optimal
    # only for points inside (or on) a turning circle, with a second arc > pi; it is tried
    # for points within CC_MARGIN of a circle and only where it can beat best.
    if best <= math.pi or min(x * x + (y - 1.0) ** 2, x * x + (y + 1.0) ** 2) > CC_MARGIN:
        return best, bw, bt, bu, bh
    for w in (2, 3):
        cy = 1.0 if w == 2 else -1.0  # LR starts on the left circle, RL on the right
        qx = x
        qy = y - cy
        rho = math.sqrt(qx * qx + qy * qy)
        if rho < 1.0 - CLIP_TOL or rho > 3.0 * (1.0 + CLIP_TOL):
            continue
        cosd = (rho * rho + 3.0) / (4.0 * rho)
        delta = math.acos(min(cosd, 1.0))
        base = atan2(qy, qx)
        for sgn in (-1.0, 1.0):
            a = base + sgn * delta
            c2x = 2.0 * math.cos(a)
            c2y = cy + 2.0 * math.sin(a)
            g = atan2(y - c2y, x - c2x)
            if w == 2:
                t = mod2pi(a + HALF_PI)
                u = mod2pi(a + math.pi - g)
                h = g - HALF_PI
            else:
                t = mod2pi(HALF_PI - a)
                u = mod2pi(g - a - math.pi)
                h = g + HALF_PI
            if t + u < best:
                best, bw, bt, bu, bh = t + u, w, t, u, h
    return best, bw, bt, bu, bh


@compiled_inline
def to_local(x0, y0, psi0, x1, y1, radius):
    s, c = sincos(psi0)
    dx = x1 - x0
    dy = y1 - y0
    return (c * dx + s * dy) / radius, (-s * dx + c * dy) / radius


@compiled
def wrap_pi(a: float) -> float:
    """Reduce an angle to [-pi, pi)."""
    return a - TWO_PI * math.floor((a + math.pi) / TWO_PI)


def _pose_batch(start, goal, radius, out_len, out_word, out_seg):
    """Batched shortest length to poses; all inputs flat, same length n."""
    n = out_len.shape[0]
    for i in nb.prange(n):
        R = radius[i]
        lx, ly = to_local(start[i, 0], start[i, 1], start[i, 2], goal[i, 0], goal[i, 1], R)
        L, w, t, p, q = pose_word(lx, ly, goal[i, 2] - start[i, 2], True)
        out_len[i] = L * R
        out_word[i] = w
        out_seg[i, 0] = t * R
        out_seg[i, 1] = p * R
        out_seg[i, 2] = q * R


def _pose_length_batch(start, goal, radius, out_len):
    """Batched shortest length to poses, length only (the fast path)."""
    n = out_len.shape[0]
    for i in nb.prange(n):
        R = radius[i]
        lx, ly = to_local(start[i, 0], start[i, 1], start[i, 2], goal[i, 0], goal[i, 1], R)
        out_len[i] = pose_word(lx, ly, goal[i, 2] - start[i, 2], False)[0] * R


def _point_batch(start, point, radius, out_len, out_head, out_word, out_seg):
    """Batched shortest length to points with free final heading."""
    n = out_len.shape[0]
    for i in nb.prange(n):
        R = radius[i]
        lx, ly = to_local(start[i, 0], start[i, 1], start[i, 2], point[i, 0], point[i, 1], R)
        L, w, t, u, h = point_word(lx, ly)
        out_len[i] = L * R
        out_head[i] = wrap_pi(h + start[i, 2])
        out_word[i] = w
        out_seg[i, 0] = t * R
        out_seg[i, 1] = u * R


pose_batch = by_size(_pose_batch)
pose_length_batch = by_size(_pose_length_batch)
point_batch = by_size(_point_batch)


def warmup() -> None:
    """Compile (or load from cache) every kernel once."""
    from reach.dubins.lanes import point_lanes, pose_length_lanes  # it imports this module
    s = np.zeros((1, 3))
    g = np.ones((1, 3))
    r = np.ones(1)
    for mode in ("serial", "parallel"):
        getattr(pose_batch, mode)(s, g, r, np.empty(1), np.empty(1, np.int64), np.empty((1, 3)))
        getattr(pose_length_batch, mode)(s, g, r, np.empty(1))
        getattr(pose_length_lanes, mode)(s, g, r, np.empty(1))
        for point_kernel in (point_batch, point_lanes):
            getattr(point_kernel, mode)(s, g[:, :2].copy(), r, np.empty(1), np.empty(1),
                                        np.empty(1, np.int64), np.empty((1, 2)))


@compiled
def point_length(x0: float, y0: float, psi0: float, radius: float, x: float, y: float):
    """Scalar shortest free-heading length and arrival heading (global frame)."""
    lx, ly = to_local(x0, y0, psi0, x, y, radius)
    L, _, _, _, h = point_word(lx, ly)
    return L * radius, wrap_pi(h + psi0)


@compiled
def pose_length(x0: float, y0: float, psi0: float, radius: float, x: float, y: float,
                psi: float) -> float:
    """Scalar shortest length to a pose (global frame)."""
    lx, ly = to_local(x0, y0, psi0, x, y, radius)
    return pose_word(lx, ly, psi - psi0, False)[0] * radius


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
    """Configurations at arc lengths ``s`` (sorted or not, clipped to the path) along pieces
    that turn with sign ``signs[k]`` (+1 L, -1 R, 0 S) on radius ``radii[k]`` (ignored for
    straights) for lengths ``segs[k]``; headings unwrapped. Each point is integrated
    exactly from the start through the pieces it passes."""
    n = signs.shape[0]
    total = 0.0
    for k in range(n):
        total += segs[k]
    for i in range(s.shape[0]):
        si = min(max(s[i], 0.0), total)
        cx, cy, cp = x, y, psi
        acc = 0.0
        for k in range(n):
            seg = segs[k]
            last = k == n - 1
            d = si - acc
            step = d if (d < seg or last) else seg
            cx, cy, cp = advance(cx, cy, cp, signs[k], step, radii[k])
            if d < seg:
                break
            acc += seg
        out[i, 0] = cx
        out[i, 1] = cy
        out[i, 2] = cp


@compiled
def sample_path(x, y, psi, radius, kinds, segs, s, out):
    """:func:`sample_pieces` for a Dubins path: segments ``kinds`` (+1 L, -1 R, 0 S), every
    arc on ``radius``."""
    sample_pieces(x, y, psi, kinds, np.full(kinds.shape[0], radius), segs, s, out)


@compiled
def pose_solve(x0, y0, psi0, radius, x, y, psi):
    """Scalar shortest path to a pose (global frame): (length, word, t, p, q) in length."""
    lx, ly = to_local(x0, y0, psi0, x, y, radius)
    L, w, t, p, q = pose_word(lx, ly, psi - psi0, True)
    return L * radius, w, t * radius, p * radius, q * radius


@compiled
def point_solve(x0, y0, psi0, radius, x, y):
    """Scalar shortest path to a point (global frame): (length, word, t, u, heading)."""
    lx, ly = to_local(x0, y0, psi0, x, y, radius)
    L, w, t, u, h = point_word(lx, ly)
    return L * radius, w, t * radius, u * radius, wrap_pi(h + psi0)
