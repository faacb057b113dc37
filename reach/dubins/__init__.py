"""Closed-form Dubins shortest paths and the time fields built on them.

Frame: global; a configuration is (x, y, heading), heading in radians from +x,
counter-clockwise positive; ``radius`` is the minimum turning radius (length).

- :mod:`~reach.dubins.shortest`: shortest lengths and paths to a pose (CSC/CCC) and to a
  point with free final heading (CS/CC), batched and one at a time, their input checks in
  :mod:`~reach.dubins.inputs`; :mod:`~reach.dubins.path`: the :class:`DubinsPath` object;
- :mod:`~reach.dubins.time_field`: the :class:`TimeField` contract and the closed-form
  :class:`DubinsTimeField`;
- :mod:`~reach.dubins.holonomic`: the time field of a vehicle without a turn constraint
  (:class:`HolonomicTimeField`: time = distance / speed);
- :mod:`~reach.dubins.disk`: the minimum time to come within a capture radius eps of a point
  (:class:`DiskTimeField`, :func:`solve_to_disk`), computed exactly by the one kernel of
  :mod:`~reach.dubins.disk_kernel`;
- :mod:`~reach.dubins.given_length`: a path of exactly a given length to a pose;
- :mod:`~reach.dubins.curvature_path`: a path of constant-curvature pieces of any radius
  (:class:`CurvaturePath`; the exact replay of a piecewise-constant turn rate);
- :mod:`~reach.dubins.motion`: a vehicle moving along a path in time (:class:`Piece`) and
  the distance between two of them with interval bounds (:class:`Separation`, its compiled
  kernel :mod:`~reach.dubins.separation`); :mod:`~reach.dubins.events`: the first time such
  a function reaches 0 (:func:`first_crossing`, the simulator's event search);
- :mod:`~reach.dubins.words`: every candidate word of the closed forms with its own path
  (:func:`pose_words`, :func:`point_words`), optimal or not;
- :mod:`~reach.dubins.angles`: :func:`wrap_angles`, angles of arrays to [-pi, pi), and
  :func:`wrap_to_pi`, one angle to [-pi, pi] exactly;
- :mod:`~reach.dubins.kernels`: the compiled kernels (one function per word);
  :mod:`~reach.dubins.jit`: the compiler plumbing (numba's cache, the first-run notice).

Examples
--------
Capture within a radius (:mod:`~reach.dubins.disk`; its module is at the length limit, so
its entry points' examples are here):

>>> from reach.dubins import DiskTimeField, solve_to_disk
>>> s = solve_to_disk((0.0, 0.0, 0.0), (5.0, 0.0), 1.0, 0.5)
>>> float(s.length), s.hit.tolist()
(4.5, [4.5, 0.0])
>>> field = DiskTimeField(speed=1.0, turn_rate=0.5, capture_radius=0.5)
>>> field((0.0, 0.0, 0.0), [(5.0, 0.0)])[0].round(4).tolist()
[4.5]
"""

from reach.exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "reach.dubins.angles": ("wrap_angles", "wrap_to_pi",),
    "reach.dubins.curvature_path": ("CurvaturePath",),
    "reach.dubins.disk": ("DiskSolution", "DiskTimeField", "solve_to_disk",),
    "reach.dubins.holonomic": ("HolonomicTimeField", "straight_path",),
    "reach.dubins.given_length": ("LengthPathResult", "path_of_length",),
    "reach.dubins.events": ("first_crossing",),
    "reach.dubins.motion": ("Piece", "Separation",),
    "reach.dubins.separation": ("separation_bounds",),
    "reach.dubins.path": ("DubinsPath", "TURN_CODES",),
    "reach.dubins.shortest": (
        "ANGLE_SNAP", "CLIP_TOL", "POINT_WORDS", "POSE_WORDS", "length_to_point",
        "length_to_pose", "path_to_point", "path_to_pose", "solve_to_point", "solve_to_pose",
        "time_to_point", "time_to_pose",
    ),
    "reach.dubins.time_field": ("DubinsTimeField", "PointCaptureField", "TimeField",
                                 "point_arrival_states",),
    "reach.dubins.words": ("POINT_CANDIDATES", "POSE_CANDIDATES", "WordCandidate",
                           "point_words", "pose_words",),
})
