"""The :class:`Claim` object: the paper's words, their status and scope, the test and its rule."""
from __future__ import annotations

import json
import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

from ..catalogue import data_dir

__all__ = ["Claim", "quote", "CLAIM_STATUSES", "CHAPTERS", "CLAIM_TITLES", "PAPER_SETTING",
           "SCORECARD_CHAPTER"]

CLAIM_STATUSES = {"stated": "the paper states it", "extension": "the book extends it"}
"""Whether the paper states a sub-claim or the book extends it (kept out of the paper's
verdict)."""

SCORECARD_CHAPTER = "notebooks/10_claims_scorecard"
"""The book chapter of the scorecard (doc name)."""
CHAPTERS = {1: "notebooks/01_rotation_schemes", 2: "notebooks/01_rotation_schemes",
            3: "notebooks/01_rotation_schemes", 4: "notebooks/02_attitude_residuals",
            5: "notebooks/03_velocity_errors", 6: "notebooks/08_robust_verdicts",
            7: "notebooks/07_emulated_experiment"}
"""The chapter (book doc name) that holds the evidence of each claim."""
CLAIM_TITLES = {1: "Cumulative rotation angle", 2: "Compensation every 16 positions",
                3: "Odd-symmetric relations", 4: "Attitude residuals",
                5: "Velocity errors", 6: "Simulation (Table 6)", 7: "Experiment (Table 7)"}
"""Short titles of the seven claims."""

PAPER_SETTING = {"start": 1, "dwell_s": 60.0, "preset": "default", "hours": 24.0,
                 "cases": ("b", "a")}
"""The paper's setting of every simulation verdict: navigation from stop 1, 60 s dwell,
the default sensors, 24 h, case b and case a with the given signs (the dwell, the sensor
values other than the 50 µg accelerometer bias and the turntable are assumed: the paper's
were lost)."""


@lru_cache(maxsize=1)
def _quotes() -> dict:
    facts = json.loads((data_dir() / "paper_facts.json").read_text(encoding="utf-8"))
    return {k: v for k, v in facts["quotes"].items() if not k.startswith("_")}


def quote(key: str) -> dict:
    """One of the paper's sentences from ``data/paper_facts.json`` (``quotes``).

    Parameters
    ----------
    key : str
        The quote's key.

    Returns
    -------
    dict
        ``section`` and ``text`` (verbatim; ``[lost]`` marks a number the copy lost).
    """
    q = _quotes()
    if key not in q:
        raise KeyError(f"no quote {key!r} in data/paper_facts.json; known: {', '.join(q)}")
    return dict(q[key])


@dataclass(frozen=True)
class Claim:
    """One sub-claim of the paper: its words, status and scope, the test and its rule.

    Parameters
    ----------
    id : str
        ``"4b"``: the claim number (1-7) and a letter.
    statement : str
        The statement tested, as formalised (short).
    status : {"stated", "extension"}
        Whether the paper states it or the book extends it (:data:`CLAIM_STATUSES`).
    quotes : tuple of str
        Keys of the paper's sentences behind it (:func:`quote`); empty for an extension
        whose words are the book's.
    scope : str
        What it is judged over (schemes, readings, frames, settings).
    rule : str
        The verdict rule: which outcome gives which words of the vocabulary.
    test : callable
        ``test(evidence) -> rinslib.claims.Verdict`` (the evidence of
        :class:`rinslib.studies.scorecard.Evidence`).
    short : str
        A plain noun phrase for the introduction's one sentence per claim (defined words
        only, no code).
    """

    id: str
    statement: str
    status: str
    quotes: tuple
    scope: str
    rule: str
    test: Callable
    short: str = ""

    def __post_init__(self):
        if not self.short:
            raise ValueError(f"claim {self.id}: a short plain phrase is needed")
        if not re.fullmatch(r"[1-7][a-z]", self.id):
            raise ValueError(f"claim id must be a claim number and a letter, got {self.id!r}")
        if self.status not in CLAIM_STATUSES:
            raise ValueError(f"status must be one of {', '.join(CLAIM_STATUSES)}, got {self.status!r}")
        if self.status == "stated" and not self.quotes:
            raise ValueError(f"claim {self.id}: a stated claim quotes the paper")
        for k in self.quotes:
            quote(k)

    @property
    def number(self) -> int:
        """The claim number.

        Returns
        -------
        int
            1-7.
        """
        return int(self.id[0])

    @property
    def chapter(self) -> str:
        """The chapter that holds the evidence.

        Returns
        -------
        str
            Book doc name (:data:`CHAPTERS`).
        """
        return CHAPTERS[self.number]

    @property
    def section(self) -> str:
        """The paper's sections of its words.

        Returns
        -------
        str
            ``"4.1, 4.4"``; ``"—"`` for an extension.
        """
        secs = []
        for k in self.quotes:
            s = quote(k)["section"]
            if s not in secs:
                secs.append(s)
        return ", ".join(secs) if secs else "—"

    @property
    def paper(self) -> str:
        """The paper's words.

        Returns
        -------
        str
            Its sentences joined, or the extension's own statement.
        """
        if not self.quotes:
            return self.statement
        return " ".join(quote(k)["text"] for k in self.quotes)

    @property
    def in_paper_verdict(self) -> bool:
        """Whether the verdict counts for the paper's claim.

        Returns
        -------
        bool
            False for an extension.
        """
        return self.status == "stated"
