"""Monte Carlo runner of the nonlinear navigation simulation (the paper's Section 6).

Cases
-----
Named by :data:`rinslib.units.MC_CASES` and described by
:data:`rinslib.units.MC_CASE_DESCRIPTIONS`:

``"a"`` (default; as the paper's text suggests): the constant sensor errors have the
    given values in every run; only the noise (ARW, VRW) differs between runs.
``"b"``: each run draws its constant errors from N(mean, sigma^2) independently per
    value (``sigma`` a :class:`~rinslib.sensors.SensorErrors` of standard deviations, the
    mean defaults to zero), plus noise.
The former names ``"fixed"`` and ``"drawn"`` are accepted as deprecated aliases of ``"a"``
and ``"b"`` (same runs).

Random streams: ``numpy.random.SeedSequence(seed).spawn(runs)`` gives run ``i`` its own
child; its first 64-bit word keys the in-kernel counter-based noise generator
(:func:`rinslib.strapdown.splitmix_normals`) and a ``numpy.random.Generator`` on the same child draws the
case-(b) constants. The laboratory terms of :mod:`rinslib.sensors` are drawn from the
key too, in every case (they are what a laboratory run has): the turn-on biases by
:func:`rinslib.strapdown.run_errors`, the Gauss-Markov bias instability in the
kernel (:func:`rinslib.strapdown.markov_keys`). Run ``i`` therefore sees the same random numbers whatever the number of
threads or workers, the chunking and the run order, and the same run index sees the same
noise in every scheme (common random numbers, which sharpens the comparison of schemes).

Parallelism: the work is split into tasks (a few runs each) submitted to any
``concurrent.futures.Executor`` -- by default a thread pool with one thread per local core
(the numba kernel releases the GIL); a ``dask.distributed`` client's
``get_executor()`` or a process pool work as well (tasks are plain picklable functions that
rebuild and cache the truth table on the worker).

Metrics (``metric``, :data:`METRICS`, :func:`compute_metrics`): ``max`` = max |x| over the
decimated series (default; the paper's lost "selection principle" is not known), ``rms`` =
root mean square over the series, ``final`` = the value at the end, in the display units of
:func:`rinslib.units.indicator_factors` (m, m/s, arcsec). Per scheme
(:class:`MonteCarloResult`): mean and standard deviation over the runs.
"""
from __future__ import annotations

import math
import os
import time
from concurrent.futures import Executor, ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field

import numpy as np

from .attitude import Attitude
from .earth import DEFAULT_SITE, WGS84, Earth, Site
from .imu_truth import cached_truth_table, truth_table_samples
from .schemes import Scheme
from .sensors import SensorErrors, require_errors
from .strapdown import (LANES, MAX_UPDATE_ANGLE, SIMD_LANES, check_outputs, dcm_to_quat,
                        ensure_compiled, lane_parameters, navigate, run_errors,
                        turn_on_generator)
from .turntable import Trajectory, Turntable
from .units import INDICATOR_NAMES, MC_CASES, indicator_factors
from .validation import (InputError, check_budget, nonnegative_integer, positive_integer,
                         positive_number)

__all__ = [
    "SimConfig", "MonteCarloResult", "run_monte_carlo", "simulate_run", "METRICS",
    "compute_metrics", "run_keys", "simulate_batch", "clear_caches", "case_name",
    "DEPRECATED_CASE_NAMES", "estimate_monte_carlo",
    "KERNEL_SAMPLES_PER_S", "TRUTH_SAMPLES_PER_S",
]

METRICS = ("max", "rms", "final")
"""The per-run indicators: max |x| over the run, root mean square over the run, final value."""


def compute_metrics(outputs: np.ndarray, metric: str = "max") -> np.ndarray:
    """Per-run indicators in the display units.

    Parameters
    ----------
    outputs : numpy.ndarray
        (runs, n_out, 7) navigation errors, SI.
    metric : str
        ``"max"`` (max |x| over the run), ``"rms"`` or ``"final"`` (:data:`METRICS`).

    Returns
    -------
    numpy.ndarray
        (runs, 7) in m, m, m/s, m/s, arcsec, arcsec, arcsec
        (:func:`rinslib.units.indicator_factors`).
    """
    if metric not in METRICS:
        raise ValueError(f"unknown metric {metric!r}; known: {', '.join(METRICS)}")
    x = outputs * indicator_factors()
    if metric == "max":
        return np.abs(x).max(axis=1)
    if metric == "rms":
        return np.sqrt((x * x).mean(axis=1))
    return x[:, -1, :]


@dataclass
class MonteCarloResult:
    """Outputs of a Monte Carlo run of one scheme.

    Parameters
    ----------
    config : rinslib.montecarlo.SimConfig
    errors : rinslib.sensors.SensorErrors
        The errors (case a) or their means (case b).
    case : str
        ``"a"`` or ``"b"``.
    seed : int
    outputs : numpy.ndarray
        (runs, n_out, 7) SI errors (columns :data:`rinslib.strapdown.OUTPUT_COLUMNS`).
    times : numpy.ndarray
        (n_out,) output times (s).
    metric : str
        The metric of :meth:`summary` by default.
    wall_s : float
        Wall time of the runs (s).

    Attributes
    ----------
    runs, samples : int
        Runs and IMU samples in total.
    samples_per_s : float
        Throughput (IMU samples per second of wall time).
    """

    config: object  # a rinslib.montecarlo.SimConfig (not imported: montecarlo imports this)
    errors: SensorErrors
    case: str
    seed: int
    outputs: np.ndarray
    times: np.ndarray
    metric: str = "max"
    wall_s: float = 0.0

    @property
    def runs(self) -> int:
        """Number of runs.

        Returns
        -------
        int
        """
        return self.outputs.shape[0]

    @property
    def samples(self) -> int:
        """IMU samples of all runs.

        Returns
        -------
        int
        """
        return self.runs * self.config.n_samples

    @property
    def samples_per_s(self) -> float:
        """Throughput.

        Returns
        -------
        float
            IMU samples per second of wall time (NaN without a timing).
        """
        return self.samples / self.wall_s if self.wall_s > 0 else float("nan")

    def indicators(self, metric: str | None = None) -> np.ndarray:
        """Per-run indicators (:func:`compute_metrics`).

        Parameters
        ----------
        metric : str, optional
            Default the result's own metric.

        Returns
        -------
        numpy.ndarray
            (runs, 7) in m, m/s, arcsec.
        """
        return compute_metrics(self.outputs, metric or self.metric)

    def summary(self, metric: str | None = None) -> dict:
        """Mean and standard deviation of each indicator over the runs.

        Parameters
        ----------
        metric : str, optional
            Default the result's own metric.

        Returns
        -------
        dict
            ``{indicator name: {"mean": .., "std": ..}}`` in m, m/s, arcsec (std with ddof=1
            when there is more than one run).
        """
        ind = self.indicators(metric)
        ddof = 1 if ind.shape[0] > 1 else 0
        return {name: {"mean": float(ind[:, i].mean()), "std": float(ind[:, i].std(ddof=ddof))}
                for i, name in enumerate(INDICATOR_NAMES)}

SIMD_WIDTH = SIMD_LANES  # batches are padded to a multiple of the kernel's vector width
KERNEL_SAMPLES_PER_S = 1.5e7
"""Assumed navigation throughput, all cores (IMU samples/s; measured 3.4e7 for 8 runs)."""
TRUTH_SAMPLES_PER_S = 2e5
"""Assumed truth-table build rate (samples per second; measured about 4.6e5)."""
DEPRECATED_CASE_NAMES = {"fixed": "a", "drawn": "b"}
"""The former names of the Monte Carlo cases, accepted as aliases of ``"a"`` and ``"b"``."""


def case_name(case: str) -> str:
    """The Monte Carlo case ``"a"`` or ``"b"`` of a case name."""
    case = DEPRECATED_CASE_NAMES.get(case, case)
    if case not in MC_CASES:
        raise ValueError(f"unknown Monte Carlo case {case!r}; known: {', '.join(MC_CASES)}")
    return case


@dataclass(frozen=True)
class SimConfig:
    """One simulation case.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme or None
        The rotation scheme (a Scheme object), or ``None`` for a non-rotating IMU (p = b).
    hours : float
        Duration (h) > 0; the simulated span is ``floor(hours * 3600 / output_interval)``
        output intervals.
    imu_rate : float
        IMU sample rate (Hz) > 0.
    turntable : rinslib.turntable.Turntable or None
        Rate (rad/s), acceleration (rad/s^2), default dwell (s) (assumed defaults 10 deg/s,
        10 deg/s^2, 60 s); ``None`` means the default :class:`~rinslib.turntable.Turntable`.
    site : rinslib.earth.Site
        Static site (rad, rad, m).
    earth : rinslib.earth.Earth
        Earth model.
    output_interval : float
        Decimation of the outputs (s): an even number of IMU samples.
    initial_attitude_error : tuple of float or None
        ``(roll, pitch, yaw)`` error of the initial attitude (rad; the indicator convention,
        computed minus true: the navigation starts from ``C_b^n = Rz(yaw) Rx(pitch)
        Ry(roll)`` instead of ``I``, so the attitude output at t = 0+ shows it); ``None``
        means none (stored as a tuple of floats).
    initial_velocity_error : tuple of float or None
        ``(v_E, v_N)`` error of the initial velocity (m/s); ``None`` means none.

    Attributes
    ----------
    dt : float
        IMU sample interval (s).
    dec : int
        IMU samples per output.
    n_out, n_samples : int
        Outputs and IMU samples per run.
    times : numpy.ndarray
        Output times (s).

    Raises
    ------
    ValueError
        For a non-Scheme scheme, a turntable, site or earth of the wrong type, non-positive
        numbers, an output interval that is not an even number of samples, a turntable too
        fast for the IMU rate, or a run shorter than one output interval.
    """

    scheme: Scheme | None
    hours: float = 24.0
    imu_rate: float = 100.0
    turntable: Turntable = field(default_factory=Turntable)
    site: Site = DEFAULT_SITE
    earth: Earth = WGS84
    output_interval: float = 10.0
    initial_attitude_error: tuple | None = None
    initial_velocity_error: tuple | None = None

    def __post_init__(self):
        for name, n in (("initial_attitude_error", 3), ("initial_velocity_error", 2)):
            v = getattr(self, name)
            if v is not None:
                try:
                    arr = np.asarray(v, dtype=float).reshape(-1)
                except (TypeError, ValueError):
                    raise ValueError(f"{name} must be {n} finite numbers, got {v!r}") from None
                if arr.shape != (n,) or not np.all(np.isfinite(arr)):
                    raise ValueError(f"{name} must be {n} finite numbers, got {v!r}")
                object.__setattr__(self, name, tuple(float(x) for x in arr))
        if self.scheme is not None and not isinstance(self.scheme, Scheme):
            raise ValueError(f"scheme must be a Scheme or None, got {type(self.scheme).__name__}")
        if self.turntable is None:  # the default turntable (as for Trajectory)
            object.__setattr__(self, "turntable", Turntable())
        for name, kind in (("turntable", Turntable), ("site", Site), ("earth", Earth)):
            if not isinstance(getattr(self, name), kind):
                raise ValueError(f"{name} must be a rinslib {kind.__name__}, got "
                                 f"{type(getattr(self, name)).__name__}")
        object.__setattr__(self, "hours", positive_number(self.hours, "hours"))
        object.__setattr__(self, "imu_rate", positive_number(self.imu_rate, "IMU rate (Hz)"))
        object.__setattr__(self, "output_interval",
                           positive_number(self.output_interval, "output interval (s)"))
        dec = self.output_interval * self.imu_rate
        if abs(dec - round(dec)) > 1e-9 or round(dec) % 2 or round(dec) < 2:
            raise InputError("IMU rate (Hz)", f"{self.imu_rate:g}: the output interval "
                             f"({self.output_interval:g} s) must be an even number of IMU "
                             "samples")
        if self.scheme is not None and self.turntable.rate * 2.0 * self.dt > MAX_UPDATE_ANGLE:
            raise InputError("turntable rate for the IMU rate",
                             f"too high: more than {MAX_UPDATE_ANGLE} rad per two-sample "
                             "update")
        if self.n_out < 1:
            raise InputError("hours", f"{self.hours:g} is shorter than one output interval "
                                      f"({self.output_interval:g} s)")

    @property
    def dt(self) -> float:
        """IMU sample interval.

        Returns
        -------
        float
            ``1 / imu_rate`` (s).
        """
        return 1.0 / self.imu_rate

    @property
    def dec(self) -> int:
        """IMU samples per output interval.

        Returns
        -------
        int
        """
        return int(round(self.output_interval * self.imu_rate))

    @property
    def n_out(self) -> int:
        """Number of outputs per run.

        Returns
        -------
        int
            ``floor(hours * 3600 / output_interval)``.
        """
        return int(math.floor(self.hours * 3600.0 / self.output_interval + 1e-9))

    @property
    def n_samples(self) -> int:
        """IMU samples per run.

        Returns
        -------
        int
            ``n_out * dec``.
        """
        return self.n_out * self.dec

    @property
    def times(self) -> np.ndarray:
        """Output times.

        Returns
        -------
        numpy.ndarray
            ``(j + 1) * output_interval`` (s), j = 0 .. n_out - 1.
        """
        return (np.arange(self.n_out) + 1.0) * self.output_interval

    def trajectory(self) -> Trajectory | None:
        """The turntable trajectory of the case.

        Returns
        -------
        rinslib.turntable.Trajectory or None
            ``None`` for a non-rotating IMU.
        """
        return None if self.scheme is None else Trajectory(self.scheme, self.turntable)

    def truth(self):
        """The error-free IMU increments of the case (cached per process).

        Returns
        -------
        rinslib.imu_truth.TruthTable
            Increments in p (rad, m/s), one period or ``n_samples`` samples, along the true
            path of the turntable (its stops including the positioning error).
        """
        tt = self.turntable
        return cached_truth_table(self.scheme, tt.rate, tt.accel, tt.dwell, self.dt, self.site,
                                  self.earth, self.n_samples, turntable=tt)

    def encoder_cbp(self) -> np.ndarray:
        """The turntable encoder attitude at the output times.

        Returns
        -------
        numpy.ndarray
            ``C_b^p`` (n_out, 3, 3) of the commanded angles
            (:meth:`rinslib.turntable.Trajectory.encoder_dcm`: the true attitude unless the
            turntable has a positioning error; the identity without a scheme).
        """
        traj = self.trajectory()
        if traj is None:
            return np.broadcast_to(np.eye(3), (self.n_out, 3, 3)).copy()
        return np.ascontiguousarray(np.swapaxes(traj.encoder_dcm(self.times), -1, -2))

    def initial_quaternion(self) -> np.ndarray:
        """The initial attitude of the navigation.

        Returns
        -------
        numpy.ndarray
            Unit quaternion (w, x, y, z) of the computed ``C_p^n(0)``: the true one,
            rotated by :attr:`initial_attitude_error` when given
            (``Rz(yaw) Rx(pitch) Ry(roll) C_p^n(0)``).
        """
        traj = self.trajectory()
        cpn = np.eye(3) if traj is None else traj.dcm(np.zeros(1))[0]
        if self.initial_attitude_error is not None:
            cpn = Attitude.from_euler(self.initial_attitude_error).dcm @ cpn
        return dcm_to_quat(cpn)

    def initial_velocity(self) -> np.ndarray:
        """The initial velocity of the navigation.

        Returns
        -------
        numpy.ndarray
            ``(v_E, v_N)`` (m/s): :attr:`initial_velocity_error`, or zeros.
        """
        v = self.initial_velocity_error
        return np.zeros(2) if v is None else np.array(v, dtype=float)

    def earth_params(self) -> np.ndarray:
        """The Earth parameters of the kernel.

        Returns
        -------
        numpy.ndarray
            ``(a (m), e^2, omega_ie (rad/s))``.
        """
        e = self.earth
        return np.array([e.a, e.e2, e.omega_ie])


def estimate_monte_carlo(cfg: SimConfig, runs: int = 50, n_workers: int | None = None) -> dict:
    """Memory and time of :func:`run_monte_carlo` for a case, without running it (cheap).

    The truth rows of :func:`rinslib.imu_truth.truth_table_samples` (one period or the run,
    whichever is shorter), the outputs and the kernel at :data:`KERNEL_SAMPLES_PER_S`.
    """
    runs = positive_integer(runs, "runs")
    rows = truth_table_samples(cfg.trajectory(), cfg.dt, cfg.n_samples)
    out_b, samples = float(runs) * cfg.n_out * 7 * 8, float(runs) * cfg.n_samples
    # truth tables + the chunked build (200k samples, ~1 kB each); encoder table and its
    # intermediates; outputs twice (task results and the assembled array)
    nbytes = 48.0 * rows + min(rows, 200_000) * 1024.0 + 4 * 72.0 * cfg.n_out + 2 * out_b
    cores = os.cpu_count() or 1
    share = min(int(n_workers or cores), cores) / cores
    seconds = rows / TRUTH_SAMPLES_PER_S + samples / (KERNEL_SAMPLES_PER_S * share)
    return {"bytes": nbytes, "seconds": seconds, "truth_samples": int(rows), "samples": samples,
            "output_bytes": out_b}


def run_keys(seed: int, runs: int) -> tuple[np.ndarray, list]:
    """Per-run noise keys and random streams from one seed."""
    children = np.random.SeedSequence(nonnegative_integer(seed, "seed")).spawn(positive_integer(runs, "runs"))
    keys = np.array([c.generate_state(1, dtype=np.uint64)[0] for c in children], dtype=np.uint64)
    return keys, children


_PREP_CACHE: dict = {}


def clear_caches() -> None:
    """Forget the truth tables and prepared cases of this process (for timings)."""
    cached_truth_table.cache_clear()
    _PREP_CACHE.clear()


def _prepared(cfg: SimConfig):
    """Truth table, encoder table and initial state of a config (cached per process)."""
    hit = _PREP_CACHE.get(cfg)
    if hit is None:
        truth = cfg.truth()
        hit = (truth, cfg.encoder_cbp(), cfg.initial_quaternion(), cfg.earth_params())
        if len(_PREP_CACHE) > 8:
            _PREP_CACHE.clear()
        _PREP_CACHE[cfg] = hit
    return hit


def simulate_batch(cfg: SimConfig, errors_list, keys, force: bool = False) -> np.ndarray:
    """Navigation runs with given errors and noise keys.

    Batched by :data:`rinslib.strapdown.LANES` runs and padded to the kernel's vector width;
    every run's result is independent of the batching. Each run's turn-on biases are drawn
    from its key (:func:`run_errors`); its Gauss-Markov bias instability, if any, from its
    key's second stream in the kernel.

    Units: returns (m).
    """
    keys = np.asarray(keys, dtype=np.uint64).reshape(-1)
    if len(errors_list) != len(keys):
        raise ValueError("one SensorErrors per key")
    n = len(keys)
    if n:
        check_budget(estimate_monte_carlo(cfg, n, 1), "the simulation", "the runs, hours or "
                     "IMU rate", force)
    errors_list = [run_errors(e, k) for e, k in zip(errors_list, keys)]
    truth, cbp, q0, ep = _prepared(cfg)
    res = np.empty((n, cfg.n_out, 7))
    n_batches = -(-n // LANES)
    size = -(-n // n_batches)
    for s in range(0, n, size):
        e = slice(s, min(n, s + size))
        w = e.stop - e.start
        pad = -w % SIMD_WIDTH  # fill the SIMD width with dummy lanes (results discarded)
        errs = list(errors_list[e]) + [errors_list[e.stop - 1]] * pad
        kk = np.concatenate([keys[e], np.repeat(keys[e.stop - 1:e.stop], pad)])
        out = np.zeros((w + pad, cfg.n_out, 7))
        navigate(truth.dtheta, truth.dv, cfg.n_samples // 2, cfg.dt,
                 lane_parameters(errs, cfg.dt), kk, cfg.site.lat, cfg.site.lon,
                 cfg.site.h, q0, ep, cfg.dec, cbp, out, v0=cfg.initial_velocity())
        res[e] = out[:w]
    return res


def simulate_run(cfg: SimConfig, errors: SensorErrors, key=0, force: bool = False) -> np.ndarray:
    """One navigation run.

    Parameters
    ----------
    cfg : SimConfig
    errors : rinslib.sensors.SensorErrors
        The sensor errors (SI).
    key : int
        Noise key (uint64).
    force : bool
        Run even beyond the budget (:func:`simulate_batch`).

    Returns
    -------
    numpy.ndarray
        (n_out, 7) navigation errors in SI (m, m, m/s, m/s, rad, rad, rad).
    """
    return simulate_batch(cfg, [require_errors(errors, "simulate_run")], [key], force)[0]


def _task(cfg: SimConfig, errors_list, keys):
    """Worker task: several runs; returns an array (len(keys), n_out, 7)."""
    return simulate_batch(cfg, list(errors_list), keys, force=True)  # checked by the caller


def run_monte_carlo(cfg: SimConfig, errors: SensorErrors | None = None, runs: int = 50,
                    seed: int = 0, case: str = "a", sigma: SensorErrors | None = None,
                    executor: Executor | None = None, metric: str = "max",
                    runs_per_task: int | None = None, progress=None,
                    force: bool = False) -> MonteCarloResult:
    """Monte Carlo of ``runs`` navigation runs of ``cfg``.

    Parameters
    ----------
    cfg : SimConfig
    errors : rinslib.sensors.SensorErrors, optional
        The constant errors (case a) or their means (case b) plus the noise densities, SI;
        default the ``default`` preset.
    runs : int
        Number of runs (>= 1).
    seed : int
        Seed of the per-run streams (:func:`run_keys`).
    case : str
        ``"a"`` or ``"b"`` (:data:`rinslib.units.MC_CASES`); ``"fixed"`` and ``"drawn"`` are
        deprecated aliases of ``"a"`` and ``"b"`` (same runs).
    sigma : rinslib.sensors.SensorErrors, optional
        Standard deviations of case b (default: the magnitudes of ``errors``, with zero
        mean).
    executor : concurrent.futures.Executor, optional
        Default a thread pool of ``os.cpu_count()``. For a ``dask.distributed`` cluster pass
        ``client.get_executor()`` and set ``runs_per_task``.
    metric : str
        Default metric of the result (:data:`METRICS`).
    runs_per_task : int, optional
        Default: runs spread evenly over the executor's workers.
    progress : callable, optional
        ``progress(n_done_runs)``, called as tasks finish.
    force : bool
        Run even if :func:`estimate_monte_carlo` exceeds the budget (8 GiB, 1 h).

    Returns
    -------
    MonteCarloResult
        The SI outputs of every run, the case (``"a"`` or ``"b"``) and the wall time.

    Raises
    ------
    ValueError
        For a bad ``runs``, ``seed`` (an integer >= 0: no None, float or bool), ``case``,
        ``metric`` or ``runs_per_task``; or non-finite outputs (sensor errors too large;
        the message names the largest).
    rinslib.validation.ResourceLimitError
        Before any work, if the estimate exceeds the budget and not ``force``.
    KeyboardInterrupt
        Re-raised after cancelling the pending tasks; an own pool is shut down without
        waiting (``shutdown(wait=False, cancel_futures=True)``), a given executor is not.
    """
    runs = positive_integer(runs, "runs")
    seed = nonnegative_integer(seed, "seed")
    if not isinstance(cfg, SimConfig):
        raise ValueError(f"cfg must be a SimConfig, got {type(cfg).__name__}")
    case = case_name(case)
    if metric not in METRICS:
        raise ValueError(f"unknown metric {metric!r}; known: {', '.join(METRICS)}")
    errors = (SensorErrors.from_preset("default") if errors is None
              else require_errors(errors, "run_monte_carlo"))
    if sigma is not None:
        sigma = require_errors(sigma, "run_monte_carlo (sigma)")
    if runs_per_task is not None:
        positive_integer(runs_per_task, "runs_per_task")
    check_budget(estimate_monte_carlo(cfg, runs, getattr(executor, "_max_workers", None)),
                 f"the Monte Carlo ({runs} runs of {cfg.hours:g} h at {cfg.imu_rate:g} Hz)",
                 "the runs, hours or IMU rate", force)
    lane_parameters([errors if case == "a" else (sigma or errors)], cfg.dt)  # overflow check
    keys, children = run_keys(seed, runs)
    if case == "a":
        per_run = [errors] * runs
    else:
        sd = sigma if sigma is not None else errors
        mean = errors if sigma is not None else errors.noise_only()
        per_run = [sd.draw(np.random.default_rng(c), mean) for c in children]
    _prepared(cfg)  # build the truth once in this process
    ensure_compiled()  # compile or load the kernel before the clock starts
    own = executor is None
    if own:
        executor = ThreadPoolExecutor(max_workers=os.cpu_count() or 1)
    n_workers = getattr(executor, "_max_workers", None) or os.cpu_count() or 1
    if runs_per_task is None:  # one task per worker (each batches its runs for SIMD)
        runs_per_task = -(-runs // n_workers)
    runs_per_task = int(runs_per_task)
    if runs_per_task < 1:
        raise ValueError("runs_per_task must be >= 1")
    chunks = [range(s, min(runs, s + runs_per_task)) for s in range(0, runs, runs_per_task)]
    outputs = np.empty((runs, cfg.n_out, 7))
    t0 = time.perf_counter()
    futs, interrupted = {}, False
    try:
        for ch in chunks:
            futs[executor.submit(_task, cfg, [per_run[i] for i in ch], keys[list(ch)])] = ch
        done = 0
        for fut in as_completed(futs):
            ch = futs[fut]
            outputs[ch.start:ch.stop] = fut.result()
            done += len(ch)
            if progress is not None:
                progress(done)
    except BaseException as exc:  # Ctrl-C: no waiting; else the running tasks finish
        interrupted = isinstance(exc, KeyboardInterrupt)
        _cancel(futs, executor if own and interrupted else None)
        raise
    finally:
        if own and not interrupted:
            executor.shutdown()
    wall = time.perf_counter() - t0
    check_outputs(outputs, errors)
    return MonteCarloResult(cfg, errors, case, seed, outputs, cfg.times, metric, wall)


def _cancel(futures, own_executor) -> None:
    """Cancel the pending futures of a run; shut an own pool down without waiting."""
    for f in futures:
        f.cancel()
    if own_executor is not None:
        own_executor.shutdown(wait=False, cancel_futures=True)
