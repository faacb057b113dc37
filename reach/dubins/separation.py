"""Compiled evaluation of the distance between two Dubins motions, with interval bounds.

Frame: global; physical units. A motion is a Dubins path (start, radius, word kinds, segment
lengths) travelled from time ``t0`` at constant ``speed``; before t0 and after its end it
rests at its first / last configuration. This is the inner loop of the simulator's event
search (:func:`reach.dubins.events.first_crossing`), where numpy's per-call overhead on
arrays of a few hundred samples cost more than the arithmetic.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from reach.dubins import jit  # noqa: F401  (before the first cache=True kernel)
from reach.dubins import kernels as K

__all__ = ["separation_bounds"]


@nb.njit(cache=True, nogil=True)
def _states(ts, x, y, psi, radius, kinds, segs, t0, speed, out, moving):
    """Configurations at times ``ts`` into ``out``; ``moving[i]`` False where clipped."""
    n = ts.shape[0]
    total = 0.0
    for k in range(segs.shape[0]):
        total += segs[k]
    s = np.empty(n)
    for i in range(n):
        si = (ts[i] - t0) * speed
        moving[i] = 0.0 <= si <= total
        s[i] = si
    K.sample_path(x, y, psi, radius, kinds, segs, s, out)


@nb.njit(cache=True, nogil=True)
def _expansion_bound(dx, dy, wx, wy, h, accel):
    """Lower bound of |d + w s| - accel s^2 / 2 over s in [0, h] (see the caller)."""
    r = math.hypot(dx, dy)
    dw = dx * wx + dy * wy
    ww = wx * wx + wy * wy
    s = min(max(-dw / ww, 0.0), h) if ww > 0.0 else 0.0
    seg = math.hypot(dx + wx * s, dy + wy * s) - 0.5 * accel * h * h
    k = dw / r if r > 0.0 else 0.0
    lin = min(r, r + k * h - 0.5 * accel * h * h)
    return max(seg, lin)


@nb.njit(cache=True, nogil=True)
def separation_bounds(ts, a_path, a_time, b_path, b_time, has_b, offset, f, bound):
    """f(t) = |x_a(t) - x_b(t)| - offset at ``ts`` and a lower bound of f on each interval.

    ``a_path`` = (x, y, heading, radius), ``a_time`` = (t0, speed), with the word as
    ``kinds``/``segs`` arrays inside the tuples; ``has_b`` False measures from the origin.

    The bound of an interval [t_i, t_{i+1}] (width h) is the largest of: the Lipschitz
    bound (f_i + f_{i+1}) / 2 - L h / 2 (L the sum of the speeds); and, where both motions
    are moving on the whole interval (velocity continuous, |acceleration| <= speed^2 /
    radius), the second-order expansions from either end, |d + d' s| - A s^2 / 2 bounded
    below by the distance from the origin to the segment d + d' [0, h] less A h^2 / 2, or
    by |d| + k s - A s^2 / 2 with k = d.d' / |d| (|d + w s| >= |d| + k s by Cauchy-Schwarz)
    at its ends, which certifies the approach to a contact at an interval end.

    Parameters
    ----------
    ts : ndarray, shape (n,)
        Increasing times (time units), contiguous float64.
    a_path : tuple
        Motion a's path: (x, y, heading, radius, kinds, segs), global frame, lengths in
        length units; ``kinds`` int64 (+1 L, -1 R, 0 S), ``segs`` the segment lengths.
    a_time : tuple of float
        (t0, speed): the time motion a leaves its start and its speed (length / time).
    b_path, b_time : tuple
        Motion b, as ``a_path`` and ``a_time``; ignored when ``has_b`` is False (pass any
        motion of the same types, e.g. a's).
    has_b : bool
        False measures from the fixed origin instead of motion b.
    offset : float
        Subtracted from the distance (length): a sensing or target radius.
    f : ndarray, shape (n,)
        Output: f at ``ts`` (length), written in place.
    bound : ndarray, shape (n - 1,)
        Output: a lower bound of f on each interval [ts[i], ts[i + 1]] (length), in place.
    """
    ax, ay, apsi, arad, akinds, asegs = a_path
    at0, aspeed = a_time
    n = ts.shape[0]
    sa = np.empty((n, 3))
    ma = np.empty(n, dtype=np.bool_)
    _states(ts, ax, ay, apsi, arad, akinds, asegs, at0, aspeed, sa, ma)
    sb = np.zeros((n, 3))
    mb = np.ones(n, dtype=np.bool_)
    bspeed = 0.0
    accel = aspeed * aspeed / arad
    if has_b:
        bx, by, bpsi, brad, bkinds, bsegs = b_path
        bt0, bspeed = b_time
        _states(ts, bx, by, bpsi, brad, bkinds, bsegs, bt0, bspeed, sb, mb)
        accel += bspeed * bspeed / brad
    lip = aspeed + bspeed
    dx = np.empty(n)
    dy = np.empty(n)
    vx = np.empty(n)
    vy = np.empty(n)
    for i in range(n):
        dx[i] = sa[i, 0] - sb[i, 0]
        dy[i] = sa[i, 1] - sb[i, 1]
        vx[i] = aspeed * math.cos(sa[i, 2]) - bspeed * math.cos(sb[i, 2])
        vy[i] = aspeed * math.sin(sa[i, 2]) - bspeed * math.sin(sb[i, 2])
        f[i] = math.hypot(dx[i], dy[i]) - offset
    for i in range(n - 1):
        h = ts[i + 1] - ts[i]
        b = 0.5 * (f[i] + f[i + 1]) - 0.5 * lip * h
        if ma[i] and ma[i + 1] and mb[i] and mb[i + 1]:
            left = _expansion_bound(dx[i], dy[i], vx[i], vy[i], h, accel)
            right = _expansion_bound(dx[i + 1], dy[i + 1], -vx[i + 1], -vy[i + 1], h, accel)
            b = max(b, max(left, right) - offset)
        bound[i] = b
