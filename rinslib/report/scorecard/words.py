"""The words of the claims scorecard: keys, the verdict vocabulary, chapters, formats.

Shared by :mod:`rinslib.report.scorecard.claims` (the computation) and
:mod:`rinslib.report.scorecard.present` (the tables and the introduction's summary).
"""
from __future__ import annotations

import re

__all__ = ["KEYS", "VERDICT_PATTERNS", "SCORECARD_CHAPTER", "CHAPTERS", "CLAIM_TITLES",
           "SAMPLE", "SEED", "EXPERIMENTS", "STAGES", "thousands", "percent",
           "count_verdict", "make_row", "verdict_ok", "claim_number"]

KEYS = ("claim", "paper", "verdict", "holds_in", "of", "evidence", "chapter")
"""The keys of every row (plus ``share``: ``holds_in`` as a fraction, or None)."""

VERDICT_PATTERNS = (
    r"holds", r"does not hold",
    r"reproduced by [\d,]+ of [\d,]+ admissible reconstructions",
    r"not reproduced by any admissible reconstruction",
    r"untestable for the paper's own sequence",
    r"holds in [\d.]+ % of the envelope",
    r"holds in [\d.]+ % of the emulated experiments",
    r"cannot be checked: data not public",
)
"""The verdict vocabulary (full-match regular expressions)."""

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
"""Short titles of the seven claims (the introduction's summary)."""

SAMPLE = 32
"""Members per reconstruction family (seeded sample; smaller families whole)."""
SEED = 0
"""Seed of the family samples and of the emulated experiments."""
EXPERIMENTS = 500
"""Emulated experiments per variant for claim 7."""

STAGES = ("claims 1-3: scheme properties", "claims 4-5: residuals and velocity errors",
          "claim 6: the envelope", "claim 7: emulated experiments")
"""The stages of :func:`rinslib.report.scorecard.scorecard` (for a progress display)."""


def thousands(x: int) -> str:
    """An integer with thousands separators.

    Parameters
    ----------
    x : int

    Returns
    -------
    str
        ``"12,288"``.
    """
    return f"{int(x):,}"


def percent(share: float) -> str:
    """A share in percent as the verdicts write it: 0 and 100 only when exact.

    Parameters
    ----------
    share : float
        In [0, 1].

    Returns
    -------
    str
        ``"0"``, ``"100"``; one decimal (trailing ``.0`` dropped) in between, one
        significant digit below 0.1 % (``"0.03"``), two decimals above 99.9 % (at most
        ``"99.99"``).
    """
    p = 100.0 * float(share)
    if p <= 0.0 or p >= 100.0:
        return f"{min(max(p, 0.0), 100.0):.0f}"
    if p < 0.1:
        return f"{p:.1g}"
    if p > 99.9:
        return f"{min(p, 99.99):.2f}"
    return f"{p:.1f}".removesuffix(".0")


def count_verdict(n: int, m: int) -> str:
    """The verdict of a count over admissible reconstructions.

    Parameters
    ----------
    n, m : int
        Reconstructions that reproduce the statement, and all of them.

    Returns
    -------
    str
        ``"reproduced by N of M admissible reconstructions"``, or ``"not reproduced by any
        admissible reconstruction"`` for ``n == 0``.
    """
    if n == 0:
        return "not reproduced by any admissible reconstruction"
    return f"reproduced by {thousands(n)} of {thousands(m)} admissible reconstructions"


def make_row(claim, paper, verdict, holds_in, of, evidence, share=None) -> dict:
    """One scorecard row.

    Parameters
    ----------
    claim : str
        Sub-claim id (``"4b"``); its number picks the chapter (:data:`CHAPTERS`).
    paper, verdict, of, evidence : str
        The row's texts (:data:`KEYS`).
    holds_in : int, float or None
        Count (or share) in which it holds.
    share : float or None
        ``holds_in`` as a fraction of ``of``.

    Returns
    -------
    dict
        Keys :data:`KEYS` and ``share``.
    """
    number = int(re.match(r"\d+", claim).group())
    return {"claim": claim, "paper": paper, "verdict": verdict, "holds_in": holds_in,
            "of": of, "evidence": evidence, "chapter": CHAPTERS[number], "share": share}


def verdict_ok(verdict: str) -> bool:
    """Whether a verdict is in the fixed vocabulary.

    Parameters
    ----------
    verdict : str

    Returns
    -------
    bool
        True if it fully matches one of :data:`VERDICT_PATTERNS`.
    """
    return any(re.fullmatch(p, str(verdict)) for p in VERDICT_PATTERNS)

def claim_number(row) -> int:
    """The claim number of a row.

    Parameters
    ----------
    row : dict
        A scorecard row.

    Returns
    -------
    int
        1..7 (``"4b"`` -> 4).
    """
    return int(re.match(r"\d+", row["claim"]).group())
