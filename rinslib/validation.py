"""Input checks shared by the library: clear ``ValueError`` messages that name the input.

Every public entry point validates its numbers with these before any numerical kernel sees
them, so that bad input never ends as a crash inside numba or a silent NaN.
"""
from __future__ import annotations

import math

__all__ = ["finite_number", "positive_number", "nonnegative_number"]


def finite_number(value, what: str) -> float:
    """``float(value)``; ``ValueError`` naming ``what`` if it is not a finite number."""
    if isinstance(value, bool):
        raise ValueError(f"{what} must be a number, got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{what} must be finite, got {value!r}")
    return v


def positive_number(value, what: str) -> float:
    """A finite number > 0, else ``ValueError`` naming ``what``."""
    v = finite_number(value, what)
    if v <= 0:
        raise ValueError(f"{what} must be positive, got {value!r}")
    return v


def nonnegative_number(value, what: str) -> float:
    """A finite number >= 0, else ``ValueError`` naming ``what``."""
    v = finite_number(value, what)
    if v < 0:
        raise ValueError(f"{what} must be >= 0, got {value!r}")
    return v
