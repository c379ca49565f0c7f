"""The stored studies of the emulated-experiment and navigation-design chapters read back.

Each reader returns the stored result (:func:`rinslib.store.load`, arrays bit for bit) in the
form of the live study, with its ``source``: ``"stored"``, or ``"computed"`` when the stored
file is absent or stale (then computed here with the study's parameters). The producers live
in :mod:`rinslib.studies.experiment` and :mod:`rinslib.studies.navigation_design`; the
readers are kept apart from them so that a producer's digest does not cover the store's own
code and registry. Each chapter shows a live spot check beside what it reads (the
``*_spot_check`` functions of the producers' modules).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..store import DEFAULT, StaleResultError, load
from . import experiment
from . import navigation_design as design

__all__ = ["StoredRankings", "stored_rankings", "stored_spaces", "stored_indicators",
           "stored_sweep"]

_MISSING = (StaleResultError, FileNotFoundError, KeyError)


@dataclass(frozen=True)
class StoredRankings:
    """Rankings read from the store: ``rankings`` (dwell s -> Rankings), ``source``
    (``"stored"``, or ``"computed"`` when the stored file is absent or stale), ``study``."""

    rankings: dict
    source: str
    study: str


def stored_rankings(study: str = experiment.RANKINGS_STUDY, progress=None) -> StoredRankings:
    """The stored rankings of ``study`` (:data:`rinslib.studies.experiment.RANKINGS_STUDY` or
    ``DWELL_RANKINGS_STUDY``) when current for the code and the catalogue, else computed here
    with the study's parameters (``progress(done, total)`` in runs).
    """
    try:
        return StoredRankings(experiment.rankings_from_record(load(study)), "stored", study)
    except _MISSING:
        p = DEFAULT.study(study).params
        return StoredRankings(experiment.claim7_rankings(p["experiments"], p["seed"],
                                                          p["dwells"], p["errors"],
                                                          progress=progress),
                              "computed", study)


def stored_spaces(progress=None) -> tuple:
    """``(spaces, source)``: :func:`rinslib.studies.navigationdesign.run_spaces` read from the
    store (``"stored"``) when current for the code and the catalogue, else computed here
    (``"computed"``; ``progress(label)`` per space)."""
    try:
        return load(design.SPACES_STUDY)["spaces"], "stored"
    except _MISSING:
        return design.run_spaces(progress=progress), "computed"


def stored_indicators(schemes, progress=None) -> tuple:
    """``(dwell, cycle, source)``: :func:`rinslib.studies.navigationdesign.indicators` of
    ``schemes`` at the two timings of ``INDICATOR_SETTINGS``, read from the store
    (``"stored"``) when current and of the same schemes, else computed here (``"computed"``;
    ``progress(name)`` per scheme).
    """
    schemes = list(schemes)
    try:
        rec = load(design.INDICATORS_STUDY)
        if rec["names"] != [s.name for s in schemes]:
            raise KeyError("names")
    except _MISSING:
        return (*(design.indicators(schemes, m, v, presets=p, progress=progress)
                  for m, v, p in design.INDICATOR_SETTINGS), "computed")
    out = []
    for mode, value, presets in design.INDICATOR_SETTINGS:
        r = rec[mode]
        raw = {p: r["presets"][p] for p in presets}
        raw["schemes"] = schemes
        raw["setting"] = (mode, value)
        out.append(raw)
    return (*out, "stored")


def stored_sweep(schemes, cycles) -> tuple:
    """``(sweep, source)``: :func:`rinslib.studies.navigationdesign.timing_sweep` of ``schemes``
    over ``cycles`` (s) read from the store (``"stored"``; NaN restored where no timing exists)
    when current and of the same schemes and cycles, else computed here (``"computed"``)."""
    schemes, cycles = list(schemes), np.asarray(cycles, float)
    try:
        rec = load(design.SWEEP_STUDY)
        if rec["names"] != [s.name for s in schemes] or not np.array_equal(rec["cycles"], cycles):
            raise KeyError("schemes")
    except _MISSING:
        return design.timing_sweep(schemes, cycles), "computed"
    out = {"cycles": rec["cycles"]}
    for s in schemes:
        d = rec[s.name]
        valid = np.asarray(d["valid"], bool)
        out[s.name] = {k: np.where(valid, d[k], np.nan) for k in ("periodic", "mean", "b_lat")}
    out["schuler_period"] = rec["schuler_period"]
    return out, "stored"
