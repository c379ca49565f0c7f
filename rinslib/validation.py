"""Input checks shared by the library: clear ``ValueError`` messages that name the input.

Every public entry point validates its numbers with these before any numerical kernel sees
them, so that bad input never ends as a crash inside numba or a silent NaN.
"""
from __future__ import annotations

import math

__all__ = ["finite_number", "positive_number", "nonnegative_number"]


def finite_number(value, what: str) -> float:
    """``float(value)``, checked to be a finite number.

    Parameters
    ----------
    value : object
        The input; anything ``float()`` accepts except ``bool``.
    what : str
        What the value is, for the error message (e.g. ``"turntable rate"``).

    Returns
    -------
    float
        ``float(value)``.

    Raises
    ------
    ValueError
        If ``value`` is a ``bool``, cannot be converted by ``float()``, or is not finite
        (NaN, +-inf); the message names ``what``.
    """
    if isinstance(value, bool):
        raise ValueError(f"{what} must be a number, got {value!r}")
    try:
        v = float(value)
    except OverflowError:
        raise ValueError(f"{what} must be finite, got a number too large for a float") from None
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{what} must be finite, got {value!r}")
    return v


def positive_number(value, what: str) -> float:
    """``float(value)``, checked to be a finite number > 0.

    Parameters
    ----------
    value : object
        The input, as for :func:`finite_number`.
    what : str
        What the value is, for the error message.

    Returns
    -------
    float
        ``float(value)``, > 0.

    Raises
    ------
    ValueError
        If ``value`` is not a finite number (:func:`finite_number`) or is <= 0.
    """
    v = finite_number(value, what)
    if v <= 0:
        raise ValueError(f"{what} must be positive, got {value!r}")
    return v


def nonnegative_number(value, what: str) -> float:
    """``float(value)``, checked to be a finite number >= 0.

    Parameters
    ----------
    value : object
        The input, as for :func:`finite_number`.
    what : str
        What the value is, for the error message.

    Returns
    -------
    float
        ``float(value)``, >= 0.

    Raises
    ------
    ValueError
        If ``value`` is not a finite number (:func:`finite_number`) or is < 0.
    """
    v = finite_number(value, what)
    if v < 0:
        raise ValueError(f"{what} must be >= 0, got {value!r}")
    return v
