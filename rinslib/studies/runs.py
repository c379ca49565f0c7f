"""Simulated runs of schemes: the Monte Carlo navigation of one case, the static alignment at a
scheme's first stop, the emulated laboratory experiment of one scheme, and the rankings of
emulated one-run-per-scheme experiments.

Each takes value objects (:class:`~rinslib.schemes.Scheme`, :class:`~rinslib.turntable.
Turntable`, :class:`~rinslib.sensors.SensorErrors`) in SI and returns the model's result;
the laboratory studies run on the laboratory turntable (:func:`rinslib.sensors.
lab_turntable`: the paper's rate resolution, an assumed encoder error) with the timing of the
given turntable.
"""
from __future__ import annotations

from dataclasses import replace

from ..alignment import DEFAULT_DATASHEET, AlignmentTuning, align, predicted_error
from ..experiment import estimate_rankings, rankings, run_experiment
from ..montecarlo import METRICS, SimConfig, run_monte_carlo
from ..sensors import lab_turntable
from ..validation import one_of

__all__ = ["monte_carlo", "first_stop_alignment", "laboratory", "experiment",
           "experiment_rankings", "rankings_estimate"]


def monte_carlo(scheme, turntable, errors, hours: float = 24.0, imu_rate: float = 100.0,
                runs: int = 50, seed: int = 0, metric: str = "max", progress=None,
                force: bool = False):
    """``(SimConfig, MonteCarloResult)`` of case a: the constant ``errors`` in every run, noise
    per run (:func:`rinslib.montecarlo.run_monte_carlo`)."""
    one_of(metric, METRICS, "metric")
    cfg = SimConfig(scheme, hours=hours, imu_rate=imu_rate, turntable=turntable)
    return cfg, run_monte_carlo(cfg, errors, runs=runs, seed=seed, metric=metric,
                                progress=progress, force=force)


def first_stop_alignment(scheme, errors, minutes: float = 15.0, imu_rate: float = 100.0,
                         seed: int = 0, datasheet: str | None = None, force: bool = False):
    """``(Alignment, predicted (3,) rad, tuning)``: :func:`rinslib.alignment.align` at the first
    stop with the filter tuned for ``datasheet`` (a preset name; default
    :data:`rinslib.alignment.DEFAULT_DATASHEET`), and the errors the run's equivalent biases
    leave (:func:`rinslib.alignment.predicted_error`)."""
    tuning = AlignmentTuning.from_datasheet(datasheet or DEFAULT_DATASHEET)
    res = align(scheme, errors, minutes=minutes, seed=seed, imu_rate=imu_rate, tuning=tuning,
                history=False, force=force)
    return res, predicted_error(scheme, res.errors), tuning


def laboratory(turntable):
    """The laboratory turntable with the rate, acceleration and dwell of ``turntable``."""
    return replace(lab_turntable(), rate=turntable.requested_rate, accel=turntable.accel,
                   dwell=turntable.dwell)


def experiment(scheme, errors, turntable, align_minutes: float = 15.0, hours: float = 24.0,
               runs: int = 1, seed: int = 0, imu_rate: float = 100.0, metric: str = "max",
               progress=None, force: bool = False):
    """:func:`rinslib.experiment.run_experiment` on the laboratory turntable of ``turntable``'s
    timing (``metric`` checked first, for the record)."""
    one_of(metric, METRICS, "metric")
    return run_experiment(scheme, errors, align_minutes, hours, runs, seed,
                          laboratory(turntable), imu_rate=imu_rate, progress=progress,
                          force=force)


def experiment_rankings(errors, turntable, experiments: int = 2000, seed: int = 0,
                        null_scheme="option1", align_minutes: float = 15.0,
                        hours: float = 24.0, progress=None, force: bool = False):
    """:func:`rinslib.experiment.rankings` on the laboratory turntable of ``turntable``'s
    timing."""
    return rankings(errors, experiments=experiments, seed=seed, null_scheme=null_scheme,
                    align_minutes=align_minutes, hours=hours, turntable=laboratory(turntable),
                    progress=progress, force=force)


def rankings_estimate(experiments: int, hours: float = 24.0, variants: int = 2) -> dict:
    """Memory and time of :func:`experiment_rankings` (:func:`rinslib.experiment.
    estimate_rankings`), without running it."""
    return estimate_rankings(experiments, hours, variants)
