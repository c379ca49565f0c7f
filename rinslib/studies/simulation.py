"""The navigation-simulation chapter's studies on Monte Carlo results of the nonlinear
simulation (:mod:`rinslib.montecarlo`): the simulator's own error, run summaries, paired
reductions and claim 6, the error curves' bands and the breakdown by error source.

Configurations are ``{name: SimConfig}``, results ``{name: MonteCarloResult}``. Per-run
indicators, curves and the perfect-IMU errors are in the display units of the Monte Carlo
indicators (m, m/s, arcsec, :func:`rinslib.montecarlo.compute_metrics`).
"""
from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from .. import ties
from ..montecarlo import (METRICS, MonteCarloResult, SimConfig, case_name, compute_metrics,
                          run_keys, run_monte_carlo, simulate_batch, simulate_run)
from ..sensors import SensorErrors
from ..units import INDICATOR_NAMES, indicator_factors
from .budget import error_source_breakdown

__all__ = ["simulation_settings", "cycle_times", "perfect_imu_errors", "run_summaries",
           "paired_reduction", "claim6", "error_bands", "indicator_ratios", "breakdowns",
           "monte_carlo_indicators", "RunIndicators", "book_configs", "BIASES_NOISE_ZEROED",
           "biases_noise_errors", "biases_noise_study"]

_CLAIM6_CHECKS = (("option1", ("lat_m", "lon_m", "ve_mps", "vn_mps"), 60.0),
                  ("option2", ("lon_m", "ve_mps", "yaw_arcsec"), 30.0),
                  ("option4", ("lon_m", "ve_mps", "yaw_arcsec"), 0.0))
"""Claim 6's reductions of option5: (other scheme, indicators, threshold %)."""


def simulation_settings(cfg, errors: SensorErrors, case: str = "a") -> dict:
    """Every setting of a simulation as plain SI values: ``case`` (canonical), ``hours``,
    ``imu_rate`` (Hz), ``rate``, ``accel``, ``dwell``, ``site`` (lat, lon rad, h m), ``earth``,
    ``output_interval`` (s), ``sensor`` (JSON values) and ``default_preset`` (bool)."""
    tt = cfg.turntable
    return {"case": case_name(case), "hours": cfg.hours, "imu_rate": cfg.imu_rate,
            "rate": tt.rate, "accel": tt.accel, "dwell": tt.dwell,
            "site": (cfg.site.lat, cfg.site.lon, cfg.site.h), "earth": cfg.earth.name,
            "output_interval": cfg.output_interval, "sensor": errors.to_dict(),
            "default_preset": errors == SensorErrors.from_preset("default")}


def cycle_times(configs: dict) -> list[float]:
    """One turntable cycle of each configuration's scheme (s)."""
    return [c.trajectory().cycle_time for c in configs.values()]


def perfect_imu_errors(configs: dict) -> list[dict]:
    """Max over one run of a perfect IMU (all errors zero) per configuration: ``horizontal``
    position (m), ``velocity`` (m/s) and ``attitude`` (display unit arcsec) errors."""
    return _per_config(_perfect_imu_error, configs.values())


def _perfect_imu_error(cfg) -> dict:
    x = simulate_run(cfg, SensorErrors.from_preset("perfect")) * indicator_factors()
    return {"horizontal": np.hypot(x[:, 0], x[:, 1]).max(),
            "velocity": np.abs(x[:, 2:4]).max(), "attitude": np.abs(x[:, 4:]).max()}


def _per_config(func, configs) -> list:
    """``[func(cfg) for cfg in configs]`` on a thread per core (the simulation kernel runs
    without the interpreter lock; each result is independent of the others)."""
    configs = list(configs)
    workers = min(len(configs), os.cpu_count() or 1)
    if workers <= 1:
        return [func(c) for c in configs]
    with ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(func, configs))


def run_summaries(results: dict, metric: str | None = None) -> list[dict]:
    """``MonteCarloResult.summary(metric)`` of each result: mean and std per indicator."""
    return [r.summary(metric) for r in results.values()]


def paired_reduction(res_a, res_b, metric: str | None = None):
    """``100 (1 - mean_a / mean_b)`` per indicator (%, (7,)) and its paired standard error (%,
    from the run-by-run differences of common random numbers; zeros for a single run)."""
    ia, ib = res_a.indicators(metric), res_b.indicators(metric)
    red = 100.0 * (1.0 - ia.mean(0) / ib.mean(0))
    d = ia - ib
    se = 100.0 * d.std(0, ddof=1) / math.sqrt(d.shape[0]) / ib.mean(0) if d.shape[0] > 1 \
        else np.zeros(d.shape[1])
    return red, se


def claim6(results: dict, metric: str | None = None) -> list[dict]:
    """Claim 6 on the simulation: option5 lowest of all in every indicator, and the reductions
    against Options 1, 2, 4 (:func:`paired_reduction`).

    One record per sub-claim and indicator: ``indicator``, ``lowest`` (scheme name) or
    ``other``, ``reduction`` and ``se`` (%) and ``threshold`` (%), and ``holds``.
    """
    o = {r.config.scheme.name: r for r in results.values()}
    if not {"option1", "option2", "option4", "option5"} <= set(o):
        raise ValueError("claim 6 needs option1, option2, option4 and option5")
    means = {n: o[n].indicators(metric).mean(0) for n in o}
    rows = []
    for i, k in enumerate(INDICATOR_NAMES):
        best = list(means)[ties.argmin([means[n][i] for n in means])]
        rows.append({"indicator": k, "lowest": best, "holds": best == "option5"})
    for ref, keys, thr in _CLAIM6_CHECKS:
        red, se = paired_reduction(o["option5"], o[ref], metric)
        for k in keys:
            i = INDICATOR_NAMES.index(k)
            rows.append({"indicator": k, "other": ref, "reduction": red[i], "se": se[i],
                         "threshold": thr, "holds": bool(red[i] > thr)})
    return rows


def error_bands(results: dict, band: str = "minmax") -> list[dict]:
    """Per result: ``t`` (h) and the ``curves`` (k, T, 7) in display units whose range and
    mean a band shows: every run (``"minmax"``) or the mean ± 1 std over the runs (``"std"``)."""
    out = []
    for res in results.values():
        x = res.outputs * indicator_factors()
        if band == "std":
            mean, sd = x.mean(axis=0), x.std(axis=0)
            x = np.stack([mean - sd, mean + sd])
        out.append({"t": res.times / 3600.0, "curves": x})
    return out


def indicator_ratios(results: dict, metric: str | None = None, ref: str = "option1") -> list:
    """Per result: its mean indicators over the runs and their std (ddof 1, None for one run)
    divided by the mean of the reference ``ref``."""
    base = results[ref].indicators(metric).mean(axis=0)
    out = []
    for res in results.values():
        ind = res.indicators(metric)
        out.append((ind.mean(axis=0) / base,
                    ind.std(axis=0, ddof=1) / base if ind.shape[0] > 1 else None))
    return out


def breakdowns(configs: dict, errors: SensorErrors) -> list[dict]:
    """:func:`rinslib.studies.error_source_breakdown` (max horizontal error, m) per configuration."""
    return _per_config(lambda c: error_source_breakdown(c, errors), configs.values())


# -- per-run indicators: the stored form of a Monte Carlo --------------------------------------
def monte_carlo_indicators(configs: dict, errors: SensorErrors, runs: int = 50, seed: int = 0,
                           subset: dict | None = None, executor=None) -> dict:
    """Per-run indicators of a case-a Monte Carlo of each configuration, every metric.

    Parameters
    ----------
    configs : dict
        ``{name: SimConfig}``.
    errors : rinslib.sensors.SensorErrors
        The constant errors (fixed in every run) and the noise densities, SI.
    runs, seed : int
        The Monte Carlo's runs and seed (:func:`rinslib.montecarlo.run_monte_carlo`).
    subset : dict, optional
        ``{name: run indices}``: only those runs of only those configurations, each the same
        run as in the full Monte Carlo (its noise key of :func:`rinslib.montecarlo.run_keys`;
        a run does not depend on the others of its batch). Default every run of every
        configuration, through :func:`rinslib.montecarlo.run_monte_carlo`.
    executor : concurrent.futures.Executor, optional
        Spreads the runs of the full Monte Carlo (same numbers).

    Returns
    -------
    dict
        ``{name: {"runs": run indices (k,), metric: (k, 7) indicators}}`` for each metric of
        :data:`rinslib.montecarlo.METRICS`, in m, m/s, arcsec.
    """
    out = {}
    keys = run_keys(seed, runs)[0]
    for name, cfg in configs.items():
        if subset is None:
            idx = np.arange(runs)
            x = run_monte_carlo(cfg, errors, runs=runs, seed=seed, executor=executor).outputs
        elif name in subset:
            idx = np.asarray(subset[name], dtype=int)
            if idx.ndim != 1 or np.any((idx < 0) | (idx >= runs)):
                raise ValueError(f"subset of {name}: run indices in 0..{runs - 1}, got "
                                 f"{subset[name]!r}")
            x = simulate_batch(cfg, [errors] * len(idx), keys[idx])
        else:
            continue
        out[name] = {"runs": idx, **{m: compute_metrics(x, m) for m in METRICS}}
    return out


@dataclass
class RunIndicators(MonteCarloResult):
    """A Monte Carlo result that holds the per-run indicators, not the curves.

    :meth:`indicators`, :meth:`summary`, ``runs`` and ``samples`` are those of the
    :class:`~rinslib.montecarlo.MonteCarloResult` it was computed as; ``outputs`` and ``times``
    are ``None``.

    Parameters
    ----------
    per_run : dict
        ``{metric: (runs, 7) indicators}`` in m, m/s, arcsec (:func:`monte_carlo_indicators`).
    """

    per_run: dict = field(default_factory=dict)

    @property
    def runs(self) -> int:
        """Number of runs."""
        return int(np.shape(self.per_run[self.metric])[0])

    def indicators(self, metric: str | None = None) -> np.ndarray:
        """Per-run indicators (runs, 7), m, m/s, arcsec."""
        return self.per_run[metric or self.metric]


def book_configs(hours: float = 24.0, imu_rate: float = 100.0, rate_dps: float = 10.0,
                 accel_dps2: float = 10.0, dwell_s: float = 60.0) -> dict:
    """``{name: SimConfig}`` of the catalogue's options with one turntable timing (deg/s,
    deg/s^2, s), ``hours`` (h) at ``imu_rate`` (Hz): the navigation-simulation chapter's."""
    from ..catalogue import OPTIONS, get_scheme
    from ..turntable import Turntable

    tt = Turntable.from_degrees(rate_dps=rate_dps, accel_dps2=accel_dps2, dwell_s=dwell_s)
    return {n: SimConfig(get_scheme(n), hours=hours, imu_rate=imu_rate, turntable=tt)
            for n in OPTIONS}


BIASES_NOISE_ZEROED = ("gyro_sf", "gyro_misalignment", "accel_sf", "accel_misalignment")
"""The sensor-error attributes set to zero in the "biases and noise only" simulation."""


def biases_noise_errors(errors: SensorErrors | None = None) -> SensorErrors:
    """``errors`` (default the ``default`` preset) without installation and scale-factor
    errors (:data:`BIASES_NOISE_ZEROED` set to zero): biases and noise only."""
    errors = SensorErrors.from_preset("default") if errors is None else errors
    return errors.replace(**{a: np.zeros_like(getattr(errors, a)) for a in BIASES_NOISE_ZEROED})


def biases_noise_study(runs: int = 50, seed: int = 0, hours: float = 24.0,
                       imu_rate: float = 100.0, rate_dps: float = 10.0, accel_dps2: float = 10.0,
                       dwell_s: float = 60.0, executor=None) -> dict:
    """The stored "biases and noise only" Monte Carlo of the navigation-simulation chapter.

    Case a of :func:`book_configs` with :func:`biases_noise_errors` of the ``default`` preset.

    Parameters
    ----------
    runs, seed : int
        Runs and seed of the Monte Carlo.
    hours, imu_rate : float
        Duration (h) and IMU rate (Hz).
    rate_dps, accel_dps2, dwell_s : float
        Turntable rate (deg/s), acceleration (deg/s^2) and dwell (s).
    executor : concurrent.futures.Executor, optional
        Spreads the runs (same numbers).

    Returns
    -------
    dict
        ``runs``, ``seed``, ``settings`` ``{name: simulation_settings}`` (SI) and
        ``indicators`` ``{name: {metric: (runs, 7)}}`` (:func:`monte_carlo_indicators`).
    """
    configs = book_configs(hours, imu_rate, rate_dps, accel_dps2, dwell_s)
    errors = biases_noise_errors()
    ind = monte_carlo_indicators(configs, errors, runs, seed, executor=executor)
    return {"runs": runs, "seed": seed,
            "settings": {n: simulation_settings(c, errors) for n, c in configs.items()},
            "indicators": {n: {m: v[m] for m in METRICS} for n, v in ind.items()}}
