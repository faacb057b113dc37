"""Minimum-time optimal control of a Dubins vehicle by CasADi direct collocation.

The ground truth against which the closed forms of :mod:`reach.dubins` are checked; the only
package that imports casadi. Entry points: :func:`solve_to_point`, :func:`solve_to_pose`
(one multi-start solve, an :class:`OCPResult`) and :class:`OCPTimeField` (the time-field
call shape of :class:`reach.dubins.DubinsTimeField`).

Modules: :mod:`~ocp.mesh` (collocation mesh), :mod:`~ocp.words` (every word's path, the
seeds), :mod:`~ocp.transcription` (the NLP, built once per target kind and mesh),
:mod:`~ocp.solve` (multi-start), :mod:`~ocp.result` (result values),
:mod:`~ocp.timefield` (adapter).
"""

from .mesh import Mesh
from .result import OCPResult, SeedAttempt
from .solve import DEFAULT_MESH, default_time_bound, solve_to_point, solve_to_pose
from .timefield import OCPSolveError, OCPTimeField
from .transcription import get_transcription

__all__ = [
    "DEFAULT_MESH",
    "Mesh",
    "OCPResult",
    "OCPSolveError",
    "OCPTimeField",
    "SeedAttempt",
    "default_time_bound",
    "get_transcription",
    "solve_to_point",
    "solve_to_pose",
]
