"""Analyses built on the navigation models: one-call statistics, timing sweeps, the ranking
of schemes along a sweep, the linear model against the nonlinear simulation, the cycle
residuals that explain a scheme's errors and the noise-free breakdown by error source.

The models themselves are :mod:`rinslib.errormodel` (the exact linear error model) and
:mod:`rinslib.montecarlo` (the nonlinear Monte Carlo simulation); this module only combines
them. Every quantity is SI (m, m/s, rad; turntable rad/s, rad/s^2, s); the display units of
the book are applied in :mod:`rinslib.report`. The nonlinear simulation is imported inside
the two functions that run it, so that the linear studies do not load the numba kernel.
"""
from __future__ import annotations

import math

import numpy as np

from ..errormodel import (ErrorModel, estimate_output_grid, Responses, cycle_segments, forcing_period_cycles,
                         lab_indicator_var, markov_terms, noise_indicator_var, noise_levels,
                         parameter_vector, repeat_sigma, statistics, table6_expected,
                         unit_forcing, unit_responses)
from ..quadrature import gauss_nodes
from ..schemes import Scheme
from ..sensors import SensorErrors
from ..terms import N_TERMS
from ..turntable import Trajectory, Turntable
from ..units import INDICATOR_NAMES, MC_CASES
from ..validation import check_budget, positive_number

__all__ = ["analyse", "equal_cycle_turntable", "sweep", "cross_validate", "sensitivity",
           "ranking", "cycle_residuals", "ERROR_GROUPS", "error_source_breakdown"]


def _require_scheme(scheme) -> Scheme:
    """``scheme`` itself if it is a :class:`~rinslib.schemes.Scheme`, else a TypeError
    (names are resolved at the edges: :func:`rinslib.catalogue.resolve_scheme`)."""
    if not isinstance(scheme, Scheme):
        raise TypeError(f"scheme must be a rinslib.schemes.Scheme, got {type(scheme).__name__} "
                        "(resolve names with rinslib.catalogue.resolve_scheme)")
    return scheme


def _has_lab(errors) -> bool:
    """Whether sensor errors carry laboratory terms (Gauss-Markov or turn-on spread)."""
    return bool(np.any(markov_terms(errors)[0] > 0) or np.any(repeat_sigma(errors) > 0))


def analyse(scheme: Scheme, errors, turntable: Turntable | None = None, hours: float = 24.0,
            case: str = "a", model: ErrorModel | None = None, dt: float = 10.0,
            responses: Responses | None = None, force: bool = False) -> dict:
    """Exact Monte Carlo statistics of one scheme (the linear model's Table 6).

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The rotation scheme (a Scheme object).
    errors : rinslib.sensors.SensorErrors
        Case ``"a"``: the constant errors, fixed in every run, noise per run; case ``"b"``:
        the standard deviations of constant errors drawn per run with zero mean
        (``SensorErrors.draw``), plus noise; plus the laboratory terms (Gauss-Markov bias
        states, turn-on bias spread: ``statistics(..., lab=errors)``) when it has them.
    turntable : rinslib.turntable.Turntable, optional
    hours : float
        Duration (h).
    case : str
        ``"a"`` or ``"b"`` (:data:`rinslib.units.MC_CASES`).
    model : rinslib.errormodel.ErrorModel, optional
    dt : float
        Output step (s).
    responses : rinslib.errormodel.Responses, optional
        Unit responses already computed for this scheme and turntable (reused).
    force : bool
        Run even beyond the memory or time budget
        (:func:`rinslib.errormodel.estimate_linear_model`).

    Returns
    -------
    dict
        ``responses`` (:class:`~rinslib.errormodel.Responses`), ``stats``
        (:class:`~rinslib.errormodel.Statistics`) and ``expected``
        (:func:`~rinslib.errormodel.table6_expected`), SI units (m, m/s, rad).
    """
    _require_scheme(scheme)
    if case not in MC_CASES:
        raise ValueError(f"unknown Monte Carlo case {case!r}; known: {', '.join(MC_CASES)}")
    p = parameter_vector(errors)
    arw, vrw = noise_levels(errors)
    resp = responses or unit_responses(scheme, turntable, hours, model=model, dt=dt,
                                       force=force)
    if case == "a":  # lab=errors: the laboratory terms (Gauss-Markov, turn-on spread), if any
        st = statistics(resp, p, arw, vrw, "a", lab=errors)
    else:
        st = statistics(resp, np.zeros(N_TERMS), arw, vrw, "b", sigma=np.abs(p), lab=errors)
    return {"responses": resp, "stats": st, "expected": table6_expected(st)}


def equal_cycle_turntable(scheme: Scheme, cycle_s: float, turntable: Turntable | None = None):
    """The turntable whose uniform dwell makes the scheme's cycle last ``cycle_s``.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
    cycle_s : float
        Cycle duration wanted (s).
    turntable : rinslib.turntable.Turntable, optional
        Rate (rad/s) and acceleration (rad/s^2) kept.

    Returns
    -------
    rinslib.turntable.Turntable or None
        Same rate and acceleration, dwell ``(cycle_s - moves) / positions`` (s); ``None`` if
        the moves alone take longer than ``cycle_s``.
    """
    tt = turntable or Turntable()
    moves = float(np.sum(tt.move_duration(_require_scheme(scheme).gimbal_path().delta)))
    dwell = (cycle_s - moves) / scheme.positions
    if dwell < 0:
        return None
    return tt.with_dwell(dwell)


def sweep(scheme: Scheme, turntables, errors, hours: float = 24.0,
          model: ErrorModel | None = None, dt: float = 10.0, force: bool = False) -> dict:
    """Table-6 indicators of one scheme for each turntable setting.

    The noise variance does not depend on the scheme; it is computed once on a 10 s grid and
    interpolated linearly (relative error ~ (10 s / 81 min)^2 ~ 1e-5).

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
    turntables : sequence of rinslib.turntable.Turntable or None
        The settings; ``None`` entries give NaN rows.
    errors : rinslib.sensors.SensorErrors
        Case a: the fixed values; case b: the standard deviations of the draws. Laboratory
        terms, if any, add their variance per setting (:func:`rinslib.errormodel.
        lab_indicator_var`) to that of the noise.
    hours : float
        Duration (h).
    model : rinslib.errormodel.ErrorModel, optional
    dt : float
        Output step (s).
    force : bool
        Run even beyond the memory or time budget (per setting,
        :func:`rinslib.errormodel.estimate_linear_model`; and the 10 s noise grid).

    Returns
    -------
    dict
        Arrays (len(turntables), 7), SI: ``a_max_mean`` (max_t |mean| of case a, the
        noise-free indicator), ``a_max_rms`` (max_t of the exact RMS of case a),
        ``b_max_rms`` (the same for case b), and ``cycle_s`` (len,) (s).
    """
    _require_scheme(scheme)
    model = model or ErrorModel()
    p = parameter_vector(errors)
    arw, vrw = noise_levels(errors)
    lab = _has_lab(errors)
    n = len(turntables)
    out = {k: np.full((n, 7), np.nan) for k in ("a_max_mean", "a_max_rms", "b_max_rms")}
    out["cycle_s"] = np.full(n, np.nan)
    # the noise variance does not depend on the scheme: once, on a 10 s grid, interpolated
    # linearly (relative error ~ (10 s / 81 min)^2 ~ 1e-5)
    hours = positive_number(hours, "hours")
    check_budget(estimate_output_grid(math.floor(hours * 360.0) + 2, N_TERMS, False),
                 "the noise grid of the sweep", "hours", force)
    tn = np.arange(0.0, hours * 3600.0 + 10.0, 10.0)
    vn_grid = noise_indicator_var(model, tn, arw, vrw)
    for i, tt in enumerate(turntables):
        if tt is None:
            continue
        resp = unit_responses(scheme, tt, hours, model=model, dt=dt, keep_states=False,
                              force=force)
        Y = resp.Y
        mean = Y @ p
        vn = np.stack([np.interp(resp.times, tn, vn_grid[:, i]) for i in range(7)], axis=1)
        if lab:  # the laboratory terms depend on the scheme: per setting
            vn = vn + lab_indicator_var(resp, errors)
        vb = vn + Y ** 2 @ p ** 2
        out["a_max_mean"][i] = np.abs(mean).max(axis=0)
        out["a_max_rms"][i] = np.sqrt(mean ** 2 + vn).max(axis=0)
        out["b_max_rms"][i] = np.sqrt(vb).max(axis=0)
        out["cycle_s"][i] = Trajectory(scheme, tt).cycle_time
    return out


def cross_validate(scheme: Scheme, errors, hours: float = 24.0, imu_rate: float = 100.0,
                   turntable: Turntable | None = None, model: ErrorModel | None = None,
                   output_interval: float = 10.0) -> dict:
    """The linear model against the nonlinear simulation on the same constant errors.

    Noise off, compared at the simulation's output times (:mod:`rinslib.montecarlo`).

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
    errors : rinslib.sensors.SensorErrors
        Only the constant errors are used (``errors.deterministic()``).
    hours : float
        Duration (h).
    imu_rate : float
        IMU rate of the simulation (Hz).
    turntable : rinslib.turntable.Turntable, optional
    model : rinslib.errormodel.ErrorModel, optional
        Also gives the site and Earth model of the simulation.
    output_interval : float
        Output step of the simulation (s).

    Returns
    -------
    dict
        ``times`` (s), ``linear`` and ``nonlinear`` (T, 7) in SI (attitude rad), and per
        indicator ``envelope`` = max_t |nonlinear|, ``max_diff`` = max_t |linear -
        nonlinear| and ``rel`` = max_diff / envelope (the acceptance criterion: below 2 %).
    """
    # the nonlinear simulation, imported here so that the linear studies do not load numba
    from ..montecarlo import SimConfig, simulate_run

    _require_scheme(scheme)
    model = model or ErrorModel()
    turntable = turntable or Turntable()
    det = errors.deterministic()
    cfg = SimConfig(scheme, hours=hours, imu_rate=imu_rate, turntable=turntable,
                    site=model.site, earth=model.earth, output_interval=output_interval)
    nonlin = simulate_run(cfg, det)
    resp = unit_responses(scheme, turntable, times=cfg.times, model=model,
                          pvec=parameter_vector(det), keep_states=False)
    lin = resp.Y[..., 0]
    env = np.abs(nonlin).max(axis=0)
    diff = np.abs(lin - nonlin).max(axis=0)
    return {"times": cfg.times, "linear": lin, "nonlinear": nonlin, "envelope": env,
            "max_diff": diff, "rel": diff / np.where(env > 0, env, 1.0)}


# -- sensitivity to the timing: when does 64 beat 16? ------------------------------------------
def sensitivity(schemes, values, mode: str = "dwell", errors=None,
                turntable: Turntable | None = None, hours: float = 24.0,
                model: ErrorModel | None = None, dt: float = 10.0) -> dict:
    """Table-6 indicators of every scheme as a function of the turntable timing.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    values : array_like
        1-D, finite, >= 0: the swept quantity.
    mode : str
        ``"dwell"`` (``values`` = dwell per stop, s; equal dwell for every scheme),
        ``"cycle"`` (``values`` = cycle duration, s; each scheme's dwell is set so that its
        cycle lasts that long, NaN where its moves alone take longer) or ``"rate"``
        (``values`` = turntable rate, rad/s, with the acceleration and dwell of
        ``turntable``).
    errors : rinslib.sensors.SensorErrors, optional
        Default: the ``default`` preset.
    turntable : rinslib.turntable.Turntable, optional
        The base setting.
    hours : float
        Duration (h).
    model : rinslib.errormodel.ErrorModel, optional
    dt : float
        Output step (s).

    Returns
    -------
    dict
        ``{"mode", "values", "results": {scheme name: sweep dict}}`` (:func:`sweep`, SI).
    """
    if mode not in ("dwell", "cycle", "rate"):
        raise ValueError(f"mode must be 'dwell', 'cycle' or 'rate', got {mode!r}")
    values = np.asarray(values, dtype=float)
    if values.ndim != 1 or not np.all(np.isfinite(values)) or np.any(values < 0):
        raise ValueError("sweep values must be a 1-D array of finite numbers >= 0")
    schemes = [_require_scheme(s) for s in schemes]
    base = turntable or Turntable()
    errors = errors if errors is not None else SensorErrors.from_preset("default")
    model = model or ErrorModel()
    results = {}
    for s in schemes:
        if mode == "dwell":
            tts = [base.with_dwell(v) for v in values]
        elif mode == "cycle":
            tts = [equal_cycle_turntable(s, v, base) for v in values]
        else:
            tts = [base.with_rate(v) for v in values]
        results[s.name] = sweep(s, tts, errors, hours, model=model, dt=dt)
    return {"mode": mode, "values": values, "results": results}


def ranking(sens: dict, key: str = "a_max_rms", candidate: str = "option5",
            reference: str = "option1", second: str = "option2") -> dict:
    """Where the paper's ranking holds along a sensitivity sweep.

    The paper's claim 6 (the conventions chapter, book/conventions.md, "Claims tested"): the
    candidate is lowest in every indicator, > 60 % below the reference in position and
    velocity and > 30 % below the second scheme in longitude, east velocity and yaw.

    Parameters
    ----------
    sens : dict
        The result of :func:`sensitivity`.
    key : str
        The swept quantity compared (:func:`sweep`), default ``a_max_rms``.
    candidate, reference, second : str
        Scheme names.

    Returns
    -------
    dict
        ``names``; ``best`` (V, 7) the scheme with the lowest indicator per setting;
        ``candidate_best_all`` (V,) bool; ``beats_pv`` {other scheme: (V,) bool}: the
        candidate is lower in all four position and velocity indicators;
        ``reduction_ref`` and ``reduction_second`` (V, 7): ``1 - candidate / other``
        (fractions), when those schemes are in the sweep.
    """
    res = sens["results"]
    names = list(res)
    if candidate not in res:
        raise ValueError(f"candidate {candidate!r} is not in the sweep ({', '.join(names)})")
    vals = np.stack([res[n][key] for n in names])                   # (S, V, 7)
    filled = np.where(np.isfinite(vals), vals, np.inf)
    best_idx = np.argmin(filled, axis=0)                               # (V, 7)
    best = np.array(names, dtype=object)[best_idx]
    ci = names.index(candidate)
    best_all = np.all(best_idx == ci, axis=1) & np.all(np.isfinite(vals[ci]), axis=1)
    cand = vals[ci]
    beats_pv = {n: np.all(cand[:, :4] < vals[k][:, :4], axis=1)
                for k, n in enumerate(names) if k != ci}
    out = {"names": names, "best": best, "candidate_best_all": best_all, "beats_pv": beats_pv}
    for label, other in (("reduction_ref", reference), ("reduction_second", second)):
        if other in res:
            out[label] = 1.0 - res[candidate][key] / res[other][key]
    return out


def cycle_residuals(scheme: Scheme, turntable: Turntable | None = None,
                    model: ErrorModel | None = None, nodes: int = 8) -> dict:
    """Why a scheme wins: the cycle averages of the modulated forcing and of its integral.

    For a forcing ``u(t)`` periodic with the period ``T``, ``r(t) = int_0^t u ds`` is the
    cumulative residual (attitude for the gyro rows, rad per unit parameter; velocity for
    the accelerometer rows). Writing ``r = r_mean + r_periodic``, the system responds to
    ``u = dr/dt`` as to an *initial error* ``-r_mean`` in attitude (``+r_mean`` in velocity)
    plus the periodic part: a mean heading residual couples with the Earth rate into a
    bounded 24 h position error of about ``R cos L |r_mean,U|``, a mean tilt into a Schuler
    oscillation of about ``R |r_mean,EN|``; the periodic part resonates when the cycle is
    near the Schuler period.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
    turntable : rinslib.turntable.Turntable, optional
    model : rinslib.errormodel.ErrorModel, optional
    nodes : int
        Gauss-Legendre nodes per move piece.

    Returns
    -------
    dict
        ``mean_forcing`` (5, 24) = ``(1/T) int_0^T u`` (zero for a cancelling scheme),
        ``mean_residual`` (5, 24) = ``(1/T) int_0^T (T - s) u(s) ds`` (rad or m/s per SI
        parameter unit) and ``period`` T (s); rows ``(gyro E, N, U, accel E, N)`` in n.
    """
    turntable = turntable or Turntable()
    model = model or ErrorModel()
    traj = Trajectory(_require_scheme(scheme), turntable)
    k = forcing_period_cycles(traj)
    T = k * traj.cycle_time
    pieces, dwells = cycle_segments(traj, k, 2.0, 0.2)
    s, w = gauss_nodes(nodes)
    L = pieces[:, 1] - pieces[:, 0]
    tq = (pieces[:, :1] + L[:, None] * s[None, :]).ravel()
    wq = (L[:, None] * w[None, :]).ravel()
    U = unit_forcing(traj, model, tq)                                    # (Q, 5, 24)
    Ud = unit_forcing(traj, model, dwells.mean(axis=1)) if len(dwells) else np.zeros((0, 5, N_TERMS))
    a, b = dwells[:, 0], dwells[:, 1]
    mean_u = (np.einsum("q,qij->ij", wq, U) + np.einsum("d,dij->ij", b - a, Ud)) / T
    # int_a^b (T - s) ds = (b - a) (T - (a + b) / 2)
    wr = (b - a) * (T - 0.5 * (a + b))
    mean_r = (np.einsum("q,qij->ij", wq * (T - tq), U) + np.einsum("d,dij->ij", wr, Ud)) / T
    return {"mean_forcing": mean_u, "mean_residual": mean_r, "period": T}


ERROR_GROUPS = {
    "gyro bias": ("gyro_bias",), "gyro scale factor": ("gyro_sf",),
    "gyro installation": ("gyro_misalignment",), "accel bias": ("accel_bias",),
    "accel scale factor": ("accel_sf",), "accel installation": ("accel_misalignment",),
    "all constant errors": ("gyro_bias", "gyro_sf", "gyro_misalignment", "accel_bias",
                            "accel_sf", "accel_misalignment"),
}
"""The groups of constant sensor errors of :func:`error_source_breakdown`: group name ->
the :class:`~rinslib.sensors.SensorErrors` attributes switched on together."""


def error_source_breakdown(cfg, errors: SensorErrors, indicator: str = "horizontal_m",
                           metric: str = "max") -> dict:
    """Noise-free nonlinear runs with one group of constant errors at a time.

    Parameters
    ----------
    cfg : rinslib.montecarlo.SimConfig
        The simulation case (scheme, duration, IMU rate, turntable, site).
    errors : rinslib.sensors.SensorErrors
        The error values; each group of :data:`ERROR_GROUPS` takes its attributes from it,
        every other error (and the noise) is zero.
    indicator : str
        ``"horizontal_m"`` (the horizontal position error ``hypot(lat, lon)``, m) or one of
        :data:`rinslib.units.INDICATOR_NAMES` (in its display unit: m, m/s or arcsec).
    metric : str
        ``"max"`` (max |x| over the run), ``"rms"`` or ``"final"``
        (:data:`rinslib.montecarlo.METRICS`).

    Returns
    -------
    dict
        ``{group name: value}`` in the order of :data:`ERROR_GROUPS`.
    """
    from ..montecarlo import compute_metrics, simulate_batch

    errs = []
    for attrs in ERROR_GROUPS.values():
        errs.append(SensorErrors(**{a: getattr(errors, a) for a in attrs}))
    out = simulate_batch(cfg, errs, np.zeros(len(errs), dtype=np.uint64))
    if indicator == "horizontal_m":
        h = np.hypot(out[:, :, 0], out[:, :, 1])
        vals = {"max": h.max(1), "rms": np.sqrt((h * h).mean(1)), "final": h[:, -1]}[metric]
    else:
        vals = compute_metrics(out, metric)[:, INDICATOR_NAMES.index(indicator)]
    return dict(zip(ERROR_GROUPS, (float(v) for v in vals)))
