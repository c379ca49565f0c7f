"""Generic operations on residual curves: combining error components, summaries, integrals.

Used by :mod:`rinslib.modulation` (which re-exports every name here) and
:mod:`rinslib.velocity`; no physics of its own. Units are those of the curves passed in.
"""
from __future__ import annotations

import numpy as np

__all__ = ["COMBINES", "combine_components", "metric_summary", "simpson", "abs_linear_integral"]

COMBINES = ("sum", "rss")
"""Ways to combine error components: ``sum`` (all equal to 1) or ``rss`` (independent)."""


def combine_components(R: np.ndarray, e: np.ndarray, combine: str = "sum") -> np.ndarray:
    """Combine per-component curves with a unit error vector.

    Parameters
    ----------
    R : array (..., c)
        Curves per error component (any unit; last axis the components).
    e : array (c,)
        Unit error vector: which components are switched on (and, for ``sum``, by how much).
    combine : {"sum", "rss"}
        ``sum``: all selected components equal to 1 at once (the paper's "let all be
        equal"), ``R @ e``; ``rss``: root-sum-square over the selected components, i.e. the
        standard deviation of the curve for independent zero-mean errors of unit standard
        deviation (no sign).

    Returns
    -------
    numpy.ndarray, shape (...)
        The combined curve, in the unit of ``R``.
    """
    if combine == "sum":
        return R @ e
    if combine == "rss":
        return np.sqrt((R[..., e != 0] ** 2).sum(axis=-1))
    raise ValueError(f"unknown combine {combine!r}; known: {', '.join(COMBINES)}")


def metric_summary(curve: np.ndarray) -> dict:
    """Max and mean of ``|curve|`` per column.

    Parameters
    ----------
    curve : array (N+1, ...)
        A curve after positions 0..N (any unit).

    Returns
    -------
    dict
        ``max`` of ``|curve|`` over positions 0..N and ``mean`` over 1..N, each of shape
        ``curve.shape[1:]``, in the unit of ``curve``.
    """
    a = np.abs(np.asarray(curve, dtype=float))
    return {"max": a.max(axis=0), "mean": a[1:].mean(axis=0)}


def simpson(t, y):
    """Composite Simpson rule on a uniform grid with an even number of intervals.

    Parameters
    ----------
    t : array (m,)
        Uniform sample times (s), ``m - 1`` even.
    y : array (m, ...)
        Samples (any unit) along the first axis.

    Returns
    -------
    numpy.ndarray, shape y.shape[1:]
        ``int y dt`` (unit of y times s).
    """
    h = (t[-1] - t[0]) / (len(t) - 1)
    w = np.ones(len(t))
    w[1:-1:2], w[2:-1:2] = 4.0, 2.0
    return h / 3.0 * np.tensordot(w, y, axes=(0, 0))


def abs_linear_integral(a, b, T):
    """Exact ``int_0^T |a + (b - a) t / T| dt`` of a linear segment, elementwise.

    Parameters
    ----------
    a, b : float or array
        Values at the start and the end of the segment (any unit).
    T : float or array
        Length of the segment (s).

    Returns
    -------
    numpy.ndarray
        The integral (unit of a times s); a sign change inside the segment is handled.
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    same = a * b >= 0
    with np.errstate(divide="ignore", invalid="ignore"):
        cross = (a * a + b * b) / (2.0 * np.abs(a - b))
    return T * np.where(same, 0.5 * (np.abs(a) + np.abs(b)), np.nan_to_num(cross))
