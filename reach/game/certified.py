"""The certified analyses at a head-on engagement: the guaranteed region G and the breach
search, with the engagement's configurations and time fields.

:mod:`reach.certify` works on configurations and time fields; these entry points give it
those of a :class:`~reach.game.setting.HeadOnEngagement`. Frame: the head-on local frame
(target disk of radius r_T at the origin, defender (r, 0, 0), intruder (r + rho_A, 0, pi));
lengths, times with the defender's speed 1, radians.
"""

from __future__ import annotations

from reach.certify.breach import BreachSearch, breach_search
from reach.certify.guaranteed import GuaranteedRegion, guaranteed_region
from reach.certify.resolution import DEFAULT_RESOLUTION, LatticeResolution
from reach.game.setting import HeadOnEngagement

__all__ = ["CERTIFICATES", "check_engagement", "head_on_breach", "head_on_guaranteed"]

#: What refuses a holonomic agent here, and why (for the message).
CERTIFICATES = ("the certificates (G, the breach search, the guaranteed reading): they are "
                "built for Dubins agents, a lattice of a Dubins intruder's primitives (arcs of "
                "radius R_A > 0) and a Dubins defender bounded by its turning circles")


def check_engagement(engagement: HeadOnEngagement) -> HeadOnEngagement:
    """``engagement``, or ``TypeError`` saying how to build one, or ``ValueError`` naming the
    turn rate of a holonomic agent (:data:`CERTIFICATES`: for Dubins agents only).

    Parameters
    ----------
    engagement : HeadOnEngagement
        The value to check.

    Returns
    -------
    HeadOnEngagement
        ``engagement`` itself.

    Examples
    --------
    >>> import math
    >>> from reach.game import check_engagement, head_on
    >>> from reach.params import GameParams
    >>> eng = head_on(GameParams.paper(), 25.0 / 3.0)
    >>> check_engagement(eng) is eng
    True
    >>> check_engagement(head_on(GameParams.paper().replace(omega_A=math.inf), 8.0))
    Traceback (most recent call last):
    ...
    ValueError: omega_A must be finite for the certificates ...
    """
    if not isinstance(engagement, HeadOnEngagement):
        raise TypeError("engagement must be a HeadOnEngagement (reach.game.head_on(params, r)),"
                        f" got {type(engagement).__name__}")
    engagement.params.require_dubins(CERTIFICATES)
    return engagement


def head_on_guaranteed(
    engagement: HeadOnEngagement, resolution: LatticeResolution = DEFAULT_RESOLUTION, **kw
) -> GuaranteedRegion:
    """G at the head-on engagement (local frame), with its two time fields.

    Parameters
    ----------
    engagement : HeadOnEngagement
        The engagement (:func:`reach.game.head_on`), at its radius r.
    resolution : LatticeResolution
        The lattice's resolution.
    **kw
        Further options of :func:`reach.certify.guaranteed_region` (``boundary``, ``window``,
        ``max_states``).

    Returns
    -------
    GuaranteedRegion
        G in the head-on local frame.

    Examples
    --------
    >>> from reach.certify import LatticeResolution
    >>> from reach.game import head_on, head_on_guaranteed
    >>> from reach.params import GameParams
    >>> coarse = LatticeResolution(spacing=0.25, headings=16)  # fast, approximate
    >>> G = head_on_guaranteed(head_on(GameParams.paper(), 25.0 / 3.0), coarse)
    >>> bool(G.contains([(9.0, 2.0)])[0])
    True
    """
    e = check_engagement(engagement)
    return guaranteed_region(e.xi_A_local, e.xi_D_local, e.field_A, e.field_D, resolution,
                             **kw)


def head_on_breach(engagement: HeadOnEngagement, lattice: GuaranteedRegion | None = None,
                   **kw) -> BreachSearch:
    """:func:`reach.certify.breach_search` at the head-on engagement (local frame: target disk
    of radius r_T at the origin).

    Parameters
    ----------
    engagement : HeadOnEngagement
        The engagement (:func:`reach.game.head_on`), at its radius r.
    lattice : GuaranteedRegion, optional
        G at this engagement (local frame); adds the ``lattice`` and ``field`` families.
    **kw
        Further options of :func:`reach.certify.breach_search` (grid sizes, ``n_refine``).

    Returns
    -------
    BreachSearch
        As :func:`reach.certify.breach_search`, in the head-on local frame.

    Examples
    --------
    >>> from reach.game import head_on, head_on_breach
    >>> from reach.params import GameParams
    >>> search = head_on_breach(head_on(GameParams.paper(), 25.0 / 3.0), n_angles=24,
    ...                         n_headings=8, n_aims=6)
    >>> search.best.value > 0  # positive: no defender strategy meets this path
    True
    """
    e = check_engagement(engagement)
    return breach_search(e.xi_A_local, e.xi_D_local, e.field_A, e.field_D, (0.0, 0.0),
                         e.params.r_T, lattice=lattice, **kw)
