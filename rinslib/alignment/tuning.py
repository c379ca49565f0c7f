"""The fine alignment filter's design: its tuning, model matrices, initial covariance and the
steady state of its levelling loop.

The filter is described in :mod:`rinslib.alignment`; SI units, states
:data:`FILTER_STATES`.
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
``default`` preset (inertial grade, the book's assumed IMU; ``book/conventions.md``)."""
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

        The datasheet is the class the user names (a preset) or the stated default
        (:data:`DEFAULT_DATASHEET`), never the errors of the run being aligned: a filter told
        the run's true errors (say, no gyro bias) separates what no static alignment can
        (module docstring of :mod:`rinslib.alignment`). The prior of each equivalent bias is
        ``sqrt(b_rms^2 + r^2 + s^2 + |x|^2 m^2 / 3)`` with ``b_rms`` the RMS of the three
        biases, ``r`` and ``s`` the turn-on repeatability and Gauss-Markov sigma, ``m^2`` the
        mean squared row of ``M = dK + dA`` and ``|x|`` the static input (``omega_ie`` or
        ``g``); the random walks are the datasheet's. Floors keep the filter well posed for a
        perfect class: 1e-4 deg/h, 0.1 ug, 1e-5 deg/sqrt(h), 0.01 ug/sqrt(Hz).

        Parameters
        ----------
        datasheet : rinslib.sensors.SensorErrors or str
            The class's specification: a preset name (:data:`rinslib.sensors.PRESETS`) or
            its values (SI).
        earth : rinslib.earth.Earth
            Earth model (Earth rate, standard gravity level for ``|x|``).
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
    """The steady state of one levelling channel of the fine filter (its design figures).

    The east channel reduced to ``dv_E_dot = -g psi + w_v``, ``psi_dot = w_a`` (``psi = phi_N
    - nabla_E/g``, the observable tilt; Earth-rate and Schuler couplings dropped, valid when
    the loop is much faster than the Schuler frequency), measured ``dv_E`` with noise density
    ``velocity_noise^2 step``; the continuous algebraic Riccati equation gives the
    steady-state covariance and gain, and the closed-loop poles ``-zeta w0 +- i w0 sqrt(1 -
    zeta^2)`` (Gelb 1974, ch. 4, steady-state Kalman filter).

    Parameters
    ----------
    tuning : AlignmentTuning
        The filter's design.
    site : rinslib.earth.Site
        The site (gravity).
    earth : rinslib.earth.Earth
        Earth model (gravity).

    Returns
    -------
    dict
        ``time_constant_s`` (``1/(zeta w0)``, s), ``omega0`` (rad/s), ``damping``,
        ``tilt_sigma`` (steady-state 1-sigma of ``psi``, rad), ``velocity_sigma`` (m/s).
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
    """One step of the fine filter's model (12 states, :data:`FILTER_STATES`).

    ``x_dot = [[F, G], [0, 0]] x + w``: ``F`` of :func:`rinslib.errormodel.system_matrix`,
    the equivalent biases through :func:`rinslib.errormodel.input_matrix`, white noise of the
    ARW (phi) and VRW (dv); discretised by :func:`rinslib.errormodel.van_loan`.

    Parameters
    ----------
    site : rinslib.earth.Site
        The site.
    earth : rinslib.earth.Earth
        Earth model.
    tuning : AlignmentTuning
        The filter's design (random walks and step).
    arw, vrw : float, optional
        Random walks (rad/sqrt(s), m/s/sqrt(s)) in place of the tuning's, >= 0 (the true
        noise, for the error analysis of :func:`rinslib.alignment.alignment_map`).

    Returns
    -------
    Phi, Qd : numpy.ndarray
        (12, 12) transition matrix and process-noise covariance of one ``tuning.step`` (SI).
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
    """The fine filter's initial covariance: the linearised coarse-alignment error.

    ``x0 = B z`` with ``z`` the equivalent biases (priors of the tuning) and the coarse
    window's mean noise (``arw / sqrt(T_c)``, ``vrw / sqrt(T_c)``), ``phi0`` by
    :func:`rinslib.alignment.coarse.coarse_error_map`, the biases themselves, zero velocity
    and position errors: ``P0 = B diag(sigma_z^2) B^T`` (correlated tilt, heading and biases).

    Parameters
    ----------
    site : rinslib.earth.Site
        The site.
    earth : rinslib.earth.Earth
        Earth model.
    tuning : AlignmentTuning
        The filter's design.
    coarse_s : float
        Duration of the coarse window ``T_c`` (s).

    Returns
    -------
    numpy.ndarray
        (12, 12) ``P0`` (SI).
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
    """The split of an alignment into its coarse and fine phases.

    Parameters
    ----------
    minutes : float
        Alignment duration (min): a whole number of filter steps, at least two.
    imu_rate : float
        IMU rate (Hz): a filter step must be an even number of samples.
    tuning : AlignmentTuning
        The filter's step and coarse fraction.

    Returns
    -------
    n_coarse, n_fine, dec : int
        Filter steps of the coarse phase (``round(coarse_fraction * total)``, at least one and
        at most ``total - 1``) and of the fine phase, and IMU samples per step.

    Raises
    ------
    ValueError
        If the step is not an even number of samples, or the duration not a whole number of
        steps or shorter than two.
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
    """The fine filter's covariance recursion and gains (they do not depend on the data).

    Time update ``P = Phi P Phi^T + Qd`` (:func:`filter_model`), measurement update with
    ``H`` selecting ``dv_E, dv_N`` and ``R = velocity_noise^2 I`` in Joseph form, from
    :func:`initial_covariance`.

    Parameters
    ----------
    site : rinslib.earth.Site
        The site.
    earth : rinslib.earth.Earth
        Earth model.
    tuning : AlignmentTuning
        The filter's design.
    coarse_s : float
        Duration of the coarse phase (s).
    n_fine : int
        Filter steps.
    keep : bool
        Return the covariance after every step as well.

    Returns
    -------
    Phi : numpy.ndarray
        (12, 12) one-step transition.
    gains : numpy.ndarray
        (n_fine, 12, 2) Kalman gains (SI per m/s).
    P : numpy.ndarray
        (12, 12) covariance after the last update, or (n_fine, 12, 12) after every update
        with ``keep``.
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
