"""The carrier attitude as a value object: ``C_b^n`` and its Euler angles, one convention.

Frames (``book/conventions.md``, "Frames, letters and readings"): n is East-North-Up, the
carrier frame b is right-forward-up. The Euler angles are those of the navigation kernel
(:mod:`rinslib.strapdown`, PSINS ``a2mat`` / ``m2att``)::

    C_b^n = Rz(yaw) Rx(pitch) Ry(roll)
    pitch = asin(C[2,1]),  roll = atan2(-C[2,0], C[2,2]),  yaw = atan2(-C[0,1], C[1,1])

(yaw positive anticlockwise seen from above, i.e. heading west of north; pitch in
[-90, 90] deg). For a small error ``C = (I - [phi x]) C_true`` with ``C_true = I`` (the
psi-angle convention of :mod:`rinslib.errormodel`): roll ``= -phi_N``, pitch ``= -phi_E``,
yaw ``= -phi_U``. The DCM is the stored form (bitwise what the kernel integrates); a
:class:`scipy.spatial.transform.Rotation` is one property away. SI: rad.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from .rotations import rot_x, rot_y, rot_z

__all__ = ["Attitude"]


@dataclass(frozen=True, eq=False)
class Attitude:
    """One attitude ``C_b^n`` (carrier right-forward-up to ENU) or a stack (..., 3, 3), stored
    read-only as given (not re-orthonormalised); module docstring for the convention.
    """

    dcm: np.ndarray

    def __post_init__(self):
        c = np.array(self.dcm, dtype=float)
        if c.ndim < 2 or c.shape[-2:] != (3, 3) or not np.all(np.isfinite(c)):
            raise ValueError(f"an attitude needs finite (..., 3, 3) matrices, got shape "
                             f"{np.shape(self.dcm)}")
        c.flags.writeable = False
        object.__setattr__(self, "dcm", c)

    @classmethod
    def from_euler(cls, rpy) -> "Attitude":
        """The attitude of (..., 3) roll, pitch, yaw (rad): ``C_b^n = Rz(yaw) Rx(pitch)
        Ry(roll)``.
        """
        rpy = np.asarray(rpy, dtype=float)
        if rpy.shape[-1:] != (3,):
            raise ValueError(f"Euler angles are (..., 3) roll, pitch, yaw, got shape {rpy.shape}")
        return cls(rot_z(rpy[..., 2]) @ rot_x(rpy[..., 1]) @ rot_y(rpy[..., 0]))

    @classmethod
    def from_rotation(cls, rotation: Rotation) -> "Attitude":
        """The attitude of a scipy rotation (active, b to n), one or a stack."""
        return cls(rotation.as_matrix())

    @property
    def euler(self) -> np.ndarray:
        """(..., 3) roll, pitch, yaw (rad), exactly as the navigation kernel reports them."""
        c = self.dcm
        return np.stack([np.arctan2(-c[..., 2, 0], c[..., 2, 2]),
                         np.arcsin(np.clip(c[..., 2, 1], -1.0, 1.0)),
                         np.arctan2(-c[..., 0, 1], c[..., 1, 1])], axis=-1)

    @property
    def rotation(self) -> Rotation:
        """The same attitude as a :class:`scipy.spatial.transform.Rotation`."""
        return Rotation.from_matrix(self.dcm)

    def rotated(self, rotvec) -> "Attitude":
        """The attitude turned in n by a rotation vector (rad): ``exp([rotvec x]) C_b^n``."""
        return Attitude(Rotation.from_rotvec(np.asarray(rotvec, float)).as_matrix() @ self.dcm)

    def __eq__(self, other) -> bool:
        """Equal when the matrices are equal element by element."""
        return isinstance(other, Attitude) and np.array_equal(self.dcm, other.dcm)

    __hash__ = None
