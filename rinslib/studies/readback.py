"""The stored studies of the emulated-experiment and navigation-design chapters read back.

Each reader returns the stored result (:func:`rinslib.store.load_study`, arrays bit for bit)
in the form of the live study, with its ``source``: ``"stored"``. An absent or stale stored
file raises :class:`rinslib.store.StaleResultError` naming the study and
``make results ONLY=<name>``; only ``compute_if_stale=True`` computes it here instead (with
the study's registered producer and parameters; ``source`` then ``"computed"``), which no
chapter asks for. A record of other schemes or cycles than the reader's is refused
(:func:`rinslib.store.same_inputs`). The producers live in
:mod:`rinslib.studies.experiment` and :mod:`rinslib.studies.navigation_design`; each chapter
shows a live spot check beside what it reads (the ``*_spot_check`` functions of the
producers' modules).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..store import load_study, same_inputs
from . import experiment
from . import navigation_design as design

__all__ = ["StoredRankings", "stored_rankings", "stored_spaces", "stored_indicators",
           "stored_sweep"]


@dataclass(frozen=True)
class StoredRankings:
    """Rankings read from the store: ``rankings`` (dwell s -> Rankings), ``source``
    (``"stored"``, or ``"computed"`` when computed here on request), ``study``."""

    rankings: dict
    source: str
    study: str


def stored_rankings(study: str = experiment.RANKINGS_STUDY, progress=None,
                    compute_if_stale: bool = False) -> StoredRankings:
    """The stored rankings of ``study`` (:data:`rinslib.studies.experiment.RANKINGS_STUDY` or
    ``DWELL_RANKINGS_STUDY``): :func:`rinslib.store.load_study` (``compute_if_stale``: as
    there) ranked by :func:`rinslib.studies.experiment.rankings_from_record`. ``progress`` is
    accepted for the chapter's progress bar and never called: reading takes no time, and the
    registered producer reports no progress.
    """
    rec, source = load_study(study, compute_if_stale=compute_if_stale)
    return StoredRankings(experiment.rankings_from_record(rec), source, study)


def stored_spaces(progress=None, compute_if_stale: bool = False) -> tuple:
    """``(spaces, source)``: :func:`rinslib.studies.navigation_design.run_spaces` as stored
    (study :data:`rinslib.studies.navigation_design.SPACES_STUDY`; ``compute_if_stale`` and
    ``progress`` as for :func:`stored_rankings`)."""
    rec, source = load_study(design.SPACES_STUDY, compute_if_stale=compute_if_stale)
    return rec["spaces"], source


def stored_indicators(schemes, progress=None, compute_if_stale: bool = False) -> tuple:
    """``(dwell, cycle, source)``: :func:`rinslib.studies.navigation_design.indicators` of
    ``schemes`` at the two timings of ``INDICATOR_SETTINGS`` as stored (study
    :data:`rinslib.studies.navigation_design.INDICATORS_STUDY`; ValueError unless it holds
    exactly these schemes; ``compute_if_stale`` and ``progress`` as for
    :func:`stored_rankings`).
    """
    schemes = list(schemes)
    rec, source = load_study(design.INDICATORS_STUDY, compute_if_stale=compute_if_stale)
    same_inputs(design.INDICATORS_STUDY, rec["names"], [s.name for s in schemes], "schemes")
    out = []
    for mode, value, presets in design.INDICATOR_SETTINGS:
        r = rec[mode]
        raw = {p: r["presets"][p] for p in presets}
        raw["schemes"] = schemes
        raw["setting"] = (mode, value)
        out.append(raw)
    return (*out, source)


def stored_sweep(schemes, cycles, compute_if_stale: bool = False) -> tuple:
    """``(sweep, source)``: :func:`rinslib.studies.navigation_design.timing_sweep` of ``schemes``
    over ``cycles`` (s) as stored (study :data:`rinslib.studies.navigation_design.SWEEP_STUDY`;
    NaN restored where no timing exists; ValueError unless it holds exactly these schemes and
    cycles; ``compute_if_stale`` as for :func:`stored_rankings`)."""
    schemes, cycles = list(schemes), np.asarray(cycles, float)
    rec, source = load_study(design.SWEEP_STUDY, compute_if_stale=compute_if_stale)
    same_inputs(design.SWEEP_STUDY, [rec["names"], rec["cycles"]],
                [[s.name for s in schemes], cycles], "schemes or cycles")
    out = {"cycles": rec["cycles"]}
    for s in schemes:
        d = rec[s.name]
        valid = np.asarray(d["valid"], bool)
        out[s.name] = {k: np.where(valid, d[k], np.nan) for k in ("periodic", "mean", "b_lat")}
    out["schuler_period"] = rec["schuler_period"]
    return out, source
