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
linear in the 24 parameters (:data:`PARAMS`), so each one's *unit response* is computed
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

The analyses built on this model (one-call statistics, timing sweeps, rankings, the check
against the nonlinear simulation, cycle residuals) are in :mod:`rinslib.studies`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.linalg import expm
from scipy.special import erf

from .earth import DEFAULT_SITE, WGS84, Earth, Site
from .quadrature import gauss_nodes
from .schemes import Scheme
from .sensors import MISALIGNMENT_INDEX, MISALIGNMENT_ORDER
from .turntable import Trajectory, Turntable, move_corners

__all__ = [
    "STATES", "PARAMS", "PARAM_GROUPS", "ErrorModel",
    "system_matrix", "input_matrix", "output_matrix", "discretize", "van_loan",
    "unit_forcing", "forcing_period_cycles", "cycle_segments", "unit_responses",
    "propagate_reference", "Responses", "input_noise_covariance", "noise_covariance",
    "noise_indicator_var", "parameter_vector", "noise_levels", "statistics", "Statistics",
    "expected_abs", "table6_expected", "budget", "sampled_indicators",
]

STATES = ("phi_E", "phi_N", "phi_U", "dv_E", "dv_N", "dL", "dlon")
"""The seven error states, SI: misalignment phi (rad, ENU), velocity error (m/s, E and N),
latitude and longitude error (rad)."""
PARAMS = tuple(
    [f"{s}_{kind}_{a}" for s in ("gyro",) for kind in ("bias", "sf") for a in "xyz"]
    + [f"gyro_mis_{m}" for m in MISALIGNMENT_ORDER]
    + [f"accel_{kind}_{a}" for kind in ("bias", "sf") for a in "xyz"]
    + [f"accel_mis_{m}" for m in MISALIGNMENT_ORDER])
"""The 24 constant sensor-error parameters, SI: gyro bias (rad/s), scale factor (-),
installation (rad), the same for the accelerometers (bias in m/s^2)."""
PARAM_GROUPS = {"gyro bias": slice(0, 3), "gyro scale factor": slice(3, 6),
                "gyro installation": slice(6, 12), "accel bias": slice(12, 15),
                "accel scale factor": slice(15, 18), "accel installation": slice(18, 24)}
"""The six groups of :data:`PARAMS` (name -> slice of the 24-vector)."""


def _require_scheme(scheme) -> Scheme:
    """``scheme`` itself if it is a :class:`~rinslib.schemes.Scheme`, else a TypeError
    (names are resolved at the edges: :func:`rinslib.catalogue.resolve_scheme`)."""
    if not isinstance(scheme, Scheme):
        raise TypeError(f"scheme must be a rinslib.schemes.Scheme, got {type(scheme).__name__} "
                        "(resolve names with rinslib.catalogue.resolve_scheme)")
    return scheme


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

    Parameters
    ----------
    None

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

        Parameters
        ----------
        None

        Returns
        -------
        numpy.ndarray
            Periods (s), ascending: the two Schuler modes split by the Foucault coupling (about
            81.7 and 87.3 min at 34.8 deg N), then the Earth-rate mode (one sidereal day).
        """
        lam = self.modal[0]
        w = np.sort(lam.imag[lam.imag > 1e-12])
        return 2 * np.pi / w[::-1]


# -- forcing along the turntable trajectory --------------------------------------------------
def unit_forcing(traj: Trajectory, model: ErrorModel, t) -> np.ndarray:
    """The input ``u`` of every unit sensor-error parameter along the trajectory.

    ``u = (C_p^n dw^p, (C_p^n df^p)_E, (C_p^n df^p)_N)`` for a unit value of each of
    :data:`PARAMS` (SI), with the true rate ``w_ip^p = C_n^p w_ie^n + w_bp^p`` and specific
    force ``f^p = C_n^p (0, 0, g)`` (static level base, ``C_b^n = I``, ``C_p^n = C_p^b``).

    Parameters
    ----------
    traj : rinslib.turntable.Trajectory
        The turntable trajectory (``C_p^b(t)``, ``w_bp^p(t)``).
    model : ErrorModel
        Site, gravity and Earth rate.
    t : array_like
        Times (s, >= 0).

    Returns
    -------
    numpy.ndarray
        ``U`` (len(t), 5, 24): rows ``(gyro E, N, U (rad/s), accel E, N (m/s^2))`` in n,
        per unit SI parameter.
    """
    t = np.asarray(t, dtype=float).ravel()
    C = traj.dcm(t)                                         # C_p^n = C_p^b (b = n)
    w = np.einsum("qji,j->qi", C, model.omega_ie_n) + traj.omega_p(t)
    f = C[:, 2, :] * model.gravity                          # C_n^p (0, 0, g)
    U = np.zeros((t.size, 5, 24))
    for base, vec, rows in ((0, w, slice(0, 3)), (12, f, slice(3, 5))):
        Cr = C[:, 0:3, :] if base == 0 else C[:, 0:2, :]               # n rows E,N(,U)
        U[:, rows, base:base + 3] = Cr                                    # bias
        U[:, rows, base + 3:base + 6] = Cr * vec[:, None, :]              # scale factor
        for k, (i, j) in enumerate(MISALIGNMENT_INDEX):                            # installation
            U[:, rows, base + 6 + k] = Cr[:, :, i] * vec[:, j, None]
    return U


def forcing_period_cycles(traj: Trajectory, max_cycles: int = 360) -> int:
    """Number of scheme cycles in one period of the forcing.

    Parameters
    ----------
    traj : rinslib.turntable.Trajectory
        The turntable trajectory of the scheme.
    max_cycles : int
        Largest number of cycles tried.

    Returns
    -------
    int
        :meth:`rinslib.turntable.Trajectory.period_cycles`: the smallest ``k`` for which
        ``k`` cycles bring both gimbal angles back modulo 2 pi, so that ``C_p^n(t)`` and the
        forcing repeat with period ``k * cycle_time`` (s).

    Raises
    ------
    ValueError
        If the scheme does not close within ``max_cycles`` cycles (the forcing is then not
        periodic).
    """
    k = traj.period_cycles(max_cycles)
    if k is None:
        raise ValueError("the scheme's cycle does not return the gimbal to its start "
                         f"orientation within {max_cycles} cycles; the forcing is not periodic")
    return k


@dataclass
class _Cycle:
    """Modal input integrals over one period of the forcing."""

    period: float
    starts: np.ndarray        # (S,) segment starts
    kind: np.ndarray          # (S,) 0 = move piece, 1 = dwell
    Icum: np.ndarray          # (S+1, 7, P) cumulative integral at segment starts (+ end)
    dwell_B: np.ndarray       # (S, 7, P) modal forcing of dwell segments (0 for pieces)
    ends: np.ndarray


def cycle_segments(traj: Trajectory, k: int, h_max: float = 2.0, dtheta_max: float = 0.2):
    """The integration segments of ``k`` consecutive cycles of a trajectory.

    Each move is split at the corners of its rate profile (:func:`rinslib.turntable.
    move_corners`: end of the acceleration, start of the deceleration), where the forcing's
    derivative jumps, and into pieces of at most ``h_max`` seconds and ``dtheta_max``
    radians of travel (smooth within a piece: Gauss-Legendre quadrature is accurate there);
    each dwell with a positive duration is one segment (constant forcing).

    Parameters
    ----------
    traj : rinslib.turntable.Trajectory
        The turntable trajectory.
    k : int
        Number of cycles from t = 0.
    h_max : float
        Longest move piece (s).
    dtheta_max : float
        Largest angle travelled in one move piece (rad).

    Returns
    -------
    pieces, dwells : numpy.ndarray
        ``(Np, 2)`` and ``(Nd, 2)`` start and end times (s) of the move pieces and of the
        dwells.
    """
    tt = traj.turntable
    pieces, dwells = [], []
    for c in range(k):
        off = c * traj.cycle_time
        for m in range(traj.path.positions):
            t0 = off + traj.move_start[m]
            T = traj.move_time[m]
            peak, t1, _ = move_corners(traj.path.delta[m], tt.rate, tt.accel)
            br = np.unique(np.clip([0.0, t1, T - t1, T], 0.0, T))
            for a, b in zip(br[:-1], br[1:]):
                L = b - a
                if L <= 0:
                    continue
                n = max(1, math.ceil(L / h_max), math.ceil(peak * L / dtheta_max))
                e = np.linspace(a, b, n + 1)
                pieces.extend(zip(t0 + e[:-1], t0 + e[1:]))
            if traj.dwell[m] > 0:
                dwells.append((t0 + T, t0 + T + traj.dwell[m]))
    return np.array(pieces).reshape(-1, 2), np.array(dwells).reshape(-1, 2)


def _int_exp(lam, a, b):
    """``int_a^b exp(-lam s) ds`` for modes ``lam`` (7,) and intervals (S,) -> (S, 7)."""
    a = np.asarray(a)[:, None]
    L = (np.asarray(b) - np.asarray(a)[:, 0])[:, None]
    z = -lam[None, :] * L
    small = np.abs(z) < 1e-8
    zs = np.where(small, 1.0, z)
    phi1 = np.where(small, 1.0 + z / 2, np.expm1(zs) / zs)
    return np.exp(-lam[None, :] * a) * L * phi1


def _build_cycle(traj, model, pvec=None, nodes=8, h_max=2.0, dtheta_max=0.2) -> _Cycle:
    lam, _, Vinv = model.modal
    W = Vinv @ model.G                                                  # (7, 5)
    k = forcing_period_cycles(traj)
    period = k * traj.cycle_time
    pieces, dwells = cycle_segments(traj, k, h_max, dtheta_max)
    s, w = gauss_nodes(nodes)

    def modal_forcing(times):
        U = unit_forcing(traj, model, times)
        if pvec is not None:
            U = U @ pvec
        return np.moveaxis(np.tensordot(W, U, axes=(1, 1)), 0, 1)

    P = 24 if pvec is None else pvec.shape[-1]
    # move pieces: Gauss-Legendre
    L = pieces[:, 1] - pieces[:, 0]
    tq = pieces[:, :1] + L[:, None] * s[None, :]                        # (Np, q)
    B = modal_forcing(tq.ravel()).reshape(tq.shape + (7, P))
    ex = np.exp(-lam[None, None, :] * tq[..., None]) * (L[:, None] * w[None, :])[..., None]
    piece_int = np.einsum("pqm,pqm...->pm...", ex, B)
    # dwells: constant forcing, analytic
    Bd = modal_forcing(dwells.mean(axis=1)) if len(dwells) else np.zeros((0, 7, P))
    dwell_int = _int_exp(lam, dwells[:, 0], dwells[:, 1])[..., None] * Bd
    starts = np.concatenate([pieces[:, 0], dwells[:, 0]])
    ends = np.concatenate([pieces[:, 1], dwells[:, 1]])
    kind = np.concatenate([np.zeros(len(pieces), int), np.ones(len(dwells), int)])
    ints = np.concatenate([piece_int, dwell_int])
    dB = np.concatenate([np.zeros((len(pieces), 7, P), complex), Bd.astype(complex)])
    o = np.argsort(starts, kind="stable")
    starts, ends, kind, ints, dB = starts[o], ends[o], kind[o], ints[o], dB[o]
    Icum = np.concatenate([np.zeros((1, 7, P), complex), np.cumsum(ints, axis=0)])
    cyc = _Cycle(period, starts, kind, Icum, dB, ends)
    cyc.traj, cyc.model, cyc.pvec, cyc.nodes = traj, model, pvec, (s, w)
    cyc.modal_forcing = modal_forcing
    return cyc


def _partial(cyc: _Cycle, tau: np.ndarray) -> np.ndarray:
    """``int_0^tau exp(-lam s) W u(s) ds`` for tau in [0, period], shape (len, 7, P)."""
    lam = cyc.model.modal[0]
    j = np.clip(np.searchsorted(cyc.starts, tau, side="right") - 1, 0, len(cyc.starts) - 1)
    out = cyc.Icum[j].copy()
    a = cyc.starts[j]
    tau_c = np.minimum(tau, cyc.ends[j])
    dw = cyc.kind[j] == 1
    if dw.any():
        out[dw] += _int_exp(lam, a[dw], tau_c[dw])[..., None] * cyc.dwell_B[j[dw]]
    mv = (~dw) & (tau_c > a)
    if mv.any():
        s, w = cyc.nodes
        L = tau_c[mv] - a[mv]
        tq = a[mv][:, None] + L[:, None] * s[None, :]
        B = cyc.modal_forcing(tq.ravel()).reshape(tq.shape + out.shape[1:])
        ex = np.exp(-lam[None, None, :] * tq[..., None]) * (L[:, None] * w[None, :])[..., None]
        out[mv] += np.einsum("pqm,pqm...->pm...", ex, B)
    # tau beyond the last segment end (cannot happen for a closed cycle) keeps Icum
    full = tau >= cyc.period
    out[full] = cyc.Icum[-1]
    return out


@dataclass
class Responses:
    """Unit responses of a scheme to the 24 constant sensor-error parameters.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
    turntable : rinslib.turntable.Turntable
    model : ErrorModel
    times : numpy.ndarray
        Output times (s).
    X : numpy.ndarray or None
        States ``X[t, state, parameter]`` (SI state units per SI parameter unit; order
        :data:`STATES`), or ``None`` when only the indicators were kept.
    period : float
        Period of the forcing (s): a whole number of cycles.

    Attributes
    ----------
    Y : numpy.ndarray
        Indicators ``Y[t, indicator, parameter]`` (m, m/s, rad per SI parameter unit).
    """

    scheme: Scheme
    turntable: Turntable
    model: ErrorModel
    times: np.ndarray
    X: np.ndarray
    period: float

    @cached_property
    def Y(self) -> np.ndarray:
        """The indicators ``Y = H X`` per unit parameter.

        Returns
        -------
        numpy.ndarray
            ``(T, 7, P)``, m, m/s, rad per SI parameter unit.
        """
        return np.moveaxis(np.tensordot(self.model.H, self.X, axes=(1, 1)), 0, 1)

    def response(self, pvec) -> np.ndarray:
        """Indicators for given parameter values (superposition of the unit responses).

        Parameters
        ----------
        pvec : array_like
            One parameter vector (P,) or several (K, P), SI (:data:`PARAMS`).

        Returns
        -------
        numpy.ndarray
            ``(T, 7)`` or ``(K, T, 7)``: m, m, m/s, m/s, rad, rad, rad.
        """
        p = np.asarray(pvec, dtype=float)
        if p.shape[-1] != self.X.shape[-1]:
            raise ValueError(f"parameter vector must have {self.X.shape[-1]} entries, got "
                             f"{p.shape[-1]}")
        return np.moveaxis(self.Y @ p.T, -1, 0) if p.ndim > 1 else self.Y @ p


def _times(hours: float, period_hint: float, dt: float):
    if not (isinstance(hours, (int, float)) and math.isfinite(hours) and hours > 0):
        raise ValueError(f"hours must be a positive number, got {hours!r}")
    if not (math.isfinite(dt) and dt > 0):
        raise ValueError(f"output step must be positive, got {dt!r}")
    n = max(1, round(period_hint / dt))
    step = period_hint / n  # a whole number of output steps per cycle
    return np.arange(0.0, hours * 3600.0 * (1 + 1e-12), step)


def unit_responses(scheme: Scheme, turntable: Turntable | None = None, hours: float = 24.0,
                   model: ErrorModel | None = None, dt: float = 10.0, times=None,
                   pvec=None, nodes: int = 8, keep_states: bool = True) -> Responses:
    """Exact responses of the error states to every unit sensor-error parameter.

    Modal coordinates, the forcing integrated over one period along the turntable profile
    and a geometric sum over the periods (module docstring). Zero initial errors.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The rotation scheme (a Scheme object; resolve names with
        :func:`rinslib.catalogue.resolve_scheme` first).
    turntable : rinslib.turntable.Turntable, optional
        Rate (rad/s), acceleration (rad/s^2), dwell (s); default :class:`Turntable`.
    hours : float
        Duration (h) of the default time grid.
    model : ErrorModel, optional
    dt : float
        Output step (s) of the default grid, adjusted so that it divides the cycle.
    times : array_like, optional
        Output times (s) instead of the default grid.
    pvec : array_like, optional
        ``(24, P)``: combine the parameters into P columns first (faster when only a few
        error vectors are needed).
    nodes : int
        Gauss-Legendre nodes per move piece.
    keep_states : bool
        ``False`` computes the indicators ``Y`` only (``X`` is then ``None``).

    Returns
    -------
    Responses
        ``X`` (T, 7, P) and ``Y`` (T, 7, P) with P = 24 (or the columns of ``pvec``), SI.
    """
    turntable = turntable or Turntable()
    model = model or ErrorModel()
    traj = Trajectory(_require_scheme(scheme), turntable)
    if pvec is not None:
        pvec = np.asarray(pvec, dtype=float).reshape(24, -1)
    cyc = _build_cycle(traj, model, pvec, nodes=nodes)
    if times is None:
        times = _times(hours, traj.cycle_time, dt)
    times = np.asarray(times, dtype=float)
    if times.ndim != 1 or np.any(times < 0) or not np.all(np.isfinite(times)):
        raise ValueError("times must be a 1-D array of finite values >= 0 s")
    lam, V, _ = model.modal
    Tc = cyc.period
    n = np.floor(times / Tc).astype(int)
    tau = times - n * Tc
    ut, inv = np.unique(np.round(tau, 9), return_inverse=True)
    Itau = _partial(cyc, ut)                                            # (U, 7, P)
    r = np.exp(-lam * Tc)
    powers = np.vstack([np.ones(7), np.cumprod(np.tile(r, (n.max() + 1, 1)), axis=0)])
    S = np.vstack([np.zeros(7), np.cumsum(powers[:-1], axis=0)])        # S_n = sum_{m<n} r^m
    # z(t) = exp(lam t) S_n I_cycle + exp(lam tau) I(tau); map to states with V, to
    # indicators with H V. First term: one matmul over modes; second: per distinct tau.
    a = np.exp(lam[None, :] * times[:, None]) * S[n]                   # (T, 7)
    zt = np.exp(lam[None, :] * ut[:, None])[..., None] * Itau            # (U, 7, P)
    Ic = cyc.Icum[-1]
    P = Ic.shape[-1]

    def states(M):
        G = (M[:, :, None] * Ic[None, :, :]).transpose(1, 0, 2).reshape(7, -1)
        first = (a @ G).real.reshape(len(times), M.shape[0], P)
        second = np.einsum("sm,ump->usp", M, zt, optimize=True).real
        return first + second[inv]

    X = states(V) if keep_states else None
    resp = Responses(scheme, turntable, model, times, X, Tc)
    resp.__dict__["Y"] = states(model.H @ V)
    return resp


def propagate_reference(scheme: Scheme, turntable: Turntable | None = None,
                        hours: float = 1.0, model: ErrorModel | None = None, step: float = 1.0,
                        pvec=None, nodes: int = 8):
    """Independent step-by-step propagation (the check of :func:`unit_responses`).

    ``x_{k+1} = Phi x_k + sum_q w_q h exp(F h (1 - s_q)) G u(t_k + s_q h)`` with
    ``Phi = expm(F h)`` and Gauss-Legendre nodes ``s_q`` within each step.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
    turntable : rinslib.turntable.Turntable, optional
    hours : float
        Duration (h).
    model : ErrorModel, optional
    step : float
        Step h (s).
    pvec : array_like, optional
        ``(24, P)`` parameter combinations (default the 24 unit parameters).
    nodes : int
        Gauss-Legendre nodes per step.

    Returns
    -------
    times, X : numpy.ndarray
        Times (T,) (s) and states (T, 7, P), SI.
    """
    turntable = turntable or Turntable()
    model = model or ErrorModel()
    traj = Trajectory(_require_scheme(scheme), turntable)
    s, w = gauss_nodes(nodes)
    Phi = expm(model.F * step)
    E = np.stack([expm(model.F * step * (1 - sq)) @ model.G * (wq * step)
                  for sq, wq in zip(s, w)])                               # (q, 7, 5)
    nstep = int(round(hours * 3600 / step))
    tk = np.arange(nstep)[:, None] * step + s[None, :] * step
    U = unit_forcing(traj, model, tk.ravel())
    if pvec is not None:
        U = U @ np.asarray(pvec, dtype=float).reshape(24, -1)
    U = U.reshape(nstep, len(s), 5, -1)
    inc = np.einsum("qij,kqj...->ki...", E, U)
    X = np.zeros((nstep + 1, 7, U.shape[-1]))
    for k in range(nstep):
        X[k + 1] = Phi @ X[k] + inc[k]
    return np.arange(nstep + 1) * step, X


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
    """
    return np.diag([arw ** 2] * 3 + [vrw ** 2] * 2)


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


# -- sensor errors and statistics ---------------------------------------------------------------
def parameter_vector(errors) -> np.ndarray:
    """The 24 SI parameters of :data:`PARAMS` from sensor errors.

    Parameters
    ----------
    errors : rinslib.sensors.SensorErrors
        Or any object with the same SI attributes (``gyro_bias`` rad/s, ``gyro_sf`` -,
        ``gyro_misalignment`` rad in :data:`rinslib.sensors.MISALIGNMENT_ORDER`, the same
        for the accelerometers with the bias in m/s^2), in the IMU frame p.

    Returns
    -------
    numpy.ndarray
        (24,), SI.
    """
    parts = []
    for kind in ("gyro", "accel"):
        for attr, n in (("bias", 3), ("sf", 3), ("misalignment", 6)):
            v = np.asarray(getattr(errors, f"{kind}_{attr}"), dtype=float).ravel()
            if v.size != n:
                raise ValueError(f"{kind}_{attr} must have {n} entries, got {v.size}")
            parts.append(v)
    p = np.concatenate(parts)
    if not np.all(np.isfinite(p)):
        raise ValueError("sensor errors must be finite")
    return p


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
               sigma=None) -> Statistics:
    """Mean and variance of the indicators for the simulation's Monte Carlo cases.

    Case ``"a"``: the constant errors are fixed at ``pvec`` and the noise is drawn per run:
    ``mean = Y pvec``, ``var = diag(H P_noise H^T)``. Case ``"b"``: the constant errors are
    drawn per run, independently, with mean ``pvec`` (pass zeros for zero-mean draws) and
    standard deviations ``sigma``, plus noise: ``var += sum_k sigma_k^2 Y_k^2``.

    Parameters
    ----------
    resp : Responses
    pvec : array_like
        (24,) constant errors (case a) or their means (case b), SI.
    arw, vrw : float
        Noise densities (rad/sqrt(s), m/s/sqrt(s)).
    case : str
        ``"a"`` or ``"b"`` (:data:`rinslib.units.MC_CASES`).
    sigma : array_like, optional
        (24,) standard deviations of case b, SI, >= 0.

    Returns
    -------
    Statistics
        Mean and variance (T, 7), SI.
    """
    if case not in ("a", "b"):
        raise ValueError(f"case must be 'a' or 'b', got {case!r}")
    mean = resp.response(pvec)
    var = noise_indicator_var(resp.model, resp.times, arw, vrw)
    if case == "b":
        if sigma is None:
            raise ValueError("case 'b' needs the standard deviations sigma (24 values)")
        sig = np.asarray(sigma, dtype=float)
        if sig.shape != (24,) or np.any(sig < 0):
            raise ValueError("sigma must be 24 values >= 0")
        var = var + resp.Y ** 2 @ sig ** 2
    return Statistics(resp.times, mean, np.maximum(var, 0.0), case)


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


def budget(resp: Responses, pvec, arw: float = 0.0, vrw: float = 0.0) -> dict:
    """Error budget of every indicator over the sensor-error terms.

    Each constant term k is taken as an independent zero-mean error with standard deviation
    ``|pvec_k|``; the noise terms with their levels. Then the expected mean square over the
    run, ``E[mean_t y_i^2] = sum_k pvec_k^2 mean_t Y_ik^2 + mean_t var_noise_i``, splits
    exactly into the terms' shares (no cross terms).

    Parameters
    ----------
    resp : Responses
    pvec : array_like
        (24,) the terms' standard deviations, SI.
    arw, vrw : float
        Noise densities (rad/sqrt(s), m/s/sqrt(s)).

    Returns
    -------
    dict
        ``terms`` (26 names: the 24 :data:`PARAMS`, ``arw``, ``vrw``), ``share`` (26, 7)
        summing to 1 per indicator, ``alone_max`` (26, 7): max_t |y_i| with that term alone
        at its value (the RMS curve's maximum for the noise terms), ``rms_total`` (7,); SI.
    """
    p = np.asarray(pvec, dtype=float)
    Y = resp.Y * p[None, None, :]                                       # (T, 7, 24)
    ms = (Y ** 2).mean(axis=0).T                                        # (24, 7)
    alone = np.abs(Y).max(axis=0).T
    extra_ms, extra_max = [], []
    for a, v in ((arw, 0.0), (0.0, vrw)):
        var = noise_indicator_var(resp.model, resp.times, a, v)
        extra_ms.append(var.mean(axis=0))
        extra_max.append(np.sqrt(var.max(axis=0)))
    ms = np.vstack([ms, extra_ms])
    total = ms.sum(axis=0)
    share = ms / np.where(total > 0, total, 1.0)
    return {"terms": list(PARAMS) + ["arw", "vrw"], "share": share,
            "alone_max": np.vstack([alone, extra_max]), "rms_total": np.sqrt(total)}


def sampled_indicators(resp: Responses, pvec, arw: float = 0.0, vrw: float = 0.0,
                       case: str = "a", sigma=None, runs: int = 2000, seed: int = 0,
                       chunk: int = 2000) -> dict:
    """Sampled Table-6 indicators of the *linear* model.

    ``E[max_t |y|]`` has no closed form, but runs of the linear model cost almost nothing.
    The constant errors enter exactly through the unit responses (case a: fixed ``pvec``;
    case b: ``pvec + sigma * N(0, 1)``), the noise through the exact discrete process
    ``x_{k+1} = Phi x_k + w_k``, ``w_k ~ N(0, Q_d)`` (:func:`van_loan`) on the responses'
    uniform time grid.

    Parameters
    ----------
    resp : Responses
        On a uniform time grid starting at 0.
    pvec : array_like
        (24,) constant errors or their means, SI.
    arw, vrw : float
        Noise densities (rad/sqrt(s), m/s/sqrt(s)).
    case : str
        ``"a"`` or ``"b"``.
    sigma : array_like, optional
        (24,) standard deviations of case b, SI.
    runs, seed, chunk : int
        Number of runs (>= 2), seed of ``numpy.random.default_rng``, runs per batch.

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
            raise ValueError("case 'b' needs sigma (24 values)")
        sig = np.asarray(sigma, dtype=float)
    m = resp.model
    Phi, Qd = van_loan(m.F, m.G @ input_noise_covariance(arw, vrw) @ m.G.T, h)
    w, v = np.linalg.eigh(Qd)
    Lq = v * np.sqrt(np.clip(w, 0.0, None))                             # Qd = Lq Lq^T
    rng = np.random.default_rng(seed)
    Y = resp.Y                                                          # (T, 7, 24)
    HT = m.H.T
    noisy = arw > 0 or vrw > 0
    maxima = []
    for start in range(0, runs, chunk):
        n = min(chunk, runs - start)
        draws = np.broadcast_to(p, (n, 24)) if case == "a" else p + sig * rng.standard_normal((n, 24))
        x = np.zeros((n, 7))
        mx = np.abs(draws @ Y[0].T)
        for k in range(1, len(t)):                                      # running maximum
            y = draws @ Y[k].T
            if noisy:
                x = x @ Phi.T + rng.standard_normal((n, 7)) @ Lq.T
                y += x @ HT
            np.maximum(mx, np.abs(y), out=mx)
        maxima.append(mx)
    mx = np.concatenate(maxima)
    return {"max_mean": mx.mean(axis=0), "max_std": mx.std(axis=0, ddof=1), "runs": runs}
