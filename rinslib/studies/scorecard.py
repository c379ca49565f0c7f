"""The claims scorecard: every claim object of :mod:`rinslib.claims` evaluated on its evidence.

:class:`Evidence` computes, once and lazily, what the claims' tests read: the census of the
families (:class:`rinslib.studies.members.MemberCensus`), the simulation at the paper's setting
(:func:`rinslib.studies.envelope.paper_setting`), the stored envelope, and the emulated
experiments with their null hypothesis (:func:`rinslib.studies.experiment.claim7_rankings`).
:func:`scorecard` runs each claim's test and returns one row per sub-claim; it is cached
for the process (:func:`clear_scorecard_cache`).
"""
from __future__ import annotations

import json
from functools import cached_property

from ..catalogue import data_dir
from ..validation import nonnegative_integer, positive_integer
from .members import SAMPLE, SEED, MemberCensus
from .experiment import EXPERIMENTS

__all__ = ["Evidence", "scorecard", "stored_scorecard", "clear_scorecard_cache", "KEYS",
           "STAGES"]

KEYS = ("claim", "section", "status", "paper", "statement", "verdict", "holds_in", "of",
        "count", "interval", "over", "evidence", "sensitivity", "chapter")
"""The keys of every row (plus ``share``: the count as a fraction, or the probability)."""

STAGES = ("claims 1-3: scheme properties", "claims 4-5: residuals and velocity errors",
          "claim 6: the paper's setting", "claim 7: emulated experiments")
"""The stages of :func:`scorecard` (for a progress display)."""


class Evidence:
    """What the claims' tests read, computed on first use.

    Parameters
    ----------
    sample : int or None
        Members per option drawn for the velocity numbers (seeded); None: every member.
    seed : int
        Seed of the samples and of the emulated experiments.
    experiments : int
        Emulated one-run-per-scheme experiments per variant (claim 7).
    """

    lab_dwell = 60.0
    """The dwell per stop (s) of the laboratory's setting."""

    def __init__(self, sample: int | None = SAMPLE, seed: int = SEED,
                 experiments: int = EXPERIMENTS):
        self.sample = sample
        self.seed = seed
        self.experiments = experiments

    @cached_property
    def facts(self) -> dict:
        """``data/paper_facts.json``."""
        return json.loads((data_dir() / "paper_facts.json").read_text(encoding="utf-8"))

    @cached_property
    def census(self) -> MemberCensus:
        """The census of the families."""
        return MemberCensus(self.sample, self.seed)

    @cached_property
    def setting(self):
        """The simulation at the paper's setting, every start stop."""
        from .envelope import paper_setting

        return paper_setting()

    @cached_property
    def stored(self):
        """The stored envelope (or None)."""
        from .envelope import stored_envelope

        return stored_envelope()

    @cached_property
    def rankings(self):
        """The rankings at the laboratory's setting (60 s dwell), both variants."""
        from .experiment import claim7_rankings

        return claim7_rankings(self.experiments, self.seed, (self.lab_dwell,))[self.lab_dwell]

    @cached_property
    def reading_rankings(self) -> dict:
        """Option 5's place taken by each reading's representative."""
        from .experiment import READING_EXPERIMENTS, reading_rankings

        return reading_rankings(min(self.experiments, READING_EXPERIMENTS), self.seed)


def _row(claim, verdict) -> dict:
    return {"claim": claim.id, "section": claim.section, "status": claim.status,
            "paper": claim.paper, "statement": claim.statement, "short": claim.short,
            "verdict": verdict.words,
            "holds_in": verdict.holds_in, "of": verdict.of, "count": verdict.count,
            "interval": None if verdict.interval is None else list(verdict.interval),
            "over": verdict.over, "evidence": verdict.evidence,
            "sensitivity": verdict.sensitivity, "chapter": claim.chapter,
            "share": verdict.share, "kind": verdict.kind,
            "in_paper_verdict": claim.in_paper_verdict, "data": verdict.data}


_CACHE: dict = {}


def scorecard(sample: int | None = SAMPLE, seed: int = SEED, experiments: int = EXPERIMENTS,
              progress=None, claims=None, evidence: Evidence | None = None) -> list[dict]:
    """The claims scorecard: one row per claim object.

    Parameters
    ----------
    sample : int or None
        Members per option drawn for the velocity numbers (seeded, >= 1); ``None``: every
        member (minutes).
    seed : int
        Seed (>= 0) of the samples and of the emulated experiments.
    experiments : int
        Emulated one-run-per-scheme experiments per variant (claim 7, >= 1).
    progress : callable, optional
        ``progress(done, total)`` in stages (:data:`STAGES`), before each stage and at the
        end (not called when the rows come from the process cache).
    claims : sequence of rinslib.claims.Claim, optional
        Default :data:`rinslib.claims.CLAIMS`.
    evidence : Evidence, optional
        Evidence already computed (e.g. a chapter's own rankings set on it); then the rows
        are not cached and ``sample``, ``seed`` and ``experiments`` are the evidence's.

    Returns
    -------
    list of dict
        One row per sub-claim, the keys of :data:`KEYS` and ``share``, ``kind`` (of the
        verdict), ``in_paper_verdict`` and ``data`` (the verdict's structured numbers).
        Copies: changing them does not change the cache.

    Raises
    ------
    ValueError
        For a ``sample`` < 1, a negative ``seed`` or ``experiments`` < 1.
    """
    from ..claims import CLAIMS

    if sample is not None:
        sample = positive_integer(sample, "sample")
    seed = nonnegative_integer(seed, "seed")
    experiments = positive_integer(experiments, "experiments")
    claims = tuple(CLAIMS if claims is None else claims)
    key = (sample, seed, experiments, tuple(c.id for c in claims))
    if evidence is not None or key not in _CACHE:
        ev = evidence if evidence is not None else Evidence(sample, seed, experiments)
        stage_of = {1: 0, 2: 0, 3: 0, 4: 1, 5: 1, 6: 2, 7: 3}
        rows, done = [], -1
        for c in claims:
            k = stage_of[c.number]
            if progress is not None and k != done:
                progress(k, len(STAGES))
                done = k
            rows.append(_row(c, c.test(ev)))
        if progress is not None:
            progress(len(STAGES), len(STAGES))
        if evidence is not None:
            return rows
        _CACHE[key] = tuple(rows)
    return [dict(r) for r in _CACHE[key]]


def stored_scorecard(progress=None) -> tuple:
    """The default scorecard: the stored one when current, otherwise computed here.

    Parameters
    ----------
    progress : callable, optional
        As :func:`scorecard`, when it is computed.

    Returns
    -------
    tuple
        ``(rows, source)``: the rows of :func:`scorecard` with its defaults and
        ``"stored"`` (``data/results/scorecard.json``, :mod:`rinslib.store`, current for
        the code, the catalogue and its inputs) or ``"computed"``.
    """
    from ..store import StaleResultError, load

    try:
        return list(load("scorecard")), "stored"
    except (StaleResultError, FileNotFoundError, KeyError):
        return scorecard(progress=progress), "computed"


def clear_scorecard_cache() -> None:
    """Forget the scorecard and the studies it read in this process."""
    from .envelope import clear_envelope_cache

    _CACHE.clear()
    clear_envelope_cache()
