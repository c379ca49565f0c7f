"""Elementary rotation matrices and small frame helpers.

Conventions (project-wide, see the conventions chapter of the book, ``book/conventions.md``,
"Frames, letters and readings"):

* ``rot_z(a)`` and ``rot_y(b)`` are active right-handed rotations by the angle in radians,
  so that ``C_p^b = rot_z(alpha) @ rot_y(beta)`` maps vectors from the IMU frame p to the
  carrier frame b for outer gimbal angle ``alpha`` and inner gimbal angle ``beta``.
* All functions accept scalars or numpy arrays; array input returns a stack of matrices
  with shape ``angle.shape + (3, 3)``.
"""
from __future__ import annotations

import numpy as np

__all__ = ["rot_x", "rot_y", "rot_z", "gimbal_dcm", "skew"]


def _stack(rows, shape):
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2).reshape(shape + (3, 3))


def rot_x(angle):
    """Active right-handed rotation about x by ``angle``: [[1,0,0],[0,c,-s],[0,s,c]].

    Parameters
    ----------
    angle : float or array_like
        Rotation angle (rad); any shape.

    Returns
    -------
    numpy.ndarray
        The rotation matrix, shape ``numpy.shape(angle) + (3, 3)`` ((3, 3) for a scalar).
    """
    a = np.asarray(angle, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return _stack([[o, z, z], [z, c, -s], [z, s, c]], a.shape)


def rot_y(angle):
    """Active right-handed rotation about y by ``angle``: [[c,0,s],[0,1,0],[-s,0,c]].

    Parameters
    ----------
    angle : float or array_like
        Rotation angle (rad); any shape.

    Returns
    -------
    numpy.ndarray
        The rotation matrix, shape ``numpy.shape(angle) + (3, 3)`` ((3, 3) for a scalar).
    """
    a = np.asarray(angle, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return _stack([[c, z, s], [z, o, z], [-s, z, c]], a.shape)


def rot_z(angle):
    """Active right-handed rotation about z by ``angle``: [[c,-s,0],[s,c,0],[0,0,1]].

    Parameters
    ----------
    angle : float or array_like
        Rotation angle (rad); any shape.

    Returns
    -------
    numpy.ndarray
        The rotation matrix, shape ``numpy.shape(angle) + (3, 3)`` ((3, 3) for a scalar).
    """
    a = np.asarray(angle, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return _stack([[c, -s, z], [s, c, z], [z, z, o]], a.shape)


def gimbal_dcm(alpha, beta):
    """The gimbal attitude ``C_p^b = Rz(alpha) Ry(beta)`` (IMU frame p to carrier frame b).

    Parameters
    ----------
    alpha : float or array_like
        Outer gimbal angle, about the base z axis (rad).
    beta : float or array_like
        Inner gimbal angle, about the inner axis (y at alpha = 0) (rad); broadcast against
        ``alpha``.

    Returns
    -------
    numpy.ndarray
        ``C_p^b``, shape ``broadcast(alpha, beta).shape + (3, 3)``; it maps vectors in p to
        b (the conventions chapter, ``book/conventions.md``, "Frames, letters and readings").
    """
    return rot_z(alpha) @ rot_y(beta)


def skew(v):
    """Cross-product matrix ``[v x]`` of a 3-vector, so that ``[v x] u = v x u``.

    Parameters
    ----------
    v : array_like
        A 3-vector or a stack of them, shape (..., 3) (any unit, any frame).

    Returns
    -------
    numpy.ndarray
        ``[[0, -v_z, v_y], [v_z, 0, -v_x], [-v_y, v_x, 0]]``, shape (..., 3, 3), in the unit
        and frame of ``v``.
    """
    v = np.asarray(v, dtype=float)
    z = np.zeros_like(v[..., 0])
    return _stack([[z, -v[..., 2], v[..., 1]], [v[..., 2], z, -v[..., 0]],
                   [-v[..., 1], v[..., 0], z]], v.shape[:-1])
