"""Time-field adapter: the OCP with the call shape of :class:`reach.dubins.DubinsTimeField`.

Frame: global; physical units. ``field(start, points) -> (times, headings)`` and
``field.to_pose(start, goals) -> times``, broadcasting ``start`` (..., 3) against the targets
as the closed form does, one multi-start solve per target.

Failure policy (``on_failure``): ``"nan"`` (default) puts NaN in the outputs for a target
whose solve failed and appends its :class:`~ocp.result.OCPResult` to ``failures``;
``"raise"`` raises :class:`OCPSolveError` carrying that result.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins import PointCaptureField
from reach.params import check_positive_finite

from .mesh import Mesh
from .result import OCPResult
from .solve import DEFAULT_MESH, solve_to_point, solve_to_pose

__all__ = ["OCPSolveError", "OCPTimeField"]


class OCPSolveError(RuntimeError):
    """A minimum-time solve failed; ``result`` is the failed :class:`OCPResult`.

    Parameters
    ----------
    result : OCPResult
        The failed solve (its kind, start, target, status and message make the text).

    Attributes
    ----------
    result : OCPResult
        The same result, for the handler.
    """

    def __init__(self, result: OCPResult) -> None:
        super().__init__(f"OCP {result.kind} solve failed from {result.start} to "
                         f"{result.target}: {result.status}: {result.message}")
        self.result = result


class OCPTimeField(PointCaptureField):
    """Minimum-time field of one vehicle computed by the multi-start OCP.

    Parameters
    ----------
    speed : float
        Forward speed (length / time), > 0.
    turn_rate : float
        Turn-rate bound (rad / time), > 0.
    mesh : Mesh, optional
        Collocation mesh (default :data:`ocp.solve.DEFAULT_MESH`).
    seeds : sequence of str, optional
        Restrict the multi-start (see :func:`ocp.solve.solve_to_point`).
    on_failure : {"nan", "raise"}
        What a failed solve does (module docstring).

    Attributes
    ----------
    failures : list of OCPResult
        Failed solves so far (``on_failure="nan"``).
    results : list of OCPResult
        Every solve of the last call, in C order of the broadcast targets.

    See Also
    --------
    reach.dubins.DubinsTimeField : The closed-form field it is the ground truth of.

    Examples
    --------
    >>> from ocp import OCPTimeField
    >>> t, heading = OCPTimeField(1.0, 0.5)((0.0, 0.0, 0.0), [(3.0, 4.0)])
    >>> t.round(4).tolist()
    [5.352]
    """

    def __init__(self, speed: float, turn_rate: float, *, mesh: Mesh | None = None,
                 seeds: Sequence[str] | None = None, on_failure: str = "nan") -> None:
        self.speed = check_positive_finite("speed", speed)
        self.turn_rate = check_positive_finite("turn_rate", turn_rate)
        if on_failure not in ("nan", "raise"):
            raise ValueError(f"on_failure must be 'nan' or 'raise', got {on_failure!r}")
        self.mesh = DEFAULT_MESH if mesh is None else mesh
        self.seeds = None if seeds is None else tuple(seeds)
        self.on_failure = on_failure
        self.failures: list[OCPResult] = []
        self.results: list[OCPResult] = []

    def _solve_all(self, start, targets, width, solve):
        s = np.asarray(start, float)
        g = np.asarray(targets, float)
        if s.ndim == 0 or s.shape[-1] != 3:
            raise ValueError(f"start must have shape (..., 3), got shape {s.shape}")
        if g.ndim == 0 or g.shape[-1] != width:
            raise ValueError(f"targets must have shape (..., {width}), got shape {g.shape}")
        shape = np.broadcast_shapes(s.shape[:-1], g.shape[:-1])
        s = np.broadcast_to(s, shape + (3,)).reshape(-1, 3)
        g = np.broadcast_to(g, shape + (width,)).reshape(-1, width)
        times = np.empty(len(g))
        heads = np.empty(len(g))
        self.results = []
        for i in range(len(g)):
            r = solve(s[i], g[i], self.speed, self.turn_rate, mesh=self.mesh, seeds=self.seeds)
            self.results.append(r)
            if not r.success:
                if self.on_failure == "raise":
                    raise OCPSolveError(r)
                self.failures.append(r)
            times[i], heads[i] = r.time, r.final_heading
        return times.reshape(shape), heads.reshape(shape)

    def __call__(
        self, start: ArrayLike, points: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Minimum times to ``points`` (..., 2) and arrival headings in [-pi, pi), global
        frame; NaN where a solve failed (``on_failure="nan"``)."""
        return self._solve_all(start, points, 2, solve_to_point)

    def to_pose(self, start: ArrayLike, goals: ArrayLike) -> NDArray[np.float64]:
        """Minimum times to poses ``goals`` (..., 3); NaN where a solve failed."""
        return self._solve_all(start, goals, 3, solve_to_pose)[0]

    def at_point(self, start: tuple[float, float, float], x: float,
                 y: float) -> tuple[float, float]:
        """(minimum time, arrival heading in [-pi, pi)) to the one point (x, y), global
        frame; (NaN, NaN) when the solve failed (``on_failure="nan"``). The
        :class:`reach.dubins.TimeField` point form, e.g. for
        :meth:`reach.sets.DominanceRegion.margin_at`."""
        t, h = self._solve_all(start, (float(x), float(y)), 2, solve_to_point)
        return float(t), float(h)
