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
from ..experiment import (CLAIM_INDICATORS, candidate_rankings, linear_counterpart, rankings,
                          run_campaign, run_model, run_statistics)
from ..sensors import lab_turntable
from ..terms import N_TERMS
from ..ties import argmax
from ..turntable import Turntable
from ..units import INDICATOR_NAMES

__all__ = ["campaign", "setting_statistics", "setting_ratios", "claim7_rankings",
           "reading_rankings", "most_often_lowest", "most_often_joint", "claim_indicators",
           "lab_setting", "EXPERIMENTS", "READING_EXPERIMENTS"]

_DWELLS = (10.0, 30.0)
"""The other dwells per stop (s) of the emulation beside the laboratory's 60 s."""
EXPERIMENTS = 2000
"""Emulated experiments per variant of claim 7 (the emulated-experiment chapter's number)."""
READING_EXPERIMENTS = 500
"""Emulated experiments per Option 5 representative of the readings' sensitivity."""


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


def claim7_rankings(experiments: int = 2000, seed: int = 0, dwells=(60.0,), errors="lab",
                    turntable: Turntable | None = None, progress=None) -> dict:
    """The one-run-per-scheme rankings at each dwell: dwell (s) ->
    :class:`rinslib.experiment.Rankings` of ``experiments`` experiments, variants ``reconstructed``
    (the catalogue's Options 1-5) and ``null`` (Option 1 five times).
    """
    base = lab_setting(turntable)
    dwells = [float(d) for d in dwells]
    per = 2 * 5 * int(experiments)
    out = {}
    for i, d in enumerate(dwells):
        tt = base if d == base.dwell else base.with_dwell(d)
        step = None if progress is None else (lambda done, total, i=i: progress(
            i * per + done, per * len(dwells)))
        out[d] = rankings(errors, experiments, seed, turntable=tt, progress=step)
    return out


def reading_rankings(experiments: int = READING_EXPERIMENTS, seed: int = 0, errors="lab",
                     turntable: Turntable | None = None) -> dict:
    """The chance that each Option 5 reading's representative, in Option 5's place, is lowest in
    all claim indicators (the others' runs shared as in :func:`claim7_rankings`).
    """
    from ..catalogue import get_scheme
    from ..design.families import families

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
