"""Sample paths of emulated runs and the one-run-per-scheme rankings.

Sampling (:meth:`Sampler.run`, compiled in :mod:`rinslib.experiment._kernel`). On the
responses' uniform grid ``t_k = k h`` the run's indicators (:mod:`rinslib.experiment.model`)
are ``y_k = Y_k pmean + y_enc,k + s_k`` (``y_enc``: the attitude seen through the turntable's
encoder error, :func:`rinslib.errormodel.encoder_indicators`) with the state ``s = H x`` (indicator coordinates; ``H`` is
invertible) of the exact discrete recursion::

    s_0     = (0, 0, 0, 0, e)                       e: alignment error (roll, pitch, yaw)
    s_{k+1} = A s_k + L xi_k + B_k (b + (g_k + g_{k+1}) / 2)

with ``A = H exp(F h) H^-1``, ``L L^T = H Q_d H^T`` (Van Loan's discrete white-noise
covariance, :func:`rinslib.errormodel.van_loan`; ``L`` its Cholesky factor in the fixed order
of the indicators, :func:`rinslib.gaussian.covariance_factor`), ``b`` the run's turn-on bias
errors and
``g`` the Gauss-Markov states (six, frame p; exact AR(1) on the grid). ``B_k = H (X_b(t_{k+1})
- exp(F h) X_b(t_k))`` is the exact response over step k to a unit bias constant over the
step, from the states ``X_b`` of the bias unit responses
(:func:`rinslib.errormodel.unit_responses`, which integrates the turntable motion within the
step). The recursion is exact for the constant and turn-on errors, the alignment error and
the white noise; for the Gauss-Markov states the step mean is taken as the mean of the end
values (trapezoid; relative error ``O((h / tau)^2)`` of that part). Turn-on errors outside the
biases (a user-given spread) enter directly, ``Y_k delta``. A run's numbers depend on the
seed and its identity only (:meth:`Sampler.draws`): the turn-on errors, the Gauss-Markov start
and the alignment noise are numpy normal variates of its own stream, the per-step
innovations counter-based variates keyed by it (:mod:`rinslib.experiment._kernel`).

Correlated draws (the white noise ``L xi``, the alignment noise) come from Cholesky factors,
not from eigenvectors: an eigenbasis is arbitrary where eigenvalues are nearly equal (the
east and north channels, roll and pitch after the alignment), and LAPACK's choice there
changes with the BLAS kernel and the thread count. The Cholesky factor is unique and moves
with the covariance by rounding only, so a seed gives the same runs on every machine.

Rankings (:func:`rankings`). An emulated experiment is five runs, one per option, each with
its own turn-on errors, Gauss-Markov path, noise and alignment; the option with the smallest
24 h maximum of ``|y|`` (the Table 6/7 indicator) is "lowest" in that indicator (ties share
the credit). ``"reconstructed"`` runs the five catalogue options; ``"null"`` runs one scheme
five times, so that every probability is 1/5 by exchangeability. Random streams: run
``(experiment, slot)`` has its own stream (:meth:`Sampler.draws`) -- the same numbers whatever
the executor, the worker count, the blocks of :data:`BLOCK_EXPERIMENTS` experiments per task
or the order the tasks finish in, and the same numbers in the two variants (common random
numbers).
"""
from __future__ import annotations

import math
import os
import time
from concurrent.futures import Executor, ThreadPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from ..catalogue import OPTIONS, get_scheme
from ..gaussian import covariance_factor
from ..errormodel import (ErrorModel, Responses, encoder_indicators, input_noise_covariance,
                          unit_responses, van_loan)
from ..schemes import Scheme
from ..sensors import lab_turntable
from ..terms import BIAS_PARAMS, N_TERMS, draw_terms
from ..threads import one_blas_thread
from ..ties import tied
from ..turntable import Turntable
from ..units import INDICATOR_NAMES
from ..validation import check_budget, nonnegative_integer, positive_integer, positive_number
from ._kernel import run_steps
from .model import RunModel, check_alignment, run_model

__all__ = ["CLAIM_INDICATORS", "BLOCK_EXPERIMENTS", "VARIANTS", "STEPS_PER_S", "Sampler",
           "Rankings", "rankings", "rank_maxima", "estimate_rankings", "candidate_rankings"]

CLAIM_INDICATORS = ("lon_m", "ve_mps", "vn_mps", "yaw_arcsec")
"""The four indicators in which the paper's Section 7 finds Option 5 lowest (longitude, east
and north velocity, yaw)."""
BLOCK_EXPERIMENTS = 250
"""Experiments per random-stream block (fixed: the results do not depend on the workers)."""
VARIANTS = ("reconstructed", "null")
"""The two experiment variants of :func:`rankings`."""
STEPS_PER_S = 5e6
"""Assumed throughput of the sampling on one core (run-steps per second; measured 1.1e7)."""


class Sampler:
    """The precomputed discrete recursion of one scheme and run model (module docstring).

    Parameters
    ----------
    resp : rinslib.errormodel.Responses
        Unit responses on a uniform grid from t = 0, with the states kept (``X``).
    rm : RunModel
        The run's error model.
    """

    def __init__(self, resp: Responses, rm: RunModel):
        t = resp.times
        dt = np.diff(t)
        if t[0] != 0.0 or len(t) < 2 or np.ptp(dt) > 1e-9 * dt.mean():
            raise ValueError("sampling needs unit responses on a uniform grid starting at 0")
        if resp.X is None:
            raise ValueError("sampling needs the unit responses' states (keep_states=True)")
        self.resp, self.rm, self.h = resp, rm, float(dt.mean())
        m = resp.model
        H, Hi = m.H, np.linalg.inv(m.H)
        Phi, Qd = van_loan(m.F, m.G @ input_noise_covariance(rm.arw, rm.vrw) @ m.G.T, self.h)
        self.AT = (H @ Phi @ Hi).T.copy()
        self.LT = covariance_factor(H @ Qd @ H.T).T.copy()
        self.noisy = rm.arw > 0 or rm.vrw > 0
        b = list(BIAS_PARAMS)
        Xb = resp.X[:, :, b]                                            # (T, 7, 6)
        inc = Xb[1:] - np.einsum("ij,tjk->tik", Phi, Xb[:-1])
        self.BT = np.ascontiguousarray(np.swapaxes(np.einsum("ij,tjk->tik", H, inc), 1, 2))
        self.D = resp.Y @ rm.pmean + encoder_indicators(resp)           # (T, 7) fixed part
        other = np.setdiff1d(np.flatnonzero(rm.spread), b)
        self.other = other                                              # non-bias turn-on
        self.YoT = np.ascontiguousarray(np.swapaxes(resp.Y[:, :, other], 1, 2))
        self.ga, self.gb = rm.gm.step(self.h)
        al = rm.alignment
        if al is not None:
            self.LaT = covariance_factor(al.noise_cov).T.copy()

    @property
    def times(self) -> np.ndarray:
        """The output times.

        Returns
        -------
        numpy.ndarray
            (T,) s from 0.
        """
        return self.resp.times

    def draws(self, seed: int, run_id: tuple) -> tuple:
        """The per-run draws of one run (its stream ``SeedSequence(seed, spawn_key=run_id)``).

        Parameters
        ----------
        seed : int
            The seed (>= 0).
        run_id : tuple of int
            The run's identity (e.g. ``(experiment, slot)``).

        Returns
        -------
        tuple
            ``(key, delta, g0, e_noise)``: the uint64 key of the per-step innovations
            (stream ``run_id + (1,)``) and, from a ``numpy.random.Generator`` on stream
            ``run_id + (0,)``, the turn-on errors (24,) SI, the Gauss-Markov start (6,) SI
            and the alignment noise (3,) rad (zeros where absent).
        """
        rm = self.rm
        rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=tuple(run_id) + (0,)))
        delta = draw_terms(rng, rm.spread)
        g0 = rng.standard_normal(6) * rm.gm.sigma
        e = rng.standard_normal(3) @ self.LaT if rm.alignment is not None else np.zeros(3)
        key = np.random.SeedSequence(seed, spawn_key=tuple(run_id) + (1,)).generate_state(
            1, np.uint64)[0]
        return key, delta, g0, e

    def run(self, seed: int, run_ids, keep_paths: bool = False):
        """Runs of the linear model: their 24 h maxima and, optionally, their paths.

        Parameters
        ----------
        seed : int
            The seed (>= 0).
        run_ids : sequence of tuple of int
            One identity per run (:meth:`draws`): a run's numbers depend on ``(seed,
            run_id)`` only.
        keep_paths : bool
            Also return the paths (memory n x T x 7 x 8 bytes).

        Returns
        -------
        maxima : numpy.ndarray
            (n, 7) ``max_t |y|`` over the grid (m, m/s, rad).
        paths : numpy.ndarray or None
            (n, T, 7) indicators at :attr:`times` (m, m/s, rad).
        """
        rm = self.rm
        n = len(run_ids)
        keys = np.empty(n, dtype=np.uint64)
        delta, g0, s0 = np.zeros((n, N_TERMS)), np.zeros((n, 6)), np.zeros((n, 7))
        for i, rid in enumerate(run_ids):
            keys[i], delta[i], g0[i], s0[i, 4:7] = self.draws(seed, rid)
        if rm.alignment is not None:
            s0[:, 4:7] += rm.alignment.error(rm.pmean + delta, g0)
        bias = np.ascontiguousarray(delta[:, list(BIAS_PARAMS)])
        do = np.ascontiguousarray(delta[:, self.other])
        mx = np.zeros((n, 7))
        paths = np.zeros((n if keep_paths else 0, len(self.times), 7))
        run_steps(keys, self.AT, self.LT, self.BT, self.D, self.YoT, self.ga, self.gb, s0, g0,
                  bias, do, self.noisy, self.rm.gm.active, mx, paths)
        return mx, (paths if keep_paths else None)


def rank_maxima(maxima: np.ndarray) -> dict:
    """Who is lowest: per experiment, indicator and option; ties share the credit.

    Parameters
    ----------
    maxima : numpy.ndarray
        (E, 5, 7) indicators of E experiments x 5 options (any unit).

    Returns
    -------
    dict
        ``lowest`` (7, 5): the probability that each option is lowest in each indicator;
        ``joint`` (5,): the probability that an option is lowest in all of
        :data:`CLAIM_INDICATORS`; ``all7`` (5,): lowest in all seven; ``experiments``.
    """
    m = np.asarray(maxima, dtype=float)
    low = tied(m, m.min(axis=1, keepdims=True))                         # (E, 5, 7)
    credit = low / low.sum(axis=1, keepdims=True)
    cols = [INDICATOR_NAMES.index(c) for c in CLAIM_INDICATORS]
    joint = low[:, :, cols].all(axis=2) / np.maximum(1, low[:, :, cols].all(axis=2).sum(
        axis=1, keepdims=True))
    all7 = low.all(axis=2) / np.maximum(1, low.all(axis=2).sum(axis=1, keepdims=True))
    return {"lowest": credit.mean(axis=0).T, "joint": joint.mean(axis=0),
            "all7": all7.mean(axis=0), "experiments": m.shape[0]}


@dataclass
class Rankings:
    """Ranking probabilities of emulated one-run-per-scheme experiments.

    Parameters
    ----------
    experiments : int
        Experiments per variant.
    seed : int
    schemes : dict
        Variant -> the five scheme names (slot order = option order).
    lowest : dict
        Variant -> (7, 5) probability that each option (column) is lowest in each indicator
        (row, :data:`rinslib.units.INDICATOR_NAMES`).
    joint : dict
        Variant -> (5,) probability that each option is lowest in all four
        :data:`CLAIM_INDICATORS`.
    all7 : dict
        Variant -> (5,) probability of being lowest in all seven indicators.
    maxima : dict
        Variant -> (E, 5, 7) the indicators of every run, SI (m, m/s, rad).
    settings : dict
        ``errors`` (preset or "custom"), ``align_minutes``, ``hours``, ``null_scheme``.
    seconds : float
        Wall time (s).

    Attributes
    ----------
    claim : dict
        Variant -> the probability that Option 5 is lowest in all four claim indicators.
    """

    experiments: int
    seed: int
    schemes: dict
    lowest: dict
    joint: dict
    all7: dict
    maxima: dict = field(repr=False)
    settings: dict = field(default_factory=dict)
    seconds: float = 0.0

    @property
    def claim(self) -> dict:
        """P(Option 5 lowest in longitude, east and north velocity and yaw) per variant.

        Returns
        -------
        dict
            Variant -> probability.
        """
        return {v: float(j[4]) for v, j in self.joint.items()}

    def stderr(self, p) -> np.ndarray:
        """Binomial standard error of a probability estimated from the experiments.

        Parameters
        ----------
        p : array_like
            Probabilities.

        Returns
        -------
        numpy.ndarray
            ``sqrt(p (1 - p) / experiments)``.
        """
        p = np.asarray(p, dtype=float)
        return np.sqrt(p * (1 - p) / self.experiments)

    def to_dict(self) -> dict:
        """The JSON record (the ``rankings`` command).

        Returns
        -------
        dict
            ``experiments``, ``seed``, ``settings``, ``seconds``, ``claim_indicators`` and per
            variant ``schemes``, ``lowest`` (``{indicator: {option: probability}}``),
            ``joint`` and ``all7`` (``{option: probability}``), ``claim`` and the standard
            error ``claim_stderr``.
        """
        out = {"experiments": self.experiments, "seed": self.seed, "settings": self.settings,
               "seconds": self.seconds, "claim_indicators": list(CLAIM_INDICATORS)}
        for v in self.lowest:
            opts = list(OPTIONS)
            out[v] = {
                "schemes": list(self.schemes[v]),
                "lowest": {ind: {o: float(self.lowest[v][i, j]) for j, o in enumerate(opts)}
                           for i, ind in enumerate(INDICATOR_NAMES)},
                "joint": {o: float(x) for o, x in zip(opts, self.joint[v])},
                "all7": {o: float(x) for o, x in zip(opts, self.all7[v])},
                "claim": self.claim[v], "claim_stderr": float(self.stderr(self.claim[v]))}
        return out


def estimate_rankings(experiments: int, hours: float = 24.0, variants: float = 2,
                      dt: float = 10.0, workers: int | None = None) -> dict:
    """Memory and time of :func:`rankings`, without running it.

    Parameters
    ----------
    experiments : int
        Experiments per variant.
    hours : float
        Navigation time per run (h).
    variants : float
        Number of variants (five runs per experiment each; a fraction for fewer slots).
    dt : float
        Output step (s).
    workers : int, optional
        Parallel workers (default the cores).

    Returns
    -------
    dict
        ``bytes`` (the maxima and the per-scheme responses, B), ``seconds`` (at
        :data:`STEPS_PER_S` per core), ``runs``.
    """
    experiments = positive_integer(experiments, "experiments")
    hours = positive_number(hours, "hours")
    variants = positive_number(variants, "variants")
    dt = positive_number(dt, "dt")
    runs = 5.0 * experiments * variants
    steps = hours * 3600.0 / dt + 1
    cores = min(int(workers or os.cpu_count() or 1), os.cpu_count() or 1)
    return {"bytes": runs * 7 * 8 * 2 + 6 * steps * 7 * 40 * N_TERMS,
            "seconds": runs * steps / (STEPS_PER_S * cores), "runs": int(runs)}


@one_blas_thread  # the same bits in any executor (rinslib.threads)
def _task(sampler: Sampler, seed: int, first: int, slot: int, n: int) -> np.ndarray:
    return sampler.run(seed, [(e, slot) for e in range(first, first + n)])[0]


def _sampler(scheme, errors, align_minutes, hours, turntable, model, spread) -> Sampler:
    resp = unit_responses(scheme, turntable, hours, model)
    return Sampler(resp, run_model(errors, scheme, align_minutes, turntable, model, spread))


def _run_slots(jobs, seed: int, experiments: int, executor, progress):
    """The maxima of ``experiments`` runs per job ``(key, sampler, slot)``, run ids
    ``(experiment, slot)``, in blocks of :data:`BLOCK_EXPERIMENTS` over the executor."""
    blocks = [(b * BLOCK_EXPERIMENTS, min(BLOCK_EXPERIMENTS, experiments - b * BLOCK_EXPERIMENTS))
              for b in range(math.ceil(experiments / BLOCK_EXPERIMENTS))]
    own = executor is None
    if own:
        executor = ThreadPoolExecutor(max_workers=os.cpu_count() or 1)
    t0 = time.perf_counter()
    futures = {}
    out = {key: np.empty((experiments, 7)) for key, _, _ in jobs}
    try:
        for key, sampler, slot in jobs:
            for first, n in blocks:
                futures[key, first] = executor.submit(_task, sampler, seed, first, slot, n)
        total, done = experiments * len(jobs), 0
        for (key, first), fut in futures.items():
            res = fut.result()
            out[key][first:first + len(res)] = res
            done += len(res)
            if progress is not None:
                progress(done, total)
    except BaseException:
        for f in futures.values():
            f.cancel()
        raise
    finally:
        if own:
            executor.shutdown(wait=False, cancel_futures=True)
    return out, time.perf_counter() - t0


@one_blas_thread  # the caller's thread sets the count for the pool (rinslib.threads)
def rankings(errors="lab", experiments: int = 2000, seed: int = 0, schemes=None,
             null_scheme: Scheme | str = "option1", variants=VARIANTS,
             align_minutes: float | None = 15.0, hours: float = 24.0,
             turntable: Turntable | None = None, model: ErrorModel | None = None,
             executor: Executor | None = None, progress=None, spread=None,
             force: bool = False) -> Rankings:
    """Emulate many one-run-per-scheme experiments with the linear model and rank them.

    Parameters
    ----------
    errors : rinslib.sensors.SensorErrors or str
        The IMU (default the ``lab`` preset: turn-on repeatability, bias instability, noise).
    experiments : int
        Experiments per variant (>= 1).
    seed : int
        Seed (>= 0) of the random streams (module docstring).
    schemes : sequence of Scheme, optional
        The five schemes of ``"reconstructed"`` (default the catalogue's Options 1-5).
    null_scheme : Scheme or str
        The scheme run five times in ``"null"`` (default Option 1, the recovered one).
    variants : sequence of str
        Subset of :data:`VARIANTS`.
    align_minutes : float or None
        Alignment time (min); ``None``: no alignment (zero initial errors).
    hours : float
        Navigation time per run (h).
    turntable : rinslib.turntable.Turntable, optional
        Default the laboratory turntable (:func:`rinslib.sensors.lab_turntable`: the
        paper's rate resolution, an assumed encoder error, the assumed timing).
    model : rinslib.errormodel.ErrorModel, optional
    executor : concurrent.futures.Executor, optional
        Default a thread pool with one thread per core.
    progress : callable, optional
        ``progress(done, total)`` in runs, as tasks finish.
    spread : array_like, optional
        (24,) turn-on standard deviations instead of the sensor errors' repeatability.
    force : bool
        Run even if :func:`estimate_rankings` exceeds the budget (8 GiB, 1 h).

    Returns
    -------
    Rankings

    Raises
    ------
    ValueError
        For a bad count, seed, duration, alignment time (non-positive or longer than the
        run), variant or scheme list.
    rinslib.validation.ResourceLimitError
        Before any work, if the estimate exceeds the budget and not ``force``.
    """
    experiments = positive_integer(experiments, "experiments")
    seed = nonnegative_integer(seed, "seed")
    hours = positive_number(hours, "hours")
    check_alignment(align_minutes, hours)
    variants = tuple(variants)
    if not variants or any(v not in VARIANTS for v in variants):
        raise ValueError(f"variants must be a subset of {', '.join(VARIANTS)}")
    check_budget(estimate_rankings(experiments, hours, len(variants),
                                   workers=getattr(executor, "_max_workers", None)),
                 f"the rankings ({experiments} experiments x {len(variants)} variants)",
                 "the experiments or hours", force)
    turntable, model = turntable or lab_turntable(), model or ErrorModel()
    five = [get_scheme(o) for o in OPTIONS] if schemes is None else list(schemes)
    if len(five) != 5:
        raise ValueError(f"an experiment compares five schemes, got {len(five)}")
    null = get_scheme(null_scheme) if isinstance(null_scheme, str) else null_scheme
    slots = {"reconstructed": five, "null": [null] * 5}
    samplers = {}
    for v in variants:
        for sc in slots[v]:
            if id(sc) not in samplers:
                samplers[id(sc)] = _sampler(sc, errors, align_minutes, hours, turntable, model,
                                            spread)
    jobs = [((v, j), samplers[id(sc)], j) for v in variants for j, sc in enumerate(slots[v])]
    out, seconds = _run_slots(jobs, seed, experiments, executor, progress)
    maxima = {v: np.stack([out[v, j] for j in range(5)], axis=1) for v in variants}
    ranked = {v: rank_maxima(maxima[v]) for v in variants}
    name = errors if isinstance(errors, str) else "custom"
    return Rankings(experiments, seed, {v: tuple(s.name for s in slots[v]) for v in variants},
                    {v: r["lowest"] for v, r in ranked.items()},
                    {v: r["joint"] for v, r in ranked.items()},
                    {v: r["all7"] for v, r in ranked.items()}, maxima,
                    {"errors": name, "align_minutes": align_minutes, "hours": hours,
                     "null_scheme": null.name}, seconds)


@one_blas_thread  # the caller's thread sets the count for the pool (rinslib.threads)
def candidate_rankings(candidates, errors="lab", experiments: int = 500, seed: int = 0,
                       others=None, slot: int = 4, align_minutes: float | None = 15.0,
                       hours: float = 24.0, turntable: Turntable | None = None,
                       model: ErrorModel | None = None, executor: Executor | None = None,
                       progress=None, force: bool = False) -> dict:
    """The one-run-per-scheme rankings of many candidates for one option's place.

    Each candidate takes slot ``slot`` (default Option 5's) among the four ``others``
    (default the catalogue's other options); the others' runs are made once and shared by
    every candidate (the same run streams ``(experiment, slot)`` as :func:`rankings`, so
    the catalogue's own scheme as a candidate reproduces ``rankings`` exactly).

    Parameters
    ----------
    candidates : sequence of rinslib.schemes.Scheme
        E.g. the members of a family (:func:`rinslib.design.families.family`).
    errors : rinslib.sensors.SensorErrors or str
    experiments : int
        Experiments per candidate (>= 1).
    seed : int
    others : sequence of rinslib.schemes.Scheme, optional
        The four schemes of the other slots, in slot order (default the catalogue's options
        without ``slot``).
    slot : int
        The candidates' slot, 0..4.
    align_minutes, hours, turntable, model, executor, force
        As for :func:`rankings`.
    progress : callable, optional
        ``progress(done, total)`` in runs.

    Returns
    -------
    dict
        ``names`` (candidate names), ``joint`` (C,): the probability that the candidate is
        lowest in all of :data:`CLAIM_INDICATORS`; ``lowest`` (C, 7): lowest per indicator;
        ``all7`` (C,); ``others`` (names), ``experiments``, ``seed``, ``seconds``.
    """
    experiments = positive_integer(experiments, "experiments")
    seed = nonnegative_integer(seed, "seed")
    hours = positive_number(hours, "hours")
    check_alignment(align_minutes, hours)
    candidates = list(candidates)
    if not candidates:
        raise ValueError("no candidate schemes")
    if isinstance(slot, bool) or slot not in range(5):
        raise ValueError(f"slot must be 0..4, got {slot!r}")
    if others is None:
        others = [get_scheme(o) for j, o in enumerate(OPTIONS) if j != slot]
    others = list(others)
    if len(others) != 4:
        raise ValueError(f"four other schemes are needed, got {len(others)}")
    check_budget(estimate_rankings(experiments, hours, (4 + len(candidates)) / 5.0,
                                   workers=getattr(executor, "_max_workers", None)),
                 f"the candidate rankings ({len(candidates)} candidates x {experiments} "
                 "experiments)", "the experiments, candidates or hours", force)
    turntable, model = turntable or lab_turntable(), model or ErrorModel()
    places = [j for j in range(5) if j != slot]
    jobs = [(("other", j), _sampler(sc, errors, align_minutes, hours, turntable, model, None),
             j) for j, sc in zip(places, others)]
    jobs += [(("candidate", i), _sampler(sc, errors, align_minutes, hours, turntable, model,
                                         None), slot) for i, sc in enumerate(candidates)]
    out, seconds = _run_slots(jobs, seed, experiments, executor, progress)
    joint, lowest, all7 = [], [], []
    for i in range(len(candidates)):
        cols = {j: out["other", j] for j in places}
        cols[slot] = out["candidate", i]
        r = rank_maxima(np.stack([cols[j] for j in range(5)], axis=1))
        joint.append(r["joint"][slot])
        lowest.append(r["lowest"][:, slot])
        all7.append(r["all7"][slot])
    return {"names": [c.name for c in candidates], "joint": np.array(joint),
            "lowest": np.array(lowest), "all7": np.array(all7),
            "others": [o.name for o in others], "experiments": experiments, "seed": seed,
            "seconds": seconds}
