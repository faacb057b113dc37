"""Tests for reach.sets.dominance: the boundary of C = {t_A <= t_D}, its area and its extremes.

Every expectation comes from an oracle that does not use the boundary under test: times
recomputed with reach.dubins.time_to_point, membership of offset points, a seeded Monte
Carlo estimate of the area, an even-odd point-in-polygon test over all loops, brute force
over dense samples of C, and the Apollonius disk of the holonomic limit (paper, Section
"Finite Time Reachability and Dominance Region").
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from scipy.spatial import cKDTree

from reach.dubins import time_to_point
from reach.game import defender_field, head_on, intruder_field
from reach.params import GameParams
from reach.sets.dominance import ResolutionError, dominance_region

LEVEL = 1e-9  # residual below which a boundary vertex is on the level curve t_A = t_D

# Three random valid configurations (drawn once with numpy.random.default_rng(20240611) from
# nu ~ U(0.5, 0.8), omega_A ~ U(0.8, 2), omega_D ~ U(0.4, 1.2), positions in [-4, 4]^2 at
# distance 2..5, headings ~ U(-pi, pi); rounded). Not head-on: arbitrary positions/headings.
RANDOM_CONFIGS = {
    "random-a": (dict(nu=0.566, omega_A=1.361, omega_D=1.193),
                 (0.371, -3.527, -2.689), (0.013, -0.066, -0.423)),
    "random-b": (dict(nu=0.659, omega_A=1.237, omega_D=0.652),
                 (2.221, 1.087, 1.092), (1.529, 3.007, -0.098)),
    "random-c": (dict(nu=0.612, omega_A=1.169, omega_D=0.427),
                 (2.051, -3.263, -0.75), (2.243, 0.01, 1.421)),
}
CASES = ["paper-head-on-r0", *RANDOM_CONFIGS]


def game_region(p, xi_A, xi_D):
    """C of the game's two vehicles (parameters p) at the configurations given."""
    return dominance_region(xi_A, xi_D, intruder_field(p), defender_field(p))


def _region(name):
    if name == "paper-head-on-r0":
        p = GameParams.paper()
        return p, head_on(p, 0.0).region("local")
    kw, xi_A, xi_D = RANDOM_CONFIGS[name]
    p = GameParams.paper().replace(**kw)
    return p, game_region(p, xi_A, xi_D)


@functools.cache
def _case(name):
    p, reg = _region(name)
    return p, reg, reg.boundary()


@pytest.fixture(scope="module", params=CASES)
def case(request):
    """(params, region, boundary) for one configuration, computed once per module."""
    return _case(request.param)


def _times(p, reg, pts):
    """(t_A, t_D) recomputed directly from reach.dubins.time_to_point."""
    tA, _ = time_to_point(np.asarray(reg.xi_A), pts, p.nu, p.omega_A)
    tD, _ = time_to_point(np.asarray(reg.xi_D), pts, 1.0, p.omega_D)
    return tA, tD


def _edges(boundary, loops=None):
    """All polygon edges of all loops (or of ``loops``), shape (m, 2, 2)."""
    segs = [np.stack([lp.vertices, np.roll(lp.vertices, -1, axis=0)], axis=1)
            for lp in (boundary.loops if loops is None else loops)]
    return np.concatenate(segs)


def _even_odd(points, edges, chunk=1000):
    """Even-odd point-in-polygon over every edge of every loop (horizontal ray to +x)."""
    x1, y1 = edges[None, :, 0, 0], edges[None, :, 0, 1]
    x2, y2 = edges[None, :, 1, 0], edges[None, :, 1, 1]
    out = np.empty(len(points), dtype=bool)
    for s in range(0, len(points), chunk):
        px, py = points[s : s + chunk, 0:1], points[s : s + chunk, 1:2]
        crosses = (y1 > py) != (y2 > py)
        with np.errstate(divide="ignore", invalid="ignore"):
            xint = x1 + (py - y1) * (x2 - x1) / (y2 - y1)
        out[s : s + chunk] = (np.count_nonzero(crosses & (px < xint), axis=1) % 2) == 1
    return out


def _dist_to_edges(points, edges):
    """Distance from each point to the polygon edges, from below: the edges are densified
    to 16 points each and the KD-tree distance is reduced by the largest gap."""
    t = np.linspace(0.0, 1.0, 16, endpoint=False)[None, :, None]
    dense = (edges[:, None, 0] + t * (edges[:, None, 1] - edges[:, None, 0])).reshape(-1, 2)
    gap = float(np.max(np.linalg.norm(edges[:, 1] - edges[:, 0], axis=1))) / 16
    d, _ = cKDTree(dense).query(points)
    return d - gap


def _bbox(boundary, pad):
    v = boundary.vertices()
    return v.min(axis=0) - pad, v.max(axis=0) + pad


# ----------------------------------------------------------------------------- level curve


def test_boundary_has_level_vertices(case):
    _, _, b = case
    assert b.loops, "no boundary found"
    res = np.concatenate([lp.residual for lp in b.loops])
    # the bulk of the boundary is the level curve t_A = t_D (jumps only on turning circles)
    assert np.mean(res <= LEVEL) > 0.5


def test_level_vertices_satisfy_tA_eq_tD_recomputed(case):
    p, reg, b = case
    for lp in b.loops:
        lv = lp.vertices[lp.residual <= LEVEL]
        if len(lv) == 0:
            continue
        tA, tD = _times(p, reg, lv)
        assert np.max(np.abs(tA - tD)) <= 1e-9


def test_residual_is_a_lower_bound_of_the_vertex_margin(case):
    """|t_A - t_D| recomputed at a vertex is at least its recorded residual (the smaller
    |margin| of the two ends of the final bisection bracket, the vertex being one end), so
    a vertex flagged as a jump really has a large |t_A - t_D|."""
    p, reg, b = case
    for lp in b.loops:
        tA, tD = _times(p, reg, lp.vertices)
        assert np.all(lp.residual <= np.abs(tA - tD) + 1e-12)


def test_normal_offsets_classify_inside_and_outside(case):
    """At level vertices whose neighbours are level too, the point 1e-6 along the left
    normal (the loops keep C on their left) is in C and the point 1e-6 to the right is not."""
    _, reg, b = case
    eps = 1e-6
    n_checked = 0
    for lp in b.loops:
        v, res = lp.vertices, lp.residual
        nxt, prv = np.roll(v, -1, axis=0), np.roll(v, 1, axis=0)
        ok = (res <= LEVEL) & (np.roll(res, -1) <= LEVEL) & (np.roll(res, 1) <= LEVEL)
        chord = nxt - prv
        w = np.linalg.norm(chord, axis=1)
        ok &= w > 1e-3 * b.spacing
        u = chord[ok] / w[ok, None]
        nrm = np.stack([-u[:, 1], u[:, 0]], axis=1)
        base = v[ok]
        inside = reg.contains(base + eps * nrm)
        outside = reg.contains(base - eps * nrm)
        bad_in = np.flatnonzero(~inside)
        bad_out = np.flatnonzero(outside)
        assert bad_in.size == 0, f"left offsets outside C at {base[bad_in][:5]}"
        assert bad_out.size == 0, f"right offsets inside C at {base[bad_out][:5]}"
        n_checked += len(base)
    assert n_checked > 100


# ----------------------------------------------------------------------------- area


def test_area_matches_monte_carlo(case):
    _, reg, b = case
    lo, hi = _bbox(b, 2 * b.spacing)
    rng = np.random.default_rng(11)
    n = 400_000
    pts = lo + (hi - lo) * rng.random((n, 2))
    frac = float(np.mean(reg.contains(pts)))
    box = float(np.prod(hi - lo))
    est = frac * box
    se = box * math.sqrt(frac * (1 - frac) / n)
    assert abs(b.area - est) <= 4 * se, (b.area, est, se)


def test_loop_orientation_outer_ccw_holes_cw(case):
    """Outer loops run counter-clockwise (positive area), holes clockwise, and every hole
    lies inside some outer loop (its first vertex is inside by the even-odd rule)."""
    _, _, b = case
    assert b.n_components >= 1 and b.area > 0
    assert b.n_components == sum(lp.signed_area > 0 for lp in b.loops)
    outer = [lp for lp in b.loops if not lp.is_hole]
    for lp in b.loops:
        if lp.is_hole:
            q = lp.vertices[:1]
            assert any(_even_odd(q, _edges(b, [o]))[0] for o in outer)


# ----------------------------------------------------------------------------- membership


@pytest.mark.slow
def test_grid_membership_matches_even_odd_polygon(case):
    _, reg, b = case
    lo, hi = _bbox(b, 3 * b.spacing)
    # an independent grid, not aligned with the boundary's grid
    n = 150
    xs = np.linspace(lo[0], hi[0], n) + 0.37 * b.spacing
    ys = np.linspace(lo[1], hi[1], n) - 0.21 * b.spacing
    X, Y = np.meshgrid(xs, ys)
    pts = np.column_stack([X.ravel(), Y.ravel()])
    edges = _edges(b)
    member = reg.contains(pts)
    pip = _even_odd(pts, edges)
    far = _dist_to_edges(pts, edges) > 2 * b.spacing
    assert far.sum() > 0.5 * len(pts)
    disagree = far & (member != pip)
    assert not disagree.any(), f"{disagree.sum()} far points disagree, e.g. {pts[disagree][:5]}"
    assert member.any() and not member.all()  # the grid sees both sides


def test_no_component_outside_the_loops(case):
    """Membership on a dense grid over the provable bounding disk finds nothing of C far
    from the loops (no missed component)."""
    _, reg, b = case
    Rb = reg.bounding_radius()
    c = np.asarray(reg.xi_A[:2])
    n = 401
    xs = np.linspace(c[0] - Rb, c[0] + Rb, n)
    X, Y = np.meshgrid(xs, xs - c[0] + c[1])
    pts = np.column_stack([X.ravel(), Y.ravel()])
    lo, hi = _bbox(b, 2 * b.spacing)
    outside_box = np.any((pts < lo) | (pts > hi), axis=1)
    assert not reg.contains(pts[outside_box]).any()


# ----------------------------------------------------------------------------- extremes


_GRID_CACHE: dict = {}


def _dense_C_samples(reg, b, around, radius, seed):
    """Points of C: a grid at spacing/2 over the loops' box (computed once per boundary),
    plus 100k random points in a disk of ``radius`` about ``around``; also the mean
    spacing of the random points."""
    key = id(b)
    if key not in _GRID_CACHE:
        lo, hi = _bbox(b, b.spacing)
        h = 0.5 * b.spacing
        X, Y = np.meshgrid(np.arange(lo[0], hi[0], h), np.arange(lo[1], hi[1], h))
        grid = np.column_stack([X.ravel(), Y.ravel()])
        _GRID_CACHE[key] = (b, grid[reg.contains(grid)])  # keep b alive: id stays unique
    g = _GRID_CACHE[key][1]
    rng = np.random.default_rng(seed)
    m = 100_000
    r = radius * np.sqrt(rng.random(m))
    a = 2 * np.pi * rng.random(m)
    local = np.asarray(around) + np.column_stack([r * np.cos(a), r * np.sin(a)])
    return g, local[reg.contains(local)], math.sqrt(math.pi * radius**2 / m)


def _centres(reg, b):
    """Centres for closest_to: the origin, a far point, points beside and behind the agents.

    Centres within 1 of the defender are left out: C comes arbitrarily close to the
    defender's own position (see test_closest_to_defender_position_sees_the_thin_horn).
    """
    v = b.vertices()
    xA, xD = np.asarray(reg.xi_A[:2]), np.asarray(reg.xi_D[:2])
    u = (xD - xA) / np.linalg.norm(xD - xA)
    m = v.mean(axis=0)
    rng = np.random.default_rng(5)
    out = v[rng.choice(len(v), 3, replace=False)]
    cands = [
        np.zeros(2),
        m + 2.0 * np.ptp(v, axis=0),
        xD + 3.0 * u,
        xA + 2.5 * np.array([-u[1], u[0]]),
        *(q + 0.7 * (q - m) / np.linalg.norm(q - m) for q in out),  # just outside the hull
    ]
    return [c for c in cands if np.linalg.norm(c - xD) > 1.0]


def test_closest_to_vs_brute_force(case):
    _, reg, b = case
    n_outside = 0
    for k, c in enumerate(_centres(reg, b)):
        ex = b.closest_to(c)
        if bool(reg.contains(c)):
            assert ex.inside and ex.distance == 0.0
            continue
        n_outside += 1
        assert not ex.inside
        assert ex.distance == pytest.approx(math.dist(ex.point, c), abs=1e-12)
        g, loc, res = _dense_C_samples(reg, b, ex.point, 3 * b.spacing, seed=100 + k)
        d_all = np.linalg.norm(np.concatenate([g, loc]) - c, axis=1)
        # nothing of C is closer than the claimed closest point
        assert d_all.min() >= ex.distance - 1e-6, (c, d_all.min(), ex.distance)
        # and C comes as close as claimed, to the sampling resolution
        assert len(loc) > 0
        assert np.linalg.norm(loc - c, axis=1).min() <= ex.distance + 3 * res, (c, ex)
    assert n_outside >= 3


def test_farthest_from_vs_brute_force(case):
    _, reg, b = case
    c = np.asarray(reg.xi_A[:2])
    ex = b.farthest_from(c)
    g, loc, res = _dense_C_samples(reg, b, ex.point, 3 * b.spacing, seed=7)
    d_all = np.linalg.norm(np.concatenate([g, loc]) - c, axis=1)
    assert d_all.max() <= ex.distance + 1e-6, (d_all.max(), ex.distance)
    assert np.linalg.norm(loc - c, axis=1).max() >= ex.distance - 3 * res


def test_closest_to_a_centre_inside_C():
    _, reg, b = _case("paper-head-on-r0")
    c = np.asarray(reg.xi_A[:2]) - [0.5, 0.0]  # just ahead of the intruder, inside C
    assert bool(reg.contains(c))
    ex = b.closest_to(c)
    assert ex.inside and ex.distance == 0.0


# ----------------------------------------------------------------------------- holonomic limit


def _apollonius(nu, xA, xD):
    alpha = 1.0 / (1.0 - nu**2)
    beta, gamma = nu**2 * alpha, nu * alpha
    return alpha * xA - beta * xD, gamma * np.linalg.norm(xA - xD)


def _hausdorff_to_circle(vertices, centre, radius):
    d1 = np.abs(np.linalg.norm(vertices - centre, axis=1) - radius).max()
    a = np.linspace(0, 2 * np.pi, 4000, endpoint=False)
    circ = centre + radius * np.column_stack([np.cos(a), np.sin(a)])
    d2 = max(np.linalg.norm(vertices - q, axis=1).min() for q in circ[::4])
    return max(d1, d2)


@pytest.fixture(scope="module")
def holonomic_sequence():
    nu = 0.7
    xi_A = (0.5, -0.3, 2.1)
    xi_D = (4.2, 1.1, -0.7)
    centre, rho = _apollonius(nu, np.array(xi_A[:2]), np.array(xi_D[:2]))
    out = []
    for s in (1.0, 3.0, 9.0):
        p = GameParams.paper().replace(nu=nu, omega_A=1.5 * s, omega_D=1.0 * s)
        reg = game_region(p, xi_A, xi_D)
        b = reg.boundary(spacing=min(0.08, 0.5 * p.R_D))
        out.append((p, reg, b, _hausdorff_to_circle(b.vertices(), centre, rho)))
    return centre, rho, out


def test_holonomic_limit_hausdorff_shrinks(holonomic_sequence):
    centre, rho, seq = holonomic_sequence
    H = [h for *_, h in seq]
    assert H[0] > H[1] > H[2], H
    # O(R) convergence: each 3x smaller radius at least halves the distance
    assert H[1] <= 0.5 * H[0] and H[2] <= 0.5 * H[1], H
    # a priori bound: turning costs the defender at most pi R_D and the intruder at most
    # pi / omega_A over the straight-line (holonomic) times, and |grad(t_D - t_A)| >=
    # 1/nu - 1, so the boundary moves by at most (pi R_D + pi / omega_A) / (1/nu - 1)
    p, _, b, _ = seq[-1]
    bound = (math.pi * p.R_D + math.pi / p.omega_A) / (1 / p.nu - 1) + 2 * b.spacing
    assert H[-1] <= bound, (H, bound)


def test_holonomic_limit_area_approaches_disk(holonomic_sequence):
    centre, rho, seq = holonomic_sequence
    disk = math.pi * rho**2
    err = [abs(b.area - disk) / disk for _, _, b, _ in seq]
    assert err[0] > err[1] > err[2], err
    assert err[2] <= 0.5 * err[1] and err[2] < 0.1, err
    # one component, no holes, in the limit
    assert seq[-1][2].n_components == 1 and len(seq[-1][2].loops) == 1


# ----------------------------------------------------------------------------- defender horn


@pytest.fixture(scope="module")
def paper_r0():
    return _case("paper-head-on-r0")


def test_C_comes_arbitrarily_close_to_the_defender(paper_r0):
    """Oracle for the horn tests below: points just beside the defender lie inside its
    turning circles, so t_D there is about 2 pi R_D, far above t_A; they are in C."""
    p, reg, _ = paper_r0
    pts = np.array([[1e-3, 5e-4], [1e-3, -5e-4], [-1e-3, 0.0]])
    tA, tD = _times(p, reg, pts)
    assert np.all(tD > tA)
    assert reg.contains(pts).all()
    # while straight ahead the defender is first: a horn of the complement of C
    assert not reg.contains(np.array([[0.1, 0.0], [0.2, 0.0]])).any()


def test_closest_to_defender_position_sees_the_thin_horn(paper_r0):
    """Regression: the horn (half-width ~ x^2 / (2 R_D)) is thinner than the grid near x_D;
    it was filled, and closest_to(x_D) returned 0.198 though C comes within 1e-3 of x_D."""
    _, reg, b = paper_r0
    xD = np.asarray(reg.xi_D[:2])
    ex = b.closest_to(xD)
    probe = np.array([[1e-3, 5e-4]])
    assert bool(reg.contains(probe)[0])
    assert ex.distance <= float(np.linalg.norm(probe - xD)) + 1e-6, ex


def _segment_distance(points, edges):
    """Exact distance from each point to the nearest polygon edge."""
    a, b = edges[None, :, 0], edges[None, :, 1]
    d = b - a
    t = np.clip(np.sum((points[:, None] - a) * d, -1) / np.maximum(np.sum(d * d, -1), 1e-300),
                0.0, 1.0)
    return np.min(np.linalg.norm(points[:, None] - (a + t[..., None] * d), axis=-1), axis=1)


def test_boundary_polygon_follows_the_defender_horn(paper_r0):
    """Regression: points on the heading ray (not in C) were inside the polygons, more
    than 2 grid spacings from every edge. Now, along the horn and beside it (inside the
    turning circles, in C), the even-odd polygon test agrees with membership wherever a
    point is more than 1e-5 from the edges (the chordal error between the cut's stations
    is ~1e-6)."""
    p, reg, b = paper_r0
    RD = 1.0 / p.omega_D
    s = np.linspace(0.005, 0.6, 120)
    half = RD - np.sqrt(RD**2 - s**2)  # the cusp between the circles
    pts = np.concatenate([np.column_stack([s, f * half]) for f in (0.0, 0.5, -0.5, 3.0, -3.0)])
    member = reg.contains(pts)
    assert not member[: len(s)].any() and member[-2 * len(s):].mean() > 0.9
    edges = _edges(b)
    clear = _segment_distance(pts, edges) > 1e-5
    assert clear.mean() > 0.8
    pip = _even_odd(pts, edges)
    bad = clear & (pip != member)
    assert not bad.any(), pts[bad][:5]


def _ray_agrees(reg, b, xi, upto):
    """Points on the heading ray of ``xi`` from 1e-4 to ``upto`` ahead: inside the polygons
    exactly when in C (the vehicle's own position, a vertex of the cut, left out)."""
    e = np.array([math.cos(xi[2]), math.sin(xi[2])])
    pts = np.asarray(xi[:2]) + np.geomspace(1e-4, upto, 60)[:, None] * e
    member = reg.contains(pts)
    pip = _even_odd(pts, _edges(b))
    return member, pip


def _seeded_regions(seed, n, nu, omega_A, omega_D, d):
    """(kw, region, boundary) for n seeded random configurations, parameters uniform in the
    given ranges, x_D = (0, 0, random heading), x_A at a distance in ``d``; configurations
    the grid method refuses (ResolutionError) are skipped."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        kw = dict(nu=rng.uniform(*nu), omega_A=rng.uniform(*omega_A),
                  omega_D=rng.uniform(*omega_D))
        p = GameParams.paper().replace(**kw)
        r, th = rng.uniform(*d), rng.uniform(-math.pi, math.pi)
        xi_D = (0.0, 0.0, rng.uniform(-math.pi, math.pi))
        xi_A = (r * math.cos(th), r * math.sin(th), rng.uniform(-math.pi, math.pi))
        reg = game_region(p, xi_A, xi_D)
        try:
            b = reg.boundary()
        except ResolutionError:
            continue
        yield kw, reg, b


def test_heading_ray_ahead_of_the_defender_classified_on_random_configurations():
    """On seeded random configurations, points on the defender's heading ray from 1e-4 to
    2 grid spacings ahead are inside the polygons exactly when they are in C: wherever C
    surrounds x_D the horn is cut in. Fails without the cut, and without the free-heading
    kernels' fix for points just ahead of the start (which made the ray look as if it
    entered C at ~1e-8 ahead: the cut then took the horn for a pocket and left it filled,
    in 9 of 60 configurations of a seeded search)."""
    n_cut = 0
    for kw, reg, b in _seeded_regions(77, 12, (0.4, 0.9), (0.6, 2.5), (0.3, 1.5), (1.0, 6.0)):
        member, pip = _ray_agrees(reg, b, reg.xi_D, 2 * b.spacing)
        np.testing.assert_array_equal(pip, member, err_msg=str(kw))
        n_cut += bool(np.any(np.all(b.vertices() == 0.0, axis=1)))  # the tip at x_D
    assert n_cut >= 4  # the case is exercised


# Seeded search configurations (wider than RANDOM_CONFIGS) where grid points fell inside the
# defender's horn: each made a loop smaller than the grid on the heading ray, the cut went
# to that loop's edge, and the rest of the horn stayed filled (1 to 7 of 40 ray points
# misclassified). x_D = (0, 0, heading).
_STRAY_LOOP_CONFIGS = {
    "seed123-0": (dict(nu=0.7435287111112932, omega_A=0.539934648885779,
                       omega_D=0.5966477709907005),
                  (-1.0107389530686774, -2.0119155110887785, 2.659955071471572),
                  1.9609476186710184),
    "seed123-9": (dict(nu=0.5843362350122183, omega_A=1.4300015554853012,
                       omega_D=0.24002351825578191),
                  (3.538040385041533, 3.474520092595404, -0.4063582228619236),
                  2.8030132922303146),
    "seed123-37": (dict(nu=0.737718909869231, omega_A=2.8787808552630314,
                        omega_D=0.5777173924492496),
                   (2.6107199834915313, -0.7308342123122047, -2.891982971003359),
                   -2.2069323213593908),
    "seed123-57": (dict(nu=0.7360034286664932, omega_A=1.3446559676292031,
                        omega_D=0.6122828054909483),
                   (3.8047538491564605, 1.963913039931918, 2.8871048851812082),
                   1.6771210932760896),
}


@pytest.mark.parametrize("name", sorted(_STRAY_LOOP_CONFIGS))
def test_defender_horn_cut_past_stray_grid_loops(name):
    kw, xi_A, heading = _STRAY_LOOP_CONFIGS[name]
    p = GameParams.paper().replace(**kw)
    reg = game_region(p, xi_A, (0.0, 0.0, heading))
    b = reg.boundary()
    member, pip = _ray_agrees(reg, b, reg.xi_D, 0.3)
    assert not member.any()  # the ray is in the horn all the way
    np.testing.assert_array_equal(pip, member)


# Seeded search configurations where the grid resolved the vehicle's own position but filled
# (defender) or missed (intruder) a thin neck of its horn further along the heading ray:
# (kw, xi_A, defender heading, vehicle whose ray is checked, how far).
_NECK_CONFIGS = {
    "seed7-227-D": (dict(nu=0.5051342432983972, omega_A=1.2402419651317458,
                         omega_D=1.5031741444634592),
                    (-0.06941470524351497, -0.5498491559531443, 2.2297524194787677),
                    2.4910899104002517, "D", 0.3),
    "seed7-187-D": (dict(nu=0.7326821590811208, omega_A=1.235722201367275,
                         omega_D=1.384711410018285),
                    (0.6775424996942264, 1.1057990310844872, 0.7364164844972381),
                    0.47876961058648737, "D", 0.3),
    "seed7-46-D": (dict(nu=0.7632391894399522, omega_A=2.5458408407801048,
                        omega_D=1.8570295009934499),
                   (-1.4015404699525944, -0.9119655120076631, -2.4079900218815613),
                   3.065387554848603, "D", 0.3),
    "seed123-228-D": (dict(nu=0.6390252364979951, omega_A=2.224931935385362,
                           omega_D=0.6473558754474472),
                      (-2.10848063349809, -5.30550903979927, -2.657473991847813),
                      -2.4109947173774042, "D", 0.3),
    "seed11-101-A": (dict(nu=0.894226105896893, omega_A=1.9912275034309985,
                          omega_D=0.9832856439245068),
                     (-2.5567675884364336, 1.577802853433313, 1.8819821073273513),
                     1.664394012583192, "A", 0.1),
    "seed11-135-A": (dict(nu=0.41831424307866566, omega_A=1.2001098722622423,
                          omega_D=1.5243914164959387),
                     (0.36743957541829747, -4.47214574682182, 2.156001808312065),
                     2.705855343421929, "A", 0.1),
}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(_NECK_CONFIGS))
def test_horn_neck_beyond_a_resolved_tip_is_cut_in(name):
    kw, xi_A, heading, who, upto = _NECK_CONFIGS[name]
    p = GameParams.paper().replace(**kw)
    reg = game_region(p, xi_A, (0.0, 0.0, heading))
    b = reg.boundary()
    member, pip = _ray_agrees(reg, b, reg.xi_D if who == "D" else reg.xi_A, upto)
    assert member.all() == (who == "A") and member.any() == (who == "A")  # one horn
    np.testing.assert_array_equal(pip, member)
    # and around the vehicle, wherever a point is half a grid spacing clear of the edges:
    # the loops the cut split or joined are well formed (a wrong split or orientation
    # flips whole regions; within h / 2 of the edges the grid's chords near corners,
    # where a level curve meets a turning circle, stray by up to ~0.3 h)
    rng = np.random.default_rng(3)
    tip = np.asarray((reg.xi_D if who == "D" else reg.xi_A)[:2])
    pts = tip + rng.uniform(-upto, upto, (4000, 2))
    clear = _segment_distance(pts, _edges(b)) > 0.5 * b.spacing
    assert clear.mean() > 0.3
    np.testing.assert_array_equal(_even_odd(pts, _edges(b))[clear], reg.contains(pts)[clear])


def test_C_has_a_horn_ahead_of_the_intruder_at_the_paper_engagement(paper_r0):
    """Oracle for the intruder horn tests: beside x_A (inside its turning circles) the
    defender is first, straight ahead the intruder is."""
    p, reg, _ = paper_r0
    xA = np.asarray(reg.xi_A[:2])  # heading pi: ahead is -x
    ahead = xA + np.array([[-0.05, 0.0], [-0.1, 0.0]])
    beside = xA + np.array([[-0.05, 0.01], [-0.05, -0.01], [0.0, 0.02], [0.0, -0.02]])
    tA, tD = _times(p, reg, beside)
    assert np.all(tD < tA)
    assert reg.contains(ahead).all() and not reg.contains(beside).any()


def test_boundary_polygon_follows_the_intruder_horn(paper_r0):
    """Regression: C's horn ahead of x_A (half-width ~ s^2 / (2 R_A)) is thinner than the
    grid up to s ~ 0.14; the polygons left it out, x_A included. Now along the horn and
    beside it the even-odd polygon test agrees with membership wherever a point is more
    than 1e-5 from the edges."""
    p, reg, b = paper_r0
    RA = p.nu / p.omega_A
    xA = np.asarray(reg.xi_A[:2])
    s = np.linspace(0.005, 0.4, 120)
    half = RA - np.sqrt(RA**2 - s**2)  # the cusp between the intruder's circles
    local = np.concatenate([np.column_stack([s, f * half]) for f in (0.0, 0.5, -0.5, 3, -3)])
    pts = xA - local * [1.0, -1.0]  # heading pi: ahead is -x, left is -y
    member = reg.contains(pts)
    assert member[: len(s)].all() and not member[-2 * len(s):].any()
    clear = _segment_distance(pts, _edges(b)) > 1e-5
    assert clear.mean() > 0.8
    bad = clear & (_even_odd(pts, _edges(b)) != member)
    assert not bad.any(), pts[bad][:5]


def test_closest_to_a_point_beside_the_intruder_horn_vs_brute_force(paper_r0):
    """From a point beside the horn ahead of x_A (not in C), closest_to agrees with a brute
    force over a 1e-4 grid of membership. Before the intruder's horn was cut in, it found
    the resolved part of C further ahead instead."""
    _, reg, b = paper_r0
    c = np.asarray(reg.xi_A[:2]) + [-0.08, 0.03]  # 0.08 ahead, 0.03 to the side
    assert not bool(reg.contains(c[None])[0])
    g = np.arange(-0.06, 0.06, 1e-4)
    X, Y = np.meshgrid(c[0] + g, c[1] + g)
    pts = np.column_stack([X.ravel(), Y.ravel()])
    d = np.linalg.norm(pts[reg.contains(pts)] - c, axis=1)
    assert d.size and d.min() < 0.05
    ex = b.closest_to(c)
    assert not ex.inside
    assert d.min() - 1.5e-4 <= ex.distance <= d.min() + 1e-9, (ex, d.min())


def test_heading_ray_ahead_of_the_intruder_classified_on_random_configurations():
    """Seeded random configurations with an agile defender and a wide-turning intruder: on
    the intruder's heading ray, from 1e-4 to 2 grid spacings ahead, points are inside the
    polygons exactly when in C. Fails without the intruder's horn cut (in 51 of 142
    configurations of the search that found it)."""
    n_horn = 0
    for kw, reg, b in _seeded_regions(5, 10, (0.3, 0.95), (0.4, 0.7), (1.4, 2.0), (0.5, 10.0)):
        member, pip = _ray_agrees(reg, b, reg.xi_A, 2 * b.spacing)
        np.testing.assert_array_equal(pip, member, err_msg=str(kw))
        n_horn += bool(np.any(np.all(b.vertices() == np.asarray(reg.xi_A[:2]), axis=1)))
    assert n_horn >= 4  # the case is exercised
