"""The verdict vocabulary and its logic: ties, frames, construction, counts and intervals.

A verdict is a logical statement about what was compared and over what. Its words come
from :data:`VOCABULARY` only; :class:`Verdict` carries them with the count behind them,
whether the count is a census or a seeded sample (with a Wilson interval for a sample),
and one line each of what was compared and of the numbers.

Rules
-----
* **Ties.** Two values within ``TIE_RTOL`` (:mod:`rinslib.ties`) of each other are equal.
  A comparison "A smaller than B" between tied values is a tie, never a failure: an axis
  that is tied in every combination counted is left out of the comparison and named; if
  every axis is tied, the verdict is "equal in every admissible sequence". A value equal in
  every admissible sequence holds for the paper's own sequence too, as far as it meets the
  properties the paper states (the reconstructions are every sequence that does).
* **Frames.** Schemes are compared in their own frames: with the inner axis along base x,
  the axes x and y (and the east and north velocities) are relabelled to those of the
  inner axis along y (:func:`own_frame`), so that an axis means the same turntable axis
  for every scheme.
* **Construction.** What every reconstruction's constraint set imposes is "holds by
  construction"; what it excludes is "excluded by construction": neither says anything
  about the paper's own sequence that the paper did not already state.
* **Extensions.** A statement the book adds (:attr:`rinslib.claims.Claim.status`
  ``"extension"``) gets a verdict like any other but is kept out of the paper's verdict.
* **Counts.** ``"reproduced by N of M admissible reconstructions"`` counts combinations
  (one member per option compared) of the adopted families; a combination reproduces a
  "smaller" statement when it is smaller beyond the tolerance on every axis compared.
  For a seeded sample the interval is Wilson's score interval (95 %) with the effective
  sample size ``n_min``, the fewest members sampled of any option compared: the variance
  of a count over every combination of independently sampled members is at most
  ``p (1 - p) / n_min`` (Hoeffding's decomposition), so the interval is conservative.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from ..ties import TIE_ATOL, TIE_RTOL, tied

__all__ = ["VOCABULARY", "SHARE_KINDS", "Verdict", "verdict_ok", "verdict_kind", "wilson", "own_frame",
           "count_words", "tied_everywhere", "compare_axes", "count_smaller",
           "count_equal", "null_test", "Z95", "NULL_LEVEL"]

Z95 = 1.959963984540054
"""The two-sided 95 % normal quantile of the intervals."""
NULL_LEVEL = 0.05
"""Significance level of the test against the null hypothesis (two-sided)."""

VOCABULARY = {
    "holds": ("own", r"holds"),
    "does not hold": ("own", r"does not hold"),
    "holds by construction": ("construction", r"holds by construction"),
    "excluded by construction": ("construction", r"excluded by construction"),
    "equal in every admissible sequence": ("tie", r"equal in every admissible sequence"),
    "reproduced by every admissible reconstruction":
        ("count", r"reproduced by every admissible reconstruction"),
    "reproduced by N of M admissible reconstructions":
        ("count", r"reproduced by [\d,]+ of [\d,]+ admissible reconstructions"),
    "not reproduced by any admissible reconstruction":
        ("count", r"not reproduced by any admissible reconstruction"),
    "holds at the paper's setting": ("setting", r"holds at the paper's setting"),
    "does not hold at the paper's setting": ("setting", r"does not hold at the paper's setting"),
    "holds at the paper's setting in case X only":
        ("setting", r"holds at the paper's setting in case [ab] only"),
    "holds in X % of the emulated experiments, as often as under the null hypothesis":
        ("null", r"holds in [\d.]+ % of the emulated experiments, (as often as|more often "
                 r"than|less often than) under the null hypothesis"),
    "cannot be checked: data not public": ("untestable", r"cannot be checked: data not public"),
}
"""The verdict words: template -> (kind, full-match regular expression). Kinds: ``own`` (a
test of the recovered sequence), ``construction``, ``tie``, ``count`` (over admissible
reconstructions), ``setting`` (the simulation at the paper's setting), ``null`` (the
emulated experiments against the null hypothesis), ``untestable``."""


SHARE_KINDS = ("count", "null")
"""The verdict kinds whose share is a proportion over a stated set (the admissible
reconstructions, the emulated experiments); for the others (a tie, what holds by
construction, a verdict at the paper's setting) a share would be no probability."""


def verdict_kind(words: str) -> str | None:
    """The kind of a verdict (:data:`VOCABULARY`), or None for words outside it."""
    for kind, pattern in VOCABULARY.values():
        if re.fullmatch(pattern, str(words)):
            return kind
    return None


def verdict_ok(words: str) -> bool:
    """Whether a verdict is in the fixed vocabulary.

    Parameters
    ----------
    words : str
        A verdict.

    Returns
    -------
    bool
        True if it fully matches one of :data:`VOCABULARY`.
    """
    return verdict_kind(words) is not None


@dataclass(frozen=True)
class Verdict:
    """The verdict of one sub-claim and what it rests on.

    Parameters
    ----------
    words : str
        The verdict, in the words of :data:`VOCABULARY`.
    over : str
        What was compared, over what (one line).
    evidence : str
        The numbers behind it (one line).
    holds_in : int, float or None
        The count (or the probability) in which the statement holds.
    of : int or None
        Out of how many (combinations, members, experiments).
    count : str or None
        ``"census"`` (every member), ``"seeded sample"`` (with ``interval``), ``"exact"``
        (a computed value, no sampling) or None.
    interval : tuple of float or None
        The 95 % interval of ``share`` for a sampled count (Wilson; module docstring).
    sensitivity : str
        The same statement over the whole family or other settings (one line; may be
        empty).
    data : dict
        Structured numbers for the introduction's answer and the tests.
    """

    words: str
    over: str
    evidence: str
    holds_in: int | float | None = None
    of: int | None = None
    count: str | None = None
    interval: tuple | None = None
    sensitivity: str = ""
    data: dict = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self):
        if not verdict_ok(self.words):
            raise ValueError(f"verdict {self.words!r} is not in the vocabulary")
        if self.count == "seeded sample" and self.interval is None:
            raise ValueError("a seeded sample needs its interval")

    @property
    def kind(self) -> str:
        """The kind of the verdict.

        Returns
        -------
        str
            A kind of :data:`VOCABULARY`.
        """
        return verdict_kind(self.words)

    @property
    def share(self) -> float | None:
        """The count as a fraction.

        Returns
        -------
        float or None
            ``holds_in / of`` (or ``holds_in`` itself, a probability, without ``of``).
        """
        if self.holds_in is None:
            return None
        if self.of:
            return float(self.holds_in) / float(self.of)
        return float(self.holds_in)


def wilson(k: float, n: float, z: float = Z95) -> tuple:
    """Wilson's score interval of a binomial proportion.

    Parameters
    ----------
    k : float
        Successes (may be fractional: shared credit of ties).
    n : float
        Trials (> 0); for a count over combinations of sampled members, the effective
        size ``n_min`` (module docstring).
    z : float
        Normal quantile (default 95 %, two-sided).

    Returns
    -------
    tuple of float
        ``(low, high)`` in [0, 1].
    """
    if n <= 0:
        raise ValueError(f"the sample size must be > 0, got {n!r}")
    p = min(max(float(k) / float(n), 0.0), 1.0)
    d = 1.0 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def own_frame(values, inner_axis: str, axis: int = -1):
    """Values per base axis relabelled to the scheme's own frame (inner axis along y).

    Parameters
    ----------
    values : array_like
        Per-axis values along ``axis``: three (x, y, z) or two (east, north).
    inner_axis : {"y", "x"}
        The scheme's axis assignment.
    axis : int
        The axis of the components.

    Returns
    -------
    numpy.ndarray
        A copy; for ``inner_axis == "x"`` the first two components swapped (the
        assignments differ by a quarter turn about z, and magnitudes are compared).
    """
    v = np.array(values, dtype=float, copy=True)
    if inner_axis == "y":
        return v
    if inner_axis != "x":
        raise ValueError(f"inner axis must be 'y' or 'x', got {inner_axis!r}")
    v = np.moveaxis(v, axis, 0)
    v[[0, 1]] = v[[1, 0]]
    return np.moveaxis(v, 0, axis)


def _thousands(x) -> str:
    return f"{int(round(x)):,}"


def count_words(n: int, m: int, census: bool = True) -> str:
    """The verdict of a count over admissible reconstructions (``n`` of ``m``).

    "every" and "not ... any" only for a census: a sample says "N of M".
    """
    if census and n == 0:
        return "not reproduced by any admissible reconstruction"
    if census and n == m:
        return "reproduced by every admissible reconstruction"
    return f"reproduced by {_thousands(n)} of {_thousands(m)} admissible reconstructions"


def tied_everywhere(*arrays) -> np.ndarray:
    """Columns (k,) whose values are tied with the first one in every member (n_i, k) of every
    array.
    """
    allv = np.concatenate([np.asarray(a, float).reshape(-1, np.shape(a)[-1]) for a in arrays])
    return tied(allv, allv[:1]).all(axis=0)


def compare_axes(a, b) -> np.ndarray:
    """Elementwise -1 (a smaller), 0 (tied), +1 (a larger), with the tie tolerance."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.where(tied(a, b), 0, np.sign(a - b)).astype(np.int8)


def count_smaller(smaller, larger, columns) -> dict:
    """Combinations (one member of each option) in which every option of ``smaller`` is below
    every option of ``larger`` on ``columns``.

    Columns tied in every member are left out (``tied_columns``); on the rest (``compared``) a
    combination is ``reproduced`` when below beyond the tolerance on every column, ``tied`` when
    nowhere above but tied somewhere, ``contradicted`` when above somewhere (of ``total``). One
    of the two groups holds one option.
    """
    cols = list(columns)
    lo = [np.asarray(a, float)[:, cols] for a in smaller]
    hi = [np.asarray(a, float)[:, cols] for a in larger]
    if len(lo) != 1 and len(hi) != 1:
        raise ValueError("one of the two groups must hold one option")
    everywhere = tied_everywhere(*lo, *hi)
    keep = ~everywhere
    total = math.prod(len(a) for a in lo + hi)
    tied_cols = [c for c, k in zip(cols, everywhere) if k]
    compared = [c for c, k in zip(cols, keep) if k]
    if not compared:
        return {"reproduced": 0, "tied": total, "contradicted": 0, "total": total,
                "tied_columns": tied_cols, "compared": []}
    pivot_low = len(lo) == 1
    pivot = (lo if pivot_low else hi)[0][:, keep]
    r_prod = np.ones(len(pivot))
    nf_prod = np.ones(len(pivot))
    for o in (hi if pivot_low else lo):
        o = o[:, keep]
        s = (compare_axes(pivot[:, None], o[None]) if pivot_low
             else compare_axes(o[None], pivot[:, None]))             # below: s < 0
        r_prod *= (s < 0).all(axis=2).sum(axis=1)
        nf_prod *= (s <= 0).all(axis=2).sum(axis=1)
    rep, nofail = int(r_prod.sum()), int(nf_prod.sum())
    return {"reproduced": rep, "tied": nofail - rep, "contradicted": total - nofail,
            "total": total, "tied_columns": tied_cols, "compared": compared}


def count_equal(a, b, columns) -> dict:
    """Pairs (one member of each option) tied in every column: ``equal`` of ``total``, with
    ``tied_columns`` (tied in every member of both) and ``differing``.
    """
    a = np.asarray(a, float)[:, list(columns)]
    b = np.asarray(b, float)[:, list(columns)]
    eq = tied(a[:, None], b[None]).all(axis=2)
    everywhere = tied_everywhere(a, b)
    return {"equal": int(eq.sum()), "total": int(eq.size),
            "tied_columns": [c for c, k in zip(columns, everywhere) if k],
            "differing": [c for c, k in zip(columns, everywhere) if not k]}


def null_test(k: float, n: int, pooled: float, n_null: int, slots: int = 5) -> dict:
    """A one-run-per-scheme probability against the null hypothesis that all schemes perform
    alike.

    Under the null (one scheme in every slot) the chance ``p0`` that a given slot is lowest in
    every claim indicator is pooled over the ``slots`` exchangeable slots: ``p0 = q / slots`` with
    ``q`` the chance that some slot is (at most one can be), estimated from ``n_null``
    experiments, ``Var(p0_hat) = q (1 - q) / (slots^2 n_null)``. The test is the two-proportion
    z-test with the two variances under the null added (the variants share their random streams,
    a positive correlation, which makes it conservative); the likelihood ratio ``p / p0`` is the
    factor by which one experiment showing the stated ranking moves the odds against the null.
    ``k`` of ``n`` experiments lowest (ties share credit); returns ``p``, ``p0`` with Wilson
    intervals, ``z``, ``p_value``, ``likelihood_ratio`` and ``relation`` at :data:`NULL_LEVEL`.
    """
    p = float(k) / n
    p0 = float(pooled)
    q = min(1.0, slots * p0)
    var = p0 * (1 - p0) / n + q * (1 - q) / (slots * slots * n_null)    # under the null
    z = (p - pooled) / math.sqrt(var) if var > 0 else 0.0
    p_value = math.erfc(abs(z) / math.sqrt(2.0))
    lo, hi = wilson(q * n_null, n_null)
    relation = ("as often as" if p_value >= NULL_LEVEL else
                "more often than" if p > pooled else "less often than")
    return {"p": p, "p_interval": wilson(k, n), "p0": float(pooled),
            "p0_interval": (lo / slots, hi / slots), "z": z, "p_value": p_value,
            "likelihood_ratio": (p / pooled) if pooled > 0 else None, "relation": relation}


def tie_tolerance_text() -> str:
    """The tie tolerance in words (for the evidence lines)."""
    extra = f" + {TIE_ATOL:g}" if TIE_ATOL else ""
    return f"equal within {TIE_RTOL:g} relative{extra}"
