"""Rotation modulation of gyro errors: sympy closed forms and attitude residuals per scheme.

This module is the analytical core of the paper's Sections 2.1 and 4 (Chen et al. 2026).

Sensor model (the paper's Section 2.1, its equations (4)-(5))
-------------------------------------------------------------
The gyros and accelerometers measure in the IMU frame p::

    w_out = (I + dKg + dAg) w_ip^p + eps + noise
    f_out = (I + dKa + dAa) f^p   + bias + noise

``dK = diag(k_x, k_y, k_z)`` are the scale-factor errors (dimensionless) and ``dA`` the
installation (misalignment) matrix, zero diagonal.

**Convention for dA (project-wide).** ``dA[i, j]`` (i != j) is the small angle (rad) by
which the sensitive axis i picks up the input along axis j: ``output_i += dA[i, j] *
input_j``, with a plus sign and no antisymmetry imposed (six independent angles, a
non-orthogonal sensor triad). The six angles are stored as a 6-vector in the order

    (yz, zy, zx, xz, xy, yx) = (dA[1,2], dA[2,1], dA[2,0], dA[0,2], dA[0,1], dA[1,0])

(:data:`MISALIGNMENT_ORDER`), the order proposed to every module of rinslib (the simulation's
``rinslib.sensors`` uses the same 6-vector). A "unit installation error" means all six
angles equal to 1 rad (the paper's "to simplify, let ... be equal"); since the problem is
linear, any other choice is a combination of the twelve columns of :func:`component_matrix`.

Attitude error (phi-angle, ENU) on a static, level base with b = n
------------------------------------------------------------------
``phi_dot = -C_p^b dw^p`` with ``dw^p = (dKg + dAg) w_bp^p + eps``. The paper's idealisation
is kept: Earth rate is ignored in the residual analysis (``w_ip^p ~ w_bp^p``, the turntable
rate) and so is the ``phi x w_in^n`` coupling (short horizon). Then per move k

    dphi_k = -int_move C_p^b(t) eps dt - int_move C_p^b(t) (dKg + dAg) w_bp^p(t) dt

and during the dwell after it ``dphi = -C_p^b(stop) eps T_dwell`` (scale factor and
installation are not excited at rest). With ``C_p^b = Rz(alpha) Ry(beta)`` and the turntable
rate in p ``w_bp^p = alpha_dot (-sin beta, 0, cos beta) + beta_dot e_y``, an outer move at
constant rate ``omega`` and sense ``s = +-1`` has ``alpha = alpha_0 + s omega t``,
``beta = beta_0``; an inner move ``beta = beta_0 + s omega t``, ``alpha = alpha_0``; both last
``T = theta / omega`` for a swept angle ``theta = |delta|``.

:func:`derive` obtains, with sympy, symbolic in ``(alpha_0, beta_0, theta, s, omega)`` for
each axis (cached, about 2 s):

``J``  (3, 3)     ``int_0^T C dt``                      (s)      drift: dphi = -J eps
``K``  (3, 3, 3)  ``K[i,j,l] = int_0^T C_ij w_l dt``    (1)      dphi_i = -sum K[i,j,l] dM[j,l]
``J2`` (3, 3)     ``int_0^T int_0^t C dtau dt``         (s^2)    for velocity errors
``K2`` (3, 3, 3)  ``int_0^T int_0^t C_ij w_l dtau dt``  (s)      for velocity errors
``L``  (2, 3, 3)  ``L[i,j,l] = int_0^T C_ij C_2l dt``   (s)      accelerometer terms, i = E, N

``K`` does not depend on the rate or on the rate profile (``w dt = u d(angle)``); ``J`` does.
The integrals use ``s**2 = 1``. They are lambdified to numpy (:func:`move_contributions`) and
checked in the tests against an independent numerical quadrature along
:class:`rinslib.turntable.Trajectory`.

Normalisation of the residual curves (:func:`residual_curves`, :func:`scheme_metrics`)
------------------------------------------------------------------------------------
Unit errors on all three gyros: drift ``eps = (1, 1, 1)`` in units of the rate, so the drift
residual is in units of ``eps / omega`` (rad per (rad/s of drift per rad/s of turntable
rate)); scale factor ``dKg = I`` (rad per unit scale factor); installation all six angles 1
(rad per rad). Residuals are sampled after every position (after the dwell, and
``dwell = 0`` by default: the paper's rotation-phase idealisation). ``max`` is the maximum of
``|phi|`` over the positions 0..N of one cycle; ``mean`` the mean of ``|phi|`` over the
positions 1..N; ``area`` the time integral of ``|phi|`` over the cycle repeated to a common
rotation horizon (the paper doubles the 16-position curve "to maintain consistency with the
duration of the 64-position sequence": its 16 moves of 180 deg take half the rotation time
of 64 moves of 90 deg; the 32-position scheme, 32 moves of 90 deg, is doubled too).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp

from .catalogue import resolve_scheme
from .quadrature import gauss_nodes
from .rotations import gimbal_dcm
from .schemes import Scheme
from .sensors import MISALIGNMENT_INDEX, MISALIGNMENT_ORDER  # the one dA convention

__all__ = [
    "ERRORS", "ERROR_COMPONENTS", "MISALIGNMENT_ORDER", "MISALIGNMENT_INDEX", "ClosedForms",
    "derive", "move_contributions", "MoveContributions", "component_matrix",
    "residual_components", "residual_curves", "residual_dense", "scheme_metrics",
    "misalignment_matrix", "profile_residual_curves", "unit_error_vector", "rotation_angle",
    "metric_summary", "combine_components", "COMBINES", "grid_contributions", "GRID_MOVES",
    "unit_increment", "residual_table", "component_table", "readings_table", "profile_effect",
    "profile_effect_table", "claim4_table", "catalogue_horizon", "residual_timeline", "time_area",
    "residual_over_horizon", "move_integrals",
]

ERRORS = ("drift", "scale", "install")
#: the twelve gyro error components, the columns of :func:`component_matrix`
ERROR_COMPONENTS = (("eps_x", "eps_y", "eps_z", "k_x", "k_y", "k_z")
                    + tuple(f"dA_{n}" for n in MISALIGNMENT_ORDER))
_SLICES = {"drift": slice(0, 3), "scale": slice(3, 6), "install": slice(6, 12)}
_AXIS_NAMES = ("outer", "inner")


def misalignment_matrix(vec) -> np.ndarray:
    """The 3x3 installation matrix ``dA`` from the 6-vector in :data:`MISALIGNMENT_ORDER`."""
    v = np.asarray(vec, dtype=float)
    if v.shape != (6,) or not np.all(np.isfinite(v)):
        raise ValueError(f"a misalignment vector must be 6 finite numbers "
                         f"(yz, zy, zx, xz, xy, yx), got {vec!r}")
    m = np.zeros((3, 3))
    for val, (i, j) in zip(v, MISALIGNMENT_INDEX):
        m[i, j] = val
    return m


def unit_error_vector(error: str) -> np.ndarray:
    """The 12-component unit error of :data:`ERRORS` (ones on its components)."""
    _check_error(error)
    e = np.zeros(12)
    e[_SLICES[error]] = 1.0
    return e


def _check_error(error):
    if error not in ERRORS:
        raise ValueError(f"unknown error type {error!r}; known: {', '.join(ERRORS)}")


# -- symbolic derivation ---------------------------------------------------------------------
@dataclass(frozen=True)
class ClosedForms:
    """The sympy closed forms of one move (see the module docstring).

    ``symbols`` = (alpha_0, beta_0, theta, s, omega); ``forms[axis][name]`` with axis
    ``"outer"`` or ``"inner"`` and name in J, K, J2, K2, L (sympy Matrix / nested lists).
    """

    symbols: tuple
    forms: dict

    def latex(self, axis: str, name: str, component=None) -> str:
        """LaTeX of one closed form (or one entry/slice, ``component`` an index tuple)."""
        f = self.forms[axis][name]
        if component is not None:
            f = _index(f, component)
        if isinstance(f, list):
            f = sp.Matrix(f)
        return sp.latex(sp.simplify(f) if not isinstance(f, sp.MatrixBase)
                        else f.applyfunc(sp.simplify))


def _index(f, comp):
    for c in comp:
        f = f[c]
    return f


def _rz(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _ry(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _sense_reduce(expr, s):
    """Apply ``s**2 = 1`` (the sense is +-1)."""
    expr = sp.expand(expr)
    return expr.replace(lambda e: e.is_Pow and e.base == s and e.exp.is_Integer,
                        lambda e: s ** (int(e.exp) % 2))


@lru_cache(maxsize=None)
def derive() -> ClosedForms:
    """Derive every per-move closed form with sympy (cached; about 2 s the first time).

    Change of variable: the moving gimbal angle ``x = x_0 + s omega t``, so
    ``int_0^T f dt = (s/omega) int_{x_0}^{x_0 + s theta} f dx`` and
    ``int_0^T int_0^t f dtau dt = int_0^T (T - tau) f dtau
    = omega**-2 int (s theta - (x - x_0)) f dx``; ``w dt = u dx``, so the rate terms
    ``int_0^T (T - tau) C w dtau = (s / omega) int (s theta - (x - x_0)) C u dx``.
    """
    a0, b0 = sp.symbols("alpha_0 beta_0", real=True)
    th = sp.Symbol("theta", positive=True)
    s = sp.Symbol("s")
    w = sp.Symbol("omega", positive=True)
    x = sp.Symbol("x", real=True)
    forms = {}
    for axis in _AXIS_NAMES:
        if axis == "outer":
            C = _rz(x) * _ry(b0)
            u = [-sp.sin(b0), sp.Integer(0), sp.cos(b0)]
            x0 = a0
        else:
            C = _rz(a0) * _ry(x)
            u = [sp.Integer(0), sp.Integer(1), sp.Integer(0)]
            x0 = b0
        x1 = x0 + s * th

        def integ(f, weight=None):
            if f == 0:
                return sp.Integer(0)
            g = f if weight is None else weight * f
            return sp.integrate(g, (x, x0, x1))

        ramp = s * th - (x - x0)
        J = sp.Matrix(3, 3, lambda i, j: _sense_reduce(s / w * integ(C[i, j]), s))
        J2 = sp.Matrix(3, 3, lambda i, j: _sense_reduce(integ(C[i, j], ramp) / w**2, s))
        K = [[[_sense_reduce(integ(C[i, j] * u[l]), s) for l in range(3)] for j in range(3)]
             for i in range(3)]
        K2 = [[[_sense_reduce(s * integ(C[i, j] * u[l], ramp) / w, s) for l in range(3)]
               for j in range(3)] for i in range(3)]
        L = [[[_sense_reduce(s / w * integ(C[i, j] * C[2, l]), s) for l in range(3)]
              for j in range(3)] for i in range(2)]
        forms[axis] = {"J": J, "K": K, "J2": J2, "K2": K2, "L": L, "C": C, "u": u}
    return ClosedForms(symbols=(a0, b0, th, s, w), forms=forms)


def _flatten(f):
    if isinstance(f, sp.MatrixBase):
        return list(f), f.shape
    arr = np.array(f, dtype=object)
    return list(arr.ravel()), arr.shape


@lru_cache(maxsize=None)
def _numeric():
    """Lambdified closed forms: ``fns[axis][name](a0, b0, th, s, w) -> array (..., shape)``."""
    cf = derive()
    fns = {}
    for axis in _AXIS_NAMES:
        fns[axis] = {}
        for name in ("J", "K", "J2", "K2", "L"):
            entries, shape = _flatten(cf.forms[axis][name])
            f = sp.lambdify(cf.symbols, entries, modules="numpy")

            def run(a0, b0, th, s, w, _f=f, _shape=shape):
                vals = np.broadcast_arrays(a0, b0, th, s, w, *_f(a0, b0, th, s, w))[5:]
                out = np.stack([np.asarray(v, dtype=float) for v in vals], axis=-1)
                return out.reshape(out.shape[:-1] + _shape)

            fns[axis][name] = run
    return fns


@dataclass(frozen=True)
class MoveContributions:
    """Closed-form integrals of a batch of moves at constant rate (arrays, leading shape M).

    J (M,3,3) s; K (M,3,3,3) 1; J2 (M,3,3) s^2; K2 (M,3,3,3) s; L (M,2,3,3) s; C_end (M,3,3)
    the attitude at the stop after the move; duration (M,) s. ``G`` (M,3,12) is the attitude
    increment of the move per unit of each of the twelve :data:`ERROR_COMPONENTS` (drift
    in rad/s, others dimensionless/rad), and ``drift``, ``scale``, ``install`` (M,3) the
    increments for the unit errors of :data:`ERRORS` (``drift`` in rad per rad/s of drift
    on every gyro; multiply by the drift in rad/s).
    """

    J: np.ndarray
    K: np.ndarray
    J2: np.ndarray
    K2: np.ndarray
    L: np.ndarray
    C_end: np.ndarray
    duration: np.ndarray
    G: np.ndarray

    @property
    def drift(self):
        return self.G[..., 0:3].sum(axis=-1)

    @property
    def scale(self):
        return self.G[..., 3:6].sum(axis=-1)

    @property
    def install(self):
        return self.G[..., 6:12].sum(axis=-1)


def _gyro_columns(J, K):
    """(…,3,12) attitude increment per unit error component: -J eps, -K:dM."""
    cols = [-J[..., :, j] for j in range(3)]
    cols += [-K[..., :, j, j] for j in range(3)]
    cols += [-K[..., :, i, j] for (i, j) in MISALIGNMENT_INDEX]
    return np.stack(cols, axis=-1)


_PARTS = ("J", "K", "J2", "K2", "L")


def move_contributions(alpha0, beta0, axis, delta, rate: float = 1.0,
                       parts=_PARTS) -> MoveContributions:
    """Closed-form contributions of moves starting at gimbal angles ``(alpha0, beta0)`` (rad).

    ``axis`` 0 / ``"z"`` / ``"outer"`` (alpha moves) or 1 / ``"y"`` / ``"inner"`` (beta moves),
    ``delta`` the signed gimbal increment (rad, non-zero), ``rate`` the constant turntable
    rate (rad/s). Arguments broadcast (``axis`` may be an array of 0/1). This is the
    contribution table the scheme design search uses: the increments of every residual for
    a gimbal state and a move. ``parts`` limits the closed forms evaluated (J and K are
    always computed; the others are zero-filled when left out), for speed.
    """
    a0, b0, d = (np.asarray(v, dtype=float) for v in (alpha0, beta0, delta))
    ax = np.asarray(axis)
    if ax.dtype.kind in "US":
        ax = np.vectorize(lambda v: {"z": 0, "outer": 0, "y": 1, "inner": 1}.get(v, -1))(ax)
    ax = np.asarray(ax, dtype=int)
    a0, b0, d, ax = np.broadcast_arrays(a0, b0, d, ax)
    if np.any((ax != 0) & (ax != 1)):
        raise ValueError("move axis must be 0/'z'/'outer' or 1/'y'/'inner'")
    if not (np.all(np.isfinite(a0)) and np.all(np.isfinite(b0)) and np.all(np.isfinite(d))):
        raise ValueError("gimbal angles and move increments must be finite")
    if np.any(d == 0):
        raise ValueError("move increments must be non-zero")
    rate = float(rate)
    if not math.isfinite(rate) or rate <= 0:
        raise ValueError(f"turntable rate must be a positive finite number (rad/s), got {rate}")
    fns = _numeric()
    th, s = np.abs(d), np.sign(d)
    shape = d.shape
    out = {"J": np.zeros(shape + (3, 3)), "K": np.zeros(shape + (3, 3, 3)),
           "J2": np.zeros(shape + (3, 3)), "K2": np.zeros(shape + (3, 3, 3)),
           "L": np.zeros(shape + (2, 3, 3))}
    for k, axis_name in enumerate(_AXIS_NAMES):
        sel = ax == k
        if not np.any(sel):
            continue
        for name in out:
            if name in ("J", "K") or name in parts:
                out[name][sel] = fns[axis_name][name](a0[sel], b0[sel], th[sel], s[sel], rate)
    a1 = np.where(ax == 0, a0 + d, a0)
    b1 = np.where(ax == 1, b0 + d, b0)
    G = _gyro_columns(out["J"], out["K"])
    return MoveContributions(C_end=gimbal_dcm(a1, b1), duration=th / rate, G=G, **out)


GRID_MOVES = ((0, 0.5 * math.pi), (0, -0.5 * math.pi), (0, math.pi), (0, -math.pi),
              (1, 0.5 * math.pi), (1, -0.5 * math.pi), (1, math.pi), (1, -math.pi))


def grid_contributions(rate: float = 1.0, moves=GRID_MOVES):
    """Precomputed contribution table on the 90-degree gimbal grid.

    Returns ``(angles, moves, mc)``: ``angles`` the 4 grid angles (0, 90, 180, 270 deg in
    rad), ``moves`` the tuple of (axis, delta) (default :data:`GRID_MOVES`: +-90 and +-180
    deg on each axis) and ``mc`` a :class:`MoveContributions` whose arrays have leading
    shape (4, 4, len(moves)): ``mc.G[ia, ib, m]`` is the attitude increment (3, 12) of move m
    from ``alpha = angles[ia]``, ``beta = angles[ib]``. Contributions depend on the gimbal
    angles modulo 360 deg only, so this table serves any search on the 90-degree grid.
    """
    ang = np.arange(4) * 0.5 * math.pi
    ax = np.array([m[0] for m in moves])
    d = np.array([m[1] for m in moves], dtype=float)
    A, B, M = np.meshgrid(ang, ang, np.arange(len(moves)), indexing="ij")
    return ang, tuple(moves), move_contributions(A, B, ax[M], d[M], rate)


def move_integrals(path, rate: float = 1.0):
    """Closed-form drop-in for :func:`rinslib.quadrature.move_integrals`.

    Returns ``J`` (N, 3, 3) ``= int C_p^b d|theta|`` (rad; the time integral times the rate)
    and ``K`` (N, 3, 3, 3) ``= int C_ij w_l dt`` for a :class:`~rinslib.schemes.GimbalPath`,
    with the same conventions as the quadrature module (``rate`` cancels in J).
    """
    mc = move_contributions(path.alpha[:-1], path.beta[:-1], path.axis, path.delta, rate,
                            parts=())
    return mc.J * rate, mc.K


# -- per scheme ----------------------------------------------------------------------------
def _dwells(scheme: Scheme, dwell) -> np.ndarray:
    n = scheme.positions
    if dwell is None:
        return np.array([0.0 if m.dwell is None else m.dwell for m in scheme.moves])
    d = np.broadcast_to(np.asarray(dwell, dtype=float), (n,)).copy()
    if not np.all(np.isfinite(d)) or np.any(d < 0):
        raise ValueError(f"dwell must be finite and >= 0 s, got {dwell!r}")
    return d


def component_matrix(scheme, rate: float = 1.0, dwell=0.0) -> np.ndarray:
    """Per-position attitude increments per unit error component, shape (N, 3, 12).

    Row k holds the increment of move k plus the dwell after it (``dwell`` in s, scalar or
    per position; ``None`` uses each move's own dwell or 0). Columns are
    :data:`ERROR_COMPONENTS`; the drift columns are per rad/s of drift.
    """
    scheme = resolve_scheme(scheme)
    p = scheme.gimbal_path()
    mc = move_contributions(p.alpha[:-1], p.beta[:-1], p.axis, p.delta, rate)
    G = mc.G.copy()
    G[..., 0:3] -= mc.C_end * _dwells(scheme, dwell)[:, None, None]
    return G


def residual_components(scheme, rate: float = 1.0, dwell=0.0) -> np.ndarray:
    """Cumulative attitude residual after positions 0..N per unit error component,
    shape (N+1, 3, 12) (row 0 = 0). ``residual @ e`` gives the residual of an error vector."""
    G = component_matrix(scheme, rate, dwell)
    return np.concatenate([np.zeros((1, 3, 12)), np.cumsum(G, axis=0)])


COMBINES = ("sum", "rss")


def combine_components(R: np.ndarray, e: np.ndarray, combine: str = "sum") -> np.ndarray:
    """Combine per-component curves ``R`` (..., c) with the unit vector ``e`` (c,).

    ``sum``: all selected components equal to 1 at once (the paper's "let all be equal");
    ``rss``: root-sum-square over the selected components, i.e. the standard deviation of
    the curve for independent zero-mean errors of unit standard deviation (no sign).
    """
    if combine == "sum":
        return R @ e
    if combine == "rss":
        return np.sqrt((R[..., e != 0] ** 2).sum(axis=-1))
    raise ValueError(f"unknown combine {combine!r}; known: {', '.join(COMBINES)}")


def residual_curves(scheme, error: str = "drift", rate: float = 1.0, dwell=0.0,
                    combine: str = "sum") -> np.ndarray:
    """Cumulative attitude residual (rad) after positions 0..N for a unit error, (N+1, 3).

    ``error`` in :data:`ERRORS`. With the default ``rate = 1`` the drift residual is in units
    of eps/omega (see the module docstring). ``combine`` see :func:`combine_components`.
    """
    _check_error(error)
    return combine_components(residual_components(scheme, rate, dwell),
                              unit_error_vector(error), combine)


def residual_dense(scheme, error: str = "drift", samples: int = 16, rate: float = 1.0,
                   dwell=0.0):
    """The residual inside the moves too: ``(x, phi)`` with x the fractional position
    (0..N; the move k spans k-1..k) and phi (len(x), 3), ``samples`` points per move
    (the dwell, if any, is lumped at the integer position)."""
    _check_error(error)
    scheme = resolve_scheme(scheme)
    if int(samples) < 1:
        raise ValueError("samples must be >= 1")
    p = scheme.gimbal_path()
    base = residual_curves(scheme, error, rate, dwell)
    f = np.arange(1, int(samples) + 1) / int(samples)
    e = unit_error_vector(error)
    xs, ph = [np.array([0.0])], [base[:1]]
    for k in range(scheme.positions):
        mc = move_contributions(p.alpha[k], p.beta[k], p.axis[k], p.delta[k] * f, rate)
        xs.append(k + f)
        ph.append(base[k] + mc.G @ e)
        ph[-1][-1] = base[k + 1]
    return np.concatenate(xs), np.concatenate(ph)


def rotation_angle(scheme) -> float:
    """Total swept gimbal angle of one cycle (rad): the cycle's rotation time times the rate."""
    return float(np.abs(resolve_scheme(scheme).gimbal_path().delta).sum())


def metric_summary(curve: np.ndarray) -> dict:
    """``max`` (over positions 0..N) and ``mean`` (over 1..N) of ``|curve|`` per column."""
    a = np.abs(np.asarray(curve, dtype=float))
    return {"max": a.max(axis=0), "mean": a[1:].mean(axis=0)}


def residual_timeline(scheme, rate: float = 1.0, dwell=0.0, samples: int = 32):
    """The residual per error component as a function of time, move by move and dwell by
    dwell: a list of segments ``(t, R)`` with ``t`` (m,) s from the cycle start and ``R``
    (m, 3, 12); ``samples`` (even) intervals per move, 2 per dwell (drift is linear there).
    """
    scheme = resolve_scheme(scheme)
    m = int(samples)
    if m < 2 or m % 2:
        raise ValueError(f"samples must be an even number >= 2, got {samples}")
    p = scheme.gimbal_path()
    n = scheme.positions
    dw = _dwells(scheme, dwell)
    f = np.arange(1, m + 1) / m
    k = np.repeat(np.arange(n), m)
    mc = move_contributions(p.alpha[k], p.beta[k], p.axis[k], p.delta[k] * np.tile(f, n), rate)
    Gf = mc.G.reshape(n, m, 3, 12)
    end = move_contributions(p.alpha[:-1], p.beta[:-1], p.axis, p.delta, rate)
    segs = []
    start, t0 = np.zeros((3, 12)), 0.0
    for j in range(n):
        T = abs(p.delta[j]) / rate
        segs.append((t0 + T * np.concatenate([[0.0], f]),
                     np.concatenate([start[None], start + Gf[j]])))
        mid = start + Gf[j, -1]
        t0 += T
        if dw[j] > 0:
            slope = np.zeros((3, 12))
            slope[:, 0:3] = -end.C_end[j]
            tt = np.array([0.0, 0.5, 1.0]) * dw[j]
            segs.append((t0 + tt, mid[None] + slope[None] * tt[:, None, None]))
            mid = mid + slope * dw[j]
            t0 += dw[j]
        start = mid
    return segs


def _simpson(t, y):
    h = (t[-1] - t[0]) / (len(t) - 1)
    w = np.ones(len(t))
    w[1:-1:2], w[2:-1:2] = 4.0, 2.0
    return h / 3.0 * np.tensordot(w, y, axes=(0, 0))


def _abs_linear_integral(a, b, T):
    """int_0^T |a + (b - a) t / T| dt, elementwise."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    same = a * b >= 0
    with np.errstate(divide="ignore", invalid="ignore"):
        cross = (a * a + b * b) / (2.0 * np.abs(a - b))
    return T * np.where(same, 0.5 * (np.abs(a) + np.abs(b)), np.nan_to_num(cross))


def _exact_area(scheme, e, rate, dwell, grid: int = 64, iters: int = 44):
    """Exact ``int |phi_i| dt`` over one cycle for the linear combination ``e`` (12,).

    On a move, ``F(tau) = phi_start tau + int_0^tau int_0^t phi_dot`` (the closed forms
    J2, K2 at the partial angle) is the antiderivative of phi; the zero crossings of each
    component are bracketed on a grid of ``grid`` points and refined by bisection, then
    ``int |phi| = sum |F(b) - F(a)|`` between crossings. Dwell segments are linear.
    """
    scheme = resolve_scheme(scheme)
    p = scheme.gimbal_path()
    n = scheme.positions
    dw = _dwells(scheme, dwell)
    base = residual_components(scheme, rate, dwell) @ e          # (n+1, 3) after dwells
    T = np.abs(p.delta) / rate

    def phi_F(k, f):
        mc = move_contributions(p.alpha[k], p.beta[k], p.axis[k], p.delta[k] * f, rate,
                                parts=("J2", "K2"))
        ph = base[k] + mc.G @ e
        F = base[k] * (T[k] * f)[..., None] + _gyro_columns(mc.J2, mc.K2) @ e
        return ph, F

    f = np.arange(1, grid + 1) / grid
    kk = np.repeat(np.arange(n), grid)
    mcg = move_contributions(p.alpha[kk], p.beta[kk], p.axis[kk], p.delta[kk] * np.tile(f, n),
                             rate, parts=())
    ph = base[kk] + mcg.G @ e
    ph = np.concatenate([base[:-1, None, :], ph.reshape(n, grid, 3)], axis=1)  # (n, grid+1, 3)
    fgrid = np.concatenate([[0.0], f])
    sgn = np.sign(ph)
    br = np.argwhere(sgn[:, :-1, :] * sgn[:, 1:, :] < 0)           # (k, j, axis)
    lo, hi = fgrid[br[:, 1]], fgrid[br[:, 1] + 1]
    slo = sgn[br[:, 0], br[:, 1], br[:, 2]]
    for _ in range(iters if len(br) else 0):
        mid = 0.5 * (lo + hi)
        kb = br[:, 0]
        mcb = move_contributions(p.alpha[kb], p.beta[kb], p.axis[kb], p.delta[kb] * mid, rate,
                                 parts=())
        pm = base[kb] + mcb.G @ e
        vm = pm[np.arange(len(br)), br[:, 2]]
        same = np.sign(vm) == slo
        lo, hi = np.where(same, mid, lo), np.where(same, hi, mid)
    roots = 0.5 * (lo + hi)
    # evaluate F at every breakpoint of every (move, axis) in one call
    ks, fs, owners = [], [], []
    for k in range(n):
        for i in range(3):
            sel = (br[:, 0] == k) & (br[:, 2] == i)
            pts = np.concatenate([np.sort(roots[sel]), [1.0]])
            ks.append(np.full(len(pts), k))
            fs.append(pts)
            owners.append((k, i, len(pts)))
    _, F = phi_F(np.concatenate(ks), np.concatenate(fs))
    area = np.zeros(3)
    pos = 0
    for k, i, m in owners:
        Fi = np.concatenate([[0.0], F[pos:pos + m, i]])
        area[i] += np.abs(np.diff(Fi)).sum()
        pos += m
    if np.any(dw > 0):
        mc = move_contributions(p.alpha[:-1], p.beta[:-1], p.axis, p.delta, rate, parts=())
        end_move = base[:-1] + mc.G @ e
        area += _abs_linear_integral(end_move, base[1:], dw[:, None]).sum(axis=0)
    return area


def time_area(scheme, error: str = "drift", rate: float = 1.0, dwell=0.0,
              combine: str = "sum", samples: int = 64) -> np.ndarray:
    """``int |phi_i(t)| dt`` over one cycle per axis (rad s; with ``rate = 1`` rad times rad
    of swept angle). ``combine="sum"``: exact (closed-form antiderivative between the zero
    crossings, see :func:`_exact_area`); ``"rss"``: Simpson's rule on
    :func:`residual_timeline` with ``samples`` intervals per move."""
    _check_error(error)
    e = unit_error_vector(error)
    if combine == "sum":
        return _exact_area(scheme, e, rate, dwell)
    return sum(_simpson(t, np.abs(combine_components(R, e, combine)))
               for t, R in residual_timeline(scheme, rate, dwell, samples))


def scheme_metrics(scheme, errors=ERRORS, rate: float = 1.0, dwell=0.0,
                   horizon: float | None = None, combine: str = "sum") -> dict:
    """Max, mean and duration-matched area of the cumulative residual per error and axis.

    Returns ``{error: {"max": (3,), "mean": (3,), "area": (3,), "repeats": r}}``: ``max``
    and ``mean`` of ``|phi|`` over the positions (see :func:`metric_summary`), ``area`` the
    time integral ``int |phi| dt`` (:func:`time_area`) over ``r = horizon /
    rotation_angle(scheme)`` cycles: the cycle is replicated to a common rotation horizon
    (rad of swept angle; default one cycle), the paper's normalisation ("the cumulative error
    region of the 16-position should be doubled").
    """
    scheme = resolve_scheme(scheme)
    R = residual_components(scheme, rate, dwell)
    rep = 1.0 if horizon is None else float(horizon) / rotation_angle(scheme)
    out = {}
    for err in errors:
        _check_error(err)
        m = metric_summary(combine_components(R, unit_error_vector(err), combine))
        m["area"] = time_area(scheme, err, rate, dwell, combine) * rep
        m["repeats"] = rep
        out[err] = m
    return out


# -- acceleration phase (trapezoidal profile), numerically ---------------------------------
def profile_residual_curves(scheme, turntable, error: str = "drift", nodes: int = 48,
                            dwell=0.0) -> np.ndarray:
    """Residual after positions 0..N with the turntable's trapezoidal rate profile (N+1, 3).

    Numerical (Gauss-Legendre in time on each phase: acceleration, cruise, deceleration),
    unit error as in :func:`residual_curves` but the drift is per rad/s of drift in
    absolute time (multiply the constant-rate curve at ``rate = turntable.rate`` for
    comparison). Scale-factor and installation terms do not depend on the profile (w dt = u
    d angle); they are computed here as a check.
    """
    from .turntable import profile_distance

    _check_error(error)
    scheme = resolve_scheme(scheme)
    p = scheme.gimbal_path()
    r, acc = turntable.rate, turntable.accel
    x, wq = gauss_nodes(nodes)
    e = unit_error_vector(error)
    inc = np.zeros((scheme.positions, 3))
    dw = _dwells(scheme, dwell)
    for k in range(scheme.positions):
        d = p.delta[k]
        th = abs(d)
        peak = min(r, math.sqrt(th * acc))
        t1 = peak / acc
        T = th / r + r / acc if th >= r * r / acc else 2 * t1
        edges = [0.0, t1, T - t1, T]
        ts, ws = [], []
        for lo, hi in zip(edges[:-1], edges[1:]):
            if hi > lo:
                ts.append(lo + (hi - lo) * x)
                ws.append((hi - lo) * wq)
        t, wt = np.concatenate(ts), np.concatenate(ws)
        sdist, rate_t, _ = profile_distance(t, d, r, acc)
        sg = math.copysign(1.0, d)
        if p.axis[k] == 0:
            al, be = p.alpha[k] + sg * sdist, np.full_like(t, p.beta[k])
            om = sg * rate_t[:, None] * np.stack([-np.sin(be), 0 * be, np.cos(be)], axis=-1)
        else:
            al, be = np.full_like(t, p.alpha[k]), p.beta[k] + sg * sdist
            om = sg * rate_t[:, None] * np.array([0.0, 1.0, 0.0])
        C = gimbal_dcm(al, be)
        J = np.einsum("q,qij->ij", wt, C)
        K = np.einsum("q,qij,ql->ijl", wt, C, om)
        g = _gyro_columns(J, K)
        g[:, 0:3] -= gimbal_dcm(p.alpha[k + 1], p.beta[k + 1]) * dw[k]
        inc[k] = g @ e
    return np.vstack([np.zeros(3), np.cumsum(inc, axis=0)])


# -- symbolic unit increments and tables for the book --------------------------------------
@lru_cache(maxsize=None)
def unit_increment(axis: str, error: str):
    """Sympy 3-vector: the attitude increment of one move for a unit error (simplified).

    ``axis`` ``"outer"``/``"inner"``; ``error`` in :data:`ERRORS` (drift: per unit drift on
    each gyro; the symbols are those of :func:`derive`).
    """
    _check_error(error)
    if axis not in _AXIS_NAMES:
        raise ValueError(f"axis must be 'outer' or 'inner', got {axis!r}")
    f = derive().forms[axis]
    if error == "drift":
        v = -f["J"] * sp.Matrix([1, 1, 1])
    elif error == "scale":
        v = sp.Matrix([-sum(f["K"][i][j][j] for j in range(3)) for i in range(3)])
    else:
        v = sp.Matrix([-sum(f["K"][i][j][l] for (j, l) in MISALIGNMENT_INDEX) for i in range(3)])
    return v.applyfunc(lambda e: sp.factor_terms(sp.trigsimp(e)))


def _schemes_list(schemes):
    from .catalogue import catalogue

    return list(catalogue().values()) if schemes is None else [resolve_scheme(s) for s in schemes]


def _pi3(v, digits=3):
    return " / ".join(f"{abs(x) / math.pi:.{digits}f}π" if abs(x) > 5e-13 else "0" for x in v)


def catalogue_horizon(schemes=None) -> float:
    """The common rotation horizon (rad swept) for duration-matched areas: the longest
    cycle among ``schemes`` (default the catalogue)."""
    return max(rotation_angle(s) for s in _schemes_list(schemes))


def residual_table(error: str, schemes=None, dwell=0.0, combine: str = "sum"):
    """pandas DataFrame: max, mean and duration-matched area of |phi| per axis, per scheme
    (rad; drift in eps/omega), with the status and the number of cycles in the area."""
    import pandas as pd

    schemes = _schemes_list(schemes)
    h = catalogue_horizon(schemes)
    rows = []
    for s in schemes:
        m = scheme_metrics(s, (error,), rate=1.0, dwell=dwell, horizon=h, combine=combine)[error]
        row = {"scheme": _label(s), "positions": s.positions}
        for key in ("max", "mean", "area"):
            for a, v in zip("xyz", m[key]):
                row[f"{key} {a}"] = round(float(v), 4)
        row["area cycles"] = round(m["repeats"], 3)
        rows.append(row)
    return pd.DataFrame(rows).set_index("scheme")


def _label(s):
    from .plotting import scheme_label

    return scheme_label(s)


def component_table(schemes=None, dwell=0.0):
    """pandas DataFrame: max |phi| over the cycle (max over the 3 axes) per unit error
    component (rows :data:`ERROR_COMPONENTS`) and scheme (columns)."""
    import pandas as pd

    data = {}
    for s in _schemes_list(schemes):
        R = residual_components(s, 1.0, dwell)
        data[_label(s)] = np.round(np.abs(R).max(axis=(0, 1)), 4)
    return pd.DataFrame(data, index=list(ERROR_COMPONENTS))


def readings_table(sequences=None):
    """pandas DataFrame: max scale-factor residual (x, y, z) in units of pi for letter
    strings under the three readings (``schemes.md`` section 1), from the closed forms.
    Default strings: the sequences of options 1 and 2 of the catalogue."""
    import pandas as pd
    from .catalogue import get_scheme
    from .schemes import READINGS

    if sequences is None:
        sequences = [get_scheme("option1").sequence, get_scheme("option2").sequence]
    rows = []
    for seq in sequences:
        row = {"string": seq}
        for rd in ("imu", "base", "gimbal"):
            assert rd in READINGS
            try:
                m = scheme_metrics(Scheme.from_sequence(seq, reading=rd), ("scale",))["scale"]
                row[rd] = ", ".join(f"{x / math.pi:.4g}" for x in np.round(m["max"], 12))
            except ValueError as exc:
                row[rd] = f"not realisable ({exc})"
        rows.append(row)
    return pd.DataFrame(rows).set_index("string")


def profile_effect(scheme, accels_dps2, rate_dps: float = 10.0, dwell=0.0):
    """Max over positions and axes of |phi_trapezoid - phi_constant_rate| for a unit drift
    (rad per rad/s of drift, i.e. seconds), for each angular acceleration (deg/s^2), and
    the constant-rate maximum for reference. Returns (diff (len(accels),), ref)."""
    from .turntable import Turntable

    scheme = resolve_scheme(scheme)
    rate = math.radians(rate_dps)
    const = residual_curves(scheme, "drift", rate=rate, dwell=dwell)
    out = []
    for acc in accels_dps2:
        tt = Turntable.from_degrees(rate_dps, acc, 0.0)
        out.append(np.abs(profile_residual_curves(scheme, tt, "drift", dwell=dwell) - const).max())
    return np.array(out), float(np.abs(const).max())


def profile_effect_table(accels_dps2=(1, 2, 5, 10, 20, 50, 100), schemes=None,
                         rate_dps: float = 10.0):
    """pandas DataFrame: relative change of the max drift residual (percent of the
    constant-rate maximum) with the trapezoidal profile, per scheme and acceleration, plus
    the largest profile change of the scale-factor and installation residuals (rad)."""
    import pandas as pd
    from .turntable import Turntable

    rows = []
    for s in _schemes_list(schemes):
        d, ref = profile_effect(s, accels_dps2, rate_dps)
        row = {"scheme": _label(s)}
        for a, v in zip(accels_dps2, d):
            row[f"{a:g} deg/s²"] = round(100 * v / ref, 3)
        tt = Turntable.from_degrees(rate_dps, min(accels_dps2), 0.0)
        worst = max(np.abs(profile_residual_curves(s, tt, e) - residual_curves(s, e)).max()
                    for e in ("scale", "install"))
        row["scale/install change (rad)"] = "< 1e-10" if worst < 1e-10 else f"{worst:.2e}"
        rows.append(row)
    return pd.DataFrame(rows).set_index("scheme")


def _by_option(schemes):
    return {s.option: s for s in schemes if s.option is not None}


def claim4_table(schemes=None, dwell=0.0):
    """pandas DataFrame for claim 4 of ``schemes.md`` section 4 (attitude residuals):
    statement, what the code finds per option, verdict. Roles: 16-position = Option 2
    (Section 4's Scheme 1, ref [24]) and Option 1 (ref [20], Section 4.4); 32-position =
    Option 4; 64-position = Option 5. Units of pi (drift in eps/omega)."""
    import pandas as pd

    schemes = _schemes_list(schemes)
    by = _by_option(schemes)
    need = {1, 2, 4, 5}
    if not need <= set(by):
        raise ValueError("claim 4 needs options 1, 2, 4 and 5 in the catalogue")
    h = catalogue_horizon(schemes)
    met = {o: scheme_metrics(s, rate=1.0, dwell=dwell, horizon=h) for o, s in by.items()}
    opts = sorted(by)
    rows = []
    tol = 1e-9
    for err in ERRORS:
        mx = {o: met[o][err]["max"] for o in opts}
        mean = {o: met[o][err]["mean"] for o in opts}
        area = {o: met[o][err]["area"] for o in opts}
        same = np.allclose(mx[4], mx[5], rtol=1e-9, atol=tol)
        rows.append({"error": err, "statement": "max |phi| (x/y/z) of the 32- and 64-position "
                     "schemes are equal",
                     **{f"Option {o}": _pi3(mx[o]) for o in opts},
                     "verdict": "holds" if same else "does not hold"})
        parts = []
        for ref in (2, 1):
            smaller = [bool(mx[o][k] < mx[ref][k] - tol) for o in (4, 5) for k in (1, 2)]
            equal = [bool(abs(mx[o][k] - mx[ref][k]) <= tol) for o in (4, 5) for k in (1, 2)]
            word = ("smaller" if all(smaller) else "equal" if all(equal) else
                    "larger" if not any(smaller) and not any(equal) else "mixed")
            parts.append(f"vs Option {ref}: {word}")
        rows.append({"error": err, "statement": "their max on y and z is smaller than the "
                     "16-position scheme's", **{f"Option {o}": _pi3(mx[o]) for o in opts},
                     "verdict": "; ".join(parts)})
        for name, val in (("mean over positions", mean), ("duration-matched area", area)):
            best = []
            for k, a in enumerate("xyz"):
                lo = min(val[o][k] for o in opts)
                winners = [o for o in opts if val[o][k] <= lo + 1e-6 * max(1.0, lo)]
                best.append(f"{a}: " + ",".join(str(o) for o in winners))
            five_best = all(("5" in b.split(": ")[1].split(",")) for b in best)
            alone = all(b.split(": ")[1] == "5" for b in best)
            verdict = ("holds (Option 5 alone smallest on every axis)" if alone else
                       "partly (Option 5 ties for smallest on every axis)" if five_best else
                       "does not hold")
            rows.append({"error": err, "statement": f"64-position has the smallest average "
                         f"cumulative residual ({name})",
                         **{f"Option {o}": _pi3(val[o], 2) for o in opts},
                         "verdict": f"{verdict}; smallest: {'; '.join(best)}"})
    df = pd.DataFrame(rows)
    status = {f"Option {o}": by[o].status for o in opts}
    df.attrs["status"] = status
    return df


def residual_over_horizon(scheme, error: str = "drift", horizon: float | None = None,
                          samples: int = 16, dwell=0.0, combine: str = "sum"):
    """The residual curve inside the moves over a common rotation horizon, for figures.

    The cycle is repeated (continuing from the gimbal state it ends in) until ``horizon``
    rad of swept angle (default: :func:`catalogue_horizon`). Returns ``(x, phi)`` with ``x``
    the swept angle in units of 90 deg (so one unit is one move of a 90-degree scheme) and
    ``phi`` (len(x), 3). With ``rate = 1`` the swept angle is also the time. Dwell time is
    not on the x axis (its contribution, if any, is lumped at the positions).
    """
    scheme = resolve_scheme(scheme)
    h = catalogue_horizon() if horizon is None else float(horizon)
    rot = rotation_angle(scheme)
    reps = max(1, int(round(h / rot)))
    big = Scheme(name=scheme.name, moves=scheme.moves * reps, reading=scheme.reading,
                 status=scheme.status, option=scheme.option, aliases=scheme.aliases)
    xpos, phi = residual_dense(big, error, samples, 1.0, dwell) if combine == "sum" else (None, None)
    if combine != "sum":
        segs = residual_timeline(big, 1.0, 0.0, samples)
        t = np.concatenate([s[0] for s in segs])
        R = np.concatenate([s[1] for s in segs])
        return t / (0.5 * math.pi), combine_components(R, unit_error_vector(error), combine)
    swept = np.concatenate([[0.0], np.cumsum(np.abs(big.gimbal_path().delta))])
    k = np.minimum(np.floor(xpos).astype(int), big.positions - 1)
    frac = xpos - k
    x = (swept[k] + frac * (swept[k + 1] - swept[k])) / (0.5 * math.pi)
    return x, phi
