"""Elementary rotation matrices and small frame helpers.

Conventions (project-wide, see the conventions chapter of the book, ``book/conventions.md``,
"Frames, letters and readings"):

* ``rot_z(a)`` and ``rot_y(b)`` are active right-handed rotations by the angle in radians,
  so that ``C_p^b = rot_z(alpha) @ rot_y(beta)`` maps vectors from the IMU frame p to the
  carrier frame b for outer gimbal angle ``alpha`` and inner gimbal angle ``beta``.
* All functions accept scalars or numpy arrays; array input returns a stack of matrices
  with shape ``angle.shape + (3, 3)``.
* The axis assignment (the one rule, used by every model): the outer axis is always the
  base z axis; the inner axis lies along the base y axis (``inner_axis="y"``, the default)
  or along the base x axis (``"x"``) when the outer angle is 0. The x assignment is the y
  assignment conjugated by ``T = Rz(-90 deg)`` (:func:`inner_axis_transform`)::

      C_p^b,x = T C_p^b,y T^T = Rz(alpha) Rx(beta),     omega_bp^p,x = T omega_bp^p,y

  so every result of the x assignment is the y assignment's result for the transformed
  inputs, mapped back by ``T`` (vectors) or ``T . T^T`` (matrices).
"""
from __future__ import annotations

import numpy as np

__all__ = ["rot_x", "rot_y", "rot_z", "gimbal_dcm", "gimbal_rate", "skew", "INNER_AXES",
           "check_inner_axis", "inner_axis_transform", "conjugate"]

INNER_AXES = ("y", "x")
"""The axis assignments: the base axis along which the inner gimbal axis lies at alpha = 0."""
_T_X = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # Rz(-90 deg), exact


def _stack(rows, shape):
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2).reshape(shape + (3, 3))


def rot_x(angle):
    """Active right-handed rotation about x by ``angle``: [[1,0,0],[0,c,-s],[0,s,c]].

    Units: ``angle`` (rad).
    """
    a = np.asarray(angle, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return _stack([[o, z, z], [z, c, -s], [z, s, c]], a.shape)


def rot_y(angle):
    """Active right-handed rotation about y by ``angle``: [[c,0,s],[0,1,0],[-s,0,c]].

    Units: ``angle`` (rad).
    """
    a = np.asarray(angle, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return _stack([[c, z, s], [z, o, z], [-s, z, c]], a.shape)


def rot_z(angle):
    """Active right-handed rotation about z by ``angle``: [[c,-s,0],[s,c,0],[0,0,1]].

    Units: ``angle`` (rad).
    """
    a = np.asarray(angle, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return _stack([[c, -s, z], [s, c, z], [z, z, o]], a.shape)


def check_inner_axis(inner_axis) -> str:
    """Check an axis assignment name."""
    if not isinstance(inner_axis, str) or inner_axis not in INNER_AXES:
        raise ValueError(f"unknown inner axis {inner_axis!r}; known: y, x (the base axis "
                         "along which the inner gimbal axis lies at outer angle 0)")
    return inner_axis


def inner_axis_transform(inner_axis: str = "y") -> np.ndarray:
    """The conjugation ``T`` of an axis assignment: I for ``"y"``, ``Rz(-90 deg)`` for ``"x"``."""
    return _T_X.copy() if check_inner_axis(inner_axis) == "x" else np.eye(3)


def gimbal_dcm(alpha, beta, inner_axis: str = "y"):
    """The gimbal attitude ``C_p^b = T Rz(alpha) Ry(beta) T^T`` (IMU frame p to carrier b).

    ``T`` is :func:`inner_axis_transform` (I for the default assignment, so
    ``C_p^b = Rz(alpha) Ry(beta)``; for ``"x"``, ``C_p^b = Rz(alpha) Rx(beta)``).

    Parameters
    ----------
    alpha : float or array_like
        Outer gimbal angle, about the base z axis (rad).
    beta : float or array_like
        Inner gimbal angle, about the inner axis (base y, or base x, at alpha = 0) (rad);
        broadcast against ``alpha``.
    inner_axis : {"y", "x"}
        The axis assignment.

    Returns
    -------
    numpy.ndarray
        ``C_p^b``, shape ``broadcast(alpha, beta).shape + (3, 3)``; it maps vectors in p to
        b (the conventions chapter, ``book/conventions.md``, "Frames, letters and readings").

    Raises
    ------
    ValueError
        If ``inner_axis`` is unknown.
    """
    C = rot_z(alpha) @ rot_y(beta)
    if check_inner_axis(inner_axis) == "y":
        return C
    return _T_X @ C @ _T_X.T


def gimbal_rate(alpha_dot, beta, beta_dot, inner_axis: str = "y"):
    """The turntable rate of p relative to b, in p: ``omega_bp^p``.

    ``omega_bp^p = T (alpha_dot (-sin beta, 0, cos beta) + beta_dot (0, 1, 0))`` with
    ``T`` of :func:`inner_axis_transform` (for ``"x"``: ``alpha_dot (0, sin beta, cos beta)
    + beta_dot (1, 0, 0)``).

    Units: ``alpha_dot`` (rad/s), ``beta`` (rad), ``beta_dot`` (rad/s); returns (rad/s).
    """
    ad, b, bd = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (alpha_dot, beta, beta_dot)))
    w = np.stack([-ad * np.sin(b), bd, ad * np.cos(b)], axis=-1)
    if check_inner_axis(inner_axis) == "y":
        return w
    return w @ _T_X.T


def conjugate(A, inner_axis: str = "y", rank: int = 2):
    """Map a tensor of the y assignment to an axis assignment: ``T`` on each of its last indices.

    ``rank=1``: ``T v``; ``rank=2``: ``T A T^T`` (e.g. ``int C_p^b dt``); ``rank=3``:
    ``A'_ijl = T_ia T_jb T_lc A_abc`` (e.g. ``int C_ij w_l dt``), with ``T`` of
    :func:`inner_axis_transform`.
    """
    if rank not in (1, 2, 3):
        raise ValueError(f"rank must be 1, 2 or 3, got {rank!r}")
    if check_inner_axis(inner_axis) == "y":
        return A
    spec = {1: "ia,...a->...i", 2: "ia,jb,...ab->...ij", 3: "ia,jb,lc,...abc->...ijl"}[rank]
    return np.einsum(spec, *([_T_X] * rank), np.asarray(A, dtype=float))


def skew(v):
    """Cross-product matrix ``[v x]`` of a 3-vector, so that ``[v x] u = v x u``."""
    v = np.asarray(v, dtype=float)
    z = np.zeros_like(v[..., 0])
    return _stack([[z, -v[..., 2], v[..., 1]], [v[..., 2], z, -v[..., 0]],
                   [-v[..., 1], v[..., 0], z]], v.shape[:-1])
