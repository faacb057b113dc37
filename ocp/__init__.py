"""Minimum-time optimal control of a Dubins vehicle by CasADi direct collocation.

The ground truth against which the closed forms of :mod:`reach.dubins` are checked; the only
package that imports casadi. Entry points: :func:`solve_to_point`, :func:`solve_to_pose`,
:func:`solve_to_disk` (one multi-start solve, an :class:`OCPResult`) and
:class:`OCPTimeField` (the time-field call shape of :class:`reach.dubins.DubinsTimeField`).

Modules: :mod:`~ocp.mesh` (collocation mesh), :mod:`~ocp.words` (every word's path, the
seeds), :mod:`~ocp.transcription` (the NLP, built once per target kind and mesh),
:mod:`~ocp.solve` (multi-start), :mod:`~ocp.result` (result values),
:mod:`~ocp.timefield` (adapter), :mod:`~ocp.wordfree` (the word-free ground truth, no
Dubins word anywhere), :mod:`~ocp.certified` (the intruder's path-constrained problem).

The names are re-exported lazily (:func:`reach.exports.lazy_exports`): ``import ocp.wordfree``
loads none of the word-seeded modules.
"""

from reach.exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "ocp.mesh": ("Mesh",),
    "ocp.result": ("OCPResult", "SeedAttempt"),
    "ocp.solve": ("DEFAULT_MESH", "default_time_bound", "solve_to_disk", "solve_to_point",
                  "solve_to_pose"),
    "ocp.timefield": ("OCPSolveError", "OCPTimeField"),
    "ocp.transcription": ("get_transcription",),
})
