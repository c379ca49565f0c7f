"""Linear error-state model of a static-base rotating SINS, propagated exactly.

The model
---------
The ENU phi-angle error model of a strapdown INS on a static, level, north-heading base
(velocity zero, height and vertical velocity held, as in the nonlinear simulation and in
PSINS ``rsinsst.m``). States, SI units::

    x = (phi_E, phi_N, phi_U, dv_E, dv_N, dL, dlon)      rad, rad, rad, m/s, m/s, rad, rad

``phi`` is the misalignment of the computed navigation frame, ``C_b^n' = (I - [phi x]) C_b^n``.
With ``W_N = w_ie cos L``, ``W_U = w_ie sin L``, ``R_M, R_N`` the radii plus height and ``g``
normal gravity, the error equations (PSINS ``base/base2/etm.m``; Groves, *Principles of
GNSS, Inertial, and Multisensor Integrated Navigation Systems*, 2nd ed., eqs. 14.64-14.66
in NED; pyins ``error_model.py``), linearised about v = 0, read::

    phi_dot = -w_ie^n x phi + dw_ie^n(dL) + dw_en^n(dv) - C_p^n dw^p
    dv_dot  =  f^n x phi - 2 w_ie^n x dv + C_p^n df^p          (E, N rows; f^n = (0, 0, g))
    dL_dot  =  dv_N / R_M,      dlon_dot = dv_E / (R_N cos L)

    dw_ie^n = (0, -W_U dL, W_N dL),   dw_en^n = (-dv_N / R_M, dv_E / R_N, dv_E tan L / R_N)

so that the constant system matrix ``F`` (:func:`system_matrix`) is::

    phi_E: [ 0    W_U -W_N |  0              -1/R_M |  0    0 ]
    phi_N: [-W_U  0    0   |  1/R_N           0     | -W_U  0 ]
    phi_U: [ W_N  0    0   |  tan L / R_N     0     |  W_N  0 ]
    dv_E : [ 0   -g    0   |  0               2 W_U |  0    0 ]
    dv_N : [ g    0    0   | -2 W_U           0     |  0    0 ]
    dL   : [ 0    0    0   |  0               1/R_M |  0    0 ]
    dlon : [ 0    0    0   |  1/(R_N cos L)   0     |  0    0 ]

Its eigenvalues are 0 (longitude), about +-i w_ie (the 24 h Earth-rate mode) and
+-i (w_s +- W_U) (the 84.4 min Schuler oscillation split by the Foucault coupling).

Forcing. The sensor errors act in the IMU frame p on the *true* rate and specific force
in p, and reach n through ``C_p^n(t) = C_b^n C_p^b(t) = C_p^b(t)`` (``rinslib.turntable``)::

    dw^p = b_g + (diag(s_g) + dA_g) w_ip^p,   w_ip^p = C_n^p w_ie^n + w_bp^p(t)
    df^p = b_a + (diag(s_a) + dA_a) f^p,      f^p    = C_n^p (0, 0, g)

plus white noise (angle and velocity random walk). ``dA[i, j]`` is the installation error
(output i picks up input j); its six entries are in the order of
:data:`rinslib.sensors.MISALIGNMENT_ORDER` ``(yz, zy, zx, xz, xy, yx)``. The response is
linear in the constant terms (:data:`rinslib.terms.PARAMS`), so each one's *unit response* is computed
once per scheme and any error draw is a matrix product.

Exact propagation
-----------------
``F`` is constant, so ``x(t) = int_0^t exp(F (t - s)) G u(s) ds`` exactly. The fast path
(:func:`unit_responses`) works in the modal coordinates of ``F = V diag(lam) V^-1``
(``F`` is diagonalisable: its seven eigenvalues are distinct), where each mode is a
scalar ODE, ``z(t) = exp(lam t) int_0^t exp(-lam s) W u(s) ds``. The integral is taken
along the turntable profile: each move is split at the profile's corners (end of the
acceleration, start of the deceleration) and into pieces of at most 2 s and 0.2 rad,
each integrated with 8-point Gauss-Legendre (error far below 1e-9 relative); during a
dwell the forcing is constant and the integral is analytic. The forcing is periodic with
the scheme's cycle (a whole number of cycles, when the cycle does not close the gimbal
angles modulo 360 deg), so one cycle is integrated and the rest follows from a geometric
sum. :func:`propagate_reference` is the independent check: fixed steps with
``scipy.linalg.expm`` of the augmented matrix ``[[F, G], [0, 0]]`` and Gauss-Legendre
nodes within each step. The noise covariance (:func:`noise_covariance`) is the modal
closed form of ``int exp(F s) G Q G^T exp(F^T s) ds``; :func:`van_loan` gives the
discrete ``(Phi, Q_d)`` for the step-by-step check. With isotropic noise, ``C_p^n Q C_n^p
= Q``: rotation cannot modulate white noise, so the noise covariance is the same for every
scheme.

Outputs (:data:`rinslib.units.INDICATORS`, the indicators of the paper's Table 6 and of the
``simulate`` command): latitude and longitude error in metres (``R_M dL``,
``R_N cos L dlon``), east and north velocity error (m/s), and roll, pitch, yaw errors. On
the level north-heading base ``C_b^n = I`` and the Euler errors (pitch about E, roll about
N, yaw about U, PSINS order ``C_b^n = Rz(yaw) Rx(pitch) Ry(roll)``) are ``-phi_E, -phi_N,
-phi_U``. Attitude indicators are returned in **radians** by the library; the CLI and the
book convert to arcsec (:func:`rinslib.units.indicator_factors`).

Laboratory terms (:mod:`rinslib.errormodel.markov`): the Gauss-Markov bias instability as
six states appended to ``x``, its covariance propagated exactly along the time-varying
``C_p^n(t)`` (the correlated bias is modulated by the rotation), and the turn-on bias
spread as a case-(b) term on the biases; :func:`statistics`, :func:`budget` and
:func:`sampled_indicators` take them with ``lab=errors``, :func:`error_statistics` in one
call.

The analyses built on this model (one-call statistics, timing sweeps, rankings, the check
against the nonlinear simulation, cycle residuals) are in :mod:`rinslib.studies`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.special import erf

from ..gaussian import covariance_factor
from ..sensors import SensorErrors
from ..terms import N_TERMS, PARAMS, draw_terms
from .markov import (GM_CHANNELS, MarkovCovariance, lab_indicator_var,
                     markov_covariance, markov_indicator_var, markov_terms, repeat_sigma)
from .propagation import (DEFAULT_STEP, STEP_TOLERANCE, Responses, cycle_segments,
                          estimate_linear_model, estimate_output_grid,
                          forcing_period_cycles, output_step,
                          propagate_reference, unit_forcing, unit_responses)
from .system import (STATES, ErrorModel, discretize, input_matrix, input_noise_covariance,
                     noise_covariance, noise_indicator_var, output_matrix, system_matrix,
                     van_loan)

__all__ = [
    "STATES", "ErrorModel",
    "system_matrix", "input_matrix", "output_matrix", "discretize", "van_loan",
    "unit_forcing", "forcing_period_cycles", "cycle_segments", "unit_responses",
    "propagate_reference", "Responses", "input_noise_covariance", "noise_covariance",
    "noise_indicator_var", "parameter_vector", "noise_levels", "statistics", "Statistics",
    "expected_abs", "table6_expected", "budget", "sampled_indicators",
    "estimate_linear_model", "estimate_output_grid", "output_step", "DEFAULT_STEP",
    "STEP_TOLERANCE",
    "error_statistics", "GM_CHANNELS", "MarkovCovariance", "markov_covariance",
    "markov_indicator_var", "lab_indicator_var", "markov_terms", "repeat_sigma",
    "LAB_TERMS", "encoder_indicators",
]

LAB_TERMS = ("gyro_gm", "accel_gm", "gyro_bias_repeat", "accel_bias_repeat")
"""The extra terms of :func:`budget` with laboratory errors (Gauss-Markov bias instability
of the gyros and of the accelerometers, turn-on spreads)."""


def encoder_indicators(resp: Responses) -> np.ndarray:
    """The attitude indicators of the turntable's positioning error alone.

    The navigation outputs ``C_b^n = C_p^n C_b^p`` with the commanded (encoder) ``C_b^p``
    while the IMU sits at the true stop angles, so even an error-free navigation shows
    ``R = C_p^b,true C_b^p,encoder`` (``C_b^n = I`` on the static base; Euler angles as the
    simulation's, :mod:`rinslib.strapdown`); to first order the misalignment seen is
    ``phi - eps`` with ``[eps x] = R - I``. :func:`statistics` adds it to the mean.

    Parameters
    ----------
    resp : Responses
        Its turntable's ``positioning_error`` (rad) and output times (s).

    Returns
    -------
    numpy.ndarray
        (T, 7): zeros except roll, pitch, yaw (rad); all zeros without a positioning error.
    """
    out = np.zeros((len(resp.times), 7))
    if not getattr(resp.turntable, "positioning_error", 0.0) > 0:
        return out
    from ..turntable import Trajectory
    traj = Trajectory(resp.scheme, resp.turntable)
    R = traj.dcm(resp.times) @ np.swapaxes(traj.encoder_dcm(resp.times), -1, -2)
    out[:, 4] = np.arctan2(-R[:, 2, 0], R[:, 2, 2])
    out[:, 5] = np.arcsin(np.clip(R[:, 2, 1], -1.0, 1.0))
    out[:, 6] = np.arctan2(-R[:, 0, 1], R[:, 1, 1])
    return out


def _lab(lab, where: str):
    """``lab`` as SensorErrors (None stays None; a preset, JSON or dict is converted)."""
    return lab if lab is None else SensorErrors.coerce(lab)


# -- sensor errors and statistics ---------------------------------------------------------------
def parameter_vector(errors: SensorErrors) -> np.ndarray:
    """The SI parameter vector of the constant terms (:data:`rinslib.terms.PARAMS`).

    Parameters
    ----------
    errors : rinslib.sensors.SensorErrors
        The sensor errors, SI, frame p.

    Returns
    -------
    numpy.ndarray
        (N_TERMS,), SI (:meth:`rinslib.sensors.SensorErrors.vector`).

    Raises
    ------
    TypeError
        If ``errors`` is not a SensorErrors.
    """
    return SensorErrors.coerce(errors).vector()


def noise_levels(errors) -> tuple[float, float]:
    """The white-noise densities of sensor errors.

    Parameters
    ----------
    errors : rinslib.sensors.SensorErrors

    Returns
    -------
    arw, vrw : float
        Angle random walk (rad/sqrt(s)) and velocity random walk (m/s/sqrt(s)), the mean
        over the axes when given per axis.
    """
    errors = SensorErrors.coerce(errors)
    arw = float(np.mean(np.atleast_1d(errors.arw)))
    vrw = float(np.mean(np.atleast_1d(errors.vrw)))
    if arw < 0 or vrw < 0 or not (math.isfinite(arw) and math.isfinite(vrw)):
        raise ValueError("noise levels must be finite and >= 0")
    return arw, vrw


@dataclass
class Statistics:
    """Exact mean and variance of the indicators over the Monte Carlo distribution.

    Parameters
    ----------
    times : numpy.ndarray
        Output times (s).
    mean, var : numpy.ndarray
        (T, 7), SI (m, m/s, rad and their squares).
    case : str
        The Monte Carlo case (:data:`rinslib.units.MC_CASES`).

    Attributes
    ----------
    rms : numpy.ndarray
        ``sqrt(mean^2 + var)`` (T, 7).
    std : numpy.ndarray
        ``sqrt(var)`` (T, 7).
    """

    times: np.ndarray
    mean: np.ndarray
    var: np.ndarray
    case: str

    @property
    def rms(self) -> np.ndarray:
        """Root mean square over the distribution.

        Returns
        -------
        numpy.ndarray
            ``sqrt(mean^2 + var)`` (T, 7), SI.
        """
        return np.sqrt(self.mean ** 2 + self.var)

    @property
    def std(self) -> np.ndarray:
        """Standard deviation over the distribution.

        Returns
        -------
        numpy.ndarray
            ``sqrt(var)`` (T, 7), SI.
        """
        return np.sqrt(self.var)


def statistics(resp: Responses, pvec, arw: float = 0.0, vrw: float = 0.0, case: str = "a",
               sigma=None, lab=None) -> Statistics:
    """Mean and variance of the indicators for the simulation's Monte Carlo cases.

    Case ``"a"``: the constant errors are fixed at ``pvec`` and the noise is drawn per run:
    ``mean = Y pvec``, ``var = diag(H P_noise H^T)``. Case ``"b"``: the constant errors are
    drawn per run, independently, with mean ``pvec`` (pass zeros for zero-mean draws) and
    standard deviations ``sigma``, plus noise: ``var += sum_k sigma_k^2 Y_k^2``. In both
    cases the laboratory terms of ``lab`` add their zero-mean variance
    (:func:`rinslib.errormodel.markov.lab_indicator_var`: the Gauss-Markov states and the
    turn-on spread, drawn per run as the simulation does), and a turntable positioning error
    adds its attitude indicators to the mean (:func:`encoder_indicators`).

    Parameters
    ----------
    resp : Responses
    pvec : array_like
        (N_TERMS,) constant errors (case a) or their means (case b), SI.
    arw, vrw : float
        Noise densities (rad/sqrt(s), m/s/sqrt(s)).
    case : str
        ``"a"`` or ``"b"`` (:data:`rinslib.units.MC_CASES`).
    sigma : array_like, optional
        (N_TERMS,) standard deviations of case b, SI, >= 0.
    lab : rinslib.sensors.SensorErrors, optional
        Sensor errors whose laboratory terms (Gauss-Markov bias instability, turn-on
        repeatability) are included; their other values are not used.

    Returns
    -------
    Statistics
        Mean and variance (T, 7), SI.
    """
    if case not in ("a", "b"):
        raise ValueError(f"case must be 'a' or 'b', got {case!r}")
    mean = resp.response(pvec)
    if getattr(resp.turntable, "positioning_error", 0.0) > 0:
        mean = mean + encoder_indicators(resp)
    var = noise_indicator_var(resp.model, resp.times, arw, vrw)
    if case == "b":
        if sigma is None:
            raise ValueError(f"case 'b' needs the standard deviations sigma ({N_TERMS} values)")
        sig = np.asarray(sigma, dtype=float)
        if sig.shape != (N_TERMS,) or np.any(sig < 0):
            raise ValueError(f"sigma must be {N_TERMS} values >= 0")
        var = var + resp.Y ** 2 @ sig ** 2
    lab = _lab(lab, "statistics")
    if lab is not None:
        var = var + lab_indicator_var(resp, lab)
    with np.errstate(all="ignore"):  # the squares of the RMS must be finite too
        _finite(mean * mean + var, what="statistics")
    return Statistics(resp.times, mean, np.maximum(var, 0.0), case)


def error_statistics(resp: Responses, errors, case: str = "a") -> Statistics:
    """:func:`statistics` of sensor errors in one call, as the simulation draws them.

    Case ``"a"``: the constant errors at their values; case ``"b"``: drawn with zero mean
    and standard deviations ``|value|`` (the simulation's default). In both: the white
    noise and the laboratory terms of ``errors``.

    Parameters
    ----------
    resp : Responses
    errors : rinslib.sensors.SensorErrors
    case : str
        ``"a"`` or ``"b"``.

    Returns
    -------
    Statistics
        Mean and variance (T, 7), SI.
    """
    errors = SensorErrors.coerce(errors)
    p = parameter_vector(errors)
    arw, vrw = noise_levels(errors)
    if case == "b":
        return statistics(resp, np.zeros(N_TERMS), arw, vrw, "b", sigma=np.abs(p), lab=errors)
    return statistics(resp, p, arw, vrw, case, lab=errors)


def _finite(*arrays, what: str) -> None:
    """Refuse results that overflowed (sensor errors far too large for the linear model)."""
    with np.errstate(all="ignore"):
        ok = all(np.all(np.isfinite(a)) for a in arrays)
    if not ok:
        raise ValueError(f"the linear model's {what} overflowed (non-finite values): the "
                         "sensor errors or noise densities are too large")


def expected_abs(mean, std):
    """``E|x|`` for ``x ~ N(mean, std^2)`` (folded normal), elementwise.

    Parameters
    ----------
    mean, std : array_like
        Mean and standard deviation (any unit, broadcast together).

    Returns
    -------
    numpy.ndarray
        ``std sqrt(2/pi) exp(-mean^2 / (2 std^2)) + |mean| erf(|mean| / (std sqrt 2))``;
        ``|mean|`` where ``std = 0``.
    """
    mean, std = np.asarray(mean, float), np.asarray(std, float)
    safe = np.where(std > 0, std, 1.0)
    m = np.abs(mean)
    val = safe * np.sqrt(2 / np.pi) * np.exp(-0.5 * (m / safe) ** 2) + m * erf(m / (safe * np.sqrt(2)))
    return np.where(std > 0, val, m)


def table6_expected(st: Statistics) -> dict:
    """Expected Table-6 indicators per metric.

    ``final``: ``E|x(T)|`` exactly (folded normal). ``rms``: ``sqrt(E[mean_t x^2])``, exact
    for the root of the expected mean square, an upper bound of ``E[rms]`` (Jensen).
    ``max``: ``E[max_t |x|]`` has no closed form; ``max_lower = max_t E|x(t)|`` is a lower
    bound and ``max_rms = max_t sqrt(E x(t)^2)`` the CLI's ``rms_max``. When the noise is
    small against the mean (case a), all three max figures coincide with ``max_t |mean|``.

    Parameters
    ----------
    st : Statistics

    Returns
    -------
    dict
        ``final``, ``rms``, ``max_lower``, ``max_rms``, ``max_mean``: each (7,), SI (m, m/s,
        rad).
    """
    eabs = expected_abs(st.mean, st.std)
    return {"final": eabs[-1], "rms": np.sqrt(np.mean(st.mean ** 2 + st.var, axis=0)),
            "max_lower": eabs.max(axis=0), "max_rms": st.rms.max(axis=0),
            "max_mean": np.abs(st.mean).max(axis=0)}


def budget(resp: Responses, pvec, arw: float = 0.0, vrw: float = 0.0, lab=None) -> dict:
    """Error budget of every indicator over the sensor-error terms.

    Each constant term k is taken as an independent zero-mean error with standard deviation
    ``|pvec_k|``; the noise terms with their levels. Then the expected mean square over the
    run, ``E[mean_t y_i^2] = sum_k pvec_k^2 mean_t Y_ik^2 + mean_t var_noise_i``, splits
    exactly into the terms' shares (no cross terms). With laboratory terms in ``lab``, the
    four :data:`LAB_TERMS` follow as well (independent zero-mean terms too).

    Parameters
    ----------
    resp : Responses
    pvec : array_like
        (N_TERMS,) the terms' standard deviations, SI.
    arw, vrw : float
        Noise densities (rad/sqrt(s), m/s/sqrt(s)).
    lab : rinslib.sensors.SensorErrors, optional
        Sensor errors whose laboratory terms are budgeted too (only when one is nonzero).

    Returns
    -------
    dict
        ``terms`` (the :data:`rinslib.terms.PARAMS`, ``arw``, ``vrw``; then the four
        :data:`LAB_TERMS` when ``lab`` has laboratory terms), ``share`` (terms, 7) summing
        to 1 per indicator, ``alone_max`` (terms, 7): max_t |y_i| with that term alone at its
        value (the RMS curve's maximum for the random terms), ``rms_total`` (7,); SI.
    """
    p = np.asarray(pvec, dtype=float)
    with np.errstate(all="ignore"):  # overflow is refused below (no warnings)
        Y = resp.Y * p[None, None, :]                                   # (T, 7, N_TERMS)
        ms = (Y ** 2).mean(axis=0).T                                    # (N_TERMS, 7)
        alone = np.abs(Y).max(axis=0).T
        extra_ms, extra_max = [], []
        extra = [noise_indicator_var(resp.model, resp.times, a, v)
                 for a, v in ((arw, 0.0), (0.0, vrw))]
        lab = _lab(lab, "budget")
        terms = list(PARAMS) + ["arw", "vrw"]
        if lab is not None and (lab.has_markov or lab.has_repeat):
            zero = dict(gyro_gm_sigma=0.0, accel_gm_sigma=0.0, gyro_bias_repeat=0.0,
                        accel_bias_repeat=0.0)
            for name, attrs in (("gyro_gm", ("gyro_gm_sigma",)),
                                ("accel_gm", ("accel_gm_sigma",)),
                                ("gyro_bias_repeat", ("gyro_bias_repeat",)),
                                ("accel_bias_repeat", ("accel_bias_repeat",))):
                only = SensorErrors(**dict(zero, **{a: getattr(lab, a) for a in attrs}),
                                    gyro_gm_tau=lab.gyro_gm_tau, accel_gm_tau=lab.accel_gm_tau)
                extra.append(lab_indicator_var(resp, only))
            terms += list(LAB_TERMS)
        for var in extra:
            extra_ms.append(var.mean(axis=0))
            extra_max.append(np.sqrt(var.max(axis=0)))
        ms = np.vstack([ms, extra_ms])
        total = ms.sum(axis=0)
        share = ms / np.where(total > 0, total, 1.0)
    _finite(share, alone, extra_max, total, what="error budget")
    return {"terms": terms, "share": share,
            "alone_max": np.vstack([alone, extra_max]), "rms_total": np.sqrt(total)}


def sampled_indicators(resp: Responses, pvec, arw: float = 0.0, vrw: float = 0.0,
                       case: str = "a", sigma=None, runs: int = 2000, seed: int = 0,
                       chunk: int = 2000, lab=None) -> dict:
    """Sampled Table-6 indicators of the *linear* model.

    ``E[max_t |y|]`` has no closed form, but runs of the linear model cost almost nothing.
    The constant errors enter exactly through the unit responses (case a: fixed ``pvec``;
    case b: ``pvec + sigma * N(0, 1)``), the noise through the exact discrete process
    ``x_{k+1} = Phi x_k + w_k``, ``w_k ~ N(0, Q_d)`` (:func:`van_loan`) on the responses'
    uniform time grid. Laboratory terms (``lab``): the turn-on spread adds
    ``repeat * N(0, 1)`` to the bias draws; the Gauss-Markov states follow their exact
    discrete process between the output times (the maps of
    :func:`rinslib.errormodel.markov.markov_covariance`), stationary at t = 0. Correlated
    draws use the Cholesky factors of the covariances (:func:`rinslib.gaussian.covariance_factor`),
    not an eigenbasis, which is arbitrary where eigenvalues are nearly equal and so would
    change with the BLAS kernel: the same seed gives the same runs on every machine.

    Parameters
    ----------
    resp : Responses
        On a uniform time grid starting at 0.
    pvec : array_like
        (N_TERMS,) constant errors or their means, SI.
    arw, vrw : float
        Noise densities (rad/sqrt(s), m/s/sqrt(s)).
    case : str
        ``"a"`` or ``"b"``.
    sigma : array_like, optional
        (N_TERMS,) standard deviations of case b, SI.
    runs, seed, chunk : int
        Number of runs (>= 2), seed of ``numpy.random.default_rng``, runs per batch.
    lab : rinslib.sensors.SensorErrors, optional
        Sensor errors whose laboratory terms are sampled too (drawn after the others, so
        the runs without them are unchanged).

    Returns
    -------
    dict
        ``max_mean``, ``max_std`` (7,): mean and standard deviation over the runs of
        ``max_t |y_i|`` (SI), and ``runs``.
    """
    if case not in ("a", "b"):
        raise ValueError(f"case must be 'a' or 'b', got {case!r}")
    if isinstance(runs, bool) or int(runs) != runs or runs < 2:
        raise ValueError(f"runs must be an integer >= 2, got {runs!r}")
    t = resp.times
    dt = np.diff(t)
    if t[0] != 0.0 or len(t) < 2 or np.ptp(dt) > 1e-9 * dt.mean():
        raise ValueError("sampled indicators need a uniform time grid starting at 0")
    h = float(dt.mean())
    p = np.asarray(pvec, dtype=float)
    if case == "b":
        if sigma is None:
            raise ValueError(f"case 'b' needs sigma ({N_TERMS} values)")
        sig = np.asarray(sigma, dtype=float)
    m = resp.model
    Phi, Qd = van_loan(m.F, m.G @ input_noise_covariance(arw, vrw) @ m.G.T, h)
    Lq = covariance_factor(Qd)                                          # Qd = Lq Lq^T
    rng = np.random.default_rng(seed)
    Y = resp.Y                                                          # (T, 7, N_TERMS)
    HT = m.H.T
    noisy = arw > 0 or vrw > 0
    lab = _lab(lab, "sampled_indicators")
    rep_sd = repeat_sigma(lab) if lab is not None and lab.has_repeat else None
    gm = None
    if lab is not None and lab.has_markov:
        mc = markov_covariance(resp, *markov_terms(lab), step_maps=True)
        gm = (np.swapaxes(mc.step_maps[0], 1, 2),
              np.swapaxes(covariance_factor(mc.step_maps[1]), 1, 2), mc.Hs.T, len(mc.channels))
    maxima = []
    for start in range(0, runs, chunk):
        n = min(chunk, runs - start)
        draws = np.broadcast_to(p, (n, N_TERMS)) if case == "a" else p + draw_terms(rng, sig, n)
        if rep_sd is not None:
            draws = draws + draw_terms(rng, rep_sd, n)
        x = np.zeros((n, 7))
        if gm is not None:
            z = np.zeros((n, 7 + gm[3]))
            z[:, 7:] = rng.standard_normal((n, gm[3]))
        mx = np.abs(draws @ Y[0].T)
        for k in range(1, len(t)):                                      # running maximum
            y = draws @ Y[k].T
            if noisy:
                x = x @ Phi.T + rng.standard_normal((n, 7)) @ Lq.T
                y += x @ HT
            if gm is not None:
                z = z @ gm[0][k] + rng.standard_normal((n, z.shape[1])) @ gm[1][k]
                y += z @ gm[2]
            np.maximum(mx, np.abs(y), out=mx)
        maxima.append(mx)
    mx = np.concatenate(maxima)
    return {"max_mean": mx.mean(axis=0), "max_std": mx.std(axis=0, ddof=1), "runs": runs}
