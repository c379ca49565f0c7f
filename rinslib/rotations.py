"""Elementary rotation matrices and small frame helpers.

Conventions (project-wide, see the conventions chapter of the book, ``book/conventions.md``, "Frames, letters and readings"):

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
    """Rotation about x by ``angle`` (rad): [[1,0,0],[0,c,-s],[0,s,c]]."""
    a = np.asarray(angle, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return _stack([[o, z, z], [z, c, -s], [z, s, c]], a.shape)


def rot_y(angle):
    """Rotation about y by ``angle`` (rad): [[c,0,s],[0,1,0],[-s,0,c]]."""
    a = np.asarray(angle, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return _stack([[c, z, s], [z, o, z], [-s, z, c]], a.shape)


def rot_z(angle):
    """Rotation about z by ``angle`` (rad): [[c,-s,0],[s,c,0],[0,0,1]]."""
    a = np.asarray(angle, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return _stack([[c, -s, z], [s, c, z], [z, z, o]], a.shape)


def gimbal_dcm(alpha, beta):
    """``C_p^b = Rz(alpha) Ry(beta)`` for outer angle ``alpha`` and inner angle ``beta`` (rad)."""
    return rot_z(alpha) @ rot_y(beta)


def skew(v):
    """Cross-product matrix ``[v x]`` of a 3-vector (or a stack of them, shape (..., 3))."""
    v = np.asarray(v, dtype=float)
    z = np.zeros_like(v[..., 0])
    return _stack([[z, -v[..., 2], v[..., 1]], [v[..., 2], z, -v[..., 0]],
                   [-v[..., 1], v[..., 0], z]], v.shape[:-1])
