"""The stored heavy studies of the navigation-simulation and error-budget chapters, read back
with a live spot check.

``make results`` computes the studies (:mod:`rinslib.stored`: ``timing_sweeps``,
``indicator_estimates``, ``simulation_biases_noise``) into ``data/results/``; each function
here reads one (:func:`rinslib.store.load_study`, which refuses an absent or stale file and
names the command that regenerates it), checks that it was computed for the inputs the
chapter gives (:func:`rinslib.store.same_inputs`, else ValueError), recomputes a small seeded
sample of it live through the same library function and compares
(:func:`rinslib.store.compare`). Values are those of the studies (SI, or the display units
of the Monte Carlo indicators: m, m/s, arcsec).
"""
from __future__ import annotations

import numpy as np

from ..errormodel import ErrorModel
from ..sensors import SensorErrors
from ..store import compare, load_study, same_inputs

__all__ = ["check_timing_sweeps", "stored_timing_sweeps", "check_indicator_estimates",
           "stored_indicator_estimates", "check_monte_carlo", "stored_monte_carlo"]


def _model_record(model) -> dict:
    return {"F": np.asarray(model.F, dtype=float), "lat": float(model.site.lat)}


# -- the timing sweeps --------------------------------------------------------------------------
def check_timing_sweeps(sens: dict, schemes, errors, model=None, hours: float = 24.0,
                        spot: int = 4, seed: int = 0) -> dict:
    """Recompute ``spot`` seeded settings of timing sweeps live and compare them.

    Parameters
    ----------
    sens : dict
        ``{mode: sensitivity dict}`` (:func:`rinslib.studies.timing_sweeps`, SI), e.g. stored.
    schemes : sequence of rinslib.schemes.Scheme
        The swept schemes (by name in ``sens``).
    errors : rinslib.sensors.SensorErrors
    model : rinslib.errormodel.ErrorModel, optional
    hours : float
        Duration of the runs (h).
    spot : int
        Settings recomputed, drawn without replacement among the computed (sweep, scheme,
        setting) triples.
    seed : int
        Seed of the draw.

    Returns
    -------
    dict
        :func:`rinslib.store.compare` of every quantity of :func:`rinslib.studies.sweep` at
        those settings.
    """
    from .sweeps import sensitivity

    model = model or ErrorModel()
    by_name = {s.name: s for s in schemes}
    points = [(mode, name, i) for mode, sw in sens.items() for name, r in sw["results"].items()
              for i in np.flatnonzero(np.isfinite(r["cycle_s"]))]
    rng = np.random.default_rng(seed)
    pick = sorted(rng.choice(len(points), size=min(spot, len(points)), replace=False))
    pairs, where = [], []
    for j in pick:
        mode, name, i = points[j]
        sw = sens[mode]
        live = sensitivity([by_name[name]], sw["values"][[i]], mode, errors, hours=hours,
                           model=model)["results"][name]
        for key, value in live.items():
            pairs.append((sw["results"][name][key][[i]], value))
        where.append(f"{mode} {i + 1} of {name}")
    total = sum(len(sw["values"]) * len(sw["results"]) for sw in sens.values())
    return compare(pairs, f"{len(pick)} of the {total} stored sweep settings ({', '.join(where)})")


def stored_timing_sweeps(schemes, errors, model=None, hours: float = 24.0, spot: int = 4,
                         seed: int = 0) -> tuple:
    """The stored timing sweeps (study ``timing_sweeps``) and their spot check.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
        Must be the stored study's (the catalogue's options).
    errors : rinslib.sensors.SensorErrors
        Must be the stored study's (the ``default`` preset).
    model : rinslib.errormodel.ErrorModel, optional
        Must be the stored study's (the default model).
    hours : float
        Duration (h), must be the stored study's.
    spot, seed : int
        As for :func:`check_timing_sweeps`.

    Returns
    -------
    tuple
        ``(sens, check)``: :func:`rinslib.studies.timing_sweeps` as stored (SI) and
        :func:`check_timing_sweeps`.

    Raises
    ------
    rinslib.store.StaleResultError
        If the stored file is absent or stale.
    ValueError
        If it was computed for other inputs.
    """
    from .sweeps import sweeps_from_record

    name = "timing_sweeps"
    rec = load_study(name)[0]
    model = model or ErrorModel()
    same_inputs(name, [rec["schemes"], rec["errors"], rec["hours"], rec["model"]],
                [[s.name for s in schemes], errors.to_dict(), float(hours), _model_record(model)],
                "schemes, sensor errors, duration or error model")
    sens = sweeps_from_record(rec["sweeps"])
    return sens, check_timing_sweeps(sens, schemes, errors, model, hours, spot, seed)


# -- the three estimates of E[max_t |x|] -------------------------------------------------------
def check_indicator_estimates(est: dict, schemes, stats: dict, errors, linear_seed: int = 1,
                              mc_seed: int = 0, hours: float = 24.0, imu_rate: float = 100.0,
                              spot: int = 4, seed: int = 0) -> dict:
    """Recompute a seeded part of :func:`rinslib.studies.indicator_estimates` live.

    One scheme's linear-model sample in full (its mean and standard error) and ``spot``
    runs of another scheme's nonlinear Monte Carlo (their indicators), both drawn with
    ``seed``.

    Parameters
    ----------
    est : dict
        The estimates (e.g. stored), with their ``nonlinear_runs``.
    schemes : sequence of rinslib.schemes.Scheme
    stats : dict
        :func:`rinslib.studies.linear_table6` of the schemes.
    errors : rinslib.sensors.SensorErrors
    linear_seed, mc_seed : int
        Seeds of the linear sample and of the Monte Carlo.
    hours, imu_rate : float
        Duration (h) and IMU rate (Hz) of the nonlinear runs.
    spot, seed : int
        Nonlinear runs recomputed, and the seed of the draws.

    Returns
    -------
    dict
        :func:`rinslib.store.compare` over the recomputed linear estimate and nonlinear runs.
    """
    from .crosscheck import linear_estimates, nonlinear_runs

    rng = np.random.default_rng(seed)
    names = [s.name for s in schemes]
    if len(names) < 2:
        raise ValueError("the spot check of the estimates needs two schemes or more")
    lin_s, nl_s = (schemes[k] for k in rng.choice(len(schemes), size=2, replace=False))
    runs = est["mc_runs"]
    idx = sorted(rng.choice(runs, size=min(spot, runs), replace=False).tolist())
    lin = linear_estimates([lin_s], stats, errors, est["linear_runs"], linear_seed)[lin_s.name]
    pairs = [(np.asarray(est["estimates"][lin_s.name]["linear"]), np.asarray(lin))]
    live = nonlinear_runs([nl_s], errors, runs, mc_seed, hours, imu_rate,
                          subset={nl_s.name: idx})[nl_s.name]
    pairs.append((np.asarray(est["nonlinear_runs"][nl_s.name])[idx], live))
    subject = (f"the {est['linear_runs']:,}-run linear sample of {lin_s.name} (1 of "
               f"{len(names)}) and {len(idx)} of the {runs * len(names)} stored nonlinear runs "
               f"(runs {', '.join(str(i + 1) for i in idx)} of {nl_s.name})")
    return compare(pairs, subject)


def stored_indicator_estimates(schemes, stats: dict, errors, linear_runs: int = 1000,
                               linear_seed: int = 1, mc_runs: int = 50, mc_seed: int = 0,
                               hours: float = 24.0, imu_rate: float = 100.0, model=None,
                               spot: int = 4, seed: int = 0) -> tuple:
    """The stored estimates of ``E[max_t |x|]`` (study ``indicator_estimates``) and their
    spot check.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
        Must be the stored study's (the catalogue's options).
    stats : dict
        :func:`rinslib.studies.linear_table6` of the schemes (for the spot check).
    errors : rinslib.sensors.SensorErrors
        Must be the stored study's (the ``default`` preset).
    linear_runs, linear_seed, mc_runs, mc_seed : int
        Must be the stored study's (:func:`rinslib.studies.indicator_estimates`).
    hours, imu_rate : float
        Must be the stored study's.
    model : rinslib.errormodel.ErrorModel, optional
        Must be the stored study's (the default model).
    spot, seed : int
        As for :func:`check_indicator_estimates`.

    Returns
    -------
    tuple
        ``(est, check)``: :func:`rinslib.studies.indicator_estimates` as stored and
        :func:`check_indicator_estimates`.

    Raises
    ------
    rinslib.store.StaleResultError
        If the stored file is absent or stale.
    ValueError
        If it was computed for other inputs.
    """
    name = "indicator_estimates"
    est = load_study(name)[0]
    settings = {"linear_runs": linear_runs, "linear_seed": linear_seed, "mc_runs": mc_runs,
                "mc_seed": mc_seed, "hours": float(hours), "imu_rate": float(imu_rate)}
    same_inputs(name, [est["schemes"], est["errors"], est["settings"], est["model"]],
                [[s.name for s in schemes], errors.to_dict(), settings,
                 _model_record(model or ErrorModel())],
                "schemes, sensor errors, runs, seeds, duration or error model")
    check = check_indicator_estimates(est, schemes, stats, errors, linear_seed, mc_seed, hours,
                                      imu_rate, spot, seed)
    return est, check


# -- a stored Monte Carlo of the navigation-simulation chapter --------------------------------
def check_monte_carlo(results: dict, configs: dict, errors: SensorErrors, runs: int,
                      seed: int, spot: int = 4, spot_seed: int = 0) -> dict:
    """Recompute ``spot`` seeded runs of one seeded configuration live and compare their
    indicators (every metric) with ``results``.

    Parameters
    ----------
    results : dict
        ``{name: RunIndicators or MonteCarloResult}`` (e.g. stored).
    configs : dict
        ``{name: SimConfig}``.
    errors : rinslib.sensors.SensorErrors
    runs, seed : int
        The Monte Carlo's runs and seed.
    spot, spot_seed : int
        Runs recomputed and the seed of the draw.

    Returns
    -------
    dict
        :func:`rinslib.store.compare` of the runs' indicators.
    """
    from ..montecarlo import METRICS
    from .simulation import monte_carlo_indicators

    rng = np.random.default_rng(spot_seed)
    name = list(configs)[int(rng.integers(len(configs)))]
    idx = sorted(rng.choice(runs, size=min(spot, runs), replace=False).tolist())
    live = monte_carlo_indicators({name: configs[name]}, errors, runs, seed,
                                  subset={name: idx})[name]
    pairs = [(results[name].indicators(m)[idx], live[m]) for m in METRICS]
    return compare(pairs, f"{len(idx)} of the {runs * len(configs)} stored runs (runs "
                          f"{', '.join(str(i + 1) for i in idx)} of {name})")


def stored_monte_carlo(name: str, configs: dict, errors: SensorErrors, runs: int, seed: int,
                       metric: str = "max", spot: int = 4, spot_seed: int = 0) -> tuple:
    """A stored case-a Monte Carlo (e.g. study ``simulation_biases_noise``) and its spot check.

    Parameters
    ----------
    name : str
        The stored study (:func:`rinslib.studies.simulation.biases_noise_study`'s form).
    configs : dict
        ``{name: SimConfig}``; must be the stored study's settings.
    errors : rinslib.sensors.SensorErrors
        Must be the stored study's.
    runs, seed : int
        Must be the stored study's.
    metric : str
        Default metric of the results.
    spot, spot_seed : int
        As for :func:`check_monte_carlo`.

    Returns
    -------
    tuple
        ``(results, check)``: ``{name: RunIndicators}`` (the per-run indicators, in the
        order of ``configs``) and :func:`check_monte_carlo`.

    Raises
    ------
    rinslib.store.StaleResultError
        If the stored file is absent or stale.
    ValueError
        If it was computed for other settings.
    """
    from .simulation import RunIndicators, simulation_settings

    rec = load_study(name)[0]
    same_inputs(name, [rec["runs"], rec["seed"], rec["settings"]],
                [runs, seed, {n: simulation_settings(c, errors) for n, c in configs.items()}],
                "runs, seed, schemes, timing, site or sensor errors")
    results = {n: RunIndicators(c, errors, "a", seed, None, None, metric,
                                per_run=rec["indicators"][n]) for n, c in configs.items()}
    return results, check_monte_carlo(results, configs, errors, runs, seed, spot, spot_seed)
