"""Rotation modulation of gyro errors: the attitude residuals of a scheme, per unit error.

This module is the analytical core of the paper's Sections 2.1 and 4 (Chen et al. 2026). It
holds physics only: the tables, claim checks and figures of the book built on it are in
:mod:`rinslib.report.residuals`. Every function that takes a scheme takes a
:class:`rinslib.schemes.Scheme` (resolve names with :func:`rinslib.get_scheme` first).

The sensor model, the attitude-error equation and the per-move closed forms (J, K, J2,
K2, L) are described and derived in :mod:`rinslib.closed_forms`; this module sums them
over the moves and dwells of a scheme. The generic operations on curves (combining
components, summaries, integrals: :func:`combine_components`, :func:`metric_summary`,
:func:`simpson`, :func:`abs_linear_integral`) are here too; :mod:`rinslib.velocity` uses them.

Start and axis assignment. Every function follows the scheme's cycle from its ``start``
(:meth:`rinslib.schemes.Scheme.gimbal_path`: positions 0..N are counted from the start,
row 0 = the navigation start) and its ``inner_axis``: the x-assignment results are the
y-assignment closed forms for the transformed error components, mapped back by ``T``
(:func:`rinslib.closed_forms.to_inner_axis`). For a cancelling scheme the cycle-mean
residual from start K is ``rbar - r(t_K)`` (:func:`cycle_mean_residual`).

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

import numpy as np

from .closed_forms import (ERROR_COMPONENTS, ERRORS, check_error, gyro_columns,
                           move_contributions, to_inner_axis, unit_error_vector)
from .quadrature import gauss_nodes
from .rotations import gimbal_dcm, gimbal_rate
from .schemes import Scheme
from .turntable import move_corners, profile_distance
from .validation import positive_integer

__all__ = [
    "require_scheme", "dwell_vector", "component_matrix",
    "residual_components", "residual_curves", "residual_dense", "scheme_metrics",
    "profile_residual_curves", "profile_effect", "rotation_angle", "metric_summary",
    "combine_components", "COMBINES", "residual_timeline", "time_area", "simpson",
    "abs_linear_integral", "repeat_to_horizon", "residual_over_horizon", "residual_integrals",
    "cycle_mean_residual",
]

COMBINES = ("sum", "rss")
"""Ways to combine error components: ``sum`` (all equal to 1) or ``rss`` (independent)."""


def combine_components(R: np.ndarray, e: np.ndarray, combine: str = "sum") -> np.ndarray:
    """Combine per-component curves with a unit error vector.

    Parameters
    ----------
    R : array (..., c)
        Curves per error component (any unit; last axis the components).
    e : array (c,)
        Unit error vector: which components are switched on (and, for ``sum``, by how much).
    combine : {"sum", "rss"}
        ``sum``: all selected components equal to 1 at once (the paper's "let all be
        equal"), ``R @ e``; ``rss``: root-sum-square over the selected components, i.e. the
        standard deviation of the curve for independent zero-mean errors of unit standard
        deviation (no sign).

    Returns
    -------
    numpy.ndarray, shape (...)
        The combined curve, in the unit of ``R``.
    """
    if combine == "sum":
        return R @ e
    if combine == "rss":
        return np.sqrt((R[..., e != 0] ** 2).sum(axis=-1))
    raise ValueError(f"unknown combine {combine!r}; known: {', '.join(COMBINES)}")


def metric_summary(curve: np.ndarray) -> dict:
    """Max and mean of ``|curve|`` per column."""
    a = np.abs(np.asarray(curve, dtype=float))
    return {"max": a.max(axis=0), "mean": a[1:].mean(axis=0)}


def simpson(t, y):
    """Composite Simpson rule on a uniform grid with an even number of intervals.

    Units: ``t`` (s).
    """
    h = (t[-1] - t[0]) / (len(t) - 1)
    w = np.ones(len(t))
    w[1:-1:2], w[2:-1:2] = 4.0, 2.0
    return h / 3.0 * np.tensordot(w, y, axes=(0, 0))


def abs_linear_integral(a, b, T):
    """Exact ``int_0^T |a + (b - a) t / T| dt`` of a linear segment, elementwise.

    Units: ``T`` (s).
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    same = a * b >= 0
    with np.errstate(divide="ignore", invalid="ignore"):
        cross = (a * a + b * b) / (2.0 * np.abs(a - b))
    return T * np.where(same, 0.5 * (np.abs(a) + np.abs(b)), np.nan_to_num(cross))

def require_scheme(scheme) -> Scheme:
    """Check that ``scheme`` is a :class:`~rinslib.schemes.Scheme` (the models take no names)."""
    if not isinstance(scheme, Scheme):
        raise TypeError(f"expected a rinslib Scheme, got {type(scheme).__name__} {scheme!r}; "
                        "resolve names with rinslib.get_scheme(name) or "
                        "rinslib.resolve_scheme(spec) first")
    return scheme


# -- per scheme ----------------------------------------------------------------------------
def dwell_vector(scheme: Scheme, dwell) -> np.ndarray:
    """The dwell after each position of a scheme.

    Parameters
    ----------
    scheme : Scheme
        The rotation scheme (N positions).
    dwell : float, array (N,) or None
        Dwell (s; with a unit rate, rad of ``omega T_dwell``), the same after every move or
        one per catalogued position (after move k of :attr:`~rinslib.schemes.Scheme.moves`);
        ``None`` uses each move's own dwell (0 where it has none).

    Returns
    -------
    numpy.ndarray, shape (N,)
        Dwell after each move of the cycle from the scheme's start (s), finite and >= 0
        (``ValueError`` otherwise).
    """
    require_scheme(scheme)
    n = scheme.positions
    if dwell is None:
        d = np.array([0.0 if m.dwell is None else m.dwell for m in scheme.moves])
    else:
        given = np.asarray(dwell)
        if given.dtype.kind not in "iuf" or given.shape not in ((), (1,), (n,)):
            raise ValueError(f"dwell must be a number or {n} numbers (s, one per position), "
                             f"got {dwell!r}")
        d = np.broadcast_to(given.astype(float), (n,)).copy()
        if not np.all(np.isfinite(d)) or np.any(d < 0):
            raise ValueError(f"dwell must be finite and >= 0 s, got {dwell!r}")
    return d if scheme.start == 1 else d[scheme.cycle_order()]


def component_matrix(scheme: Scheme, rate: float = 1.0, dwell=0.0) -> np.ndarray:
    """Per-position attitude increments per unit error component.

    Units: ``rate`` (rad/s), ``dwell`` (s); returns (rad).
    """
    require_scheme(scheme)
    p = scheme.gimbal_path()
    mc = move_contributions(p.alpha[:-1], p.beta[:-1], p.axis, p.delta, rate)
    G = mc.G.copy()
    G[..., 0:3] -= mc.C_end * dwell_vector(scheme, dwell)[:, None, None]
    return to_inner_axis(G, scheme.inner_axis)


def residual_components(scheme: Scheme, rate: float = 1.0, dwell=0.0) -> np.ndarray:
    """Cumulative attitude residual after positions 0..N per unit error component.

    Units: ``rate`` (rad/s), ``dwell`` (s); returns (rad).
    """
    G = component_matrix(scheme, rate, dwell)
    return np.concatenate([np.zeros((1, 3, 12)), np.cumsum(G, axis=0)])


def residual_integrals(scheme: Scheme, rate: float = 1.0, dwell=0.0):
    """The residual after every position and its exact time integral over every position.

    ``psi_k = int phi dt`` over move k and the dwell after it: ``phi_{k-1} T_k +
    int_0^T int_0^t phi_dot`` (the closed forms J2, K2) ``+ phi_end dwell_k - C_stop eps
    dwell_k**2 / 2`` (the drift grows linearly during the dwell).

    Units: ``rate`` (rad/s), ``dwell`` (s); returns ``phi`` (rad), ``durations`` (s).
    """
    require_scheme(scheme)
    p = scheme.gimbal_path()
    n = scheme.positions
    dw = dwell_vector(scheme, dwell)
    mc = move_contributions(p.alpha[:-1], p.beta[:-1], p.axis, p.delta, rate)
    T = mc.duration
    G2 = gyro_columns(mc.J2, mc.K2)            # (n, 3, 12) double integral of phi_dot
    phi = np.zeros((n + 1, 3, 12))
    psi = np.zeros((n, 3, 12))
    for k in range(n):
        end_move = phi[k] + mc.G[k]
        drift_dwell = np.zeros((3, 12))
        drift_dwell[:, 0:3] = -mc.C_end[k]
        psi[k] = phi[k] * T[k] + G2[k] + end_move * dw[k] + drift_dwell * dw[k] ** 2 / 2
        phi[k + 1] = end_move + drift_dwell * dw[k]
    ax = scheme.inner_axis
    return to_inner_axis(phi, ax), to_inner_axis(psi, ax), T + dw


def cycle_mean_residual(scheme: Scheme, rate: float = 1.0, dwell=0.0) -> np.ndarray:
    """The exact time mean of the attitude residual over one cycle, from the scheme's start.

    ``rbar = (1 / T_cycle) int_0^T_cycle phi dt`` per unit error component (closed forms,
    :func:`residual_integrals`). For a cancelling scheme (the residual returns to 0 after a
    cycle) the mean from start K is ``rbar_1 - r(t_K)``, ``r(t_K)`` the start-1 residual
    when move K begins (row K-1 of :func:`residual_components`); a mean residual acts on the
    navigation as an initial attitude error ``-rbar`` (:func:`rinslib.studies.cycle_residuals`).

    Units: ``rate`` (rad/s), ``dwell`` (s); returns (rad).
    """
    _, psi, dur = residual_integrals(scheme, rate, dwell)
    return psi.sum(axis=0) / dur.sum()


def residual_curves(scheme: Scheme, error: str = "drift", rate: float = 1.0, dwell=0.0,
                    combine: str = "sum") -> np.ndarray:
    """Cumulative attitude residual after positions 0..N for a unit error.

    Parameters
    ----------
    scheme : Scheme
        The rotation scheme (N positions).
    error : {"drift", "scale", "install"}
        The unit error (see the module docstring).
    rate : float
        Constant turntable rate (rad/s); with the default 1 the drift residual is in units
        of eps/omega.
    dwell : float, array (N,) or None
        Dwell after each move (s), see :func:`dwell_vector`.
    combine : {"sum", "rss"}
        See :func:`combine_components`.

    Returns
    -------
    numpy.ndarray, shape (N+1, 3)
        ENU attitude residual (rad) after each position, row 0 = 0.
    """
    check_error(error)
    return combine_components(residual_components(scheme, rate, dwell),
                              unit_error_vector(error), combine)


def residual_dense(scheme: Scheme, error: str = "drift", samples: int = 16, rate: float = 1.0,
                   dwell=0.0):
    """The residual of a unit error inside the moves too (the dwell lumped at the positions).

    Units: ``rate`` (rad/s), ``dwell`` (s); returns ``phi`` (rad).
    """
    check_error(error)
    require_scheme(scheme)
    samples = positive_integer(samples, "samples")
    p = scheme.gimbal_path()
    base = residual_curves(scheme, error, rate, dwell)
    f = np.arange(1, samples + 1) / samples
    e = unit_error_vector(error)
    xs, ph = [np.array([0.0])], [base[:1]]
    for k in range(scheme.positions):
        mc = move_contributions(p.alpha[k], p.beta[k], p.axis[k], p.delta[k] * f, rate)
        xs.append(k + f)
        ph.append(base[k] + to_inner_axis(mc.G, scheme.inner_axis) @ e)
        ph[-1][-1] = base[k + 1]
    return np.concatenate(xs), np.concatenate(ph)


def rotation_angle(scheme: Scheme) -> float:
    """Total swept gimbal angle of one cycle.

    Units: returns (rad).
    """
    return float(np.abs(require_scheme(scheme).gimbal_path().delta).sum())


def residual_timeline(scheme: Scheme, rate: float = 1.0, dwell=0.0, samples: int = 32):
    """The residual per error component as a function of time, move by move, dwell by dwell.

    Units: ``rate`` (rad/s), ``dwell`` (s); returns (m; s; rad).
    """
    require_scheme(scheme)
    m = positive_integer(samples, "samples")
    if m < 2 or m % 2:
        raise ValueError(f"samples must be an even number >= 2, got {samples}")
    p = scheme.gimbal_path()
    n = scheme.positions
    dw = dwell_vector(scheme, dwell)
    f = np.arange(1, m + 1) / m
    k = np.repeat(np.arange(n), m)
    mc = move_contributions(p.alpha[k], p.beta[k], p.axis[k], p.delta[k] * np.tile(f, n), rate)
    Gf = to_inner_axis(mc.G, scheme.inner_axis).reshape(n, m, 3, 12)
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
            slope = to_inner_axis(slope, scheme.inner_axis)
            tt = np.array([0.0, 0.5, 1.0]) * dw[j]
            segs.append((t0 + tt, mid[None] + slope[None] * tt[:, None, None]))
            mid = mid + slope * dw[j]
            t0 += dw[j]
        start = mid
    return segs


def _exact_area(scheme, e, rate, dwell, grid: int = 64, iters: int = 44):
    """Exact ``int |phi_i| dt`` over one cycle for the linear combination ``e`` (12,).

    On a move, ``F(tau) = phi_start tau + int_0^tau int_0^t phi_dot`` (the closed forms
    J2, K2 at the partial angle) is the antiderivative of phi; the zero crossings of each
    component are bracketed on a grid of ``grid`` points and refined by bisection, then
    ``int |phi| = sum |F(b) - F(a)|`` between crossings. Dwell segments are linear.
    """
    p = scheme.gimbal_path()
    n = scheme.positions
    dw = dwell_vector(scheme, dwell)
    ax = scheme.inner_axis
    base = residual_components(scheme, rate, dwell) @ e          # (n+1, 3) after dwells
    T = np.abs(p.delta) / rate

    def phi_F(k, f):
        mc = move_contributions(p.alpha[k], p.beta[k], p.axis[k], p.delta[k] * f, rate,
                                parts=("J2", "K2"))
        ph = base[k] + to_inner_axis(mc.G, ax) @ e
        F = base[k] * (T[k] * f)[..., None] + to_inner_axis(gyro_columns(mc.J2, mc.K2), ax) @ e
        return ph, F

    f = np.arange(1, grid + 1) / grid
    kk = np.repeat(np.arange(n), grid)
    mcg = move_contributions(p.alpha[kk], p.beta[kk], p.axis[kk], p.delta[kk] * np.tile(f, n),
                             rate, parts=())
    ph = base[kk] + to_inner_axis(mcg.G, ax) @ e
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
        pm = base[kb] + to_inner_axis(mcb.G, ax) @ e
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
        end_move = base[:-1] + to_inner_axis(mc.G, ax) @ e
        area += abs_linear_integral(end_move, base[1:], dw[:, None]).sum(axis=0)
    return area


def time_area(scheme: Scheme, error: str = "drift", rate: float = 1.0, dwell=0.0,
              combine: str = "sum", samples: int = 64) -> np.ndarray:
    """Time integral of ``|phi_i(t)|`` over one cycle, per axis.

    Units: ``rate`` (rad/s), ``dwell`` (s).
    """
    check_error(error)
    require_scheme(scheme)
    e = unit_error_vector(error)
    positive_integer(samples, "samples")  # checked even where the exact area needs none
    if combine == "sum":
        return _exact_area(scheme, e, rate, dwell)
    return sum(simpson(t, np.abs(combine_components(R, e, combine)))
               for t, R in residual_timeline(scheme, rate, dwell, samples))


def scheme_metrics(scheme: Scheme, errors=ERRORS, rate: float = 1.0, dwell=0.0,
                   horizon: float | None = None, combine: str = "sum") -> dict:
    """Max, mean and duration-matched area of the cumulative residual per error and axis.

    The cycle is replicated to a common rotation horizon for the area: the paper's
    normalisation ("the cumulative error region of the 16-position should be doubled").

    Parameters
    ----------
    scheme : Scheme
        The rotation scheme (N positions).
    errors : tuple of str
        Unit errors among :data:`ERRORS`.
    rate : float
        Constant turntable rate (rad/s).
    dwell : float, array (N,) or None
        Dwell after each move (s), see :func:`dwell_vector`.
    horizon : float, optional
        Common rotation horizon (rad of swept angle); default one cycle.
    combine : {"sum", "rss"}
        See :func:`combine_components`.

    Returns
    -------
    dict
        ``{error: {"max": (3,), "mean": (3,), "area": (3,), "repeats": r}}``: ``max`` and
        ``mean`` of ``|phi|`` (rad, ENU) over the positions (:func:`metric_summary`),
        ``area`` the time integral ``int |phi| dt`` (rad s, :func:`time_area`) over ``r =
        horizon / rotation_angle(scheme)`` cycles.
    """
    require_scheme(scheme)
    R = residual_components(scheme, rate, dwell)
    rep = 1.0 if horizon is None else float(horizon) / rotation_angle(scheme)
    out = {}
    for err in errors:
        check_error(err)
        m = metric_summary(combine_components(R, unit_error_vector(err), combine))
        m["area"] = time_area(scheme, err, rate, dwell, combine) * rep
        m["repeats"] = rep
        out[err] = m
    return out


# -- acceleration phase (trapezoidal profile), numerically ---------------------------------
def profile_residual_curves(scheme: Scheme, turntable, error: str = "drift", nodes: int = 48,
                            dwell=0.0) -> np.ndarray:
    """Residual after positions 0..N with the turntable's trapezoidal rate profile.

    Numerical (Gauss-Legendre in time on each phase of :func:`rinslib.turntable.move_corners`:
    acceleration, cruise, deceleration). Scale-factor and installation terms do not depend
    on the profile (w dt = u d angle); they are computed here as a check.

    Units: ``turntable`` (rad/s; rad/s^2), ``dwell`` (s); returns (rad).
    """
    check_error(error)
    require_scheme(scheme)
    p = scheme.gimbal_path()
    r, acc = turntable.rate, turntable.accel
    x, wq = gauss_nodes(nodes)
    e = unit_error_vector(error)
    inc = np.zeros((scheme.positions, 3))
    dw = dwell_vector(scheme, dwell)
    for k in range(scheme.positions):
        d = p.delta[k]
        _, t1, T = move_corners(d, r, acc)
        edges = [0.0, t1, T - t1, T]
        ts, ws = [], []
        for lo, hi in zip(edges[:-1], edges[1:]):
            if hi > lo:
                ts.append(lo + (hi - lo) * x)
                ws.append((hi - lo) * wq)
        t, wt = np.concatenate(ts), np.concatenate(ws)
        sdist, rate_t, _ = profile_distance(t, d, r, acc)
        sg = math.copysign(1.0, d)
        outer = p.axis[k] == 0
        if outer:
            al, be = p.alpha[k] + sg * sdist, np.full_like(t, p.beta[k])
        else:
            al, be = np.full_like(t, p.alpha[k]), p.beta[k] + sg * sdist
        om = gimbal_rate(sg * rate_t * outer, be, sg * rate_t * (not outer), p.inner_axis)
        C = gimbal_dcm(al, be, p.inner_axis)
        J = np.einsum("q,qij->ij", wt, C)
        K = np.einsum("q,qij,ql->ijl", wt, C, om)
        g = gyro_columns(J, K)
        g[:, 0:3] -= gimbal_dcm(p.alpha[k + 1], p.beta[k + 1], p.inner_axis) * dw[k]
        inc[k] = g @ e
    return np.vstack([np.zeros(3), np.cumsum(inc, axis=0)])


def profile_effect(scheme: Scheme, accels, rate: float, dwell=0.0):
    """How much the trapezoidal profile changes the drift residual, per acceleration.

    Units: ``accels`` (rad/s^2), ``rate`` (rad/s), ``dwell`` (s); returns ``ref`` (s).
    """
    from .turntable import Turntable

    require_scheme(scheme)
    const = residual_curves(scheme, "drift", rate=rate, dwell=dwell)
    out = []
    for acc in accels:
        tt = Turntable(rate=rate, accel=acc, dwell=0.0)
        out.append(np.abs(profile_residual_curves(scheme, tt, "drift", dwell=dwell) - const).max())
    return np.array(out), float(np.abs(const).max())



# -- repeated cycles -----------------------------------------------------------------------
def repeat_to_horizon(scheme: Scheme, horizon: float) -> Scheme:
    """The cycle repeated (continuing from the gimbal state it ends in) to a rotation horizon.

    Units: ``horizon`` (rad).
    """
    require_scheme(scheme)
    reps = max(1, int(round(float(horizon) / rotation_angle(scheme))))
    return Scheme(name=scheme.name, moves=scheme.moves * reps, reading=scheme.reading,
                  status=scheme.status, option=scheme.option, aliases=scheme.aliases,
                  inner_axis=scheme.inner_axis, start=scheme.start)


def residual_over_horizon(scheme: Scheme, error: str, horizon: float, samples: int = 16,
                          dwell=0.0, combine: str = "sum"):
    """The residual curve inside the moves over a common rotation horizon.

    The cycle is repeated by :func:`repeat_to_horizon`. With ``rate = 1`` the swept angle is
    also the time. Dwell time is not on the x axis (its contribution, if any, is lumped at
    the positions; the ``rss`` curve is computed without dwells).

    Units: ``horizon`` (rad), ``dwell`` (s); returns ``phi`` (rad).
    """
    big = repeat_to_horizon(scheme, horizon)
    if combine != "sum":
        segs = residual_timeline(big, 1.0, 0.0, samples)
        t = np.concatenate([s[0] for s in segs])
        R = np.concatenate([s[1] for s in segs])
        return t / (0.5 * math.pi), combine_components(R, unit_error_vector(error), combine)
    xpos, phi = residual_dense(big, error, samples, 1.0, dwell)
    swept = np.concatenate([[0.0], np.cumsum(np.abs(big.gimbal_path().delta))])
    k = np.minimum(np.floor(xpos).astype(int), big.positions - 1)
    frac = xpos - k
    x = (swept[k] + frac * (swept[k + 1] - swept[k])) / (0.5 * math.pi)
    return x, phi
