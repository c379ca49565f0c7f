"""Static initial alignment before the navigation: analytic coarse alignment, then a Kalman
filter with zero-velocity measurements, with the turntable still at the scheme's first stop.

Setting (frames of :mod:`rinslib.imu_truth`): the carrier is static, level and heading north
(``C_b^n = I``); the IMU frame p holds the orientation where the navigation starts (``t = 0``
of :class:`rinslib.turntable.Trajectory`: the scheme's start position and axis assignment).
The true inputs are constant, ``omega^p = C_n^p omega_ie^n`` and ``f^p = C_n^p (0, 0, g)``.
With a turntable positioning error the IMU holds the true stop orientation, while the
reported carrier attitude uses the encoder's ``C_b^p``, as the navigation does (the encoder
error of that stop is part of the attitude error; zero at stop 1). The IMU outputs are the
erroneous increments of the navigation kernel (:mod:`rinslib.strapdown`): the coarse phase
sums them (:func:`rinslib.strapdown.measured_increments`, bitwise the kernel's injection),
the fine phase runs the kernel itself, whose east and north velocity are the measurements.

Coarse alignment (double-vector method, TRIAD; Titterton & Weston 2004, 2nd ed., ch. 10;
Groves 2013, 2nd ed., sec. 5.6): from the mean specific force ``f`` and angular rate ``w``,
with ``v1 = f/|f|``, ``v2 = f x w/|f x w|``, ``v3 = v1 x v2`` in p and the same on
``(0, 0, g)`` and ``omega_ie^n`` in n::

    C_p^n = [v1^n v2^n v3^n] [v1^p v2^p v3^p]^T

Its errors (psi-angle convention of :mod:`rinslib.errormodel`, ``C_computed = (I - [phi x])
C_true``; ``eps^n = C_p^n (M_g omega^p + b_g)`` and ``nabla^n = C_p^n (M_a f^p + b_a)`` the
equivalent static biases in n; ``w_N = omega_ie cos L``) follow from the levelled ``f^n``
having no horizontal component and the computed Earth rate no east component::

    phi_E = -nabla_N / g,   phi_N = nabla_E / g,   phi_U = -eps_E / w_N + tan L phi_N

In the indicator convention (roll ``= -phi_N``, pitch ``= -phi_E``, yaw ``= -phi_U``):
roll ``= -nabla_E/g``, pitch ``= +nabla_N/g``, yaw ``= eps_E/(omega_ie cos L) - tan L nabla_E/g``.

Fine alignment: a 12-state Kalman filter at a fixed step (default 1 s) on the static-base model
of :mod:`rinslib.errormodel.system` (the seven error states, position kept since the kernel
integrates it) augmented with the equivalent biases ``eps_E, eps_N, eps_U, nabla_E, nabla_N``
as random constants (``x_dot = F x + G (eps, nabla)``), discretised by Van Loan; measurement
``z = (dv_E, dv_N) + noise`` (the true velocity is zero). Observability on a static base
(Bar-Itzhack & Berman 1988, J. Guidance 11(3)): ``nabla_E`` is not separable from the tilt
phi_N, nor ``eps_E`` from the heading; ``nabla_N`` is separable from phi_E only through the
elevation of the Earth rate (the tilt turns the horizontal Earth rate into a vertical rate
error ``omega_ie cos L phi_E``), which the filter can tell from ``eps_U`` only when its
gyro-bias prior is below ``omega_ie cos L nabla_N / g`` (6.2e-4 deg/h for 50 ug at 34.8 deg).
The priors therefore come from a datasheet, never from the run's errors
(:meth:`AlignmentTuning.from_datasheet`, :data:`DEFAULT_DATASHEET`): told that the gyros are
perfect, the filter would split an accelerometer bias from the tilt, which no real alignment
can. Carrying all five biases keeps the covariance floors ``sigma_nabla / g`` (tilt) and
``sigma_eps / (omega_ie cos L)`` (heading); the initial covariance is the linearised coarse
error. The filter runs open loop on the kernel's free navigation; its final estimate corrects
the attitude, ``C_p^n = exp([phi_hat x]) C_p^n,INS``; the bias estimates are reported, not fed
back. The errors left are the unobservable biases at the first stop
(:func:`predicted_error`): absorbed into the initial attitude, where the rotation that starts
afterwards cannot modulate them. The same filter as an exact linear map of the constant errors
is :func:`alignment_map`.

Turn-on biases are drawn once (:func:`rinslib.strapdown.run_errors` with the coarse key) and
kept in :attr:`Alignment.errors`, so a navigation with them continues the same power-on; the
Gauss-Markov instability is injected by the kernel in each phase from that phase's key.
Random streams: ``numpy.random.SeedSequence(seed, spawn_key=(2**32 - 1,))`` spawns the coarse
key, the fine key and the generator of the optional base disturbance; the navigation's own
streams (children ``(i,)`` of the same seed) never coincide with them. SI inside: rad, m/s, s.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from ..attitude import Attitude
from ..docparams import shared_parameters
from ..earth import DEFAULT_SITE, WGS84, Earth, Site
from ..imu_truth import true_inputs
from ..schemes import Scheme
from ..sensors import SensorErrors, require_errors
from ..strapdown import (dcm_to_quat, lane_parameters, measured_increments, navigate,
                         run_errors)
from ..turntable import Trajectory, Turntable
from ..units import ARCSEC, MINUTE
from ..validation import (InputError, check_budget, nonnegative_integer, nonnegative_number,
                          positive_number)
from .coarse import coarse_alignment, coarse_error_map
from .linear import AlignmentMap, alignment_map
from .tuning import (DEFAULT_DATASHEET, INDICATOR_FROM_PHI, AlignmentTuning, filter_gains,
                     phase_steps)

_SMALL_ANGLE = np.radians(3.0)
"""The largest attitude error (rad) inside the small-angle validity of the alignment filter
(its error states are small rotations: at 3 deg the linearisation is off by about 0.1 %);
sensor errors that would leave more are refused."""

__all__ = ["align", "Alignment", "InitialState", "AlignmentHistory", "AlignmentTuning",
           "DEFAULT_DATASHEET", "estimate_alignment", "predicted_error", "alignment_map",
           "AlignmentMap"]

_ALIGNMENT_SPAWN = 2 ** 32 - 1
"""First spawn-key word of the alignment's random streams (never a run index)."""
_SECONDS_PER_STEP = 1.2e-4      # measured cost of one filter step (12 states), for the budget
_SAMPLES_PER_S = 1.5e7          # kernel throughput (as rinslib.montecarlo assumes)


# -- results ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class InitialState:
    """What the navigation starts from after the alignment.

    Parameters
    ----------
    quaternion : numpy.ndarray
        (4,) unit quaternion (w, x, y, z) of the estimated ``C_p^n``
        (:func:`rinslib.strapdown.dcm_to_quat`), the kernel's ``q0``.
    dcm : numpy.ndarray
        (3, 3) the estimated ``C_p^n``.
    velocity : numpy.ndarray
        (3,) ENU velocity (m/s): zero (the base is known to be static).
    lat, lon, h : float
        The surveyed site (rad, rad, m): the position is not estimated.
    """

    quaternion: np.ndarray
    dcm: np.ndarray
    velocity: np.ndarray
    lat: float
    lon: float
    h: float


@dataclass(frozen=True)
class AlignmentHistory:
    """The fine filter's time history (for a convergence figure).

    Parameters
    ----------
    times : numpy.ndarray
        (K,) times since the start of the alignment (s), one per filter step.
    error : numpy.ndarray
        (K, 3) true (roll, pitch, yaw) errors of the corrected attitude at each step (rad).
    sigma : numpy.ndarray
        (K, 3) the filter's 1-sigma of the same errors (rad).
    covariance : numpy.ndarray
        (K, 12, 12) the filter's state covariance after each update (SI; states
        :data:`rinslib.alignment.tuning.FILTER_STATES`).
    """

    times: np.ndarray
    error: np.ndarray
    sigma: np.ndarray
    covariance: np.ndarray


@dataclass(frozen=True)
class Alignment:
    """The result of :func:`align`.

    Parameters
    ----------
    attitude_error : numpy.ndarray
        (3,) (roll, pitch, yaw) errors after the alignment (rad): the Euler angles of the
        estimated ``C_b^n`` (truth I) as the navigation kernel reports them.
    initial_state : InitialState
        Attitude, velocity and position the navigation starts from.
    covariance : numpy.ndarray
        (3, 3) the filter's covariance of ``attitude_error`` (rad^2).
    minutes : float
        Alignment duration (min), coarse and fine phases together.
    coarse_error : numpy.ndarray
        (3,) (roll, pitch, yaw) errors after the coarse phase (rad).
    coarse_seconds : float
        Duration of the coarse phase (s).
    bias_estimate : numpy.ndarray
        (5,) the filter's estimate of ``eps_E, eps_N, eps_U`` (rad/s) and ``nabla_E, nabla_N``
        (m/s^2); only ``eps_N`` and ``eps_U`` are observable.
    state_covariance : numpy.ndarray
        (12, 12) final covariance of :data:`rinslib.alignment.tuning.FILTER_STATES`.
    history : AlignmentHistory or None
        The time history (``None`` when not requested).
    errors : rinslib.sensors.SensorErrors
        The IMU errors of the emulated outputs.
    tuning : AlignmentTuning
        The filter's design.
    seed : int
        The seed of the random streams.
    seconds : float
        Wall time of the call (s).

    Attributes
    ----------
    sigma : numpy.ndarray
        (3,) 1-sigma of (roll, pitch, yaw) from ``covariance`` (rad).
    """

    attitude_error: np.ndarray
    initial_state: InitialState
    covariance: np.ndarray
    minutes: float
    coarse_error: np.ndarray
    coarse_seconds: float
    bias_estimate: np.ndarray
    state_covariance: np.ndarray
    history: AlignmentHistory | None
    errors: SensorErrors
    tuning: AlignmentTuning
    seed: int
    seconds: float = field(default=0.0, compare=False)

    @property
    def sigma(self) -> np.ndarray:
        """The filter's 1-sigma of the attitude errors.

        Returns
        -------
        numpy.ndarray
            ``sqrt(diag(covariance))``, (roll, pitch, yaw) (rad).
        """
        return np.sqrt(np.diag(self.covariance))

    def to_dict(self) -> dict:
        """The JSON record (arcsec, min, s).

        Returns
        -------
        dict
            ``roll_arcsec``, ``pitch_arcsec``, ``yaw_arcsec`` (errors after the alignment),
            ``minutes``, ``sigma_arcsec`` and ``coarse_arcsec`` (``{roll, pitch, yaw}``),
            ``coarse_seconds``, ``seed``, ``seconds`` and ``tuning``
            (:meth:`AlignmentTuning.to_dict`).
        """
        names = ("roll", "pitch", "yaw")
        out = {f"{n}_arcsec": float(v / ARCSEC) for n, v in zip(names, self.attitude_error)}
        out["minutes"] = self.minutes
        out["sigma_arcsec"] = {n: float(v / ARCSEC) for n, v in zip(names, self.sigma)}
        out["coarse_arcsec"] = {n: float(v / ARCSEC) for n, v in zip(names, self.coarse_error)}
        out["coarse_seconds"] = self.coarse_seconds
        out["seed"] = self.seed
        out["seconds"] = self.seconds
        out["tuning"] = self.tuning.to_dict()
        return out


def _alignment_keys(seed: int):
    """The coarse and fine uint64 kernel keys and the disturbance generator of one alignment."""
    seed = nonnegative_integer(seed, "seed")
    kids = np.random.SeedSequence(seed, spawn_key=(_ALIGNMENT_SPAWN,)).spawn(3)
    k0, k1 = (int(c.generate_state(1, dtype=np.uint64)[0]) for c in kids[:2])
    return k0, k1, np.random.default_rng(kids[2])



def estimate_alignment(minutes: float, imu_rate: float = 100.0, step: float = 1.0,
                       coarse_fraction: float = 1.0 / 15.0) -> dict:
    """Memory and time of :func:`align` (cheap; for the resource budget).

    Parameters
    ----------
    minutes : float
        Alignment duration (min).
    imu_rate : float
        IMU rate (Hz).
    step : float
        Filter step (s).
    coarse_fraction : float
        Share of the coarse phase (its samples are held at once).

    Returns
    -------
    dict
        ``bytes`` (B) and ``seconds`` (filter steps at 0.12 ms, kernel samples at 1.5e7 per s).
    """
    minutes = positive_number(minutes, "alignment time (minutes)")
    imu_rate = positive_number(imu_rate, "IMU rate (Hz)")
    step = positive_number(step, "filter step (s)")
    coarse_fraction = nonnegative_number(coarse_fraction, "coarse fraction")
    if coarse_fraction > 1:
        raise ValueError(f"coarse fraction (of the alignment time) must be at most 1, got "
                         f"{coarse_fraction!r}")
    steps = minutes * MINUTE / step
    coarse_samples = coarse_fraction * minutes * MINUTE * imu_rate
    return {"bytes": steps * (144 + 12 * 2 + 20) * 8.0 + coarse_samples * 48.0,
            "seconds": steps * _SECONDS_PER_STEP + minutes * MINUTE * imu_rate / _SAMPLES_PER_S}


def _equivalent_biases(scheme: Scheme | None, errors, site: Site | None = None,
                      turntable: Turntable | None = None, earth: Earth = WGS84) -> np.ndarray:
    """(5,) equivalent static biases in n at the scheme's first stop: ``eps^n = C_p^n (M_g
    omega^p + b_g)`` (rad/s, E N U), ``nabla^n = C_p^n (M_a f^p + b_a)`` (m/s^2, E N).
    """
    site = DEFAULT_SITE if site is None else site
    errors = require_errors(errors, "equivalent_biases")
    traj = None if scheme is None else Trajectory(scheme, turntable)
    w_p, f_p = (x[0] for x in true_inputs(traj, np.zeros(1), site, earth))
    c_pn = np.eye(3) if traj is None else traj.dcm(0.0)
    eps = c_pn @ (errors.gyro_matrix() @ w_p + errors.gyro_bias)
    nab = c_pn @ (errors.accel_matrix() @ f_p + errors.accel_bias)
    return np.r_[eps, nab[:2]]


@shared_parameters
def predicted_error(scheme: Scheme | None, errors, site: Site | None = None,
                    turntable: Turntable | None = None, earth: Earth = WGS84) -> np.ndarray:
    """The attitude errors a static alignment is left with by the unobservable biases.

    Roll ``= -nabla_E/g``, pitch ``= nabla_N/g``, yaw ``= eps_E/(omega_ie cos L) - tan L
    nabla_E/g`` (no noise): the fine filter keeps these; it reduces only the noise part of the
    coarse error.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme or None
        The scheme (``None``: p = b).
    errors : rinslib.sensors.SensorErrors
        The IMU errors (drawn, without turn-on spread).
    {site}
    turntable : rinslib.turntable.Turntable, optional
        The turntable (start orientation only).
    earth : rinslib.earth.Earth
        Earth model.

    Returns
    -------
    numpy.ndarray
        (3,) roll, pitch, yaw errors (rad).
    """
    site = DEFAULT_SITE if site is None else site
    z = _equivalent_biases(scheme, errors, site, turntable, earth)
    return INDICATOR_FROM_PHI @ coarse_error_map(site, earth) @ z


# -- the alignment ------------------------------------------------------------------------------
@shared_parameters
def align(scheme: Scheme | None, errors, minutes: float = 15.0, site: Site | None = None,
          turntable: Turntable | None = None, seed: int = 0, imu_rate: float = 100.0, *,
          earth: Earth = WGS84, tuning: AlignmentTuning | None = None,
          disturbance: float = 0.0, history: bool = True, force: bool = False) -> Alignment:
    """Static alignment at the scheme's first stop: coarse (analytic), then a Kalman filter.

    The duration is split into a coarse phase (``tuning.coarse_fraction`` of it, whole filter
    steps) and a fine phase; method and conventions in the module docstring.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme or None
        The scheme whose start orientation the IMU holds; ``None``: a non-rotating IMU (p = b).
    errors : rinslib.sensors.SensorErrors
        The IMU errors (SI).
    minutes : float
        Alignment duration (min), > 0, a whole number of filter steps and at least two.
    {site}
    turntable : rinslib.turntable.Turntable, optional
        The turntable (its start orientation only).
    {seed}
    imu_rate : float
        IMU rate (Hz) > 0; a filter step must be an even number of samples.
    earth : rinslib.earth.Earth
        Earth model (the same for the truth, the kernel and the filter).
    tuning : AlignmentTuning, optional
        The filter's design from a datasheet; default that of :data:`DEFAULT_DATASHEET`. Never
        derived from ``errors``, which are what this IMU has.
    disturbance : float
        1-sigma white velocity disturbance added to each zero-velocity measurement (m/s), >= 0.
    history : bool
        Keep the filter's time history (:class:`AlignmentHistory`).
    {force}

    Returns
    -------
    Alignment
        Errors after the alignment, the navigation's initial state, the filter's covariance and
        history.

    Raises
    ------
    ValueError
        For a bad duration, rate, seed, disturbance, site, turntable or errors.
    rinslib.validation.ResourceLimitError
        If the estimate exceeds the budget and not ``force``.
    """
    t_start = time.perf_counter()
    minutes = positive_number(minutes, "alignment time (minutes)")
    imu_rate = positive_number(imu_rate, "IMU rate (Hz)")
    disturbance = nonnegative_number(disturbance, "velocity disturbance (m/s)")
    seed = nonnegative_integer(seed, "seed")
    site = DEFAULT_SITE if site is None else site
    for name, value, kind in (("site", site, Site), ("earth", earth, Earth)):
        if not isinstance(value, kind):
            raise ValueError(f"{name} must be a rinslib {kind.__name__}, got "
                             f"{type(value).__name__}")
    if scheme is not None and not isinstance(scheme, Scheme):
        raise ValueError(f"scheme must be a Scheme or None, got {type(scheme).__name__}")
    errors = require_errors(errors, "align")
    if tuning is None:
        tuning = AlignmentTuning.from_datasheet(DEFAULT_DATASHEET, earth)
    if not isinstance(tuning, AlignmentTuning):
        raise ValueError(f"tuning must be an AlignmentTuning, got {type(tuning).__name__}")
    dt = 1.0 / imu_rate
    n_coarse_steps, n_fine, dec = phase_steps(minutes, imu_rate, tuning)
    check_budget(estimate_alignment(minutes, imu_rate, tuning.step, tuning.coarse_fraction),
                 f"the alignment ({minutes:g} min at {imu_rate:g} Hz)",
                 "the alignment time or the IMU rate", force)
    worst = float(np.max(np.abs(predicted_error(scheme, errors, site, turntable, earth))))
    if not worst <= _SMALL_ANGLE:
        raise InputError("sensor errors", f"leave an attitude error of {np.degrees(worst):.3g} "
                         f"deg after the alignment, beyond the small-angle validity of its "
                         f"filter ({np.degrees(_SMALL_ANGLE):g} deg)")
    coarse_s = n_coarse_steps * tuning.step
    n_c = n_coarse_steps * dec

    # truth at the start orientation (turntable still); the run's turn-on biases, drawn once
    traj = None if scheme is None else Trajectory(scheme, turntable)
    w_p, f_p = (x[0] for x in true_inputs(traj, np.zeros(1), site, earth))
    c_pb = np.eye(3) if traj is None else traj.encoder_dcm(0.0)  # the encoder's C_p^b
    key_c, key_f, rng = _alignment_keys(seed)
    errors = run_errors(errors, np.uint64(key_c))
    par = lane_parameters([errors], dt)

    # coarse phase: mean measured outputs over n_c samples (the kernel's injection)
    dth_c, dv_c = measured_increments(errors, w_p[None] * dt, f_p[None] * dt, dt, n_c,
                                      np.uint64(key_c), block=n_c)
    c_pn0 = coarse_alignment(dv_c[0], dth_c[0], site, earth)
    coarse_err = Attitude(c_pn0 @ c_pb.T).euler

    # fine phase: the kernel's free navigation from the coarse attitude
    out = np.zeros((1, n_fine, 7))
    navigate(w_p[None] * dt, f_p[None] * dt, n_fine * dec // 2, dt, par,
             np.array([key_f], dtype=np.uint64), site.lat, site.lon, site.h,
             dcm_to_quat(c_pn0), np.array([earth.a, earth.e2, earth.omega_ie]), dec,
             np.ascontiguousarray(np.broadcast_to(c_pb.T, (n_fine, 3, 3))), out)
    z = out[0, :, 2:4]
    if disturbance > 0:
        z = z + disturbance * rng.standard_normal(z.shape)

    # Kalman filter (open loop on the free navigation); its gains do not depend on the data
    Phi, gains, Pk = filter_gains(site, earth, tuning, coarse_s, n_fine, keep=history)
    P = Pk[-1] if history else Pk
    x = np.zeros(12)
    phis = np.empty((n_fine, 3))
    for k in range(n_fine):
        x = Phi @ x
        x = x + gains[k] @ (z[k] - x[3:5])
        phis[k] = x[:3]
    if not np.all(np.isfinite(P)) or not np.all(np.isfinite(x)):
        raise ValueError("the alignment filter diverged (non-finite estimate): the sensor "
                         f"errors are too large for the alignment (largest: {errors.largest()})")

    # corrected attitude: C_p^n = exp([phi_hat x]) C_p^n,INS (the INS attitude from its outputs)
    idx = slice(None) if history else slice(n_fine - 1, n_fine)
    est = Attitude.from_euler(out[0, idx, 4:7]).rotated(phis[idx])
    err = est.euler
    c_pn = est.dcm[-1] @ c_pb
    u, _, vt = np.linalg.svd(c_pn)  # re-orthonormalise (rounding only)
    c_pn = u @ vt
    T = INDICATOR_FROM_PHI
    hist = None
    if history:
        times = coarse_s + (np.arange(n_fine) + 1.0) * tuning.step
        sig = np.sqrt(np.einsum("ij,kjl,il->ki", T, Pk[:, :3, :3], T))
        hist = AlignmentHistory(times, err, sig, Pk)
    state = InitialState(dcm_to_quat(c_pn), c_pn, np.zeros(3), site.lat, site.lon, site.h)
    return Alignment(attitude_error=err[-1], initial_state=state,
                     covariance=T @ P[:3, :3] @ T.T, minutes=minutes, coarse_error=coarse_err,
                     coarse_seconds=coarse_s, bias_estimate=x[7:].copy(),
                     state_covariance=P, history=hist, errors=errors, tuning=tuning, seed=seed,
                     seconds=time.perf_counter() - t_start)
