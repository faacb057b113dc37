"""What the law of the arrival angle does to the capture percentage (issue 34): the limit
percentage(inf) against the von Mises concentration KAPPA.

One analysis (r_D*, the capture point and the guarding arcs do not depend on the law), then
for each KAPPA the chain on the defender's configuration (:mod:`reach.game.defender_chain`)
under von Mises(MEAN, KAPPA). KAPPA = 0 is the uniform law, so the first row is the
two-state chain's percentage(inf). Angles in radians, percentages in [0, 100].
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from reach.game import analyze, configuration_chain
from reach.game.defender_chain import DEFAULT_GRID
from reach.game.readings import HEAD_ON
from reach.params import GameParams
from reach.params.arrivals import ArrivalModel
from reach.params.checks import check_finite

__all__ = ["DensityStudy", "run_density_study"]


@dataclass(frozen=True, kw_only=True)
class DensityStudy:
    """The rows of :func:`run_density_study`.

    Attributes
    ----------
    params : GameParams
        The parameters analysed.
    reading : str
        The reading of r_D* (``head-on`` by default: the paper's numbers).
    mean : float
        The von Mises mean direction MEAN (rad, global frame).
    n_grid : int
        Cells of the chain on the capture circle.
    uniform_percentage_inf : float
        The two-state chain's percentage(inf) (the paper's uniform law).
    rows : tuple of dict
        Per KAPPA: ``kappa``; ``percentage_inf``; ``p_first`` (the first intruder's capture
        probability); ``p_circle`` (the capture probability on the capture circle averaged
        under the limit law); ``converged``.
    """

    params: GameParams
    reading: str
    mean: float
    n_grid: int
    uniform_percentage_inf: float
    rows: tuple[dict, ...]


def run_density_study(kappas: Sequence[float], params: GameParams | None = None,
                      mean: float = 0.0, reading: str = HEAD_ON, n_grid: int = DEFAULT_GRID,
                      progress: Callable[[str], object] | None = None) -> DensityStudy:
    """percentage(inf) under von Mises(``mean``, KAPPA) arrivals for each KAPPA.

    Parameters
    ----------
    kappas : sequence of float
        Concentrations KAPPA >= 0 (dimensionless).
    params : GameParams, optional
        Default: the paper's.
    mean : float
        The mean direction MEAN (rad).
    reading : str
        ``pointwise`` or ``head-on``.
    n_grid : int
        Cells of the chain on the capture circle.
    progress : callable, optional
        Called with a one-line message after each KAPPA.

    Returns
    -------
    DensityStudy

    Raises
    ------
    ValueError
        For a KAPPA < 0 or non-finite, a non-finite MEAN (before any work), or a reading
        without a unique capture point.

    Examples
    --------
    >>> from experiments.studies.density_study import run_density_study
    >>> s = run_density_study([0.0, 2.0], n_grid=1024)
    >>> [round(r["percentage_inf"], 2) for r in s.rows]
    [66.62, 84.94]
    """
    params = GameParams.paper() if params is None else params
    mean = check_finite("MEAN", mean)
    laws = [ArrivalModel.von_mises(mean, k) for k in kappas]  # validates every KAPPA first
    say = progress or (lambda msg: None)
    res = analyze(params, reading)[reading]
    if res.chain is None:
        raise ValueError(f"reading {reading!r}: the chain is undefined ({'; '.join(res.notes)})")
    rows = []
    for law in laws:
        chain = configuration_chain(res, law, n_grid)
        rows.append({"kappa": law.kappa, "percentage_inf": chain.percentage_inf,
                     "p_first": chain.p_start, "p_circle": chain.mean_circle_capture,
                     "converged": chain.converged})
        say(f"KAPPA = {law.kappa:g}: percentage(inf) = {chain.percentage_inf:.4f} %")
    return DensityStudy(params=params, reading=res.reading, mean=mean, n_grid=int(n_grid),
                        uniform_percentage_inf=float(res.chain.percentage_inf),
                        rows=tuple(rows))
