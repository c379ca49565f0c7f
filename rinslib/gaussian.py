"""Correlated Gaussian draws that do not depend on the machine: the covariance factor.

A correlated draw ``x = L z`` (``z`` standard normal, ``L L^T = Q``) is only as reproducible
as the factor ``L``. An eigenvector factor ``V sqrt(W)`` is not: where eigenvalues are
equal or nearly so (the east and north channels of the error model are symmetric, so are
roll and pitch after an alignment) the eigenbasis is arbitrary within their subspace, and
LAPACK's choice depends on the BLAS kernel and the thread count. The factor used here is
the Cholesky factor of ``Q`` in the fixed order of its states: unique for a positive
definite ``Q`` and a continuous function of it, so that rounding differences in ``Q`` move
the draws by rounding differences only. It is computed by elementwise operations in a
fixed order (no BLAS call), stacked over any leading dimensions.
"""
from __future__ import annotations

import numpy as np

__all__ = ["covariance_factor"]

_FACTOR_RTOL = 1e-12
"""A pivot whose remaining variance is at most this fraction of its diagonal entry is zero
(the state is, within rounding, a combination of the earlier ones)."""


def covariance_factor(Q, rtol: float = _FACTOR_RTOL) -> np.ndarray:
    """Lower-triangular ``L`` (..., n, n) with ``L L^T = Q`` (Cholesky) of positive semidefinite
    ``Q``.

    Column ``j`` is ``(Q[:, j] - L[:, :j] L[j, :j]) / L[j, j]`` with ``L[j, j] = sqrt(Q[j, j] -
    |L[j, :j]|^2)`` (Golub and Van Loan, *Matrix Computations*, 4th ed., Algorithm 4.2.2), the
    sums in index order; a pivot whose remaining variance is at most ``rtol * Q[j, j]`` gives a
    zero column (a state without noise of its own draws none). Only the lower triangle is read.
    """
    Q = np.asarray(Q, dtype=float)
    if Q.ndim < 2 or Q.shape[-1] != Q.shape[-2]:
        raise ValueError(f"a covariance factor needs square matrices, got shape {Q.shape}")
    if not np.all(np.isfinite(Q)):
        raise ValueError("a covariance factor needs finite matrices")
    n = Q.shape[-1]
    diag = np.diagonal(Q, axis1=-2, axis2=-1)
    if np.any(diag < 0):
        raise ValueError("a covariance matrix has a negative variance")
    L = np.zeros(Q.shape)
    for j in range(n):
        rest = Q[..., j, j].copy()
        for k in range(j):
            rest -= L[..., j, k] * L[..., j, k]
        ok = rest > rtol * Q[..., j, j]
        pivot = np.sqrt(np.where(ok, rest, 1.0))
        L[..., j, j] = np.where(ok, pivot, 0.0)
        for i in range(j + 1, n):
            acc = Q[..., i, j].copy()
            for k in range(j):
                acc -= L[..., i, k] * L[..., j, k]
            L[..., i, j] = np.where(ok, acc / pivot, 0.0)
    return L
