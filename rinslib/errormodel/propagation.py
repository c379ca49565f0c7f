"""Exact propagation of the error model along the turntable trajectory.

The forcing of every unit sensor-error parameter (:func:`unit_forcing`) is periodic with a
whole number of scheme cycles (:func:`forcing_period_cycles`); one period is integrated in
the modal coordinates of ``F`` along the rate profile (:func:`cycle_segments`: Gauss-
Legendre between the profile's corners, analytic during the dwells) and the rest follows
from a geometric sum (:func:`unit_responses`). :func:`propagate_reference` is the
independent step-by-step check. See :mod:`rinslib.errormodel` (the public entry point,
which re-exports every name of this module) for the method and its accuracy.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.linalg import expm

from ..quadrature import gauss_nodes
from ..schemes import Scheme
from ..terms import N_TERMS, TERMS
from ..turntable import Trajectory, Turntable, move_corners
from ..validation import positive_integer, positive_number
from .system import ErrorModel

__all__ = ["unit_forcing", "forcing_period_cycles",
           "cycle_segments", "Responses", "unit_responses", "unit_responses_all_starts",
           "propagate_reference",
           "estimate_linear_model", "estimate_output_grid", "output_step", "STEP_TOLERANCE"]

_CORE = [k for k, t in enumerate(TERMS) if not t.optional]
_OPTIONAL = [k for k, t in enumerate(TERMS) if t.optional]


def _blocks(pvec):
    """The column blocks, each integrated as if alone (the core terms exactly as without
    optional terms in the table): core, optional; with ``pvec`` one of the rows it uses."""
    if pvec is None:
        return [(_CORE, None)] + ([(_OPTIONAL, None)] if _OPTIONAL else [])
    rows = _CORE + [k for k in _OPTIONAL if np.any(pvec[k])]
    return [(rows, np.ascontiguousarray(pvec[rows]))]


def _require_scheme(scheme) -> Scheme:
    """``scheme`` itself if it is a :class:`~rinslib.schemes.Scheme`, else a TypeError
    (names are resolved at the edges: :func:`rinslib.catalogue.resolve_scheme`)."""
    if not isinstance(scheme, Scheme):
        raise TypeError(f"scheme must be a rinslib.schemes.Scheme, got {type(scheme).__name__} "
                        "(resolve names with rinslib.catalogue.resolve_scheme)")
    return scheme


# -- forcing along the turntable trajectory --------------------------------------------------
def unit_forcing(traj: Trajectory, model: ErrorModel, t, columns=None) -> np.ndarray:
    """The input ``u`` of every unit sensor-error parameter along the trajectory.

    ``u = (C_p^n dw^p, (C_p^n df^p)_E, (C_p^n df^p)_N)`` for a unit value of each constant
    term of :data:`rinslib.terms.TERMS` (SI): the term adds ``input`` (1, the true rate
    ``w_ip^p = C_n^p w_ie^n + w_bp^p`` or the specific force ``f^p = C_n^p (0, 0, g)`` along
    its ``input_axis``) to the output ``axis`` of its sensor, so its column is ``C_p^n e_axis
    input`` (static level base, ``C_b^n = I``, ``C_p^n = C_p^b``).

    Parameters
    ----------
    traj : rinslib.turntable.Trajectory
        The turntable trajectory (``C_p^b(t)``, ``w_bp^p(t)``).
    model : ErrorModel
        Site, gravity and Earth rate.
    t : array_like
        Times (s, >= 0).
    columns : sequence of int, optional
        Only these terms (indices into :data:`rinslib.terms.TERMS`), in this order.

    Returns
    -------
    numpy.ndarray
        ``U`` (len(t), 5, N_TERMS) (or len(columns)): rows ``(gyro E, N, U (rad/s), accel
        E, N (m/s^2))`` in n, per unit SI parameter.
    """
    t = np.asarray(t, dtype=float).ravel()
    C = traj.dcm(t)                                         # C_p^n = C_p^b (b = n)
    w = np.einsum("qji,j->qi", C, model.omega_ie_n) + traj.omega_p(t)
    f = C[:, 2, :] * model.gravity                          # C_n^p (0, 0, g)
    inputs = {"rate": w, "specific force": f}
    cols = list(range(N_TERMS)) if columns is None else list(columns)
    U = np.zeros((t.size, 5, len(cols)))
    for sensor, rows in (("gyro", slice(0, 3)), ("accel", slice(3, 5))):
        at = [c for c, k in enumerate(cols) if TERMS[k].sensor == sensor]
        if not at:
            continue
        ts = [TERMS[cols[c]] for c in at]
        X = C[:, :rows.stop - rows.start, [tm.axis for tm in ts]]           # C_p^n e_axis
        x = np.stack([np.ones(t.size) if tm.input == "1"
                      else inputs[tm.input][:, tm.input_axis] for tm in ts], axis=1)
        U[:, rows, at] = X * x[:, None, :]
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


_PIECE_CHUNK = 4096
"""Move pieces integrated at once by the cycle integration (long schemes in chunks)."""


def _build_cycles(traj, model, blocks, nodes=8, h_max=2.0, dtheta_max=0.2) -> list:
    """The cycle integrals of every column block (:func:`_blocks`), the forcing evaluated once."""
    lam, _, Vinv = model.modal
    W = Vinv @ model.G                                                  # (7, 5)
    k = forcing_period_cycles(traj)
    period = k * traj.cycle_time
    pieces, dwells = cycle_segments(traj, k, h_max, dtheta_max)
    s, w = gauss_nodes(nodes)
    used = sorted({c for cols, _ in blocks for c in cols})
    at = [[used.index(c) for c in cols] for cols, _ in blocks]

    def modal_forcing(times):
        U = unit_forcing(traj, model, times, used)
        out = []
        for ix, (_, pv) in zip(at, blocks):
            Ub = np.ascontiguousarray(U[..., ix])
            if pv is not None:
                Ub = Ub @ pv
            out.append(np.moveaxis(np.tensordot(W, Ub, axes=(1, 1)), 0, 1))
        return out

    Ps = [len(cols) if pv is None else pv.shape[-1] for cols, pv in blocks]
    L = pieces[:, 1] - pieces[:, 0]                                     # move pieces: Gauss
    tq = pieces[:, :1] + L[:, None] * s[None, :]                        # (Np, q)

    def integrate(sl):
        Bs = modal_forcing(tq[sl].ravel())
        ex = (np.exp(-lam[None, None, :] * tq[sl][..., None])
              * (L[sl, None] * w[None, :])[..., None])
        return [np.einsum("pqm,pqm...->pm...", ex, B.reshape(tq[sl].shape + (7, P)))
                for B, P in zip(Bs, Ps)]

    if len(pieces) <= _PIECE_CHUNK:  # every catalogue scheme: one pass
        piece_ints = integrate(slice(None))
    else:  # long schemes: bounded intermediates (the forcing is (pieces, nodes, 7, P))
        parts = [integrate(slice(i, i + _PIECE_CHUNK))
                 for i in range(0, len(pieces), _PIECE_CHUNK)]
        piece_ints = [np.concatenate([pt[b] for pt in parts]) for b in range(len(blocks))]
    Bds = (modal_forcing(dwells.mean(axis=1)) if len(dwells)
           else [np.zeros((0, 7, P)) for P in Ps])
    starts = np.concatenate([pieces[:, 0], dwells[:, 0]])
    ends = np.concatenate([pieces[:, 1], dwells[:, 1]])
    kind = np.concatenate([np.zeros(len(pieces), int), np.ones(len(dwells), int)])
    o = np.argsort(starts, kind="stable")
    cycles = []
    for piece_int, Bd, P in zip(piece_ints, Bds, Ps):
        dwell_int = _int_exp(lam, dwells[:, 0], dwells[:, 1])[..., None] * Bd  # analytic
        ints = np.concatenate([piece_int, dwell_int])[o]
        dB = np.concatenate([np.zeros((len(pieces), 7, P), complex), Bd.astype(complex)])[o]
        Icum = np.concatenate([np.zeros((1, 7, P), complex), np.cumsum(ints, axis=0)])
        cyc = _Cycle(period, starts[o], kind[o], Icum, dB, ends[o])
        cyc.model, cyc.nodes = model, (s, w)
        cycles.append(cyc)
    cycles[0].modal_forcing = modal_forcing
    return cycles


def _partials(cycles, tau: np.ndarray) -> list:
    """``int_0^tau exp(-lam s) W u(s) ds`` for tau in [0, period], (len, 7, P) per block."""
    c0 = cycles[0]
    lam = c0.model.modal[0]
    j = np.clip(np.searchsorted(c0.starts, tau, side="right") - 1, 0, len(c0.starts) - 1)
    outs = [cyc.Icum[j].copy() for cyc in cycles]
    a = c0.starts[j]
    tau_c = np.minimum(tau, c0.ends[j])
    dw = c0.kind[j] == 1
    if dw.any():
        e = _int_exp(lam, a[dw], tau_c[dw])[..., None]
        for out, cyc in zip(outs, cycles):
            out[dw] += e * cyc.dwell_B[j[dw]]
    mv = (~dw) & (tau_c > a)
    if mv.any():
        s, w = c0.nodes
        L = tau_c[mv] - a[mv]
        tq = a[mv][:, None] + L[:, None] * s[None, :]
        ex = np.exp(-lam[None, None, :] * tq[..., None]) * (L[:, None] * w[None, :])[..., None]
        for out, B in zip(outs, c0.modal_forcing(tq.ravel())):
            out[mv] += np.einsum("pqm,pqm...->pm...", ex, B.reshape(tq.shape + out.shape[1:]))
    for out, cyc in zip(outs, cycles):
        out[tau >= cyc.period] = cyc.Icum[-1]  # beyond the last segment (not a closed cycle)
    return outs


@dataclass
class Responses:
    """Unit responses of a scheme to the constant sensor-error terms (:data:`rinslib.terms.TERMS`).

    Parameters
    ----------
    scheme, turntable, model
        The inputs of :func:`unit_responses`.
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
            One parameter vector (P,) or several (K, P), SI (:data:`rinslib.terms.PARAMS`).

        Returns
        -------
        numpy.ndarray
            ``(T, 7)`` or ``(K, T, 7)``: m, m, m/s, m/s, rad, rad, rad.
        """
        p = np.asarray(pvec, dtype=float)
        if p.shape[-1] != self.Y.shape[-1]:
            raise ValueError(f"parameter vector must have {self.Y.shape[-1]} entries, got "
                             f"{p.shape[-1]}")
        return np.moveaxis(self.Y @ p.T, -1, 0) if p.ndim > 1 else self.Y @ p


DEFAULT_STEP = 10.0
"""The output step (s) when none is given: the divisor of any cycle nearest to it."""
STEP_TOLERANCE = 0.01
"""Largest relative change of a given output step ``dt`` made to divide the cycle (any other
step is refused, naming the nearest dividing steps; ``times=`` gives an arbitrary grid)."""
BYTES_PER_OUTPUT = 7 * 40
"""Peak bytes per output time, parameter column and kept array (``Y``, ``X``)."""
NOISE_BYTES_PER_OUTPUT = 4000
"""Peak bytes per output time of the noise covariance's complex intermediates."""
BYTES_PER_PIECE = 7 * 16 * 4
"""Peak bytes per move piece and parameter column of the cycle integration (7 complex
modes, about 4 arrays; the node intermediates bounded by chunks of 4096 pieces)."""
PIECE_COLUMNS_PER_S = 2.4e5
"""Assumed rate of the cycle integration, pieces times columns per second (measured 1.1e4
to 1.3e4 pieces per second with 24 columns)."""
OUTPUT_COLUMNS_PER_S = 1.2e6
"""Assumed rate of the geometric sums, outputs times columns per second (measured 6e4
outputs per second with 24 columns)."""


def _check_hours(hours) -> float:
    number = isinstance(hours, (int, float, np.integer, np.floating)) and \
        not isinstance(hours, (bool, np.bool_))
    if not (number and math.isfinite(hours) and hours > 0):
        raise ValueError(f"hours must be a positive number, got {hours!r}")
    return float(hours)


def output_step(period: float, dt: float | None = None) -> float:
    """The output step used for a requested ``dt``: the divisor of the period nearest to it.

    Parameters
    ----------
    period : float
        The cycle (or period) the step must divide (s).
    dt : float or None
        The requested step (s) > 0; None: the divisor nearest :data:`DEFAULT_STEP`.

    Returns
    -------
    float
        ``period / n`` with ``n = max(1, round(period / dt))`` (the default grid's rule).

    Raises
    ------
    ValueError
        If ``dt`` is not a finite number > 0, or the divisor differs from ``dt`` by more
        than :data:`STEP_TOLERANCE` (the message names the nearest dividing steps).
    """
    if dt is None:  # the default adapts to any period
        return period / max(1, round(period / DEFAULT_STEP))
    dt = positive_number(dt, "output step dt (s)")
    n = max(1, round(period / dt))
    step = period / n  # a whole number of output steps per cycle
    if abs(step - dt) > STEP_TOLERANCE * dt:
        k = period / dt
        lo, hi = max(1, math.floor(k)), max(1, math.ceil(k))
        near = sorted({period / hi, period / lo})
        raise ValueError(
            f"output step dt = {dt:g} s does not divide the {period:g} s cycle (the output "
            f"grid takes a whole number of steps per cycle): use a dividing step, e.g. "
            f"{' or '.join(f'{x:.6g} s' for x in near)}, or give the output times")
    return step


def _times(hours: float, period_hint: float, dt: float | None, force: bool = False):
    hours = _check_hours(hours)
    step = output_step(period_hint, dt)
    if hours * 3600.0 * (1 + 1e-12) < step:
        raise ValueError(f"the run ({hours:g} h = {hours * 3600.0:g} s) is shorter than one "
                         f"output step ({step:.6g} s): lengthen hours or shorten dt")
    n_t = math.floor(hours * 3600.0 * (1 + 1e-12) / step) + 1
    from ..validation import check_budget
    check_budget(estimate_output_grid(n_t), "the linear model", "hours or raise dt", force)
    return np.arange(0.0, hours * 3600.0 * (1 + 1e-12), step)


def estimate_output_grid(n_t: int, P: int = N_TERMS, keep_states: bool = True) -> dict:
    """Memory and time of the geometric sums and the noise covariance on ``n_t`` outputs.

    Parameters
    ----------
    n_t : int
        Output times.
    P : int
        Parameter columns.
    keep_states : bool
        ``X`` kept as well as ``Y``.

    Returns
    -------
    dict
        ``bytes`` (B), ``seconds`` (s), ``outputs``.
    """
    per = BYTES_PER_OUTPUT * P * (2 if keep_states else 1) + NOISE_BYTES_PER_OUTPUT
    return {"bytes": float(n_t) * per, "seconds": float(n_t) * P / OUTPUT_COLUMNS_PER_S,
            "outputs": int(n_t)}


def estimate_linear_model(scheme: Scheme, turntable: Turntable | None = None,
                          hours: float = 24.0, dt: float | None = None, times=None,
                          keep_states: bool = True, pvec_columns: int = N_TERMS) -> dict:
    """Memory and time of :func:`unit_responses` (and the statistics on it), without running:
    the move pieces of one forcing period and the output times.

    Parameters
    ----------
    scheme, turntable, hours, dt, times, keep_states
        As for :func:`unit_responses` (the step rule of :func:`output_step`).
    pvec_columns : int
        Parameter columns P (N_TERMS without ``pvec``).

    Returns
    -------
    dict
        ``bytes`` (peak memory, B), ``seconds`` (s), ``outputs`` (output times T),
        ``pieces`` (move pieces of one period), ``period_s``.

    Raises
    ------
    ValueError
        For bad inputs, as :func:`unit_responses`.
    """
    traj = Trajectory(_require_scheme(scheme), turntable or Turntable())
    k = forcing_period_cycles(traj)
    pieces = k * _pieces_per_cycle(traj)
    if times is None:
        hours = _check_hours(hours)
        step = output_step(traj.cycle_time, dt)
        n_t = math.floor(hours * 3600.0 * (1 + 1e-12) / step) + 1
    else:
        n_t = int(np.size(times))
    P = positive_integer(pvec_columns, "pvec_columns")
    est = estimate_output_grid(n_t, P, keep_states)
    est["bytes"] += pieces * BYTES_PER_PIECE * P
    est["seconds"] += pieces * P / PIECE_COLUMNS_PER_S
    est.update(pieces=int(pieces), period_s=k * traj.cycle_time)
    return est


def _pieces_per_cycle(traj: Trajectory, h_max: float = 2.0, dtheta_max: float = 0.2) -> int:
    """Move pieces of one cycle as :func:`cycle_segments` cuts them (vectorised count)."""
    tt = traj.turntable
    T = np.asarray(traj.move_time, dtype=float)
    peak, t1, _ = move_corners(traj.path.delta, tt.rate, tt.accel)
    peak, t1 = np.broadcast_to(peak, T.shape), np.broadcast_to(t1, T.shape)
    t1 = np.clip(t1, 0.0, T)
    lengths = [t1, np.clip(T - 2 * t1, 0.0, None), t1]
    n = 0
    for L in lengths:
        n += int(np.sum(np.where(L > 0, np.maximum(np.maximum(1, np.ceil(L / h_max)),
                                                   np.ceil(peak * L / dtheta_max)), 0)))
    return n


def _setup(scheme, turntable, model, hours, dt, times, pvec, keep_states, force):
    """Defaults, the trajectory, the pvec columns, the output times and the budget check."""
    from ..validation import check_budget
    turntable, model = turntable or Turntable(), model or ErrorModel()
    traj = Trajectory(_require_scheme(scheme), turntable)
    if pvec is not None:
        pvec = np.asarray(pvec, dtype=float).reshape(N_TERMS, -1)
    if times is None:
        times = _times(hours, traj.cycle_time, dt, force)
    times = np.asarray(times, dtype=float)
    if times.ndim != 1 or np.any(times < 0) or not np.all(np.isfinite(times)):
        raise ValueError("times must be a 1-D array of finite values >= 0 s")
    check_budget(estimate_linear_model(scheme, turntable, times=times, keep_states=keep_states,
                                       pvec_columns=N_TERMS if pvec is None else pvec.shape[-1]),
                 "the linear model", "hours, the scheme length or raise dt", force)
    return turntable, model, traj, pvec, times


def unit_responses(scheme: Scheme, turntable: Turntable | None = None, hours: float = 24.0,
                   model: ErrorModel | None = None, dt: float | None = None, times=None,
                   pvec=None, nodes: int = 8, keep_states: bool = True,
                   force: bool = False) -> Responses:
    """Exact responses of the error states to every unit sensor-error parameter (modal
    coordinates, one period integrated, a geometric sum; zero initial errors).

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The rotation scheme (resolve names with :func:`rinslib.catalogue.resolve_scheme`).
    turntable : rinslib.turntable.Turntable, optional
        Rate (rad/s), acceleration (rad/s^2), dwell (s); default :class:`Turntable`.
    hours : float
        Duration (h) of the default time grid.
    model : ErrorModel, optional
    dt : float or None
        Output step (s) of the default grid ``0, step, ... <= hours``: the cycle's divisor
        nearest ``dt`` (:func:`output_step`; None: nearest :data:`DEFAULT_STEP`).
    times : array_like, optional
        Output times (s) instead of the default grid (used as given).
    pvec : array_like, optional
        ``(N_TERMS, P)``: combine the parameters into P columns first (faster).
    nodes : int
        Gauss-Legendre nodes per move piece.
    keep_states : bool
        ``False`` computes the indicators ``Y`` only (``X`` is then ``None``).
    force : bool
        Run even beyond the budget of :func:`rinslib.validation.check_budget` (8 GiB, 1 h).

    Returns
    -------
    Responses
        ``X`` (T, 7, P) and ``Y`` (T, 7, P) with P = N_TERMS (or the columns of ``pvec``), SI.

    Raises
    ------
    ValueError
        For a bad ``hours``, a ``dt`` that does not divide the cycle, a run shorter than one
        output step, or bad ``times``.
    rinslib.validation.ResourceLimitError
        Before the work, if the estimate exceeds the budget and not ``force``.
    """
    turntable, model, traj, pvec, times = _setup(scheme, turntable, model, hours, dt, times,
                                                 pvec, keep_states, force)
    lam, V, _ = model.modal
    cycles = _build_cycles(traj, model, _blocks(pvec), nodes=nodes)
    terms = _modal_terms(cycles, lam, times)
    X = _block_states(cycles, terms, V) if keep_states else None
    Y = _block_states(cycles, terms, model.H @ V)
    cyc = cycles[0]
    resp = Responses(scheme, turntable, model, times, X, cyc.period)
    resp.__dict__["Y"] = Y
    return resp


def _modal_terms(cycles, lam, times) -> list:
    """Per block, modal ``z(t) = a(t) I_cycle + zt[inv]``: a = exp(lam t) S_n,
    zt = exp(lam tau) I(tau)."""
    Tc = cycles[0].period
    n = np.floor(times / Tc).astype(int)
    tau = times - n * Tc
    ut, inv = np.unique(np.round(tau, 9), return_inverse=True)
    r = np.exp(-lam * Tc)
    powers = np.vstack([np.ones(7), np.cumprod(np.tile(r, (n.max() + 1, 1)), axis=0)])
    S = np.vstack([np.zeros(7), np.cumsum(powers[:-1], axis=0)])        # S_n = sum_{m<n} r^m
    a = np.exp(lam[None, :] * times[:, None]) * S[n]                   # (T, 7)
    e = np.exp(lam[None, :] * ut[:, None])[..., None]
    return [(a, e * Itau, inv) for Itau in _partials(cycles, ut)]      # zt (U, 7, P)


def _states(cyc: _Cycle, terms, M, free=None):
    """``Re(M z(t))`` (T, rows, P), minus the free response of z0 if ``free = (e^{lam t}, z0)``;
    ``Re(c G) = [Re c, -Im c] [Re G; Im G]``, one real matmul (a complex one is 5x slower)."""
    a, zt, inv = terms
    blocks = [(a, cyc.Icum[-1])] + ([(-free[0], free[1])] if free is not None else [])
    G = [(M[:, :, None] * z[None, :, :]).transpose(1, 0, 2).reshape(7, -1) for _, z in blocks]
    first = (np.hstack([x for c, _ in blocks for x in (c.real, -c.imag)])
             @ np.vstack([x for g in G for x in (g.real, g.imag)]))
    second = np.einsum("sm,ump->usp", M, zt, optimize=True).real
    return first.reshape((len(a),) + second.shape[1:]) + second[inv]


def _block_states(cycles, terms, M, free=None):
    """:func:`_states` of the blocks side by side, in the memory layout of the first block's
    (so that sums over the parameters run as without the other blocks)."""
    first = _states(cycles[0], terms[0], M, free[0] if free else None)
    if len(cycles) == 1:
        return first
    P = [c.Icum.shape[-1] for c in cycles]
    shape = first.shape[:-1] + (sum(P),)
    order = np.argsort(first.strides)[::-1]                       # slowest axis first
    out = np.empty([shape[a] for a in order]).transpose(np.argsort(order))
    out[..., :P[0]] = first
    at = np.cumsum(P)
    for b in range(1, len(cycles)):
        out[..., at[b - 1]:at[b]] = _states(cycles[b], terms[b], M, free[b] if free else None)
    return out


def unit_responses_all_starts(scheme: Scheme, turntable: Turntable | None = None,
                              hours: float = 24.0, model: ErrorModel | None = None,
                              dt: float | None = None, starts=None, force: bool = False):
    """``(K, Responses)`` for navigation started at each cyclic stop ``K`` of ``starts``
    (default all; ``Y`` only), from one integration of the scheme at start 1: with ``F``
    constant, ``x_K(t) = x_1(t_K + t) - exp(F t) x_1(t_K)``, ``t_K`` the start of move K.
    Other arguments as :func:`unit_responses`."""
    if getattr(_require_scheme(scheme), "start", 1) != 1:
        raise ValueError(f"scheme {scheme.name!r} starts at stop {scheme.start}: give the "
                         "scheme at its catalogued start (start 1)")
    starts = list(range(1, scheme.positions + 1) if starts is None else starts)
    if not starts or any(isinstance(k, bool) or not isinstance(k, (int, np.integer))
                         or not 1 <= k <= scheme.positions for k in starts):
        raise ValueError(f"starts must be integers in 1..{scheme.positions}, got {starts!r}")
    turntable, model, traj, _, times = _setup(scheme, turntable, model, hours, dt, None,
                                              None, False, force)
    cycles = _build_cycles(traj, model, _blocks(None))
    lam, V, _ = model.modal
    HV, b = model.H @ V, np.exp(lam[None, :] * times[:, None])

    def one(k):
        tk = float(traj.move_start[k - 1])
        resp = Responses(scheme.with_start(k) if hasattr(scheme, "with_start") else scheme,
                         turntable, model, times, None, cycles[0].period)
        free = [(b, a0[0][:, None] * cyc.Icum[-1] + zt0[inv0[0]])      # z_1(t_K) (7, P)
                for cyc, (a0, zt0, inv0) in zip(cycles, _modal_terms(cycles, lam, np.array([tk])))]
        resp.__dict__["Y"] = _block_states(cycles, _modal_terms(cycles, lam, tk + times), HV,
                                           free)
        return k, resp

    return (one(k) for k in starts)


def propagate_reference(scheme: Scheme, turntable: Turntable | None = None,
                        hours: float = 1.0, model: ErrorModel | None = None, step: float = 1.0,
                        pvec=None, nodes: int = 8):
    """Independent step-by-step propagation (the check of :func:`unit_responses`).

    ``x_{k+1} = Phi x_k + sum_q w_q h exp(F h (1 - s_q)) G u(t_k + s_q h)`` with
    ``Phi = expm(F h)`` and Gauss-Legendre nodes ``s_q`` within each step.

    Parameters
    ----------
    scheme, turntable, model
        As for :func:`unit_responses`.
    hours : float
        Duration (h).
    step : float
        Step h (s).
    pvec : array_like, optional
        ``(N_TERMS, P)`` parameter combinations (default the unit parameters).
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
    hours, step = _check_hours(hours), positive_number(step, "step (s)")
    s, w = gauss_nodes(nodes)
    Phi = expm(model.F * step)
    E = np.stack([expm(model.F * step * (1 - sq)) @ model.G * (wq * step)
                  for sq, wq in zip(s, w)])                               # (q, 7, 5)
    nstep = int(round(hours * 3600 / step))
    tk = np.arange(nstep)[:, None] * step + s[None, :] * step
    U = unit_forcing(traj, model, tk.ravel())
    if pvec is not None:
        U = U @ np.asarray(pvec, dtype=float).reshape(N_TERMS, -1)
    U = U.reshape(nstep, len(s), 5, -1)
    inc = np.einsum("qij,kqj...->ki...", E, U)
    X = np.zeros((nstep + 1, 7, U.shape[-1]))
    for k in range(nstep):
        X[k + 1] = Phi @ X[k] + inc[k]
    return np.arange(nstep + 1) * step, X
