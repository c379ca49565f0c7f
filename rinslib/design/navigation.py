"""Per-term navigation objectives of candidate sequences: the cycle-mean residual, exactly.

After the forcing of a constant sensor error cancels over the cycle, what sets the 24 h
error of a rotating INS on a static base is the **time mean of the residual over the
cycle** and, near the Schuler resonance, the periodic remainder. Both are computed here for
every constant error term (:data:`rinslib.terms.PARAMS`) and many letter sequences at once,
from a per-``(a, b, letter)`` table.

The residual and its mean
-------------------------
With the unit forcing ``u(t)`` of :func:`rinslib.errormodel.unit_forcing` (rows gyro
E, N, U in rad/s, accelerometer E, N in m/s^2, in n = b; ``phi_dot = -u_gyro``,
``dv_dot = +u_accel`` besides the Earth-rate and Schuler couplings), the residual is
``r(t) = int_0^t u ds`` (gyro rows: ``-phi``, rad; accelerometer rows: velocity, m/s, per
SI unit of the term) and its cycle mean

    rbar = (1/T) int_0^T r dt = (1/T) int_0^T (T - s) u(s) ds.

Over a cycle of moves k = 1..N (duration ``T_k``, then a dwell ``D_k``) the forcing of a
move depends only on the gimbal state before it and the letter, so with the per-move
integrals ``G = int_0^{T_k} u``, ``M = int_0^{T_k} (T_k - s) u ds`` and the constant dwell
forcing ``u_d``, tabulated once per move set and timing (:func:`nav_table`: Gauss-Legendre
per phase of the trapezoidal rate profile, exact to rounding for these smooth integrands),

    R_k = sum_{j<k} (G_j + u_d,j D_j)                         (residual before move k)
    T rbar = sum_k [R_k T_k + M_k + (R_k + G_k) D_k + u_d,k D_k^2 / 2].

Starting at stop K (:attr:`rinslib.schemes.Scheme.start`) shifts the time origin to ``t_K``:
the mean becomes ``rbar - R_K`` (plus ``(t_K / T) r(T)`` for a term that does not cancel over
the cycle, ``r(t + T) = r(t) + r(T)``).

What the mean does (the static-base model, exact)
-------------------------------------------------
For ``x_dot = F x + G u`` (:mod:`rinslib.errormodel`) with ``r(0) = 0`` and ``r = rbar +
p(t)``, integrating by parts,

    x(t) = (exp(F t) - I) G rbar + G r(t) + int_0^t F exp(F (t - s)) G p(s) ds.

The position rows have no input (``H_pos G = 0``), so the position error is **exactly**
the free response of the model to the initial error ``x0 = G rbar`` plus the response to the
zero-mean periodic part (:func:`mean_residual_response`). A tilt excites the Schuler pair
``omega_s +- W_U`` (``W_U = w_ie sin L``): the horizontal position error is
``R |rbar_EN| (1 - cos omega_s t)`` with the plane of the oscillation turning at ``W_U``,
plus the 24 h Earth-rate mode of amplitude about ``R cos L |rbar_U|``; a velocity mean
gives ``|rbar_v| / omega_s``. Hence the **equivalent tilt** of a term (rad; times R it is the
Schuler amplitude in m):

    e = (rbar_E, rbar_N, cos L rbar_U)             gyro terms
    e = (rbar_vN, -rbar_vE, 0) omega_s / g         accelerometer terms.

The periodic part near the Schuler frequency
--------------------------------------------
Reduced to the Schuler loop (``psi_dd + omega_s^2 psi = omega_s^2 r``), the periodic part
excites the oscillation by ``omega_s Z`` per cycle with ``Z = int_0^T exp(-i omega_s t) p(t)
dt``, and the cycles add with the phase ``theta = omega_s T``: after m cycles the amplitude is
``omega_s |Z| |sin(m theta / 2) / sin(theta / 2)|``, which grows linearly when the cycle time
is a multiple of the Schuler period (:func:`schuler_gain`).

The objectives (:data:`NAV_OBJECTIVES`) are in rad of equivalent tilt, each term weighted by
its size in a sensor-error set (sign ignored). Idealisation: the Earth rate in the gyro
forcing is left out by default (the paper's modulation analysis; ``earth_rate=True`` includes
it, as the linear model does): about 0.5 % of the mean residual at 60 s dwells.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from functools import lru_cache

import numpy as np

from ..errormodel import ErrorModel, parameter_vector, unit_forcing
from ..quadrature import gauss_nodes
from ..rotations import gimbal_dcm, inner_axis_transform
from ..schemes import Scheme
from .. import ties
from ..sensors import SensorErrors
from ..terms import N_TERMS, PARAMS
from ..turntable import Turntable, move_corners, profile_distance
from .movetable import QUARTER, move_table, sequences_to_codes, walk

__all__ = ["NAV_OBJECTIVES", "NavTable", "nav_table", "term_means", "term_tilts",
           "equivalent_tilt", "term_weights", "nav_objectives", "scheme_codes", "schuler_gain",
           "scheme_term_means", "mean_residual_response"]

NAV_OBJECTIVES = {
    "mean_residual_worst": "largest per-term equivalent tilt of the cycle-mean residual at "
                           "the navigation start (stop 1), rad",
    "mean_residual_rss": "root-sum-square over the terms of the cycle-mean residual's "
                         "equivalent tilt at stop 1 (the case-b expectation), rad",
    "mean_residual_worst_starts": "mean_residual_worst, worst over the cyclic start stops",
    "mean_residual_rss_starts": "mean_residual_rss, worst over the cyclic start stops",
    "schuler_periodic": "root-sum-square over the terms of the 24 h Schuler amplitude driven "
                        "by the periodic part of the residual, rad of tilt",
    "schuler_periodic_worst": "largest per-term 24 h Schuler amplitude of the periodic part, "
                              "rad of tilt",
}
"""The navigation objectives of :func:`nav_objectives` (lower is better)."""
_HORIZON_H = 24.0
"""Default horizon of the Schuler amplification (h)."""
_NODES = 16


class _Nodes:
    """A stand-in trajectory at given nodes (``dcm``, ``omega_p``) for ``unit_forcing``."""

    def __init__(self, C, w):
        self.C, self.w = C, w

    def dcm(self, t):
        return self.C

    def omega_p(self, t):
        return self.w


class _Site:
    """The Earth rate and gravity that ``unit_forcing`` reads (Earth rate optional)."""

    def __init__(self, model: ErrorModel, earth_rate: bool):
        self.omega_ie_n = model.omega_ie_n if earth_rate else np.zeros(3)
        self.gravity = model.gravity


@dataclass(frozen=True)
class NavTable:
    """Per-``(a, b, letter)`` navigation integrals for one timing (arrays read-only).

    ``G``, ``M``, ``ud`` (4, 4, nm, 5, P): ``int u``, ``int (T_k - s) u ds`` over the move and the
    dwell forcing after it (rows gyro E, N, U, accel E, N; per SI unit of each term; rad, rad s,
    m/s, m); ``U`` complex ``int_0^{T_k} exp(-i omega_s s) u ds``; ``dur`` move durations (s);
    ``omega_s = sqrt(g / R_M)`` (rad/s).
    """

    letters: str
    reading: str
    inner_axis: str
    turntable: Turntable
    earth_rate: bool
    valid: np.ndarray
    next_a: np.ndarray
    next_b: np.ndarray
    dur: np.ndarray
    G: np.ndarray
    M: np.ndarray
    U: np.ndarray
    ud: np.ndarray
    omega_s: float
    gravity: float
    coslat: float

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, np.ndarray):
                v.flags.writeable = False


def _move_nodes(a0, b0, ax, delta, tt: Turntable, T: np.ndarray):
    """Gauss nodes of one move along its rate profile: times, weights, C_p^b, omega_bp^p."""
    x, wq = gauss_nodes(_NODES)
    _, t1, dur = move_corners(delta, tt.rate, tt.accel)
    edges = [0.0, t1, dur - t1, dur]
    ts, ws = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        if hi > lo:
            ts.append(lo + (hi - lo) * x)
            ws.append((hi - lo) * wq)
    t, w = np.concatenate(ts), np.concatenate(ws)
    s, rate, _ = profile_distance(t, delta, tt.rate, tt.accel)
    sg = math.copysign(1.0, delta)
    if ax == 0:
        al, be = a0 + sg * s, np.full_like(t, b0)
        om = sg * rate[:, None] * np.stack([-np.sin(be), 0 * be, np.cos(be)], axis=-1)
    else:
        al, be = np.full_like(t, a0), b0 + sg * s
        om = sg * rate[:, None] * np.array([0.0, 1.0, 0.0])
    C = T @ gimbal_dcm(al, be) @ T.T
    return t, w, C, om @ T.T, dur


def nav_table(moves: str = "90", reading: str = "base", turntable: Turntable | None = None,
              inner_axis: str = "y", earth_rate: bool = False,
              model: ErrorModel | None = None) -> NavTable:
    """The navigation integrals of every move of a move set for one timing, cached per rate and
    acceleration (the dwell enters only :func:`term_means`); ``inner_axis`` x is
    ``C_x = T C_y T^T`` (:func:`rinslib.rotations.inner_axis_transform`).
    """
    tt = turntable or Turntable()
    core = _nav_table(moves, reading, Turntable(tt.rate, tt.accel, 0.0), inner_axis,
                      bool(earth_rate), model or ErrorModel())
    return replace(core, turntable=tt)   # the integrals do not depend on the dwell


@lru_cache(maxsize=32)
def _nav_table(moves, reading, tt, inner_axis, earth_rate, model) -> NavTable:
    """The cached table of one (move set, reading, rate, acceleration, axis, site)."""
    mt = move_table(moves, reading)
    T = inner_axis_transform(inner_axis)
    site = _Site(model, earth_rate)
    rm = float(model.earth.radii(model.site.lat)[0]) + model.site.h
    ws = math.sqrt(model.gravity / rm)
    nm = len(mt.letters)
    dur = np.zeros((4, 4, nm))
    G = np.zeros((4, 4, nm, 5, N_TERMS))
    M = np.zeros_like(G)
    U = np.zeros(G.shape, complex)
    ud = np.zeros_like(G)
    for a in range(4):
        for b in range(4):
            for m in range(nm):
                if not mt.valid[a, b, m]:
                    continue
                ax, q = int(mt.laxis[m]), int(mt.gdelta[a, b, m])
                t, w, C, om, d = _move_nodes(a * QUARTER, b * QUARTER, ax, q * QUARTER, tt, T)
                u = unit_forcing(_Nodes(C, om), site, t)                    # (Q, 5, 24)
                dur[a, b, m] = d
                G[a, b, m] = np.tensordot(w, u, axes=(0, 0))
                M[a, b, m] = np.tensordot(w * (d - t), u, axes=(0, 0))
                U[a, b, m] = np.tensordot(w * np.exp(-1j * ws * t), u, axes=(0, 0))
                na, nb = int(mt.next_a[a, b, m]), int(mt.next_b[a, b, m])
                Cs = (T @ gimbal_dcm(na * QUARTER, nb * QUARTER) @ T.T)[None]
                ud[a, b, m] = unit_forcing(_Nodes(Cs, np.zeros((1, 3))), site, np.zeros(1))[0]
    return NavTable(mt.letters, reading, inner_axis, tt, bool(earth_rate), mt.valid.copy(),
                    mt.next_a.copy(), mt.next_b.copy(), dur, G, M, U, ud, ws,
                    float(model.gravity), math.cos(model.site.lat))


def _cycle_sums(codes, table: NavTable, G, M, U, ud, dwell, offsets: bool) -> dict:
    """The closed form of the module docstring on per-move arrays (4, 4, nm, C) of any C."""
    codes = np.asarray(codes, dtype=np.int64)
    n, N = codes.shape
    D = np.broadcast_to(np.asarray(table.turntable.dwell if dwell is None else dwell, float),
                        (N,))
    A, B, _, _ = walk(table, codes)
    nm = table.dur.shape[2]
    idx = (A * 4 + B) * nm + codes                                          # (n, N)
    C = G.shape[-1]
    w = table.omega_s
    dur = table.dur.reshape(-1)
    Tk = dur[idx]
    seg = Tk + D[None, :]
    T = seg.sum(axis=1)
    t0 = np.cumsum(seg, axis=1) - seg
    ph = np.exp(-1j * w * t0)
    flat = [x.reshape(-1, C) for x in (G, M, U, ud)]
    uniform = bool(np.all(D == D[0]))
    if uniform:   # fold the dwell into the table: 3 gathers per move
        d = float(D[0])
        dwf = (np.exp(-1j * w * dur) * (1 - np.exp(-1j * w * d)) / (1j * w))[:, None]
        inc_t = flat[0] + flat[3] * d
        q_t = flat[1] + flat[0] * d + 0.5 * flat[3] * d * d
        u_t = flat[2] + flat[3] * dwf
        inc, q, uu = inc_t[idx.T], q_t[idx.T], u_t[idx.T]                 # (N, n, C)
    else:
        Gk, Mk, Uk, udk = (x[idx.T] for x in flat)
        Dk = D[:, None, None]
        dwf = np.exp(-1j * w * Tk.T) * (1 - np.exp(-1j * w * D[:, None])) / (1j * w)
        inc = Gk + udk * Dk
        q = Mk + Gk * Dk + 0.5 * udk * Dk ** 2
        uu = Uk + udk * dwf[..., None]
    R = np.cumsum(inc, axis=0)
    end = R[-1].copy()
    R -= inc                                                                # before move k
    area = np.einsum("kn,knc->nc", seg.T, R) + q.sum(axis=0)
    mean = area / T[:, None]
    Uw = np.einsum("kn,knc->nc", ph.T, uu)
    eT = np.exp(-1j * w * T)[:, None]
    Z = (Uw - end * eT) / (1j * w) - mean * (1 - eT) / (1j * w)
    out = {"mean": mean, "end": end, "cycle": T, "Z": Z, "t0": t0}
    if offsets:
        out["R"] = R                                                        # (N, n, C)
    return out


def term_means(codes, table: NavTable, dwell=None, offsets: bool = False) -> dict:
    """Cycle-mean residual of every term for many sequences: ``mean`` (n, 5, P) ``rbar`` (rad or
    m/s per SI unit), ``end`` ``r(T)``, ``cycle`` T (s), complex ``Z`` (rad s or m); with
    ``offsets`` the residual ``R`` (n, N, 5, P) before each move and move start times ``t0`` (s).
    """
    sh = table.G.shape[:3] + (5 * N_TERMS,)
    out = _cycle_sums(codes, table, table.G.reshape(sh), table.M.reshape(sh),
                      table.U.reshape(sh), table.ud.reshape(sh), dwell, offsets)
    if offsets:
        out["R"] = np.moveaxis(out["R"], 0, 1)
    for k in ("mean", "end", "Z", "R"):
        if k in out:
            out[k] = out[k].reshape(out[k].shape[:-1] + (5, N_TERMS))
    return out


def equivalent_tilt(vec5: np.ndarray, table: NavTable, horizontal: bool = False) -> np.ndarray:
    """Equivalent tilt (..., 3, P) rad of residual vectors (..., 5, P): ``(r_E + k v_N,
    r_N - k v_E, cos L r_U)``, ``k = omega_s / g`` (no heading row if ``horizontal``).
    """
    k = table.omega_s / table.gravity
    e = np.stack([vec5[..., 0, :] + k * vec5[..., 4, :], vec5[..., 1, :] - k * vec5[..., 3, :],
                  (0.0 if horizontal else table.coslat) * vec5[..., 2, :]], axis=-2)
    return e


def term_weights(errors=None) -> np.ndarray:
    """Size of each term, ``|parameter_vector(errors)|`` (SI; default the ``default`` preset)."""
    if errors is None or isinstance(errors, str):
        errors = SensorErrors.from_preset(errors or "default")
    return np.abs(parameter_vector(errors))


def schuler_gain(cycle, omega_s: float, horizon_h: float = _HORIZON_H) -> np.ndarray:
    """``max_{1 <= M <= horizon/T} |sin(M theta / 2) / sin(theta / 2)|``, ``theta = omega_s T``
    (M where ``sin(theta / 2) = 0``): the Schuler amplification of a cycle time T (s).
    """
    T = np.atleast_1d(np.asarray(cycle, float))
    mmax = np.maximum(1, np.floor(horizon_h * 3600.0 / T)).astype(int)
    m = np.arange(1, int(mmax.max()) + 1)
    th = omega_s * T[:, None]
    num = np.abs(np.sin(m[None, :] * th / 2))
    den = np.abs(np.sin(th / 2))
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.where(den > 1e-12, num / den, m[None, :].astype(float))
    g = np.where(m[None, :] <= mmax[:, None], g, 0.0).max(axis=1)
    return g.reshape(np.shape(cycle))


def nav_objectives(codes, table: NavTable, errors=None, horizon_h: float = _HORIZON_H,
                   chunk: int = 2000, dwell=None) -> dict:
    """The objectives of :data:`NAV_OBJECTIVES` (n,) rad of many sequences, plus ``worst_term``
    (index into :data:`rinslib.terms.PARAMS`), ``worst_start`` (1..N), ``cycle`` (s) and
    ``closure`` (largest weighted ``|r(T)|``, zero when every term cancels).
    """
    codes = np.asarray(codes, dtype=np.int64)
    w = term_weights(errors)
    sh = table.G.shape[:3] + (3 * N_TERMS,)

    def tilt(x):  # per-move arrays in weighted equivalent-tilt space, (4, 4, nm, 3 P)
        return (equivalent_tilt(x, table) * w).reshape(sh)

    arrs = [tilt(x) for x in (table.G, table.M, table.U, table.ud)]
    n = len(codes)
    out = {k: np.zeros(n) for k in NAV_OBJECTIVES}
    out.update(worst_term=np.zeros(n, np.int64), worst_start=np.ones(n, np.int64),
               cycle=np.zeros(n), closure=np.zeros(n))
    for s in range(0, n, chunk):
        sl = slice(s, s + len(codes[s:s + chunk]))
        tm = _cycle_sums(codes[sl], table, *arrs, dwell, True)
        mean = tm["mean"].reshape(-1, 3, N_TERMS)
        e1 = np.sqrt((mean ** 2).sum(axis=1))                                   # (k, 24)
        out["mean_residual_worst"][sl] = e1.max(axis=1)
        out["worst_term"][sl] = ties.argmax(e1, axis=1)
        out["mean_residual_rss"][sl] = np.sqrt((e1 ** 2).sum(axis=1))
        dK = (tm["mean"][None] - tm["R"]                                         # (N, k, 3 P)
              + (tm["t0"] / tm["cycle"][:, None]).T[..., None] * tm["end"][None])
        eK2 = (dK.reshape(dK.shape[:2] + (3, N_TERMS)) ** 2).sum(axis=2)       # (N, k, P)
        worstK = np.sqrt(eK2.max(axis=2))
        out["mean_residual_worst_starts"][sl] = worstK.max(axis=0)
        out["worst_start"][sl] = ties.argmax(worstK, axis=0) + 1
        out["mean_residual_rss_starts"][sl] = np.sqrt(eK2.sum(axis=2).max(axis=0))
        gain = schuler_gain(tm["cycle"], table.omega_s, horizon_h)
        Z = tm["Z"].reshape(-1, 3, N_TERMS)[:, :2]
        amp = table.omega_s * np.sqrt((np.abs(Z) ** 2).sum(axis=1)) * gain[:, None]
        out["schuler_periodic"][sl] = np.sqrt((amp ** 2).sum(axis=1))
        out["schuler_periodic_worst"][sl] = amp.max(axis=1)
        out["cycle"][sl] = tm["cycle"]
        out["closure"][sl] = np.abs(tm["end"]).max(axis=1)
    return out


def term_tilts(codes, table: NavTable, chunk: int = 1000, dwell=None) -> dict:
    """Unweighted per-term equivalent tilt ``|e_k|`` (rad per SI unit) at stop 1 (``stop1``, (n, P))
    and the maximum over the start stops (``starts``).
    """
    codes = np.asarray(codes, dtype=np.int64)
    sh = table.G.shape[:3] + (3 * N_TERMS,)
    arrs = [equivalent_tilt(x, table).reshape(sh) for x in (table.G, table.M, table.U, table.ud)]
    n = len(codes)
    s1, sk = np.zeros((n, N_TERMS)), np.zeros((n, N_TERMS))
    for s in range(0, n, chunk):
        sl = slice(s, s + len(codes[s:s + chunk]))
        tm = _cycle_sums(codes[sl], table, *arrs, dwell, True)
        s1[sl] = np.sqrt((tm["mean"].reshape(-1, 3, N_TERMS) ** 2).sum(axis=1))
        dK = (tm["mean"][None] - tm["R"]
              + (tm["t0"] / tm["cycle"][:, None]).T[..., None] * tm["end"][None])
        sk[sl] = np.sqrt((dK.reshape(dK.shape[:2] + (3, N_TERMS)) ** 2).sum(axis=2).max(axis=0))
    return {"stop1": s1, "starts": sk}


def scheme_codes(scheme: Scheme):
    """``(moves, codes)``: the move set and the letter codes (1, N) of a quarter-turn scheme."""
    if not isinstance(scheme, Scheme):
        raise TypeError(f"expected a rinslib Scheme, got {type(scheme).__name__}; resolve "
                        "names with rinslib.catalogue.resolve_scheme")
    if scheme.letters is None:
        raise ValueError(f"scheme {scheme.name!r} has moves that are not multiples of 90 deg")
    letters = set(scheme.letters.replace(" ", ""))
    moves = ("both" if letters - set("EFGH") and letters - set("ABCD")
             else ("90" if letters <= set("EFGH") else "180"))
    codes = sequences_to_codes([scheme.letters], move_table(moves, scheme.reading).letters)
    return moves, codes


def scheme_term_means(scheme: Scheme, turntable: Turntable | None = None,
                      earth_rate: bool = False, model: ErrorModel | None = None) -> dict:
    """The closed-form cycle-mean residual of one scheme at its start stop: ``mean`` (5, P)
    (``rbar - R_K``), ``mean_stop1``, ``R``, ``end``, ``cycle`` (s), ``Z`` and the ``table``.
    """
    moves, codes = scheme_codes(scheme)
    tt = turntable or Turntable()
    table = nav_table(moves, scheme.reading, tt, getattr(scheme, "inner_axis", "y"),
                      bool(earth_rate), model)
    dw = np.array([tt.dwell if m.dwell is None else m.dwell for m in scheme.moves])
    tm = term_means(codes, table, dw, offsets=True)
    K = int(getattr(scheme, "start", 1))
    shift = tm["t0"][0, K - 1] / tm["cycle"][0] * tm["end"][0] - tm["R"][0, K - 1]
    return {"mean": tm["mean"][0] + shift, "mean_stop1": tm["mean"][0],
            "R": tm["R"][0], "end": tm["end"][0], "cycle": float(tm["cycle"][0]),
            "Z": tm["Z"][0], "table": table}


def mean_residual_response(mean5, times, model: ErrorModel | None = None) -> np.ndarray:
    """Indicators (T, 7, P) ``H exp(F t) G rbar`` (:data:`rinslib.units.INDICATORS`): exactly
    the position error the cycle-mean residual causes (module docstring).
    """
    model = model or ErrorModel()
    r = np.asarray(mean5, float).reshape(5, -1)
    lam, V, Vinv = model.modal
    z0 = Vinv @ (model.G @ r)                                               # (7, P)
    t = np.asarray(times, float)
    zt = np.exp(lam[None, :, None] * t[:, None, None]) * z0[None]
    return np.einsum("ij,tjp->tip", model.H @ V, zt).real

