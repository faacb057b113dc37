"""One collocation interval (:meth:`ocp.mesh.Mesh.interval`) against exact Dubins motion.

A straight (u = 0) is a polynomial in time, so its exact states satisfy the collocation
and continuity residuals to rounding; an arc (u != 0) is not, and its residuals shrink
like h^(degree + 1) with the interval duration h (the collocation polynomial's order).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

ca = pytest.importorskip("casadi")

from ocp.mesh import Mesh  # noqa: E402


def _exact(x0, u, t):
    """Unit-speed Dubins state after time t from x0 with constant turn rate u."""
    x, y, p = x0
    if u == 0:
        return np.array([x + t * math.cos(p), y + t * math.sin(p), p])
    q = p + u * t
    return np.array([x + (math.sin(q) - math.sin(p)) / u, y - (math.cos(q) - math.cos(p)) / u, q])


def _residuals(mesh, x0, u_val, h):
    u, xc, xe, points, res = mesh.interval(ca.SX, "t", ca.DM(x0), h)
    f = ca.Function("r", [u, xc, xe], [ca.vertcat(*res)])
    col = np.concatenate([_exact(x0, u_val, tau * h) for tau in mesh.tau[1:]])
    end = _exact(x0, u_val, h)
    assert len(points) == mesh.degree + 1 and len(res) == mesh.degree + 1
    return np.abs(np.asarray(f(u_val, col, end))).max()


@pytest.mark.parametrize("scheme", ["legendre", "radau"])
@pytest.mark.parametrize("degree", [3, 4, 6])
def test_straight_is_exact(scheme, degree):
    mesh = Mesh(4, degree, scheme)
    assert _residuals(mesh, (0.3, -1.2, 0.7), 0.0, 0.9) < 1e-13 * degree


@pytest.mark.parametrize("scheme", ["legendre", "radau"])
def test_arc_residuals_shrink_with_the_order(scheme):
    mesh = Mesh(4, 3, scheme)
    r1 = _residuals(mesh, (0.0, 0.0, 0.2), 1.0, 0.4)
    r2 = _residuals(mesh, (0.0, 0.0, 0.2), 1.0, 0.2)
    assert 1e-12 < r2 < r1
    assert math.log2(r1 / r2) > mesh.degree + 0.5  # order degree + 1, halving h


def test_bounds_match_the_variables():
    mesh = Mesh(2, 5)
    lo, hi = mesh.interval_bounds()
    u, xc, xe, _, _ = mesh.interval(ca.SX, "b", ca.DM([0, 0, 0]), 1.0)
    assert len(lo) == len(hi) == 1 + xc.numel() + xe.numel()
    assert (lo[0], hi[0]) == (-1.0, 1.0) and np.all(np.isinf(lo[1:]))


def _exact_coefficients(tau):
    """C and D in exact rational arithmetic on the (float) nodes: the oracle."""
    from fractions import Fraction

    t = [Fraction(v) for v in tau]
    n = len(t)
    C = np.empty((n, n))
    D = np.empty(n)
    for r in range(n):
        others = [s for s in range(n) if s != r]
        den = math.prod(t[r] - t[s] for s in others)
        D[r] = float(math.prod(1 - t[s] for s in others) / den)
        for j in range(n):
            # derivative of prod_{s != r} (x - t_s) at t_j: sum over the dropped factor
            num = sum(math.prod(t[j] - t[s] for s in others if s != q) for q in others)
            C[r, j] = float(num / den)
    return C, D


@pytest.mark.parametrize("scheme", ["legendre", "radau"])
@pytest.mark.parametrize("degree", range(3, 10))
def test_coefficients_match_exact_rational_arithmetic(scheme, degree):
    mesh = Mesh(2, degree, scheme)
    C, D = mesh.coefficients
    Ce, De = _exact_coefficients(mesh.tau)
    assert np.abs(C - Ce).max() <= 1e-13 * max(1.0, np.abs(Ce).max())
    assert np.abs(D - De).max() <= 1e-14 * max(1.0, np.abs(De).max())
