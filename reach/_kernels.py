"""Compiled scalar kernels for Dubins shortest paths (unit turning radius, local frame).

Frame: the start is at the origin heading along +x; the goal is given in that frame, with
lengths divided by the turning radius. A path is a word (``POSE_WORDS`` / ``POINT_WORDS``
index) and its segment lengths: arcs in radians (= arc length at unit radius), straights in
radii.

Numerical tolerances (stated, used everywhere):

- ``ANGLE_SNAP``: an arc within this of 2*pi (after reduction mod 2*pi) is a full-turn
  artefact of rounding at the wrap and is set to 0; the endpoint then moves by at most
  ``ANGLE_SNAP * radius``.
- ``CLIP_TOL``: sqrt/acos arguments that leave their domain by at most this (relative) are
  clipped to the domain boundary; farther out the word is infeasible.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

TWO_PI = 2.0 * math.pi
HALF_PI = 0.5 * math.pi
ANGLE_SNAP = 1e-10
CLIP_TOL = 1e-10

POSE_WORDS = ("LSL", "LSR", "RSL", "RSR", "RLR", "LRL")
POINT_WORDS = ("LS", "RS", "LR", "RL")

_jit = nb.njit(cache=True, fastmath=False, nogil=True)


@_jit
def mod2pi(a: float) -> float:
    """Reduce ``a`` to [0, 2*pi), snapping rounding artefacts at the wrap to 0."""
    r = a - TWO_PI * math.floor(a / TWO_PI)
    if r >= TWO_PI - ANGLE_SNAP:
        return 0.0
    return r


@_jit
def pose_word(x: float, y: float, b: float, bound: float):
    """Shortest path to the pose (x, y, b); returns (length, word, t, p, q).

    ``bound``: words whose lower bound is not below it are skipped (pass ``inf`` for none).
    Returns word -1 and length inf if no word beats ``bound``.
    """
    sb = math.sin(b)
    cb = math.cos(b)
    best = bound
    bw = -1
    bt = 0.0
    bp = 0.0
    bq = 0.0
    # goal circle centres (left, right) and start circle centres (0, 1), (0, -1)
    lfx = x - sb
    lfy = y + cb
    rfx = x + sb
    rfy = y - cb

    # LSL: outer tangent between the left circles; t + q = mod(b) or + 2 pi.
    vx = lfx
    vy = lfy - 1.0
    p = math.sqrt(vx * vx + vy * vy)
    if p + mod2pi(b) < best:
        th = math.atan2(vy, vx)
        t = mod2pi(th)
        q = mod2pi(b - th)
        L = t + p + q
        if L < best:
            best, bw, bt, bp, bq = L, 0, t, p, q
    # RSR
    vx = rfx
    vy = rfy + 1.0
    p = math.sqrt(vx * vx + vy * vy)
    if p + mod2pi(-b) < best:
        th = math.atan2(vy, vx)
        t = mod2pi(-th)
        q = mod2pi(th - b)
        L = t + p + q
        if L < best:
            best, bw, bt, bp, bq = L, 3, t, p, q
    # LSR: inner tangent, left start circle to right goal circle; in the frame of the
    # straight, the centre offset is (p, -2).
    vx = rfx
    vy = rfy - 1.0
    d2 = vx * vx + vy * vy - 4.0
    if d2 >= -4.0 * CLIP_TOL:
        p = math.sqrt(max(d2, 0.0))
        if p < best:
            th = math.atan2(vy * p + 2.0 * vx, vx * p - 2.0 * vy)
            t = mod2pi(th)
            q = mod2pi(th - b)
            L = t + p + q
            if L < best:
                best, bw, bt, bp, bq = L, 1, t, p, q
    # RSL: centre offset (p, 2) in the frame of the straight.
    vx = lfx
    vy = lfy + 1.0
    d2 = vx * vx + vy * vy - 4.0
    if d2 >= -4.0 * CLIP_TOL:
        p = math.sqrt(max(d2, 0.0))
        if p < best:
            th = math.atan2(vy * p - 2.0 * vx, vx * p + 2.0 * vy)
            t = mod2pi(-th)
            q = mod2pi(b - th)
            L = t + p + q
            if L < best:
                best, bw, bt, bp, bq = L, 2, t, p, q
    # CCC words: the middle circle touches both end circles; both roots are tried.
    # RLR: right circles (0, -1) and (rfx, rfy); middle circle is a left circle.
    vx = rfx
    vy = rfy + 1.0
    D = math.sqrt(vx * vx + vy * vy)
    if D <= 4.0 * (1.0 + CLIP_TOL):
        base = math.atan2(vy, vx)
        delta = math.acos(min(D / 4.0, 1.0))
        for sgn in (-1.0, 1.0):
            a = base + sgn * delta
            c2x = 2.0 * math.cos(a)
            c2y = -1.0 + 2.0 * math.sin(a)
            g = math.atan2(rfy - c2y, rfx - c2x)
            t = mod2pi(HALF_PI - a)
            p = mod2pi(g - a - math.pi)
            q = mod2pi(g + HALF_PI - b)
            L = t + p + q
            if L < best:
                best, bw, bt, bp, bq = L, 4, t, p, q
    # LRL: left circles (0, 1) and (lfx, lfy); middle circle is a right circle.
    vx = lfx
    vy = lfy - 1.0
    D = math.sqrt(vx * vx + vy * vy)
    if D <= 4.0 * (1.0 + CLIP_TOL):
        base = math.atan2(vy, vx)
        delta = math.acos(min(D / 4.0, 1.0))
        for sgn in (-1.0, 1.0):
            a = base + sgn * delta
            c2x = 2.0 * math.cos(a)
            c2y = 1.0 + 2.0 * math.sin(a)
            g = math.atan2(lfy - c2y, lfx - c2x)
            t = mod2pi(a + HALF_PI)
            p = mod2pi(a + math.pi - g)
            q = mod2pi(b - g - 1.5 * math.pi)
            L = t + p + q
            if L < best:
                best, bw, bt, bp, bq = L, 5, t, p, q
    return best, bw, bt, bp, bq


@_jit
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
    qx = x
    qy = y - 1.0
    r2 = qx * qx + qy * qy - 1.0
    if r2 >= -2.0 * CLIP_TOL:
        s = math.sqrt(max(r2, 0.0))
        th = math.atan2(qy * s + qx, qx * s - qy)
        t = mod2pi(th)
        if t + s < best:
            best, bw, bt, bu, bh = t + s, 0, t, s, th
    # RS: offset (s, 1).
    qx = x
    qy = y + 1.0
    r2 = qx * qx + qy * qy - 1.0
    if r2 >= -2.0 * CLIP_TOL:
        s = math.sqrt(max(r2, 0.0))
        th = math.atan2(qy * s - qx, qx * s + qy)
        t = mod2pi(-th)
        if t + s < best:
            best, bw, bt, bu, bh = t + s, 1, t, s, th
    # CC words (Bui et al. 1994): the second circle touches the first and passes through the
    # point, so its centre is 2 from the first centre and 1 from the point.
    for w in (2, 3):
        cy = 1.0 if w == 2 else -1.0  # LR starts on the left circle, RL on the right
        qx = x
        qy = y - cy
        rho = math.sqrt(qx * qx + qy * qy)
        if rho < 1.0 - CLIP_TOL or rho > 3.0 * (1.0 + CLIP_TOL):
            continue
        cosd = (rho * rho + 3.0) / (4.0 * rho)
        delta = math.acos(min(cosd, 1.0))
        base = math.atan2(qy, qx)
        for sgn in (-1.0, 1.0):
            a = base + sgn * delta
            c2x = 2.0 * math.cos(a)
            c2y = cy + 2.0 * math.sin(a)
            g = math.atan2(y - c2y, x - c2x)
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


@_jit
def _to_local(x0, y0, psi0, x1, y1, radius):
    c = math.cos(psi0)
    s = math.sin(psi0)
    dx = x1 - x0
    dy = y1 - y0
    return (c * dx + s * dy) / radius, (-s * dx + c * dy) / radius


@_jit
def wrap_pi(a: float) -> float:
    """Reduce an angle to [-pi, pi)."""
    return a - TWO_PI * math.floor((a + math.pi) / TWO_PI)


@nb.njit(cache=True, parallel=True, nogil=True)
def pose_batch(start, goal, radius, out_len, out_word, out_seg):
    """Batched shortest length to poses; all inputs flat, same length n."""
    n = out_len.shape[0]
    for i in nb.prange(n):
        R = radius[i]
        lx, ly = _to_local(start[i, 0], start[i, 1], start[i, 2], goal[i, 0], goal[i, 1], R)
        L, w, t, p, q = pose_word(lx, ly, goal[i, 2] - start[i, 2], math.inf)
        out_len[i] = L * R
        out_word[i] = w
        out_seg[i, 0] = t * R
        out_seg[i, 1] = p * R
        out_seg[i, 2] = q * R


@nb.njit(cache=True, parallel=True, nogil=True)
def pose_length_batch(start, goal, radius, out_len):
    """Batched shortest length to poses, length only (the fast path)."""
    n = out_len.shape[0]
    for i in nb.prange(n):
        R = radius[i]
        lx, ly = _to_local(start[i, 0], start[i, 1], start[i, 2], goal[i, 0], goal[i, 1], R)
        out_len[i] = pose_word(lx, ly, goal[i, 2] - start[i, 2], math.inf)[0] * R


@nb.njit(cache=True, parallel=True, nogil=True)
def point_batch(start, point, radius, out_len, out_head, out_word, out_seg):
    """Batched shortest length to points with free final heading."""
    n = out_len.shape[0]
    for i in nb.prange(n):
        R = radius[i]
        lx, ly = _to_local(start[i, 0], start[i, 1], start[i, 2], point[i, 0], point[i, 1], R)
        L, w, t, u, h = point_word(lx, ly)
        out_len[i] = L * R
        out_head[i] = wrap_pi(h + start[i, 2])
        out_word[i] = w
        out_seg[i, 0] = t * R
        out_seg[i, 1] = u * R


def warmup() -> None:
    """Compile (or load from cache) every kernel once."""
    s = np.zeros((1, 3))
    g = np.ones((1, 3))
    r = np.ones(1)
    pose_batch(s, g, r, np.empty(1), np.empty(1, np.int64), np.empty((1, 3)))
    pose_length_batch(s, g, r, np.empty(1))
    point_batch(s, g[:, :2].copy(), r, np.empty(1), np.empty(1), np.empty(1, np.int64),
                np.empty((1, 2)))
