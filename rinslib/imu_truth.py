"""IMU truth on a static, level base (heading north) with the IMU on the turntable.

Frames (the conventions chapter, book/conventions.md, "Frames, letters and readings"): n = ENU at the site, b = right-forward-up carrier with
``C_b^n = I`` (static, level, heading north), p = IMU frame, ``C_p^b = Rz(alpha) Ry(beta)``
from :class:`rinslib.turntable.Trajectory`. The IMU sits at the centre of rotation (no lever
arm; stated assumption). The true inputs in p::

    omega_ip^p(t) = C_b^p(t) omega_ie^n + omega_bp^p(t)          (rad/s)
    f^p(t)        = C_b^p(t) (0, 0, g(L, h))                       (m/s^2)

(``omega_in^n = omega_ie^n`` on a static base; ``g`` is normal gravity, including the
centrifugal part, from the :class:`~rinslib.earth.Earth` model). For a scheme whose inner
axis lies along base x, ``C_p^b = T C_p^b,y T^T`` and ``omega_bp^p = T omega_bp^p,y``
(:func:`rinslib.rotations.inner_axis_transform`): the inputs are those of the y assignment
for the base vectors ``T^T omega_ie^n``, ``T^T f^n``, mapped to p by ``T``.

The IMU outputs increments over each sample interval ``[k dt, (k+1) dt]``::

    dtheta_k = integral omega_ip^p dt,      dv_k = integral f^p dt

The turntable part of ``dtheta`` is integrated exactly (only one gimbal axis moves at a
time: ``delta alpha (-sin beta, 0, cos beta)`` or ``(0, delta beta, 0)``); the Earth-rate and
gravity parts by 3-point Gauss-Legendre quadrature per sample (the integrand is smooth
within a sample except for a jump of the angular acceleration at profile corners, where
the quadrature error is below 1e-11 rad).

The static-base truth is periodic: after ``k`` cycles with the gimbal back at its start
angles (mod 360 deg) the increments repeat. :func:`truth_table` returns one period of
increments; the navigation kernel indexes it modulo its length, so the truth of a 24 h run
costs one period of computation (about 1 s for a 64-position cycle at 100 Hz).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .earth import DEFAULT_SITE, WGS84, Earth, Site
from .rotations import inner_axis_transform
from .turntable import Trajectory, Turntable
from .validation import positive_number

__all__ = ["true_inputs", "TruthTable", "truth_table", "static_truth_table",
           "cached_truth_table", "truth_table_samples"]

_GL_X = np.array([-math.sqrt(0.6), 0.0, math.sqrt(0.6)])
_GL_W = np.array([5.0, 8.0, 5.0]) / 9.0


def _cbp_times(alpha, beta, vec):
    """``C_b^p vec = Ry(-beta) Rz(-alpha) vec`` for arrays alpha, beta (shape (m,)); vec (3,)."""
    ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
    # Rz(-alpha) vec
    x = ca * vec[0] + sa * vec[1]
    y = -sa * vec[0] + ca * vec[1]
    z = np.full_like(alpha, vec[2])
    # Ry(-beta) (x, y, z): [[cb, 0, -sb], [0, 1, 0], [sb, 0, cb]]
    return np.stack([cb * x - sb * z, y, sb * x + cb * z], axis=-1)


def _assignment(trajectory):
    """``T`` of the trajectory's axis assignment, or None for the default (no transform)."""
    ax = getattr(trajectory, "inner_axis", "y")
    return None if ax == "y" else inner_axis_transform(ax)


def true_inputs(trajectory: Trajectory | None, t, site: Site = DEFAULT_SITE,
                earth: Earth = WGS84):
    """True IMU inputs in the IMU frame p at given times.

    ``omega_ip^p = C_b^p omega_ie^n + omega_bp^p`` and ``f^p = C_b^p (0, 0, g)`` on the
    static, level, north-heading base (``C_b^n = I``).

    Units: ``t`` (s); returns ``omega_ip_p`` (rad/s), ``f_p`` (m/s^2).
    """
    t = np.asarray(t, dtype=float)
    flat = t.reshape(-1)
    w_ie = earth.omega_ie_n(site.lat)
    f_n = np.array([0.0, 0.0, float(earth.gravity(site.lat, site.h))])
    if trajectory is None:
        w = np.broadcast_to(w_ie, flat.shape + (3,)).copy()
        f = np.broadcast_to(f_n, flat.shape + (3,)).copy()
    else:
        T = _assignment(trajectory)
        if T is not None:  # the y assignment's inputs for T^T (base vectors), mapped by T
            w_ie, f_n = T.T @ w_ie, T.T @ f_n
        a, b, ad, bd, _, _ = trajectory.state(flat)
        w = _cbp_times(a, b, w_ie) + np.stack([-ad * np.sin(b), bd, ad * np.cos(b)], axis=-1)
        f = _cbp_times(a, b, f_n)
        if T is not None:
            w, f = w @ T.T, f @ T.T
    return w.reshape(t.shape + (3,)), f.reshape(t.shape + (3,))


@dataclass(frozen=True)
class TruthTable:
    """Error-free IMU increments for ``n`` consecutive samples starting at t = 0.

    Parameters
    ----------
    dtheta, dv : numpy.ndarray
        (n, 3) float64 angle (rad) and velocity (m/s) increments in p.
    dt : float
        Sample interval (s).
    periodic : bool
        The increments repeat with period ``n`` samples (index modulo n).

    Attributes
    ----------
    n : int
        Number of samples.
    """

    dtheta: np.ndarray
    dv: np.ndarray
    dt: float
    periodic: bool

    @property
    def n(self) -> int:
        """Number of samples of the table."""
        return len(self.dtheta)


def _increments(trajectory, t0, dt, site, earth):
    """Increments for samples starting at times ``t0`` (array)."""
    m = len(t0)
    tq = (t0[:, None] + dt * 0.5 * (1.0 + _GL_X)[None, :]).reshape(-1)
    w_ie = earth.omega_ie_n(site.lat)
    f_n = np.array([0.0, 0.0, float(earth.gravity(site.lat, site.h))])
    T = _assignment(trajectory)
    if T is not None:  # the y assignment's increments for T^T (base vectors), mapped by T
        w_ie, f_n = T.T @ w_ie, T.T @ f_n
    a, b, *_ = trajectory.state(tq)
    wq = (_GL_W * 0.5 * dt)[None, :, None]
    dth = (_cbp_times(a, b, w_ie).reshape(m, 3, 3) * wq).sum(axis=1)
    dv = (_cbp_times(a, b, f_n).reshape(m, 3, 3) * wq).sum(axis=1)
    # turntable part, exact: gimbal angles at the sample edges
    a0, b0, *_ = trajectory.state(t0)
    a1, b1, *_ = trajectory.state(t0 + dt)
    dalpha, dbeta = a1 - a0, b1 - b0
    both = (np.abs(dalpha) > 0) & (np.abs(dbeta) > 0)
    # outer moves keep beta fixed: beta0 == beta1 unless both moved in this sample
    dth[:, 0] += -dalpha * np.sin(b0)
    dth[:, 1] += dbeta
    dth[:, 2] += dalpha * np.cos(b0)
    if np.any(both):  # a move boundary with zero dwell inside one sample: fine quadrature
        idx = np.nonzero(both)[0]
        sub = 64
        xs = (np.arange(sub) + 0.5) / sub
        ts = (t0[idx, None] + dt * xs[None, :]).reshape(-1)
        _, bs, ads, bds, _, _ = trajectory.state(ts)
        wbp = np.stack([-ads * np.sin(bs), bds, ads * np.cos(bs)], axis=-1).reshape(len(idx), sub, 3)
        dth[idx] -= np.stack([-dalpha[idx] * np.sin(b0[idx]), dbeta[idx],
                              dalpha[idx] * np.cos(b0[idx])], axis=-1)
        dth[idx] += wbp.mean(axis=1) * dt
    if T is not None:
        dth, dv = dth @ T.T, dv @ T.T
    return dth, dv


def _period_samples(trajectory: Trajectory, dt: float) -> int | None:
    """Samples of one period of the truth (None if not periodic with whole samples)."""
    k = trajectory.period_cycles(max_cycles=4)  # truth tables of more cycles are not kept
    if k is None:
        return None
    period = k * trajectory.cycle_time / dt
    if abs(period - round(period)) < 1e-6 and round(period) >= 1:
        return int(round(period))
    return None


def truth_table_samples(trajectory: Trajectory | None, dt: float,
                        n_samples: int | None = None) -> int:
    """The number of samples :func:`truth_table` computes (its rows), without computing them.

    One period when the truth is periodic with a whole number of samples and the period is
    not longer than the run, else the ``n_samples`` of the run: the table is never larger
    than the run needs (a run shorter than its period reads each sample once, so the
    navigation sees exactly the same increments either way).

    Units: ``dt`` (s).
    """
    if trajectory is None:
        return 1
    period = _period_samples(trajectory, dt)
    if period is not None and (n_samples is None or period <= n_samples):
        return period
    if n_samples is None:
        raise ValueError("the truth is not periodic with an integer number of samples "
                         "(cycle time / dt not an integer, or the gimbal does not return); "
                         "give n_samples")
    return int(n_samples)


def truth_table(trajectory: Trajectory | None, dt: float, site: Site = DEFAULT_SITE,
                earth: Earth = WGS84, n_samples: int | None = None) -> TruthTable:
    """Error-free IMU increments of a trajectory.

    One period if the truth is periodic with an integer number of samples (the gimbal back
    at its start angles within 4 cycles, :meth:`rinslib.turntable.Trajectory.period_cycles`)
    and the period is not longer than ``n_samples``, else ``n_samples`` samples
    (:func:`truth_table_samples`: the table is never larger than the run needs).

    Parameters
    ----------
    trajectory : rinslib.turntable.Trajectory or None
        ``None``: a non-rotating IMU (a one-sample periodic table).
    dt : float
        Sample interval (s) > 0.
    site : rinslib.earth.Site
        Static site (latitude, longitude rad; height m).
    earth : rinslib.earth.Earth
        Earth model (Earth rate, normal gravity).
    n_samples : int, optional
        Samples of the run: computed when the truth is not periodic (required then) or
        when its period is longer.

    Returns
    -------
    TruthTable
        Increments in p (rad, m/s); ``periodic`` is False for a table of ``n_samples``.
    """
    dt = positive_number(dt, "IMU sample interval (s)")
    if trajectory is None:
        return static_truth_table(dt, site, earth)
    if n_samples is not None:
        if isinstance(n_samples, bool) or not isinstance(n_samples, (int, np.integer)) \
                or n_samples < 1:
            raise ValueError(f"n_samples must be a positive integer, got {n_samples!r}")
        n_samples = int(n_samples)
    n = truth_table_samples(trajectory, dt, n_samples)
    periodic = _period_samples(trajectory, dt) == n
    dth = np.empty((n, 3))
    dv = np.empty((n, 3))
    chunk = 200_000
    for s in range(0, n, chunk):
        e = min(n, s + chunk)
        t0 = np.arange(s, e) * dt
        dth[s:e], dv[s:e] = _increments(trajectory, t0, dt, site, earth)
    return TruthTable(dth, dv, dt, periodic)


def static_truth_table(dt: float, site: Site = DEFAULT_SITE, earth: Earth = WGS84) -> TruthTable:
    """Increments of a non-rotating IMU (p = b = n): constant, a one-sample table.

    Units: ``dt`` (s); returns (rad; m/s).
    """
    w, f = true_inputs(None, np.zeros(1), site, earth)
    return TruthTable(w * dt, f * dt, float(dt), True)


@lru_cache(maxsize=16)
def cached_truth_table(scheme, rate, accel, dwell, dt, site, earth, n_samples=None,
                       turntable=None):
    """:func:`truth_table` cached on hashable inputs.

    The threads of one process then build each table once.

    Units: ``rate`` (rad/s), ``accel`` (rad/s^2), ``dwell`` (s), ``dt`` (s).
    """
    tt = turntable if turntable is not None else Turntable(rate, accel, dwell)
    traj = None if scheme is None else Trajectory(scheme, tt)
    return truth_table(traj, dt, site, earth, n_samples)
