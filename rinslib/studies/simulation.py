"""The navigation-simulation chapter's studies on Monte Carlo results of the nonlinear
simulation (:mod:`rinslib.montecarlo`): the simulator's own error, run summaries, paired
reductions and claim 6, the error curves' bands and the breakdown by error source.

Configurations are ``{name: SimConfig}``, results ``{name: MonteCarloResult}``. Per-run
indicators, curves and the perfect-IMU errors are in the display units of the Monte Carlo
indicators (m, m/s, arcsec, :func:`rinslib.montecarlo.compute_metrics`).
"""
from __future__ import annotations

import math

import numpy as np

from .. import ties
from ..montecarlo import case_name, simulate_run
from ..sensors import SensorErrors
from ..units import INDICATOR_NAMES, indicator_factors
from .budget import error_source_breakdown

__all__ = ["simulation_settings", "cycle_times", "perfect_imu_errors", "run_summaries",
           "paired_reduction", "claim6", "error_bands", "indicator_ratios", "breakdowns"]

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
    f = indicator_factors()
    out = []
    for cfg in configs.values():
        x = simulate_run(cfg, SensorErrors.from_preset("perfect")) * f
        out.append({"horizontal": np.hypot(x[:, 0], x[:, 1]).max(),
                    "velocity": np.abs(x[:, 2:4]).max(), "attitude": np.abs(x[:, 4:]).max()})
    return out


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
    return [error_source_breakdown(c, errors) for c in configs.values()]
