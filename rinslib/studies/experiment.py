"""The emulated laboratory experiment: one run per scheme, its setting, and the rankings.

Built on :mod:`rinslib.experiment` (the runs, their linear counterpart, the rankings) and
:mod:`rinslib.alignment`. Every default is the laboratory's setting: the ``lab`` sensor
preset, the laboratory turntable (:func:`rinslib.sensors.lab_turntable`: the paper's
rate resolution, an assumed encoder error and timing: 10 deg/s, 10 deg/s^2, 60 s dwell),
a 15 min alignment at stop 1, then 24 h. Every verdict against the null hypothesis (one
scheme in every slot) uses the null of its own setting. Results are SI (m, m/s, rad).
"""
from __future__ import annotations

import numpy as np

from ..errormodel import ErrorModel, unit_responses
from ..experiment import (CLAIM_INDICATORS, Rankings, Sampler, candidate_rankings,
                          linear_counterpart, rank_maxima, rankings, run_campaign, run_model,
                          run_statistics)
from ..sensors import lab_turntable
from ..terms import N_TERMS
from ..threads import one_blas_thread
from ..store import compare
from ..ties import argmax
from ..turntable import Turntable
from ..units import INDICATOR_NAMES
from ..validation import InputError, nonnegative_integer, nonnegative_number, positive_integer

__all__ = ["campaign", "setting_statistics", "setting_ratios", "claim7_rankings",
           "reading_rankings", "most_often_lowest", "most_often_joint", "claim_indicators",
           "lab_setting", "EXPERIMENTS", "READING_EXPERIMENTS", "RANKINGS_STUDY",
           "DWELL_RANKINGS_STUDY", "rankings_record", "rankings_from_record",
           "rankings_spot_check"]

_DWELLS = (10.0, 30.0)
"""The other dwells per stop (s) of the emulation beside the laboratory's 60 s."""
EXPERIMENTS = 2000
"""Emulated experiments per variant of claim 7 (the emulated-experiment chapter's number)."""
READING_EXPERIMENTS = 500
"""Emulated experiments per Option 5 representative of the readings' sensitivity."""
RANKINGS_STUDY = "claim7_rankings"
"""The stored study of the :data:`EXPERIMENTS` experiments at the laboratory's 60 s dwell
(``data/results/claim7_rankings.json``, :mod:`rinslib.stored`)."""
DWELL_RANKINGS_STUDY = "claim7_dwell_rankings"
"""The stored study of the rankings at the other dwells (1000 experiments each)."""
SPOT_RUNS = 2
"""Runs per dwell and variant that a spot check recomputes live."""


def lab_setting(turntable: Turntable | None = None) -> Turntable:
    """The laboratory turntable (default :func:`rinslib.sensors.lab_turntable`)."""
    return turntable if turntable is not None else lab_turntable()


def campaign(schemes, errors="lab", turntable: Turntable | None = None, seed: int = 0,
             align_minutes: float = 15.0, hours: float = 24.0, progress=None) -> dict:
    """The emulated experiment, each scheme once: ``results``, their noise-free linear
    counterparts ``linear``, ``maxima`` (S, 2, 7) of |x| of both, the ``alignment`` of each run
    (drawn east gyro and east/north accelerometer biases, the error and its 1σ, what the
    unobservable biases alone leave; SI) and the ``seed``.
    """
    from ..alignment import predicted_error

    tt = lab_setting(turntable)
    res = run_campaign(schemes, errors, align_minutes, hours, seed, tt, progress=progress)
    lin = [linear_counterpart(r)[0] for r in res]
    maxima = []
    for r, x in zip(res, lin):
        sim = np.abs(r.navigation.outputs[0]).max(axis=0)
        maxima.append([sim, np.abs(x).max(axis=0)])
    align = []
    for s, r in zip(schemes, res):
        e, al = r.run_errors[0], r.alignments[0]
        align.append({"gyro_bias_e": float(e.gyro_bias[0]), "accel_bias_e": float(e.accel_bias[0]),
                      "accel_bias_n": float(e.accel_bias[1]),
                      "error": np.asarray(al.attitude_error, float),
                      "sigma_yaw": float(al.sigma[2]),
                      "predicted": np.asarray(predicted_error(
                          s, e, turntable=r.navigation.config.turntable), float)})
    return {"results": res, "linear": lin, "maxima": np.array(maxima), "alignment": align,
            "seed": seed}


def setting_statistics(schemes, errors="lab", turntable: Turntable | None = None,
                       align_minutes: float = 15.0, hours: float = 24.0) -> np.ndarray:
    """What the laboratory setting changes against Section 6 (exact, linear model): (S, 2, 7).

    ``Section 6``: the IMU's errors fixed at their values, zero initial errors, white noise.
    ``laboratory``: turn-on biases drawn per run and the alignment, whose error is the initial
    attitude. Both: the maximum over the run of the exact RMS (the bias instability, not in the
    closed form, left out of both).
    """
    model = ErrorModel()
    tt = lab_setting(turntable)
    out = []
    for s in schemes:
        resp = unit_responses(s, tt, hours, model)
        row = []
        for minutes, spread in ((None, np.zeros(N_TERMS)), (align_minutes, None)):
            st = run_statistics(resp, run_model(errors, s, minutes, tt, model, spread))
            row.append(np.sqrt(st["mean"] ** 2 + st["var"]).max(axis=0))
        out.append(row)
    return np.array(out)


def setting_ratios(stats: np.ndarray) -> dict:
    """``spread`` (2, 7): largest / smallest over the schemes per setting and indicator;
    ``lab_over_section6`` (2, 7): the least and largest laboratory / Section 6 ratio.
    """
    st = np.asarray(stats, float)
    ratio = st[:, 1] / st[:, 0]
    return {"spread": st.max(axis=0) / st.min(axis=0),
            "lab_over_section6": np.stack([ratio.min(axis=0), ratio.max(axis=0)])}


def _dwell_turntable(base: Turntable, dwell: float) -> Turntable:
    return base if dwell == base.dwell else base.with_dwell(dwell)


def _dwells(dwells) -> list:
    """``dwells`` as a list of distinct dwells per stop (s), checked: a non-empty sequence of
    numbers >= 0 (``ValueError`` naming ``dwells`` otherwise)."""
    if isinstance(dwells, (str, bytes)) or not hasattr(dwells, "__iter__"):
        raise InputError("dwells", f"must be a sequence of dwells per stop (s), got {dwells!r}")
    out = [nonnegative_number(d, "dwells (dwell per stop, s)") for d in dwells]
    if not out:
        raise InputError("dwells", "must hold at least one dwell per stop (s), got an empty "
                                   "sequence")
    if len(set(out)) != len(out):
        raise InputError("dwells", f"must be distinct (one ranking per dwell), got {dwells!r}")
    return out


def claim7_rankings(experiments: int = 2000, seed: int = 0, dwells=(60.0,), errors="lab",
                    turntable: Turntable | None = None, progress=None, executor=None) -> dict:
    """The one-run-per-scheme rankings at each dwell: dwell (s) ->
    :class:`rinslib.experiment.Rankings` of ``experiments`` experiments, variants ``reconstructed``
    (the catalogue's Options 1-5) and ``null`` (Option 1 five times); the runs spread over
    ``executor`` (default a thread pool; the same numbers whatever the executor). ``dwells``
    is a non-empty sequence of distinct dwells per stop (s), checked before any run.
    """
    experiments = positive_integer(experiments, "experiments")
    dwells = _dwells(dwells)
    base = lab_setting(turntable)
    per = 2 * 5 * experiments
    out = {}
    for i, d in enumerate(dwells):
        step = None if progress is None else (lambda done, total, i=i: progress(
            i * per + done, per * len(dwells)))
        out[d] = rankings(errors, experiments, seed, turntable=_dwell_turntable(base, d),
                          progress=step, executor=executor)
    return out


def rankings_record(experiments: int = 2000, seed: int = 0, dwells=(60.0,), errors: str = "lab",
                    executor=None) -> dict:
    """The stored form of :func:`claim7_rankings` (laboratory turntable): ``experiments``,
    ``seed``, ``errors`` and per dwell (key ``repr`` of the dwell in s) the ``schemes`` and
    the ``maxima`` (E, 5, 7) SI of each variant and the run ``settings``; the probabilities are
    derived from the maxima when read (:func:`rankings_from_record`).
    """
    ranked = claim7_rankings(experiments, seed, dwells, errors, executor=executor)
    return {"experiments": int(experiments), "seed": int(seed), "errors": errors,
            "dwells": {repr(float(d)): {"schemes": {v: list(n) for v, n in r.schemes.items()},
                                        "maxima": dict(r.maxima), "settings": dict(r.settings)}
                       for d, r in ranked.items()}}


def rankings_from_record(record: dict) -> dict:
    """dwell (s) -> :class:`rinslib.experiment.Rankings` of a :func:`rankings_record` (the
    probabilities ranked from the stored maxima, as :func:`rinslib.experiment.rankings` does).
    """
    out = {}
    for key, rec in record["dwells"].items():
        maxima = {v: np.asarray(m, float) for v, m in rec["maxima"].items()}
        ranked = {v: rank_maxima(m) for v, m in maxima.items()}
        out[float(key)] = Rankings(
            int(record["experiments"]), int(record["seed"]),
            {v: tuple(n) for v, n in rec["schemes"].items()},
            {v: r["lowest"] for v, r in ranked.items()},
            {v: r["joint"] for v, r in ranked.items()},
            {v: r["all7"] for v, r in ranked.items()}, maxima, dict(rec["settings"]))
    return out


@one_blas_thread  # the same bits as the stored runs (rinslib.threads)
def _spot_runs(scheme, settings: dict, turntable: Turntable, seed: int, ids: list) -> np.ndarray:
    model = ErrorModel()
    sampler = Sampler(unit_responses(scheme, turntable, settings["hours"], model),
                      run_model(settings["errors"], scheme, settings["align_minutes"],
                                turntable, model, None))
    return sampler.run(seed, ids)[0]


def rankings_spot_check(ranked: dict, runs: int = SPOT_RUNS, spot_seed: int = 0,
                        turntable: Turntable | None = None) -> dict:
    """Recompute a seeded sample of the runs behind ``ranked`` (dwell -> Rankings, e.g. the
    stored ones) live and compare their 24 h maxima with the given ones.

    Per dwell and variant, ``runs`` run ids ``(experiment, slot)`` are drawn uniformly
    (``numpy`` generator seeded by ``spot_seed``) and run again through
    :meth:`rinslib.experiment.Sampler.run` with the rankings' seed, sensor preset, alignment
    and duration on the laboratory turntable at that dwell. Returns
    :func:`rinslib.store.compare` of their maxima, with ``runs`` (the
    ``(dwell, variant, experiment, slot)`` checked).
    """
    from ..catalogue import get_scheme

    base = lab_setting(turntable)
    rng = np.random.default_rng(spot_seed)
    checked, pairs = [], []
    for d in sorted(ranked):
        r = ranked[d]
        tt = _dwell_turntable(base, float(d))
        by_scheme = {}
        for v in sorted(r.maxima):
            for _ in range(runs):
                e, j = int(rng.integers(r.experiments)), int(rng.integers(5))
                by_scheme.setdefault(r.schemes[v][j], []).append((v, e, j))
        for name, picks in by_scheme.items():
            got = _spot_runs(get_scheme(name), r.settings, tt, r.seed,
                             [(e, j) for _, e, j in picks])
            for (v, e, j), x in zip(picks, got):
                pairs.append((r.maxima[v][e, j], x))
                checked.append((float(d), v, e, j))
    return compare(pairs, f"{len(checked)} seed-drawn runs (experiment, slot)", runs=checked)


def reading_rankings(experiments: int = READING_EXPERIMENTS, seed: int = 0, errors="lab",
                     turntable: Turntable | None = None) -> dict:
    """The chance that each Option 5 reading's representative, in Option 5's place, is lowest in
    all claim indicators (the others' runs shared as in :func:`claim7_rankings`).
    """
    from ..catalogue import get_scheme
    from ..design.families import families

    experiments = positive_integer(experiments, "experiments")
    seed = nonnegative_integer(seed, "seed")
    axis = get_scheme("option5").inner_axis
    fams = [f for f in families(5, sample=1) if f.inner_axis == axis]
    c = candidate_rankings([f.representative for f in fams], errors, experiments=experiments,
                           seed=seed, turntable=lab_setting(turntable))
    return {"readings": [f.reading for f in fams], "joint": [float(x) for x in c["joint"]],
            "experiments": int(experiments)}


def most_often_lowest(r, variant: str = "reconstructed") -> list:
    """Per claim indicator: the option most often lowest (ties to the lowest option), its chance
    ``p`` and Option 5's ``p5``.
    """
    out = []
    for name in CLAIM_INDICATORS:
        p = r.lowest[variant][INDICATOR_NAMES.index(name)]
        j = int(argmax(p))
        out.append({"indicator": name, "option": j + 1, "p": float(p[j]), "p5": float(p[4])})
    return out


def most_often_joint(r, variant: str = "reconstructed") -> int:
    """The option (0-based) most often lowest in all four claim indicators (ties: lowest)."""
    return int(argmax(r.joint[variant]))


def claim_indicators() -> tuple:
    """The four indicators in which the paper's Section 7 finds Option 5 lowest."""
    return tuple(CLAIM_INDICATORS)
