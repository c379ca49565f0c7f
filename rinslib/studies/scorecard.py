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
    """What the claims' tests read, computed on first use: the family census (``sample`` members
    per option for the velocity numbers, None: every member), the paper's setting, the stored
    envelope and ``experiments`` emulated experiments per variant (seeded by ``seed``).
    """

    lab_dwell = 60.0
    """The dwell per stop (s) of the laboratory's setting."""

    def __init__(self, sample: int | None = SAMPLE, seed: int = SEED,
                 experiments: int = EXPERIMENTS):
        self.sample = None if sample is None else positive_integer(sample, "sample")
        self.seed = nonnegative_integer(seed, "seed")
        self.experiments = positive_integer(experiments, "experiments")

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
        """The rankings at the laboratory's setting (60 s dwell), both variants: the stored ones
        (:data:`rinslib.studies.experiment.RANKINGS_STUDY`) when ``experiments`` and ``seed``
        are theirs, else computed here. Part of a scorecard computed here (``make results``
        runs it after the rankings), so a stale stored file is computed here too, as the
        study's producer would (``compute_if_stale``); no chapter reads this: chapter 7 gives
        its own rankings and chapter 10 reads the stored scorecard."""
        from .experiment import RANKINGS_STUDY, claim7_rankings
        from .readback import stored_rankings
        from ..store import DEFAULT

        p = DEFAULT.study(RANKINGS_STUDY).params
        if (self.experiments, self.seed, [self.lab_dwell]) == (p["experiments"], p["seed"],
                                                               p["dwells"]):
            return stored_rankings(RANKINGS_STUDY,
                                   compute_if_stale=True).rankings[self.lab_dwell]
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
    """The claims scorecard: one row per claim object (default :data:`rinslib.claims.CLAIMS`).

    Rows hold the keys of :data:`KEYS` and ``share``, ``kind``, ``in_paper_verdict`` and
    ``data``; copies of a process cache (not used when ``evidence`` is given, whose ``sample``,
    ``seed`` and ``experiments`` then apply). ``progress(done, total)`` is called per stage of
    :data:`STAGES` when computed.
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


def stored_scorecard(progress=None, compute_if_stale: bool = False) -> tuple:
    """``(rows, source)``: the stored scorecard (``data/results/scorecard.json``,
    :func:`rinslib.store.load_study`: ``"stored"``; an absent or stale file raises
    :class:`rinslib.store.StaleResultError` naming ``make results ONLY=scorecard`` unless
    ``compute_if_stale``, then computed here, ``"computed"``). ``progress`` is accepted for
    the chapter's progress bar and never called: reading takes no time.
    """
    from ..store import load_study

    rows, source = load_study("scorecard", compute_if_stale=compute_if_stale)
    return list(rows), source


def clear_scorecard_cache() -> None:
    """Forget the scorecard and the studies it read in this process."""
    from .envelope import clear_envelope_cache

    _CACHE.clear()
    clear_envelope_cache()
