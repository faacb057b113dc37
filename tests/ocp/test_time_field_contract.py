"""Both time fields satisfy reach.dubins.TimeField, and agree where the contract is used."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ocp import OCPTimeField
from reach.dubins import DiskTimeField, DubinsTimeField, TimeField, time_to_point
from reach.sets import DominanceRegion

FIELDS = [(1.0, 0.5), (0.8, 1.5)]  # the paper's defender and intruder
START = (1.5, -2.0, 0.7)
# far, near, inside the left turning circle, behind (start frame, in turning radii)
LOCAL = [(7.0, 2.0), (1.5, -1.2), (0.3, 0.8), (-1.5, 0.4)]


def _global(xl, yl, R):
    c, s = math.cos(START[2]), math.sin(START[2])
    return START[0] + R * (c * xl - s * yl), START[1] + R * (s * xl + c * yl)


def test_both_fields_are_time_fields():
    for v, w in FIELDS:
        assert isinstance(DubinsTimeField(v, w), TimeField)
        assert isinstance(OCPTimeField(v, w), TimeField)
    assert not isinstance(object(), TimeField)


@pytest.mark.parametrize("v, w", FIELDS)
def test_point_form_and_batch_form_agree_with_the_closed_form(v, w):
    cf, oc = DubinsTimeField(v, w), OCPTimeField(v, w)
    assert (oc.speed, oc.turn_rate, oc.radius) == (cf.speed, cf.turn_rate, cf.radius)
    pts = np.array([_global(xl, yl, cf.radius) for xl, yl in LOCAL])
    t_batch, h_batch = oc(START, pts)
    t_cf, h_cf = cf(START, pts)
    for p, tb, hb, tc, hc in zip(pts, t_batch, h_batch, t_cf, h_cf, strict=True):
        t, h = oc.at_point(START, *p)
        assert (t, h) == (tb, hb)  # the point form is the batch form on one point
        assert t == pytest.approx(tc, rel=1e-6)
        # the same arrival heading (mod 2 pi)
        assert abs(math.remainder(h - hc, 2 * math.pi)) < 1e-4
        tp, hp = cf.at_point(START, *p)
        assert t == pytest.approx(tp, rel=1e-6) and abs(math.remainder(h - hp, 2 * math.pi)) < 1e-4
    goals = np.c_[pts, [0.3, -2.0, 1.0, 3.0]]
    assert oc.to_pose(START, goals) == pytest.approx(cf.to_pose(START, goals), rel=1e-6)


def test_a_dominance_region_runs_on_the_ocp_fields():
    xi_A, xi_D = (0.0, 0.0, 0.0), (6.0, 1.0, math.pi)
    closed = DominanceRegion(xi_A, xi_D, DubinsTimeField(0.8, 1.5), DubinsTimeField(1.0, 0.5))
    ocp = DominanceRegion(xi_A, xi_D, OCPTimeField(0.8, 1.5), OCPTimeField(1.0, 0.5))
    for p in [(2.0, 0.5), (4.0, -1.0), (-1.0, 2.0)]:
        assert ocp.margin_at(p) == pytest.approx(closed.margin_at(p), abs=1e-6)


def test_every_field_states_its_capture_radius_and_where_it_arrives():
    # point capture: the field's time is to the point itself, where it arrives with the
    # field's arrival heading; the closed form is the oracle of the OCP's
    far = np.array([[5.0, 2.0], [-3.0, 1.5]])
    cf = DubinsTimeField(1.0, 0.5)
    _, heading = cf(START, far)
    for f, pts in ((cf, far), (OCPTimeField(1.0, 0.5), far[:1])):
        assert isinstance(f, TimeField) and f.capture_radius == 0.0
        arrival = f.arrival_states(START, pts)
        assert arrival.shape == (len(pts), 3)
        np.testing.assert_array_equal(arrival[:, :2], pts)
        np.testing.assert_allclose(np.cos(arrival[:, 2] - heading[:len(pts)]), 1.0, atol=1e-8)


def test_a_capture_disk_field_arrives_on_its_circle_when_its_time_runs_out():
    eps = 0.3
    disk = DiskTimeField(1.0, 0.5, eps)
    assert isinstance(disk, TimeField) and disk.capture_radius == eps
    pts = np.array([[5.0, 2.0], [-3.0, 1.5], [1.5, -1.0]])
    arrival = disk.arrival_states(START, pts)
    np.testing.assert_allclose(np.hypot(*(arrival[:, :2] - pts).T), eps, atol=1e-9)
    # independently: the free-heading time to the arrival point is the disk time, and that
    # path arrives with the arrival heading
    t_disk, _ = disk(START, pts)
    t_free, h_free = time_to_point(START, arrival[:, :2], 1.0, 0.5)
    np.testing.assert_allclose(t_free, t_disk, atol=1e-9)
    np.testing.assert_allclose(np.cos(arrival[:, 2] - h_free), 1.0, atol=1e-9)


def test_the_capture_radius_is_part_of_the_contract():
    class NoCaptureRadius:  # everything a time field has but its capture radius
        speed, turn_rate, radius = 1.0, 0.5, 2.0

        def __call__(self, start, points): ...
        def to_pose(self, start, goals): ...
        def at_point(self, start, x, y): ...
        def arrival_states(self, start, points): ...

    assert not isinstance(NoCaptureRadius(), TimeField)
    NoCaptureRadius.capture_radius = 0.0
    assert isinstance(NoCaptureRadius(), TimeField)
