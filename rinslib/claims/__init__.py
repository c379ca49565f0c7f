"""The paper's claims as objects: one :class:`Claim` per sub-claim, and the verdict logic.

Each claim holds the paper's words with their section (quoted from
``data/paper_facts.json`` only), whether the paper states it or the book extends it, its
scope, and its test with the verdict rule. The test reads the evidence of
:class:`rinslib.studies.scorecard.Evidence` and returns a :class:`Verdict` in the words of
:data:`VOCABULARY`: ties are ties, schemes are compared in their own frames, what the
reconstructions were built to have holds by construction, extensions stay out of the
paper's verdict, counts are over the readings and axis assignments the project adopted
(with the whole family as the sensitivity), and every simulation verdict is judged first
at the paper's setting (:data:`PAPER_SETTING`). The scorecard (:func:`rinslib.studies.
scorecard.scorecard`), the chapters' verdict cells and the introduction's findings iterate
:data:`CLAIMS`; adding a claim is one entry in the module of its kind plus its test.
"""
from __future__ import annotations

from .claim import (CHAPTERS, CLAIM_TITLES, PAPER_SETTING, SCORECARD_CHAPTER, CLAIM_STATUSES, Claim,
                    quote)
from .answer import answer_figure_data, answer_sentences, finding_sentences
from .experiment import CLAIMS_7, null_comparison
from .properties import CLAIMS_1_3
from .residuals import CLAIMS_4_5
from .simulation import CLAIMS_6
from .verdicts import SHARE_KINDS, VOCABULARY, Verdict, own_frame, verdict_ok, wilson

CLAIMS = CLAIMS_1_3 + CLAIMS_4_5 + CLAIMS_6 + CLAIMS_7
"""Every sub-claim, in order."""


def claim(claim_id: str) -> Claim:
    """The claim object of a sub-claim.

    Parameters
    ----------
    claim_id : str
        ``"4b"``.

    Returns
    -------
    Claim
        The entry of :data:`CLAIMS`.
    """
    for c in CLAIMS:
        if c.id == claim_id:
            return c
    raise KeyError(f"no claim {claim_id!r}; known: {', '.join(c.id for c in CLAIMS)}")


__all__ = ["Claim", "CLAIMS", "claim", "quote", "Verdict", "VOCABULARY", "SHARE_KINDS", "verdict_ok",
           "wilson", "own_frame", "null_comparison", "answer_sentences", "finding_sentences",
           "answer_figure_data", "PAPER_SETTING", "CLAIM_STATUSES", "CHAPTERS",
           "CLAIM_TITLES", "SCORECARD_CHAPTER"]
