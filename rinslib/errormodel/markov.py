"""Gauss-Markov bias states appended to the error model, and the turn-on bias spread.

The laboratory terms of :mod:`rinslib.sensors` enter the linear model as follows.

Turn-on repeatability: a bias drawn once per run with standard deviation ``r``, a case-(b)
term on the bias parameters in every case: ``var += sum_k r_k^2 Y_k^2`` over the six bias
entries of :data:`rinslib.terms.PARAMS` (:func:`repeat_sigma`).

Gauss-Markov bias instability: per sensor channel (gyro x y z, accelerometer x y z, frame
p) ``dm = -m / tau dt + sigma sqrt(2 / tau) dW``, stationary (``E m m^T = diag(sigma^2)``
at every time). Appended to the seven error states ``x`` (:data:`rinslib.errormodel.
STATES`), the augmented state ``(x, m)`` obeys::

    d/dt (x, m) = A(t) (x, m) + noise,    A(t) = [[F, G B(t)], [0, -diag(1/tau)]]

with ``B(t)`` the bias columns of :func:`rinslib.errormodel.unit_forcing` (``C_p^n(t)``
rows E, N, U for the gyros, E, N for the accelerometers). Unlike white noise, the
correlated bias is modulated by the rotation, so its covariance needs the time-varying
``C_p^n(t)``. The covariance ``P`` of ``(x, m)`` (``P_mm`` stays ``diag(sigma^2)``) is
propagated along the turntable profile, segment by segment:

* segments: the move pieces of :func:`rinslib.errormodel.cycle_segments` (split at the
  corners of the rate profile, at most ``h_max`` s and ``dtheta_max`` rad each) and the
  dwells, also split at the output times, over one period of the forcing;
* on each segment the transition and the process noise come from Van Loan's block
  generator ``C(t) = [[A, Q_c], [0, -A^T]]`` (``Q_c = diag(0, 2 sigma^2 / tau)``):
  ``Psi = expm(Omega)``, ``Phi = Psi_11``, ``Q_d = Psi_12 Phi^T``, with the fourth-order
  Magnus exponent of two Gauss-Legendre nodes ``t_1,2 = a + h (1/2 -+ sqrt(3)/6)``:
  ``Omega = h/2 (C_1 + C_2) + sqrt(3)/12 h^2 [C_2, C_1]`` (Blanes, Casas & Ros 2000). On a
  dwell ``C`` is constant and the step is exact; on a move piece the local error is of
  order ``(omega h)^5`` (omega the turntable rate): below 1e-6 relative with the default
  0.05 rad pieces, verified by halving (``tests/test_lab_model.py``);
* segments longer than twice the shortest correlation time are split further (the block
  ``exp(+h / tau)`` of Van Loan's exponential would otherwise cost precision in ``Q_d``);
* the segment maps ``P -> Phi P Phi^T + Q_d`` are composed between consecutive output
  offsets of one period, and the period's maps are applied cyclically along the run
  (the forcing is periodic, :func:`rinslib.errormodel.forcing_period_cycles`).

The matrix exponentials are evaluated in a batch (Taylor series of degree 12 after scaling
to a norm <= 1/4, then repeated squaring; truncation error below 1e-17). States are
balanced (velocity states scaled by ``sqrt(R g)``, as :class:`rinslib.errormodel.
ErrorModel` does, and ``m`` by ``sigma``) before the exponentials.

Limits (tested): ``tau -> infinity`` gives a random constant bias (the case-(b) variance
``sigma^2 Y_bias^2``); ``tau -> 0`` with ``2 sigma^2 tau`` fixed gives white noise of that
density (:func:`rinslib.errormodel.noise_indicator_var`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..sensors import require_errors
from ..terms import BIAS_PARAMS, N_TERMS
from ..turntable import Trajectory
from .propagation import Responses, cycle_segments, forcing_period_cycles, unit_forcing

__all__ = ["GM_CHANNELS", "markov_terms", "repeat_sigma", "MarkovCovariance",
           "markov_covariance", "markov_indicator_var", "lab_indicator_var"]

GM_CHANNELS = ("gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z")
"""The six Gauss-Markov bias channels (frame p): gyros (rad/s), accelerometers (m/s^2)."""
_SQ3 = math.sqrt(3.0)


def markov_terms(errors) -> tuple[np.ndarray, np.ndarray]:
    """The Gauss-Markov sigmas and correlation times of sensor errors.

    Parameters
    ----------
    errors : rinslib.sensors.SensorErrors

    Returns
    -------
    sigma, tau : numpy.ndarray
        (6,) each in the order of :data:`GM_CHANNELS`: steady-state standard deviations
        (rad/s, m/s^2) and correlation times (s; 0 where the sigma is 0).
    """
    return require_errors(errors, "markov_terms").markov()


def repeat_sigma(errors) -> np.ndarray:
    """The turn-on bias spread as standard deviations of the constant terms.

    Parameters
    ----------
    errors : rinslib.sensors.SensorErrors

    Returns
    -------
    numpy.ndarray
        (N_TERMS,) SI, ``gyro_bias_repeat`` at the gyro-bias entries, ``accel_bias_repeat``
        at the accelerometer-bias entries (:data:`rinslib.terms.BIAS_PARAMS`), zero
        elsewhere.
    """
    e = require_errors(errors, "repeat_sigma")
    out = np.zeros(N_TERMS)
    out[list(BIAS_PARAMS[:3])] = e.gyro_bias_repeat
    out[list(BIAS_PARAMS[3:])] = e.accel_bias_repeat
    return out


def _expm_batch(M: np.ndarray) -> np.ndarray:
    """``expm`` of a stack (N, k, k): Taylor degree 12 after scaling to norm <= 1/4."""
    norm = float(np.abs(M).sum(axis=-2).max()) if M.size else 0.0
    s = max(0, math.ceil(math.log2(norm / 0.25))) if norm > 0.25 else 0
    X = M / 2.0 ** s
    E = np.eye(M.shape[-1]) + X
    T = X
    for k in range(2, 13):
        T = T @ X / k
        E = E + T
    for _ in range(s):
        E = E @ E
    return E


@dataclass
class MarkovCovariance:
    """The covariance of the Gauss-Markov part of the augmented error state.

    Parameters
    ----------
    times : numpy.ndarray
        (T,) output times (s).
    channels : tuple of int
        Active channels (indices into :data:`GM_CHANNELS`, sigma > 0).
    P : numpy.ndarray
        (T, n, n) covariance of the balanced augmented state ``(D^-1 x, m / sigma)``,
        ``n = 7 + len(channels)``.
    scale : numpy.ndarray
        (n,) the balancing: state = ``scale * balanced state`` (SI units of
        :data:`rinslib.errormodel.STATES`, then rad/s or m/s^2).
    Hs : numpy.ndarray
        (7, n) indicators per balanced state.
    step_maps : tuple or None
        ``(Phi, Q)`` (T, n, n) each: the balanced map from the previous output time to each
        output time (identity and zero for the first), or ``None`` unless requested.

    Attributes
    ----------
    var : numpy.ndarray
        (T, 7) variance of the indicators (m^2, m^2/s^2, rad^2).
    """

    times: np.ndarray
    channels: tuple
    P: np.ndarray
    scale: np.ndarray
    Hs: np.ndarray
    step_maps: tuple | None = None

    @property
    def var(self) -> np.ndarray:
        """Indicator variance from the Gauss-Markov states.

        Returns
        -------
        numpy.ndarray
            ``diag(Hs P Hs^T)`` (T, 7), m^2, m^2/s^2, rad^2.
        """
        return np.maximum(np.einsum("is,tsr,ir->ti", self.Hs, self.P, self.Hs, optimize=True),
                          0.0)


def _segment_maps(bounds, coupling_of, Fs, dm, qm):
    """Balanced maps (Phi, Q) (S, n, n) of the segments between consecutive bounds."""
    a, b = bounds[:-1], bounds[1:]
    h = b - a
    t1 = a + h * (0.5 - _SQ3 / 6)
    t2 = a + h * (0.5 + _SQ3 / 6)
    r = len(dm)
    n = 7 + r
    S = len(h)

    def generator(t):
        C = np.zeros((S, 2 * n, 2 * n))
        C[:, :7, :7] = Fs
        C[:, :7, 7:n] = coupling_of(t)
        C[:, 7:n, 7:n] = np.diag(-dm)
        C[:, 7:n, n + 7:] = np.diag(qm)
        C[:, n:, n:] = -np.swapaxes(C[:, :n, :n], 1, 2)
        return C

    C1, C2 = generator(t1), generator(t2)
    Om = (h / 2)[:, None, None] * (C1 + C2) + (_SQ3 / 12 * h ** 2)[:, None, None] * (
        C2 @ C1 - C1 @ C2)
    Psi = _expm_batch(Om)
    Phi = Psi[:, :n, :n]
    Q = Psi[:, :n, n:] @ np.swapaxes(Phi, 1, 2)
    return Phi, 0.5 * (Q + np.swapaxes(Q, 1, 2))


def markov_covariance(resp: Responses, sigma, tau, h_max: float = 2.0,
                      dtheta_max: float = 0.05, step_maps: bool = False) -> MarkovCovariance:
    """Exact covariance of the error states driven by Gauss-Markov biases (module docstring).

    Parameters
    ----------
    resp : rinslib.errormodel.Responses
        The scheme, turntable, model and output times (its ``Y`` is not used).
    sigma, tau : array_like
        (6,) steady-state standard deviations (rad/s for the gyros, m/s^2 for the
        accelerometers) and correlation times (s) per channel of :data:`GM_CHANNELS`;
        channels with ``sigma = 0`` are left out.
    h_max, dtheta_max : float
        Longest move piece (s) and largest angle per piece (rad).
    step_maps : bool
        Also keep the maps between consecutive output times (for sampling).

    Returns
    -------
    MarkovCovariance
        ``var`` (T, 7) SI and the augmented covariance.

    Raises
    ------
    ValueError
        If sigma or tau are not six finite values >= 0, or tau is 0 where sigma > 0.
    """
    sig = np.asarray(sigma, dtype=float).reshape(-1)
    tau = np.asarray(tau, dtype=float).reshape(-1)
    if sig.shape != (6,) or tau.shape != (6,) or not (np.all(np.isfinite(sig))
                                                      and np.all(np.isfinite(tau))):
        raise ValueError("sigma and tau must be six finite values (gyro x y z, accel x y z)")
    if np.any(sig < 0) or np.any(tau < 0) or np.any((sig > 0) & ~(tau > 0)):
        raise ValueError("sigma and tau must be >= 0, tau > 0 where sigma > 0")
    model = resp.model
    t_out = np.asarray(resp.times, dtype=float)
    chan = tuple(int(i) for i in np.nonzero(sig > 0)[0])
    r, n = len(chan), 7 + len(chan)
    s_v = math.sqrt(float(model.earth.radii(model.site.lat)[0]) * model.gravity)
    d = np.array([1, 1, 1, s_v, s_v, 1, 1.0])
    scale = np.concatenate([d, sig[list(chan)]])
    Hs = np.zeros((7, n))
    Hs[:, :7] = model.H * d[None, :]
    if r == 0:
        P = np.zeros((len(t_out), n, n))
        return MarkovCovariance(t_out, chan, P, scale, Hs,
                                (np.broadcast_to(np.eye(n), P.shape), P) if step_maps else None)
    traj = Trajectory(resp.scheme, resp.turntable)
    k = forcing_period_cycles(traj)
    Tp = k * traj.cycle_time
    Fs = model.F * d[None, :] / d[:, None]
    Gs = model.G / d[:, None]
    cols = [BIAS_PARAMS[c] for c in chan]
    sg = sig[list(chan)]

    def coupling_of(t):
        B = unit_forcing(traj, model, t, cols)                         # (S, 5, r)
        return np.einsum("ij,sjr->sir", Gs, B) * sg[None, None, :]

    # output offsets within the period and the segment bounds
    nper = np.floor(t_out / Tp + 1e-12).astype(int)
    off = np.round(t_out - nper * Tp, 6)
    wrap = off >= Tp
    nper, off = np.where(wrap, nper + 1, nper), np.where(wrap, 0.0, np.maximum(off, 0.0))
    O = np.unique(np.concatenate([[0.0], off]))
    pieces, dwells = cycle_segments(traj, k, h_max, dtheta_max)
    bounds = np.unique(np.round(np.concatenate([pieces.ravel(), dwells.ravel(), O, [Tp]]), 6))
    bounds = bounds[(bounds >= 0) & (bounds <= Tp)]
    cap = 2.0 * float(tau[list(chan)].min())  # Van Loan's exp(+h/tau) block stays <= e^2
    long = np.nonzero(np.diff(bounds) > cap)[0]
    if len(long):
        extra = [np.linspace(bounds[i], bounds[i + 1], math.ceil((bounds[i + 1] - bounds[i])
                                                                 / cap) + 1)[1:-1]
                 for i in long]
        bounds = np.unique(np.concatenate([bounds] + extra))
    Phi_s, Q_s = _segment_maps(bounds, coupling_of, Fs, 1.0 / tau[list(chan)],
                               2.0 / tau[list(chan)])
    # compose the segments between consecutive output offsets (maps M_j: O_j -> O_{j+1})
    ends = np.searchsorted(bounds, np.append(O[1:], Tp))
    maps, i = [], 0
    for e in ends:
        Ph, Qm = np.eye(n), np.zeros((n, n))
        for s in range(i, e):
            Ph, Qm = Phi_s[s] @ Ph, Phi_s[s] @ Qm @ Phi_s[s].T + Q_s[s]
        maps.append((Ph, Qm))
        i = e
    # walk along the run
    order = np.argsort(t_out, kind="stable")
    jidx = np.searchsorted(O, off)
    P_out = np.empty((len(t_out), n, n))
    Pm = np.zeros((n, n))
    Pm[7:, 7:] = np.eye(r)
    keep = (np.empty((len(t_out), n, n)), np.empty((len(t_out), n, n))) if step_maps else None
    cur_n, cur_j = 0, 0
    for q in order:
        Ph_acc, Q_acc = np.eye(n), np.zeros((n, n))
        while (cur_n, cur_j) < (nper[q], jidx[q]):
            Ph, Qm = maps[cur_j]
            Pm = Ph @ Pm @ Ph.T + Qm
            if step_maps:
                Ph_acc, Q_acc = Ph @ Ph_acc, Ph @ Q_acc @ Ph.T + Qm
            cur_j += 1
            if cur_j == len(O):
                cur_n, cur_j = cur_n + 1, 0
        P_out[q] = Pm
        if step_maps:
            keep[0][q], keep[1][q] = Ph_acc, Q_acc
    return MarkovCovariance(t_out, chan, P_out, scale, Hs, keep)


def markov_indicator_var(resp: Responses, errors) -> np.ndarray:
    """Indicator variance from the Gauss-Markov bias instability of sensor errors.

    Cached on ``resp`` per (sigma, tau).

    Parameters
    ----------
    resp : rinslib.errormodel.Responses
    errors : rinslib.sensors.SensorErrors
        Only its Gauss-Markov terms are used.

    Returns
    -------
    numpy.ndarray
        (T, 7) variance (m^2, m^2/s^2, rad^2); zeros without Gauss-Markov terms.
    """
    sig, tau = require_errors(errors, "markov_indicator_var").markov()
    if not np.any(sig > 0):
        return np.zeros((len(resp.times), 7))
    cache = resp.__dict__.setdefault("_markov_var", {})
    key = (tuple(sig), tuple(tau))
    if key not in cache:
        if len(cache) > 4:
            cache.clear()
        cache[key] = markov_covariance(resp, sig, tau).var
    return cache[key]


def lab_indicator_var(resp: Responses, errors) -> np.ndarray:
    """Indicator variance of all laboratory terms: Gauss-Markov plus turn-on spread.

    Parameters
    ----------
    resp : rinslib.errormodel.Responses
    errors : rinslib.sensors.SensorErrors
        Only its laboratory terms are used.

    Returns
    -------
    numpy.ndarray
        (T, 7): :func:`markov_indicator_var` plus ``sum_k r_k^2 Y_k^2`` of
        :func:`repeat_sigma` (m^2, m^2/s^2, rad^2); zeros without laboratory terms.
    """
    e = require_errors(errors, "lab_indicator_var")
    var = markov_indicator_var(resp, e)
    if e.has_repeat:
        rs = repeat_sigma(e)
        var = var + resp.Y[:, :, list(BIAS_PARAMS)] ** 2 @ rs[list(BIAS_PARAMS)] ** 2
    return var
