"""The covariance factor of correlated draws: a Cholesky factor that rounding cannot turn
into another basis (rinslib.gaussian)."""
import numpy as np
import pytest

from rinslib.gaussian import covariance_factor


def _spd(rng, n, batch=()):
    A = rng.standard_normal(batch + (n, n))
    return A @ np.swapaxes(A, -1, -2) + 0.1 * np.eye(n)


def test_factor_reproduces_the_covariance_and_is_lapacks_cholesky():
    rng = np.random.default_rng(3)
    Q = _spd(rng, 7, (4,))
    L = covariance_factor(Q)
    assert np.allclose(np.triu(L, 1), 0.0) and np.all(np.diagonal(L, axis1=1, axis2=2) > 0)
    assert np.allclose(L @ np.swapaxes(L, 1, 2), Q, rtol=1e-13, atol=0)
    assert np.allclose(L, np.linalg.cholesky(Q), rtol=1e-12, atol=1e-14)
    assert np.array_equal(covariance_factor(Q[2]), L[2])  # a stack is factored per matrix


def test_equal_eigenvalues_do_not_make_the_factor_ambiguous():
    """East and north channels with the same variance (a degenerate eigenvalue pair): a
    1e-15 perturbation rotates an eigenvector factor by O(1) but moves the Cholesky factor
    by rounding only."""
    Q = np.diag([2e-8, 2e-8, 5e-8])
    E = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]]) * 1e-23
    P = Q + E
    L0, L1 = covariance_factor(Q), covariance_factor(P)
    assert np.max(np.abs(L1 - L0)) <= 1e-12 * np.max(np.abs(L0))
    w0, v0 = np.linalg.eigh(Q)
    w1, v1 = np.linalg.eigh(P)
    f0, f1 = v0 * np.sqrt(w0), v1 * np.sqrt(w1)
    # the eigen-factor of the perturbed matrix is a different basis (up to column signs)
    assert np.max(np.abs(np.abs(f1) - np.abs(f0))) > 0.1 * np.max(np.abs(f0))


def test_semidefinite_covariances_give_zero_columns():
    assert np.array_equal(covariance_factor(np.zeros((3, 3))), np.zeros((3, 3)))
    Q = np.diag([4.0, 0.0, 9.0])
    assert np.array_equal(covariance_factor(Q), np.diag([2.0, 0.0, 3.0]))
    rng = np.random.default_rng(1)
    B = rng.standard_normal((5, 3))
    B[:, 2] = B[:, 0] + B[:, 1]       # the third state is the sum of the first two
    Q = B.T @ B
    L = covariance_factor(Q)
    assert np.all(np.isfinite(L)) and np.allclose(L @ L.T, Q, rtol=0, atol=1e-12 * Q.max())
    assert abs(L[2, 2]) < 1e-5 * np.sqrt(Q[2, 2])


@pytest.mark.parametrize("bad", [np.ones(3), np.ones((2, 3)), np.diag([1.0, -1.0]),
                                 np.array([[1.0, np.nan], [np.nan, 1.0]])])
def test_bad_covariances_are_refused(bad):
    with pytest.raises(ValueError):
        covariance_factor(bad)
