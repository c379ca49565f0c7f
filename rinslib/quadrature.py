"""Numerical quadrature of the modulation integrals along a scheme's gimbal path.

This is the library's independent numerical path for the integrals that
:mod:`rinslib.modulation` derives in closed form. Along move k the gimbal angle moving
(alpha for an outer move, beta for an inner one) sweeps ``delta_k`` while the other stays
fixed. With the turntable rate in p ``omega = theta_dot * u(beta)``, where
``u = (-sin beta, 0, cos beta)`` for an outer move and ``u = e_y`` for an inner move, the
per-move integrals are (Gauss-Legendre in the swept angle, exact to rounding for these
trigonometric polynomials):

``J_k = int C_p^b d|theta|``            (3, 3)   drift term: time integral = J_k / rate
``K_k[i, j, l] = int C_ij omega_l dt``  (3, 3, 3) scale-factor and installation terms;
                                         independent of the rate profile.

These formulas are the y assignment (inner axis along base y at alpha = 0). For a path of
an x-assigned scheme the results are conjugated by ``T = Rz(-90 deg)``
(:func:`rinslib.rotations.conjugate`): ``J' = T J T^T``, ``K'_ijl = T_ia T_jb T_lc K_abc``.

Units: rad (J), dimensionless (K).
"""
from __future__ import annotations

import numpy as np

from .rotations import conjugate, gimbal_dcm
from .schemes import GimbalPath
from .validation import positive_integer

__all__ = ["move_integrals", "gauss_nodes", "GAUSS_NODES"]

GAUSS_NODES = 24
"""Default Gauss-Legendre nodes per move of the modulation integrals."""


def gauss_nodes(n: int = GAUSS_NODES):
    """Gauss-Legendre nodes and weights on [0, 1] (``n``, the nodes, a positive integer)."""
    x, w = np.polynomial.legendre.leggauss(positive_integer(n, "nodes (Gauss-Legendre)"))
    return 0.5 * (x + 1.0), 0.5 * w


def move_integrals(path: GimbalPath, nodes: int = GAUSS_NODES):
    """Per-move modulation integrals ``J`` and ``K`` of a gimbal path (module docstring)."""
    s, w = gauss_nodes(nodes)
    n = path.positions
    a0, b0 = path.alpha[:-1, None], path.beta[:-1, None]
    d = path.delta[:, None]
    outer = (path.axis == 0)[:, None]
    alpha = a0 + np.where(outer, d * s, 0.0)
    beta = b0 + np.where(outer, 0.0, d * s)
    C = gimbal_dcm(alpha, beta)  # (N, q, 3, 3)
    u = np.where(outer[..., None],
                 np.stack([-np.sin(beta), np.zeros_like(beta), np.cos(beta)], axis=-1),
                 np.broadcast_to([0.0, 1.0, 0.0], beta.shape + (3,)))
    absd = np.abs(path.delta)[:, None, None, None]
    J = np.einsum("q,nqij->nij", w, C) * absd[..., 0]
    K = np.einsum("q,nqij,nql->nijl", w, C, u) * path.delta[:, None, None, None]
    assert J.shape == (n, 3, 3)
    # the integrals above follow the y assignment; an x-assigned path is its conjugate
    return conjugate(J, path.inner_axis, 2), conjugate(K, path.inner_axis, 3)
