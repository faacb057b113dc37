"""The eps-disk time (reach.dubins.disk) against the word-free OCP with the terminal disk
constraint |x(T) - P|^2 <= eps^2 (ocp.wordfree.solve_disk_wordfree), on every kind of case:
far, near a turning circle, inside one, behind the start, in the disk's reach of the start."""

from __future__ import annotations

import pytest

from ocp.wordfree import DISCRETISATION_BOUND, solve_disk_wordfree
from reach.dubins.disk import solve_to_disk

CASES = {
    "far": ((0.0, 0.0, 0.0), (6.0, 3.0), 0.3, 1.0),
    "far_global": ((1.0, -2.0, 2.0), (-4.0, 5.0), 0.5, 2.0),
    "near_left": ((0.0, 0.0, 0.0), (0.5, 1.2), 0.3, 1.0),
    "near_right": ((0.0, 0.0, 0.0), (1.8, -1.5), 0.5, 1.0),
    "on_circle": ((0.0, 0.0, 0.0), (1.0, 1.0), 0.2, 1.0),
    "inside_left": ((0.0, 0.0, 0.0), (-0.2, 1.3), 0.2, 1.0),
    "inside_right_R2": ((0.0, 0.0, 0.5), (0.3, -1.0), 0.4, 2.0),
    "behind": ((0.0, 0.0, 0.0), (-1.0, 0.5), 0.2, 1.0),
    "behind_far": ((0.0, 0.0, 0.0), (-3.0, -0.4), 0.6, 1.0),
    "close_ahead": ((0.0, 0.0, 0.0), (0.3, 0.05), 0.1, 1.0),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_closed_form_against_ocp(name):
    start, P, eps, R = CASES[name]
    ocp = solve_disk_wordfree(start, P, eps, R)
    assert ocp.success, ocp.message
    t = float(solve_to_disk(start, P, R, eps).length)
    # the OCP's path is feasible: never (beyond IPOPT's tolerance) below the minimum, and at
    # most its discretisation gap above it
    assert ocp.time >= t - 1e-7 * max(t, 1.0), (ocp.time, t)
    assert ocp.time <= t * (1 + DISCRETISATION_BOUND) + 1e-9, (ocp.time, t)
