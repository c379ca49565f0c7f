"""Discrete outcomes that rounding cannot flip: the lowest, the highest and the order of
computed values, with a stated tie tolerance and the lowest index as the tie-break.

Two floating-point values within ``rtol * max(|a|, |b|) + atol`` of each other are a tie.
Among tied candidates the one with the lowest index wins, so a result that differs by
1e-15 between two BLAS kernels, thread counts or executors gives the same winner, the same
stop and the same rank everywhere. Every argmin, argmax, "lowest scheme", best or worst
start stop and design rank of the library goes through these functions.
"""
from __future__ import annotations

import numpy as np

__all__ = ["TIE_RTOL", "TIE_ATOL", "tied", "argmin", "argmax", "winners", "order"]

TIE_RTOL = 1e-9
"""Relative tie tolerance of every discrete outcome (values this close are equal)."""
TIE_ATOL = 0.0
"""Absolute tie tolerance (in the values' own unit) added to the relative one."""


def tied(a, b, rtol: float = TIE_RTOL, atol: float = TIE_ATOL) -> np.ndarray:
    """Whether ``a`` and ``b`` are equal within the tie tolerance (elementwise).

    Parameters
    ----------
    a, b : array_like
        Values of the same unit, broadcast against each other.
    rtol, atol : float
        Relative and absolute tolerance: ``|a - b| <= rtol * max(|a|, |b|) + atol``.

    Returns
    -------
    numpy.ndarray of bool
        True where the two are a tie.
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return np.abs(a - b) <= rtol * np.maximum(np.abs(a), np.abs(b)) + atol


def _extreme(values, axis, rtol, atol, lowest: bool):
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        raise ValueError("no values to choose from")
    if np.isnan(v).any():
        raise ValueError("cannot choose among values that include NaN")
    ref = (v.min if lowest else v.max)(axis=axis, keepdims=axis is not None)
    near = tied(v, ref, rtol, atol)
    if axis is None:
        return int(np.flatnonzero(near.ravel())[0])
    return np.argmax(near, axis=axis)  # first True along the axis: the lowest index


def argmin(values, axis: int | None = None, rtol: float = TIE_RTOL,
           atol: float = TIE_ATOL):
    """Index of the smallest value; among values tied with it, the lowest index.

    Parameters
    ----------
    values : array_like
        Finite values (NaN refused).
    axis : int, optional
        Axis to reduce; None (default) for the flat index of the whole array.
    rtol, atol : float
        Tie tolerance (:func:`tied`).

    Returns
    -------
    int or numpy.ndarray
        The flat index (``axis=None``) or the indices along ``axis``.
    """
    return _extreme(values, axis, rtol, atol, lowest=True)


def argmax(values, axis: int | None = None, rtol: float = TIE_RTOL,
           atol: float = TIE_ATOL):
    """Index of the largest value; among values tied with it, the lowest index.

    Parameters
    ----------
    values : array_like
        Finite values (NaN refused).
    axis : int, optional
        Axis to reduce; None (default) for the flat index of the whole array.
    rtol, atol : float
        Tie tolerance (:func:`tied`).

    Returns
    -------
    int or numpy.ndarray
        The flat index (``axis=None``) or the indices along ``axis``.
    """
    return _extreme(values, axis, rtol, atol, lowest=False)


def winners(values, lowest: bool = True, rtol: float = TIE_RTOL,
            atol: float = TIE_ATOL) -> np.ndarray:
    """Every index tied with the best value of a 1-D array (ascending).

    Parameters
    ----------
    values : array_like
        (n,) finite values.
    lowest : bool
        True: the best is the smallest value; False: the largest.
    rtol, atol : float
        Tie tolerance (:func:`tied`).

    Returns
    -------
    numpy.ndarray of int
        The indices whose value ties the best one; length 1 when there is no tie.
    """
    v = np.asarray(values, dtype=float).ravel()
    if v.size == 0 or np.isnan(v).any():
        raise ValueError("winners need finite values")
    return np.flatnonzero(tied(v, v.min() if lowest else v.max(), rtol, atol))


def order(values, descending: bool = False, rtol: float = TIE_RTOL,
          atol: float = TIE_ATOL) -> np.ndarray:
    """Indices that sort a 1-D array, values within the tie tolerance of the previous one
    kept in index order (a stable sort of values rounded to their tie classes).

    Parameters
    ----------
    values : array_like
        (n,) finite values.
    descending : bool
        Largest first when True.
    rtol, atol : float
        Tie tolerance (:func:`tied`), applied between neighbours in sorted order.

    Returns
    -------
    numpy.ndarray of int
        (n,) the permutation.
    """
    v = np.asarray(values, dtype=float).ravel()
    if np.isnan(v).any():
        raise ValueError("cannot order values that include NaN")
    s = -v if descending else v
    o = np.argsort(s, kind="stable")
    cls = np.zeros(len(v), dtype=np.int64)  # tie class of each sorted value
    cls[1:] = np.cumsum(~tied(s[o[1:]], s[o[:-1]], rtol, atol))
    key = np.empty(len(v), dtype=np.int64)
    key[o] = cls
    return np.lexsort((np.arange(len(v)), key))
