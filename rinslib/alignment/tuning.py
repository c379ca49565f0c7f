"""The fine alignment filter's design: its tuning, model matrices, initial covariance and the
steady state of its levelling loop (the filter is described in :mod:`rinslib.alignment`; SI).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import solve_continuous_are

from ..earth import DEFAULT_SITE, WGS84, Earth, Site
from ..errormodel.system import input_matrix, system_matrix, van_loan
from ..sensors import SensorErrors, require_errors
from ..units import DPH, DPSH, MINUTE, UG, UGPSHZ
from ..validation import InputError, positive_number
from .coarse import coarse_error_map

__all__ = ["AlignmentTuning", "DEFAULT_DATASHEET", "level_design", "filter_model",
           "initial_covariance", "phase_steps", "filter_gains", "FILTER_STATES", "INDICATOR_FROM_PHI"]

DEFAULT_DATASHEET = "default"
"""The datasheet the filter is designed for when the user names no sensor class: the
``default`` preset (inertial grade, the book's assumed IMU).
"""
FILTER_STATES = ("phi_E", "phi_N", "phi_U", "dv_E", "dv_N", "dL", "dlon",
                 "eps_E", "eps_N", "eps_U", "nabla_E", "nabla_N")
"""The fine filter's states: the seven error states of :mod:`rinslib.errormodel` (SI) and the
equivalent static biases in n (gyro rad/s, accelerometer m/s^2, east and north)."""
INDICATOR_FROM_PHI = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
"""(roll, pitch, yaw) errors = this matrix @ (phi_E, phi_N, phi_U) (rad), on the level,
north-heading base (:func:`rinslib.errormodel.output_matrix`)."""


# -- tuning -------------------------------------------------------------------------------------
@dataclass(frozen=True)
class AlignmentTuning:
    """The fine filter's design (its model of the IMU and of the measurement), SI.

    Parameters
    ----------
    gyro_bias : float
        1-sigma prior of each equivalent gyro bias ``eps^n`` (rad/s), > 0.
    accel_bias : float
        1-sigma prior of each horizontal equivalent accelerometer bias ``nabla^n`` (m/s^2), > 0.
    arw : float
        Angle random walk of the process model (rad/sqrt(s)), > 0.
    vrw : float
        Velocity random walk of the process model (m/s/sqrt(s)), > 0.
    velocity_noise : float
        1-sigma noise of each zero-velocity measurement (m/s), > 0: the base disturbance the
        filter allows for (**assumed** default 1 mm/s).
    step : float
        Filter step (s), > 0: an even number of IMU samples (default 1 s).
    coarse_fraction : float
        Share of the alignment spent on the coarse phase, in (0, 1) (default 1/15: one minute
        of fifteen), rounded to whole filter steps, at least one.
    datasheet : str
        Where the values come from (:meth:`from_datasheet` sets the preset name; default
        ``"given values"``).

    Raises
    ------
    ValueError
        If a value is not a positive finite number (or the fraction not below 1).
    """

    gyro_bias: float = 0.01 * DPH
    accel_bias: float = 50.0 * UG
    arw: float = 0.001 * DPSH
    vrw: float = 10.0 * UGPSHZ
    velocity_noise: float = 1e-3
    step: float = 1.0
    coarse_fraction: float = 1.0 / 15.0
    datasheet: str = "given values"

    def __post_init__(self):
        for name in ("gyro_bias", "accel_bias", "arw", "vrw", "velocity_noise", "step",
                     "coarse_fraction"):
            object.__setattr__(self, name, positive_number(getattr(self, name),
                                                           f"alignment tuning {name}"))
        if self.coarse_fraction >= 1.0:
            raise ValueError(f"alignment tuning coarse_fraction must be below 1, got "
                             f"{self.coarse_fraction!r}")

    @classmethod
    def from_datasheet(cls, datasheet: SensorErrors | str = "default", earth: Earth = WGS84,
                       **overrides) -> "AlignmentTuning":
        """A filter designed for an IMU class from its datasheet (1-sigma specification).

        The datasheet is the class the user names or :data:`DEFAULT_DATASHEET`, never the errors of
        the run being aligned. The prior of each equivalent bias is ``sqrt(b_rms^2 + r^2 + s^2 +
        |x|^2 m^2 / 3)``: ``b_rms`` the RMS of the three biases, ``r`` and ``s`` the turn-on
        repeatability and Gauss-Markov sigma, ``m^2`` the mean squared row of ``M = dK + dA`` and
        ``|x|`` the static input (``omega_ie`` or ``g``); the random walks are the datasheet's.
        Floors keep the filter well posed for a perfect class: 1e-4 deg/h, 0.1 ug, 1e-5
        deg/sqrt(h), 0.01 ug/sqrt(Hz).

        Parameters
        ----------
        datasheet : rinslib.sensors.SensorErrors or str
            The class's specification: a preset name or its values (SI).
        earth : rinslib.earth.Earth
            Earth model (Earth rate, gravity for ``|x|``).
        **overrides
            Other fields of :class:`AlignmentTuning` (``velocity_noise``, ``step``, ...).

        Returns
        -------
        AlignmentTuning
            With ``datasheet`` the preset name, or ``"given values"``.
        """
        name = datasheet if isinstance(datasheet, str) else "given values"
        errors = (SensorErrors.from_preset(datasheet) if isinstance(datasheet, str)
                  else require_errors(datasheet, "AlignmentTuning.from_datasheet"))
        g = float(earth.gravity(0.0, 0.0))

        def prior(bias, matrix, level, extra):
            mrow = float((np.asarray(matrix) ** 2).sum() / 3.0)
            terms = [float(np.mean(np.asarray(bias) ** 2)), level ** 2 * mrow / 3.0]
            terms += [float(getattr(errors, a, 0.0) or 0.0) ** 2 for a in extra]
            return math.sqrt(sum(terms))

        kw = dict(
            gyro_bias=max(prior(errors.gyro_bias, errors.gyro_matrix(), earth.omega_ie,
                                ("gyro_bias_repeat", "gyro_gm_sigma")), 1e-4 * DPH),
            accel_bias=max(prior(errors.accel_bias, errors.accel_matrix(), g,
                                 ("accel_bias_repeat", "accel_gm_sigma")), 0.1 * UG),
            arw=max(errors.arw, 1e-5 * DPSH), vrw=max(errors.vrw, 0.01 * UGPSHZ),
            datasheet=name)
        kw.update(overrides)
        return cls(**kw)

    def to_dict(self) -> dict:
        """The tuning in engineering units (for JSON records).

        Returns
        -------
        dict
            ``gyro_bias_dph``, ``accel_bias_ug``, ``arw_dpsh``, ``vrw_ugpshz``,
            ``velocity_noise_mps``, ``step_s``, ``coarse_fraction``, ``datasheet``.
        """
        return {"gyro_bias_dph": self.gyro_bias / DPH, "accel_bias_ug": self.accel_bias / UG,
                "arw_dpsh": self.arw / DPSH, "vrw_ugpshz": self.vrw / UGPSHZ,
                "velocity_noise_mps": self.velocity_noise, "step_s": self.step,
                "coarse_fraction": self.coarse_fraction, "datasheet": self.datasheet}


def level_design(tuning: AlignmentTuning, site: Site = DEFAULT_SITE,
                 earth: Earth = WGS84) -> dict:
    """Steady state of one levelling channel: ``dv_E_dot = -g psi + w_v``, ``psi_dot = w_a``
    (``psi = phi_N - nabla_E/g``), by the algebraic Riccati equation (Gelb 1974, ch. 4):
    ``time_constant_s`` (s), ``omega0`` (rad/s), ``damping``, ``tilt_sigma`` (rad),
    ``velocity_sigma``.
    """
    g = float(earth.gravity(site.lat, site.h))
    A = np.array([[0.0, -g], [0.0, 0.0]])
    Q = np.diag([tuning.vrw ** 2, tuning.arw ** 2])
    C = np.array([[1.0, 0.0]])
    r = np.array([[tuning.velocity_noise ** 2 * tuning.step]])
    P = solve_continuous_are(A.T, C.T, Q, r)
    K = P @ C.T / r[0, 0]
    lam = np.linalg.eigvals(A - K @ C)
    w0 = float(np.sqrt(np.prod(lam)).real)
    zeta = float(-lam.real.mean() / w0)
    return {"time_constant_s": 1.0 / (zeta * w0), "omega0": w0, "damping": zeta,
            "tilt_sigma": math.sqrt(P[1, 1]), "velocity_sigma": math.sqrt(P[0, 0])}


def filter_model(site: Site, earth: Earth, tuning: AlignmentTuning, arw: float | None = None,
                 vrw: float | None = None):
    """``(Phi, Qd)`` (12, 12) of one filter step: ``x_dot = [[F, G], [0, 0]] x + w`` with the ARW
    and VRW (the tuning's, or the true ``arw``, ``vrw``), discretised by Van Loan.
    """
    arw = tuning.arw if arw is None else arw
    vrw = tuning.vrw if vrw is None else vrw
    F = np.zeros((12, 12))
    F[:7, :7] = system_matrix(earth, site)
    G = input_matrix()
    F[:7, 7:] = G
    Qc = np.zeros((12, 12))
    Qc[:7, :7] = G @ np.diag([arw ** 2] * 3 + [vrw ** 2] * 2) @ G.T
    return van_loan(F, Qc, tuning.step)


def initial_covariance(site: Site, earth: Earth, tuning: AlignmentTuning,
                       coarse_s: float) -> np.ndarray:
    """``P0 = B diag(sigma_z^2) B^T`` (12, 12): the linearised coarse error of the bias priors and
    the coarse window's mean noise (``arw / sqrt(T_c)``, ``vrw / sqrt(T_c)``).
    """
    A = coarse_error_map(site, earth)
    B = np.zeros((12, 10))
    B[0:3, 0:5] = A
    B[0:3, 5:10] = A  # the window's mean noise enters as the biases do
    B[7:12, 0:5] = np.eye(5)
    sz = np.array([tuning.gyro_bias] * 3 + [tuning.accel_bias] * 2
                  + [tuning.arw / math.sqrt(coarse_s)] * 3
                  + [tuning.vrw / math.sqrt(coarse_s)] * 2)
    return (B * sz ** 2) @ B.T




def phase_steps(minutes: float, imu_rate: float, tuning: AlignmentTuning):
    """``(n_coarse, n_fine, dec)``: filter steps of the coarse and fine phases and IMU samples per
    step (``ValueError`` for an odd step, a fractional or too short duration).
    """
    dec = tuning.step * imu_rate
    if abs(dec - round(dec)) > 1e-9 * max(1.0, dec) or round(dec) < 2 or round(dec) % 2:
        raise InputError("IMU rate (Hz)", f"{imu_rate:g}: the filter step ({tuning.step:g} s) "
                         "must be an even number of IMU samples")
    total = minutes * MINUTE / tuning.step
    if abs(total - round(total)) > 1e-9 * max(1.0, total):
        raise ValueError(f"alignment time {minutes:g} min is not a whole number of "
                         f"{tuning.step:g} s filter steps")
    total = int(round(total))
    if total < 2:
        raise ValueError(f"alignment time {minutes:g} min is too short: at least two "
                         f"{tuning.step:g} s filter steps (one coarse, one fine)")
    n_coarse = min(total - 1, max(1, int(round(tuning.coarse_fraction * total))))
    return n_coarse, total - n_coarse, int(round(dec))


def filter_gains(site: Site, earth: Earth, tuning: AlignmentTuning, coarse_s: float,
                 n_fine: int, keep: bool = False):
    """``(Phi, gains (n_fine, 12, 2), P)`` of the fine filter (independent of the data): time update
    ``Phi P Phi^T + Qd``, Joseph measurement update on ``dv_E, dv_N``; ``keep``: P after every
    step.
    """
    Phi, Qd = filter_model(site, earth, tuning)
    P = initial_covariance(site, earth, tuning, coarse_s)
    R = np.eye(2) * tuning.velocity_noise ** 2
    I12 = np.eye(12)
    gains = np.empty((n_fine, 12, 2))
    hist = np.empty((n_fine, 12, 12)) if keep else None
    for k in range(n_fine):
        P = Phi @ P @ Phi.T + Qd
        K = np.linalg.solve(P[3:5, 3:5] + R, P[3:5, :]).T
        IKH = I12.copy()
        IKH[:, 3:5] -= K
        P = IKH @ P @ IKH.T + K @ R @ K.T
        gains[k] = K
        if keep:
            hist[k] = P
    return Phi, gains, (hist if keep else P)
