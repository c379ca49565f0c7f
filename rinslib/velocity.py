"""Horizontal velocity errors of rotation modulation, per move and cumulative (Section 5).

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
installation). The per-move integrals are the closed forms ``L`` (accelerometer), ``J``
(bias) and the double integrals ``J2``, ``K2`` (attitude coupling) of
:func:`rinslib.modulation.derive`; during a dwell the attitude is constant, the residual
keeps its value (plus the drift's linear growth) and the accelerometer terms are those of
the stop orientation. At stops with gimbal angles multiples of 90 deg the accelerometer
scale-factor term vanishes (each sensitive axis is vertical or horizontal).

Error sources (24 unit components: the 12 gyro components of
:data:`rinslib.modulation.ERROR_COMPONENTS` coupled through gravity, then the accelerometer
``bias_x..z``, ``ka_x..z`` and the six ``dAa`` angles in the same
:data:`~rinslib.modulation.MISALIGNMENT_ORDER`). Groups of :data:`SOURCES`:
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

from .catalogue import resolve_scheme
from .modulation import (ERROR_COMPONENTS, combine_components, MISALIGNMENT_INDEX, MISALIGNMENT_ORDER,
                         _dwells, _gyro_columns, move_contributions)

__all__ = ["VELOCITY_COMPONENTS", "SOURCES", "velocity_components", "velocity_curves",
           "velocity_metrics", "source_vector", "velocity_table", "velocity_position_table",
           "claim5_table", "TABLE_SOURCES", "velocity_over_horizon"]

VELOCITY_COMPONENTS = (tuple(f"gyro_{c}" for c in ERROR_COMPONENTS)
                       + ("bias_x", "bias_y", "bias_z", "ka_x", "ka_y", "ka_z")
                       + tuple(f"dAa_{n}" for n in MISALIGNMENT_ORDER))
_GROUPS = {"gyro_drift": range(0, 3), "gyro_scale": range(3, 6), "gyro_install": range(6, 12),
           "accel_bias": range(12, 15), "accel_scale": range(15, 18),
           "accel_install": range(18, 24)}
SOURCES = tuple(_GROUPS) + ("scale", "install", "all")
_COMBINED = {"scale": ("gyro_scale", "accel_scale"), "install": ("gyro_install", "accel_install"),
             "all": ("gyro_scale", "accel_scale", "gyro_install", "accel_install")}


def source_vector(source: str) -> np.ndarray:
    """24-component unit error vector of a :data:`SOURCES` entry."""
    if source not in SOURCES:
        raise ValueError(f"unknown velocity error source {source!r}; known: {', '.join(SOURCES)}")
    e = np.zeros(24)
    for grp in _COMBINED.get(source, (source,)):
        e[list(_GROUPS[grp])] = 1.0
    return e


def _accel_columns(J, L, C_end, dwell):
    """(M, 2, 12) horizontal velocity increment per unit accelerometer component."""
    cols = [J[:, 0:2, j] + C_end[:, 0:2, j] * dwell[:, None] for j in range(3)]
    # dwell part of L: C_ij C_2l T_d
    Ld = L + np.einsum("mij,ml->mijl", C_end[:, 0:2, :], C_end[:, 2, :]) * dwell[:, None, None, None]
    cols += [Ld[:, :, j, j] for j in range(3)]
    cols += [Ld[:, :, i, j] for (i, j) in MISALIGNMENT_INDEX]
    return np.stack(cols, axis=-1)


def velocity_components(scheme, rate: float = 1.0, dwell=0.0, g: float = 1.0):
    """Cumulative east/north velocity error after positions 0..N per unit error component.

    Returns ``(V, Phi)``: ``V`` (N+1, 2, 24) velocity (rows east, north; columns
    :data:`VELOCITY_COMPONENTS`), ``Phi`` (N+1, 3, 12) the attitude residual used.
    ``rate`` rad/s, ``dwell`` s (scalar or per position), ``g`` m/s^2.
    """
    scheme = resolve_scheme(scheme)
    p = scheme.gimbal_path()
    n = scheme.positions
    dw = _dwells(scheme, dwell)
    mc = move_contributions(p.alpha[:-1], p.beta[:-1], p.axis, p.delta, rate)
    T = mc.duration
    G = mc.G                                   # (n, 3, 12) attitude increment of the move
    G2 = _gyro_columns(mc.J2, mc.K2)           # (n, 3, 12) double integral of phi_dot
    phi = np.zeros((n + 1, 3, 12))
    psi = np.zeros((n, 3, 12))                 # int phi dt over move + dwell
    for k in range(n):
        start = phi[k]
        end_move = start + G[k]
        drift_dwell = np.zeros((3, 12))
        drift_dwell[:, 0:3] = -mc.C_end[k]
        psi[k] = start * T[k] + G2[k] + end_move * dw[k] + drift_dwell * dw[k] ** 2 / 2
        phi[k + 1] = end_move + drift_dwell * dw[k]
    dv = np.zeros((n, 2, 24))
    dv[:, 0, :12] = -g * psi[:, 1, :]
    dv[:, 1, :12] = g * psi[:, 0, :]
    acc = _accel_columns(mc.J, mc.L, mc.C_end, dw)
    dv[:, :, 12:15] = acc[..., 0:3]
    dv[:, :, 15:] = g * acc[..., 3:]
    V = np.concatenate([np.zeros((1, 2, 24)), np.cumsum(dv, axis=0)])
    return V, phi


def velocity_curves(scheme, source: str = "all", rate: float = 1.0, dwell=0.0,
                    g: float = 1.0, combine: str = "sum") -> np.ndarray:
    """East/north velocity error after positions 0..N for a unit error source, (N+1, 2).

    ``combine`` as in :func:`rinslib.modulation.combine_components` (``sum``: all
    components of the source equal to 1; equal accelerometer scale factors on all three
    axes cancel exactly, ``C I C^T = I``, so use ``rss`` to see the single-axis terms).
    """
    e = source_vector(source)
    V, _ = velocity_components(scheme, rate, dwell, g)
    return combine_components(V, e, combine)


def velocity_metrics(scheme, sources=("all",), rate: float = 1.0, dwell=0.0, g: float = 1.0,
                     combine: str = "sum") -> dict:
    """``{source: {"max", "mean", "final"}}``, each (2,) = (east, north).

    ``max`` over positions 0..N of ``|dv|``, ``mean`` over 1..N, ``final`` the value after
    one cycle (signed for ``combine="sum"``; non-zero means the error keeps growing cycle
    after cycle: the velocity error integrates the residual, whose cycle mean need not be 0).
    """
    from .modulation import metric_summary

    scheme = resolve_scheme(scheme)
    V, _ = velocity_components(scheme, rate, dwell, g)
    out = {}
    for src in sources:
        c = combine_components(V, source_vector(src), combine)
        m = metric_summary(c)
        m["final"] = c[-1]
        out[src] = m
    return out


# -- tables for the book -------------------------------------------------------------------
TABLE_SOURCES = ("gyro_scale", "gyro_install", "accel_scale", "accel_install", "all")


def velocity_table(schemes=None, sources=TABLE_SOURCES, dwell=0.0, combine: str = "sum"):
    """pandas DataFrame (index scheme, source): max, mean and final east/north velocity error
    of one cycle, normalised (g/omega per unit error; ``dwell`` is omega*T_dwell)."""
    import pandas as pd
    from .modulation import _label, _schemes_list

    rows = []
    for s in _schemes_list(schemes):
        m = velocity_metrics(s, sources, rate=1.0, dwell=dwell, g=1.0, combine=combine)
        for src in sources:
            r = {"scheme": _label(s), "source": src}
            for key in ("max", "mean", "final"):
                for a, v in zip(("E", "N"), m[src][key]):
                    r[f"{key} {a}"] = round(float(v), 4) + 0.0
            rows.append(r)
    return pd.DataFrame(rows).set_index(["scheme", "source"])


def velocity_position_table(scheme, source: str = "all", dwell=0.0, combine: str = "sum"):
    """pandas DataFrame: the cumulative east/north velocity error after every position of
    one cycle (the layout of the paper's Tables 3-5), with the move of each position."""
    import pandas as pd
    from .catalogue import resolve_scheme

    s = resolve_scheme(scheme)
    c = velocity_curves(s, source, rate=1.0, dwell=dwell, g=1.0, combine=combine)
    moves = [m.letter or m.token for m in s.moves]
    df = pd.DataFrame({"position": np.arange(1, s.positions + 1), "move": moves,
                       "east": np.round(c[1:, 0], 4) + 0.0, "north": np.round(c[1:, 1], 4) + 0.0})
    return df.set_index("position")


def claim5_table(schemes=None, dwell=0.0):
    """pandas DataFrame for claim 5 of ``schemes.md`` section 4 (velocity errors): statement,
    what the code finds per option, verdict. "Modulates the scale-factor error completely"
    is read as: the scale-factor velocity error (gyro and accelerometer, each component
    separately) returns to zero after one cycle, so it does not grow cycle after cycle.
    "Average cumulative" = mean |dv| over the positions (source ``all``)."""
    import pandas as pd
    from .modulation import _by_option, _schemes_list

    schemes = _schemes_list(schemes)
    by = _by_option(schemes)
    if not {4, 5} <= set(by):
        raise ValueError("claim 5 needs options 4 and 5 in the catalogue")
    opts = sorted(by)
    rows = []
    complete = {}
    cells = {}
    for o in opts:
        V, _ = velocity_components(by[o], 1.0, dwell, 1.0)
        e = source_vector("scale")
        final = np.abs(V[-1][:, e != 0]).max()
        peak = np.abs(V[:, :, e != 0]).max()
        complete[o] = bool(final <= 1e-9 * max(1.0, peak))
        cells[f"Option {o}"] = (f"final 0 to rounding (peak {peak:.3g})" if complete[o] else
                                f"final {final:.3g} (peak {peak:.3g})")
    yes = [o for o in opts if complete[o]]
    verdict = ("holds" if complete[4] and complete[5] else "does not hold")
    others = [o for o in yes if o not in (4, 5)]
    if others and verdict == "holds":
        verdict += f", but Options {', '.join(map(str, others))} modulate it completely too"
    rows.append({"statement": "the 32- and 64-position schemes modulate the scale-factor "
                 "error completely (velocity back to 0 after a cycle)", **cells,
                 "verdict": verdict})
    m = {o: velocity_metrics(by[o], ("all",), 1.0, dwell, 1.0)["all"] for o in opts}
    for k, axis in enumerate(("east", "north")):
        vals = {o: m[o]["mean"][k] for o in opts}
        lo = min(vals.values())
        winners = [o for o in opts if vals[o] <= lo + 1e-9 * max(1.0, lo)]
        v = ("holds (Option 5 alone smallest)" if winners == [5] else
             "partly (Option 5 ties for smallest)" if 5 in winners else "does not hold")
        rows.append({"statement": f"the 64-position scheme has the smallest average cumulative "
                     f"{axis} velocity error",
                     **{f"Option {o}": f"{vals[o]:.4g}" for o in opts},
                     "verdict": f"{v}; smallest: Option {', '.join(map(str, winners))}"})
    df = pd.DataFrame(rows)
    df.attrs["status"] = {f"Option {o}": by[o].status for o in opts}
    return df


def velocity_over_horizon(scheme, source: str = "all", horizon: float | None = None,
                          dwell=0.0, combine: str = "sum"):
    """East/north velocity error after every position over a common rotation horizon, for
    figures: the cycle is repeated (continuing from its end state) until ``horizon`` rad of
    swept angle (default the longest catalogue cycle). Returns ``(x, v)``: ``x`` the swept
    angle at each position in units of 90 deg, ``v`` (len(x), 2)."""
    from .catalogue import resolve_scheme
    from .modulation import catalogue_horizon, rotation_angle
    from .schemes import Scheme

    s = resolve_scheme(scheme)
    h = catalogue_horizon() if horizon is None else float(horizon)
    reps = max(1, int(round(h / rotation_angle(s))))
    big = Scheme(name=s.name, moves=s.moves * reps, reading=s.reading, status=s.status,
                 option=s.option, aliases=s.aliases)
    v = velocity_curves(big, source, 1.0, dwell, 1.0, combine)
    x = np.concatenate([[0.0], np.cumsum(np.abs(big.gimbal_path().delta))]) / (0.5 * np.pi)
    return x, v
