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
from ._checks import _require_scheme
from ..docparams import shared_parameters

__all__ = ["cross_validate", "cross_validations", "indicator_estimates"]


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
def indicator_estimates(schemes, stats: dict, errors, linear_runs: int = 1000,
                        linear_seed: int = 1, mc_runs: int = 50, mc_seed: int = 0,
                        hours: float = 24.0, imu_rate: float = 100.0) -> dict:
    """Three estimates of the paper's indicator ``E[max_t |x|]``, case a.

    The exact ``max_t`` RMS of the linear model, runs of the linear model
    (:func:`rinslib.errormodel.sampled_indicators`) and runs of the nonlinear simulation
    (:func:`rinslib.montecarlo.run_monte_carlo`), each sampled value with its standard error.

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

    Returns
    -------
    dict
        ``estimates``: ``{scheme name: {"linear", "nonlinear": (mean, standard error)}}``, (7,) in
        the display units of the Monte Carlo indicators (m, m/s, arcsec,
        :func:`rinslib.montecarlo.compute_metrics`); ``zmax`` (schemes, 7) the |nonlinear -
        linear| difference in combined standard errors, its ``median`` and ``largest``,
        the ``worst_indicator`` (name) and ``worst_scheme`` (index) of the largest, and the
        ``linear_runs`` and ``mc_runs``.
    """
    from ..montecarlo import SimConfig, run_monte_carlo

    sc = indicator_factors()
    p = parameter_vector(errors)
    arw, vrw = noise_levels(errors)
    est, zmax = {}, []
    for s in schemes:
        r = stats[s.name, "a"]["responses"]
        lin = sampled_indicators(r, p, arw, vrw, "a", runs=linear_runs, seed=linear_seed)
        mc = run_monte_carlo(SimConfig(s, hours=hours, imu_rate=imu_rate), errors, runs=mc_runs,
                             seed=mc_seed)
        ind = mc.indicators("max")                        # reporting units (m, m/s, arcsec)
        nl_mean, nl_se = ind.mean(axis=0), ind.std(axis=0, ddof=1) / math.sqrt(mc_runs)
        li_mean, li_se = lin["max_mean"] * sc, lin["max_std"] * sc / math.sqrt(linear_runs)
        zmax.append(np.abs(nl_mean - li_mean) / np.hypot(nl_se, li_se))
        est[s.name] = {"linear": (li_mean, li_se), "nonlinear": (nl_mean, nl_se)}
    zmax = np.array(zmax)
    return {"estimates": est, "zmax": zmax, "median": float(np.median(zmax)),
            "largest": float(zmax.max()),
            "worst_indicator": INDICATOR_NAMES[ties.argmax(zmax.max(axis=0))],
            "worst_scheme": ties.argmax(zmax.max(axis=1)), "linear_runs": linear_runs,
            "mc_runs": mc_runs}
