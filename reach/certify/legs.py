"""Compiled legs of the anchor field: the intruder's shortest leg from an anchor to a point,
its certified margin, and the anchors' paths polished to shortest paths.

Frame: whatever frame the intruder and the defender share; lengths, times, radians. The
intruder ``ia`` is a :class:`reach.certify.kernel_records.IntruderRecord`, the defender
``dfd`` a :class:`reach.certify.defender.DefenderRecord`; margins are certified by
:func:`reach.certify.piece_events.piece_margin`.
"""

from __future__ import annotations

import math

import numpy as np

from reach.certify.piece_events import NO_SEGMENT, piece_margin
from reach.dubins import kernels as K
from reach.dubins.jit import compiled


@compiled
def leg(ax, ay, apsi, RA, px, py):
    """The intruder's free-heading shortest path from (ax, ay, apsi) to (px, py) as two
    segments: (k1, l1, k2, l2, length)."""
    lx, ly = K.to_local(ax, ay, apsi, px, py, RA)
    L, w, t, u, _ = K.point_word(lx, ly)
    if w == 0:
        return 1, t * RA, 0, u * RA, L * RA
    if w == 1:
        return -1, t * RA, 0, u * RA, L * RA
    if w == 2:
        return 1, t * RA, -1, u * RA, L * RA
    return -1, t * RA, 1, u * RA, L * RA


POSE_KINDS = np.array([[1, 0, 1], [1, 0, -1], [-1, 0, 1], [-1, 0, -1], [-1, 1, -1], [1, -1, 1]],
                       dtype=np.int64)  # the order of reach.dubins.POSE_WORDS


@compiled
def polish(ia, dfd, ax, ay, apsi, at, am, n):
    """Replace anchors' lattice paths by the intruder's (``ia``) shortest path to the same
    pose.

    For each anchor (pose ax, ay, apsi, reached at time at with certified margin am) the
    shortest CSC/CCC path from the start is certified by :func:`piece_margin`; it replaces
    the lattice path when it is certified (> 0) and faster. Returns (times, margins, word
    index (-1: kept), segment lengths (m, 3)).
    """
    xA, yA, psiA, RA, nu = ia
    m = ax.shape[0]
    t_out = at.copy()
    m_out = am.copy()
    word = np.full(m, -1, np.int64)
    segs = np.zeros((m, 3))
    for i in range(m):
        lx, ly = K.to_local(xA, yA, psiA, ax[i], ay[i], RA)
        L, w, t, p, q = K.pose_word(lx, ly, apsi[i] - psiA)
        T = L * RA / nu
        if not T < at[i]:
            continue
        kk = POSE_KINDS[w]
        lower, _ = piece_margin((xA, yA, psiA), (kk[0], t * RA, kk[1], p * RA, kk[2], q * RA),
                                0.0, ia, dfd, n, 0.0)
        if lower > 0.0:
            t_out[i] = T
            m_out[i] = lower
            word[i] = w
            segs[i, 0] = t * RA
            segs[i, 1] = p * RA
            segs[i, 2] = q * RA
    return t_out, m_out, word, segs


@compiled
def leg_margin(anchor, ia, target, dfd, n_per_RD, floor):
    """min(am, certified margin of the intruder's (``ia``) shortest leg from an anchor state
    ``anchor`` = (ax, ay, apsi, t0, am) (reached at time t0 along a path of certified margin
    am) to the point ``target`` = (px, py, tdp), tdp = t_D(p)); returns -1e300 as soon as a
    bound shows it cannot beat ``floor``.

    Bounds: the end margin is tdp - (t0 + leg / nu) and the leg is at least the distance.
    ``n_per_RD``: inside samples per defender radius of leg length.
    """
    ax, ay, apsi, t0, am = anchor
    px, py, tdp = target
    RA = ia.radius
    nu = ia.speed
    d = math.hypot(px - ax, py - ay)
    if min(am, tdp - (t0 + d / nu)) <= floor:
        return -1e300
    k1, l1, k2, l2, L = leg(ax, ay, apsi, RA, px, py)
    if min(am, tdp - (t0 + L / nu)) <= floor:
        return -1e300
    n = max(2, int(math.ceil(L / dfd.radius * n_per_RD)))
    segs = (k1, l1, k2, l2, NO_SEGMENT, 0.0)
    lower, _ = piece_margin((ax, ay, apsi), segs, t0, ia, dfd, n, floor)
    return min(am, lower)


@compiled
def far(dx, dy, slack, floor, nu):
    """True when a leg of at least the distance |(dx, dy)| cannot end above ``floor``:
    slack - |d| / nu <= floor, with slack = t_D(p) - (the anchor's time). Decided without a
    square root, and only where the squares leave no doubt, so :func:`leg_margin`'s own
    test prunes the rest (a conservative pre-test: it drops no leg that test keeps)."""
    if slack <= floor:
        return True
    # the radius, inflated past any rounding of slack - floor
    r = nu * (slack - floor + 1e-12 * (1.0 + abs(slack) + abs(floor)))
    return dx * dx + dy * dy > r * r * (1.0 + 1e-9)
