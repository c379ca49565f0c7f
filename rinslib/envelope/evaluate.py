"""The envelope: the seven 24 h indicators of every option over what the paper leaves open.

For each option, each member of its reconstruction families (one scheme for the recovered
option 1), each cyclic start phase (:func:`rinslib.errormodel.propagation.
unit_responses_all_starts`), each turntable timing (:data:`TIMINGS`: equal dwell and
equal cycle, the two modes of :func:`rinslib.studies.sensitivity`) and each sensor preset,
the exact linear model gives the seven indicators (:data:`rinslib.units.INDICATORS`, SI) of

* ``"a"``: case a with the preset's signs (all positive),
* ``"a-worst"`` and ``"a-best"``: case a with the worst and the best sign pattern of the 24
  constant terms, per indicator (:func:`rinslib.envelope.signs.extremes`: exact worst, best
  with its error bound kept in :attr:`Envelope.best_gap`),
* ``"b"``: case b, every constant term drawn per run with zero mean and the preset's
  magnitude as standard deviation.

Indicator: the maximum over the 24 h of the RMS over the Monte Carlo distribution,
``max_t sqrt(mean^2 + var)`` (the ``a_max_rms`` / ``b_max_rms`` of
:func:`rinslib.studies.sweep`). The noise variance does not depend on the scheme; as in
:func:`rinslib.studies.sweep` it is computed once on a 10 s grid and interpolated. No
configuration is pruned: the closed-form cycle-mean residual is exact only for the mean
tilt, not for the indicators.

A *setting* is (preset, timing, case); a *configuration* of an option is (family, member,
start). Within a setting, an option's configurations are weighted uniformly within a family
and the option's families equally (:attr:`Envelope.weights`). The probability of a sub-claim
(:func:`claim_shares`) is, per setting, the probability that it holds when one
configuration of each option is drawn independently: from the adopted family
(:func:`adopted_family`), or, the sensitivity, with these weights over every family
(:func:`rinslib.envelope.claims.configuration_weights`; computed exactly: pairs, and
products over the other options for "lowest in every indicator"); the settings are a grid,
not a distribution, and are never averaged.

Parallel: one task per (member, timing) through a ``concurrent.futures.Executor`` (default a
thread pool; ``dask.distributed.Client.get_executor()`` works unchanged); the results are
placed by index, so the numbers do not depend on the worker count or the completion order.
"""
from __future__ import annotations

import math
import os
import time
from concurrent.futures import Executor, ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field

import numpy as np

from ..catalogue import OPTIONS, get_scheme
from ..errormodel import (DEFAULT_STEP, ErrorModel, noise_indicator_var, noise_levels,
                          output_step, parameter_vector)
from ..errormodel.propagation import unit_responses_all_starts
from ..sensors import SensorErrors
from ..studies import equal_cycle_turntable
from ..sensors import PRESETS as SENSOR_PRESETS
from ..terms import N_TERMS
from ..threads import one_blas_thread
from ..turntable import Trajectory, Turntable
from ..validation import (TIME_BUDGET_S, check_budget, finite_number, nonnegative_integer,
                          nonnegative_number, positive_integer, positive_number)
from .signs import extremes

__all__ = ["adopted_family", "TIMINGS", "ENVELOPE_PRESETS", "CASES", "SETTING_CASES", "Envelope", "timing_turntable",
           "option_members", "evaluate_envelope", "configurations", "ENVELOPE_BEST_TERMS",
           "ENVELOPE_COARSE",
           "DEFAULT_SAMPLE", "estimate_envelope", "SECONDS_PER_OUTPUT"]

TIMINGS = (("dwell", 10.0), ("dwell", 60.0), ("dwell", 600.0),
           ("cycle", 1280.0), ("cycle", 4480.0), ("cycle", 14400.0))
"""The timing grid (mode, value in s): equal dwell per stop 10, 60 (the default) and 600 s,
the ends and the default of the chapter's equal-dwell sweep; equal cycle 1280 s (about the
16-position cycle at 60 s), 4480 s (the 64-position cycle at 60 s) and 4 h (the sweep's
end). Rate 10 deg/s and acceleration 10 deg/s^2 (the default turntable)."""
ENVELOPE_PRESETS = ("default", "calibrated")
"""The sensor presets (:meth:`rinslib.sensors.SensorErrors.from_preset`)."""
CASES = ("a", "b")
"""The Monte Carlo cases (:data:`rinslib.units.MC_CASES`)."""
SETTING_CASES = ("a", "a-worst", "a-best", "b")
"""The case columns of a setting: case a with the given, the worst and the best signs;
case b."""
ENVELOPE_BEST_TERMS = 6
"""Terms enumerated per indicator for the best sign pattern in the envelope."""
ENVELOPE_COARSE = 8
"""Output-time stride of the best-pattern enumeration in the envelope."""
DEFAULT_SAMPLE = 2
"""Members per reconstruction family in the default envelope (the representative and one
seeded draw; :func:`option_members`), so that the whole envelope stays within minutes."""
_NOISE_STEP = 10.0
SECONDS_PER_OUTPUT = 1.3e-5
"""Measured CPU time (s) per start position and output time of one member at one preset:
the catalogue's envelope (sample 2, both presets, the six timings, 24 h: 4.7e7 start-outputs)
took 940 CPU s; each further preset adds about half."""


def timing_turntable(scheme, mode: str, value: float, base: Turntable | None = None):
    """The turntable of one timing of :data:`TIMINGS`.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
    mode : str
        ``"dwell"`` (equal dwell per stop) or ``"cycle"`` (equal cycle duration).
    value : float
        Dwell per stop or cycle duration (s).
    base : rinslib.turntable.Turntable, optional
        Rate (rad/s) and acceleration (rad/s^2).

    Returns
    -------
    rinslib.turntable.Turntable or None
        ``None`` when the moves alone take longer than the cycle.

    Raises
    ------
    ValueError
        For an unknown mode or a value that is not a finite number >= 0.
    """
    base = base or Turntable()
    if mode not in ("dwell", "cycle"):
        raise ValueError(f"timing mode must be 'dwell' or 'cycle', got {mode!r}")
    value = nonnegative_number(value, f"the {mode} of a timing (s)")
    if mode == "dwell":
        return base.with_dwell(value)
    return equal_cycle_turntable(scheme, value, base)


def _family_label(option: str, reading, axis) -> str:
    kind = reading or ("recovered" if option == "option1" else "reconstructed")
    return "-".join(x for x in (kind, axis) if x)


def adopted_family(option: str) -> str:
    """The label (:func:`option_members`) of the family the project adopted for ``option``.

    The adopted reading (:data:`rinslib.design.families.ADOPTED`) with the catalogue's inner
    axis (:data:`rinslib.statements.AXIS_DECISIONS`): a reconstruction decision, for Options
    2-5; Option 1's only family is its recovered sequence.

    Parameters
    ----------
    option : str
        ``"option1"`` .. ``"option5"``.

    Returns
    -------
    str
        The family label, e.g. ``"A-y"`` (Option 5) or ``"recovered-y"`` (Option 1).

    Raises
    ------
    ValueError
        For an unknown option.
    """
    if option not in OPTIONS:
        raise ValueError(f"unknown option {option!r}; known: {', '.join(OPTIONS)}")
    from ..design.families import ADOPTED

    return _family_label(option, ADOPTED[OPTIONS.index(option) + 1], get_scheme(option).inner_axis)


def _sample_seed(sample, seed) -> tuple:
    """``sample`` (None or a positive integer) and ``seed`` (an integer >= 0), checked."""
    return (None if sample is None else positive_integer(sample, "sample"),
            nonnegative_integer(seed, "seed"))


def option_members(option: str, sample: int | None = None, seed: int = 0) -> list:
    """The reconstruction families of an option, as ``(family label, weight, scheme)``.

    From :func:`rinslib.design.families.families` (one family per reading and axis
    assignment; a family larger than ``sample`` is its seeded sample: the representative
    plus ``sample - 1`` members drawn uniformly); while that module is absent, the
    catalogue's scheme as a one-member family labelled ``"catalogue"``. A family's label is
    its reading and inner axis, ``"A-y"``; an option with one reading is labelled by its
    status, ``"recovered-y"`` (Option 1) or ``"reconstructed-x"`` (Options 2 and 3).

    Parameters
    ----------
    option : str
        ``"option1"`` .. ``"option5"``.
    sample : int, optional
        Members drawn per family when it is larger (the family's own seeded sample).
    seed : int
        Seed of the sample.

    Returns
    -------
    list of tuple
        ``(label, weight, scheme)``: weights uniform within a family, families equal,
        summing to 1.

    Raises
    ------
    ValueError
        For an unknown option.
    """
    if option not in OPTIONS:
        raise ValueError(f"unknown option {option!r}; known: {', '.join(OPTIONS)}")
    sample, seed = _sample_seed(sample, seed)
    try:
        from ..design.families import families as _families
    except ImportError:  # before the families module: the catalogue scheme alone
        _families = None
    groups = []
    if _families is not None:
        for f in _families(OPTIONS.index(option) + 1, sample=sample, seed=seed):
            axis = getattr(f, "inner_axis", None)
            groups.append((_family_label(option, f.reading, axis), tuple(f.schemes)))
    if not groups:
        groups = [("catalogue", (get_scheme(option),))]
    out = []
    for label, schemes in groups:
        for s in schemes:
            out.append((label, 1.0 / (len(groups) * len(schemes)), s))
    return out


def _noise_grid(model, hours, arw, vrw):
    t = np.arange(0.0, hours * 3600.0 + _NOISE_STEP, _NOISE_STEP)
    return t, noise_indicator_var(model, t, arw, vrw)


@one_blas_thread  # the same bits in any executor (rinslib.threads)
def _task(scheme, turntable, pvecs, noise_t, noise_v, hours, dt, model, best_terms, coarse):
    """All starts of one member at one timing: values (K, Q, 4, 7), gap (K, Q, 7), signs."""
    vals, gaps, wsig, bsig, starts = [], [], [], [], []
    vn = None
    for k, r in unit_responses_all_starts(scheme, turntable, hours, model=model, dt=dt):
        Y = r.Y
        if vn is None:  # the same output grid for every start
            vn = np.stack([np.stack([np.interp(r.times, noise_t, v[:, i]) for i in range(7)],
                                    axis=1) for v in noise_v])          # (Q, T, 7)
        e = extremes(Y, pvecs, None, best_terms=best_terms, coarse=coarse, noise_var_stack=vn)
        b = np.sqrt(np.moveaxis((Y * Y) @ (pvecs * pvecs).T, -1, 0) + vn).max(axis=1)  # (Q, 7)
        row = np.stack([e["default"], e["worst"], e["best"], b], axis=1)  # (Q, 4, 7)
        gap, ws, bs = e["best"] - e["best_lower"], e["worst_signs"], e["best_signs"]
        starts.append(k)
        vals.append(row)
        gaps.append(gap)
        wsig.append(ws)
        bsig.append(bs)
    return {"starts": np.array(starts), "values": np.array(vals), "gap": np.array(gaps),
            "worst_signs": np.array(wsig, dtype=np.int8),
            "best_signs": np.array(bsig, dtype=np.int8)}


@dataclass
class Envelope:
    """The envelope of the seven indicators (result of :func:`evaluate_envelope`).

    Parameters
    ----------
    options : tuple of str
        The options evaluated.
    presets, timings, cases : tuple
        The setting axes: preset names, ``(mode, value s)`` pairs, case columns
        (:data:`SETTING_CASES`, or a subset).
    values : dict
        ``{option: (C, P, G, 4, 7)}`` SI indicators (m, m, m/s, m/s, rad, rad, rad) per
        configuration C, preset P, timing G and case column; NaN where a timing cannot be
        set (moves longer than the cycle).
    best_gap : dict
        ``{option: (C, P, G, 7)}`` SI error bound of the ``a-best`` value (best minus its
        lower bound).
    worst_signs, best_signs : dict
        ``{option: (C, P, G, 7, 24)}`` int8 sign patterns (per indicator) applied to the
        preset's values.
    configs : dict
        ``{option: list of (family label, scheme name, start)}``.
    weights : dict
        ``{option: (C,)}`` configuration weights (sum 1 per option).
    schemes : dict
        ``{option: {scheme name: Scheme}}`` of the members.
    seconds : float
        Wall time (s).
    workers : int or None
        Workers of the executor.
    settings : dict
        ``hours``, ``dt``, ``sample``, ``seed``, ``best_terms``, ``coarse``.
    """

    options: tuple
    presets: tuple
    timings: tuple
    cases: tuple
    values: dict
    best_gap: dict
    worst_signs: dict
    best_signs: dict
    configs: dict
    weights: dict
    schemes: dict
    seconds: float = 0.0
    workers: int | None = None
    settings: dict = field(default_factory=dict)

    @property
    def n_configs(self) -> int:
        """Number of evaluated configurations times settings (indicator sets).

        Returns
        -------
        int
            Sum over the options of configurations x presets x timings x case columns with
            finite values.
        """
        return int(sum(np.isfinite(v[..., 0]).sum() for v in self.values.values()))

    def summary(self) -> dict:
        """Minimum, weighted median and maximum per option and setting.

        Returns
        -------
        dict
            ``{option: {"min", "median", "max": (P, G, 4, 7)}}`` SI, over the option's
            configurations (median weighted by :attr:`weights`; NaN-free settings only).
        """
        out = {}
        for o in self.options:
            v, w = self.values[o], self.weights[o]
            out[o] = {"min": np.nanmin(v, axis=0), "max": np.nanmax(v, axis=0),
                      "median": _weighted_median(v, w)}
        return out


def _weighted_median(v, w):
    """Weighted median over axis 0 (the smallest value with cumulative weight >= 1/2)."""
    order = np.argsort(v, axis=0, kind="stable")
    sv = np.take_along_axis(v, order, axis=0)
    cw = np.cumsum(np.asarray(w)[order], axis=0)
    cw = cw / cw[-1:]
    idx = np.argmax(cw >= 0.5 - 1e-12, axis=0)
    return np.take_along_axis(sv, idx[None], axis=0)[0]


def configurations(options=OPTIONS, sample: int | None = None, seed: int = 0) -> dict:
    """The members of every option (:func:`option_members`).

    Parameters
    ----------
    options : sequence of str
    sample : int, optional
        Members per family when larger.
    seed : int

    Returns
    -------
    dict
        ``{option: list of (label, weight, scheme)}``.
    """
    return {o: option_members(o, sample, seed) for o in options}


def _names(values, known, what: str) -> tuple:
    """``values`` as a non-empty tuple of names of ``known`` (a string is refused, not split)."""
    if isinstance(values, str) or not hasattr(values, "__iter__"):
        raise ValueError(f"{what} must be a sequence of names ({', '.join(known)}), got "
                         f"{values!r}")
    values = tuple(values)
    if not values or any(v not in known for v in values):
        raise ValueError(f"{what} must be a non-empty selection of {', '.join(known)}, got "
                         f"{values!r}")
    return values


def _timings(timings) -> tuple:
    """``timings`` as ``((mode, value s), ...)``, checked (a non-empty sequence of pairs)."""
    if isinstance(timings, str) or not hasattr(timings, "__iter__"):
        raise ValueError(f"timings must be a sequence of (mode, value) pairs, got {timings!r}")
    out = []
    for t in timings:
        if isinstance(t, str) or not hasattr(t, "__len__") or len(t) != 2:
            raise ValueError(f"a timing is ('dwell' or 'cycle', value >= 0 s), got {t!r}")
        m, v = t
        v = finite_number(v, "the value of a timing (s)") if not isinstance(v, str) else v
        if m not in ("dwell", "cycle") or isinstance(v, str) or v < 0:
            raise ValueError(f"a timing is ('dwell' or 'cycle', value >= 0 s), got {(m, v)!r}")
        out.append((str(m), float(v)))
    if not out:
        raise ValueError("at least one timing is needed")
    return tuple(out)


def estimate_envelope(options=OPTIONS, presets=ENVELOPE_PRESETS, timings=TIMINGS, hours: float = 24.0,
                      dt: float | None = None, sample: int | None = DEFAULT_SAMPLE,
                      seed: int = 0, families=None) -> dict:
    """Memory and time of :func:`evaluate_envelope`, without running it.

    Parameters
    ----------
    options, presets, timings, hours, dt, sample, seed, families
        As :func:`evaluate_envelope`.

    Returns
    -------
    dict
        ``seconds`` (:data:`SECONDS_PER_OUTPUT` per start and output time, CPU s), ``bytes``
        (the noise grids and two members' unit responses), ``tasks`` (member x timing) and
        ``outputs`` (start positions x output times).
    """
    hours = positive_number(hours, "hours")
    options = _names(options, OPTIONS, "options")
    timings = _timings(timings)
    sample, seed = _sample_seed(sample, seed)
    if dt is not None:
        dt = positive_number(dt, "output step dt (s)")
    if families is None:  # far beyond the budget: known before the members are built
        low = _seconds_at_least(options, timings, hours, dt, sample)
        if low > TIME_BUDGET_S:
            return {"seconds": low, "bytes": 0.0, "tasks": None, "outputs": None,
                    "complete": False}
    fams = families if families is not None else configurations(options, sample, seed)
    outputs, tasks, peak = 0.0, 0, 0.0
    for o in options:
        for _, _, s in fams[o]:
            seen = set()
            for mode, value in timings:
                tt = timing_turntable(s, mode, value)
                if tt is None or tt in seen:
                    continue
                seen.add(tt)
                tasks += 1
                step = output_step(Trajectory(s, tt).cycle_time, dt)
                n_t = hours * 3600.0 / step + 1
                outputs += s.positions * n_t
                peak = max(peak, 8.0 * 7 * N_TERMS * 3 * n_t)
            if SECONDS_PER_OUTPUT * outputs > 100 * TIME_BUDGET_S:  # far beyond: stop counting
                return {"seconds": SECONDS_PER_OUTPUT * outputs, "bytes": 2 * peak,
                        "tasks": tasks, "outputs": outputs, "complete": False}
    noise = (hours * 3600.0 / _NOISE_STEP + 1) * 7 * 8.0 * 4 * len(presets)
    return {"seconds": SECONDS_PER_OUTPUT * outputs * (1 + 0.5 * (len(presets) - 1)),
            "bytes": 2 * peak + noise, "tasks": tasks, "outputs": outputs}


def _seconds_at_least(options, timings, hours: float, dt, sample) -> float:
    """A lower bound of the envelope's time from the families' sizes alone: every member at
    every equal-dwell timing (always feasible), an output step at most 1.5 times the
    requested one (:func:`rinslib.errormodel.output_step`: the divisor of the cycle nearest
    it)."""
    from ..design.families import family_sizes

    dwells = sum(1 for mode, _ in timings if mode == "dwell")
    step = 1.5 * (DEFAULT_STEP if dt is None else float(dt))
    outputs = 0.0
    for o in options:
        members = sum(n if sample is None else min(n, sample)
                      for n in family_sizes(OPTIONS.index(o) + 1).values())
        outputs += members * get_scheme(o).positions * dwells * (hours * 3600.0 / step + 1)
    return SECONDS_PER_OUTPUT * outputs


@one_blas_thread  # the caller's thread sets the count for the pool (rinslib.threads)
def evaluate_envelope(options=OPTIONS, families=None, presets=ENVELOPE_PRESETS, timings=TIMINGS,
                      cases=CASES, executor: Executor | None = None, progress=None,
                      hours: float = 24.0, dt: float = 10.0,
                      sample: int | None = DEFAULT_SAMPLE,
                      seed: int = 0, model: ErrorModel | None = None,
                      best_terms: int = ENVELOPE_BEST_TERMS,
                      coarse: int = ENVELOPE_COARSE, force: bool = False) -> Envelope:
    """The envelope of the seven 24 h indicators (module docstring).

    Parameters
    ----------
    options : sequence of str
        Options (``"option1"`` .. ``"option5"``).
    families : dict, optional
        ``{option: list of (label, weight, scheme)}`` (:func:`configurations`); default
        the families of :func:`option_members` with ``sample`` and ``seed``.
    presets : sequence of str
        Sensor presets.
    timings : sequence of (str, float)
        ``(mode, value s)`` pairs (:data:`TIMINGS`).
    cases : sequence of str
        ``"a"`` and/or ``"b"``; case a gives the columns ``a``, ``a-worst``, ``a-best``.
    executor : concurrent.futures.Executor, optional
        Default a thread pool of ``os.cpu_count()`` workers (shut down at the end).
    progress : callable, optional
        ``progress(done, total)`` in tasks (member x timing), as they finish.
    hours : float
        Duration (h).
    dt : float
        Output step (s, the divisor of each cycle nearest it).
    sample : int or None
        Members per family when the family is larger (seeded; ``None``: every member).
    seed : int
        Seed of the family samples.
    model : rinslib.errormodel.ErrorModel, optional
    best_terms, coarse : int
        Settings of the best sign pattern (:func:`rinslib.envelope.signs.extremes`).
    force : bool
        Run even when the estimate (:func:`estimate_envelope`) exceeds the budget.

    Returns
    -------
    Envelope

    Raises
    ------
    ValueError
        For an unknown option, preset, case or timing, or bad numbers;
        :class:`rinslib.validation.ResourceLimitError` when the estimate exceeds the budget.
    """
    t0 = time.perf_counter()
    cases = tuple(cases)
    if not cases or any(c not in CASES for c in cases) or len(set(cases)) != len(cases):
        raise ValueError(f"cases must be a selection of {', '.join(CASES)}, got {cases!r}")
    options = _names(options, OPTIONS, "options")
    presets = _names(presets, tuple(SENSOR_PRESETS), "presets")
    hours = positive_number(hours, "hours")
    sample, seed = _sample_seed(sample, seed)
    best_terms = positive_integer(best_terms, "best_terms")  # its upper bound: in extremes
    coarse = positive_integer(coarse, "coarse")
    pvecs = np.stack([parameter_vector(SensorErrors.from_preset(p)) for p in presets])
    noise = [noise_levels(SensorErrors.from_preset(p)) for p in presets]
    timings = _timings(timings)
    if dt is not None:
        dt = positive_number(dt, "output step dt (s)")
    model = model or ErrorModel()
    what, change = f"the envelope of {', '.join(options)}", "the sample, the options or hours"
    if families is None:  # a lower bound refuses before the members are built
        check_budget({"seconds": _seconds_at_least(options, timings, hours, dt, sample)}, what,
                     change, force)
    fams = families if families is not None else configurations(options, sample, seed)
    check_budget(estimate_envelope(options, presets, timings, hours, dt, sample, seed, fams),
                 what, change, force)
    noise_t = None
    noise_v = []
    for arw, vrw in noise:
        noise_t, v = _noise_grid(model, float(hours), arw, vrw)
        noise_v.append(v)
    jobs, same = [], {}  # same: (o, j, g) -> the job with the identical turntable
    for o in options:
        for j, (label, w, s) in enumerate(fams[o]):
            seen = {}
            for g, (mode, value) in enumerate(timings):
                tt = timing_turntable(s, mode, value)
                if tt is None:
                    continue
                if tt in seen:  # e.g. equal cycle 4480 s = the 60 s dwell of 64 positions
                    same[(o, j, g)] = seen[tt]
                    continue
                seen[tt] = (o, j, g)
                jobs.append((o, j, g, s, tt))
    own = executor is None
    if own:
        executor = ThreadPoolExecutor(max_workers=os.cpu_count() or 1)
    results, futs = {}, {}
    try:
        futs = {executor.submit(_task, s, tt, pvecs, noise_t, noise_v, hours, dt, model,
                                best_terms, coarse): (o, j, g) for o, j, g, s, tt in jobs}
        for n, fut in enumerate(as_completed(futs), 1):
            results[futs[fut]] = fut.result()
            if progress is not None:
                progress(n, len(jobs))
    except BaseException:
        for f in futs:
            f.cancel()
        raise
    finally:
        if own:
            executor.shutdown(wait=False, cancel_futures=True)
    results.update({key: results[ref] for key, ref in same.items()})
    return _assemble(options, presets, timings, cases, fams, results, model, t0,
                     getattr(executor, "_max_workers", None),
                     dict(hours=hours, dt=dt, sample=sample, seed=seed, best_terms=best_terms,
                          coarse=coarse))


def _assemble(options, presets, timings, cases, fams, results, model, t0, workers, settings):
    cols = [i for i, c in enumerate(SETTING_CASES) if c.split("-")[0] in cases]
    P, G = len(presets), len(timings)
    out = {k: {} for k in ("values", "gap", "ws", "bs", "configs", "weights", "schemes")}
    for o in options:
        members = fams[o]
        cfg, wts, vals, gaps, ws, bs = [], [], [], [], [], []
        for j, (label, w, s) in enumerate(members):
            K = s.positions
            v = np.full((K, P, G, 4, 7), np.nan)
            gp = np.full((K, P, G, 7), np.nan)
            wsj = np.zeros((K, P, G, 7, N_TERMS), np.int8)
            bsj = np.zeros((K, P, G, 7, N_TERMS), np.int8)
            for g in range(G):
                r = results.get((o, j, g))
                if r is None:
                    continue
                v[:, :, g] = r["values"]
                gp[:, :, g] = r["gap"]
                wsj[:, :, g] = r["worst_signs"]
                bsj[:, :, g] = r["best_signs"]
            vals.append(v)
            gaps.append(gp)
            ws.append(wsj)
            bs.append(bsj)
            cfg += [(label, s.name, k) for k in range(1, K + 1)]
            wts += [w / K] * K
        out["values"][o] = np.concatenate(vals)[:, :, :, cols]
        out["gap"][o] = np.concatenate(gaps)
        out["ws"][o] = np.concatenate(ws)
        out["bs"][o] = np.concatenate(bs)
        out["configs"][o] = cfg
        out["weights"][o] = np.array(wts)
        out["schemes"][o] = {s.name: s for _, _, s in members}
    return Envelope(options, presets, timings, tuple(SETTING_CASES[i] for i in cols),
                    out["values"], out["gap"], out["ws"], out["bs"], out["configs"],
                    out["weights"], out["schemes"], time.perf_counter() - t0, workers,
                    settings)
