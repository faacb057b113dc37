"""Batched shortest paths: a loop over many start-target pairs that LLVM vectorizes.

Inputs arrive as rows: start (n, 3), target (n, 3) poses or (n, 2) points, radius (n,)
(global frame, length units). Each thread copies ``BLOCK`` rows at a time into columns (one
row of ``cols`` per coordinate), which stay in the cache, and runs the words of
:mod:`reach.dubins.kernels` down the columns with every word evaluated: the loop has no
branch and no call, and LLVM runs 8 columns per AVX-512 instruction (4 with AVX2). A column
it cannot do (a heading beyond ``vecmath.SINCOS_MAX``) gets a nan length, and :func:`redo`
then does it with the C library's sine and cosine.

The optimizations (``dubins-defense bench`` measures the gain of each against the plain
form, in the same run):

- the vectorized loop, against the same words one row at a time (:func:`redo`);
- threads (:func:`reach.dubins.jit.in_threads`), against one;
- the block copy into columns, against a copy of all the inputs into a (7, n) array first
  (cache misses); a loop over the rows themselves, (n, 3) with interleaved coordinates,
  does not vectorize.

Threads rather than numba's ``parallel=True``, which compiles a second variant of each
batch.
"""

from __future__ import annotations

import math

import numpy as np

from reach.dubins.jit import compiled, in_threads, inlined, vectorized
from reach.dubins.kernels import point_path, point_solve, pose_path, pose_solve, rotate_in, wrap_pi
from reach.dubins.vecmath import SINCOS_MAX, sincos

BLOCK = 256
"""Rows per block: its columns (7 x 256 doubles) and results stay in the L1 / L2 cache."""


@inlined
def to_columns(cols, start, target, radius, first, m):
    """Rows ``first`` to ``first + m`` of the inputs into the columns of ``cols``."""
    w = target.shape[1]
    for k in range(m):
        j = first + k
        cols[0, k], cols[1, k], cols[2, k] = start[j, 0], start[j, 1], start[j, 2]
        for c in range(w):
            cols[3 + c, k] = target[j, c]
        cols[3 + w, k] = radius[j]


@inlined
def pose_columns(cols, res, m):
    """Shortest paths to poses down the columns: ``res`` rows length, word, t, p, q."""
    for i in range(np.uint64(m)):  # unsigned: no wraparound of i < 0, which LLVM would check
        x0, y0, h0, R, b = cols[0, i], cols[1, i], cols[2, i], cols[6, i], cols[5, i] - cols[2, i]
        s0, c0 = sincos(h0)
        sb, cb = sincos(b)
        L, t, p, q, w = pose_path(*rotate_in(x0, y0, s0, c0, cols[3, i], cols[4, i], R), sb, cb, b)
        res[0, i] = L * R if max(abs(h0), abs(b)) <= SINCOS_MAX else math.nan
        res[1, i], res[2, i], res[3, i], res[4, i] = w, t * R, p * R, q * R


@inlined
def point_columns(cols, res, m):
    """Shortest paths to points down the columns: ``res`` rows length, arrival heading
    (global frame, in [-pi, pi)), word, t, u."""
    for i in range(np.uint64(m)):
        x0, y0, h0, R = cols[0, i], cols[1, i], cols[2, i], cols[5, i]
        s0, c0 = sincos(h0)
        L, t, u, h, w = point_path(*rotate_in(x0, y0, s0, c0, cols[3, i], cols[4, i], R))
        res[0, i] = L * R if abs(h0) <= SINCOS_MAX else math.nan
        res[1, i], res[2, i], res[3, i], res[4, i] = wrap_pi(h + h0), w, t * R, u * R


@vectorized
def paths(start, target, radius, out, lo, hi):
    """Shortest paths for the rows ``lo`` to ``hi``: the first ``out.shape[0]`` result rows
    of :func:`pose_columns` (target (n, 3)) or :func:`point_columns` (target (n, 2)) into
    the columns of ``out`` (k, n)."""
    cols, res = np.empty((4 + target.shape[1], BLOCK)), np.empty((5, BLOCK))
    for first in range(lo, hi, BLOCK):
        m = min(BLOCK, hi - first)
        to_columns(cols, start, target, radius, first, m)
        if target.shape[1] == 3:
            pose_columns(cols, res, m)
        else:
            point_columns(cols, res, m)
        for r in range(out.shape[0]):
            for k in range(m):
                out[r, first + k] = res[r, k]


@compiled
def redo(start, target, radius, out, index):
    """:func:`paths` one row at a time, for the rows ``index``."""
    for i in index:
        x0, y0, h0, R = start[i, 0], start[i, 1], start[i, 2], radius[i]
        if target.shape[1] == 3:
            L, w, t, p, q = pose_solve(x0, y0, h0, R, target[i, 0], target[i, 1], target[i, 2])
            path = (L, float(w), t, p, q)
        else:
            L, w, t, u, h = point_solve(x0, y0, h0, R, target[i, 0], target[i, 1])
            path = (L, h, float(w), t, u)
        for r in range(out.shape[0]):
            out[r, i] = path[r]


def solve(start, target, radius, out) -> None:
    """The shortest paths of every row (``paths`` in threads from ``PARALLEL_MIN`` rows),
    then the rows it marked. The inputs read-only and C-ordered (one compilation)."""
    in_threads(paths, len(radius), start, target, radius, out)
    redo(start, target, radius, out, np.flatnonzero(np.isnan(out[0])))


def read_only(a):
    """A read-only view of ``a`` (the batches' inputs, so that views and copies share one
    compilation)."""
    v = a.view()
    v.flags.writeable = False
    return v


def warmup() -> None:
    """Compile (or load from the cache) the batches."""
    for width in (3, 2):
        start, target, radius = (read_only(np.ones(shape)) for shape in ((1, 3), (1, width), 1))
        solve(start, target, radius, np.empty((5, 1)))
        redo(start, target, radius, np.empty((5, 1)), np.zeros(1, np.int64))
