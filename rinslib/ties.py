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

__all__ = ["TIE_RTOL", "TIE_ATOL", "tied", "argmin", "argmax", "winners", "order", "classes"]

TIE_RTOL = 1e-9
"""Relative tie tolerance of every discrete outcome (values this close are equal)."""
TIE_ATOL = 0.0
"""Absolute tie tolerance (in the values' own unit) added to the relative one."""


def tied(a, b, rtol: float = TIE_RTOL, atol: float = TIE_ATOL) -> np.ndarray:
    """Whether ``a`` and ``b`` are a tie, elementwise: ``|a - b| <= rtol * max(|a|, |b|) + atol``.
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    with np.errstate(invalid="ignore"):  # inf - inf: equal infinities are a tie, below
        d = np.abs(a - b)
        near = (d <= rtol * np.maximum(np.abs(a), np.abs(b)) + atol) & np.isfinite(d)
    return near | (a == b)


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
    """Index of the smallest value (flat, or along ``axis``); among values tied with it, the
    lowest index (NaN refused).
    """
    return _extreme(values, axis, rtol, atol, lowest=True)


def argmax(values, axis: int | None = None, rtol: float = TIE_RTOL,
           atol: float = TIE_ATOL):
    """Index of the largest value (flat, or along ``axis``); among values tied with it, the lowest
    index (NaN refused).
    """
    return _extreme(values, axis, rtol, atol, lowest=False)


def winners(values, lowest: bool = True, rtol: float = TIE_RTOL,
            atol: float = TIE_ATOL) -> np.ndarray:
    """Every index (ascending) of a 1-D array tied with its best value (the smallest if
    ``lowest``).
    """
    v = np.asarray(values, dtype=float).ravel()
    if v.size == 0 or np.isnan(v).any():
        raise ValueError("winners need finite values")
    return np.flatnonzero(tied(v, v.min() if lowest else v.max(), rtol, atol))


def classes(values, axis: int | None = None, descending: bool = False,
            rtol: float = TIE_RTOL, atol: float = TIE_ATOL) -> np.ndarray:
    """Tie class of each value: 0 for the best, +1 at every gap beyond the tie tolerance between
    neighbours in sorted order (values that differ by rounding only share one).
    """
    v = np.asarray(values, dtype=float)
    if axis is None:
        v, axis = v.ravel(), 0
    if np.isnan(v).any():
        raise ValueError("cannot order values that include NaN")
    v = np.moveaxis(v, axis, -1)
    s = -v if descending else v
    o = np.argsort(s, axis=-1, kind="stable")
    ss = np.take_along_axis(s, o, axis=-1)
    step = ~tied(ss[..., 1:], ss[..., :-1], rtol, atol)
    cls = np.concatenate([np.zeros(ss.shape[:-1] + (1,), np.int64),
                          np.cumsum(step, axis=-1, dtype=np.int64)], axis=-1)
    out = np.empty_like(cls)
    np.put_along_axis(out, o, cls, axis=-1)
    return np.moveaxis(out, -1, axis)


def order(values, descending: bool = False, rtol: float = TIE_RTOL,
          atol: float = TIE_ATOL, axis: int | None = None) -> np.ndarray:
    """Indices that sort values (flat or along ``axis``), values within the tie tolerance of the
    previous one kept in index order (a stable sort of their tie classes).
    """
    v = np.asarray(values, dtype=float)
    if axis is None:
        v, axis = v.ravel(), 0
    cls = np.moveaxis(classes(v, axis, descending, rtol, atol), axis, -1)
    idx = np.broadcast_to(np.arange(cls.shape[-1]), cls.shape)
    return np.moveaxis(np.lexsort((idx, cls), axis=-1), -1, axis)
