"""Shortest length to poses in SIMD lanes: all six words, selects instead of branches.

:func:`reach._kernels.pose_word` skips words by lower bounds. On random pairs those
branches mispredict, and they keep its loop scalar. Here every pair evaluates every word
(of each CCC word only the long root, as pose_word does away from degenerate cases), and
each choice is a select, so LLVM vectorizes the loop: 4 doubles per AVX2 instruction.
The result is the same minimum over the same candidates, computed by the same expressions,
so it is pose_word's length bit for bit (tested).

Frame and units as in :mod:`reach._kernels`: the inputs are global poses and radii, the
output lengths are in the same length unit.

Some pairs are not done in lanes. They are flagged, and pose_word recomputes them after
each block:

- pairs near the degenerate configurations where pose_word tries both CCC roots (the gate
  on ``_SHORT_CCC_NEAR``);
- angles beyond the range of the branch-free sincos (``_SINCOS_MAX``), or non-finite ones.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from . import _kernels as K

TWO_PI = K.TWO_PI
HALF_PI = K.HALF_PI
BLOCK = 256  # pairs transposed to lanes at a time (7 rows of BLOCK doubles: stays in L1)

# numba-IR inlined into the lane loop and lowered with its flags: error_model="numpy", so
# a division is a division, not a test for zero that raises (a branch the loop vectorizer
# cannot if-convert)
_lane = nb.njit(cache=True, fastmath=False, nogil=True, error_model="numpy", inline="always")


def _in_lanes(f):
    """The kernels' scalar helper ``f`` (same source), numba-IR inlined into the lane loop."""
    return _lane(K.variant(f.py_func, "_lane"))


_mod2pi = _in_lanes(K.mod2pi)
_ccw_within = _in_lanes(K._ccw_within)
_wedge_sides = _in_lanes(K._wedge_sides)
_asin_ratio = _in_lanes(K._asin_ratio)

@_lane
def acos01_lanes(x: float) -> float:
    """:func:`reach._kernels.acos01` with its two ranges as selects (same values, bit for bit)."""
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
    sd = math.sqrt((1.0 - cd) * (1.0 + cd))
    c2 = (cd - sd) * (cd + sd)
    s2 = 2.0 * cd * sd
    if lrl:
        inner, outer = _wedge_sides(-(vy * cd + vx * sd), vx * cd - vy * sd,
                                    sb * s2 - cb * c2, -(sb * c2 + cb * s2))
    else:
        inner, outer = _wedge_sides(vy * cd - vx * sd, vx * cd + vy * sd,
                                    -(c2 * cb + s2 * sb), c2 * sb - s2 * cb)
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
        x = (c0 * dx + s0 * dy) / R  # as _kernels._to_local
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
        near = min(min(dm, min(abs(e2_lsr), abs(e2_rsl))), min(mb, mnb)) < K._SHORT_CCC_NEAR
        gate = near and dm <= 4.0 * (1.0 + K.CLIP_TOL)
        tame = abs(a) <= K._SINCOS_MAX and abs(b) <= K._SINCOS_MAX
        flag[j] = 1 if (gate or not tame) else 0


def _pose_length_lanes(start, goal, radius, out):
    """Batched shortest length to poses (length only); all inputs flat, same length n."""
    n = out.shape[0]
    for k in nb.prange((n + BLOCK - 1) // BLOCK):
        i0 = k * BLOCK
        m = min(BLOCK, n - i0)
        rows = np.empty((7, m))
        flag = np.empty(m, np.uint8)
        for j in range(m):  # to rows: the lane loop then loads 4 pairs at once
            i = i0 + j
            rows[0, j] = start[i, 0]
            rows[1, j] = start[i, 1]
            rows[2, j] = start[i, 2]
            rows[3, j] = goal[i, 0]
            rows[4, j] = goal[i, 1]
            rows[5, j] = goal[i, 2]
            rows[6, j] = radius[i]
        block = out[i0:i0 + m]
        _lengths_in_lanes(rows[0], rows[1], rows[2], rows[3], rows[4], rows[5], rows[6],
                          block, flag)
        for j in range(m):
            if flag[j]:
                i = i0 + j
                block[j] = K.pose_length(start[i, 0], start[i, 1], start[i, 2], radius[i],
                                         goal[i, 0], goal[i, 1], goal[i, 2])


pose_length_lanes = K._dispatch(_pose_length_lanes)
