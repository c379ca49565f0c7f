"""The linear error model against the nonlinear simulation: the same constant errors curve by
curve (:func:`cross_validate`), and the paper's indicator ``E[max_t |x|]`` estimated three ways
(:func:`indicator_estimates`).

Curves are SI (m, m/s, rad). The nonlinear simulation (:mod:`rinslib.montecarlo`) is imported
inside the functions that run it, so that the linear studies do not load the numba kernel.
"""
from __future__ import annotations

import math

import numpy as np

from .. import ties
from ..errormodel import (ErrorModel, noise_levels, parameter_vector, sampled_indicators,
                          unit_responses)
from ..schemes import Scheme
from ..turntable import Turntable
from ..units import INDICATOR_NAMES, indicator_factors
from ..validation import InputError, nonnegative_integer, positive_integer, positive_number
from ._checks import _require_scheme
from ..docparams import shared_parameters

__all__ = ["cross_validate", "cross_validations", "linear_estimates", "nonlinear_runs",
           "indicator_estimates", "indicator_estimates_study"]


@shared_parameters
def cross_validate(scheme: Scheme, errors, hours: float = 24.0, imu_rate: float = 100.0,
                   turntable: Turntable | None = None, model: ErrorModel | None = None,
                   output_interval: float = 10.0) -> dict:
    """The linear model against the nonlinear simulation on the same constant errors.

    Noise off, compared at the simulation's output times (:mod:`rinslib.montecarlo`).

    Parameters
    ----------
    {scheme}
    errors : rinslib.sensors.SensorErrors
        Only the constant errors are used (``errors.deterministic()``).
    {hours}
    imu_rate : float
        IMU rate of the simulation (Hz).
    {turntable}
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


@shared_parameters
def cross_validations(schemes, errors, model: ErrorModel | None = None, hours: float = 24.0,
                      imu_rate: float = 100.0, turntable: Turntable | None = None) -> dict:
    """:func:`cross_validate` of several schemes.

    Parameters
    ----------
    {schemes}
    errors : rinslib.sensors.SensorErrors
        The constant errors (noise off).
    {model}
    hours, imu_rate : float
        Duration (h) and IMU rate (Hz) of the nonlinear runs.
    {turntable}

    Returns
    -------
    dict
        ``{scheme name: cross-validation dict}`` (SI curves, relative differences).
    """
    return {s.name: cross_validate(s, errors, hours=hours, imu_rate=imu_rate, model=model,
                                   turntable=turntable) for s in schemes}


@shared_parameters
def linear_estimates(schemes, stats: dict, errors, runs: int = 1000, seed: int = 1) -> dict:
    """The paper's indicator ``E[max_t |x|]``, case a, from runs of the linear model.

    Parameters
    ----------
    {schemes}
    stats : dict
        :func:`rinslib.studies.linear_table6` of the schemes (its case-a responses are reused).
    errors : rinslib.sensors.SensorErrors
    runs, seed : int
        Runs and seed of the sample (:func:`rinslib.errormodel.sampled_indicators`); each
        scheme's sample is drawn from the same seed, so a scheme alone gives its own numbers.

    Returns
    -------
    dict
        ``{scheme name: (mean, standard error)}``, (7,) each in the display units of the
        Monte Carlo indicators (m, m/s, arcsec, :func:`rinslib.montecarlo.compute_metrics`).
    """
    sc = indicator_factors()
    p = parameter_vector(errors)
    arw, vrw = noise_levels(errors)
    out = {}
    for s in schemes:
        r = stats[s.name, "a"]["responses"]
        lin = sampled_indicators(r, p, arw, vrw, "a", runs=runs, seed=seed)
        out[s.name] = (lin["max_mean"] * sc, lin["max_std"] * sc / math.sqrt(runs))
    return out


@shared_parameters
def nonlinear_runs(schemes, errors, runs: int = 50, seed: int = 0, hours: float = 24.0,
                   imu_rate: float = 100.0, subset: dict | None = None, executor=None) -> dict:
    """Per-run indicators ``max_t |x|`` of the nonlinear Monte Carlo, case a, default timing.

    Parameters
    ----------
    {schemes}
    errors : rinslib.sensors.SensorErrors
    runs, seed : int
        Runs and seed of the Monte Carlo.
    hours, imu_rate : float
        Duration (h) and IMU rate (Hz).
    subset : dict, optional
        ``{scheme name: run indices}``: only those runs
        (:func:`rinslib.studies.simulation.monte_carlo_indicators`).
    executor : concurrent.futures.Executor, optional
        Spreads the runs (same numbers).

    Returns
    -------
    dict
        ``{scheme name: (k, 7)}`` in m, m/s, arcsec, the rows of the runs computed.
    """
    from ..montecarlo import SimConfig
    from .simulation import monte_carlo_indicators

    configs = {s.name: SimConfig(s, hours=hours, imu_rate=imu_rate) for s in schemes}
    ind = monte_carlo_indicators(configs, errors, runs, seed, subset=subset, executor=executor)
    return {n: v["max"] for n, v in ind.items()}


def _estimate_settings(linear_runs, linear_seed, mc_runs, mc_seed, hours, imu_rate) -> tuple:
    """The settings of :func:`indicator_estimates`, checked before any run: runs integers
    >= 2 (a standard error needs two), seeds integers >= 0, ``hours`` and ``imu_rate`` > 0."""
    runs = []
    for value, what in ((linear_runs, "linear_runs"), (mc_runs, "mc_runs")):
        if positive_integer(value, what) < 2:
            raise InputError(what, f"must be at least 2 (a standard error needs two runs), "
                                   f"got {value!r}")
        runs.append(int(value))
    return (runs[0], nonnegative_integer(linear_seed, "linear_seed"), runs[1],
            nonnegative_integer(mc_seed, "mc_seed"), positive_number(hours, "hours"),
            positive_number(imu_rate, "IMU rate (Hz)"))


@shared_parameters
def indicator_estimates(schemes, stats: dict, errors, linear_runs: int = 1000,
                        linear_seed: int = 1, mc_runs: int = 50, mc_seed: int = 0,
                        hours: float = 24.0, imu_rate: float = 100.0, executor=None) -> dict:
    """Three estimates of the paper's indicator ``E[max_t |x|]``, case a.

    The exact ``max_t`` RMS of the linear model, runs of the linear model
    (:func:`linear_estimates`) and runs of the nonlinear simulation
    (:func:`nonlinear_runs`), each sampled value with its standard error.

    Parameters
    ----------
    {schemes}
    stats : dict
        :func:`rinslib.studies.linear_table6` of the schemes (its case-a responses are reused).
    errors : rinslib.sensors.SensorErrors
    linear_runs, linear_seed : int
        Runs and seed of the linear-model sample.
    mc_runs, mc_seed : int
        Runs and seed of the nonlinear Monte Carlo.
    hours, imu_rate : float
        Duration (h) and IMU rate (Hz) of the nonlinear runs.
    executor : concurrent.futures.Executor, optional
        Spreads the nonlinear runs (same numbers).

    Returns
    -------
    dict
        ``estimates``: ``{scheme name: {"linear", "nonlinear": (mean, standard error)}}``, (7,) in
        the display units of the Monte Carlo indicators (m, m/s, arcsec,
        :func:`rinslib.montecarlo.compute_metrics`); ``nonlinear_runs`` ``{scheme name:
        (mc_runs, 7)}`` the per-run indicators; ``zmax`` (schemes, 7) the |nonlinear -
        linear| difference in combined standard errors, its ``median`` and ``largest``,
        the ``worst_indicator`` (name) and ``worst_scheme`` (index) of the largest, and the
        ``linear_runs`` and ``mc_runs``.
    """
    linear_runs, linear_seed, mc_runs, mc_seed, hours, imu_rate = _estimate_settings(
        linear_runs, linear_seed, mc_runs, mc_seed, hours, imu_rate)
    lin = linear_estimates(schemes, stats, errors, linear_runs, linear_seed)
    runs = nonlinear_runs(schemes, errors, mc_runs, mc_seed, hours, imu_rate, executor=executor)
    est, zmax = {}, []
    for s in schemes:
        ind = runs[s.name]
        nl_mean, nl_se = ind.mean(axis=0), ind.std(axis=0, ddof=1) / math.sqrt(mc_runs)
        li_mean, li_se = lin[s.name]
        zmax.append(np.abs(nl_mean - li_mean) / np.hypot(nl_se, li_se))
        est[s.name] = {"linear": (li_mean, li_se), "nonlinear": (nl_mean, nl_se)}
    zmax = np.array(zmax)
    return {"estimates": est, "nonlinear_runs": runs, "zmax": zmax,
            "median": float(np.median(zmax)), "largest": float(zmax.max()),
            "worst_indicator": INDICATOR_NAMES[ties.argmax(zmax.max(axis=0))],
            "worst_scheme": ties.argmax(zmax.max(axis=1)), "linear_runs": linear_runs,
            "mc_runs": mc_runs}


def indicator_estimates_study(linear_runs: int = 1000, linear_seed: int = 1, mc_runs: int = 50,
                              mc_seed: int = 0, hours: float = 24.0, imu_rate: float = 100.0,
                              executor=None) -> dict:
    """The stored :func:`indicator_estimates` of the error-budget chapter: the catalogue's
    options, the ``default`` sensor errors, the default error model.

    Parameters
    ----------
    linear_runs, linear_seed, mc_runs, mc_seed : int
        As for :func:`indicator_estimates`.
    hours, imu_rate : float
        Duration (h, also of the linear model) and IMU rate (Hz).
    executor : concurrent.futures.Executor, optional
        Spreads the nonlinear runs (same numbers).

    Returns
    -------
    dict
        The :func:`indicator_estimates` result with ``schemes`` (names), ``errors``
        (``SensorErrors.to_dict``), ``settings`` (the parameters above) and ``model``
        (``F``, SI, and the site latitude ``lat``, rad).
    """
    from ..catalogue import OPTIONS, get_scheme
    from ..sensors import SensorErrors
    from .linear import linear_table6

    _estimate_settings(linear_runs, linear_seed, mc_runs, mc_seed, hours, imu_rate)  # first
    schemes = [get_scheme(o) for o in OPTIONS]
    errors = SensorErrors.from_preset("default")
    model = ErrorModel()
    stats = linear_table6(schemes, errors, model, hours=hours)
    est = indicator_estimates(schemes, stats, errors, linear_runs, linear_seed, mc_runs, mc_seed,
                              hours, imu_rate, executor=executor)
    settings = {"linear_runs": linear_runs, "linear_seed": linear_seed, "mc_runs": mc_runs,
                "mc_seed": mc_seed, "hours": float(hours), "imu_rate": float(imu_rate)}
    return {**est, "schemes": list(OPTIONS), "errors": errors.to_dict(), "settings": settings,
            "model": {"F": np.asarray(model.F, dtype=float), "lat": float(model.site.lat)}}
