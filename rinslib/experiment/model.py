"""The error model of one emulated laboratory run, in the linear error-state model.

A run of the emulated experiment (:mod:`rinslib.experiment`) is: the IMU is switched on,
aligned for ``minutes`` at the scheme's first position with the turntable still, and then
navigates for ``hours`` while the turntable runs the scheme. In the linear model
(:mod:`rinslib.errormodel`) its seven indicators are, SI::

    y(t) = Y(t) c + H exp(F t) x0 + H n(t) + y_enc(t)

* ``c`` (24,): the constant sensor errors of this run (:data:`rinslib.errormodel.PARAMS`):
  the IMU's fixed errors ``p`` plus the turn-on errors drawn for this run,
  ``c = p + s * N(0, 1)`` with the spread ``s`` (:func:`rinslib.errormodel.repeat_sigma`:
  the repeatability fields of the sensor errors, ``gyro_bias_repeat`` and
  ``accel_bias_repeat``, 1 sigma per axis, at the six bias entries; zero for a preset without
  them);
* ``x0``: the navigation's initial error, the alignment error. The attitude error
  ``e = (roll, pitch, yaw)`` after the alignment is linear in the errors the IMU has while
  it sits still, ``e = A c + A_gm g(0) + e_noise`` (:class:`rinslib.alignment.AlignmentMap`);
  on the level, north-heading base ``x0 = (phi_E, phi_N, phi_U) = (-pitch, -roll, -yaw)``, velocity and
  position errors zero (:func:`rinslib.alignment.alignment_map`, the linear model of the
  alignment filter: the tilts absorb the horizontal accelerometer errors, the heading the
  east gyro error);
* ``n(t)``: the response to the white noise (ARW, VRW; the same for every scheme) and to the
  first-order Gauss-Markov bias instability ``g(t)`` in the IMU frame p (which rotation does
  modulate), :class:`GaussMarkov`;
* ``y_enc(t)``: the attitude seen through the turntable's encoder error (a positioning error
  of the stops, the same in every run; :func:`rinslib.errormodel.encoder_indicators`).

``exp(F t) x0`` is scheme-independent (``F`` is constant on the static base): the same
initial error adds the same curve to every scheme, while a turn-on error ``c`` changes both
the alignment error and the modulated response ``Y(t) c``. The first- and second-order
statistics of ``y`` without the Gauss-Markov part have a closed form
(:func:`run_statistics`); the 24 h maxima need sample paths
(:mod:`rinslib.experiment.sampling`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..alignment import AlignmentMap, AlignmentTuning
from ..alignment import alignment_map as _alignment_map
from ..errormodel import (ErrorModel, Responses, encoder_indicators, markov_terms, noise_levels,
                          parameter_vector, repeat_sigma, statistics)
from ..schemes import Scheme
from ..sensors import SensorErrors, require_errors
from ..terms import N_TERMS
from ..turntable import Turntable
from ..validation import positive_number

__all__ = ["GaussMarkov", "RunModel", "gauss_markov", "run_alignment_map", "run_model", "initial_response", "run_statistics",
           "attitude_to_phi", "check_alignment"]

def _errors(errors) -> SensorErrors:
    return (SensorErrors.from_preset("lab") if errors is None
            else require_errors(errors, "rinslib.experiment.model", names=True))


@dataclass(frozen=True)
class GaussMarkov:
    """First-order Gauss-Markov bias instability of the six sensors.

    ``g_dot = -g / tau + w``, stationary, ``E g^2 = sigma^2``; exact on a grid of step h:
    ``g_{k+1} = a g_k + sigma sqrt(1 - a^2) xi``, ``a = exp(-h / tau)``.

    Parameters
    ----------
    sigma : numpy.ndarray
        (6,) stationary 1-sigma: gyro x, y, z (rad/s), accelerometer x, y, z (m/s^2), frame p.
    tau : numpy.ndarray
        (6,) correlation times (s) > 0 (any value where ``sigma`` is 0).
    """

    sigma: np.ndarray
    tau: np.ndarray

    @property
    def active(self) -> bool:
        """Whether any sensor has a bias instability.

        Returns
        -------
        bool
        """
        return bool(np.any(self.sigma > 0))

    def step(self, h: float) -> tuple[np.ndarray, np.ndarray]:
        """The exact one-step coefficients of the process.

        Parameters
        ----------
        h : float
            Step (s) > 0.

        Returns
        -------
        a, b : numpy.ndarray
            (6,): ``g_{k+1} = a g_k + b xi``, ``xi ~ N(0, 1)`` (b in the units of sigma).
        """
        a = np.where(self.sigma > 0, np.exp(-h / self.tau), 1.0)
        return a, self.sigma * np.sqrt(-np.expm1(-2.0 * h / self.tau))


def gauss_markov(errors) -> GaussMarkov:
    """The Gauss-Markov bias instability of sensor errors, for the sampling.

    Parameters
    ----------
    errors : rinslib.sensors.SensorErrors or str
        Fields ``gyro_gm_sigma`` (rad/s), ``gyro_gm_tau`` (s), ``accel_gm_sigma`` (m/s^2),
        ``accel_gm_tau`` (s) (:func:`rinslib.errormodel.markov_terms`).

    Returns
    -------
    GaussMarkov
        ``tau`` set to 1 s where ``sigma`` is 0 (no process there).
    """
    sig, tau = markov_terms(_errors(errors))
    sig = np.asarray(sig, dtype=float)
    return GaussMarkov(sig, np.where(sig > 0, np.asarray(tau, dtype=float), 1.0))


def attitude_to_phi(e) -> np.ndarray:
    """Misalignment ``phi`` (E, N, U) of an attitude error on the level, north-heading base.

    Parameters
    ----------
    e : array_like
        (..., 3) roll, pitch, yaw error (rad; indicator convention, :mod:`rinslib.errormodel`).

    Returns
    -------
    numpy.ndarray
        (..., 3) ``(phi_E, phi_N, phi_U) = (-pitch, -roll, -yaw)`` (rad).
    """
    e = np.asarray(e, dtype=float)
    return -e[..., [1, 0, 2]]


def run_alignment_map(scheme: Scheme, errors, minutes: float = 15.0,
                  turntable: Turntable | None = None,
                  model: ErrorModel | None = None) -> AlignmentMap:
    """The alignment error of a run as a linear map of the still IMU's errors.

    :func:`rinslib.alignment.alignment_map` (the Kalman filter of
    :func:`rinslib.alignment.align`, exact in the linear model), at the site and Earth of
    ``model``: ``e = A c + A_gm g + e_noise`` (roll, pitch, yaw, rad).

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The scheme: the alignment is at its first position (``C_p^b`` at t = 0).
    errors : rinslib.sensors.SensorErrors or str
        The IMU specification (the filter's design and the noise densities).
    minutes : float
        Alignment time (min) > 0.
    turntable : rinslib.turntable.Turntable, optional
    model : rinslib.errormodel.ErrorModel, optional
        Site and Earth.

    Returns
    -------
    rinslib.alignment.AlignmentMap
    """
    model = model or ErrorModel()
    spec = _errors(errors)
    return _alignment_map(scheme, spec, minutes, turntable, model.site, model.earth,
                          AlignmentTuning.from_datasheet(spec, model.earth))


@dataclass(frozen=True)
class RunModel:
    """Everything that makes one emulated run, in the linear model (module docstring).

    Parameters
    ----------
    pmean : numpy.ndarray
        (24,) the IMU's fixed constant errors, SI.
    spread : numpy.ndarray
        (24,) standard deviations of the turn-on errors drawn per run, SI.
    arw, vrw : float
        White-noise densities (rad/sqrt(s), m/s/sqrt(s)).
    gm : GaussMarkov
        Bias instability.
    alignment : rinslib.alignment.AlignmentMap or None
        The alignment; ``None``: zero initial errors (the simulation of Section 6).
    """

    pmean: np.ndarray
    spread: np.ndarray
    arw: float
    vrw: float
    gm: GaussMarkov
    alignment: AlignmentMap | None


def run_model(errors, scheme: Scheme, align_minutes: float | None = 15.0,
              turntable: Turntable | None = None, model: ErrorModel | None = None,
              spread=None) -> RunModel:
    """The :class:`RunModel` of sensor errors for runs of a scheme.

    Parameters
    ----------
    errors : rinslib.sensors.SensorErrors or str
        The IMU (a preset name: ``"lab"``, ``"default"``, ...).
    scheme : rinslib.schemes.Scheme
        Where the alignment takes place (its first position).
    align_minutes : float or None
        Alignment time (min) > 0; ``None``: no alignment (zero initial errors).
    turntable : rinslib.turntable.Turntable, optional
    model : rinslib.errormodel.ErrorModel, optional
    spread : array_like, optional
        (24,) turn-on standard deviations (SI) instead of the sensor errors' repeatability
        (:func:`rinslib.errormodel.repeat_sigma`).

    Returns
    -------
    RunModel
    """
    e = _errors(errors)
    arw, vrw = noise_levels(e)
    s = repeat_sigma(e) if spread is None else np.asarray(spread, dtype=float)
    if s.shape != (N_TERMS,) or not np.all(np.isfinite(s)) or np.any(s < 0):
        raise ValueError("the turn-on spread must be 24 finite values >= 0")
    align = None if align_minutes is None else run_alignment_map(scheme, e, align_minutes,
                                                                  turntable, model)
    return RunModel(parameter_vector(e), s, arw, vrw, gauss_markov(e), align)


def check_alignment(align_minutes, hours) -> float | None:
    """Check an alignment time against the navigation time that follows it.

    Parameters
    ----------
    align_minutes : float or None
        Alignment time (min); ``None``: no alignment.
    hours : float
        The navigation time (h) > 0.

    Returns
    -------
    float or None
        The alignment time (min).

    Raises
    ------
    ValueError
        For a non-positive or non-finite alignment time, or one longer than the run (the
        alignment is the short preparation of a long run).
    """
    if align_minutes is None:
        return None
    m = positive_number(align_minutes, "alignment time (min)")
    if m > 60.0 * float(hours):
        raise ValueError(f"the alignment ({m:g} min) is longer than the run ({hours:g} h)")
    return m


def initial_response(model: ErrorModel, times) -> np.ndarray:
    """The indicators' response to an initial attitude error (free motion, any scheme).

    ``y(t) = H exp(F t) x0`` with ``x0 = (attitude_to_phi(e), 0, 0, 0, 0)``, from the modal
    decomposition ``exp(F t) = V diag(exp(lam t)) V^-1``.

    Parameters
    ----------
    model : rinslib.errormodel.ErrorModel
    times : array_like
        (T,) times (s) after the start of the navigation.

    Returns
    -------
    numpy.ndarray
        (T, 7, 3): indicators (m, m/s, rad) per rad of initial roll, pitch, yaw error.
    """
    lam, V, Vinv = model.modal
    t = np.asarray(times, dtype=float)
    E = np.einsum("ij,tj,jk->tik", V, np.exp(lam[None, :] * t[:, None]), Vinv).real
    P = np.zeros((7, 3))
    P[1, 0] = P[0, 1] = P[2, 2] = -1.0                        # phi = (-pitch, -roll, -yaw)
    return np.einsum("ij,tjk,kl->til", model.H, E, P)


def run_statistics(resp: Responses, rm: RunModel) -> dict:
    """Exact mean and variance of a run's indicators over the turn-on and noise draws.

    Without the Gauss-Markov part (closed form): with ``Z(t) = Y(t) + R(t) A`` (``R`` the
    :func:`initial_response`), ``mean = Z pmean + y_enc``, ``var = var_noise + sum_k
    spread_k^2 Z_k^2 + diag(R noise_cov R^T)`` (``y_enc``:
    :func:`rinslib.errormodel.encoder_indicators`).

    Parameters
    ----------
    resp : rinslib.errormodel.Responses
        The scheme's unit responses.
    rm : RunModel

    Returns
    -------
    dict
        ``times`` (T,) s, ``mean``, ``var`` (T, 7) SI (m, m/s, rad and squares).
    """
    st = statistics(resp, np.zeros(N_TERMS), rm.arw, rm.vrw)      # the white-noise variance
    Z = resp.Y
    var = st.var
    if rm.alignment is not None:
        R = initial_response(resp.model, resp.times)
        Z = Z + R @ rm.alignment.A
        var = var + np.einsum("tij,jk,tik->ti", R, rm.alignment.noise_cov, R)
    mean = Z @ rm.pmean + encoder_indicators(resp)
    var = var + Z ** 2 @ rm.spread ** 2
    return {"times": resp.times, "mean": mean, "var": var}
