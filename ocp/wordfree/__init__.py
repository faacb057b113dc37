"""Word-free minimum-time ground truth: exact arcs on a uniform mesh, generic multi-start.

An independent check of the Dubins closed forms (:mod:`reach.dubins`). Nothing in this
package knows a Dubins word (its modules import only numpy, casadi and each other; a test
parses them). The path of the vehicle (speed v, turning radius R) has a **piecewise-constant
curvature** on a uniform mesh of N intervals of the free total length L, and each interval
is integrated **exactly** as a circular arc or a straight segment. A converged solution is
therefore an exactly feasible curvature-bounded path, not an approximation of one, and its
length can only be above the true minimum (Dubins 1957). The excess is the discretisation
gap (an optimal switch that falls inside an interval costs a little; see
:func:`discretisation_bound`) plus IPOPT's constraint tolerance. The starts are generic: a
straight line, a left and a right loop, random smooth curves and random smooth curvature
profiles. None of them is a Dubins word.

Units and frames. Inputs and outputs: lengths in the caller's unit, time = length / speed
in the caller's time unit, angles in rad, headings from +x counter-clockwise, global frame.

Capture disks (:func:`solve_disk_wordfree`). The same NLP with the terminal equality on the
position replaced by the inequality ``|(x_N, y_N) - P|^2 <= e^2``: the minimum length until
the vehicle is within eps of P, heading free. The length's lower bound is max(dist - e, 0);
the miss of the replay is max(|end - P| - e, 0).

The parts: :mod:`~ocp.wordfree.nlp` (the transcription and the exact replay),
:mod:`~ocp.wordfree.starts` (the generic starts), :mod:`~ocp.wordfree.search` (the
multi-start of one case), :mod:`~ocp.wordfree.result` (the result types) and
:mod:`~ocp.wordfree.solvers` (the public solvers and the discretisation bound).
"""

from .nlp import HEADING_FORMS, TERMINAL_TOL, replay
from .result import WordFreeAttempt, WordFreeResult
from .solvers import (
    DEFAULT_N,
    DISCRETISATION_BOUND,
    discretisation_bound,
    solve_disk_wordfree,
    solve_point_wordfree,
    solve_pose_wordfree,
)

__all__ = [
    "DEFAULT_N",
    "DISCRETISATION_BOUND",
    "HEADING_FORMS",
    "TERMINAL_TOL",
    "WordFreeAttempt",
    "WordFreeResult",
    "discretisation_bound",
    "replay",
    "solve_disk_wordfree",
    "solve_point_wordfree",
    "solve_pose_wordfree",
]
