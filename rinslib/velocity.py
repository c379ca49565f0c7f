"""Horizontal velocity errors of rotation modulation, per move and cumulative (Section 5).

Physics only: the book's velocity tables and the claim-5 check are in
:mod:`rinslib.report.velocity`. Every function that takes a scheme takes a
:class:`rinslib.schemes.Scheme` (resolve names with :func:`rinslib.get_scheme` first).

Simplifications (as the paper's Section 5: "we assume that the carrier remains static"):
static, level base with b = n (ENU); short horizon, so the Coriolis and Schuler couplings
(``-(2 w_ie + w_en) x dv``, ``dg``) are dropped; Earth rate ignored in the gyro terms (as in
:mod:`rinslib.modulation`); the IMU sits at the rotation centre (no lever-arm
acceleration); ``f^n = (0, 0, g)``. The velocity-error equation keeps two terms::

    dv_dot = C_p^b df^p - phi x f^n,      df^p = (dKa + dAa) f^p + bias,  f^p = C_b^p f^n

so that, east and north,

    dv_E_dot =  g [C (dKa + dAa) C^T]_{0,2} + [C bias]_0 - g phi_y
    dv_N_dot =  g [C (dKa + dAa) C^T]_{1,2} + [C bias]_1 + g phi_x

with ``phi`` the attitude residual of :mod:`rinslib.modulation` (gyro drift, scale factor,
installation). The scheme's start and axis assignment are honoured as there: positions
from the start; for an x-assigned scheme the y-assignment forms for the transformed
components, mapped back by ``T`` (``T`` fixes the vertical, so ``f^n`` is unchanged). The per-move integrals are the closed forms ``L`` (accelerometer), ``J``
(bias) and the double integrals ``J2``, ``K2`` (attitude coupling) of
:func:`rinslib.closed_forms.derive`; during a dwell the attitude is constant, the residual
keeps its value (plus the drift's linear growth) and the accelerometer terms are those of
the stop orientation. At stops with gimbal angles multiples of 90 deg the accelerometer
scale-factor term vanishes (each sensitive axis is vertical or horizontal).

Error sources (24 unit components: the 12 gyro components of
:data:`rinslib.closed_forms.ERROR_COMPONENTS` coupled through gravity, then the accelerometer
``bias_x..z``, ``ka_x..z`` and the six ``dAa`` angles in the same
:data:`rinslib.terms.MISALIGNMENT_ORDER`). Groups of :data:`SOURCES`:
``gyro_scale``, ``gyro_install``, ``accel_scale``, ``accel_install``, ``gyro_drift``,
``accel_bias``; ``scale`` = gyro + accelerometer scale factor, ``install`` = both
installation errors, ``all`` = scale + install (the paper "focuses exclusively on the scale
factor error and installation error").

Normalisation: with the defaults ``rate = 1``, ``g = 1`` the scale-factor and installation
velocity errors are in units of ``g / omega`` per unit error (per 1 of scale factor, per
rad of misalignment); dwell enters as ``omega T_dwell``. Default ``dwell = 0``: rotation
phases only (the paper's idealisation). Gyro drift: ``g eps / omega**2``; bias ``bias / omega``.
"""
from __future__ import annotations

import numpy as np

from .closed_forms import ERROR_COMPONENTS, component_transform, move_contributions
from .modulation import (combine_components, dwell_vector, metric_summary, repeat_to_horizon,
                         require_scheme, residual_integrals)
from .rotations import inner_axis_transform
from .schemes import Scheme
from .terms import TERMS
from .validation import finite_number

__all__ = ["VELOCITY_COMPONENTS", "SOURCES", "velocity_components", "velocity_curves",
           "velocity_metrics", "source_vector", "velocity_over_horizon"]

_ACCEL_TERMS = tuple(t for t in TERMS if t.sensor == "accel" and t.symbol)
VELOCITY_COMPONENTS = (tuple(f"gyro_{c}" for c in ERROR_COMPONENTS)
                       + tuple(t.symbol for t in _ACCEL_TERMS))
"""The 24 unit error components of the velocity error: the 12 gyro components, then the
accelerometer bias (m/s^2), scale factor (1) and six installation angles (rad) (the
accelerometer terms of :data:`rinslib.terms.TERMS` with a closed-form symbol)."""
_N = len(VELOCITY_COMPONENTS)
_N_GYRO = len(ERROR_COMPONENTS)
_GROUPS = {}
for _src, _group in (("gyro_drift", "gyro bias"), ("gyro_scale", "gyro scale factor"),
                     ("gyro_install", "gyro installation"), ("accel_bias", "accel bias"),
                     ("accel_scale", "accel scale factor"),
                     ("accel_install", "accel installation")):
    _GROUPS[_src] = [k for k, t in enumerate([t for t in TERMS if t.symbol]) if t.group == _group]
SOURCES = tuple(_GROUPS) + ("scale", "install", "all")
"""Error sources: the six groups of :data:`VELOCITY_COMPONENTS` and their sums ``scale``,
``install`` and ``all`` (see the module docstring)."""
_COMBINED = {"scale": ("gyro_scale", "accel_scale"), "install": ("gyro_install", "accel_install"),
             "all": ("gyro_scale", "accel_scale", "gyro_install", "accel_install")}


def source_vector(source: str) -> np.ndarray:
    """The 24-component unit error vector of an error source."""
    if source not in SOURCES:
        raise ValueError(f"unknown velocity error source {source!r}; known: {', '.join(SOURCES)}")
    e = np.zeros(_N)
    for grp in _COMBINED.get(source, (source,)):
        e[list(_GROUPS[grp])] = 1.0
    return e


def _accel_columns(J, L, C_end, dwell):
    """(M, 2, 12) horizontal velocity increment per unit accelerometer component."""
    cols = [J[:, 0:2, j] + C_end[:, 0:2, j] * dwell[:, None] for j in range(3)]
    # dwell part of L: C_ij C_2l T_d
    Ld = L + np.einsum("mij,ml->mijl", C_end[:, 0:2, :], C_end[:, 2, :]) * dwell[:, None, None, None]
    cols += [Ld[:, :, t.axis, t.input_axis] for t in _ACCEL_TERMS if t.input != "1"]
    return np.stack(cols, axis=-1)


def velocity_components(scheme: Scheme, rate: float = 1.0, dwell=0.0, g: float = 1.0):
    """Cumulative east/north velocity error after positions 0..N per unit error component.

    Units: ``rate`` (rad/s), ``dwell`` (s), ``g`` (m/s^2); returns ``V`` (m/s), ``Phi`` (rad).
    """
    require_scheme(scheme)
    g = finite_number(g, "gravity g (m/s^2)")
    p = scheme.gimbal_path()
    n = scheme.positions
    dw = dwell_vector(scheme, dwell)
    mc = move_contributions(p.alpha[:-1], p.beta[:-1], p.axis, p.delta, rate, parts=("L",))
    phi, psi, _ = residual_integrals(scheme, rate, dwell)   # psi = int phi dt, per position
    dv = np.zeros((n, 2, _N))
    dv[:, 0, :_N_GYRO] = -g * psi[:, 1, :]
    dv[:, 1, :_N_GYRO] = g * psi[:, 0, :]
    acc = _accel_columns(mc.J, mc.L, mc.C_end, dw)
    if scheme.inner_axis != "y":  # the y-assignment forms for T^T b, T^T M T, mapped by T
        T2 = inner_axis_transform(scheme.inner_axis)[:2, :2]
        acc = np.einsum("ij,njk,kl->nil", T2, acc, component_transform(scheme.inner_axis))
    dv[:, :, _N_GYRO:_N_GYRO + 3] = acc[..., 0:3]
    dv[:, :, _N_GYRO + 3:] = g * acc[..., 3:]
    V = np.concatenate([np.zeros((1, 2, _N)), np.cumsum(dv, axis=0)])
    return V, phi


def velocity_curves(scheme: Scheme, source: str = "all", rate: float = 1.0, dwell=0.0,
                    g: float = 1.0, combine: str = "sum") -> np.ndarray:
    """East/north velocity error after positions 0..N for a unit error source.

    Parameters
    ----------
    scheme : Scheme
        The rotation scheme (N positions).
    source : str
        One of :data:`SOURCES`.
    rate : float
        Constant turntable rate (rad/s).
    dwell : float, array (N,) or None
        Dwell after each move (s).
    g : float
        Gravity (m/s^2).
    combine : {"sum", "rss"}
        As in :func:`rinslib.modulation.combine_components` (``sum``: all components of the
        source equal to 1; equal accelerometer scale factors on all three axes cancel
        exactly, ``C I C^T = I``, so use ``rss`` to see the single-axis terms).

    Returns
    -------
    numpy.ndarray, shape (N+1, 2)
        East, north velocity error (m/s per unit error), row 0 = 0.
    """
    e = source_vector(source)
    V, _ = velocity_components(scheme, rate, dwell, g)
    return combine_components(V, e, combine)


def velocity_metrics(scheme: Scheme, sources=("all",), rate: float = 1.0, dwell=0.0,
                     g: float = 1.0, combine: str = "sum") -> dict:
    """Max, mean and end-of-cycle velocity error per source.

    Parameters
    ----------
    scheme : Scheme
        The rotation scheme (N positions).
    sources : tuple of str
        Sources among :data:`SOURCES`.
    rate, dwell, g, combine
        As in :func:`velocity_curves` (rad/s, s, m/s^2).

    Returns
    -------
    dict
        ``{source: {"max", "mean", "final"}}``, each (2,) = (east, north) in m/s per unit
        error: ``max`` over positions 0..N of ``|dv|``, ``mean`` over 1..N, ``final`` the
        value after one cycle (signed for ``combine="sum"``; non-zero means the error keeps
        growing cycle after cycle: the velocity error integrates the residual, whose cycle
        mean need not be 0).
    """
    require_scheme(scheme)
    V, _ = velocity_components(scheme, rate, dwell, g)
    out = {}
    for src in sources:
        c = combine_components(V, source_vector(src), combine)
        m = metric_summary(c)
        m["final"] = c[-1]
        out[src] = m
    return out


def velocity_over_horizon(scheme: Scheme, source: str, horizon: float, dwell=0.0,
                          combine: str = "sum"):
    """East/north velocity error after every position over a common rotation horizon.

    The cycle is repeated (continuing from its end state) by
    :func:`rinslib.modulation.repeat_to_horizon`; unit rate and g.

    Units: ``horizon`` (rad), ``dwell`` (s).
    """
    big = repeat_to_horizon(scheme, horizon)
    v = velocity_curves(big, source, 1.0, dwell, 1.0, combine)
    x = np.concatenate([[0.0], np.cumsum(np.abs(big.gimbal_path().delta))]) / (0.5 * np.pi)
    return x, v
