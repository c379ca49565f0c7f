"""Nonlinear spot checks of the envelope: its extreme points in the full simulation.

For each option, the best and the worst point of the envelope (the configuration, preset,
timing and case-a sign setting with the lowest and the highest value of one indicator,
:func:`envelope_extremes`) is run in the nonlinear Monte Carlo simulation
(:func:`rinslib.montecarlo.run_monte_carlo`: strapdown navigation of the simulated IMU,
noise drawn per run, case a: the constant errors fixed at the point's signed values) and
compared with the linear model on the simulation's output times (:func:`spot_check`):

* ``rel_path`` per indicator: ``max_t |mean_runs x_nl(t) - x_lin(t)| / max_t |x_lin(t)|``,
  the criterion of :func:`rinslib.studies.cross_validate` (:data:`TOLERANCE`) applied to the
  mean over the runs; the noise of that mean is allowed for: ``confirmed`` when
  ``max_t (|mean_runs x_nl - x_lin| - 3 sqrt(v(t) / runs)) < TOLERANCE max_t |x_lin|`` in
  every indicator, ``v`` the linear model's exact noise variance (three standard errors of
  the run mean);
* ``rel_indicator``: the mean over the runs of ``max_t |x_nl|`` against the linear
  indicator ``max_t sqrt(x_lin^2 + v)`` of the envelope, relative.

Only case-a points are spot-checked: with the constant errors fixed, 50 runs determine the
nonlinear indicator to a fraction of a percent; a case-b point would compare two samples of
50 error draws.
"""
from __future__ import annotations

import numpy as np

from ..errormodel import (ErrorModel, noise_indicator_var, noise_levels, parameter_vector,
                          unit_responses)
from .. import ties
from ..sensors import SensorErrors
from ..terms import N_TERMS
from .evaluate import timing_turntable

__all__ = ["TOLERANCE", "signed_errors", "envelope_extremes", "spot_check", "spot_checks"]

TOLERANCE = 0.02
"""The cross-validation tolerance: linear and nonlinear paths within 2 % of the linear
envelope (:func:`rinslib.studies.cross_validate`)."""
_CASE_A = ("a", "a-worst", "a-best")


def signed_errors(preset: str, signs) -> SensorErrors:
    """A preset's sensor errors with the signs of a pattern applied to its constant terms.

    Units: returns (SI).
    """
    s = np.asarray(signs, dtype=float)
    if s.shape != (N_TERMS,) or not np.all(np.abs(s) == 1):
        raise ValueError(f"signs must be {N_TERMS} values of +1 or -1")
    e = SensorErrors.from_preset(preset)
    return SensorErrors.from_vector(parameter_vector(e) * s, like=e)


def envelope_extremes(env, indicator: int = 0) -> list:
    """The best and the worst case-a point of each option for one indicator.

    Units: returns (SI).
    """
    if not (isinstance(indicator, (int, np.integer)) and 0 <= indicator < 7):
        raise ValueError(f"indicator must be an index 0..6, got {indicator!r}")
    cols = [i for i, c in enumerate(env.cases) if c in _CASE_A]
    if not cols:
        raise ValueError("the envelope has no case-a columns")
    out = []
    for o in env.options:
        v = env.values[o][:, :, :, cols, indicator]                     # (C, P, G, 3)
        for which, pick, gone in (("best", ties.argmin, np.inf), ("worst", ties.argmax, -np.inf)):
            c, p, g, k = np.unravel_index(pick(np.where(np.isfinite(v), v, gone)), v.shape)
            case = env.cases[cols[k]]
            signs = np.ones(N_TERMS)
            if case == "a-worst":
                signs = env.worst_signs[o][c, p, g, indicator].astype(float)
            elif case == "a-best":
                signs = env.best_signs[o][c, p, g, indicator].astype(float)
            family, name, start = env.configs[o][c]
            out.append({"option": o, "which": which, "family": family, "scheme": name,
                        "start": int(start), "preset": env.presets[p],
                        "timing": env.timings[g], "case": case, "value": float(v[c, p, g, k]),
                        "signs": signs})
    return out


def spot_check(env, point: dict, runs: int = 50, hours: float = 24.0, imu_rate: float = 100.0,
               seed: int = 0, executor=None, progress=None, model: ErrorModel | None = None,
               force: bool = False) -> dict:
    """One envelope point in the nonlinear Monte Carlo against the linear model.

    Parameters
    ----------
    env : rinslib.envelope.Envelope
        The envelope the point belongs to (its schemes).
    point : dict
        An entry of :func:`envelope_extremes`.
    runs : int
        Monte Carlo runs (case a: constant errors fixed, noise per run).
    hours : float
        Duration (h).
    imu_rate : float
        IMU rate of the simulation (Hz).
    seed : int
        Seed of the runs' noise.
    executor : concurrent.futures.Executor, optional
        Passed to :func:`rinslib.montecarlo.run_monte_carlo`.
    progress : callable, optional
        ``progress(n_done_runs)``.
    model : rinslib.errormodel.ErrorModel, optional
        Also the site and Earth model of the simulation.
    force : bool
        Run beyond the resource budget.

    Returns
    -------
    dict
        The point's fields plus ``linear`` (7,) the linear indicator ``max_t sqrt(x^2 +
        v)`` on the simulation's times, ``nonlinear`` (7,) the mean over the runs of
        ``max_t |x|``, ``nonlinear_stderr`` (7,), ``rel_indicator`` (7,), ``rel_path`` (7,),
        ``rel_beyond_noise`` (7,) and ``confirmed`` (module docstring),
        ``runs``, ``hours``, ``imu_rate``, ``wall_s``; SI (m, m/s, rad).
    """
    from ..montecarlo import SimConfig, run_monte_carlo

    model = model or ErrorModel()
    base = env.schemes[point["option"]][point["scheme"]]
    scheme = base.with_start(point["start"])
    tt = timing_turntable(base, *point["timing"])
    errors = signed_errors(point["preset"], point["signs"])
    cfg = SimConfig(scheme, hours=hours, imu_rate=imu_rate, turntable=tt, site=model.site,
                    earth=model.earth)
    mc = run_monte_carlo(cfg, errors, runs=runs, seed=seed, case="a", executor=executor,
                         progress=progress, force=force)
    lin = unit_responses(scheme, tt, times=cfg.times, model=model,
                         pvec=parameter_vector(errors), keep_states=False).Y[..., 0]
    var = noise_indicator_var(model, cfg.times, *noise_levels(errors))
    out = mc.outputs                                                    # (runs, T, 7) SI
    per_run = np.abs(out).max(axis=1)
    lin_ind = np.sqrt(lin ** 2 + var).max(axis=0)
    env_lin = np.abs(lin).max(axis=0)
    scale = np.where(env_lin > 0, env_lin, 1.0)
    diff = np.abs(out.mean(axis=0) - lin)
    rel_path = diff.max(axis=0) / scale
    rel_beyond_noise = np.maximum(diff - 3 * np.sqrt(var / runs), 0.0).max(axis=0) / scale
    res = {k: v for k, v in point.items()}
    res.update(linear=lin_ind, nonlinear=per_run.mean(axis=0),
               nonlinear_stderr=per_run.std(axis=0, ddof=1) / np.sqrt(runs) if runs > 1
               else np.zeros(7), rel_indicator=per_run.mean(axis=0) / lin_ind - 1.0,
               rel_path=rel_path, rel_beyond_noise=rel_beyond_noise,
               confirmed=bool(np.all(rel_beyond_noise < TOLERANCE)), runs=runs,
               hours=hours, imu_rate=imu_rate, wall_s=mc.wall_s)
    return res


def spot_checks(env, runs: int = 50, hours: float = 24.0, imu_rate: float = 100.0,
                seed: int = 0, indicator: int = 0, executor=None, progress=None,
                model: ErrorModel | None = None) -> list:
    """:func:`spot_check` of every point of :func:`envelope_extremes`."""
    points = envelope_extremes(env, indicator)
    out = []
    for i, pt in enumerate(points):
        out.append(spot_check(env, pt, runs, hours, imu_rate, seed, executor, model=model))
        if progress is not None:
            progress(i + 1, len(points))
    return out
