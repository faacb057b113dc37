"""What a certificate of the toolkit proves, and the capture condition, as the outputs say it.

Units: the capture radius eps is a length in the paper's units.
"""

from __future__ import annotations

from reach.params.checks import check_nonnegative_finite

__all__ = ["CERTIFICATE_STATEMENT", "capture_condition", "certified_claim"]

CERTIFICATE_STATEMENT = (
    "a certificate is for the capture radius eps it was computed with: a positive margin "
    "proves that no defender strategy ever comes within eps of the intruder along the path "
    "(eps = 0, point capture, the paper's model: never at the intruder's position at the "
    "same time)")
"""What every certificate of the toolkit proves, in the words the docs and the commands use
(breach certificates, the guaranteed region G and the ``guaranteed`` reading)."""


def capture_condition(eps: float) -> str:
    """The capture condition a result was computed with, as every output names it.

    Parameters
    ----------
    eps : float
        The defender's capture radius (length), >= 0.

    Returns
    -------
    str
        ``"point capture"`` (eps = 0, the paper's model), or ``"capture radius eps = <eps>"``
        (``%g``).

    Examples
    --------
    >>> from reach.params import capture_condition
    >>> capture_condition(0.0), capture_condition(0.1)
    ('point capture', 'capture radius eps = 0.1')
    """
    eps = check_nonnegative_finite("capture_radius", eps)
    return "point capture" if eps == 0.0 else f"capture radius eps = {eps:g}"


def certified_claim(eps: float) -> str:
    """What a positive certificate margin computed with capture radius ``eps`` proves, as
    the commands print it (:data:`CERTIFICATE_STATEMENT` for one eps).

    Parameters
    ----------
    eps : float
        The capture radius the certificate was computed with (length), >= 0.

    Returns
    -------
    str
        E.g. ``"no defender strategy ever comes within eps = 0.1 of the intruder along the
        path"``; at eps = 0 ``"... is ever at the intruder's position at the same time (point
        capture)"``.

    Examples
    --------
    >>> from reach.params import certified_claim
    >>> certified_claim(0.1)
    'no defender strategy ever comes within eps = 0.1 of the intruder along the path'
    """
    eps = check_nonnegative_finite("capture_radius", eps)
    if eps == 0.0:
        return ("no defender strategy is ever at the intruder's position at the same time "
                "along the path (point capture)")
    return f"no defender strategy ever comes within eps = {eps:g} of the intruder along the path"
