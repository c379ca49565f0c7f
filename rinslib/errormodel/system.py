"""The static-base error-state system: ``F``, ``G``, ``H``, the modal decomposition and the
white-noise covariance (closed form and Van Loan's discrete form).

The equations, the layout of ``F`` and the conventions are given in :mod:`rinslib.errormodel`
(the public entry point, which re-exports every name of this module). SI units throughout:
states :data:`STATES`, input ``u = (dw^n (rad/s, 3), df^n_E, df^n_N (m/s^2))`` in the
navigation frame n (ENU), outputs the seven indicators of :data:`rinslib.units.INDICATORS`
(attitude in rad).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.linalg import expm

from ..earth import DEFAULT_SITE, WGS84, Earth, Site

__all__ = ["STATES", "system_matrix", "input_matrix", "output_matrix", "discretize",
           "van_loan", "ErrorModel", "input_noise_covariance", "noise_covariance",
           "noise_indicator_var"]

STATES = ("phi_E", "phi_N", "phi_U", "dv_E", "dv_N", "dL", "dlon")
"""The seven error states, SI: misalignment phi (rad, ENU), velocity error (m/s, E and N),
latitude and longitude error (rad)."""


# -- the system --------------------------------------------------------------------------------
def system_matrix(earth: Earth = WGS84, site: Site = DEFAULT_SITE) -> np.ndarray:
    """The constant 7x7 system matrix ``F`` of the static-base ENU error model.

    Derivation and layout in the module docstring (PSINS ``etm.m``; Groves 2nd ed. eqs.
    14.64-14.66, here in ENU, linearised about v = 0 with the vertical channel held).

    Parameters
    ----------
    earth : rinslib.earth.Earth
        Earth model (radii, normal gravity, Earth rate).
    site : rinslib.earth.Site
        Static site (latitude rad, longitude rad, height m).

    Returns
    -------
    numpy.ndarray
        ``F`` (7, 7), SI (1/s and the mixed units of :data:`STATES`), ``x_dot = F x + G u``.
    """
    L, h = site.lat, site.h
    rm, rn = earth.radii(L)
    rm, rn = float(rm) + h, float(rn) + h
    g = float(earth.gravity(L, h))
    wn, wu = earth.omega_ie * math.cos(L), earth.omega_ie * math.sin(L)
    F = np.zeros((7, 7))
    F[0, 1], F[0, 2], F[0, 4] = wu, -wn, -1.0 / rm
    F[1, 0], F[1, 3], F[1, 5] = -wu, 1.0 / rn, -wu
    F[2, 0], F[2, 3], F[2, 5] = wn, math.tan(L) / rn, wn
    F[3, 1], F[3, 4] = -g, 2 * wu
    F[4, 0], F[4, 3] = g, -2 * wu
    F[5, 4] = 1.0 / rm
    F[6, 3] = 1.0 / (rn * math.cos(L))
    return F


def input_matrix() -> np.ndarray:
    """The input matrix ``G`` (7x5) of ``x_dot = F x + G u``.

    Returns
    -------
    numpy.ndarray
        ``G`` (7, 5): the input ``u = (dw^n (3, rad/s), df^n_E, df^n_N (m/s^2))``, all in the
        navigation frame n (ENU), enters as ``-dw^n`` in phi and ``+df^n`` in dv.
    """
    G = np.zeros((7, 5))
    G[0:3, 0:3] = -np.eye(3)
    G[3:5, 3:5] = np.eye(2)
    return G


def output_matrix(earth: Earth = WGS84, site: Site = DEFAULT_SITE) -> np.ndarray:
    """The output matrix ``H`` (7x7) from the states to the seven indicators.

    Parameters
    ----------
    earth : rinslib.earth.Earth
        Earth model (radii, normal gravity, Earth rate).
    site : rinslib.earth.Site
        Static site (latitude rad, longitude rad, height m).

    Returns
    -------
    numpy.ndarray
        ``H`` (7, 7): latitude and longitude error as north and east distances (m,
        ``(R_M + h) dL`` and ``(R_N + h) cos L dlon``), east and north velocity error (m/s),
        roll, pitch, yaw error (rad; ``-phi_N, -phi_E, -phi_U`` on the level north-heading
        base), in the order of :data:`rinslib.units.INDICATORS`.
    """
    rm, rn = earth.radii(site.lat)
    H = np.zeros((7, 7))
    H[0, 5] = float(rm) + site.h
    H[1, 6] = (float(rn) + site.h) * math.cos(site.lat)
    H[2, 3] = H[3, 4] = 1.0
    H[4, 1] = H[5, 0] = H[6, 2] = -1.0  # roll = -phi_N, pitch = -phi_E, yaw = -phi_U
    return H


def discretize(F: np.ndarray, G: np.ndarray, h: float):
    """One step of ``x_dot = F x + G u`` with the input held constant.

    Parameters
    ----------
    F : numpy.ndarray
        System matrix (n, n), 1/s.
    G : numpy.ndarray
        Input matrix (n, m).
    h : float
        Step (s).

    Returns
    -------
    Phi, Gamma : numpy.ndarray
        ``Phi = exp(F h)`` (n, n) and ``Gamma = int_0^h exp(F s) ds G`` (n, m, s), from the
        matrix exponential of the augmented matrix ``[[F, G], [0, 0]] h``.
    """
    n, m = G.shape
    A = np.zeros((n + m, n + m))
    A[:n, :n], A[:n, n:] = F, G
    E = expm(A * h)
    return E[:n, :n], E[:n, n:]


def van_loan(F: np.ndarray, Qc: np.ndarray, h: float):
    """Van Loan's method (Van Loan 1978) for the discrete process noise.

    Parameters
    ----------
    F : numpy.ndarray
        System matrix (n, n), 1/s.
    Qc : numpy.ndarray
        Continuous noise covariance in state space (n, n), units^2/s.
    h : float
        Step (s).

    Returns
    -------
    Phi, Q_d : numpy.ndarray
        ``Phi = exp(F h)`` and ``Q_d = int_0^h exp(F s) Qc exp(F^T s) ds`` (n, n), units^2.
    """
    n = F.shape[0]
    A = np.zeros((2 * n, 2 * n))
    A[:n, :n], A[:n, n:], A[n:, n:] = -F, Qc, F.T
    E = expm(A * h)
    Phi = E[n:, n:].T
    return Phi, Phi @ E[:n, n:]


@dataclass(frozen=True)
class ErrorModel:
    """The error model at a site: ``F``, ``G``, ``H`` and the modal decomposition.

    ``F = V diag(lam) V^-1``; the decomposition is taken on ``D^-1 F D`` with the
    velocity states scaled by ``sqrt(R g)`` (balancing), which keeps ``V`` well conditioned.

    Parameters
    ----------
    earth : rinslib.earth.Earth
        Earth model (default WGS-84).
    site : rinslib.earth.Site
        Static site (default :data:`rinslib.earth.DEFAULT_SITE`).

    Attributes
    ----------
    F, G, H : numpy.ndarray
        :func:`system_matrix`, :func:`input_matrix`, :func:`output_matrix`.
    gravity : float
        Normal gravity at the site (m/s^2).
    omega_ie_n : numpy.ndarray
        Earth rate in n (ENU), rad/s, shape (3,).
    modal : tuple
        ``(lam, V, Vinv)``: eigenvalues (1/s, complex, ordered by imaginary then real part)
        and the eigenvector matrix and its inverse.
    """

    earth: Earth = WGS84
    site: Site = DEFAULT_SITE

    @cached_property
    def F(self) -> np.ndarray:
        """The system matrix ``F`` (7, 7), :func:`system_matrix`.

        Returns
        -------
        numpy.ndarray
        """
        return system_matrix(self.earth, self.site)

    @cached_property
    def G(self) -> np.ndarray:
        """The input matrix ``G`` (7, 5), :func:`input_matrix`.

        Returns
        -------
        numpy.ndarray
        """
        return input_matrix()

    @cached_property
    def H(self) -> np.ndarray:
        """The output matrix ``H`` (7, 7), :func:`output_matrix`.

        Returns
        -------
        numpy.ndarray
        """
        return output_matrix(self.earth, self.site)

    @cached_property
    def gravity(self) -> float:
        """Normal gravity at the site.

        Returns
        -------
        float
            ``g(L, h)`` (m/s^2).
        """
        return float(self.earth.gravity(self.site.lat, self.site.h))

    @cached_property
    def omega_ie_n(self) -> np.ndarray:
        """The Earth rate in the navigation frame.

        Returns
        -------
        numpy.ndarray
            ``(0, w_ie cos L, w_ie sin L)`` in ENU (rad/s).
        """
        return np.asarray(self.earth.omega_ie_n(self.site.lat), dtype=float)

    @cached_property
    def modal(self):
        """The modal decomposition of ``F``.

        Returns
        -------
        lam, V, Vinv : numpy.ndarray
            Eigenvalues (7,) (1/s, complex), eigenvectors (7, 7) and inverse, with
            ``F = V diag(lam) Vinv``.
        """
        s = math.sqrt(float(self.earth.radii(self.site.lat)[0]) * self.gravity)
        d = np.array([1, 1, 1, s, s, 1, 1.0])
        Fs = self.F * d[None, :] / d[:, None]
        lam, Vs = np.linalg.eig(Fs)
        order = np.lexsort((lam.real, lam.imag))
        lam, Vs = lam[order], Vs[:, order]
        V = Vs * d[:, None]
        Vinv = np.linalg.inv(Vs) / d[None, :]
        return lam, V, Vinv

    def periods(self) -> np.ndarray:
        """Oscillation periods of the modes with a positive frequency.

        Returns
        -------
        numpy.ndarray
            Periods (s), ascending: the two Schuler modes split by the Foucault coupling (about
            81.7 and 87.3 min at 34.8 deg N), then the Earth-rate mode (one sidereal day).
        """
        lam = self.modal[0]
        w = np.sort(lam.imag[lam.imag > 1e-12])
        return 2 * np.pi / w[::-1]


# -- noise --------------------------------------------------------------------------------------
def input_noise_covariance(arw: float, vrw: float) -> np.ndarray:
    """Continuous covariance of the white input noise ``u`` (5x5).

    Parameters
    ----------
    arw : float
        Angle random walk (rad/sqrt(s)), the same on the three gyros.
    vrw : float
        Velocity random walk (m/s/sqrt(s)), the same on the accelerometers.

    Returns
    -------
    numpy.ndarray
        ``diag(arw^2 (x3), vrw^2 (x2))`` (rad^2/s, m^2/s^3). Isotropic, hence unchanged by
        ``C_p^n``.

    Raises
    ------
    ValueError
        If the squares overflow (absurd noise densities).
    """
    try:
        with np.errstate(all="ignore"):
            q = [arw ** 2] * 3 + [vrw ** 2] * 2
    except OverflowError:
        q = [math.inf]
    if not np.all(np.isfinite(q)):
        raise ValueError(f"noise densities too large (their squares overflow): arw = {arw!r} "
                         f"rad/sqrt(s), vrw = {vrw!r} m/s/sqrt(s)")
    return np.diag(q)


def noise_covariance(model: ErrorModel, times, arw: float, vrw: float) -> np.ndarray:
    """State covariance of the white-noise response, zero at t = 0.

    Closed form in modal coordinates: ``P(t) = V M(t) V^H`` with
    ``M_ab = (W Q W^H)_ab int_0^t exp((lam_a + conj lam_b) s) ds``. Isotropic noise is not
    modulated by the rotation, so this holds for every scheme.

    Parameters
    ----------
    model : ErrorModel
    times : array_like
        Times (s).
    arw, vrw : float
        Noise densities (rad/sqrt(s), m/s/sqrt(s)).

    Returns
    -------
    numpy.ndarray
        ``P`` (T, 7, 7), SI state units squared.
    """
    lam, V, Vinv = model.modal
    W = Vinv @ model.G
    Wq = W @ input_noise_covariance(arw, vrw) @ W.conj().T
    mu = lam[:, None] + lam.conj()[None, :]
    t = np.asarray(times, dtype=float)[:, None, None]
    z = mu[None] * t
    small = np.abs(z) < 1e-8
    zs = np.where(small, 1.0, z)
    phi1 = np.where(small, 1.0 + z / 2, np.expm1(zs) / zs)
    M = Wq[None] * t * phi1
    return np.matmul(np.matmul(V, M), V.conj().T).real


def noise_indicator_var(model: ErrorModel, times, arw: float, vrw: float) -> np.ndarray:
    """Variance of the indicators from the white noise alone.

    Parameters
    ----------
    model : ErrorModel
    times : array_like
        Times (s).
    arw, vrw : float
        Noise densities (rad/sqrt(s), m/s/sqrt(s)).

    Returns
    -------
    numpy.ndarray
        ``diag(H P(t) H^T)`` (T, 7) of :func:`noise_covariance`: m^2, m^2/s^2, rad^2.
    """
    P = noise_covariance(model, times, arw, vrw)
    return np.einsum("is,tsr,ir->ti", model.H, P, model.H, optimize=True)
