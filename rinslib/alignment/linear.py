"""The alignment error as an exact linear map of the still IMU's errors (the linear model of
the filter of :mod:`rinslib.alignment`), for the linear-model experiments.

On the static base the true error state of the free navigation obeys the filter's own
augmented model (the equivalent biases are constants), so the estimation error
``e_k = x_k - x_hat_k`` of the open-loop filter evolves as
``e_k = (I - K_k H) (Phi e_{k-1} + w_k) - K_k v_k`` from the coarse error ``e_0 = x_0``, with
the gains ``K_k`` of :func:`rinslib.alignment.tuning.filter_gains` (they do not depend on the
data). Hence the attitude error after the alignment is

    e = A c + e_noise,   A = T [prod_k (I - K_k H) Phi] B

with ``c`` the 24 constant errors of :data:`rinslib.errormodel.PARAMS`, ``B`` the coarse
error and the equivalent biases of each (:func:`rinslib.errormodel.unit_forcing` at t = 0,
:func:`rinslib.alignment.coarse.coarse_error_map`), ``T`` :data:`INDICATOR_FROM_PHI`, and
``e_noise`` zero-mean with the covariance of the same recursion driven by the TRUE noise of
the errors (coarse-window mean noise, ARW and VRW over the fine phase, the base disturbance),
whatever the filter assumes. SI: rad, rad/s, m/s^2.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..docparams import shared_parameters
from ..earth import DEFAULT_SITE, WGS84, Earth, Site
from ..errormodel import ErrorModel, noise_levels, unit_forcing
from ..schemes import Scheme
from ..sensors import SensorErrors, require_errors
from ..terms import BIAS_PARAMS, N_TERMS
from ..turntable import Trajectory, Turntable
from ..validation import nonnegative_number, positive_number
from .coarse import coarse_error_map
from .tuning import (DEFAULT_DATASHEET, INDICATOR_FROM_PHI, AlignmentTuning, filter_gains,
                     filter_model, phase_steps)

__all__ = ["AlignmentMap", "alignment_map"]


@dataclass(frozen=True)
class AlignmentMap:
    """The attitude error after the alignment, ``e = A c + A_gm g + e_noise`` (rad).

    Parameters
    ----------
    A : numpy.ndarray
        (3, 24) roll, pitch, yaw error per SI unit of each :data:`rinslib.errormodel.PARAMS`.
    A_gm : numpy.ndarray
        (3, 6) the same per unit bias-instability state (gyro x y z rad/s, accelerometer
        x y z m/s^2 in p), taken as constant over the alignment: the bias columns of ``A``.
    noise_cov : numpy.ndarray
        (3, 3) covariance of ``e_noise`` (rad^2).
    minutes : float
        Alignment duration (min).
    source : str
        How the map was obtained.
    """

    A: np.ndarray
    A_gm: np.ndarray
    noise_cov: np.ndarray
    minutes: float
    source: str

    def error(self, c, g=None) -> np.ndarray:
        """The noise-free alignment error of constant errors.

        Parameters
        ----------
        c : array_like
            (24,) or (n, 24) constant errors, SI (:func:`rinslib.errormodel.parameter_vector`).
        g : array_like, optional
            (6,) or (n, 6) bias-instability states, SI.

        Returns
        -------
        numpy.ndarray
            (3,) or (n, 3) roll, pitch, yaw error (rad).
        """
        e = np.asarray(c, dtype=float) @ self.A.T
        return e if g is None else e + np.asarray(g, dtype=float) @ self.A_gm.T


@shared_parameters
def alignment_map(scheme: Scheme, errors, minutes: float = 15.0,
                  turntable: Turntable | None = None, site: Site | None = None,
                  earth: Earth = WGS84, tuning: AlignmentTuning | None = None,
                  disturbance: float = 0.0) -> AlignmentMap:
    """The alignment of :func:`rinslib.alignment.align` as a linear map (module docstring).

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The scheme: the alignment is at its start orientation (``t = 0``).
    errors : rinslib.sensors.SensorErrors
        The IMU errors: their noise densities drive ``e_noise``.
    minutes : float
        Alignment duration (min), a whole number of filter steps, at least two.
    turntable : rinslib.turntable.Turntable, optional
        The turntable (start orientation only).
    {site}
    earth : rinslib.earth.Earth
        Earth model.
    tuning : AlignmentTuning, optional
        The filter's design (:meth:`AlignmentTuning.from_datasheet`); default that of
        :data:`rinslib.alignment.DEFAULT_DATASHEET`, as :func:`rinslib.alignment.align`.
    disturbance : float
        1-sigma velocity disturbance of each zero-velocity measurement (m/s), >= 0.

    Returns
    -------
    AlignmentMap
        ``A`` (3, 24), ``A_gm`` (3, 6), ``noise_cov`` (3, 3), SI.

    Raises
    ------
    ValueError
        For a bad duration, disturbance, scheme or errors.
    """
    if not isinstance(scheme, Scheme):
        raise ValueError(f"scheme must be a Scheme, got {type(scheme).__name__}")
    minutes = positive_number(minutes, "alignment time (minutes)")
    disturbance = nonnegative_number(disturbance, "velocity disturbance (m/s)")
    site = DEFAULT_SITE if site is None else site
    errors = require_errors(errors, "alignment_map")
    tuning = AlignmentTuning.from_datasheet(DEFAULT_DATASHEET, earth) if tuning is None else tuning
    n_coarse, n_fine, _ = phase_steps(minutes, 2.0 / tuning.step, tuning)
    coarse_s = n_coarse * tuning.step
    Phi, gains, _ = filter_gains(site, earth, tuning, coarse_s, n_fine)
    arw, vrw = noise_levels(errors)
    _, Qd = filter_model(site, earth, tuning, arw=arw, vrw=vrw)
    C = coarse_error_map(site, earth)
    U = unit_forcing(Trajectory(scheme, turntable), ErrorModel(earth, site), np.zeros(1))[0]
    B = np.zeros((12, N_TERMS))
    B[:3], B[7:] = C @ U, U
    Bn = np.zeros((12, 5))
    Bn[:3] = C
    E = (Bn * np.array([arw ** 2] * 3 + [vrw ** 2] * 2) / coarse_s) @ Bn.T
    M = np.eye(12)
    Rv = np.eye(2) * disturbance ** 2
    for K in gains:
        IKH = np.eye(12)
        IKH[:, 3:5] -= K
        M = IKH @ Phi @ M
        E = IKH @ (Phi @ E @ Phi.T + Qd) @ IKH.T + K @ Rv @ K.T
    T = INDICATOR_FROM_PHI
    A = T @ (M @ B)[:3]
    return AlignmentMap(A, A[:, list(BIAS_PARAMS)], T @ E[:3, :3] @ T.T, minutes,
                        "the Kalman filter of rinslib.alignment, exact in the linear model")
