"""The first time a function of time reaches 0: the simulator's event search.

Frame-free (times in the game's time unit). For a distance between two Dubins motions
(:class:`reach.dubins.motion.Separation`) the search uses the motions' interval bounds; any
vectorized function with a Lipschitz constant works.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize_scalar

__all__ = ["first_crossing"]


def first_crossing(f, t0, t1, lipschitz, n=256, tol=1e-10, depth=0):
    """The first t in [t0, t1] where f(t) <= 0, to ``tol``, or None.

    ``f`` is vectorized with Lipschitz constant ``lipschitz`` (for a distance between the
    agents, the sum of their speeds). On a sample interval [a, b], f >= (f(a) + f(b)) / 2 -
    lipschitz (b - a) / 2, so an interval whose bound is positive holds no crossing; an ``f``
    with a ``with_bounds(ts) -> (values, interval lower bounds)`` method (a
    :class:`Separation`) supplies sharper bounds itself. Runs of the other intervals are
    resampled in time order; after two levels (where a near-touch of 0 would otherwise
    multiply the intervals) a run is settled by a bounded minimization. A sampled sign change
    is refined by bisection (the returned time has f <= 0). Touches of 0 narrower than
    ``tol`` are not reported.

    Parameters
    ----------
    f : callable or Separation
        Vectorized f(t) over an array of times.
    t0, t1 : float
        The time window (time).
    lipschitz : float
        Lipschitz constant of f (length / time for a distance).
    n : int
        Samples per level of the search.
    tol : float
        Accuracy of the returned time (time).
    depth : int
        Recursion level (0 for a caller).

    Returns
    -------
    float or None
        The first time with f <= 0, None when there is none.

    Examples
    --------
    >>> import numpy as np
    >>> from reach.dubins import first_crossing
    >>> round(first_crossing(lambda t: 2.0 - np.asarray(t), 0.0, 5.0, 1.0), 6)  # 2 - t <= 0
    2.0
    """
    if t1 <= t0:
        return None
    ts = np.linspace(t0, t1, n + 1)
    if hasattr(f, "with_bounds"):
        v, bound = f.with_bounds(ts)
    else:
        v = f(ts)
        bound = 0.5 * (v[:-1] + v[1:]) - 0.5 * lipschitz * (ts[1] - ts[0])
    if v[0] <= 0:
        return float(t0)

    def scalar(t):
        return float(f(np.array([t]))[0])

    def root(a, b):  # f(a) > 0 >= f(b): bisect, keeping the end where f <= 0
        while b - a > tol:
            m = 0.5 * (a + b)
            if scalar(m) <= 0:
                b = m
            else:
                a = m
        return float(b)

    sus = np.flatnonzero(bound <= 0)
    if sus.size == 0:
        return None
    for run in np.split(sus, np.flatnonzero(np.diff(sus) > 1) + 1):
        a, b = ts[run[0]], ts[run[-1] + 1]
        neg = np.flatnonzero(v[run[0] + 1 : run[-1] + 2] <= 0)
        if neg.size:  # a sampled sign change: v > 0 at the sample before
            j = run[0] + 1 + neg[0]
            return root(ts[j - 1], ts[j])
        if b - a <= tol:
            continue
        if depth >= 2:
            res = minimize_scalar(scalar, bounds=(a, b), method="bounded",
                                  options={"xatol": max(tol, 1e-7 * (b - a))})
            if res.fun <= 0:
                return root(a, res.x)
            continue
        hit = first_crossing(f, a, b, lipschitz, 16, tol, depth + 1)
        if hit is not None:
            return hit
    return None
