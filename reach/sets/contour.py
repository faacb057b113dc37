"""Boundaries of a planar set {f >= 0} given by a (possibly discontinuous) function f.

The set is located on a grid, its boundary cells are linked into closed loops by marching
squares (inside on the left, so outer loops run counter-clockwise and holes clockwise), and
every vertex is then moved onto the boundary by bisection on its grid edge. Bisection finds
the sign change whether ``f`` crosses zero continuously or jumps across it (as minimum-time
functions of Dubins vehicles do on turning circles); each vertex records which it was.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = ["Loop", "bisect_segments", "grid_loops", "vertex_normals"]

Field = Callable[[NDArray[np.float64]], NDArray[np.float64]]  # (..., 2) -> (...)

# CCW edge order around a cell: bottom, right, top, left; corner order a b c d
# (a bottom-left, b bottom-right, c top-right, d top-left).
_EDGE_CORNERS = ((0, 1), (1, 2), (2, 3), (3, 0))


def vertex_normals(vertices: NDArray[np.float64]) -> NDArray[np.float64]:
    """Unit normals at the vertices of a closed polygon: central differences rotated by
    -90 deg, so outward for a counter-clockwise loop (a :class:`Loop`'s outer boundary).

    Parameters
    ----------
    vertices : ndarray, shape (n, 2)
        The polygon's vertices in order, not repeated at the end (length).

    Returns
    -------
    ndarray, shape (n, 2)
        One unit normal per vertex (zero where a vertex's neighbours coincide).

    Examples
    --------
    >>> import numpy as np
    >>> from reach.sets import vertex_normals
    >>> square = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]])  # CCW
    >>> (vertex_normals(square) + 0.0).round(4).tolist()
    [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]]
    """
    t = np.roll(vertices, -1, axis=0) - np.roll(vertices, 1, axis=0)
    n = np.column_stack([t[:, 1], -t[:, 0]])
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)


@dataclass(frozen=True)
class Loop:
    """One closed boundary curve.

    Attributes
    ----------
    vertices : ndarray, shape (n, 2)
        Boundary points in order (not repeated at the end); the set lies to the left.
    residual : ndarray, shape (n,)
        |f| at each vertex: ~0 where the boundary is a level curve f = 0, large where f
        jumps across 0 (a discontinuity of f, e.g. on a turning circle).
    """

    vertices: NDArray[np.float64]
    residual: NDArray[np.float64]

    def __repr__(self) -> str:
        return (f"Loop({len(self.vertices)} vertices, signed area {self.signed_area:.6g}, "
                f"max residual {float(np.max(self.residual, initial=0.0)):.3g})")

    @property
    def signed_area(self) -> float:
        """Shoelace area: > 0 for an outer boundary, < 0 for a hole."""
        x, y = self.vertices[:, 0], self.vertices[:, 1]
        return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))

    @property
    def is_hole(self) -> bool:
        return self.signed_area < 0


def bisect_segments(
    f: Field, inside: NDArray[np.float64], outside: NDArray[np.float64], tol: float = 1e-13
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Bisect each segment [inside_k, outside_k] (f >= 0 at the first end, < 0 at the second)
    down to length ``tol`` (absolute); returns the final points (on the inside) and |f| there.

    Parameters
    ----------
    f : callable
        The field, (..., 2) points -> (...) values; the set is {f >= 0}.
    inside, outside : ndarray, shape (n, 2)
        Segment ends with f >= 0 and f < 0, in the field's frame and units.
    tol : float
        Final segment length (length, absolute).

    Returns
    -------
    points : ndarray, shape (n, 2)
        The final inside ends, within ``tol`` of the sign change.
    residual : ndarray, shape (n,)
        min(|f|) over the two final ends: ~0 on a level curve, large across a jump of f.
    """
    a = np.array(inside, dtype=float)
    b = np.array(outside, dtype=float)
    length = float(np.max(np.linalg.norm(b - a, axis=-1), initial=0.0))
    n_iter = int(np.ceil(np.log2(max(length, tol) / tol))) + 1
    for _ in range(n_iter):
        m = 0.5 * (a + b)
        ins = f(m) >= 0
        a = np.where(ins[..., None], m, a)
        b = np.where(ins[..., None], b, m)
    fa = f(a)
    fb = f(b)
    return a, np.minimum(np.abs(fa), np.abs(fb))


def grid_loops(
    f: Field,
    xs: NDArray[np.float64],
    ys: NDArray[np.float64],
    values: NDArray[np.float64] | None = None,
    tol: float = 1e-13,
) -> list[Loop]:
    """Closed boundary loops of {f >= 0} from a grid ``xs`` x ``ys``, refined by bisection.

    The grid must enclose the set (its outer rows and columns outside, f < 0); a set
    thinner than the grid spacing can be missed, so choose the spacing accordingly.

    Parameters
    ----------
    f : callable
        The field, (..., 2) points -> (...) values; the set is {f >= 0}.
    xs, ys : ndarray
        Increasing grid coordinates, in the field's frame and units.
    values : ndarray, shape (len(ys), len(xs)), optional
        f on the grid, when already computed.
    tol : float
        Bisection tolerance on each vertex (length).

    Returns
    -------
    list of Loop
        The boundary loops, set on the left (outer loops counter-clockwise, holes
        clockwise); empty for an empty set.

    Raises
    ------
    ValueError
        When the set touches the grid border.
    """
    X, Y = np.meshgrid(xs, ys)
    F = f(np.stack([X, Y], axis=-1)) if values is None else values
    inside = F >= 0
    if inside[0].any() or inside[-1].any() or inside[:, 0].any() or inside[:, -1].any():
        raise ValueError("grid_loops: the set touches the grid border; enlarge the grid")
    ny, nx = inside.shape
    # corner flags of each cell, shape (ny-1, nx-1, 4) in the order a b c d
    corners = np.stack(
        [inside[:-1, :-1], inside[:-1, 1:], inside[1:, 1:], inside[1:, :-1]], axis=-1
    )
    count = corners.sum(axis=-1)
    cells = np.argwhere((count > 0) & (count < 4))
    # saddle cells: decide by f at the cell centre whether the two inside corners join
    saddle = [
        (i, j)
        for i, j in cells
        if count[i, j] == 2 and corners[i, j, 0] == corners[i, j, 2]
    ]
    centre_inside = {}
    if saddle:
        sc = np.array(saddle)
        cpts = np.stack(
            [0.5 * (xs[sc[:, 1]] + xs[sc[:, 1] + 1]), 0.5 * (ys[sc[:, 0]] + ys[sc[:, 0] + 1])],
            axis=-1,
        )
        centre_inside = dict(zip(saddle, f(cpts) >= 0, strict=True))

    def edge_key(i: int, j: int, e: int) -> tuple[int, int, int]:
        # horizontal edges ('h' = 0) keyed by their left node, vertical (1) by their lower
        if e == 0:
            return (0, i, j)
        if e == 1:
            return (1, i, j + 1)
        if e == 2:
            return (0, i + 1, j)
        return (1, i, j)

    nxt: dict[tuple[int, int, int], tuple[int, int, int]] = {}
    for i, j in cells:
        c = corners[i, j]
        # crossings in CCW order, with their sense along the CCW walk
        out_edges = [e for e in range(4) if c[_EDGE_CORNERS[e][0]] and not c[_EDGE_CORNERS[e][1]]]
        in_edges = [e for e in range(4) if not c[_EDGE_CORNERS[e][0]] and c[_EDGE_CORNERS[e][1]]]
        if len(out_edges) == 1:
            pairs = [(out_edges[0], in_edges[0])]
        else:
            # saddle: an in->out crossing pairs with the previous crossing (corners apart) or
            # the next one (joined through the centre)
            step = 1 if centre_inside[(i, j)] else -1
            pairs = [(e, (e + step) % 4) for e in out_edges]
        for e0, e1 in pairs:
            nxt[edge_key(i, j, e0)] = edge_key(i, j, e1)

    # link into loops
    loops_keys: list[list[tuple[int, int, int]]] = []
    seen: set[tuple[int, int, int]] = set()
    for k0 in nxt:
        if k0 in seen:
            continue
        loop = []
        k = k0
        while k not in seen:
            seen.add(k)
            loop.append(k)
            k = nxt[k]
        loops_keys.append(loop)

    # refine all vertices at once: bisect each grid edge between its inside and outside node
    keys = [k for loop in loops_keys for k in loop]
    if not keys:
        return []
    kk = np.array(keys)
    i0, j0 = kk[:, 1], kk[:, 2]
    i1 = np.where(kk[:, 0] == 0, i0, i0 + 1)
    j1 = np.where(kk[:, 0] == 0, j0 + 1, j0)
    p0 = np.stack([xs[j0], ys[i0]], axis=-1)
    p1 = np.stack([xs[j1], ys[i1]], axis=-1)
    first_in = inside[i0, j0][:, None]
    pts, res = bisect_segments(f, np.where(first_in, p0, p1), np.where(first_in, p1, p0), tol)
    out = []
    start = 0
    for loop in loops_keys:
        n = len(loop)
        out.append(Loop(pts[start : start + n], res[start : start + n]))
        start += n
    return out
