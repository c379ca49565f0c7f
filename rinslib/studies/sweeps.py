"""Timing sweeps: the Table-6 indicators of schemes along the dwell, the cycle duration or the
turntable rate, and where the paper's ranking (claim 6) holds along them.

Built on the linear error model (:mod:`rinslib.errormodel`); every quantity is SI (m, m/s,
rad; turntable rad/s, rad/s^2, s).
"""
from __future__ import annotations

import math

import numpy as np

from .. import ties
from ..errormodel import (ErrorModel, estimate_output_grid, lab_indicator_var,
                          noise_indicator_var, noise_levels, parameter_vector, unit_responses)
from ..schemes import Scheme
from ..sensors import SensorErrors
from ..terms import N_TERMS
from ..turntable import Trajectory, Turntable
from ..units import SCHULER_PERIOD_S
from ..validation import check_budget, positive_number
from ._checks import _has_lab, _require_scheme
from ..docparams import shared_parameters

__all__ = ["equal_cycle_turntable", "sweep", "sensitivity", "ranking", "timing_sweeps",
           "near_schuler", "sweep_verdicts", "timing_sweeps_study", "sweeps_record",
           "sweeps_from_record"]


@shared_parameters
def equal_cycle_turntable(scheme: Scheme, cycle_s: float, turntable: Turntable | None = None):
    """The turntable whose uniform dwell makes the scheme's cycle last ``cycle_s``.

    Parameters
    ----------
    {scheme}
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


@shared_parameters
def sweep(scheme: Scheme, turntables, errors, hours: float = 24.0,
          model: ErrorModel | None = None, dt: float | None = None, force: bool = False) -> dict:
    """Table-6 indicators of one scheme for each turntable setting.

    The noise variance does not depend on the scheme; it is computed once on a 10 s grid and
    interpolated linearly (relative error ~ (10 s / 81 min)^2 ~ 1e-5).

    Parameters
    ----------
    {scheme}
    turntables : sequence of rinslib.turntable.Turntable or None
        The settings; ``None`` entries give NaN rows.
    errors : rinslib.sensors.SensorErrors
        Case a: the fixed values; case b: the standard deviations of the draws. Laboratory
        terms, if any, add their variance per setting (:func:`rinslib.errormodel.
        lab_indicator_var`) to that of the noise.
    {hours}
    {model}
    dt : float or None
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


# -- sensitivity to the timing: when does 64 beat 16? ------------------------------------------
@shared_parameters
def sensitivity(schemes, values, mode: str = "dwell", errors=None,
                turntable: Turntable | None = None, hours: float = 24.0,
                model: ErrorModel | None = None, dt: float | None = None) -> dict:
    """Table-6 indicators of every scheme as a function of the turntable timing.

    Parameters
    ----------
    {schemes}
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
    {hours}
    {model}
    dt : float or None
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
    best_idx = ties.argmin(filled, axis=0)                             # (V, 7)
    best = np.array(names, dtype=object)[best_idx]
    ci = names.index(candidate)
    best_all = np.all(best_idx == ci, axis=1) & np.all(np.isfinite(vals[ci]), axis=1)
    cand = vals[ci]
    beats_pv = {n: np.all((cand[:, :4] < vals[k][:, :4])
                          & ~ties.tied(cand[:, :4], vals[k][:, :4]), axis=1)
                for k, n in enumerate(names) if k != ci}
    out = {"names": names, "best": best, "candidate_best_all": best_all, "beats_pv": beats_pv}
    for label, other in (("reduction_ref", reference), ("reduction_second", second)):
        if other in res:
            out[label] = 1.0 - res[candidate][key] / res[other][key]
    return out


_DWELLS_S = np.geomspace(10.0, 600.0, 30)
"""Dwells per stop of the book's equal-dwell sweep (s)."""
_CYCLES_S = np.geomspace(700.0, 4 * 3600.0, 30)
"""Cycle durations of the book's equal-cycle sweep (s)."""
_RATES = np.radians(np.geomspace(2.0, 40.0, 12))
"""Turntable rates of the book's rate sweep (rad/s)."""


@shared_parameters
def timing_sweeps(schemes, errors, model: ErrorModel | None = None, dwells=_DWELLS_S,
                  cycles=_CYCLES_S, rates=_RATES, hours: float = 24.0, executor=None) -> dict:
    """The three timing sweeps of the error-budget chapter (:func:`sensitivity`).

    Parameters
    ----------
    {schemes}
    errors : rinslib.sensors.SensorErrors
    {model}
    dwells, cycles : array_like
        Dwell per stop and cycle duration (s).
    rates : array_like
        Turntable rates (rad/s).
    {hours}
    executor : concurrent.futures.Executor, optional
        Runs one task per (sweep, scheme); the same numbers as without (each task is
        independent of the others).

    Returns
    -------
    dict
        ``{"dwell", "cycle", "rate": sensitivity dict}`` (SI).
    """
    schemes = [_require_scheme(s) for s in schemes]
    sweeps = {"dwell": dwells, "cycle": cycles, "rate": rates}
    if executor is None:
        return {mode: sensitivity(schemes, values, mode, errors, hours=hours, model=model)
                for mode, values in sweeps.items()}
    model = model or ErrorModel()
    futures = {(mode, s.name): executor.submit(sensitivity, [s], values, mode, errors, None,
                                               hours, model)
               for mode, values in sweeps.items() for s in schemes}
    out = {}
    for mode, values in sweeps.items():
        parts = [futures[mode, s.name].result() for s in schemes]
        out[mode] = {"mode": mode, "values": parts[0]["values"],
                     "results": {s.name: p["results"][s.name] for s, p in zip(schemes, parts)}}
    return out


_SWEEP_KEYS = ("a_max_mean", "a_max_rms", "b_max_rms", "cycle_s")


def sweeps_record(sens: dict) -> dict:
    """:func:`timing_sweeps` as storable values: per sweep and scheme, the ``computed`` (V,)
    settings (False where the scheme's moves alone outlast the cycle) and only their rows.

    Parameters
    ----------
    sens : dict
        ``{mode: sensitivity dict}`` (:func:`timing_sweeps`, SI).

    Returns
    -------
    dict
        ``{mode: {"values", "results": {scheme name: {"computed", key: rows}}}}`` with no NaN
        (:func:`sweeps_from_record` restores the sweeps).
    """
    out = {}
    for mode, sw in sens.items():
        res = {}
        for name, r in sw["results"].items():
            ok = np.isfinite(r["cycle_s"])
            res[name] = {"computed": ok, **{k: r[k][ok] for k in _SWEEP_KEYS}}
        out[mode] = {"values": np.asarray(sw["values"], dtype=float), "results": res}
    return out


def sweeps_from_record(record: dict) -> dict:
    """The sweeps of a :func:`sweeps_record` (NaN rows where a setting was not computed).

    Parameters
    ----------
    record : dict
        The stored form (:func:`sweeps_record`).

    Returns
    -------
    dict
        ``{mode: sensitivity dict}`` as :func:`timing_sweeps` returns it (SI).
    """
    out = {}
    for mode, rec in record.items():
        res = {}
        for name, r in rec["results"].items():
            ok = np.asarray(r["computed"], dtype=bool)
            res[name] = {}
            for k in _SWEEP_KEYS:
                rows = np.asarray(r[k], dtype=float)
                full = np.full((len(ok), *rows.shape[1:]), np.nan)
                full[ok] = rows
                res[name][k] = full
        out[mode] = {"mode": mode, "values": np.asarray(rec["values"], dtype=float),
                     "results": res}
    return out


def timing_sweeps_study(hours: float = 24.0, executor=None) -> dict:
    """The stored timing sweeps of the error-budget chapter: :func:`timing_sweeps` of the
    catalogue's options with the ``default`` sensor errors, the default error model and the
    book's sweep values.

    Parameters
    ----------
    hours : float
        Duration of each run (h).
    executor : concurrent.futures.Executor, optional
        As for :func:`timing_sweeps`.

    Returns
    -------
    dict
        ``schemes`` (names), ``errors`` (``SensorErrors.to_dict``), ``hours``, ``model``
        (``F``, SI, and the site latitude ``lat``, rad) and ``sweeps``
        (:func:`sweeps_record`).
    """
    from ..catalogue import OPTIONS, get_scheme

    schemes = [get_scheme(o) for o in OPTIONS]
    errors = SensorErrors.from_preset("default")
    model = ErrorModel()
    sens = timing_sweeps(schemes, errors, model, hours=hours, executor=executor)
    return {"schemes": list(OPTIONS), "errors": errors.to_dict(), "hours": float(hours),
            "model": {"F": np.asarray(model.F, dtype=float), "lat": float(model.site.lat)},
            "sweeps": sweeps_record(sens)}


def near_schuler(cycle_s, tol: float = 0.1, multiples: int = 4) -> np.ndarray:
    """Which cycle durations (s) lie within ``tol`` of k Schuler periods, k = 1..multiples."""
    ratio = np.asarray(cycle_s)[:, None] / (SCHULER_PERIOD_S * np.arange(1, multiples + 1)[None, :])
    return np.any(np.abs(ratio - 1) < tol, axis=1)


def sweep_verdicts(sens: dict) -> dict:
    """Where claim 6 holds along each sweep of :func:`timing_sweeps`, for both Monte Carlo cases.

    Parameters
    ----------
    sens : dict
        ``{mode: sensitivity dict}`` (:func:`timing_sweeps`).

    Returns
    -------
    dict
        ``{mode: {"values": swept values (SI), "a" | "b": verdicts}}``, the verdicts of the
        case's ``max_rms`` (:func:`ranking`): ``best_all`` (V,) Option 5 lowest in all seven
        indicators; ``claim60`` (V,) and, in position and velocity, > 60 % below Option 1;
        ``worst_pv_reduction`` (V,) the smallest reduction vs Option 1 over the four position
        and velocity indicators (fraction) and ``best_setting`` the index of its maximum;
        ``lowest_pv_counts`` ``{scheme: settings x indicators where it is lowest}`` over the
        four; ``beats_pv`` ``{other scheme: (V,) bool}`` (:func:`ranking`).
    """
    out = {}
    for mode, sw in sens.items():
        out[mode] = {"values": sw["values"]}
        for case in ("a", "b"):
            rk = ranking(sw, f"{case}_max_rms")
            red = rk["reduction_ref"]
            worst = red[:, :4].min(axis=1)   # the smallest reduction over lat, lon, ve, vn
            out[mode][case] = {
                "best_all": rk["candidate_best_all"],
                "claim60": np.all(red[:, :4] > 0.6, axis=1) & rk["candidate_best_all"],
                "worst_pv_reduction": worst,
                "best_setting": ties.argmax(np.where(np.isfinite(worst), worst, -np.inf)),
                "lowest_pv_counts": {k: int(np.sum(rk["best"][:, :4] == k)) for k in rk["names"]},
                "beats_pv": rk["beats_pv"]}
    return out
