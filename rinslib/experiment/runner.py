"""The emulated laboratory run: alignment, then navigation, in the nonlinear simulation.

One run (:func:`run_experiment`, ``runs`` of them per call) is what the paper's Section 7
does per scheme: the IMU is switched on (its turn-on biases drawn from the run's key,
:func:`rinslib.strapdown.run_errors`), aligned for ``align_minutes`` at the scheme's first
stop with the turntable still (:func:`rinslib.alignment.align`: coarse alignment and a
zero-velocity Kalman filter on the kernel's own erroneous increments), and then navigates
for ``hours`` from the aligned attitude while the turntable runs the scheme
(:func:`rinslib.montecarlo.simulate_batch` with ``SimConfig(initial_attitude_error=...)``,
the same realised errors and the run's key, so that the navigation sees the biases the
alignment saw). Velocity and position start without error (the base is known to be static,
the site surveyed).

Random streams: run ``i`` has the key ``k_i`` of :func:`rinslib.montecarlo.run_keys` (seed,
runs): it draws the turn-on biases and the navigation's noise and bias instability, and
seeds the alignment's own streams (``align(seed=k_i)``; they never coincide with the
navigation's). Same seed, same numbers, whatever the executor. Simplification: the
Gauss-Markov bias instability of the alignment and of the navigation are independent
stationary paths (not one path continued).

The linear counterpart (:func:`linear_counterpart`) of a run: the same realised constant
errors and the same alignment error as the initial attitude error in the linear model,
``y(t) = Y(t) p_i + R(t) e_i`` (:func:`rinslib.experiment.initial_response`), noise-free.
"""
from __future__ import annotations

import os
import time
from concurrent.futures import Executor, ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from ..alignment import Alignment, AlignmentTuning, align, estimate_alignment
from ..earth import DEFAULT_SITE, Site
from ..errormodel import ErrorModel, encoder_indicators, parameter_vector, unit_responses
from ..montecarlo import (METRICS, MonteCarloResult, SimConfig, estimate_monte_carlo, run_keys,
                          simulate_batch)
from ..schemes import Scheme
from ..sensors import SensorErrors, lab_turntable, require_errors
from ..strapdown import run_errors
from ..turntable import Turntable
from ..units import ARCSEC
from ..threads import one_blas_thread
from ..validation import check_budget, nonnegative_integer, positive_integer, positive_number
from .model import check_alignment, initial_response

__all__ = ["ExperimentResult", "run_experiment", "run_campaign", "campaign_seed",
           "estimate_experiment", "linear_counterpart", "ATTITUDE_NAMES"]

ATTITUDE_NAMES = ("roll_arcsec", "pitch_arcsec", "yaw_arcsec")
"""JSON keys of the alignment errors (arcsec)."""


@dataclass
class ExperimentResult:
    """Emulated laboratory runs of one scheme.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
    errors : rinslib.sensors.SensorErrors
        The IMU specification (SI; turn-on repeatabilities, bias instability, noise).
    seed : int
    align_minutes : float
        Alignment time (min).
    alignments : tuple of rinslib.alignment.Alignment
        One per run.
    navigation : rinslib.montecarlo.MonteCarloResult
        The navigation outputs of every run, ``(runs, n_out, 7)`` SI (its ``config`` is the
        case without the per-run initial attitude errors).
    run_errors : tuple of rinslib.sensors.SensorErrors
        Each run's realised errors (turn-on biases drawn).
    wall_s : float
        Wall time of alignment and navigation (s).

    Attributes
    ----------
    runs : int
    alignment_errors : numpy.ndarray
        (runs, 3) roll, pitch, yaw errors after the alignment (rad).
    """

    scheme: Scheme
    errors: SensorErrors
    seed: int
    align_minutes: float
    alignments: tuple
    navigation: MonteCarloResult
    run_errors: tuple
    wall_s: float = 0.0

    @property
    def runs(self) -> int:
        """Number of runs.

        Returns
        -------
        int
        """
        return self.navigation.runs

    @property
    def alignment_errors(self) -> np.ndarray:
        """The attitude errors the navigation starts with.

        Returns
        -------
        numpy.ndarray
            (runs, 3) roll, pitch, yaw (rad).
        """
        return np.array([a.attitude_error for a in self.alignments])

    def indicators(self, metric: str = "max") -> np.ndarray:
        """Per-run indicators (the Table 6/7 columns).

        Parameters
        ----------
        metric : str
            ``"max"`` (max |x| over the run, default), ``"rms"`` or ``"final"``.

        Returns
        -------
        numpy.ndarray
            (runs, 7) m, m/s, arcsec.
        """
        return self.navigation.indicators(metric)

    def to_dict(self, metric: str = "max") -> dict:
        """The JSON record (the ``experiment`` command): ``simulate``'s shape plus alignment.

        Parameters
        ----------
        metric : str
            The per-run metric of ``errors``.

        Returns
        -------
        dict
            ``scheme``, ``status``, ``hours``, ``runs``, ``metric``, ``samples_per_s``,
            ``errors`` (``{indicator: {"mean", "std"}}`` over the runs, m, m/s, arcsec),
            ``seed`` and ``alignment``: ``minutes``, ``{roll,pitch,yaw}_arcsec`` as
            ``{"mean", "std"}`` over the runs, ``sigma_arcsec`` (the filter's 1-sigma of the
            first run) and ``runs`` (per run: the three errors in arcsec).
        """
        nav = self.navigation
        e = self.alignment_errors / ARCSEC
        ddof = 1 if self.runs > 1 else 0
        al = {"minutes": self.align_minutes}
        for j, name in enumerate(ATTITUDE_NAMES):
            al[name] = {"mean": float(e[:, j].mean()), "std": float(e[:, j].std(ddof=ddof))}
        al["sigma_arcsec"] = {n.split("_")[0]: float(s / ARCSEC)
                              for n, s in zip(ATTITUDE_NAMES, self.alignments[0].sigma)}
        al["runs"] = [{n: float(v) for n, v in zip(ATTITUDE_NAMES, row)} for row in e]
        return {"scheme": self.scheme.name, "status": self.scheme.status,
                "hours": nav.config.hours, "runs": self.runs, "metric": metric,
                "samples_per_s": nav.samples_per_s, "errors": nav.summary(metric),
                "seed": self.seed, "alignment": al}


def estimate_experiment(cfg: SimConfig, runs: int, align_minutes: float,
                        n_workers: int | None = None) -> dict:
    """Memory and time of :func:`run_experiment`, without running it.

    Parameters
    ----------
    cfg : rinslib.montecarlo.SimConfig
        The navigation case.
    runs : int
        Runs (>= 1).
    align_minutes : float
        Alignment time (min).
    n_workers : int, optional
        Parallel workers.

    Returns
    -------
    dict
        ``bytes`` (B) and ``seconds`` (s): :func:`rinslib.montecarlo.estimate_monte_carlo`
        plus ``runs`` alignments (:func:`rinslib.alignment.estimate_alignment`), every run
        navigated on its own (no SIMD sharing: each has its own initial attitude).
    """
    nav = estimate_monte_carlo(cfg, 1, 1)
    al = estimate_alignment(align_minutes, cfg.imu_rate)
    cores = min(int(n_workers or os.cpu_count() or 1), os.cpu_count() or 1)
    return {"bytes": nav["bytes"] + runs * cfg.n_out * 7 * 8.0 + al["bytes"],
            "seconds": runs * (nav["seconds"] * 2 + al["seconds"]) / cores}


@one_blas_thread  # the same bits in any executor (rinslib.threads)
def _one_run(cfg: SimConfig, errors: SensorErrors, key, minutes: float,
             tuning: AlignmentTuning):
    """Align, then navigate from the aligned attitude (one worker task)."""
    e = run_errors(errors, key)
    al = align(cfg.scheme, e, minutes, cfg.site, cfg.turntable, seed=int(key),
               imu_rate=cfg.imu_rate, earth=cfg.earth, tuning=tuning, history=False,
               force=True)
    run_cfg = SimConfig(cfg.scheme, cfg.hours, cfg.imu_rate, cfg.turntable, cfg.site,
                        cfg.earth, cfg.output_interval,
                        initial_attitude_error=tuple(al.attitude_error))
    out = simulate_batch(run_cfg, [e], np.array([key], dtype=np.uint64), force=True)[0]
    return al, e, out


@one_blas_thread  # the caller's thread sets the count for the pool (rinslib.threads)
def run_experiment(scheme: Scheme, errors="lab", align_minutes: float = 15.0,
                   hours: float = 24.0, runs: int = 1, seed: int = 0,
                   turntable: Turntable | None = None, site: Site | None = None,
                   imu_rate: float = 100.0, executor: Executor | None = None,
                   progress=None, force: bool = False) -> ExperimentResult:
    """Emulated laboratory runs of a scheme: alignment, then navigation (module docstring).

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
    errors : rinslib.sensors.SensorErrors or str
        The IMU (default the ``lab`` preset).
    align_minutes : float
        Alignment time (min) > 0, not longer than the run.
    hours : float
        Navigation time (h) > 0.
    runs : int
        Runs (>= 1); the paper made one per scheme.
    seed : int
        Seed (>= 0) of the runs' keys.
    turntable : rinslib.turntable.Turntable, optional
        Default the laboratory turntable (:func:`rinslib.sensors.lab_turntable`: the
        paper's rate resolution, an assumed encoder error, the assumed timing).
    site : rinslib.earth.Site, optional
        Default :data:`rinslib.earth.DEFAULT_SITE` (assumed).
    imu_rate : float
        IMU rate (Hz).
    executor : concurrent.futures.Executor, optional
        Default a thread pool with one thread per core (one task per run).
    progress : callable, optional
        ``progress(done_runs)`` as runs finish.
    force : bool
        Run even if :func:`estimate_experiment` exceeds the budget (8 GiB, 1 h).

    Returns
    -------
    ExperimentResult

    Raises
    ------
    ValueError
        For a bad scheme, count, seed, duration or alignment time (non-positive, NaN or
        longer than the run), or non-finite outputs.
    rinslib.validation.ResourceLimitError
        Before any work, if the estimate exceeds the budget and not ``force``.
    """
    if not isinstance(scheme, Scheme):
        raise ValueError(f"scheme must be a Scheme, got {type(scheme).__name__}")
    runs = positive_integer(runs, "runs")
    seed = nonnegative_integer(seed, "seed")
    hours = positive_number(hours, "hours")
    minutes = check_alignment(align_minutes, hours)
    if minutes is None:
        raise ValueError("align_minutes must be a number of minutes > 0: every emulated run "
                         "starts with its alignment, got None")
    spec = require_errors(errors, "run_experiment", names=True)
    cfg = SimConfig(scheme, hours=hours, imu_rate=imu_rate,
                    turntable=lab_turntable() if turntable is None else turntable,
                    site=DEFAULT_SITE if site is None else site)
    check_budget(estimate_experiment(cfg, runs, minutes, getattr(executor, "_max_workers", None)),
                 f"the experiment ({runs} run(s) of {minutes:g} min + {hours:g} h)",
                 "the runs, hours or IMU rate", force)
    tuning = AlignmentTuning.from_datasheet(spec, cfg.earth)  # the IMU class's specification
    keys, _ = run_keys(seed, runs)
    own = executor is None
    if own:
        executor = ThreadPoolExecutor(max_workers=os.cpu_count() or 1)
    t0 = time.perf_counter()
    futures = []
    try:
        futures = [executor.submit(_one_run, cfg, spec, k, minutes, tuning) for k in keys]
        results = []
        for i, f in enumerate(futures):
            results.append(f.result())
            if progress is not None:
                progress(i + 1)
    except BaseException:
        for f in futures:
            f.cancel()
        raise
    finally:
        if own:
            executor.shutdown(wait=False, cancel_futures=True)
    wall = time.perf_counter() - t0
    outputs = np.stack([r[2] for r in results])
    if not np.all(np.isfinite(outputs)):
        raise ValueError("the navigation overflowed (non-finite outputs): the sensor errors "
                         f"are too large (largest: {spec.largest()})")
    nav = MonteCarloResult(cfg, spec, "a", seed, outputs, cfg.times, METRICS[0], wall)
    return ExperimentResult(scheme, spec, seed, minutes, tuple(r[0] for r in results), nav,
                            tuple(r[1] for r in results), wall)


def campaign_seed(seed: int, slot: int, schemes: int) -> int:
    """The seed of scheme ``slot`` of a laboratory campaign (:func:`run_campaign`).

    Parameters
    ----------
    seed : int
        The campaign's seed (>= 0).
    slot : int
        The scheme's place in the campaign (0-based).
    schemes : int
        Schemes in the campaign.

    Returns
    -------
    int
        ``seed * schemes + slot``: every (campaign seed, slot) pair its own run seed.
    """
    return nonnegative_integer(seed, "seed") * int(schemes) + int(slot)


def run_campaign(schemes, errors="lab", align_minutes: float = 15.0, hours: float = 24.0,
                 seed: int = 0, turntable: Turntable | None = None, site: Site | None = None,
                 imu_rate: float = 100.0, executor: Executor | None = None,
                 progress=None, force: bool = False) -> list:
    """The paper's experiment: each scheme run once, each run on its own power-on.

    Scheme ``j`` gets one run with the seed :func:`campaign_seed` ``(seed, j)``, so that the
    schemes do not share turn-on biases or noise (as runs on different days), and the
    campaign is the same whatever the order.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    errors : rinslib.sensors.SensorErrors or str
        The IMU (default the ``lab`` preset).
    align_minutes, hours : float
        Alignment (min) and navigation (h) time per run.
    seed : int
        The campaign's seed.
    turntable, site, imu_rate, executor, force
        As for :func:`run_experiment`.
    progress : callable, optional
        ``progress(done_schemes)``.

    Returns
    -------
    list of ExperimentResult
        One (one run) per scheme, in order.
    """
    schemes = list(schemes)
    out = []
    for j, s in enumerate(schemes):
        out.append(run_experiment(s, errors, align_minutes, hours, 1,
                                  campaign_seed(seed, j, len(schemes)), turntable, site,
                                  imu_rate, executor, None, force))
        if progress is not None:
            progress(j + 1)
    return out


def linear_counterpart(result: ExperimentResult, model: ErrorModel | None = None) -> np.ndarray:
    """The linear model's paths of the runs of a result, noise-free.

    ``y_i(t) = Y(t) p_i + R(t) e_i + y_enc(t)``: each run's realised constant errors ``p_i``
    (turn-on biases included) through the unit responses, its alignment error ``e_i`` as
    the initial attitude error (:func:`rinslib.experiment.initial_response`) and the
    attitude seen through the turntable's encoder error
    (:func:`rinslib.errormodel.encoder_indicators`), at the navigation's output times.

    Parameters
    ----------
    result : ExperimentResult
    model : rinslib.errormodel.ErrorModel, optional
        Default the model of the result's site and Earth.

    Returns
    -------
    numpy.ndarray
        (runs, n_out, 7) SI (m, m/s, rad), the columns of the navigation outputs.
    """
    cfg = result.navigation.config
    model = model or ErrorModel(cfg.earth, cfg.site)
    resp = unit_responses(result.scheme, cfg.turntable, model=model, times=cfg.times,
                          keep_states=False)
    P = np.array([parameter_vector(e) for e in result.run_errors])      # (runs, 24)
    R = initial_response(model, cfg.times)                              # (T, 7, 3)
    return (resp.response(P).reshape(len(P), len(cfg.times), 7) + encoder_indicators(resp)
            + np.einsum("tij,rj->rti", R, result.alignment_errors))
