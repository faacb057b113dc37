"""Checks of one number: each returns it as a float or raises ``ValueError`` naming it.

Units: whatever the quantity's (the checks only compare with 0, 1 and infinity).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["check_finite", "check_nonnegative_finite", "check_positive_finite", "check_probability",
           "check_turn_rate"]


def _finite_real(name: str, value) -> float:
    """``value`` as a finite float, or ``ValueError`` naming ``name`` (strings, bytes and
    booleans are not numbers here)."""
    t = type(value)
    if isinstance(value, str | bytes | bool) or (
        t.__module__ == "numpy" and t.__name__ in ("bool", "bool_")
    ):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    try:
        v = float(value)
    except OverflowError:
        raise ValueError(f"{name} must be finite, got an integer too large for a float") from None
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number, got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {v}")
    return v


def check_positive_finite(name: str, value: float) -> float:
    """Return ``value`` as a float, or raise ``ValueError`` naming ``name``.

    The condition is ``0 < value < inf`` (NaN fails it). Strings, bytes and booleans are not
    numbers here; an integer too large for a float is not finite.

    Parameters
    ----------
    name : str
        The quantity's name, for the error message.
    value : float
        The value to check (any real number type).

    Returns
    -------
    float
        ``value`` as a float.

    Raises
    ------
    ValueError
        When ``value`` is not a real number with 0 < value < inf.

    See Also
    --------
    reach.params.check_nonnegative_finite : Zero allowed.
    reach.params.check_probability : A value in [0, 1].

    Examples
    --------
    >>> from reach.params import check_positive_finite
    >>> check_positive_finite('r_T', 10)
    10.0
    >>> try:
    ...     check_positive_finite('r_T', -1.0)
    ... except ValueError as e:
    ...     print(e)
    r_T must be > 0, got -1.0
    """
    v = _finite_real(name, value)
    if v <= 0.0:
        raise ValueError(f"{name} must be > 0, got {v}")
    return v


def check_finite(name: str, value: float) -> float:
    """Return ``value`` as a finite float, or raise ``ValueError`` naming ``name``.

    Parameters
    ----------
    name : str
        The quantity's name, for the error message.
    value : float
        The value to check (any real number type; strings and booleans are refused).

    Returns
    -------
    float
        ``value`` as a float.

    Raises
    ------
    ValueError
        When ``value`` is not a finite real number.

    Examples
    --------
    >>> from reach.params.checks import check_finite
    >>> check_finite('MEAN', -1)
    -1.0
    """
    return _finite_real(name, value)


def check_nonnegative_finite(name: str, value: float) -> float:
    """Return ``value`` as a float, or raise ``ValueError`` naming ``name``.

    The condition is ``0 <= value < inf`` (NaN fails it); otherwise as
    :func:`check_positive_finite`.

    Parameters
    ----------
    name : str
        The quantity's name, for the error message.
    value : float
        The value to check (any real number type).

    Returns
    -------
    float
        ``value`` as a float (``-0.0`` becomes ``0.0``).

    Raises
    ------
    ValueError
        When ``value`` is not a real number with 0 <= value < inf.

    See Also
    --------
    reach.params.check_positive_finite : Zero refused.

    Examples
    --------
    >>> from reach.params import check_nonnegative_finite
    >>> check_nonnegative_finite('capture_radius', 0)
    0.0
    """
    v = _finite_real(name, value)
    if v < 0.0:
        raise ValueError(f"{name} must be >= 0, got {v}")
    return v + 0.0  # -0.0 -> 0.0


def check_turn_rate(name: str, value: float) -> float:
    """Return a turn-rate bound as a float, or raise ``ValueError`` naming ``name``.

    The condition is ``0 < value <= inf``: ``inf`` is a holonomic vehicle (no turn
    constraint, turning radius 0); NaN, strings, bytes and booleans fail.

    Parameters
    ----------
    name : str
        The rate's name, for the error message.
    value : float
        The value to check (rad / time; any real number type).

    Returns
    -------
    float
        ``value`` as a float (``math.inf`` for a holonomic vehicle).

    Raises
    ------
    ValueError
        When ``value`` is not a real number with 0 < value <= inf.

    Examples
    --------
    >>> from reach.params import check_turn_rate
    >>> check_turn_rate("omega_D", 0.5), check_turn_rate("omega_D", float("inf"))
    (0.5, inf)
    >>> check_turn_rate("omega_D", 0.0)
    Traceback (most recent call last):
    ...
    ValueError: omega_D must be ...
    """
    if isinstance(value, float | np.floating) and value == math.inf:
        return math.inf
    try:
        return check_positive_finite(name, value)
    except ValueError as exc:
        raise ValueError(f"{exc} (a turn rate is > 0; inf for a holonomic vehicle)") from None


def check_probability(name: str, value: float) -> float:
    """Return ``value`` as a float in [0, 1], or raise ``ValueError`` naming ``name``.

    Booleans are not numbers here.

    Parameters
    ----------
    name : str
        The probability's name, for the error message.
    value : float
        The value to check (any real number type).

    Returns
    -------
    float
        ``value`` as a float in [0, 1].

    Raises
    ------
    ValueError
        When ``value`` is not a finite real number in [0, 1].

    See Also
    --------
    reach.params.check_positive_finite : A positive finite value.

    Examples
    --------
    >>> from reach.params import check_probability
    >>> check_probability('p1', 0.5)
    0.5
    >>> try:
    ...     check_probability('p1', 1.5)
    ... except ValueError as e:
    ...     print(e)
    p1 must be in [0, 1], got 1.5
    """
    if isinstance(value, bool | np.bool_):
        raise ValueError(f"{name} must be a real number in [0, 1], got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number in [0, 1], got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {v}")
    if not 0.0 <= v <= 1.0:
        raise ValueError(f"{name} must be in [0, 1], got {v}")
    return v
