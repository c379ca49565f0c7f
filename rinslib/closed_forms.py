"""Closed forms of one turntable move: sympy integrals of the modulated gyro errors.

The per-move layer of the paper's Sections 2.1 and 4 (Chen et al. 2026): the integrals
of the attitude (and, for :mod:`rinslib.velocity`, the velocity) error over one move at
constant rate, derived with sympy and lambdified to numpy. The per-scheme residuals
built on them are in :mod:`rinslib.modulation`.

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

(:data:`rinslib.terms.MISALIGNMENT_ORDER`, with the matrix built by
:func:`rinslib.sensors.misalignment_matrix`; the convention's one owner is the term table,
:mod:`rinslib.terms`). A "unit
installation error" means all six angles equal to 1 rad (the paper's "to simplify, let ...
be equal"); since the problem is linear, any other choice is a combination of the twelve
columns of :data:`ERROR_COMPONENTS` (:func:`rinslib.modulation.component_matrix`).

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

Axis assignment. The forms are derived for the inner axis along base y. For a scheme whose
inner axis lies along base x, ``C_p^b,x = T C_p^b,y T^T`` and ``w_bp^p,x = T w_bp^p,y``
(``T = Rz(-90 deg)``, :func:`rinslib.rotations.inner_axis_transform`), so
``dphi_x(eps, M) = T dphi_y(T^T eps, T^T M T)`` for ``M = dKg + dAg``: the x results are the
y results for the transformed error components (:func:`component_transform`), mapped back
by ``T`` (:func:`to_inner_axis`). Nothing is derived twice.

``K`` does not depend on the rate or on the rate profile (``w dt = u d(angle)``); ``J`` does.
The integrals use ``s**2 = 1``. They are lambdified to numpy (:func:`move_contributions`) and
checked in the tests against an independent numerical quadrature along
:class:`rinslib.turntable.Trajectory`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .rotations import conjugate, gimbal_dcm, inner_axis_transform
from .terms import TERMS  # the one table of terms (and of the dA convention)
from .validation import positive_number


class _Sympy:
    """sympy, imported on first use (the derivation needs it; importing rinslib does not)."""

    def __getattr__(self, name):
        import sympy

        return getattr(sympy, name)


sp = _Sympy()

__all__ = [
    "ERRORS", "ERROR_COMPONENTS", "check_error", "unit_error_vector", "ClosedForms", "derive",
    "numeric_forms", "MoveContributions", "gyro_columns", "move_contributions", "GRID_MOVES",
    "grid_contributions", "closed_move_integrals", "unit_increment", "component_transform",
    "to_inner_axis",
]

ERRORS = ("drift", "scale", "install")
"""The three unit gyro errors of the paper's Section 4: drift, scale factor, installation."""
_GYRO_TERMS = tuple(t for t in TERMS if t.sensor == "gyro" and t.symbol)
ERROR_COMPONENTS = tuple(t.symbol for t in _GYRO_TERMS)
"""The twelve gyro error components (the gyro terms of :data:`rinslib.terms.TERMS` with a
closed-form symbol), the columns of :func:`gyro_columns` and of
:func:`rinslib.modulation.component_matrix`: drift (rad/s), scale factor (1) and the six
installation angles (rad, ``MISALIGNMENT_ORDER``)."""
_SLICES = {}
for _err, _group in zip(ERRORS, ("gyro bias", "gyro scale factor", "gyro installation")):
    _ix = [k for k, t in enumerate(_GYRO_TERMS) if t.group == _group]
    _SLICES[_err] = slice(_ix[0], _ix[-1] + 1)
_AXIS_NAMES = ("outer", "inner")


def unit_error_vector(error: str) -> np.ndarray:
    """The 12-component unit error of one of :data:`ERRORS`."""
    check_error(error)
    e = np.zeros(len(ERROR_COMPONENTS))
    e[_SLICES[error]] = 1.0
    return e


def check_error(error: str) -> str:
    """Check the name of a unit gyro error."""
    if error not in ERRORS:
        raise ValueError(f"unknown error type {error!r}; known: {', '.join(ERRORS)}")
    return error


# -- symbolic derivation ---------------------------------------------------------------------
@dataclass(frozen=True)
class ClosedForms:
    """The sympy closed forms of one move (see the module docstring).

    Attributes
    ----------
    symbols : tuple of sympy.Symbol
        ``(alpha_0, beta_0, theta, s, omega)``: start gimbal angles (rad), swept angle (rad,
        > 0), sense (+-1) and constant rate (rad/s, > 0).
    forms : dict
        ``forms[axis][name]`` with axis ``"outer"`` or ``"inner"`` and name in J (s), K (1),
        J2 (s^2), K2 (s), L (s) (sympy Matrix or nested lists), plus ``C`` (``C_p^b`` during
        the move, frame p to b) and ``u`` (rotation axis in p).
    """

    symbols: tuple
    forms: dict

    def latex(self, axis: str, name: str, component=None) -> str:
        """LaTeX of one closed form, or of one entry/slice of it."""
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
def numeric_forms() -> dict:
    """The closed forms of :func:`derive` lambdified to numpy (cached).

    Units: returns (rad; rad/s).
    """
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

    Attributes
    ----------
    J : (M, 3, 3)
        ``int C_p^b dt`` (s).
    K : (M, 3, 3, 3)
        ``int C_ij w_l dt`` (1).
    J2 : (M, 3, 3)
        ``int_0^T int_0^t C dtau dt`` (s^2).
    K2 : (M, 3, 3, 3)
        ``int_0^T int_0^t C_ij w_l dtau dt`` (s).
    L : (M, 2, 3, 3)
        ``int C_ij C_2l dt`` (s), rows i east, north.
    C_end : (M, 3, 3)
        ``C_p^b`` at the stop after the move (p to the ENU base frame b).
    duration : (M,) s.
    G : (M, 3, 12)
        Attitude increment (rad, ENU) of the move per unit of each of the twelve
        :data:`ERROR_COMPONENTS` (drift per rad/s, the others per unit / per rad).

    The properties ``drift``, ``scale``, ``install`` (M, 3) are the increments for the unit
    errors of :data:`ERRORS` (``drift`` in rad per rad/s of drift on every gyro; multiply by
    the drift in rad/s).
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
        """The attitude increment per rad/s of drift on all three gyros."""
        return self.G[..., 0:3].sum(axis=-1)

    @property
    def scale(self):
        """The attitude increment for a unit scale factor on all three gyros.

        Units: returns (rad).
        """
        return self.G[..., 3:6].sum(axis=-1)

    @property
    def install(self):
        """The attitude increment for all six installation angles equal to 1 rad.

        Units: returns (rad).
        """
        return self.G[..., 6:12].sum(axis=-1)


def gyro_columns(J, K) -> np.ndarray:
    """Attitude increment per unit gyro error component from the integrals J and K.

    Units: ``J`` (s); returns (rad).
    """
    cols = [-J[..., :, t.axis] if t.input == "1" else -K[..., :, t.axis, t.input_axis]
            for t in _GYRO_TERMS]
    return np.stack(cols, axis=-1)


_PARTS = ("J", "K", "J2", "K2", "L")


def move_contributions(alpha0, beta0, axis, delta, rate: float = 1.0,
                       parts=_PARTS) -> MoveContributions:
    """Closed-form contributions of moves at constant rate, from gimbal angles (alpha0, beta0).

    This is the contribution table the scheme design search uses: the increments of every
    residual for a gimbal state and a move. Arguments broadcast.

    Units: ``alpha0, beta0`` (rad), ``delta`` (rad), ``rate`` (rad/s); returns (s).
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
    rate = positive_number(rate, "turntable rate (rad/s)")
    fns = numeric_forms()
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
    G = gyro_columns(out["J"], out["K"])
    return MoveContributions(C_end=gimbal_dcm(a1, b1), duration=th / rate, G=G, **out)


GRID_MOVES = ((0, 0.5 * math.pi), (0, -0.5 * math.pi), (0, math.pi), (0, -math.pi),
              (1, 0.5 * math.pi), (1, -0.5 * math.pi), (1, math.pi), (1, -math.pi))
"""The moves of the 90-degree grid: (axis, signed increment in rad), +-90 and +-180 deg on
the outer (0) and the inner (1) gimbal."""


def grid_contributions(rate: float = 1.0, moves=GRID_MOVES):
    """Precomputed contribution table on the 90-degree gimbal grid.

    Contributions depend on the gimbal angles modulo 360 deg only, so this table serves any
    search on the 90-degree grid.

    Units: ``rate`` (rad/s).
    """
    ang = np.arange(4) * 0.5 * math.pi
    ax = np.array([m[0] for m in moves])
    d = np.array([m[1] for m in moves], dtype=float)
    A, B, M = np.meshgrid(ang, ang, np.arange(len(moves)), indexing="ij")
    return ang, tuple(moves), move_contributions(A, B, ax[M], d[M], rate)


def closed_move_integrals(path, rate: float = 1.0):
    """Closed-form drop-in for :func:`rinslib.quadrature.move_integrals`.

    Units: ``rate`` (rad/s); returns ``J`` (rad).
    """
    mc = move_contributions(path.alpha[:-1], path.beta[:-1], path.axis, path.delta, rate,
                            parts=())
    ax = path.inner_axis  # the y-assignment forms, conjugated by T for an x-assigned path
    return conjugate(mc.J * rate, ax, 2), conjugate(mc.K, ax, 3)


# -- symbolic unit increments ---------------------------------------------------------------
@lru_cache(maxsize=None)
def unit_increment(axis: str, error: str):
    """The attitude increment of one move for a unit error, simplified (sympy)."""
    check_error(error)
    if axis not in _AXIS_NAMES:
        raise ValueError(f"axis must be 'outer' or 'inner', got {axis!r}")
    f = derive().forms[axis]
    if error == "drift":
        v = -f["J"] * sp.Matrix([1, 1, 1])
    elif error == "scale":
        v = sp.Matrix([-sum(f["K"][i][j][j] for j in range(3)) for i in range(3)])
    else:
        v = sp.Matrix([-sum(f["K"][i][t.axis][t.input_axis] for t in _GYRO_TERMS[_SLICES[error]])
                       for i in range(3)])
    return v.applyfunc(lambda e: sp.factor_terms(sp.trigsimp(e)))


# -- axis assignment ------------------------------------------------------------------------
def component_transform(inner_axis: str = "y") -> np.ndarray:
    """The map of the twelve gyro error components under an axis assignment.

    For ``T`` = :func:`rinslib.rotations.inner_axis_transform`, the error of an x-assigned
    scheme, drift ``eps`` and ``M = dKg + dAg``, acts as the drift ``T^T eps`` and the matrix
    ``T^T M T`` of the y assignment (the module docstring).
    """
    T = inner_axis_transform(inner_axis)
    n = len(_GYRO_TERMS)
    Q = np.zeros((n, n))
    bias = [k for k, t in enumerate(_GYRO_TERMS) if t.input == "1"]        # drift: T^T eps
    Q[np.ix_(bias, bias)] = T.T[np.ix_([_GYRO_TERMS[k].axis for k in bias],
                                       [_GYRO_TERMS[k].axis for k in bias])]
    mat = [(k, t.axis, t.input_axis) for k, t in enumerate(_GYRO_TERMS) if t.input != "1"]
    for c, i, j in mat:                                                   # M: T^T M T
        M = np.zeros((3, 3))
        M[i, j] = 1.0
        My = T.T @ M @ T
        Q[[k for k, _, _ in mat], c] = [My[a, b] for _, a, b in mat]
    return Q


def to_inner_axis(G, inner_axis: str = "y") -> np.ndarray:
    """Per-component attitude terms of the y assignment mapped to an axis assignment."""
    if inner_axis == "y":
        return G
    T, Q = inner_axis_transform(inner_axis), component_transform(inner_axis)
    return np.einsum("ij,...jk,kl->...il", T, np.asarray(G, dtype=float), Q)
