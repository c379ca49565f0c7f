"""Monte Carlo runner of the nonlinear navigation simulation (the paper's Section 6).

Cases
-----
``fixed`` (a, default; as the paper's text suggests): the constant sensor errors have the
    given values in every run; only the noise (ARW, VRW) differs between runs.
``drawn`` (b): each run draws its constant errors from N(mean, sigma^2) independently per
    value (``sigma`` a :class:`~rinslib.sensors.SensorErrors` of standard deviations, the
    mean defaults to zero), plus noise.

Random streams: ``numpy.random.SeedSequence(seed).spawn(runs)`` gives run ``i`` its own
child; its first 64-bit word keys the in-kernel counter-based noise generator
(:mod:`rinslib.strapdown`) and a ``numpy.random.Generator`` on the same child draws the
case-(b) constants. Run ``i`` therefore sees the same random numbers whatever the number of
threads or workers, the chunking and the run order, and the same run index sees the same
noise in every scheme (common random numbers, which sharpens the comparison of schemes).

Parallelism: the work is split into tasks (a few runs each) submitted to any
``concurrent.futures.Executor`` -- by default a thread pool with one thread per local core
(the numba kernel releases the GIL); a ``dask.distributed`` client's
``get_executor()`` or a process pool work as well (tasks are plain picklable functions that
rebuild and cache the truth table on the worker).

Metrics (``metric``): ``max`` = max |x| over the decimated series (default; the paper's
lost "selection principle" is not known), ``rms`` = root mean square over the series,
``final`` = the value at the end. Per scheme: mean and standard deviation over the runs.
"""
from __future__ import annotations

import math
import os
import time
from concurrent.futures import Executor, ThreadPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from .earth import DEFAULT_SITE, WGS84, Earth, Site
from .imu_truth import cached_truth_table
from .schemes import Scheme
from .sensors import SensorErrors
from .strapdown import LANES, MAX_UPDATE_ANGLE, SIMD_LANES, ensure_compiled, OUTPUT_COLUMNS, dcm_to_quat, lane_parameters, navigate
from .turntable import Trajectory, Turntable
from .validation import positive_number

__all__ = ["SimConfig", "MonteCarloResult", "run_monte_carlo", "simulate_run", "METRICS",
           "INDICATORS", "compute_metrics", "run_keys", "simulate_batch"]

METRICS = ("max", "rms", "final")
SIMD_WIDTH = SIMD_LANES  # batches are padded to a multiple of the kernel's vector width
ARCSEC = math.radians(1.0) / 3600.0
# JSON/indicator names and the factor from the kernel's SI column to the reported unit
INDICATORS = {"lat_m": 1.0, "lon_m": 1.0, "ve_mps": 1.0, "vn_mps": 1.0,
              "roll_arcsec": 1.0 / ARCSEC, "pitch_arcsec": 1.0 / ARCSEC,
              "yaw_arcsec": 1.0 / ARCSEC}


@dataclass(frozen=True)
class SimConfig:
    """One simulation case.

    scheme : the rotation scheme, or ``None`` for a non-rotating IMU (p = b).
    hours : duration (h) > 0. imu_rate : IMU sample rate (Hz) > 0.
    turntable : rate / acceleration / default dwell (assumed defaults 10 deg/s,
        10 deg/s^2, 60 s). site, earth : static site and Earth model.
    output_interval : decimation of the outputs (s); an even number of IMU samples.
    The simulated span is ``floor(hours * 3600 / output_interval)`` output intervals.
    """

    scheme: Scheme | None
    hours: float = 24.0
    imu_rate: float = 100.0
    turntable: Turntable = field(default_factory=Turntable)
    site: Site = DEFAULT_SITE
    earth: Earth = WGS84
    output_interval: float = 10.0

    def __post_init__(self):
        if self.scheme is not None and not isinstance(self.scheme, Scheme):
            raise ValueError(f"scheme must be a Scheme or None, got {type(self.scheme).__name__}")
        object.__setattr__(self, "hours", positive_number(self.hours, "hours"))
        object.__setattr__(self, "imu_rate", positive_number(self.imu_rate, "IMU rate (Hz)"))
        object.__setattr__(self, "output_interval",
                           positive_number(self.output_interval, "output interval (s)"))
        dec = self.output_interval * self.imu_rate
        if abs(dec - round(dec)) > 1e-9 or round(dec) % 2 or round(dec) < 2:
            raise ValueError(f"the output interval ({self.output_interval} s) must be an even "
                             f"number of IMU samples at {self.imu_rate} Hz")
        if self.scheme is not None and self.turntable.rate * 2.0 * self.dt > MAX_UPDATE_ANGLE:
            raise ValueError(f"turntable rate too high for the IMU rate: more than "
                             f"{MAX_UPDATE_ANGLE} rad per two-sample update")
        if self.n_out < 1:
            raise ValueError(f"the run ({self.hours} h) is shorter than one output interval "
                             f"({self.output_interval} s)")

    @property
    def dt(self) -> float:
        return 1.0 / self.imu_rate

    @property
    def dec(self) -> int:
        return int(round(self.output_interval * self.imu_rate))

    @property
    def n_out(self) -> int:
        return int(math.floor(self.hours * 3600.0 / self.output_interval + 1e-9))

    @property
    def n_samples(self) -> int:
        return self.n_out * self.dec

    @property
    def times(self) -> np.ndarray:
        """Output times (s): ``(j + 1) * output_interval``."""
        return (np.arange(self.n_out) + 1.0) * self.output_interval

    def trajectory(self) -> Trajectory | None:
        return None if self.scheme is None else Trajectory(self.scheme, self.turntable)

    def truth(self):
        tt = self.turntable
        return cached_truth_table(self.scheme, tt.rate, tt.accel, tt.dwell, self.dt, self.site,
                                  self.earth, self.n_samples)

    def encoder_cbp(self) -> np.ndarray:
        """``C_b^p`` at the output times, (n_out, 3, 3)."""
        traj = self.trajectory()
        if traj is None:
            return np.broadcast_to(np.eye(3), (self.n_out, 3, 3)).copy()
        return np.ascontiguousarray(np.swapaxes(traj.dcm(self.times), -1, -2))

    def initial_quaternion(self) -> np.ndarray:
        traj = self.trajectory()
        cpn = np.eye(3) if traj is None else traj.dcm(np.zeros(1))[0]
        return dcm_to_quat(cpn)

    def earth_params(self) -> np.ndarray:
        e = self.earth
        return np.array([e.a, e.e2, e.omega_ie])


def run_keys(seed: int, runs: int) -> tuple[np.ndarray, list]:
    """Per-run noise keys (uint64) and SeedSequence children from one seed."""
    children = np.random.SeedSequence(int(seed)).spawn(int(runs))
    keys = np.array([c.generate_state(1, dtype=np.uint64)[0] for c in children], dtype=np.uint64)
    return keys, children


_PREP_CACHE: dict = {}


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


def simulate_batch(cfg: SimConfig, errors_list, keys) -> np.ndarray:
    """Navigation runs with the given errors and noise keys (uint64), batched by
    :data:`~rinslib.strapdown.LANES`: (len(keys), n_out, 7) errors in SI
    (m, m, m/s, m/s, rad, rad, rad)."""
    truth, cbp, q0, ep = _prepared(cfg)
    keys = np.asarray(keys, dtype=np.uint64).reshape(-1)
    if len(errors_list) != len(keys):
        raise ValueError("one SensorErrors per key")
    n = len(keys)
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
                 cfg.site.h, q0, ep, cfg.dec, cbp, out)
        res[e] = out[:w]
    return res


def simulate_run(cfg: SimConfig, errors: SensorErrors, key=0) -> np.ndarray:
    """One navigation run: (n_out, 7) errors in SI (m, m, m/s, m/s, rad, rad, rad)."""
    return simulate_batch(cfg, [SensorErrors.from_json(errors)], [key])[0]


def _task(cfg: SimConfig, errors_list, keys):
    """Worker task: several runs; returns an array (len(keys), n_out, 7)."""
    return simulate_batch(cfg, list(errors_list), keys)


def compute_metrics(outputs: np.ndarray, metric: str = "max") -> np.ndarray:
    """Per-run indicators (runs, 7) in reporting units (m, m/s, arcsec)."""
    if metric not in METRICS:
        raise ValueError(f"unknown metric {metric!r}; known: {', '.join(METRICS)}")
    factors = np.array(list(INDICATORS.values()))
    x = outputs * factors
    if metric == "max":
        return np.abs(x).max(axis=1)
    if metric == "rms":
        return np.sqrt((x * x).mean(axis=1))
    return x[:, -1, :]


@dataclass
class MonteCarloResult:
    """Outputs of a Monte Carlo run of one scheme.

    outputs : (runs, n_out, 7) SI errors (columns :data:`rinslib.strapdown.OUTPUT_COLUMNS`).
    times : (n_out,) s. metric : the metric of :meth:`summary` by default.
    """

    config: SimConfig
    errors: SensorErrors
    case: str
    seed: int
    outputs: np.ndarray
    times: np.ndarray
    metric: str = "max"
    wall_s: float = 0.0

    @property
    def runs(self) -> int:
        return self.outputs.shape[0]

    @property
    def samples(self) -> int:
        return self.runs * self.config.n_samples

    @property
    def samples_per_s(self) -> float:
        return self.samples / self.wall_s if self.wall_s > 0 else float("nan")

    def indicators(self, metric: str | None = None) -> np.ndarray:
        return compute_metrics(self.outputs, metric or self.metric)

    def summary(self, metric: str | None = None) -> dict:
        """``{indicator: {"mean": .., "std": ..}}`` over the runs (std with ddof=1 if runs>1)."""
        ind = self.indicators(metric)
        ddof = 1 if ind.shape[0] > 1 else 0
        return {name: {"mean": float(ind[:, i].mean()), "std": float(ind[:, i].std(ddof=ddof))}
                for i, name in enumerate(INDICATORS)}


def run_monte_carlo(cfg: SimConfig, errors: SensorErrors | None = None, runs: int = 50,
                    seed: int = 0, case: str = "fixed", sigma: SensorErrors | None = None,
                    executor: Executor | None = None, metric: str = "max",
                    runs_per_task: int | None = None, progress=None) -> MonteCarloResult:
    """Monte Carlo of ``runs`` navigation runs of ``cfg``.

    errors : the constant errors (case fixed) or their means (case drawn) plus the noise
        densities; default the ``default`` preset. sigma : standard deviations of case drawn
        (default: the magnitudes of ``errors``, with zero mean).
    executor : any ``concurrent.futures.Executor``; default a thread pool of ``os.cpu_count()``.
        For a ``dask.distributed`` cluster pass ``client.get_executor()`` and set
        ``runs_per_task`` (default: runs spread evenly over ``os.cpu_count()`` tasks).
    progress : optional callable ``progress(n_done_runs)`` called as tasks finish.
    """
    if isinstance(runs, bool) or not isinstance(runs, (int, np.integer)) or runs < 1:
        raise ValueError(f"runs must be a positive integer, got {runs!r}")
    if case not in ("fixed", "drawn"):
        raise ValueError(f"unknown Monte Carlo case {case!r}; known: fixed, drawn")
    if metric not in METRICS:
        raise ValueError(f"unknown metric {metric!r}; known: {', '.join(METRICS)}")
    errors = SensorErrors.from_preset("default") if errors is None else SensorErrors.from_json(errors)
    keys, children = run_keys(seed, runs)
    if case == "fixed":
        per_run = [errors] * runs
    else:
        sd = sigma if sigma is not None else errors
        mean = errors if sigma is not None else SensorErrors(arw=errors.arw, vrw=errors.vrw)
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
    try:
        futs = {executor.submit(_task, cfg, [per_run[i] for i in ch], keys[list(ch)]): ch
                for ch in chunks}
        done = 0
        from concurrent.futures import as_completed
        for fut in as_completed(futs):
            ch = futs[fut]
            outputs[ch.start:ch.stop] = fut.result()
            done += len(ch)
            if progress is not None:
                progress(done)
    finally:
        if own:
            executor.shutdown()
    wall = time.perf_counter() - t0
    return MonteCarloResult(cfg, errors, case, int(seed), outputs, cfg.times, metric, wall)


# ---- reporting helpers for the book ----------------------------------------------------------
INDICATOR_LABELS = {"lat_m": "latitude error (m)", "lon_m": "longitude error (m)",
                    "ve_mps": "east velocity error (m/s)", "vn_mps": "north velocity error (m/s)",
                    "roll_arcsec": "roll error (arcsec)", "pitch_arcsec": "pitch error (arcsec)",
                    "yaw_arcsec": "yaw error (arcsec)"}


def simulation_assumptions(cfg: SimConfig, errors: SensorErrors, runs: int, seed: int,
                           metric: str = "max", case: str = "fixed"):
    """Every parameter of a simulation with its value and provenance (paper / assumed /
    project decision), as a list of ``(parameter, value, provenance)`` rows."""
    from .sensors import DEFAULT_PROVENANCE, PRESETS

    tt = cfg.turntable
    is_default = errors == SensorErrors.from_preset("default")
    rows = [
        ("Monte Carlo runs", f"{runs}", "paper"),
        ("initial position, velocity, attitude errors", "0", "paper"),
        ("duration", f"{cfg.hours:g} h", "paper (24 h experiment; simulation length assumed equal)"),
        ("Monte Carlo case", {"fixed": "(a) fixed constant errors, independent noise per run",
                              "drawn": "(b) constant errors drawn per run"}[case],
         "assumed (the paper's text suggests (a))"),
        ("random seed", f"{seed} (SeedSequence spawn per run; common random numbers across schemes)",
         "project decision"),
        ("indicator per run", {"max": "max |x| over the run", "rms": "RMS over the run",
                               "final": "final value"}[metric],
         "assumed (the paper's selection principle was lost)"),
        ("IMU rate", f"{cfg.imu_rate:g} Hz", "assumed"),
        ("turntable rate", f"{math.degrees(tt.rate):g} deg/s", "assumed"),
        ("turntable angular acceleration", f"{math.degrees(tt.accel):g} deg/s^2", "assumed"),
        ("dwell per position", f"{tt.dwell:g} s", "assumed"),
        ("site", f"{math.degrees(cfg.site.lat):.4g} N, {math.degrees(cfg.site.lon):.4g} E, "
                 f"{cfg.site.h:g} m", "assumed (Zhengzhou; the paper's coordinates were lost)"),
        ("Earth model", cfg.earth.name, "project decision"),
        ("vertical channel", "held (height and vertical velocity fixed)", "project decision"),
        ("output decimation", f"every {cfg.output_interval:g} s", "project decision"),
        ("IMU lever arm", "none (IMU at the centre of rotation)", "assumed"),
        ("encoder angles", "error free", "assumed"),
    ]
    for key, val in errors.to_dict().items():
        prov = DEFAULT_PROVENANCE[key] if is_default else "user file"
        if isinstance(val, list):
            text = ", ".join(f"{v:g}" for v in val)
        else:
            text = f"{val:g}"
        rows.append((f"sensor: {key}", text, prov))
    return rows


def indicator_table(results: dict, metric: str | None = None, fmt: str = "{:.3g} ± {:.2g}"):
    """A pandas DataFrame: rows = schemes (labelled with status), columns = the seven
    indicators as ``mean ± std`` over the runs."""
    import pandas as pd

    from .plotting import scheme_label

    rows = {}
    for res in results.values():
        s = res.summary(metric)
        rows[scheme_label(res.config.scheme)] = {INDICATOR_LABELS[k]: fmt.format(v["mean"], v["std"])
                                                 for k, v in s.items()}
    return pd.DataFrame.from_dict(rows, orient="index")


def _reduction(res_a, res_b, metric):
    """Percentage reduction of ``a`` relative to ``b`` per indicator, with a paired standard
    error (the runs share their random numbers across schemes)."""
    ia, ib = res_a.indicators(metric), res_b.indicators(metric)
    red = 100.0 * (1.0 - ia.mean(0) / ib.mean(0))
    d = ia - ib
    se = 100.0 * d.std(0, ddof=1) / math.sqrt(d.shape[0]) / ib.mean(0) if d.shape[0] > 1 \
        else np.zeros(d.shape[1])
    return red, se


def claim6_table(results: dict, metric: str | None = None):
    """Claim 6 of ``schemes.md`` section 4 checked on the simulation: the 64-position scheme
    (option5) has the lowest value of every indicator; position and velocity errors > 60 %
    below option1; longitude, east velocity and yaw > 30 % below option2 and below option4.
    Returns a pandas DataFrame with one row per sub-claim and indicator."""
    import pandas as pd

    names = list(INDICATORS)
    o = {r.config.scheme.name: r for r in results.values()}
    if not {"option1", "option2", "option4", "option5"} <= set(o):
        raise ValueError("claim 6 needs option1, option2, option4 and option5")
    rows = []
    means = {n: o[n].indicators(metric).mean(0) for n in o}
    for i, k in enumerate(names):
        best = min(means, key=lambda n: means[n][i])
        rows.append({"sub-claim": "option5 lowest of all options", "indicator": k,
                     "reduction %": np.nan, "± s.e. %": np.nan, "threshold %": np.nan,
                     "value": f"lowest: {best}",
                     "verdict": "holds" if best == "option5" else "does not hold"})
    checks = [("option1", ["lat_m", "lon_m", "ve_mps", "vn_mps"], 60.0),
              ("option2", ["lon_m", "ve_mps", "yaw_arcsec"], 30.0),
              ("option4", ["lon_m", "ve_mps", "yaw_arcsec"], 0.0)]
    for ref, keys, thr in checks:
        red, se = _reduction(o["option5"], o[ref], metric)
        for k in keys:
            i = names.index(k)
            rows.append({"sub-claim": f"option5 > {thr:g} % below {ref}", "indicator": k,
                         "reduction %": round(float(red[i]), 1), "± s.e. %": round(float(se[i]), 1),
                         "threshold %": thr, "value": "",
                         "verdict": "holds" if red[i] > thr else "does not hold"})
    return pd.DataFrame(rows)


def plot_error_curves(results: dict, band: str = "minmax", figsize=(11, 12)):
    """Figure 13 analog: the seven error curves against time (h) for every scheme: the mean
    over the runs and a shaded run-to-run spread (``minmax`` envelope or ``std`` = ±1 sigma).
    Returns the matplotlib figure."""
    import matplotlib.pyplot as plt

    from .plotting import scheme_color, scheme_label

    factors = np.array(list(INDICATORS.values()))
    fig, axes = plt.subplots(4, 2, figsize=figsize, sharex=True)
    axes = axes.ravel()
    for res in results.values():
        x = res.outputs * factors
        t = res.times / 3600.0
        mean = x.mean(axis=0)
        if band == "std":
            lo, hi = mean - x.std(axis=0), mean + x.std(axis=0)
        else:
            lo, hi = x.min(axis=0), x.max(axis=0)
        color = scheme_color(res.config.scheme)
        for i, k in enumerate(INDICATORS):
            ax = axes[i]
            ax.plot(t, mean[:, i], color=color, lw=0.8, label=scheme_label(res.config.scheme))
            ax.fill_between(t, lo[:, i], hi[:, i], color=color, alpha=0.2, lw=0)
            ax.set_ylabel(INDICATOR_LABELS[k], fontsize=8)
    for ax in axes[5:7]:  # the lowest panel of each column
        ax.set_xlabel("time (h)")
        ax.tick_params(labelbottom=True)
    handles, labels = axes[0].get_legend_handles_labels()
    axes[7].axis("off")
    axes[7].legend(handles, labels, loc="center", fontsize=8)
    fig.tight_layout()
    return fig


ERROR_GROUPS = {
    "gyro bias": ("gyro_bias",), "gyro scale factor": ("gyro_sf",),
    "gyro installation": ("gyro_misalignment",), "accel bias": ("accel_bias",),
    "accel scale factor": ("accel_sf",), "accel installation": ("accel_misalignment",),
    "all constant errors": ("gyro_bias", "gyro_sf", "gyro_misalignment", "accel_bias",
                            "accel_sf", "accel_misalignment"),
}


def error_source_breakdown(cfg: SimConfig, errors: SensorErrors, indicator: str = "horizontal_m",
                           metric: str = "max") -> dict:
    """Noise-free runs of ``cfg`` with one group of constant errors at a time (the groups of
    :data:`ERROR_GROUPS`, values from ``errors``): ``{group: value}`` of the indicator
    (``horizontal_m`` = max horizontal position error, or a key of :data:`INDICATORS`)."""
    errs = []
    for attrs in ERROR_GROUPS.values():
        errs.append(SensorErrors(**{a: getattr(errors, a) for a in attrs}))
    out = simulate_batch(cfg, errs, np.zeros(len(errs), dtype=np.uint64))
    if indicator == "horizontal_m":
        h = np.hypot(out[:, :, 0], out[:, :, 1])
        vals = {"max": h.max(1), "rms": np.sqrt((h * h).mean(1)), "final": h[:, -1]}[metric]
    else:
        vals = compute_metrics(out, metric)[:, list(INDICATORS).index(indicator)]
    return dict(zip(ERROR_GROUPS, (float(v) for v in vals)))
