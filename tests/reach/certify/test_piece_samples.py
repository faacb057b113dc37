"""Tests for the sample pre-test of reach.certify.piece_events.

:func:`~reach.certify.piece_events.outside_circles` lets ``piece_margin`` skip an inside
sample before computing its point; a sample it skips must be one that
:func:`~reach.certify.defender_kernels.inside` finds outside. Oracle: the sample's point,
integrated by :func:`~reach.certify.piece_events.point_from`, and ``inside`` itself, on
pieces (hypothesis) that start and end on, near and inside the defender's turning circles.
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from reach.certify.defender import DefenderModel
from reach.certify.defender_kernels import inside
from reach.certify.piece_events import (
    outside_circles,
    piece_ends,
    point_from,
    segment_starts,
)

R_A = 1.0 / 1.875  # the paper's intruder radius
kinds = st.sampled_from([-1, 0, 1])
lengths = st.floats(0.0, 6.0)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(eps=st.sampled_from([0.0, 0.1, 1.0]), angle=st.floats(-math.pi, math.pi),
       dist=st.floats(0.0, 8.0), psi=st.floats(-math.pi, math.pi),
       segs=st.tuples(kinds, lengths, kinds, lengths, kinds, lengths))
def test_a_skipped_sample_is_outside_both_circles(eps, angle, dist, psi, segs):
    dfd = DefenderModel(x=8.0, y=0.0, heading=math.pi, radius=2.0, speed=1.0,
                        capture_radius=eps).record()
    RD = dfd.radius + dfd.eps
    # the start at a distance dist from the left turning centre (on the circle at dist = RD)
    pose = (dfd.lx + dist * math.cos(angle), dfd.ly + dist * math.sin(angle), psi)
    starts = segment_starts(pose, R_A, segs)
    L = segs[1] + segs[3] + segs[5]
    end = point_from(starts, R_A, segs, L)
    ends = piece_ends(dfd, pose, end[:2])
    skipped = 0
    for s in np.linspace(0.0, L, 65):
        if outside_circles(ends, RD, s, L):
            x, y, _ = point_from(starts, R_A, segs, s)
            assert inside(dfd, x, y) == 0, (s, x, y)
            skipped += 1
    # the pre-test is not vacuous: a piece far from both circles skips every sample
    if min(ends) > (RD + L + 1e-6) ** 2:
        assert skipped == 65
