"""Dubins batch kernels in SIMD lanes: every candidate word, selects instead of branches.

:func:`~reach.dubins.kernels.pose_word` and :func:`~reach.dubins.kernels.point_word` skip words by
bounds. On random inputs those branches mispredict, and they keep the batch loops scalar.
Here every pair evaluates every word it can need, and each choice is a select, so LLVM
vectorizes the loop: 4 doubles per AVX2 instruction. The result is the same choice among
the same candidates, computed by the same expressions, so it equals the scalar kernels'
bit for bit (tested).

- :data:`pose_length_lanes`: shortest length to poses (all six words; of each CCC word the
  long root, as pose_word away from degenerate cases).
- :data:`point_lanes`: shortest path to points, final heading free (LS and RS; CC words
  only inside or near a turning circle, left to point_word).

Frame and units as in :mod:`reach.dubins.kernels`: the inputs are global configurations and
radii, the outputs are lengths in the same unit and global headings.

Inputs are transposed to rows in blocks of :data:`BLOCK` (the (n, 3) arrays do not
vectorize). Some inputs are not done in lanes: they are flagged, and the scalar kernel
redoes them after each block:

- poses near the degenerate configurations where pose_word tries both CCC roots (the gate
  on ``_SHORT_CCC_NEAR``);
- points where point_word tries a CC word (within ``CC_MARGIN`` of a turning circle, with
  no CS path of length <= pi);
- start headings, or pose heading differences, beyond the branch-free sincos's range
  (``_SINCOS_MAX``), or non-finite.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from reach.dubins import jit  # noqa: F401  (before the first cache=True kernel)
from reach.dubins import kernels as K
from reach.dubins.jit import by_size, variant

TWO_PI = K.TWO_PI
HALF_PI = K.HALF_PI
BLOCK = 256  # inputs transposed to rows at a time (a few rows of BLOCK doubles: in L1)

# numba-IR inlined into the lane loop and lowered with its flags: error_model="numpy", so
# a division is a division, not a test for zero that raises (a branch the loop vectorizer
# cannot if-convert)
_lane = nb.njit(cache=True, fastmath=False, nogil=True, error_model="numpy", inline="always")


def _in_lanes(f):
    """The kernels' scalar helper ``f`` (same source), numba-IR inlined into the lane loop."""
    return _lane(variant(f.py_func, "_lane"))


_mod2pi = _in_lanes(K.mod2pi)
_ccw_within = _in_lanes(K._ccw_within)
_asin_ratio = _in_lanes(K._asin_ratio)
_wrap_pi = _in_lanes(K.wrap_pi)


@_lane
def acos01_lanes(x: float) -> float:
    """:func:`~reach.dubins.kernels.acos01` with its two ranges as selects (bit for bit)."""
    big = x > 0.5
    z = (1.0 - x) * 0.5 if big else x * x
    s = math.sqrt(z)
    r = _asin_ratio(z)
    return 2.0 * (s + s * r) if big else HALF_PI - (x - (K._PIO2_LO - x * r))


@_lane
def _long_root(vx, vy, D, sb, cb, b, lrl):
    """Length of the long root of LRL (``lrl``) or RLR: pose_word's, inf if infeasible.

    (vx, vy): centre of the goal's circle less the start's (both left for LRL, both right
    for RLR), D its norm; (sb, cb) = (sin b, cos b).
    """
    cd = min(D / 4.0, 1.0)
    inner, outer, _ = K.long_root_wedge(vx, vy, cd, sb, cb, lrl)
    p = math.pi + 2.0 * acos01_lanes(cd)
    tq = _mod2pi(b + p) if lrl else _mod2pi(p - b)
    inside = (inner if tq <= math.pi else outer) >= -K.ANGLE_SNAP * D
    L = p + tq + (0.0 if inside else TWO_PI)
    return L if D <= 4.0 * (1.0 + K.CLIP_TOL) else math.inf


@_lane
def _inner_tangent(vx, vy, b, lsr):
    """Length of LSR (``lsr``) or RSL from the centre offset (vx, vy); inf if infeasible.

    Returns (length, d^2 - 4): the second is the gate's distance to the LR / RL paths.
    """
    d2 = vx * vx + vy * vy - 4.0
    p = math.sqrt(max(d2, 0.0))
    if lsr:
        th = K.atan2_nonzero(vy * p + 2.0 * vx, vx * p - 2.0 * vy)
        L = _mod2pi(th) + p + _mod2pi(th - b)
    else:
        th = K.atan2_nonzero(vy * p - 2.0 * vx, vx * p + 2.0 * vy)
        L = _mod2pi(-th) + p + _mod2pi(b - th)
    return (L if d2 >= -4.0 * K.CLIP_TOL else math.inf), d2


@nb.njit(cache=True, fastmath=False, nogil=True, error_model="numpy")
def _lengths_in_lanes(x0, y0, psi0, x1, y1, psi1, radius, out, flag):
    """Shortest lengths for the pairs of one block (1-D contiguous rows); flag[j] = 1 marks
    a pair that pose_word must redo (see the module docstring)."""
    for j in range(out.shape[0]):
        R = radius[j]
        a = psi0[j]
        b = psi1[j] - a
        s0, c0 = K.sincos_reduced(a)
        dx = x1[j] - x0[j]
        dy = y1[j] - y0[j]
        x = (c0 * dx + s0 * dy) / R  # as _kernels.to_local
        y = (-s0 * dx + c0 * dy) / R
        sb, cb = K.sincos_reduced(b)
        lfx = x - sb  # goal circle centres, left and right
        lfy = y + cb
        rfx = x + sb
        rfy = y - cb
        mb = _mod2pi(b)
        mnb = _mod2pi(-b)
        # LSL and RSR: straight = centre distance, t + q by a wedge test
        d_lrl = math.sqrt(lfx * lfx + (lfy - 1.0) * (lfy - 1.0))
        d_rlr = math.sqrt(rfx * rfx + (rfy + 1.0) * (rfy + 1.0))
        best = d_lrl + mb + (0.0 if _ccw_within(lfx, lfy - 1.0, d_lrl, cb, sb, mb) else TWO_PI)
        L = d_rlr + mnb + (0.0 if _ccw_within(rfx, -(rfy + 1.0), d_rlr, cb, -sb, mnb)
                           else TWO_PI)
        best = L if L < best else best
        L, e2_lsr = _inner_tangent(rfx, rfy - 1.0, b, True)
        best = L if L < best else best
        L, e2_rsl = _inner_tangent(lfx, lfy + 1.0, b, False)
        best = L if L < best else best
        L = _long_root(rfx, rfy + 1.0, d_rlr, sb, cb, b, False)
        best = L if L < best else best
        L = _long_root(lfx, lfy - 1.0, d_lrl, sb, cb, b, True)
        best = L if L < best else best
        out[j] = best * R
        # pose_word's gate to _ccc_both_roots, and sincos_reduced's range
        dm = min(d_lrl, d_rlr)
        near = (min(min(dm, min(abs(e2_lsr), abs(e2_rsl))), K.snap_turn(mb, mnb))
                < K._SHORT_CCC_NEAR)
        gate = near and dm <= 4.0 * (1.0 + K.CLIP_TOL)
        tame = abs(a) <= K._SINCOS_MAX and abs(b) <= K._SINCOS_MAX
        flag[j] = 1 if (gate or not tame) else 0


@_lane
def _to_rows(start, target, radius, i0, m, n_rows):
    """Rows (start x, y, heading, target columns, radius, then spare rows) of the block of
    m inputs from i0: the lane loops load 4 inputs at once from contiguous rows."""
    rows = np.empty((n_rows, m))
    w = target.shape[1]
    for j in range(m):
        i = i0 + j
        for c in range(3):
            rows[c, j] = start[i, c]
        for c in range(w):
            rows[3 + c, j] = target[i, c]
        rows[3 + w, j] = radius[i]
    return rows


def _pose_length_lanes(start, goal, radius, out):
    """Batched shortest length to poses (length only); all inputs flat, same length n."""
    n = out.shape[0]
    for k in nb.prange((n + BLOCK - 1) // BLOCK):
        i0 = k * BLOCK
        m = min(BLOCK, n - i0)
        rows = _to_rows(start, goal, radius, i0, m, 7)
        flag = np.empty(m, np.uint8)
        block = out[i0:i0 + m]
        _lengths_in_lanes(rows[0], rows[1], rows[2], rows[3], rows[4], rows[5], rows[6],
                          block, flag)
        for j in range(m):
            if flag[j]:
                i = i0 + j
                block[j] = K.pose_length(start[i, 0], start[i, 1], start[i, 2], radius[i],
                                         goal[i, 0], goal[i, 1], goal[i, 2])


pose_length_lanes = by_size(_pose_length_lanes)


@nb.njit(cache=True, fastmath=False, nogil=True, error_model="numpy")
def _points_in_lanes(x0, y0, psi0, x1, y1, radius, length, heading, word, t, u, flag):
    """Shortest free-heading paths for the points of one block (1-D contiguous rows), as
    point_word's LS / RS; flag[j] = 1 marks a point that point_word must redo."""
    for j in range(length.shape[0]):
        R = radius[j]
        a = psi0[j]
        s0, c0 = K.sincos_reduced(a)
        dx = x1[j] - x0[j]
        dy = y1[j] - y0[j]
        x = (c0 * dx + s0 * dy) / R  # as _kernels.to_local
        y = (-s0 * dx + c0 * dy) / R
        # LS: tangent from the left circle (0, 1); offset (s, -1) in the straight's frame
        qy = y - 1.0
        d2_l = x * x + qy * qy  # squared distance to the circle's centre
        r2_l = x * x + y * (y - 2.0)  # d2_l - 1 without cancellation (as point_word)
        s_l = math.sqrt(max(r2_l, 0.0))
        th_l = K.atan2_nonzero(qy * s_l + x, x * s_l - qy)
        t_l = _mod2pi(th_l)
        L_l = t_l + s_l if r2_l >= -2.0 * K.CLIP_TOL else math.inf
        # RS: offset (s, 1)
        qy = y + 1.0
        d2_r = x * x + qy * qy
        r2_r = x * x + y * (y + 2.0)
        s_r = math.sqrt(max(r2_r, 0.0))
        th_r = K.atan2_nonzero(qy * s_r - x, x * s_r + qy)
        t_r = _mod2pi(-th_r)
        L_r = t_r + s_r if r2_r >= -2.0 * K.CLIP_TOL else math.inf
        right = L_r < L_l  # point_word keeps LS on a tie
        best = L_r if right else L_l
        length[j] = best * R
        heading[j] = _wrap_pi((th_r if right else th_l) + a)
        word[j] = 1 if right else 0
        t[j] = (t_r if right else t_l) * R
        u[j] = (s_r if right else s_l) * R
        cc = best > math.pi and min(d2_l, d2_r) <= K.CC_MARGIN  # point_word's CC condition
        flag[j] = 1 if (cc or not abs(a) <= K._SINCOS_MAX) else 0


def _point_lanes(start, point, radius, out_len, out_head, out_word, out_seg):
    """Batched shortest paths to points, final heading free; all inputs flat, same length n.
    The outputs as :func:`reach.dubins.kernels.point_batch`'s."""
    n = out_len.shape[0]
    for k in nb.prange((n + BLOCK - 1) // BLOCK):
        i0 = k * BLOCK
        m = min(BLOCK, n - i0)
        rows = _to_rows(start, point, radius, i0, m, 8)  # rows 6, 7: the segments
        word = np.empty(m, np.int64)
        flag = np.empty(m, np.uint8)
        _points_in_lanes(rows[0], rows[1], rows[2], rows[3], rows[4], rows[5],
                         out_len[i0:i0 + m], out_head[i0:i0 + m], word, rows[6], rows[7],
                         flag)
        for j in range(m):
            i = i0 + j
            if flag[j]:
                L, w, t, u, h = K.point_solve(start[i, 0], start[i, 1], start[i, 2],
                                              radius[i], point[i, 0], point[i, 1])
                out_len[i] = L
                out_head[i] = h
                out_word[i] = w
                out_seg[i, 0] = t
                out_seg[i, 1] = u
            else:
                out_word[i] = word[j]
                out_seg[i, 0] = rows[6, j]
                out_seg[i, 1] = rows[7, j]


point_lanes = by_size(_point_lanes)
