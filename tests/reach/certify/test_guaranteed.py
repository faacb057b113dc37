"""Tests for reach.certify.guaranteed (the lattice G), reach.certify.breach, and the OCP check.

Oracles: the closed-form minimum times (G is inside C), exact re-certification of every
reported path by :func:`reach.certify.certificate.path_margin`, the intruder's own shortest paths
(a point they certify must lie in G), the translation property G(r) = G(0) + (r, 0) behind
the guaranteed r_D*, and the path-constrained OCP of :mod:`ocp.certified` on a few points.
Small lattices (h = 0.1, K = 16), seeded samples.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

from reach.certify import defender_kernels as KL
from reach.certify.breach_candidates import truncate_at_disk
from reach.certify.certificate import path_margin
from reach.certify.defender import DefenderModel
from reach.certify.guaranteed import LatticeResolution
from reach.dubins import (
    CurvaturePath,
    DubinsTimeField,
    length_to_point,
    path_to_point,
    time_to_point,
)
from reach.game import analyze_guaranteed, head_on, head_on_breach, head_on_guaranteed
from reach.game.engagement import engagement_radius
from reach.params import GameParams

P = GameParams.paper()
RES = LatticeResolution(0.1, 16)
R_PAPER = 25 / 3  # the paper's engagement radius (head-on reading)
FD = DubinsTimeField(1.0, P.omega_D)
OTHER = GameParams(r_T=5.358, rho_T=12.648, rho_A=4.915, nu=0.606, omega_A=1.803,
                   omega_D=1.187)


@functools.cache
def region(which="paper"):
    if which == "paper":
        return head_on_guaranteed(head_on(P, R_PAPER), RES)
    return head_on_guaranteed(head_on(OTHER, 3.0), RES)


@pytest.mark.slow
@pytest.mark.parametrize("which", ["paper", "other"])
def test_G_is_inside_C(which):
    g = region(which)
    params = P if which == "paper" else OTHER
    pts = g.states.node_positions()
    tA, _ = length_to_point(np.asarray(g.xi_A), pts, params.R_A)
    tA = tA / params.nu
    tD, _ = FD.__class__(1.0, params.omega_D)(g.xi_D, pts)
    s = g.states.times
    assert np.all(tA <= s + 1e-9)  # the node is reached at s, never before the minimum time
    assert np.all(s < tD)  # ... and strictly before the defender can be there
    assert not g.truncated


@pytest.mark.parametrize("which", ["paper", "other"])
def test_lattice_paths_are_certified_exactly(which):
    g = region(which)
    params = P if which == "paper" else OTHER
    fD = DubinsTimeField(1.0, params.omega_D)
    rng = np.random.default_rng(11)
    for i in rng.choice(g.n_states, 40, replace=False):
        path = g.states.path_to_state(int(i))
        x, y, _ = path.end
        assert math.hypot(x - g.states.x[i], y - g.states.y[i]) < 1e-9
        assert path.length == pytest.approx(g.states.steps[i] * g.primitive_length, rel=1e-12)
        m = path_margin(path, params.nu, fD, g.xi_D)
        assert m.value > 0
        assert m.value >= g.states.margin[i] - 1e-6  # the kernels' running margin is not optimistic


@pytest.mark.slow
def test_shortest_path_certified_points_are_in_G():
    g = region()
    rng = np.random.default_rng(5)
    V = g.vertices()
    pts = rng.uniform(V.min(0), V.max(0), (300, 2))
    n = 0
    for q in pts:
        m = path_margin(path_to_point(g.xi_A, q, P.R_A), P.nu, FD, g.xi_D).value
        if m > 1e-9:
            n += 1
            assert g.contains(q[None])[0], (q, m)
            if m > 0.3:  # at the lattice's resolution (K = 16 headings: paths a few % longer
                # than the shortest), the plain lattice reaches it too, within two cells
                i, j = g.states.cell_index(q)
                nx, ny = g.states.shape
                near = g.states.reached[max(j - 2, 0):min(j + 3, ny), max(i - 2, 0):min(i + 3, nx)]
                assert near.any(), q
    assert n > 50


def test_field_paths_are_certified_exactly():
    g = region()
    rng = np.random.default_rng(6)
    V = g.vertices()
    pts = rng.uniform(V.min(0), V.max(0), (200, 2))
    f, _ = g.certified_margin(pts)
    inside = pts[f > 0][:30]
    assert len(inside) >= 20
    for q in inside:
        path, fq = g.path_to(q)
        x, y, _ = path.end
        assert math.hypot(x - q[0], y - q[1]) < 1e-7
        assert path_margin(path, P.nu, FD, g.xi_D).value > 0


@pytest.mark.slow
def test_boundary_separates_field_signs():
    g = region()
    assert g.boundary_kind == "field" and g.loops
    for lp in g.loops:
        v = lp.vertices
        t = np.roll(v, -1, 0) - np.roll(v, 1, 0)
        nrm = np.column_stack([t[:, 1], -t[:, 0]])
        nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
        out, _ = g.certified_margin(v + g.spacing * nrm)
        ins, _ = g.certified_margin(v - g.spacing * nrm)
        need = 0.9 if lp.is_hole else 0.98
        assert (out <= 0).mean() >= need and (ins > 0).mean() >= need
    assert 0 < g.area <= head_on_area_C() + 1e-6


@functools.cache
def head_on_area_C():
    return head_on(P, R_PAPER).region("local").boundary().area


def test_breach_of_the_paper_engagement():
    b = head_on_breach(head_on(P, R_PAPER), n_angles=90, n_headings=32, n_aims=12)
    assert b.breached and b.margin > 0.2
    best = b.best
    # the reported margin against an independent computation: the minimum over dense samples
    # of t_D(x(s)) - s / nu with the closed-form time to a point. The certificate is the
    # infimum, so the samples may not go below it; between samples m changes by at most
    # (1 / v_D + 1 / nu) ds (both times are 1-Lipschitz in length over speed), so the sampled
    # minimum exceeds it by at most that much.
    s = np.linspace(0.0, best.path.length, 200_001)
    tD, _ = time_to_point(b.xi_D, best.path.at(s)[:, :2], 1.0, P.omega_D)
    sampled = float(np.min(tD - s / P.nu))
    ds = s[1] - s[0]
    assert best.value - 1e-9 <= sampled <= best.value + (1.0 + 1.0 / P.nu) * ds + 1e-9
    x, y, _ = best.path.end
    assert math.hypot(x, y) == pytest.approx(P.r_T, abs=1e-9)


def test_translation_behind_the_guaranteed_radius():
    # G(r) = G(0) + (r, 0): the tip of G at r = 0 sets where G leaves the target
    g0 = head_on_guaranteed(head_on(P, 0.0), RES, boundary="cells")
    tip = g0.states.x.min()
    g1 = region()
    assert g1.states.x.min() == pytest.approx(tip + R_PAPER, abs=2 * RES.spacing)
    # just below the radius where the tip touches the target, a certified breach exists
    r_touch = P.r_T - tip
    assert head_on_breach(head_on(P, r_touch - 0.3), n_angles=60, n_headings=24, n_aims=8).breached


@pytest.mark.parametrize("which", ["paper", "other"])
def test_translated_lattice_is_the_lattice_built_there(which):
    # G of configurations moved by d is G moved by d (both fields are translation
    # invariant): the same states and margins, the same field at moved points. The boundary
    # agrees to the rounding of near-ties: anchors whose legs tie to 1e-14 are ranked by
    # rounding, and the gate refinement starts from the winner (at h = 0.1 the area moved
    # by 2e-6 of itself; the paper's resolution gives the same area, test_golden)
    params, r = (P, R_PAPER) if which == "paper" else (OTHER, 3.0)
    g0 = head_on_guaranteed(head_on(params, 0.0), RES)
    moved, direct = g0.translated(r, 0.0), region(which)
    assert moved.n_states == direct.n_states
    np.testing.assert_allclose(moved.states.x, direct.states.x, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(moved.states.heading_index, direct.states.heading_index)
    np.testing.assert_allclose(moved.states.margin, direct.states.margin, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(moved.states.reached, direct.states.reached)
    assert moved.area == pytest.approx(direct.area, rel=1e-5)
    rng = np.random.default_rng(4)
    pts = direct.vertices()[rng.choice(len(direct.vertices()), 200, replace=False)]
    pts = pts + rng.normal(0.0, RES.spacing, pts.shape)
    np.testing.assert_allclose(moved.field.evaluate(pts)[0], direct.field.evaluate(pts)[0],
                               rtol=0, atol=1e-12)
    assert moved.xi_A == pytest.approx(direct.xi_A) and moved.xi_D == pytest.approx(direct.xi_D)


def test_truncate_at_disk():
    path = path_to_point((15.0, 0.0, math.pi), (0.0, 0.0), P.R_A)
    tr = truncate_at_disk(path, (0.0, 0.0), 10.0)
    x, y, _ = tr.end
    assert math.hypot(x, y) == pytest.approx(10.0, abs=1e-9)
    assert truncate_at_disk(path_to_point((15.0, 0.0, 0.0), (20.0, 0.0), P.R_A),
                            (0.0, 0.0), 10.0) is None
    # a path ending on the circle enters there
    onto = path_to_point((15.0, 0.0, math.pi), (10.0, 0.0), P.R_A)
    assert truncate_at_disk(onto, (0.0, 0.0), 10.0) is onto


def test_invalid_resolution():
    with pytest.raises(ValueError, match="spacing"):
        LatticeResolution(-0.1, 16)
    with pytest.raises(ValueError, match="headings"):
        LatticeResolution(0.1, 4)


@pytest.mark.slow
def test_ocp_agrees_with_the_lattice_on_a_few_points():
    pytest.importorskip("casadi")
    from ocp.certified import solve_certified, td_surrogate  # casadi: optional
    from ocp.mesh import Mesh

    g = region()
    e = head_on(P, R_PAPER)
    sur = td_surrogate(e.xi_D_local, FD, (-5.0, -5.5), (16.5, 5.5), spacing=0.05)
    fA = DubinsTimeField(P.nu, P.omega_A)

    def exact_margin(path, step):
        if not hasattr(path, "at"):  # the OCP's raw replay
            path = CurvaturePath(path.start, path.curvatures, path.segments)
        return path_margin(path, P.nu, FD, e.xi_D_local, step=step).value

    # inside and outside G, away from its boundary: behind the defender (through a gate),
    # inside a turning circle, and in C but not in G
    pts = np.array([[0.0, 2.0], [9.0, -2.0], [-3.5, 0.0], [12.0, 3.0]])
    f, _ = g.certified_margin(pts)
    for q, fq in zip(pts, f, strict=True):
        res = solve_certified(e.xi_A_local, fA, sur, q, exact_margin, mesh=Mesh(10, 3),
                              max_seeds=4, stop_at=0.0 if fq > 0 else None)
        assert res.in_G == (fq > 0), (q, fq, res.margin)


@pytest.mark.slow
def test_guaranteed_reading_between_the_others():
    g0 = head_on_guaranteed(head_on(P, 0.0), RES)
    res = analyze_guaranteed(P, RES, region=g0)
    assert res.reading == "guaranteed"
    r = res.r_D
    # G is inside C, so the guaranteed r_D* is at most the pointwise one; the paper's
    # head-on engagement is breached (test above), so it lies above the head-on reading
    assert engagement_radius(P, "head-on").r_D < r <= engagement_radius(P, "pointwise").r_D
    assert res.t_A == pytest.approx((P.r_T + P.rho_T - P.rho_A - r) / P.nu)
    # the touching point lies on the target circle, at r_D* the breach margin changes sign
    x, y = res.radius.closest_point
    assert math.hypot(x, y) == pytest.approx(P.r_T, abs=1e-6)
    # G at r -+ 0.02 is G(0) moved there (test_translated_lattice_is_the_lattice_built_there)
    lo = head_on_breach(head_on(P, r - 0.02), lattice=g0.translated(r - 0.02, 0.0))
    hi = head_on_breach(head_on(P, r + 0.02), lattice=g0.translated(r + 0.02, 0.0))
    assert lo.breached and not hi.breached


def test_defender_record_is_what_the_kernels_read():
    # the kernels read the record; their answers must match the named fields
    rng = np.random.default_rng(2)
    for _ in range(5):
        xi = (*rng.uniform(-5, 5, 2), rng.uniform(-math.pi, math.pi))
        fD = DubinsTimeField(rng.uniform(0.5, 2.0), rng.uniform(0.2, 2.0))
        d = DefenderModel.from_field(xi, fD)
        dfd = d.record()
        assert d.xi == tuple(xi)
        pts = np.asarray(xi[:2]) + rng.uniform(-3, 3, (400, 2)) * d.radius
        side = d.circle_of(pts[:, 0], pts[:, 1])
        kern = np.array([KL.inside(dfd, px, py) for px, py in pts])  # 1 left, 2 right, 0
        np.testing.assert_array_equal(kern, side + 1)
        tD, _ = fD(xi, pts)
        np.testing.assert_allclose([KL.t_D(dfd, px, py) for px, py in pts], tD, rtol=1e-12)
        for c in (0, 1):
            cx, cy = d.centre(c)
            # the centre is R_D to the left (c = 0) or right of the heading
            side_sign = 1.0 if c == 0 else -1.0
            assert cx == pytest.approx(xi[0] - side_sign * d.radius * math.sin(xi[2]))
            assert cy == pytest.approx(xi[1] + side_sign * d.radius * math.cos(xi[2]))
            gx, gy = d.gate_point(c, 0.7)
            assert math.hypot(gx - cx, gy - cy) == pytest.approx(d.radius * (1 + KL.GATE_OFFSET),
                                                                 rel=1e-14)
    with pytest.raises(ValueError, match="circle"):
        d.centre(2)
